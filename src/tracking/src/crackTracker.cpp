#include "crevasse/tracking/crackTracker.hpp"
#include "crevasse/tracking/trackerOptions.hpp"

#include "crackOpening.hpp"
#include "trackerState.hpp"

#include "crevasse/cracks/crackStatistics.hpp"
#include "crevasse/cracks/crackSurface.hpp"
#include "crevasse/cracks/dictionary.hpp"
#include "crevasse/cracks/output.hpp"
#include "crevasse/cracks/parameters.hpp"
#include "crevasse/retile/retile.hpp"
#include "crevasse/retile/surfaceDistance.hpp"
#include "crevasse/surface/fileIO.hpp"
#include "crevasse/surface/topology.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace crevasse::tracking {

using cracks::CrackSet;
using cracks::Dictionary;

namespace {

bool readSwitch(const Dictionary& d, const std::string& keyword, bool fallback) {
    if (!d.found(keyword)) return fallback;
    const std::string w = d.getWord(keyword);
    if (w == "true" || w == "yes" || w == "on") return true;
    if (w == "false" || w == "no" || w == "off") return false;
    d.fail(keyword, "expected a switch (true/false, yes/no, on/off), not '" + w + "'");
}

RetileOptions readRetile(const Dictionary& d) {
    d.checkKeywords({"vertices", "seed", "repulsionSteps", "damping", "boundaryCornerAngle", "improveQuality",
                     "flipTolerance"});
    RetileOptions o;
    const long long vertices = d.getInteger("vertices", 5000);
    if (vertices < 4) d.fail("vertices", "must be >= 4");
    o.vertices = int(vertices);
    const long long seed = d.getInteger("seed", 1);
    if (seed < 0) d.fail("seed", "must be >= 0");
    o.seed = std::uint64_t(seed);
    const long long steps = d.getInteger("repulsionSteps", o.repulsionSteps);
    if (steps < 0) d.fail("repulsionSteps", "must be >= 0");
    o.repulsionSteps = int(steps);
    o.damping = d.getScalar("damping", o.damping);
    if (!(o.damping >= 0 && o.damping <= 1)) d.fail("damping", "must lie in [0, 1]");
    o.boundaryCornerAngle = d.getScalar("boundaryCornerAngle", o.boundaryCornerAngle);
    if (!(o.boundaryCornerAngle >= 0 && o.boundaryCornerAngle < 180))
        d.fail("boundaryCornerAngle", "must lie in [0, 180) degrees");
    o.improveQuality = readSwitch(d, "improveQuality", o.improveQuality);
    o.flipTolerance = d.getScalar("flipTolerance", o.flipTolerance);
    if (!(o.flipTolerance >= 0)) d.fail("flipTolerance", "must be >= 0");
    return o;
}

}  // namespace

TrackerOptions readTrackerOptions(const Dictionary& dict) {
    TrackerOptions s;
    try {
        if (dict.found("retile")) s.retile = readRetile(dict.subDict("retile"));
        if (dict.found("cracks")) {
            const Dictionary& c = dict.subDict("cracks");
            s.cracks = cracks::readParameters(c);
            if (!c.found("stress")) {  // the frame's sampled stress, not the generator's default
                s.cracks.stress.type = cracks::StressSource::Type::field;
                s.cracks.stress.fieldName = "stress";
            }
        }
        if (dict.found("tracking")) {
            const Dictionary& t = dict.subDict("tracking");
            t.checkKeywords({"lostDistance", "velocity", "healTime"});
            s.lostDistance = t.getScalar("lostDistance", s.lostDistance);
            if (!(s.lostDistance > 0)) t.fail("lostDistance", "must be > 0");
            s.velocityField = t.getWord("velocity", s.velocityField);
            s.healTime = t.getScalar("healTime", s.healTime);
            if (!(s.healTime >= 0)) t.fail("healTime", "must be >= 0 [s]");
        }
    } catch (const cracks::DictionaryError& e) {
        throw TrackerError(e.what());
    } catch (const std::invalid_argument& e) {
        throw TrackerError(dict.name() + ": cracks: " + e.what());
    }
    return s;
}

TrackerOptions readTrackerOptions(const std::string& dictionaryFile) {
    Dictionary dict;
    try {
        dict = Dictionary::readFile(dictionaryFile);
    } catch (const cracks::DictionaryError& e) {
        throw TrackerError(e.what());
    }
    return readTrackerOptions(dict);
}

