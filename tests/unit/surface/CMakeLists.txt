add_executable(surfaceTests
    meshTest.cpp
    implicitTest.cpp
)
target_link_libraries(surfaceTests PRIVATE crevasseSurface GTest::gtest_main)
gtest_discover_tests(surfaceTests DISCOVERY_TIMEOUT 60)
