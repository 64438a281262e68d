// The mesh editing of a crack split (crackSplit.hpp, thesis 3.3.2): fans, the cut of a
// fracture plane against a node's link, edge insertion, vertex separation and the vertex
// split; and the point fields carried along.
#include "crackSplit.hpp"

#include "crackSurfaceDetail.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace crevasse::cracks {

using namespace detail;

void CarriedPointFields::appendInterpolated(int a, int b, double lambda) {
    for (std::size_t f = 0; f < values.size(); ++f) {
        std::vector<double>& v = values[f];
        const int n = componentCount(kinds[f]);
        for (int k = 0; k < n; ++k) v.push_back((1.0 - lambda) * v[std::size_t(a) * n + k] + lambda * v[std::size_t(b) * n + k]);
    }
}

void CarriedPointFields::appendCopy(int v) {
    for (std::size_t f = 0; f < values.size(); ++f) {
        std::vector<double>& x = values[f];
        const int n = componentCount(kinds[f]);
        for (int k = 0; k < n; ++k) x.push_back(x[std::size_t(v) * n + k]);
    }
}

Vec3 CarriedPointFields::vectorAt(const std::string& name, int v, const Vec3& fallback) const {
    for (std::size_t f = 0; f < names.size(); ++f)
        if (names[f] == name && kinds[f] == FieldKind::vector) {
            const double* x = &values[f][std::size_t(v) * 3];
            return Vec3(x[0], x[1], x[2]);
        }
    return fallback;
}

CrackSplit::Fan CrackSplit::orderedFan(int v) const {
    Fan fan;
    const auto& ts = mesh_.pointTriangles[v];
    const int m = int(ts.size());
    if (m == 0) return fan;
    std::vector<int> a(m), b(m);
    for (int i = 0; i < m; ++i) {
        const Triangle& tri = mesh_.triangles[ts[i]];
        const int c = cornerOf(tri, v);
        a[i] = tri[(c + 1) % 3];
        b[i] = tri[(c + 2) % 3];
    }
    // An open fan starts at the triangle whose edge (v, a) has no triangle before it.
    int start = -1, starts = 0;
    for (int i = 0; i < m; ++i) {
        bool hasPrev = false;
        for (int j = 0; j < m; ++j) hasPrev = hasPrev || (j != i && b[j] == a[i]);
        if (!hasPrev) {
            ++starts;
            if (start < 0) start = i;
        }
    }
    if (starts > 1) return fan;
    fan.closed = starts == 0;
    if (fan.closed) start = int(std::min_element(ts.begin(), ts.end()) - ts.begin());
    std::vector<char> used(m, 0);
    int cur = start;
    fan.ring.push_back(a[cur]);
    while (true) {
        used[cur] = 1;
        fan.tris.push_back(ts[cur]);
        fan.ring.push_back(b[cur]);
        int nxt = -1;
        for (int j = 0; j < m; ++j)
            if (!used[j] && a[j] == b[cur]) nxt = j;
        if (nxt < 0) break;
        cur = nxt;
    }
    if (int(fan.tris.size()) != m) return fan;
    if (fan.closed) {
        if (fan.ring.back() != fan.ring.front()) return fan;
        fan.ring.pop_back();
    }
    fan.valid = true;
    return fan;
}

Vec3 CrackSplit::vertexNormal(const Fan& fan) const {
    Vec3 n = Vec3::Zero();
    for (int t : fan.tris) n += stress_.frame(t).area * stress_.frame(t).n;
    return n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ();
}