namespace {

double crackSetLength(const CrackSet& set) {
    double length = 0;
    for (const CrackSet::Edge& e : set.edges) length += (set.points[e.b] - set.points[e.a]).norm();
    return length;
}

// Edge length of an even triangulation of `area` with n vertices (2n equilateral triangles).
double expectedEdgeLength(double area, int n) { return std::sqrt(2.0 * area / (std::sqrt(3.0) * std::max(n, 1))); }

// The cut surface without its line cells.
TriangleMesh surfacePart(const TriangleMesh& cut) {
    TriangleMesh s = cut;
    s.lines.clear();
    s.lineData.clear();
    return s;
}

// A crack set as line cells, with the velocity U at its points if there is one per point.
TriangleMesh crackLines(const CrackSet& cracks, const std::vector<Vec3>& velocity) {
    TriangleMesh lines;
    lines.points = cracks.points;
    for (const CrackSet::Edge& e : cracks.edges) lines.lines.push_back({e.a, e.b});
    if (velocity.size() == cracks.points.size()) {
        Field u = makeField(FieldKind::vector, velocity.size());
        for (std::size_t i = 0; i < velocity.size(); ++i)
            for (int k = 0; k < 3; ++k) u.values[3 * i + k] = velocity[i][k];
        lines.pointData["U"] = std::move(u);
    }
    return lines;
}

// The line cells on their own points, with the point fields of those points.
TriangleMesh crackPart(const TriangleMesh& cut) {
    TriangleMesh c;
    std::vector<int> index(cut.points.size(), -1);
    std::vector<int> source;
    for (const Segment& l : cut.lines) {
        Segment m;
        for (int k = 0; k < 2; ++k) {
            if (index[l[k]] < 0) {
                index[l[k]] = int(c.points.size());
                c.points.push_back(cut.points[l[k]]);
                source.push_back(l[k]);
            }
            m[k] = index[l[k]];
        }
        c.lines.push_back(m);
    }
    c.lineData = cut.lineData;
    for (const auto& [name, field] : cut.pointData) {
        const int nc = field.components();
        Field f = makeField(field.kind, source.size());
        for (std::size_t i = 0; i < source.size(); ++i)
            for (int k = 0; k < nc; ++k) f.values[i * nc + k] = field.values[std::size_t(source[i]) * nc + k];
        c.pointData[name] = std::move(f);
    }
    return c;
}

std::vector<std::vector<int>> vertexNeighbours(const EdgeTable& edges, int vertexCount) {
    std::vector<std::vector<int>> n(static_cast<std::size_t>(vertexCount));
    for (const EdgeKey& k : edges.edges) {
        n[k.a].push_back(k.b);
        n[k.b].push_back(k.a);
    }
    return n;
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

// The shortest path of at most four mesh edges from a to b whose vertices stay within half
// the segment's length of the segment ab: a crack edge the re-tiled mesh has no edge for
// follows it (vertices a, ..., b; empty if there is none).
std::vector<int> edgePathAlong(const TriangleMesh& mesh, const std::vector<std::vector<int>>& neighbours, int a, int b) {
    const Vec3 &pa = mesh.points[a], &pb = mesh.points[b];
    const double reach = 0.5 * (pb - pa).norm();
    const int maxEdges = 4;
    // Bellman-Ford by edge count over the few vertices near the segment (deterministic).
    std::map<int, std::pair<double, int>> best{{a, {0.0, -1}}};  // vertex -> (length, previous)
    std::vector<int> frontier{a};
    for (int step = 0; step < maxEdges && !frontier.empty(); ++step) {
        std::map<int, std::pair<double, int>> improved;
        for (int v : frontier)
            for (int w : neighbours[v]) {
                if (w != b && distanceToSegment(mesh.points[w], pa, pb) > reach) continue;
                const double length = best[v].first + (mesh.points[w] - mesh.points[v]).norm();
                auto it = best.find(w);
                if (it != best.end() && it->second.first <= length) continue;
                auto jt = improved.find(w);
                if (jt == improved.end() || length < jt->second.first) improved[w] = {length, v};
            }
        frontier.clear();
        for (const auto& [w, entry] : improved) {
            best[w] = entry;
            if (w != b) frontier.push_back(w);
        }
    }
    if (!best.count(b)) return {};
    std::vector<int> path;
    for (int v = b; v >= 0; v = best[v].second) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
}

}  // namespace

struct CrackTracker::Impl {
    TrackerOptions settings;
    bool hasState = false;
    double time = 0;
    CrackSet cracks;               // of the last frame, its points moved to advectedTime
    std::vector<Vec3> velocity;    // at cracks.points
    std::vector<Vec3> normal;      // surface normal at cracks.points, in its frame
    std::vector<CrackOpening> opening;  // at cracks.points, in its frame
    double advectedTime = 0;
    MaterialSurface surface;       // the last frame's re-tiled surface, at time
};

CrackTracker::CrackTracker(const TrackerOptions& options) : impl_(new Impl) { impl_->settings = options; }

CrackTracker::CrackTracker(const std::string& dictionaryFile) : CrackTracker(readTrackerOptions(dictionaryFile)) {}

CrackTracker::~CrackTracker() = default;

bool CrackTracker::hasState() const { return impl_->hasState; }
double CrackTracker::stateTime() const { return impl_->time; }

std::vector<Vec3> CrackTracker::crackPoints() const { return impl_->cracks.points; }

std::vector<Vec3> CrackTracker::crackNormals() const {
    return impl_->normal.size() == impl_->cracks.points.size() ? impl_->normal
                                                               : std::vector<Vec3>(impl_->cracks.points.size(), Vec3::Zero());
}

std::vector<std::array<int, 2>> CrackTracker::crackEdges() const {
    std::vector<std::array<int, 2>> edges;
    for (const CrackSet::Edge& e : impl_->cracks.edges) edges.push_back({e.a, e.b});
    return edges;
}

void CrackTracker::moveCrackPoints(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities,
                                   double time) {
    Impl& m = *impl_;
    if (positions.size() != m.cracks.points.size() || velocities.size() != m.cracks.points.size())
        throw TrackerError("moveCrackPoints: " + std::to_string(positions.size()) + " positions and " +
                           std::to_string(velocities.size()) + " velocities for " +
                           std::to_string(m.cracks.points.size()) + " crack points");
    if (!m.hasState || time < m.advectedTime)
        throw TrackerError("moveCrackPoints: time " + std::to_string(time) + " is before the crack points' time");
    m.cracks.points = positions;
    m.velocity = velocities;
    m.advectedTime = time;
}

void CrackTracker::clearState() {
    impl_->hasState = false;
    impl_->time = 0;
    impl_->advectedTime = 0;
    impl_->cracks = CrackSet();
    impl_->velocity.clear();
    impl_->normal.clear();
    impl_->opening.clear();
    impl_->surface = MaterialSurface();
}

std::string CrackTracker::describeSettings() const {
    const TrackerOptions& s = impl_->settings;
    std::ostringstream os;
    os << "re-tile to " << s.retile.vertices << " vertices (seed " << s.retile.seed << "), cracks: ";
    if (s.cracks.tensileStrength > 0.0) os << "tensile strength " << s.cracks.tensileStrength << " Pa";
    else os << "toughness " << s.cracks.toughness;
    if (s.cracks.stressShadow > 0.0) os << ", stress shadow " << s.cracks.stressShadow << " m";
    if (s.cracks.tensileStrength > 0.0 && s.cracks.toughnessVariation > 0.0)
        os << ", its scatter " << s.cracks.toughnessVariation << " over " << cracks::strengthFieldSpacing(s.cracks)
           << " m (flaw spacing)";
    os << ", " << s.cracks.iterations << " iterations x " << s.cracks.splitsPerIteration
       << " splits, stress "
       << (s.cracks.stress.type == cracks::StressSource::Type::field ? "field " + s.cracks.stress.fieldName
                                                                     : std::string("from the dictionary"))
       << "; crack points lost beyond " << s.lostDistance << " edge lengths; cracks shut under compression heal after "
       << s.healTime << " s";
    return os.str();
}

namespace {

// Seconds per phase of a frame, for the log.
class PhaseClock {
public:
    explicit PhaseClock(FrameStatistics& stats) : stats_(stats), last_(std::chrono::steady_clock::now()) {}
    void lap(const char* phase) {
        const auto now = std::chrono::steady_clock::now();
        stats_.seconds.emplace_back(phase, std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }

private:
    FrameStatistics& stats_;
    std::chrono::steady_clock::time_point last_;
};

// Where the tracked crack points go on the new surface.
struct AdvectedCracks {
    RetileOptions retile;           // the frame's re-tiling with the crack points fixed
    std::vector<int> fixedOfPoint;  // fixed point of each crack point, -1 if lost
};

// One point of the previous frame moved with the surface velocity over dt (Heun's method)
// and projected onto the new surface; lost when it has no surface under it.
struct AdvectedPoint {
    Vec3 position;
    bool lost;
};
AdvectedPoint advectPoint(const Vec3& x, const Vec3& uOld, double dt, const SurfaceDistance& onSurface,
                          const TriangleMesh& surface, const std::string& velocityField, double lostDistance) {
    int t = -1;
    const Vec3 predicted = onSurface.closestPoint(x + dt * uOld, &t);
    const Vec3 uNew = sampleVector(surface, velocityField, t, predicted);
    const Vec3 moved = x + 0.5 * dt * (uOld + uNew);
    const Vec3 projected = onSurface.closestPoint(moved, &t);
    // Lost only where the surface is farther than the advection can be wrong: the
    // distance allowed grows by the Euler-Heun difference, the step's error estimate.
    const double advectionError = (moved - (x + dt * uOld)).norm();
    return {projected, (projected - moved).norm() > lostDistance + advectionError};
}

// 1. The crack points moved with the surface velocity from `from` to `time` and projected
// onto the new surface; those with no surface under them are lost.
AdvectedCracks advectCrackPoints(const CrackSet& cracks, const std::vector<Vec3>& velocity, double dt,
                                 const TriangleMesh& surface, const SurfaceDistance& onSurface,
                                 const TrackerOptions& s, double lostDistance, FrameStatistics& stats) {
    AdvectedCracks advected{s.retile, std::vector<int>(cracks.points.size(), -1)};
    for (std::size_t i = 0; i < cracks.points.size(); ++i) {
        const AdvectedPoint p =
            advectPoint(cracks.points[i], velocity[i], dt, onSurface, surface, s.velocityField, lostDistance);
        if (p.lost) {
            ++stats.lostPoints;
            continue;
        }
        advected.fixedOfPoint[i] = int(advected.retile.fixedPoints.size());
        advected.retile.fixedPoints.push_back(p.position);
    }
    for (const CrackSet::Edge& e : cracks.edges) {
        const int a = advected.fixedOfPoint[e.a], b = advected.fixedOfPoint[e.b];
        if (a >= 0 && b >= 0) advected.retile.fixedEdges.push_back({a, b});
    }
    return advected;
}

// The previous frame's surface moved with the flow onto the new one as the crack points are
// (advectPoint, over the frame interval dt), its vertices with their reference positions
// (point field kReferencePositionField); a triangle with a lost corner is left out.
TriangleMesh advectMaterialSurface(const MaterialSurface& previous, double dt, const TriangleMesh& surface,
                                   const SurfaceDistance& onSurface, const TrackerOptions& s, double lostDistance) {
    TriangleMesh moved;
    if (previous.triangles.empty()) return moved;
    std::vector<char> lost(previous.points.size(), 0);
    moved.points.resize(previous.points.size());
    for (std::size_t i = 0; i < previous.points.size(); ++i) {
        const AdvectedPoint p =
            advectPoint(previous.points[i], previous.velocity[i], dt, onSurface, surface, s.velocityField, lostDistance);
        moved.points[i] = p.position;
        lost[i] = p.lost;
    }
    for (const Triangle& t : previous.triangles)
        if (!lost[t[0]] && !lost[t[1]] && !lost[t[2]]) moved.triangles.push_back(t);
    if (moved.triangles.empty()) return TriangleMesh();
    Field reference = makeField(FieldKind::vector, previous.reference.size());
    for (std::size_t i = 0; i < previous.reference.size(); ++i)
        for (int k = 0; k < 3; ++k) reference.values[3 * i + k] = previous.reference[i][k];
    moved.pointData[cracks::kReferencePositionField] = std::move(reference);
    return moved;
}

// The reference position of every vertex of the re-tiled surface: at the closest point p of
// the moved previous surface within `reach`, X = X(p) + (x - p) (X interpolated on p's
// triangle, continued with the identity, so that a rigid motion carries it exactly and a
// still surface keeps X = x); X = x where there is no previous surface nearby.
Field referencePositions(const TriangleMesh& retiled, const TriangleMesh& previous, double reach) {
    Field field = makeField(FieldKind::vector, retiled.points.size());
    std::unique_ptr<SurfaceDistance> onPrevious;
    if (!previous.triangles.empty()) onPrevious = std::make_unique<SurfaceDistance>(previous);
    for (std::size_t i = 0; i < retiled.points.size(); ++i) {
        const Vec3& x = retiled.points[i];
        Vec3 X = x;
        if (onPrevious) {
            int t = -1;
            const Vec3 p = onPrevious->closestPoint(x, &t);
            if (t >= 0 && (p - x).norm() <= reach)
                X = sampleVector(previous, cracks::kReferencePositionField, t, p) + (x - p);
        }
        for (int k = 0; k < 3; ++k) field.values[3 * i + k] = X[k];
    }
    return field;
}

// The re-tiled surface of a frame as the material the next frame carries on.
MaterialSurface materialSurface(const TriangleMesh& retiled, const std::string& velocityField) {
    MaterialSurface m;
    m.points = retiled.points;
    m.triangles = retiled.triangles;
    // A vector point field of the surface, or `fallback` where it has none of that size
    auto pointVectors = [&](const std::string& name, bool needsVectorKind, const std::vector<Vec3>& fallback) {
        const auto f = retiled.pointData.find(name);
        if (f == retiled.pointData.end() || (needsVectorKind && f->second.kind != FieldKind::vector) ||
            f->second.values.size() != 3 * m.points.size())
            return fallback;
        std::vector<Vec3> values(m.points.size());
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = Vec3(f->second.values[3 * i], f->second.values[3 * i + 1], f->second.values[3 * i + 2]);
        return values;
    };
    m.velocity = pointVectors(velocityField, true, std::vector<Vec3>(m.points.size(), Vec3::Zero()));
    m.reference = pointVectors(cracks::kReferencePositionField, false, m.points);
    return m;
}

// The tracked crack set on the re-tiled mesh: points numbered as they are first used,
// crack edges kept where the mesh has them, else run along a short path of mesh edges.
class ReopenedCracks {
public:
    ReopenedCracks(const CrackSet& tracked, const RetileResult& retiled, const std::vector<int>& fixedOfPoint)
        : tracked_(tracked), retiled_(retiled), fixedOfPoint_(fixedOfPoint),
          reopenPoint_(tracked.points.size(), -1), meshPoint_(retiled.mesh.points.size(), -1) {}

