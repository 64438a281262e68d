// Wavefront OBJ: "v x y z", "f a b c ...", "l a b ...". Other known statements ignored.
#include "ioDetail.hpp"

#include <algorithm>
#include <array>

namespace crevasse::io {

namespace {

bool isIgnoredObjStatement(std::string_view keyword) {
    static const std::array<std::string_view, 33> ignored = {
        "vt",    "vn",    "vp",      "p",        "g",     "o",       "s",         "mg",     "usemtl",
        "mtllib", "cstype", "deg",   "bmat",     "step",  "curv",    "curv2",     "surf",   "parm",
        "trim",  "hole",  "scrv",    "sp",       "end",   "con",     "lod",       "bevel",  "c_interp",
        "d_interp", "ctech", "stech", "shadow_obj", "trace_obj", "maplib"};
    return std::find(ignored.begin(), ignored.end(), keyword) != ignored.end();
}

// Vertex reference "i", "i/t", "i/t/n" or "i//n"; negative i counts back from the last vertex.
int vertexReference(std::string_view token, long long nVertices, const std::string& name, long line) {
    const std::string_view head = token.substr(0, token.find('/'));
    long long index = 0;
    if (!parseInt(head, index)) failAtLine(name, line, "bad vertex reference " + quote(token));
    if (index == 0) failAtLine(name, line, "vertex reference 0 (OBJ indices start at 1)");
    const long long resolved = index > 0 ? index - 1 : nVertices + index;
    if (resolved < 0 || resolved >= nVertices)
        failAtLine(name, line, "vertex reference " + std::to_string(index) + " out of range: " +
                                   std::to_string(nVertices) + " vertices defined so far");
    return int(resolved);
}

}  // namespace

TriangleMesh readObj(const std::string& bytes, const std::string& name) {
    TriangleMesh mesh;
    LineReader lines(bytes);
    std::string_view line;
    std::vector<std::string_view> tokens;
    std::vector<int> corners;
    while (lines.next(line)) {
        splitTokens(stripComment(line), tokens);
        if (tokens.empty()) continue;
        const long n = lines.lineNumber();
        const std::string_view keyword = tokens[0];
        const long long nVertices = static_cast<long long>(mesh.points.size());
        if (keyword == "v") {
            if (tokens.size() < 4) failAtLine(name, n, "vertex needs 3 coordinates");
            if (nVertices >= kMaxElements) failAtLine(name, n, "too many vertices");
            Vec3 p;
            for (int d = 0; d < 3; ++d) {
                if (!parseDouble(tokens[std::size_t(d + 1)], p[d]))
                    failAtLine(name, n, "bad coordinate " + quote(tokens[std::size_t(d + 1)]));
                const std::string bad = nonFiniteMessage(
                    ("vertex " + std::to_string(nVertices + 1) + " coordinate " + quote(tokens[std::size_t(d + 1)])).c_str(), p[d]);
                if (!bad.empty()) failAtLine(name, n, bad);
            }
            mesh.points.push_back(p);
        } else if (keyword == "f") {
            if (tokens.size() < 4) failAtLine(name, n, "face needs at least 3 vertices");
            corners.clear();
            for (std::size_t k = 1; k < tokens.size(); ++k) corners.push_back(vertexReference(tokens[k], nVertices, name, n));
            const std::string repeated = repeatedIndexMessage(corners, "face");
            if (!repeated.empty()) failAtLine(name, n, repeated + " (0-based point numbers)");
            for (std::size_t k = 1; k + 1 < corners.size(); ++k) mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
        } else if (keyword == "l") {
            if (tokens.size() < 3) failAtLine(name, n, "line needs at least 2 vertices");
            corners.clear();
            for (std::size_t k = 1; k < tokens.size(); ++k) corners.push_back(vertexReference(tokens[k], nVertices, name, n));
            for (std::size_t k = 0; k + 1 < corners.size(); ++k)
                if (corners[k] == corners[k + 1])
                    failAtLine(name, n, "line segment " + std::to_string(k + 1) + " starts and ends at point " +
                                            std::to_string(corners[k]) + " (0-based)");
            for (std::size_t k = 0; k + 1 < corners.size(); ++k) mesh.lines.push_back({corners[k], corners[k + 1]});
        } else if (!isIgnoredObjStatement(keyword)) {
            failAtLine(name, n, "unknown OBJ statement " + quote(keyword));
        }
    }
    return mesh;
}

std::string writeObj(const TriangleMesh& mesh) {
    std::string out = "# written by Crevasse\n";
    for (const Vec3& p : mesh.points) {
        out += 'v';
        for (int d = 0; d < 3; ++d) {
            out += ' ';
            appendNumber(out, p[d]);
        }
        out += '\n';
    }
    for (const Triangle& t : mesh.triangles) appendIndexRow(out, "f", t, 1);
    for (const Segment& s : mesh.lines) appendIndexRow(out, "l", s, 1);
    return out;
}

}  // namespace crevasse::io