CrackSplit::Cut CrackSplit::findCut(int v, const Fan& fan, const Vec3& planeNormal, const Vec3& crackDir,
                                        double sideSign) const {
    const Vec3& P = mesh_.points[v];
    const int m = int(fan.tris.size());
    const int ringSize = int(fan.ring.size());
    double longest = 0.0;
    std::vector<double> s(ringSize);
    for (int j = 0; j < ringSize; ++j) {
        s[j] = planeNormal.dot(mesh_.points[fan.ring[j]] - P);
        longest = std::max(longest, (mesh_.points[fan.ring[j]] - P).norm());
    }
    const double eps = 1e-12 * longest;

    // Candidate crossings of the plane with the link; keep the one closest to the crack direction.
    const double minScore = std::cos(80.0 * kPi / 180.0);
    double bestScore = minScore;
    int bestVertex = -1, bestEdge = -1;
    double bestLambda = 0.0;
    for (int j = 0; j < ringSize; ++j) {
        if (std::abs(s[j]) > eps) continue;
        const Vec3 d = mesh_.points[fan.ring[j]] - P;
        if (!(d.norm() > 0)) continue;  // a spoke of zero length has no direction
        const double score = sideSign * crackDir.dot(d) / d.norm();
        if (score > bestScore) { bestScore = score; bestVertex = j; bestEdge = -1; }
    }
    for (int k = 0; k < m; ++k) {
        const int ja = k, jb = fan.closed ? (k + 1) % m : k + 1;
        if (!((s[ja] > eps && s[jb] < -eps) || (s[ja] < -eps && s[jb] > eps))) continue;
        const double lambda = s[ja] / (s[ja] - s[jb]);
        const Vec3 q = mesh_.points[fan.ring[ja]] + lambda * (mesh_.points[fan.ring[jb]] - mesh_.points[fan.ring[ja]]);
        const Vec3 d = q - P;
        if (!(d.norm() > 0)) continue;
        const double score = sideSign * crackDir.dot(d) / d.norm();
        if (score > bestScore) { bestScore = score; bestVertex = -1; bestEdge = k; bestLambda = lambda; }
    }

    auto boundarySpoke = [&](int j) { return !fan.closed && (j == 0 || j == ringSize - 1); };
    // Ending at ring vertex j: no cut if the spoke (v, ring[j]) is already a boundary.
    auto endAt = [&](int j) {
        Cut cut;
        if (boundarySpoke(j)) return cut;
        cut.exists = true;
        cut.vertex = fan.ring[j];
        return cut;
    };
    if (bestVertex >= 0) return endAt(bestVertex);
    if (bestEdge < 0) return Cut{};

    const int ja = bestEdge, jb = fan.closed ? (bestEdge + 1) % m : bestEdge + 1;
    const int a = fan.ring[ja], b = fan.ring[jb];
    const Vec3 q = mesh_.points[a] + bestLambda * (mesh_.points[b] - mesh_.points[a]);
    const double thetaA = angleBetween(q - P, mesh_.points[a] - P), thetaB = angleBetween(q - P, mesh_.points[b] - P);
    // A crossing on a boundary link edge ends at the nearer corner (the crack joins there).
    if (mesh_.edgeTriangleCount(a, b) < 2) return endAt(thetaA <= thetaB ? ja : jb);
    const double tolA = boundarySpoke(ja) ? params_.boundarySnapAngleDeg : params_.snapAngleDeg;
    const double tolB = boundarySpoke(jb) ? params_.boundarySnapAngleDeg : params_.snapAngleDeg;
    const bool snapA = thetaA < tolA || bestLambda < 0.02, snapB = thetaB < tolB || bestLambda > 0.98;
    if (snapA && (!snapB || thetaA <= thetaB)) return endAt(ja);
    if (snapB) return endAt(jb);
    // A crossing whose split would leave an element without a sound frame (the edge borders
    // a sliver) ends at the nearer corner instead.
    if (!splitIsSound(a, b, bestLambda)) return endAt(thetaA <= thetaB ? ja : jb);
    Cut cut;
    cut.exists = true;
    cut.edgeA = a;
    cut.edgeB = b;
    cut.lambda = bestLambda;
    return cut;
}

bool CrackSplit::splitIsSound(int a, int b, double lambda) const {
    const Vec3 q = (1.0 - lambda) * mesh_.points[a] + lambda * mesh_.points[b];
    for (int t : mesh_.trianglesOnEdge(a, b)) {
        // The children insertOnEdge makes: (e0, q, o) and (q, e1, o) (EditableMesh::splitEdge).
        const Triangle& tri = mesh_.triangles[t];
        int k = 0;
        while (!((tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a))) ++k;
        const Vec3 &e0 = mesh_.points[tri[k]], &e1 = mesh_.points[tri[(k + 1) % 3]], &o = mesh_.points[tri[(k + 2) % 3]];
        if (!hasSoundFrame({e0, q, o}) || !hasSoundFrame({q, e1, o})) return false;
    }
    return true;
}

