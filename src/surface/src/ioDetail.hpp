// Internal helpers shared by the mesh readers and writers (not installed).
#pragma once

#include "crevasse/surface/io.hpp"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace crevasse::io {

// Format readers and writers on bytes in memory.
TriangleMesh readOff(const std::string& bytes, const std::string& name);
TriangleMesh readObj(const std::string& bytes, const std::string& name);
TriangleMesh readStl(const std::string& bytes, const std::string& name);
TriangleMesh readPly(const std::string& bytes, const std::string& name);
TriangleMesh readVtp(const std::string& bytes, const std::string& name);
std::string writeOff(const TriangleMesh& mesh);
std::string writeObj(const TriangleMesh& mesh);
std::string writeStl(const TriangleMesh& mesh, bool binary);
std::string writePly(const TriangleMesh& mesh, bool binary, const std::string& name);
std::string writeVtp(const TriangleMesh& mesh, bool binary, const std::string& name);

// Throws MeshIOError if the mesh cannot be written consistently: indices out of range,
// field sizes not matching their element counts.
void validateForWrite(const TriangleMesh& mesh, const std::string& name);

[[noreturn]] void failAtLine(const std::string& name, long line, const std::string& what);
[[noreturn]] void failAtByte(const std::string& name, std::uint64_t offset, const std::string& what);
[[noreturn]] void fail(const std::string& name, const std::string& what);

// A short, printable quote of a token for messages.
std::string quote(std::string_view token);

// Locale-independent number parsing of a whole token.
bool parseDouble(std::string_view token, double& value);
bool parseInt(std::string_view token, long long& value);

// Shortest representation that reads back to the same double.
void appendNumber(std::string& out, double value);
void appendNumber(std::string& out, long long value);
// One line "tag i0 i1 ...\n" of point numbers plus offset (OBJ counts from 1, OFF from 0).
template <class Indices>
void appendIndexRow(std::string& out, const char* tag, const Indices& indices, long long offset) {
    out += tag;
    for (int i : indices) {
        out += ' ';
        appendNumber(out, static_cast<long long>(i) + offset);
    }
    out += '\n';
}

// Lines of a text file with their numbers (1-based); '\r' before '\n' is dropped.
class LineReader {
public:
    explicit LineReader(const std::string& bytes, std::size_t start = 0, long linesBefore = 0)
        : bytes_(bytes), pos_(start), line_(linesBefore) {}
    bool next(std::string_view& line);
    long lineNumber() const { return line_; }
    std::size_t remainingBytes() const { return bytes_.size() - pos_; }
    std::size_t position() const { return pos_; }

private:
    const std::string& bytes_;
    std::size_t pos_;
    long line_;
};

// Split on spaces and tabs (and other ASCII whitespace).
void splitTokens(std::string_view line, std::vector<std::string_view>& tokens);
// Remove everything from the first '#'.
std::string_view stripComment(std::string_view line);

// Little/big endian binary reading with byte offsets for messages.
class ByteReader {
public:
    ByteReader(const std::string& bytes, std::size_t start, const std::string& name, bool bigEndian = false)
        : bytes_(bytes), pos_(start), name_(name), bigEndian_(bigEndian) {}
    std::size_t position() const { return pos_; }
    std::size_t remaining() const { return bytes_.size() - pos_; }
    // Raw bytes in file order, converted to host order for numbers.
    void read(void* out, std::size_t size, const char* what);
    std::uint8_t u8(const char* what) { std::uint8_t v; read(&v, 1, what); return v; }
    std::uint16_t u16(const char* what);
    std::uint32_t u32(const char* what);
    std::uint64_t u64(const char* what);
    float f32(const char* what);
    double f64(const char* what);

private:
    const std::string& bytes_;
    std::size_t pos_;
    const std::string& name_;
    bool bigEndian_;
};

// Little endian binary writing.
void putU8(std::string& out, std::uint8_t v);
void putU16(std::string& out, std::uint16_t v);
void putU32(std::string& out, std::uint32_t v);
void putF32(std::string& out, float v);
void putF64(std::string& out, double v);

// Finite-value and repeated-index checks: the message for the caller's failAt... call,
// or empty when fine.
std::string nonFiniteMessage(const char* what, double value);
// First repeated entry of a face's (or line's) point list, as a message; empty if none.
std::string repeatedIndexMessage(const std::vector<int>& corners, const char* element);

// Index checks with messages.
constexpr long long kMaxElements = 0x7fffffffLL;

}  // namespace crevasse::io
