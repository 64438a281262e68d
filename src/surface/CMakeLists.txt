add_library(crevasseSurface
    src/mesh.cpp
    src/topology.cpp
    src/implicit.cpp
)
target_include_directories(crevasseSurface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crevasseSurface PUBLIC Eigen3::Eigen)
target_compile_options(crevasseSurface PRIVATE -Wall -Wextra)
