# Runs one libFuzzer target reproducibly: a fresh scratch corpus (new inputs go there, so
# the committed seed corpus stays unchanged), fixed seed and number of runs.
# Variables: FUZZER, SEEDS (seed corpus dir), WORK (scratch dir), DICT, RUNS, EXTRA (more flags).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
execute_process(
    COMMAND ${FUZZER} -runs=${RUNS} -seed=1 -timeout=10 -max_len=4096 -rss_limit_mb=1024
            -dict=${DICT} -artifact_prefix=${WORK}/ -print_final_stats=1 ${EXTRA} ${WORK}/corpus ${SEEDS}
    RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "${FUZZER} failed (exit ${result}); crashing input in ${WORK}")
endif()
