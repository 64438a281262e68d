add_executable(cracksTests
    elementTest.cpp
    dictionaryTest.cpp
    crackSurfaceTest.cpp
)
target_link_libraries(cracksTests PRIVATE crevasseCracks GTest::gtest_main)
gtest_discover_tests(cracksTests DISCOVERY_TIMEOUT 60)