int CrackSplit::insertOnEdge(int a, int b, double lambda, std::vector<int>& touched) {
    const int q = mesh_.addPoint((1.0 - lambda) * mesh_.points[a] + lambda * mesh_.points[b]);
    origin_.push_back(q);
    fields_.appendInterpolated(a, b, lambda);
    // The new node's material point lies between those of a and b.
    const double variation = stress_.drawVariation(fields_.vectorAt(kReferencePositionField, q, mesh_.points[q]));

    // The mesh splits first; each parent's frame and stresses are still its own until
    // CrackStress updates its children.
    std::vector<int> opposite;
    for (const auto& [t, t2] : mesh_.splitEdge(a, b, q)) {
        parent_.push_back(parent_[t]);
        stress_.splitElement(mesh_, t, t2);
        // t = (e0, q, o), t2 = (q, e1, o)
        touched.insert(touched.end(), {mesh_.triangles[t][0], mesh_.triangles[t2][1], mesh_.triangles[t][2], q});
        opposite.push_back(mesh_.triangles[t][2]);
    }
    stress_.setResponse(mesh_, q, variation);
    // A corner that had one triangle (no response: it could not fail) has two now; its
    // response is that of its new star, or its threshold would stay zero
    for (int o : opposite)
        if (!stress_.hasResponse(o)) stress_.setResponse(mesh_, o, stress_.variation(o));
    return q;
}

std::vector<int> CrackSplit::separateVertex(int v, std::vector<int>& touched) {
    const std::vector<int> ts = mesh_.pointTriangles[v];
    const int m = int(ts.size());
    touched.push_back(v);
    if (m < 2) return {v};
    std::vector<std::array<int, 2>> others(m);
    for (int i = 0; i < m; ++i) {
        const Triangle& tri = mesh_.triangles[ts[i]];
        const int c = cornerOf(tri, v);
        others[i] = {tri[(c + 1) % 3], tri[(c + 2) % 3]};
    }
    UnionFind group{std::size_t(m)};
    for (int i = 0; i < m; ++i)
        for (int j = i + 1; j < m; ++j)
            for (int w : others[i])
                if ((others[j][0] == w || others[j][1] == w) && !registry_.edges.count(EdgeKey(v, w))) group.join(i, j);

    // Groups in order of their smallest triangle index; the first keeps v.
    std::map<int, std::vector<int>> byRoot;  // root -> member positions
    for (int i = 0; i < m; ++i) byRoot[group.find(i)].push_back(i);
    if (byRoot.size() == 1) return {v};
    std::vector<std::vector<int>> groups;
    for (auto& [root, members] : byRoot) groups.push_back(members);
    std::sort(groups.begin(), groups.end(), [&](const std::vector<int>& x, const std::vector<int>& y) {
        int mx = ts[x[0]], my = ts[y[0]];
        for (int i : x) mx = std::min(mx, ts[i]);
        for (int i : y) my = std::min(my, ts[i]);
        return mx < my;
    });

    std::vector<int> copies{v};
    for (std::size_t g = 1; g < groups.size(); ++g) {
        const int nv = mesh_.addPoint(mesh_.points[v]);
        origin_.push_back(origin_[v]);
        stress_.copyResponse(v);
        fields_.appendCopy(v);
        for (int i : groups[g]) {
            const int t = ts[i];
            mesh_.moveCorner(t, v, nv);
            for (int w : others[i]) {
                auto it = registry_.edges.find(EdgeKey(v, w));
                if (it != registry_.edges.end()) registry_.edges[EdgeKey(nv, w)] = it->second;
            }
        }
        copies.push_back(nv);
        touched.push_back(nv);
    }
    // Crack edges (v, w) whose triangles all moved to copies no longer exist.
    for (int i = 0; i < m; ++i)
        for (int w : others[i]) {
            auto it = registry_.edges.find(EdgeKey(v, w));
            if (it != registry_.edges.end() && mesh_.edgeTriangleCount(v, w) == 0) registry_.edges.erase(it);
        }
    registry_.tips.erase(v);
    return copies;
}

int CrackSplit::findOrNewCrackId(int v) {
    auto tip = registry_.tips.find(v);
    if (tip != registry_.tips.end()) return registry_.root(tip->second.crackId);
    int id = -1;
    for (int t : mesh_.pointTriangles[v]) {
        const Triangle& tri = mesh_.triangles[t];
        for (int w : tri) {
            if (w == v) continue;
            auto it = registry_.edges.find(EdgeKey(v, w));
            if (it != registry_.edges.end())
                id = id < 0 ? registry_.root(it->second) : std::min(id, registry_.root(it->second));
        }
    }
    return id >= 0 ? id : registry_.newCrack();
}