    CrackSet build(FrameStatistics& stats) {
        const EdgeTable edges = buildEdgeTable(retiled_.mesh);
        const std::vector<std::vector<int>> neighbours = vertexNeighbours(edges, int(retiled_.mesh.points.size()));
        for (const CrackSet::Edge& e : tracked_.edges) {
            const int va = vertexOf(e.a), vb = vertexOf(e.b);
            if (va < 0 || vb < 0 || va == vb) continue;
            const double edgeLength = (tracked_.points[e.b] - tracked_.points[e.a]).norm();
            if (edges.find(va, vb) >= 0) {
                stats.keptLength += edgeLength;
                set_.edges.push_back({pointOf(e.a), pointOf(e.b), e.crackId});
                continue;
            }
            // Neither an edge nor restorable by one flip: follow the mesh edges close to it.
            const std::vector<int> path = edgePathAlong(retiled_.mesh, neighbours, va, vb);
            if (path.empty()) {
                ++stats.missingEdges;
                continue;
            }
            ++stats.reroutedEdges;
            stats.keptLength += edgeLength;
            for (std::size_t k = 0; k + 1 < path.size(); ++k) {
                const int pa = k == 0 ? pointOf(e.a) : pointOfVertex(path[k]);
                const int pb = k + 2 == path.size() ? pointOf(e.b) : pointOfVertex(path[k + 1]);
                set_.edges.push_back({pa, pb, e.crackId});
            }
        }
        for (const CrackSet::Tip& tip : tracked_.tips)
            if (vertexOf(tip.point) >= 0) set_.tips.push_back({pointOf(tip.point), tip.crackId, tip.boost});
        return set_;
    }

private:
    int vertexOf(int crackPoint) const {
        const int f = fixedOfPoint_[crackPoint];
        return f >= 0 ? retiled_.fixedVertex[f] : -1;
    }
    int pointOf(int crackPoint) {
        if (reopenPoint_[crackPoint] < 0) {
            reopenPoint_[crackPoint] = int(set_.points.size());
            set_.points.push_back(retiled_.mesh.points[vertexOf(crackPoint)]);
        }
        return reopenPoint_[crackPoint];
    }
    int pointOfVertex(int v) {  // an extra vertex of a path
        if (meshPoint_[v] < 0) {
            meshPoint_[v] = int(set_.points.size());
            set_.points.push_back(retiled_.mesh.points[v]);
        }
        return meshPoint_[v];
    }

