# Re-tiling (Turk 1992) with CGAL, and the mesh quality figures.
find_package(CGAL REQUIRED)

add_library(crevasseRetile
    src/geometry.cpp
    src/candidates.cpp
    src/repulsion.cpp
    src/insertion.cpp
    src/editableMesh.cpp
    src/removal.cpp
    src/flips.cpp
    src/surfaceDistance.cpp
    src/retile.cpp
    src/quality.cpp
)
target_include_directories(crevasseRetile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crevasseRetile PUBLIC crevasseSurface Eigen3::Eigen PRIVATE CGAL::CGAL)
target_compile_features(crevasseRetile PUBLIC cxx_std_17)
target_compile_options(crevasseRetile PRIVATE -Wall -Wextra)
