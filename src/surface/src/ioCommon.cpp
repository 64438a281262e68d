#include "ioDetail.hpp"

#include <algorithm>
#include <cmath>

namespace crevasse::io {

void failAtLine(const std::string& name, long line, const std::string& what) {
    throw MeshIOError(name + ": line " + std::to_string(line) + ": " + what);
}

void failAtByte(const std::string& name, std::uint64_t offset, const std::string& what) {
    throw MeshIOError(name + ": byte offset " + std::to_string(offset) + ": " + what);
}

void fail(const std::string& name, const std::string& what) { throw MeshIOError(name + ": " + what); }

std::string quote(std::string_view token) {
    std::string q = "'";
    const std::size_t limit = 40;
    for (std::size_t i = 0; i < token.size() && i < limit; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        q += (c >= 32 && c < 127) ? char(c) : '?';
    }
    if (token.size() > limit) q += "...";
    return q + "'";
}

bool parseDouble(std::string_view token, double& value) {
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    if (token.empty() || token[0] == '+') return false;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && end == token.data() + token.size();
}

bool parseInt(std::string_view token, long long& value) {
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    if (token.empty() || token[0] == '+') return false;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && end == token.data() + token.size();
}

std::string nonFiniteMessage(const char* what, double value) {
    if (std::isfinite(value)) return {};
    return std::string(what) + " is " + (std::isnan(value) ? "NaN" : "infinite") + " (only finite numbers are accepted)";
}

std::string repeatedIndexMessage(const std::vector<int>& corners, const char* element) {
    if (corners.size() > 32) {  // long polygons: sort first, so that a check stays O(n log n)
        std::vector<int> sorted = corners;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) return {};
    }
    for (std::size_t i = 0; i < corners.size(); ++i)
        for (std::size_t j = i + 1; j < corners.size(); ++j)
            if (corners[i] == corners[j])
                return std::string(element) + " uses point " + std::to_string(corners[i]) + " twice (corners " +
                       std::to_string(i + 1) + " and " + std::to_string(j + 1) + ")";
    return {};
}

void appendNumber(std::string& out, double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, ec == std::errc() ? end : buffer);
}

void appendNumber(std::string& out, long long value) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, ec == std::errc() ? end : buffer);
}

bool LineReader::next(std::string_view& line) {
    if (pos_ >= bytes_.size()) return false;
    const std::size_t end = bytes_.find('\n', pos_);
    const std::size_t stop = end == std::string::npos ? bytes_.size() : end;
    line = std::string_view(bytes_.data() + pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string::npos ? bytes_.size() : end + 1;
    ++line_;
    return true;
}

void splitTokens(std::string_view line, std::vector<std::string_view>& tokens) {
    tokens.clear();
    std::size_t i = 0;
    auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n'; };
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
}

std::string_view stripComment(std::string_view line) {
    const std::size_t hash = line.find('#');
    return hash == std::string_view::npos ? line : line.substr(0, hash);
}

void ByteReader::read(void* out, std::size_t size, const char* what) {
    if (remaining() < size)
        failAtByte(name_, pos_, std::string("file ends while reading ") + what + " (needs " + std::to_string(size) +
                                    " bytes, " + std::to_string(remaining()) + " left)");
    unsigned char* dst = static_cast<unsigned char*>(out);
    const unsigned char* src = reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_;
    std::memcpy(dst, src, size);
    pos_ += size;
}

namespace {
template <typename U>
U decodeUnsigned(const unsigned char* b, bool bigEndian) {
    U v = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) {
        const std::size_t k = bigEndian ? i : sizeof(U) - 1 - i;
        v = U((v << 8) | b[k]);
    }
    return v;
}
}  // namespace

std::uint16_t ByteReader::u16(const char* what) {
    unsigned char b[2];
    read(b, 2, what);
    return decodeUnsigned<std::uint16_t>(b, bigEndian_);
}
std::uint32_t ByteReader::u32(const char* what) {
    unsigned char b[4];
    read(b, 4, what);
    return decodeUnsigned<std::uint32_t>(b, bigEndian_);
}
std::uint64_t ByteReader::u64(const char* what) {
    unsigned char b[8];
    read(b, 8, what);
    return decodeUnsigned<std::uint64_t>(b, bigEndian_);
}
float ByteReader::f32(const char* what) {
    const std::uint32_t bits = u32(what);
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
}
double ByteReader::f64(const char* what) {
    const std::uint64_t bits = u64(what);
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
}

void putU8(std::string& out, std::uint8_t v) { out.push_back(char(v)); }
void putU16(std::string& out, std::uint16_t v) {
    for (int i = 0; i < 2; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}
void putU32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}
void putF32(std::string& out, float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    putU32(out, bits);
}
void putF64(std::string& out, double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    for (int i = 0; i < 8; ++i) out.push_back(char((bits >> (8 * i)) & 0xff));
}

void validateForWrite(const TriangleMesh& mesh, const std::string& name) {
    const long long nPoints = static_cast<long long>(mesh.points.size());
    if (nPoints > kMaxElements) fail(name, "too many points to write");
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int p : mesh.triangles[t])
            if (p < 0 || p >= nPoints)
                fail(name, "cannot write: triangle " + std::to_string(t) + " has point index " + std::to_string(p) +
                               " out of range [0, " + std::to_string(nPoints) + ")");
    for (std::size_t l = 0; l < mesh.lines.size(); ++l)
        for (int p : mesh.lines[l])
            if (p < 0 || p >= nPoints)
                fail(name, "cannot write: line " + std::to_string(l) + " has point index " + std::to_string(p) +
                               " out of range [0, " + std::to_string(nPoints) + ")");
    auto checkFields = [&](const FieldMap& fields, std::size_t count, const char* where) {
        for (const auto& [fieldName, field] : fields) {
            if (fieldName.empty()) fail(name, std::string("cannot write: ") + where + " field with an empty name");
            if (field.values.size() != count * std::size_t(field.components()))
                fail(name, std::string("cannot write: ") + where + " field '" + fieldName + "' has " +
                               std::to_string(field.values.size()) + " values, expected " +
                               std::to_string(count * std::size_t(field.components())));
        }
    };
    checkFields(mesh.pointData, mesh.points.size(), "point");
    checkFields(mesh.triangleData, mesh.triangles.size(), "triangle");
    checkFields(mesh.lineData, mesh.lines.size(), "line");
}

}  // namespace crevasse::io