    const CrackSet& tracked_;
    const RetileResult& retiled_;
    const std::vector<int>& fixedOfPoint_;
    std::vector<int> reopenPoint_, meshPoint_;
    CrackSet set_;
};

}  // namespace

namespace {

// The opening of the tracked crack points by the position of the re-tiled vertex each became.
std::map<PointKey, CrackOpening> carriedOpening(const std::vector<CrackOpening>& opening, const RetileResult& retiled,
                                                const std::vector<int>& fixedOfPoint) {
    std::map<PointKey, CrackOpening> carried;
    for (std::size_t i = 0; i < fixedOfPoint.size() && i < opening.size(); ++i)
        if (fixedOfPoint[i] >= 0)
            carried.emplace(pointKey(retiled.mesh.points[std::size_t(retiled.fixedVertex[std::size_t(fixedOfPoint[i])])]),
                            opening[i]);
    return carried;
}

// The opening of the new frame's crack points on the re-tiled surface (crackOpening.hpp).
std::vector<CrackOpening> openingOf(const CrackSet& cracks, const std::vector<Vec3>& surfaceNormal,
                                    const TriangleMesh& retiled, const std::string& velocityField, double lipDistance,
                                    const std::map<PointKey, CrackOpening>& carried, double dt) {
    if (cracks.points.empty()) return {};
    const SurfaceDistance onRetiled(retiled);
    return updateOpening(cracks, crackNormalsInSurface(cracks, surfaceNormal), retiled, onRetiled, velocityField,
                         lipDistance, carried, dt);
}

// The width at every point of the cut mesh (its crack point's, 0 away from the cracks).
std::vector<double> cutPointWidths(const cracks::CrackSurface& cut, const CrackSet& cracks,
                                   const std::vector<CrackOpening>& opening) {
    std::map<PointKey, double> width;
    for (std::size_t i = 0; i < cracks.points.size(); ++i) width.emplace(pointKey(cracks.points[i]), opening[i].width);
    std::vector<double> w(cut.points().size(), 0.0);
    for (std::size_t v = 0; v < w.size(); ++v) {
        const auto it = width.find(pointKey(cut.points()[v]));
        if (it != width.end()) w[v] = it->second;
    }
    return w;
}

// The frame's cut surface, its lips apart by the cracks' width (and openWidth), and cracks,
// and the network's junctions and polygons in its statistics.
void outputFrame(const cracks::CrackSurface& cut, const CrackSet& cracks, const std::vector<CrackOpening>& opening,
                 double openWidth, Frame& frame) {
    cracks::CrackOutputOptions options;
    options.openWidth = openWidth;
    options.pointWidth = cutPointWidths(cut, cracks, opening);
    TriangleMesh output = cracks::crackOutputMesh(cut, options);
    // Each node's share of the toughness variation (a field of its material point in
    // physical units).
    Field factor = makeField(FieldKind::scalar, output.points.size());
    for (std::size_t v = 0; v < output.points.size(); ++v) factor.values[v] = cut.toughnessFactor(int(v));
    output.pointData["toughnessFactor"] = std::move(factor);
    if (!output.lines.empty()) {
        const cracks::CrackNetworkStatistics network = cracks::crackStatistics(output);
        FrameStatistics& stats = frame.statistics;
        stats.tJunctions = network.tJunctions;
        stats.yJunctions = network.yJunctions;
        stats.otherJunctions = network.otherJunctions;
        stats.polygons = int(network.polygonSides.size());
        stats.meanSides = network.meanSides;
    }
    frame.surface = surfacePart(output);
    frame.cracks = crackPart(output);
    // The material's fields belong to the surface, not to the crack lines.
    frame.cracks.pointData.erase(cracks::kReferencePositionField);
    frame.cracks.pointData.erase("toughnessFactor");
}

// The length-weighted mean and the largest width of the crack edges.
void widthStatistics(const CrackSet& cracks, const std::vector<CrackOpening>& opening, FrameStatistics& stats) {
    double length = 0, sum = 0;
    stats.maxWidth = 0;
    for (const CrackSet::Edge& e : cracks.edges) {
        const double l = (cracks.points[std::size_t(e.b)] - cracks.points[std::size_t(e.a)]).norm();
        const double w = 0.5 * (opening[std::size_t(e.a)].width + opening[std::size_t(e.b)].width);
        length += l;
        sum += l * w;
        stats.maxWidth = std::max(stats.maxWidth, w);
    }
    stats.meanWidth = length > 0 ? sum / length : 0.0;
}

}  // namespace

void CrackTracker::dropAllCracks(double time) {
    Impl& m = *impl_;
    m.cracks = CrackSet();
    m.velocity.clear();
    m.normal.clear();
    m.opening.clear();
    m.surface = MaterialSurface();
    m.hasState = true;
    m.time = m.advectedTime = time;
}

void CrackTracker::keepState(const cracks::CrackSurface& cut, const TriangleMesh& retiled, double time) {
    Impl& m = *impl_;
    m.cracks = cut.crackSet();
    m.velocity.assign(m.cracks.points.size(), Vec3::Zero());
    m.normal.assign(m.cracks.points.size(), Vec3::Zero());
    if (!m.cracks.points.empty()) {
        const SurfaceDistance onRetiled(retiled);
        for (std::size_t i = 0; i < m.cracks.points.size(); ++i) {
            int t = -1;
            const Vec3 p = onRetiled.closestPoint(m.cracks.points[i], &t);
            m.velocity[i] = sampleVector(retiled, m.settings.velocityField, t, p);
            if (t >= 0) m.normal[i] = triangleNormal(retiled, t);
        }
    }
    m.surface = materialSurface(retiled, m.settings.velocityField);
    m.hasState = true;
    m.time = m.advectedTime = time;
}

Frame CrackTracker::advance(const TriangleMesh& surface, double time) {
    Impl& m = *impl_;
    const TrackerOptions& s = m.settings;
    Frame frame;
    FrameStatistics& stats = frame.statistics;
    stats.time = time;
    PhaseClock clock(stats);

    if (m.hasState && !(time > m.time))
        throw TrackerError("frame time " + std::to_string(time) + " is not after the previous frame's (" +
                           std::to_string(m.time) + ")");
    stats.previousLength = m.hasState ? crackSetLength(m.cracks) : 0.0;
    stats.trackedPoints = m.hasState ? int(m.cracks.points.size()) : 0;
    stats.recall = stats.precision = std::numeric_limits<double>::quiet_NaN();
    if (surface.empty()) {
        stats.lostPoints = stats.trackedPoints;
        dropAllCracks(time);
        return frame;
    }
    stats.expectedEdgeLength = expectedEdgeLength(surfaceArea(surface), s.retile.vertices);
    // The previous cracks as line cells with their velocity, for matchCrackLength below
    const TriangleMesh previousLines = m.hasState ? crackLines(m.cracks, m.velocity) : TriangleMesh{};
    const bool hadState = m.hasState;
    const double previousTime = m.advectedTime;
    const double frameDt = m.hasState ? time - m.time : 0.0;

    // 1. Advect the crack points and project them onto the new surface; the previous
    // surface with its material points the same way, over the frame interval.
    const double dt = m.hasState ? time - m.advectedTime : 0.0;
    const double lostDistance = s.lostDistance * stats.expectedEdgeLength;
    const SurfaceDistance onSurface(surface);
    const AdvectedCracks advected =
        advectCrackPoints(m.cracks, m.velocity, dt, surface, onSurface, s, lostDistance, stats);
    const TriangleMesh previousSurface = advectMaterialSurface(m.surface, frameDt, surface, onSurface, s, lostDistance);
    clock.lap("advect");

    // 2. Re-tile with the crack points fixed; lost crack edges restored by flips. Each
    // vertex takes its material point's reference position from the previous surface.
    RetileResult retiled = retileSurface(surface, advected.retile);
    stats.vertices = int(retiled.mesh.points.size());
    stats.restoredEdges = retiled.restoredFixedEdges;
    retiled.mesh.pointData[cracks::kReferencePositionField] =
        referencePositions(retiled.mesh, previousSurface, lostDistance);
    clock.lap("retile");

    // 3. Reopen the tracked cracks, at the vertices the fixed points became.
    cracks::CrackSurface cut(retiled.mesh, s.cracks);
    if (!m.cracks.edges.empty()) {
        const CrackSet reopen = ReopenedCracks(m.cracks, retiled, advected.fixedOfPoint).build(stats);
        cut.applyCrackSet(reopen, 1e-9 * boundingBoxDiagonal(retiled.mesh));
    }
    clock.lap("reopen");

    // 4. Grow with this frame's stress.
    cut.run();
    stats.splits = cut.statistics().splits;
    clock.lap("grow");

    // The state for the next frame: the crack set, the velocity at its points and their
    // opening, integrated over the frame; cracks shut under compression long enough heal.
    const std::map<PointKey, CrackOpening> carried = carriedOpening(m.opening, retiled, advected.fixedOfPoint);
    keepState(cut, retiled.mesh, time);
    m.opening = openingOf(m.cracks, m.normal, retiled.mesh, s.velocityField, stats.expectedEdgeLength, carried, frameDt);
    widthStatistics(m.cracks, m.opening, stats);

    outputFrame(cut, m.cracks, m.opening, s.cracks.openWidth, frame);
    stats.triangles = int(frame.surface.triangles.size());
    stats.cracks = cut.crackCount();

    stats.healedEdges = healClosedCracks(m.cracks, m.opening, {&m.velocity, &m.normal}, s.healTime);
    stats.crackLength = crackSetLength(m.cracks);
    if (hadState) {
        const CrackLengthMatch match =
            matchCrackLength(previousLines, frame.cracks, time - previousTime, 2 * stats.expectedEdgeLength);
        stats.recall = match.recall;
        stats.precision = match.precision;
    }
    clock.lap("output");
    return frame;
}

// State file:
//   crevasseCrackTracker 3
//   time T              of the frame
//   advectedTime T      of the crack points' positions (moveCrackPoints)
//   velocities N        then N lines "ux uy uz", one per crack point
//   normals N           then N lines "nx ny nz": the surface normal there
//   openings N          then N lines "width lipDistance rate closedTime" (CrackOpening)
//   surface P T         then P lines "x y z ux uy uz Xx Xy Xz" (the re-tiled surface's
//                       points: position, velocity, reference position) and T lines "a b c"
//   crackSet            the rest is the crack set (crevasse/cracks/output.hpp)
// Version 1 files (before openings) load with every crack shut; version 1 and 2 files
// (before the surface) with no surface: the next frame's material points start at X = x.
void CrackTracker::saveState(const std::string& path) const {
    const Impl& m = *impl_;
    std::ostringstream os;
    os << std::setprecision(17);
    os << "crevasseCrackTracker 3\n";
    os << "time " << m.time << "\n";
    os << "advectedTime " << m.advectedTime << "\n";
    os << "velocities " << m.velocity.size() << "\n";
    for (const Vec3& u : m.velocity) os << u.x() << ' ' << u.y() << ' ' << u.z() << "\n";
    const std::vector<Vec3> normals = crackNormals();
    os << "normals " << normals.size() << "\n";
    for (const Vec3& n : normals) os << n.x() << ' ' << n.y() << ' ' << n.z() << "\n";
    const std::vector<CrackOpening> opening =
        m.opening.size() == m.cracks.points.size() ? m.opening : std::vector<CrackOpening>(m.cracks.points.size());
    os << "openings " << opening.size() << "\n";
    for (const CrackOpening& o : opening)
        os << o.width << ' ' << o.lipDistance << ' ' << o.rate << ' ' << o.closedTime << "\n";
    const MaterialSurface& surface = m.surface;
    os << "surface " << surface.points.size() << ' ' << surface.triangles.size() << "\n";
    for (std::size_t i = 0; i < surface.points.size(); ++i) {
        const Vec3 &x = surface.points[i], &u = surface.velocity[i], &X = surface.reference[i];
        os << x.x() << ' ' << x.y() << ' ' << x.z() << ' ' << u.x() << ' ' << u.y() << ' ' << u.z() << ' ' << X.x()
           << ' ' << X.y() << ' ' << X.z() << "\n";
    }
    for (const Triangle& t : surface.triangles) os << t[0] << ' ' << t[1] << ' ' << t[2] << "\n";
    os << "crackSet\n" << cracks::formatCrackSet(m.cracks);
    try {
        writeFileAtomically(path, os.str());
    } catch (const FileIOError& e) {
        throw TrackerError(std::string(e.what()) + " (crack state)");
    }
}

void CrackTracker::loadState(const std::string& path) {
    std::string text;
    try {
        text = readFileBytes(path);
    } catch (const FileIOError& e) {
        throw TrackerError(std::string(e.what()) + " (crack state)");
    }
    TrackerState state = parseTrackerState(text, path);
    impl_->cracks = std::move(state.cracks);
    impl_->velocity = std::move(state.velocity);
    impl_->normal = std::move(state.normal);
    impl_->opening = std::move(state.opening);
    impl_->surface = std::move(state.surface);
    impl_->time = state.time;
    impl_->advectedTime = state.advectedTime;
    impl_->hasState = true;
}

namespace {

// Sample points (8 per edge) of line cells and the length each stands for.
void sampleLines(const std::vector<Vec3>& points, const std::vector<Segment>& lines, std::vector<Vec3>& samples,
                 std::vector<double>& weights) {
    const int perEdge = 8;
    for (const Segment& l : lines) {
        const Vec3 &a = points[l[0]], &b = points[l[1]];
        for (int k = 0; k < perEdge; ++k) {
            samples.push_back(a + (k + 0.5) / perEdge * (b - a));
            weights.push_back((b - a).norm() / perEdge);
        }
    }
}

// The fraction of the sampled length within `distance` of `segments`; NaN for no length.
double fractionNear(const std::vector<Vec3>& samples, const std::vector<double>& weights,
                    const std::vector<std::array<Vec3, 2>>& segments, double distance, double& total) {
    total = 0;
    double near = 0;
    const std::vector<double> d = segments.empty()
                                      ? std::vector<double>(samples.size(), std::numeric_limits<double>::infinity())
                                      : cracks::distanceToSegments(samples, segments);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        total += weights[i];
        if (d[i] <= distance) near += weights[i];
    }
    return total > 0 ? near / total : std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::array<Vec3, 2>> lineSegments(const std::vector<Vec3>& points, const std::vector<Segment>& lines) {
    std::vector<std::array<Vec3, 2>> segments;
    segments.reserve(lines.size());
    for (const Segment& l : lines) segments.push_back({points[l[0]], points[l[1]]});
    return segments;
}

}  // namespace

CrackLengthMatch matchCrackLength(const TriangleMesh& previous, const TriangleMesh& next, double dt, double distance) {
    std::vector<Vec3> moved = previous.points;
    const auto u = previous.pointData.find("U");
    if (u != previous.pointData.end() && u->second.kind == FieldKind::vector)
        for (std::size_t i = 0; i < moved.size(); ++i)
            moved[i] += dt * Vec3(u->second.values[3 * i], u->second.values[3 * i + 1], u->second.values[3 * i + 2]);
    CrackLengthMatch match;
    std::vector<Vec3> samples;
    std::vector<double> weights;
    sampleLines(moved, previous.lines, samples, weights);
    match.recall = fractionNear(samples, weights, lineSegments(next.points, next.lines), distance, match.previousLength);
    samples.clear();
    weights.clear();
    sampleLines(next.points, next.lines, samples, weights);
    match.precision = fractionNear(samples, weights, lineSegments(moved, previous.lines), distance, match.nextLength);
    return match;
}

}  // namespace crevasse::tracking
