// libFuzzer target for one mesh reader, chosen at compile time by CREVASSE_FUZZ_READER
// (Off, Obj, Stl, Ply). Any input must give either a mesh or a MeshIOError: a crash, an
// uncaught exception of another type, a sanitizer report, a huge allocation or a hang is
// a bug. Meshes that do read are also run through checkMesh, which must cope with them.
#include "crevasse/surface/checks.hpp"
#include "crevasse/surface/io.hpp"

#include "ioDetail.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

#ifndef CREVASSE_FUZZ_READER
#error "define CREVASSE_FUZZ_READER as Off, Obj, Stl or Ply"
#endif

#define CREVASSE_CONCAT2(a, b) a##b
#define CREVASSE_CONCAT(a, b) CREVASSE_CONCAT2(a, b)
#define CREVASSE_READER CREVASSE_CONCAT(read, CREVASSE_FUZZ_READER)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        const crevasse::TriangleMesh mesh = crevasse::io::CREVASSE_READER(bytes, "fuzz-input");
        const crevasse::MeshReport report = crevasse::checkMesh(mesh);
        (void)crevasse::describe(report);
    } catch (const crevasse::MeshIOError&) {
        // Rejected with a message: fine.
    }
    return 0;
}
