#include "crevasse/cracks/crackSurface.hpp"

#include "crackSplit.hpp"
#include "crackSurfaceDetail.hpp"
#include "crevasse/surface/validate.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>

namespace crevasse::cracks {

using namespace detail;

// ---------------------------------------------------------------------------------------
// Set-up

CrackSurface::CrackSurface(const TriangleMesh& input, const CrackParameters& params) : params_(params) {
    validate(params_);
    validateInput(input);

    mesh_ = EditableMesh(input);
    const int nP = int(mesh_.points.size()), nT = int(mesh_.triangles.size());
    origin_.resize(nP);
    std::iota(origin_.begin(), origin_.end(), 0);
    version_.assign(nP, 0);
    parent_.resize(nT);
    std::iota(parent_.begin(), parent_.end(), 0);
    for (const auto& [name, field] : input.pointData) {
        if (field.values.size() != std::size_t(nP) * field.components()) continue;
        pointFields_.names.push_back(name);
        pointFields_.kinds.push_back(field.kind);
        pointFields_.values.push_back(field.values);
    }
    for (const auto& [name, field] : input.triangleData)
        if (field.values.size() == std::size_t(nT) * field.components()) inputFields_.triangleData[name] = field;
    stress_ = CrackStress(mesh_, input, params_);
}

CrackSplit CrackSurface::editor() {
    return CrackSplit(mesh_, origin_, parent_, pointFields_, registry_, stress_, params_);
}

void CrackSurface::validateInput(const TriangleMesh& mesh) const {
    using Kind = MeshDefect::Kind;
    // Tiny triangles are fine (the clamp is there for them); zero area has no frame.
    auto noFrame = [&](int t) {
        const Triangle& tri = mesh.triangles[t];
        const ElementFrame frame = makeFrame({mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]});
        return !(frame.area > 0.0) || !barycentricMatrix(frame.local).allFinite();
    };
    const auto defect = validateMesh(mesh, noFrame);
    if (!defect) return;
    const MeshDefect& d = *defect;
    const std::string edge = "edge (" + std::to_string(d.edge.a) + ", " + std::to_string(d.edge.b) + ")";
    const std::string broken = "broken mesh: ";
    switch (d.kind) {
    case Kind::noTriangles: throw CrackInputError(broken + "it has no triangles");
    case Kind::nonFinitePoint: throw CrackInputError(broken + elementName("point", d.point) + " is not finite");
    case Kind::pointOutOfRange:
        throw CrackInputError(broken + elementName("triangle", d.triangle) + " refers to point " +
                              std::to_string(d.point) + " of " + std::to_string(mesh.points.size()));
    case Kind::repeatedPoint: throw CrackInputError(broken + elementName("triangle", d.triangle) + " repeats a corner");
    case Kind::degenerate:
        throw CrackInputError(broken + elementName("triangle", d.triangle) + " is degenerate (zero area)");
    case Kind::nonManifoldEdge:
        throw CrackInputError(broken + edge + " is shared by " + std::to_string(d.triangles.size()) +
                              " triangles (non-manifold)");
    case Kind::inconsistentEdge:
        throw CrackInputError(broken + "triangles " + std::to_string(d.triangles[0]) + " and " +
                              std::to_string(d.triangles[1]) + " are oriented inconsistently across " + edge);
    case Kind::nonManifoldVertex:
        throw CrackInputError(broken + elementName("point", d.point) +
                              " joins separate fans of triangles (non-manifold vertex)");
    }
}


// ---------------------------------------------------------------------------------------
// Iteration

void CrackSurface::run() {
    // An iteration that neither splits nor refines nor changes a stress leaves the state as it
    // found it; every later one would do the same again: stop (the result is the same). With a
    // tensile strength, iterations is a maximum: stop at the first iteration that splits nothing.
    const bool physicalUnits = params_.tensileStrength > 0.0;
    for (int i = 0; i < params_.iterations; ++i) {
        const int splitsBefore = stats_.splits;
        const std::size_t pointsBefore = mesh_.points.size(), trianglesBefore = mesh_.triangles.size();
        const std::vector<Vec3> stressBefore = stress_.elementStresses();
        iterate();
        if (physicalUnits && stats_.splits == splitsBefore) break;
        if (stats_.splits == splitsBefore && mesh_.points.size() == pointsBefore && mesh_.triangles.size() == trianglesBefore &&
            stress_.elementStresses() == stressBefore)
            break;
    }
    stress_.flushShadows(mesh_, registry_, true, nullptr);
}

