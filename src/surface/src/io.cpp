#include "ioDetail.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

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
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MeshIOError(path + ": cannot open file for reading");
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw MeshIOError(path + ": read error");
    return readMeshFromBuffer(content.str(), format, path);
}

void writeMesh(const TriangleMesh& mesh, const std::string& path, const MeshWriteOptions& options) {
    const std::string bytes = writeMeshToBuffer(mesh, meshFormatOf(path), options, path);
    // Write next to the target, then rename: readers never see a half-written file.
    const std::string temporary = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw MeshIOError(path + ": cannot open file for writing");
        out.write(bytes.data(), std::streamsize(bytes.size()));
        out.close();
        if (!out) {
            std::remove(temporary.c_str());
            throw MeshIOError(path + ": write failed");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw MeshIOError(path + ": cannot rename temporary file into place");
    }
}

}  // namespace crevasse
