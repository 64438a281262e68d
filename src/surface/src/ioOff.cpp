// OFF: "OFF", counts "V F E", V vertex lines, F face lines "n i0 ... i(n-1) [colour]".
#include "ioDetail.hpp"

namespace crevasse::io {

namespace {

// Header keyword: [ST][C][N]OFF. 4OFF, nOFF and binary OFF are not supported.
bool isOffKeyword(std::string_view word) {
    if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return false;
    std::string_view prefix = word.substr(0, word.size() - 3);
    if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
    if (!prefix.empty() && prefix[0] == 'C') prefix.remove_prefix(1);
    if (!prefix.empty() && prefix[0] == 'N') prefix.remove_prefix(1);
    return prefix.empty();
}

// Next line with content (comments and blank lines skipped); false at end of file.
bool nextContentLine(LineReader& lines, std::vector<std::string_view>& tokens) {
    std::string_view line;
    while (lines.next(line)) {
        splitTokens(stripComment(line), tokens);
        if (!tokens.empty()) return true;
    }
    return false;
}

long long countOf(std::string_view token, const std::string& name, long line, const char* what) {
    long long n = 0;
    if (!parseInt(token, n) || n < 0) failAtLine(name, line, std::string("bad ") + what + " count " + quote(token));
    return n;
}

}  // namespace

TriangleMesh readOff(const std::string& bytes, const std::string& name) {
    LineReader lines(bytes);
    std::vector<std::string_view> tokens;
    if (!nextContentLine(lines, tokens)) fail(name, "empty file (expected an OFF header)");
    if (!isOffKeyword(tokens[0])) {
        if (tokens[0].size() >= 3 && tokens[0].substr(tokens[0].size() - 3) == "OFF")
            failAtLine(name, lines.lineNumber(), "unsupported OFF variant " + quote(tokens[0]));
        failAtLine(name, lines.lineNumber(), "expected header 'OFF', found " + quote(tokens[0]));
    }
    if (tokens.size() > 1 && tokens[1] == "BINARY") failAtLine(name, lines.lineNumber(), "binary OFF is not supported");
    // Counts on the header line or on the next content line.
    std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
    if (counts.empty()) {
        if (!nextContentLine(lines, tokens)) failAtLine(name, lines.lineNumber(), "file ends before the counts line");
        counts = tokens;
    }
    const long countLine = lines.lineNumber();
    if (counts.size() < 2) failAtLine(name, countLine, "expected counts 'vertices faces [edges]'");
    const long long nVertices = countOf(counts[0], name, countLine, "vertex");
    const long long nFaces = countOf(counts[1], name, countLine, "face");
    // Each vertex needs at least 6 bytes ("0 0 0\n"), each face at least 8 ("3 0 1 2\n").
    const long long room = static_cast<long long>(lines.remainingBytes()) + 1;
    if (nVertices > kMaxElements || nVertices > room / 6 || nFaces > kMaxElements || nFaces > room / 8)
        failAtLine(name, countLine,
                   "header claims " + std::to_string(nVertices) + " vertices and " + std::to_string(nFaces) +
                       " faces, more than the remaining " + std::to_string(lines.remainingBytes()) + " bytes can hold");

    TriangleMesh mesh;
    mesh.points.reserve(std::size_t(nVertices));
    for (long long v = 0; v < nVertices; ++v) {
        if (!nextContentLine(lines, tokens))
            failAtLine(name, lines.lineNumber(),
                       "file ends after " + std::to_string(v) + " of " + std::to_string(nVertices) + " vertices");
        if (tokens.size() < 3) failAtLine(name, lines.lineNumber(), "vertex needs 3 coordinates");
        Vec3 p;
        for (int d = 0; d < 3; ++d) {
            if (!parseDouble(tokens[d], p[d])) failAtLine(name, lines.lineNumber(), "bad coordinate " + quote(tokens[d]));
            const std::string bad = nonFiniteMessage(("vertex " + std::to_string(v) + " coordinate " + quote(tokens[d])).c_str(), p[d]);
            if (!bad.empty()) failAtLine(name, lines.lineNumber(), bad);
        }
        mesh.points.push_back(p);
    }
    mesh.triangles.reserve(std::size_t(nFaces));
    for (long long f = 0; f < nFaces; ++f) {
        if (!nextContentLine(lines, tokens))
            failAtLine(name, lines.lineNumber(),
                       "file ends after " + std::to_string(f) + " of " + std::to_string(nFaces) + " faces");
        const long line = lines.lineNumber();
        long long n = 0;
        if (!parseInt(tokens[0], n)) failAtLine(name, line, "bad face vertex count " + quote(tokens[0]));
        if (n < 3) failAtLine(name, line, "face with " + std::to_string(n) + " vertices (at least 3 needed)");
        if (n > static_cast<long long>(tokens.size()) - 1)
            failAtLine(name, line, "face claims " + std::to_string(n) + " vertices but lists " +
                                       std::to_string(tokens.size() - 1));
        std::vector<int> corners(static_cast<std::size_t>(n));
        for (long long k = 0; k < n; ++k) {
            long long index = 0;
            if (!parseInt(tokens[std::size_t(k + 1)], index))
                failAtLine(name, line, "bad vertex index " + quote(tokens[std::size_t(k + 1)]));
            if (index < 0 || index >= nVertices)
                failAtLine(name, line, "vertex index " + std::to_string(index) + " out of range [0, " +
                                           std::to_string(nVertices) + ")");
            corners[std::size_t(k)] = int(index);
        }
        const std::string repeated = repeatedIndexMessage(corners, ("face " + std::to_string(f)).c_str());
        if (!repeated.empty()) failAtLine(name, line, repeated);
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
    }
    return mesh;
}

std::string writeOff(const TriangleMesh& mesh) {
    std::string out = "OFF\n";
    appendNumber(out, static_cast<long long>(mesh.points.size()));
    out += ' ';
    appendNumber(out, static_cast<long long>(mesh.triangles.size()));
    out += " 0\n";
    for (const Vec3& p : mesh.points) {
        for (int d = 0; d < 3; ++d) {
            if (d) out += ' ';
            appendNumber(out, p[d]);
        }
        out += '\n';
    }
    for (const Triangle& t : mesh.triangles) appendIndexRow(out, "3", t, 0);
    return out;
}

}  // namespace crevasse::io