void CrackSurface::flushArrestedTips() {
    // Tips left from the last iteration that no longer fail cast their crack's shadow first.
    std::vector<int> arrestedTips;
    for (const auto& p : stress_.pendingShadows())
        if (const PrincipalValue pv = largestEigen(separationTensor(p[0])); !(pv.value > threshold(p[0], pv.direction)))
            arrestedTips.push_back(p[0]);
    for (int w : arrestedTips) stress_.flushTip(mesh_, w, nullptr);
}

std::priority_queue<CrackSurface::QueueEntry> CrackSurface::candidateQueue(const std::vector<Mat3>& zeta) {
    std::priority_queue<QueueEntry> queue;
    int candidates = 0;
    for (int v = 0; v < int(mesh_.points.size()); ++v) {
        // A node fails only with at least two incident triangles.
        if (mesh_.pointTriangles[v].size() < 2) continue;
        const double bound = largestEigenBound(zeta[v]);
        if (bound <= stress_.toughness(v)) continue;
        queue.push({priority(v, bound, stress_.toughness(v)), v, version_[v], queueRank(v)});
        ++candidates;
    }
    stats_.lastFailingNodes = candidates;
    stats_.maxFailingNodes = std::max(stats_.maxFailingNodes, candidates);
    return queue;
}

void CrackSurface::iterate() {
    // The queue holds exact values of v+ and, for nodes not evaluated yet, upper bounds
    // (Gershgorin): a bound at the top is replaced by the exact value, so the node split is
    // always the one with the largest v+ while most nodes never need an eigen-solve.
    flushArrestedTips();
    std::vector<Mat3>& zeta = zetaScratch_;
    stress_.computeAllSeparation(mesh_, registry_, zeta);
    std::priority_queue<QueueEntry> queue = candidateQueue(zeta);
    std::vector<char> exact(mesh_.points.size(), 0);
    std::vector<char> gaveUp(mesh_.points.size(), 0);
    std::vector<int> touched;
    int splits = 0;
    while (splits < params_.splitsPerIteration && !queue.empty()) {
        const QueueEntry e = queue.top();
        queue.pop();
        if (e.version != version_[e.vertex] || gaveUp[e.vertex]) continue;
        if (!exact[e.vertex]) {
            // Still holds the iteration's tensor (its version is unchanged).
            const PrincipalValue pv = largestEigen(zeta[e.vertex]);
            exact[e.vertex] = 1;
            const double tau = threshold(e.vertex, pv.direction);
            if (pv.value > tau) queue.push({priority(e.vertex, pv.value, tau), e.vertex, version_[e.vertex], queueRank(e.vertex)});
            continue;
        }
        const PrincipalValue pv = largestEigen(separationTensor(e.vertex));
        if (!(pv.value > threshold(e.vertex, pv.direction))) continue;
        touched.clear();
        const bool split = editor().splitNode(e.vertex, pv, touched);
        if (split) {
            ++splits;
            ++stats_.splits;
        } else {
            ++stats_.failedSplits;
        }
        // Re-evaluate every vertex the attempt touched (a failed attempt may still have
        // refined the mesh), with the new topology and tip boosts.
        std::sort(touched.begin(), touched.end());
        touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
        gaveUp.resize(mesh_.points.size(), 0);
        exact.resize(mesh_.points.size(), 0);
        version_.resize(mesh_.points.size(), 0);
        std::vector<int> arrested;  // tips that no longer fail: their crack's shadow falls now
        auto reevaluate = [&](const std::vector<int>& nodes) {
            for (int w : nodes) {
                ++version_[w];
                gaveUp[w] = 0;
                exact[w] = 1;
                if (mesh_.pointTriangles[w].size() < 2) continue;
                const Mat3 z = separationTensor(w);
                const PrincipalValue p = largestEigenBound(z) <= stress_.toughness(w) ? PrincipalValue{} : largestEigen(z);
                const double tau = threshold(w, p.direction);
                if (p.value > tau) queue.push({priority(w, p.value, tau), w, version_[w], queueRank(w)});
                else if (queueRank(w)) arrested.push_back(w);
            }
        };
        reevaluate(touched);
        if (!split && queueRank(e.vertex)) arrested.push_back(e.vertex);
        if (!arrested.empty()) {
            std::vector<int> shadowed;
            for (int w : arrested) stress_.flushTip(mesh_, w, &shadowed);
            std::sort(shadowed.begin(), shadowed.end());
            shadowed.erase(std::unique(shadowed.begin(), shadowed.end()), shadowed.end());
            reevaluate(shadowed);
        }
        if (!split) gaveUp[e.vertex] = 1;
    }
    relax(params_.relaxationSteps);
    ++stats_.iterations;
}

// ---------------------------------------------------------------------------------------
// Crack sets

CrackSet CrackSurface::crackSet() const { return registry_.crackSet(mesh_.points, origin_); }

