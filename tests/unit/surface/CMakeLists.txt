add_executable(surfaceTests
    meshTest.cpp
    implicitTest.cpp
    ioTest.cpp
    checksTest.cpp
)
find_package(VTK COMPONENTS CommonCore CommonDataModel IOXML REQUIRED)
target_link_libraries(surfaceTests PRIVATE crevasseSurface GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
gtest_discover_tests(surfaceTests DISCOVERY_TIMEOUT 60)
