# Cracks through an animation (thesis 3.5): advect, project, re-tile with fixed crack
# points, reopen and grow. Built on the surface, retile and cracks libraries.
add_library(crevasseTracking
    src/crackTracker.cpp
    src/trackerState.cpp
)
target_include_directories(crevasseTracking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crevasseTracking PUBLIC crevasseSurface crevasseRetile crevasseCracks Eigen3::Eigen)
target_compile_features(crevasseTracking PUBLIC cxx_std_17)
target_compile_options(crevasseTracking PRIVATE -Wall -Wextra)