int CrackSurface::applyCrackSet(const CrackSet& cracks, double tolerance) {
    if (tolerance < 0) {
        Vec3 mn = Vec3::Constant(1e300), mx = Vec3::Constant(-1e300);
        for (const Vec3& p : mesh_.points) { mn = mn.cwiseMin(p); mx = mx.cwiseMax(p); }
        tolerance = 1e-9 * std::max((mx - mn).norm(), 1e-300);
    }
    const std::vector<std::vector<int>> matches = matchCrackPoints(mesh_.points, cracks.points, tolerance);
    std::map<int, int> idMap;  // crack id in the set -> raw id here
    auto rawId = [&](int setId) { return registry_.rawIdFor(idMap, setId); };
    int missing = 0;
    std::set<int> endpoints;
    for (const CrackSet::Edge& e : cracks.edges) {
        bool found = false;
        if (e.a >= 0 && e.b >= 0 && e.a < int(matches.size()) && e.b < int(matches.size()))
            for (int va : matches[e.a])
                for (int vb : matches[e.b])
                    if (va != vb && mesh_.edgeTriangleCount(va, vb) > 0) {
                        registry_.edges[EdgeKey(va, vb)] = rawId(e.crackId);
                        endpoints.insert(va);
                        endpoints.insert(vb);
                        found = true;
                    }
        if (!found) ++missing;
    }
    missing += openMarkedEdges(endpoints);
    for (const CrackSet::Tip& tip : cracks.tips) {
        if (tip.point < 0 || tip.point >= int(matches.size())) continue;
        for (int v : matches[tip.point]) {
            bool single = true;
            for (int w : matches[tip.point]) single = single && (w == v || mesh_.pointTriangles[w].empty());
            if (!single || mesh_.pointTriangles[v].empty()) continue;
            registry_.tips[v] = {tip.boost, rawId(tip.crackId)};
        }
    }
    version_.resize(mesh_.points.size(), 0);
    stress_.shadowAllCrackEdges(mesh_, registry_, origin_);
    return missing;
}

int CrackSurface::openMarkedEdges(const std::set<int>& endpoints) {
    std::vector<int> touched;
    CrackSplit split = editor();
    for (int v : endpoints) split.separateVertex(v, touched);
    // Edges still between two triangles could not be opened.
    std::vector<EdgeKey> interior;
    for (const auto& [key, id] : registry_.edges)
        if (mesh_.edgeTriangleCount(key.a, key.b) >= 2) interior.push_back(key);
    std::sort(interior.begin(), interior.end());
    std::set<std::pair<int, int>> lostPairs;
    for (const EdgeKey& key : interior) {
        registry_.edges.erase(key);
        const int a = origin_[key.a], b = origin_[key.b];
        lostPairs.insert({std::min(a, b), std::max(a, b)});
    }
    version_.resize(mesh_.points.size(), 0);
    return int(lostPairs.size());
}

int CrackSurface::applyCrackEdges(const std::vector<CrackEdge>& edges) {
    std::map<int, int> idMap;  // given crack id -> raw id here
    int missing = 0;
    std::set<int> endpoints;
    for (const CrackEdge& e : edges) {
        const bool valid = e.a >= 0 && e.b >= 0 && e.a < pointCount() && e.b < pointCount() && e.a != e.b;
        if (!valid || mesh_.edgeTriangleCount(e.a, e.b) == 0) {
            ++missing;
            continue;
        }
        registry_.edges[EdgeKey(e.a, e.b)] = registry_.rawIdFor(idMap, e.crackId);
        endpoints.insert(e.a);
        endpoints.insert(e.b);
    }
    missing += openMarkedEdges(endpoints);
    stress_.shadowAllCrackEdges(mesh_, registry_, origin_);
    return missing;
}

// ---------------------------------------------------------------------------------------
// Output

TriangleMesh CrackSurface::cutMesh() const {
    TriangleMesh mesh;
    mesh.points = mesh_.points;
    mesh.triangles = mesh_.triangles;
    for (std::size_t f = 0; f < pointFields_.names.size(); ++f) {
        Field field;
        field.kind = pointFields_.kinds[f];
        field.values = pointFields_.values[f];
        mesh.pointData[pointFields_.names[f]] = std::move(field);
    }
    for (const auto& [name, source] : inputFields_.triangleData) {
        const int n = source.components();
        Field field = makeField(source.kind, mesh_.triangles.size());
        for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
            for (int k = 0; k < n; ++k) field.values[t * n + k] = source.values[std::size_t(parent_[t]) * n + k];
        mesh.triangleData[name] = std::move(field);
    }
    return mesh;
}

}  // namespace crevasse::cracks
