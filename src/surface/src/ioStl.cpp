// STL, ASCII ("solid ... facet normal ... outer loop vertex x y z ... endsolid") and
// binary (80-byte header, uint32 count, 50 bytes per triangle, little endian).
#include "ioDetail.hpp"

#include <cmath>
#include <unordered_map>

namespace crevasse::io {

namespace {

// Welds corners with bit-identical coordinates (+0 and -0 taken as equal).
class CornerWelder {
public:
    explicit CornerWelder(TriangleMesh& mesh) : mesh_(mesh) {}
    int add(Vec3 p) {
        std::array<std::uint64_t, 3> key{};
        for (int d = 0; d < 3; ++d) {
            if (p[d] == 0) p[d] = 0;  // -0 -> +0
            std::memcpy(&key[d], &p[d], 8);
        }
        auto [it, inserted] = index_.emplace(key, int(mesh_.points.size()));
        if (inserted) mesh_.points.push_back(p);
        return it->second;
    }

private:
    struct KeyHash {
        std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
            std::uint64_t h = 1469598103934665603ULL;
            for (std::uint64_t v : k) h = (h ^ v) * 1099511628211ULL;
            return std::size_t(h ^ (h >> 29));
        }
    };
    TriangleMesh& mesh_;
    std::unordered_map<std::array<std::uint64_t, 3>, int, KeyHash> index_;
};

// STL has no indices: a facet with two bit-identical corners welds to a repeated point.
template <class Fail>
void checkCorners(const Triangle& tri, std::uint32_t facet, const std::string&, Fail failHere) {
    const std::string repeated =
        repeatedIndexMessage({tri[0], tri[1], tri[2]}, ("facet " + std::to_string(facet)).c_str());
    if (!repeated.empty()) failHere(repeated + ": two identical corners");
}

bool looksBinary(const std::string& bytes) {
    if (bytes.size() < 84) return false;
    const std::uint64_t count = std::uint64_t(std::uint8_t(bytes[80])) | std::uint64_t(std::uint8_t(bytes[81])) << 8 |
                                std::uint64_t(std::uint8_t(bytes[82])) << 16 | std::uint64_t(std::uint8_t(bytes[83])) << 24;
    return bytes.size() == 84 + 50 * count;
}

bool startsWithSolid(const std::string& bytes) {
    std::size_t i = 0;
    while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) ++i;
    return bytes.compare(i, 5, "solid") == 0;
}

TriangleMesh readBinaryStl(const std::string& bytes, const std::string& name) {
    if (bytes.size() < 84)
        failAtByte(name, bytes.size(), "binary STL shorter than its 84-byte header (" + std::to_string(bytes.size()) + " bytes)");
    ByteReader in(bytes, 80, name);
    const std::uint32_t count = in.u32("triangle count");
    const std::uint64_t expected = 84 + 50 * std::uint64_t(count);
    if (bytes.size() != expected) {
        const std::uint64_t whole = (bytes.size() - 84) / 50;
        failAtByte(name, bytes.size() < expected ? 84 + 50 * whole : expected,
                   "binary STL header claims " + std::to_string(count) + " triangles (" + std::to_string(expected) +
                       " bytes) but the file has " + std::to_string(bytes.size()) + " bytes" +
                       (bytes.size() < expected ? " (truncated after triangle " + std::to_string(whole) + ")" : ""));
    }
    if (count > kMaxElements) failAtByte(name, 80, "too many triangles");
    TriangleMesh mesh;
    mesh.triangles.reserve(count);
    CornerWelder welder(mesh);
    for (std::uint32_t t = 0; t < count; ++t) {
        for (int k = 0; k < 3; ++k) in.f32("normal");
        Triangle tri;
        for (int c = 0; c < 3; ++c) {
            Vec3 p;
            for (int d = 0; d < 3; ++d) {
                const std::size_t at = in.position();
                p[d] = in.f32("vertex");
                const std::string bad = nonFiniteMessage(("triangle " + std::to_string(t) + " vertex coordinate").c_str(), p[d]);
                if (!bad.empty()) failAtByte(name, at, bad);
            }
            tri[c] = welder.add(p);
        }
        checkCorners(tri, t, name, [&](const std::string& what) { failAtByte(name, in.position(), what); });
        in.u16("attribute");
        mesh.triangles.push_back(tri);
    }
    return mesh;
}

