add_executable(trackingTests
    crackTrackerTest.cpp
    crackPhysicsTest.cpp
    materialPointTest.cpp
)
target_link_libraries(trackingTests PRIVATE crevasseTracking crevasseCracks crevasseRetile crevasseTestSupport GTest::gtest_main)
gtest_discover_tests(trackingTests DISCOVERY_TIMEOUT 60)

# libFuzzer targets for the crack side's text formats (tests/fuzz/fuzzCrackText.cpp): the
# cracks dictionary, the crack-set file and the tracker state. Built like the mesh reader
# targets (tests/unit/surface/CMakeLists.txt, which probes clang++ for libFuzzer) from the
# library sources they need, each compiled once with coverage and sanitizers.
if(CREVASSE_FUZZ AND CREVASSE_HAVE_LIBFUZZER)
    set(fuzzSourceDir ${CMAKE_CURRENT_SOURCE_DIR}/../../fuzz)
    set(root ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
    get_target_property(eigenIncludes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
    set(includeFlags -I${root}/src/surface/include -I${root}/src/cracks/include -I${root}/src/tracking/include
                     -I${root}/src/tracking/src)
    foreach(dir ${eigenIncludes})
        list(APPEND includeFlags -isystem ${dir})
    endforeach()
    set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined)
    set(objectDir ${CMAKE_CURRENT_BINARY_DIR}/fuzzObjects)
    file(MAKE_DIRECTORY ${objectDir})
    # The parsers and everything they link against (crackOutputMesh in output.cpp needs the
    # crack generator and the CGAL distance).
    set(librarySources
        src/surface/src/mesh.cpp src/surface/src/topology.cpp src/surface/src/editableMesh.cpp
        src/surface/src/fileIO.cpp src/surface/src/checks.cpp
        src/cracks/src/dictionary.cpp src/cracks/src/parameters.cpp src/cracks/src/element.cpp
        src/cracks/src/crackSurface.cpp src/cracks/src/crackStress.cpp src/cracks/src/crackShadow.cpp
        src/cracks/src/crackSplit.cpp
        src/cracks/src/crackRegistry.cpp src/cracks/src/output.cpp src/cracks/src/crackDistance.cpp
        src/tracking/src/trackerState.cpp)
    # Every header of the libraries: a custom command's IMPLICIT_DEPENDS does not see the
    # include flags above, so a changed header would leave a stale object behind.
    file(GLOB_RECURSE libraryHeaders CONFIGURE_DEPENDS
         ${root}/src/surface/*.hpp ${root}/src/cracks/*.hpp ${root}/src/tracking/*.hpp)
    set(objects)
    foreach(source ${librarySources})
        string(REPLACE "/" "_" objectName ${source})
        set(object ${objectDir}/${objectName}.o)
        add_custom_command(
            OUTPUT ${object}
            COMMAND ${CREVASSE_FUZZ_CXX} -std=c++17 -O1 -g -fsanitize=fuzzer-no-link ${sanitize} ${includeFlags}
                    -c ${root}/${source} -o ${object}
            DEPENDS ${root}/${source} ${libraryHeaders}
            COMMENT "Compiling ${source} for the crack text fuzz targets"
            VERBATIM)
        list(APPEND objects ${object})
    endforeach()
    set(textFuzzers)
    foreach(format CrackDict CrackSet TrackerState)
        set(binary ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz${format})
        add_custom_command(
            OUTPUT ${binary}
            COMMAND ${CREVASSE_FUZZ_CXX} -std=c++17 -O1 -g -fsanitize=fuzzer ${sanitize} -DCREVASSE_FUZZ_TEXT=${format}
                    ${includeFlags} ${fuzzSourceDir}/fuzzCrackText.cpp ${objects} -lgmp -lmpfr -o ${binary}
            DEPENDS ${fuzzSourceDir}/fuzzCrackText.cpp ${objects} ${libraryHeaders}
            COMMENT "Building libFuzzer target fuzz${format}"
            VERBATIM)
        list(APPEND textFuzzers ${binary})
        string(SUBSTRING ${format} 0 1 first)
        string(TOLOWER ${first} first)
        string(SUBSTRING ${format} 1 -1 rest)
        set(lower ${first}${rest})
        add_test(NAME crackTextFuzz.${lower}
                 COMMAND ${CMAKE_COMMAND} -DFUZZER=${binary} -DSEEDS=${fuzzSourceDir}/corpus/${lower}
                         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz/${lower} -DDICT=${fuzzSourceDir}/crackText.dict
                         -DRUNS=20000 -DEXTRA= -P ${fuzzSourceDir}/runFuzzer.cmake)
        set_tests_properties(crackTextFuzz.${lower} PROPERTIES TIMEOUT 600 LABELS fuzz)
    endforeach()
    add_custom_target(crackTextFuzzers ALL DEPENDS ${textFuzzers})
endif()