bool CrackSplit::splitNode(int v, const PrincipalValue& failure, std::vector<int>& touched) {
    const Fan fan = orderedFan(v);
    if (!fan.valid || fan.tris.size() < 2) return false;
    const Vec3 N = vertexNormal(fan);
    Vec3 planeNormal = failure.direction - failure.direction.dot(N) * N;
    if (planeNormal.norm() < 1e-3) return false;
    planeNormal.normalize();
    const Vec3 crackDir = N.cross(planeNormal);

    Cut cuts[2] = {findCut(v, fan, planeNormal, crackDir, +1.0), findCut(v, fan, planeNormal, crackDir, -1.0)};
    // A tip runs on; it does not branch back beside its own crack: its fan is open at the
    // slit of the crack edge ending at it (both ends of the fan at the crack's last point),
    // and the cut on that side is dropped. (Physical units with a shadow only: in the
    // thesis' units the patterns of every tutorial rest on the old rule.)
    if (params_.stressShadow > 0.0 && !fan.closed && registry_.tips.count(v) && fan.ring.size() >= 2 &&
        mesh_.points[fan.ring.front()] == mesh_.points[fan.ring.back()]) {
        const Vec3 back = mesh_.points[fan.ring.front()] - mesh_.points[v];
        cuts[crackDir.dot(back) > 0.0 ? 0 : 1] = Cut{};
    }
    const int cutCount = int(cuts[0].exists) + int(cuts[1].exists);
    if (cutCount < (fan.closed ? 2 : 1)) return false;
    if (cuts[0].exists && cuts[1].exists && cuts[0].vertex >= 0 && cuts[0].vertex == cuts[1].vertex) return false;

    const double excess = failure.value - stress_.threshold(v, failure.direction);
    const int crackId = findOrNewCrackId(v);
    std::vector<int> ends;
    for (const Cut& cut : cuts) {
        if (!cut.exists) continue;
        const int w = cut.vertex >= 0 ? cut.vertex : insertOnEdge(cut.edgeA, cut.edgeB, cut.lambda, touched);
        // A crack that reaches another crack (or that crack's tip) joins it.
        auto tip = registry_.tips.find(w);
        if (tip != registry_.tips.end()) registry_.merge(crackId, tip->second.crackId);
        for (int t : mesh_.pointTriangles[w])
            for (int x : mesh_.triangles[t]) {
                auto it = registry_.edges.find(EdgeKey(w, x));
                if (it != registry_.edges.end()) registry_.merge(crackId, it->second);
            }
        registry_.edges[EdgeKey(v, w)] = crackId;
        ends.push_back(w);
    }
    for (int t : mesh_.pointTriangles[v])
        for (int x : mesh_.triangles[t]) touched.push_back(x);

    const std::vector<int> copies = separateVertex(v, touched);
    for (int w : ends) {
        const std::vector<int> wCopies = separateVertex(w, touched);
        if (wCopies.size() == 1) {
            Tip& tip = registry_.tips[w];
            // (p e) (n n^T), not ((p e) n) n^T: the latter is symmetric only to
            // round-off, and the crack state stores the upper half, so a run
            // restarted from it differed from the uninterrupted one
            const Mat3 nn = planeNormal * planeNormal.transpose();
            tip.boost += (params_.propagation * std::max(0.0, excess)) * nn;
            tip.crackId = crackId;
        }
    }
    // Edges marked but still between two triangles (no separation happened) are not cracks.
    bool opened = copies.size() > 1;
    for (int w : ends)
        for (int c : copies) {
            auto it = registry_.edges.find(EdgeKey(c, w));
            if (it != registry_.edges.end() && mesh_.edgeTriangleCount(c, w) >= 2) registry_.edges.erase(it);
        }
    if (opened && params_.stressShadow > 0.0) {
        for (int w : ends) stress_.addPendingShadow(w, v, w);
        stress_.flushShadows(mesh_, registry_, false, &touched);  // all but those ending at a tip
    }
    return opened;
}

}  // namespace crevasse::cracks