// Token stream over lines, for the free-form ASCII STL layout.
class TokenStream {
public:
    TokenStream(const std::string& bytes, const std::string& name) : lines_(bytes), name_(name) {}
    bool next(std::string_view& token) {
        while (index_ >= tokens_.size()) {
            std::string_view line;
            if (!lines_.next(line)) return false;
            splitTokens(line, tokens_);
            index_ = 0;
        }
        token = tokens_[index_++];
        return true;
    }
    std::string_view expectAny(const char* what) {
        std::string_view token;
        if (!next(token)) failAtLine(name_, lines_.lineNumber(), std::string("file ends, expected ") + what);
        return token;
    }
    void expect(std::string_view keyword) {
        const std::string_view token = expectAny(std::string(keyword).c_str());
        if (token != keyword) failAtLine(name_, line(), "expected '" + std::string(keyword) + "', found " + quote(token));
    }
    double number(const char* what) {
        const std::string_view token = expectAny(what);
        double v = 0;
        if (!parseDouble(token, v)) failAtLine(name_, line(), std::string("bad ") + what + " " + quote(token));
        return v;
    }
    void skipRestOfLine() { index_ = tokens_.size(); }
    long line() const { return lines_.lineNumber(); }

private:
    LineReader lines_;
    const std::string& name_;
    std::vector<std::string_view> tokens_;
    std::size_t index_ = 0;
};

TriangleMesh readAsciiStl(const std::string& bytes, const std::string& name) {
    TriangleMesh mesh;
    CornerWelder welder(mesh);
    TokenStream in(bytes, name);
    std::string_view token;
    bool inSolid = false;
    while (in.next(token)) {
        if (!inSolid) {
            if (token != "solid") failAtLine(name, in.line(), "expected 'solid', found " + quote(token));
            in.skipRestOfLine();  // the solid's name
            inSolid = true;
            continue;
        }
        if (token == "endsolid") {
            in.skipRestOfLine();
            inSolid = false;
            continue;
        }
        if (token != "facet") failAtLine(name, in.line(), "expected 'facet' or 'endsolid', found " + quote(token));
        in.expect("normal");
        for (int k = 0; k < 3; ++k) in.number("normal component");
        in.expect("outer");
        in.expect("loop");
        Triangle tri;
        for (int c = 0; c < 3; ++c) {
            in.expect("vertex");
            Vec3 p;
            for (int d = 0; d < 3; ++d) {
                p[d] = in.number("coordinate");
                const std::string bad =
                    nonFiniteMessage(("facet " + std::to_string(mesh.triangles.size()) + " vertex coordinate").c_str(), p[d]);
                if (!bad.empty()) failAtLine(name, in.line(), bad);
            }
            tri[c] = welder.add(p);
        }
        checkCorners(tri, std::uint32_t(mesh.triangles.size()), name, [&](const std::string& what) { failAtLine(name, in.line(), what); });
        in.expect("endloop");
        in.expect("endfacet");
        if (static_cast<long long>(mesh.triangles.size()) >= kMaxElements) failAtLine(name, in.line(), "too many triangles");
        mesh.triangles.push_back(tri);
    }
    if (inSolid) failAtLine(name, in.line(), "file ends before 'endsolid'");
    return mesh;
}

void appendVector(std::string& out, const Vec3& v) {
    for (int d = 0; d < 3; ++d) {
        out += ' ';
        appendNumber(out, v[d]);
    }
}

}  // namespace

TriangleMesh readStl(const std::string& bytes, const std::string& name) {
    if (looksBinary(bytes) || !startsWithSolid(bytes)) return readBinaryStl(bytes, name);
    return readAsciiStl(bytes, name);
}

std::string writeStl(const TriangleMesh& mesh, bool binary) {
    std::string out;
    if (binary) {
        // The header must not start with "solid": readers would take the file for ASCII.
        std::string header = "Crevasse binary STL";
        header.resize(80, ' ');
        out += header;
        putU32(out, std::uint32_t(mesh.triangles.size()));
        out.reserve(84 + 50 * mesh.triangles.size());
        for (int t = 0; t < int(mesh.triangles.size()); ++t) {
            const Vec3 n = triangleNormal(mesh, t);
            for (int d = 0; d < 3; ++d) putF32(out, float(n[d]));
            for (int c : mesh.triangles[t])
                for (int d = 0; d < 3; ++d) putF32(out, float(mesh.points[c][d]));
            putU16(out, 0);
        }
        return out;
    }
    out = "solid crevasse\n";
    for (int t = 0; t < int(mesh.triangles.size()); ++t) {
        out += "  facet normal";
        appendVector(out, triangleNormal(mesh, t));
        out += "\n    outer loop\n";
        for (int c : mesh.triangles[t]) {
            out += "      vertex";
            appendVector(out, mesh.points[c]);
            out += '\n';
        }
        out += "    endloop\n  endfacet\n";
    }
    out += "endsolid crevasse\n";
    return out;
}

}  // namespace crevasse::io
