add_executable(retileTests
    stepsTest.cpp
    retileTest.cpp
    qualityTest.cpp
)
target_link_libraries(retileTests PRIVATE crevasseRetile crevasseSurface GTest::gtest_main)
gtest_discover_tests(retileTests DISCOVERY_TIMEOUT 60)
