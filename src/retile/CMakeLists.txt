# Re-tiling (Turk 1992) with CGAL, and the mesh quality figures.
find_package(CGAL REQUIRED)

crevasse_library(crevasseRetile
    SOURCES
        src/geometry.cpp
        src/candidates.cpp
        src/repulsion.cpp
        src/insertion.cpp
        src/removal.cpp
        src/flips.cpp
        src/surfaceDistance.cpp
        src/retile.cpp
        src/quality.cpp
    PUBLIC crevasseSurface Eigen3::Eigen
    PRIVATE CGAL::CGAL)
