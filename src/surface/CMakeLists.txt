find_package(VTK COMPONENTS CommonCore CommonDataModel IOXML REQUIRED)

crevasse_library(crevasseSurface
    SOURCES
        src/mesh.cpp
        src/topology.cpp
        src/editableMesh.cpp
        src/checks.cpp
        src/weld.cpp
        src/fileIO.cpp
        src/io.cpp
        src/ioCommon.cpp
        src/ioOff.cpp
        src/ioObj.cpp
        src/ioStl.cpp
        src/ioPly.cpp
        src/ioVtp.cpp
    PUBLIC Eigen3::Eigen
    PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
