#include "trackerState.hpp"

#include "crevasse/cracks/output.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace crevasse::tracking {

using cracks::CrackSet;

namespace {

// The state's lines one at a time; errors name the file and the line.
class StateLines {
public:
    StateLines(const std::string& text, const std::string& name) : is_(text), name_(name) {}
    std::istringstream next(const char* what) {
        if (!std::getline(is_, line_))
            throw TrackerError(name_ + ": line " + std::to_string(lineNo_ + 1) + ": expected " + what);
        ++lineNo_;
        return std::istringstream(line_);
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw TrackerError(name_ + ": line " + std::to_string(lineNo_) + ": " + what);
    }
    int lineNo() const { return lineNo_; }
    std::size_t position() { return std::size_t(is_.tellg()); }
    const std::string& name() const { return name_; }

private:
    std::istringstream is_;
    std::string name_, line_;
    int lineNo_ = 0;
};

// A memory reservation no bad count can blow up.
std::size_t reservation(long long count) { return std::size_t(std::min<long long>(count, 1 << 20)); }

// `count` lines of one finite vector each.
std::vector<Vec3> readVectors(StateLines& lines, long long count, const char* what) {
    std::vector<Vec3> v;
    v.reserve(reservation(count));
    for (long long i = 0; i < count; ++i) {
        Vec3 u;
        if (!(lines.next(what) >> u.x() >> u.y() >> u.z()) || !u.allFinite()) lines.fail(std::string("expected ") + what);
        v.push_back(u);
    }
    return v;
}

std::vector<CrackOpening> readOpenings(StateLines& lines, long long count) {
    std::string word;
    long long openingCount = -1;
    if (!(lines.next("'openings N'") >> word >> openingCount) || word != "openings" || openingCount != count)
        lines.fail("expected 'openings " + std::to_string(count) + "' (one per velocity)");
    std::vector<CrackOpening> opening(static_cast<std::size_t>(count));
    for (CrackOpening& o : opening)
        if (!(lines.next("an opening 'width lipDistance rate closedTime'") >> o.width >> o.lipDistance >> o.rate >>
              o.closedTime) ||
            !(o.width >= 0 && std::isfinite(o.width) && o.lipDistance >= 0 && std::isfinite(o.lipDistance) &&
              std::isfinite(o.rate) && o.closedTime >= 0 && std::isfinite(o.closedTime)))
            lines.fail("expected an opening 'width lipDistance rate closedTime' (width, lipDistance, closedTime >= 0)");
    return opening;
}

// "surface P T", P lines "x y z ux uy uz Xx Xy Xz", T lines "a b c" (version 3).
MaterialSurface readSurface(StateLines& lines) {
    std::string word;
    long long points = -1, triangles = -1;
    if (!(lines.next("'surface P T'") >> word >> points >> triangles) || word != "surface" || points < 0 || triangles < 0)
        lines.fail("expected 'surface P T' (P points, T triangles)");
    MaterialSurface s;
    s.points.reserve(reservation(points));
    s.velocity.reserve(reservation(points));
    s.reference.reserve(reservation(points));
    const char* point = "a surface point 'x y z ux uy uz Xx Xy Xz' (position, velocity, reference position)";
    for (long long i = 0; i < points; ++i) {
        Vec3 x, u, X;
        if (!(lines.next(point) >> x.x() >> x.y() >> x.z() >> u.x() >> u.y() >> u.z() >> X.x() >> X.y() >> X.z()) ||
            !x.allFinite() || !u.allFinite() || !X.allFinite())
            lines.fail(std::string("expected ") + point);
        s.points.push_back(x);
        s.velocity.push_back(u);
        s.reference.push_back(X);
    }
    s.triangles.reserve(reservation(triangles));
    for (long long i = 0; i < triangles; ++i) {
        long long c[3];
        if (!(lines.next("a surface triangle 'a b c'") >> c[0] >> c[1] >> c[2]) ||
            !std::all_of(c, c + 3, [&](long long k) { return k >= 0 && k < points; }) || c[0] == c[1] || c[1] == c[2] ||
            c[0] == c[2])
            lines.fail("expected a surface triangle 'a b c' (three different points of " + std::to_string(points) + ")");
        s.triangles.push_back({int(c[0]), int(c[1]), int(c[2])});
    }
    return s;
}

}  // namespace

TrackerState parseTrackerState(const std::string& text, const std::string& name) {
    StateLines lines(text, name);
    std::string word;
    int version = 0;
    if (!(lines.next("the header 'crevasseCrackTracker 3'") >> word >> version) || word != "crevasseCrackTracker" ||
        version < 1 || version > 3)
        lines.fail("expected the header 'crevasseCrackTracker 3' (or 2, 1)");
    TrackerState state;
    if (!(lines.next("'time T'") >> word >> state.time) || word != "time" || !std::isfinite(state.time))
        lines.fail("expected 'time T'");
    if (!(lines.next("'advectedTime T'") >> word >> state.advectedTime) || word != "advectedTime" ||
        !(state.advectedTime >= state.time))
        lines.fail("expected 'advectedTime T' with T not before the time");
    long long count = -1;
    if (!(lines.next("'velocities N'") >> word >> count) || word != "velocities" || count < 0)
        lines.fail("expected 'velocities N'");
    state.velocity = readVectors(lines, count, "a velocity 'ux uy uz'");
    long long normalCount = -1;
    if (!(lines.next("'normals N'") >> word >> normalCount) || word != "normals" || normalCount != count)
        lines.fail("expected 'normals " + std::to_string(count) + "' (one per velocity)");
    state.normal = readVectors(lines, count, "a normal 'nx ny nz'");
    state.opening = version >= 2 ? readOpenings(lines, count) : std::vector<CrackOpening>(state.velocity.size());
    if (version >= 3) state.surface = readSurface(lines);
    if (!(lines.next("'crackSet'") >> word) || word != "crackSet") lines.fail("expected 'crackSet'");
    const std::size_t start = lines.position();
    try {
        state.cracks = cracks::parseCrackSet(start < text.size() ? text.substr(start) : std::string(),
                                             name + " (crack set after line " + std::to_string(lines.lineNo()) + ")");
    } catch (const cracks::CrackInputError& e) {
        throw TrackerError(e.what());
    }
    if (state.cracks.points.size() != state.velocity.size())
        throw TrackerError(name + ": " + std::to_string(state.velocity.size()) + " velocities for " +
                           std::to_string(state.cracks.points.size()) + " crack points");
    return state;
}

}  // namespace crevasse::tracking
