add_executable(trackingTests
    crackTrackerTest.cpp
    crackPhysicsTest.cpp
)
target_link_libraries(trackingTests PRIVATE crevasseTracking crevasseCracks crevasseRetile GTest::gtest_main)
gtest_discover_tests(trackingTests DISCOVERY_TIMEOUT 60)
