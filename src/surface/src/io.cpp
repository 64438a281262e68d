#include "ioDetail.hpp"

#include "crevasse/surface/fileIO.hpp"

#include <algorithm>
#include <cctype>

namespace crevasse {

MeshFormat meshFormatOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == "off") return MeshFormat::off;
    if (ext == "obj") return MeshFormat::obj;
    if (ext == "stl") return MeshFormat::stl;
    if (ext == "ply") return MeshFormat::ply;
    if (ext == "vtp") return MeshFormat::vtp;
    throw MeshIOError(path + ": unknown mesh file extension '" + (ext.empty() ? "" : "." + ext) +
                      "' (expected .off, .obj, .stl, .ply or .vtp)");
}

TriangleMesh readMeshFromBuffer(const std::string& bytes, MeshFormat format, const std::string& name) {
    switch (format) {
        case MeshFormat::off: return io::readOff(bytes, name);
        case MeshFormat::obj: return io::readObj(bytes, name);
        case MeshFormat::stl: return io::readStl(bytes, name);
        case MeshFormat::ply: return io::readPly(bytes, name);
        case MeshFormat::vtp: return io::readVtp(bytes, name);
    }
    throw MeshIOError(name + ": unknown format");
}

std::string writeMeshToBuffer(const TriangleMesh& mesh, MeshFormat format, const MeshWriteOptions& options,
                              const std::string& name) {
    io::validateForWrite(mesh, name);
    switch (format) {
        case MeshFormat::off: return io::writeOff(mesh);
        case MeshFormat::obj: return io::writeObj(mesh);
        case MeshFormat::stl: return io::writeStl(mesh, options.binary);
        case MeshFormat::ply: return io::writePly(mesh, options.binary, name);
        case MeshFormat::vtp: return io::writeVtp(mesh, options.binary, name);
    }
    throw MeshIOError(name + ": unknown format");
}

TriangleMesh readMesh(const std::string& path) {
    const MeshFormat format = meshFormatOf(path);
    std::string bytes;
    try {
        bytes = readFileBytes(path);
    } catch (const FileIOError& e) {
        throw MeshIOError(e.what());
    }
    return readMeshFromBuffer(bytes, format, path);
}

void writeMesh(const TriangleMesh& mesh, const std::string& path, const MeshWriteOptions& options) {
    const std::string bytes = writeMeshToBuffer(mesh, meshFormatOf(path), options, path);
    try {
        writeFileAtomically(path, bytes);  // readers never see a half-written file
    } catch (const FileIOError& e) {
        throw MeshIOError(e.what());
    }
}

}  // namespace crevasse
