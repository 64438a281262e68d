#include "crevasse/cracks/crackSurface.hpp"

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

namespace {

constexpr double kPi = 3.14159265358979323846;
// The stress shadow is cut off where exp(-x/L) < 1 %.
constexpr double kShadowReach = 4.6;

Mat2 unpack(const Vec3& s) {
    Mat2 m;
    m << s(0), s(1), s(1), s(2);
    return m;
}

Vec3 pack(const Mat2& m) { return Vec3(m(0, 0), 0.5 * (m(0, 1) + m(1, 0)), m(1, 1)); }

Mat3 symmTensorAt(const Field& f, std::size_t i) {
    const double* v = &f.values[i * 6];
    Mat3 m;
    m << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    return m;
}

std::string elementName(const char* what, int i) { return std::string(what) + " " + std::to_string(i); }

double angleBetween(const Vec3& a, const Vec3& b) {
    const double c = a.normalized().dot(b.normalized());
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
}

}  // namespace

// Force of one element on its corner c (3.8) for the stress `s`.
inline Vec3 cornerForceOf(const ElementOperator& op, const Mat2& s, int c) {
    return -op.area * (op.toWorld * (s * op.gradients.row(c).transpose()));
}

// ---------------------------------------------------------------------------------------
// Set-up

CrackSurface::CrackSurface(const TriangleMesh& input, const CrackParameters& params)
    : params_(params), rng_(params.seed) {
    validate(params_);
    validateInput(input);

    points_ = input.points;
    tris_ = input.triangles;
    const int nP = int(points_.size()), nT = int(tris_.size());
    origin_.resize(nP);
    std::iota(origin_.begin(), origin_.end(), 0);
    version_.assign(nP, 0);
    parent_.resize(nT);
    std::iota(parent_.begin(), parent_.end(), 0);

    vertexTris_.assign(nP, {});
    for (int t = 0; t < nT; ++t)
        for (int c : tris_[t]) vertexTris_[c].push_back(t);
    std::vector<double> variation(nP);
    for (int v = 0; v < nP; ++v) variation[v] = drawVariation(points_[v]);

    for (const auto& [name, field] : input.pointData) {
        if (field.values.size() != std::size_t(nP) * field.components()) continue;
        pointFieldNames_.push_back(name);
        pointFieldKinds_.push_back(field.kind);
        pointFieldValues_.push_back(field.values);
    }
    for (const auto& [name, field] : input.triangleData)
        if (field.values.size() == std::size_t(nT) * field.components()) inputFields_.triangleData[name] = field;

    // kappa_avg from the input triangles (3.16), then every operator is clamped to it. The
    // mean is taken over kappa_i capped at clampFactor x their median, so that a few slivers
    // (raw marching-cubes output has some with kappa ~1e5 x the median) cannot raise the cap;
    // without such outliers this is the plain mean of eq 3.16.
    frames_.resize(nT);
    ops_.resize(nT);
    relaxElements_.resize(nT);
    std::vector<double> kappa(nT);
    for (int t = 0; t < nT; ++t) {
        const std::array<Vec3, 3> p{points_[tris_[t][0]], points_[tris_[t][1]], points_[tris_[t][2]]};
        frames_[t] = makeFrame(p);
        kappa[t] = largestSingularValue(barycentricMatrix(frames_[t].local));
    }
    kappaMax_ = 0.0;
    if (params_.clampFactor > 0.0) {
        std::vector<double> sorted = kappa;
        std::nth_element(sorted.begin(), sorted.begin() + nT / 2, sorted.end());
        const double outlierCap = params_.clampFactor * sorted[nT / 2];
        double sum = 0.0;
        for (double k : kappa) sum += std::min(k, outlierCap);
        kappaMax_ = params_.clampFactor * sum / nT;
    }
    for (int t = 0; t < nT; ++t) updateElement(t);
    for (int v = 0; v < nP; ++v) setResponse(v, variation[v]);

    sigma_.assign(nT, Vec3::Zero());
    setInitialStress(input);

    if (params_.stressShadow > 0.0) {
        shadowCell_ = kShadowReach * params_.stressShadow;
        for (int t = 0; t < nT; ++t) addToShadowGrid(t);
        unshadowed_ = sigma_;
        shadowDistance_.assign(nT, 1e300);
        shadowDirections_.assign(nT, Mat2::Zero());
    }
}

namespace {

// Uniform in [0, 1) for a lattice point (splitmix64 of seed and the indices).
double latticeUniform(std::uint64_t seed, long long i, long long j, long long k) {
    std::uint64_t z = seed ^ (std::uint64_t(i) * 0x9E3779B97F4A7C15ULL) ^ (std::uint64_t(j) * 0xC2B2AE3D27D4EB4FULL) ^
                      (std::uint64_t(k) * 0x165667B19E3779F9ULL);
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return double(z >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

double CrackSurface::drawVariation(const Vec3& x) {
    double u;
    if (params_.tensileStrength > 0.0 && params_.stressShadow > 0.0) {
        // Physical units: the strength's scatter is a field of the material, not of the mesh
        // nodes (a node per draw would make the weakest node of a finer mesh weaker): uniform
        // values on a lattice of spacing L, trilinearly interpolated at the node.
        const double h = params_.stressShadow;
        const Vec3 g = x / h;
        const long long i = (long long)std::floor(g.x()), j = (long long)std::floor(g.y()), k = (long long)std::floor(g.z());
        const double fx = g.x() - i, fy = g.y() - j, fz = g.z() - k;
        u = 0.0;
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
                for (int c = 0; c < 2; ++c)
                    u += (a ? fx : 1 - fx) * (b ? fy : 1 - fy) * (c ? fz : 1 - fz) *
                         latticeUniform(params_.seed, i + a, j + b, k + c);
    } else {
        u = uniform01(rng_);
    }
    return 1.0 + params_.toughnessVariation * (2.0 * u - 1.0);
}

void CrackSurface::setResponse(int v, double variation) {
    // The node's v+ under sigma = sigma_0 d d^T is sigma_0 r(d) (forces are linear in a
    // tensile stress, zeta of one sign is homogeneous in them), so with r(d) sampled over
    // the tangent directions, "v+ > sigma_t r(n+)" is "the stress across the crack plane
    // passes sigma_t" on any mesh. (An interior node of a regular grid of spacing h has
    // r(x) = h, README's hand value.)
    const std::size_t v0 = std::size_t(v);
    if (response_.size() < (v0 + 1) * kResponseDirections) {
        response_.resize((v0 + 1) * kResponseDirections, 0.0);
        responseAxis_.resize(v0 + 1, Vec3::UnitX());
        responseNormal_.resize(v0 + 1, Vec3::UnitZ());
        spacing_.resize(v0 + 1, 0.0);
        toughness_.resize(v0 + 1, 0.0);
        variation_.resize(v0 + 1, 1.0);
    }
    variation_[v] = variation;
    if (!(params_.tensileStrength > 0.0)) {  // raw toughness: no response needed
        toughness_[v] = params_.toughness * variation;
        return;
    }
    Vec3 N = Vec3::Zero();
    for (int t : vertexTris_[v]) N += frames_[t].area * frames_[t].n;
    N = N.norm() > 0 ? Vec3(N.normalized()) : Vec3::UnitZ();
    Vec3 axis = N.cross(std::abs(N.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY());
    axis.normalize();
    responseAxis_[v] = axis;
    responseNormal_[v] = N;
    double sum = 0.0, least = 1e300;
    for (int k = 0; k < kResponseDirections; ++k) {
        const double angle = kPi * k / kResponseDirections;
        const Vec3 d = std::cos(angle) * axis + std::sin(angle) * N.cross(axis);
        SeparationSums sums;
        for (int t : vertexTris_[v]) {
            const Vec2 dl(d.dot(frames_[t].u), d.dot(frames_[t].v));
            const Mat2 unit = dl * dl.transpose();
            sums.add(cornerForceOf(ops_[t], unit, cornerOf(tris_[t], v)), Vec3::Zero());
        }
        const double r = vertexTris_[v].size() < 2 ? 0.0 : std::max(0.0, largestEigen(sums.tensor()).value);
        response_[v0 * kResponseDirections + k] = r;
        sum += r;
    }
    spacing_[v] = sum / kResponseDirections;
    // A boundary node hardly responds to a stress across the boundary; its threshold there
    // is kept at half its mean, so that other stress states (a tip's boost) cannot break it
    // at no stress at all.
    for (int k = 0; k < kResponseDirections; ++k) {
        double& r = response_[v0 * kResponseDirections + k];
        r = std::max(r, 0.5 * spacing_[v]);
        least = std::min(least, r);
    }
    // toughness_ is the node's least threshold: the queue's cheap test against it is exact
    // in toughness units and a lower bound in physical ones.
    toughness_[v] = params_.tensileStrength > 0.0 ? params_.tensileStrength * least * variation
                                                  : params_.toughness * variation;
}

void CrackSurface::copyResponse(int from) {
    const std::size_t n = response_.size() / kResponseDirections;
    response_.insert(response_.end(), response_.begin() + std::ptrdiff_t(from) * kResponseDirections,
                     response_.begin() + std::ptrdiff_t(from + 1) * kResponseDirections);
    responseAxis_.push_back(responseAxis_[from]);
    responseNormal_.push_back(responseNormal_[from]);
    spacing_.push_back(spacing_[from]);
    toughness_.push_back(toughness_[from]);
    variation_.push_back(variation_[from]);
    (void)n;
}

double CrackSurface::threshold(int v, const Vec3& direction) const {
    if (!(params_.tensileStrength > 0.0)) return toughness_[v];
    const Vec3& axis = responseAxis_[v];
    const Vec3 other = responseNormal_[v].cross(axis);
    double angle = std::atan2(direction.dot(other), direction.dot(axis));
    if (angle < 0) angle += kPi;
    if (angle >= kPi) angle -= kPi;
    const double x = angle / kPi * kResponseDirections;
    const int k0 = std::min(int(x), kResponseDirections - 1), k1 = (k0 + 1) % kResponseDirections;
    const double w = x - k0;
    const double* r = &response_[std::size_t(v) * kResponseDirections];
    return params_.tensileStrength * ((1.0 - w) * r[k0] + w * r[k1]) * variation_[v];
}

void CrackSurface::addToShadowGrid(int t) {
    const Vec3& c = frames_[t].centroid;
    const long long i = (long long)std::floor(c.x() / shadowCell_), j = (long long)std::floor(c.y() / shadowCell_),
                    k = (long long)std::floor(c.z() / shadowCell_);
    shadowGrid_[(i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL)].push_back(t);
}

void CrackSurface::shadowAcross(int a, int b, std::vector<int>* touched, bool arrestedAtB) {
    // Shear lag in a brittle layer (Hutchinson & Suo 1992): beside a straight crack the
    // traction across it, sigma_nn and sigma_nt, recovers as 1 - exp(-x/L) with the distance
    // x; sigma_tt along the crack is untouched, and a crack in compression carries its
    // normal stress. An element is shadowed by its nearest crack edge: one its centroid
    // projects onto, or an end of one seen within 45 degrees of the edge's normal (so the
    // wedges outside the kinks of a crack are covered; ahead of a crack nothing is). That is
    // a distance in metres, the same on any mesh.
    const double L = params_.stressShadow;
    const Vec3 P = points_[a], d = points_[b] - points_[a];
    const double len2 = d.squaredNorm();
    if (!(len2 > 0.0)) return;
    Vec3 N = Vec3::Zero();
    for (int t : vertexTris_[a]) N += frames_[t].area * frames_[t].n;
    for (int t : vertexTris_[b]) N += frames_[t].area * frames_[t].n;
    const Vec3 nWorld = d.cross(N);
    if (!(nWorld.norm() > 0.0)) return;
    const Vec3 n = nWorld.normalized();
    const double reach = kShadowReach * L;
    const Vec3 lo = P.cwiseMin(points_[b]) - Vec3::Constant(reach), hi = P.cwiseMax(points_[b]) + Vec3::Constant(reach);
    shadowStamp_.resize(tris_.size(), 0);
    ++shadowVisit_;
    for (long long i = (long long)std::floor(lo.x() / shadowCell_); i <= (long long)std::floor(hi.x() / shadowCell_); ++i)
        for (long long j = (long long)std::floor(lo.y() / shadowCell_); j <= (long long)std::floor(hi.y() / shadowCell_); ++j)
            for (long long k = (long long)std::floor(lo.z() / shadowCell_); k <= (long long)std::floor(hi.z() / shadowCell_);
                 ++k) {
                auto cell = shadowGrid_.find((i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL));
                if (cell == shadowGrid_.end()) continue;
                for (int t : cell->second) {
                    if (shadowStamp_[t] == shadowVisit_) continue;
                    shadowStamp_[t] = shadowVisit_;
                    const Vec3 r = frames_[t].centroid - P;
                    const double along = r.dot(d) / len2;
                    // The crack's direction near the element: the edges' normals averaged with
                    // weights length x exp(-distance / (L/4)), so that the zigzag of a crack
                    // along mesh edges does not tilt it.
                    const double nearestPoint = (r - std::clamp(along, 0.0, 1.0) * d).norm();
                    const Vec2 nl(n.dot(frames_[t].u), n.dot(frames_[t].v));
                    const double weight = std::sqrt(len2) * std::exp(-4.0 * nearestPoint / L);
                    shadowDirections_[t] += weight * nl * nl.transpose();
                    double x;
                    if (along >= 0.0 && along < 1.0) {
                        x = (r - along * d).norm();
                    } else {
                        // Beyond an end: seen from it within 45 degrees of the crack normal (this
                        // fills the wedge outside a kink; straight ahead of a crack nothing).
                        const Vec3 e = along < 0.0 ? r : Vec3(r - d);
                        x = e.norm();
                        // An arrested tip (b) shadows all around it: the next crack along the
                        // same line starts a shadow length away, not at the next node.
                        const bool allAround = arrestedAtB && along >= 1.0;
                        if (!allAround && !(std::abs(e.dot(d)) < std::sqrt(0.5) * x * std::sqrt(len2))) x = 1e300;
                    }
                    if (x > reach) x = 1e300;
                    if (x < shadowDistance_[t]) shadowDistance_[t] = x;
                    if (!(shadowDistance_[t] < 1e300)) continue;
                    const Vec3 before = sigma_[t];
                    applyShadow(t);
                    // Only a real change sends the corners back to the queue.
                    if (touched && (sigma_[t] - before).norm() > 1e-6 * unshadowed_[t].norm())
                        for (int c : tris_[t]) touched->push_back(c);
                }
            }
}

void CrackSurface::applyShadow(int t) {
    const Mat2 s = unpack(unshadowed_[t]);
    sigma_[t] = unshadowed_[t];
    const Eigen::SelfAdjointEigenSolver<Mat2> directions(shadowDirections_[t]);
    const Vec2 nl = directions.eigenvectors().col(1);
    if (!(directions.eigenvalues()(1) > 0.0)) return;
    const Vec2 tl(-nl.y(), nl.x());
    const double snn = nl.dot(s * nl), snt = nl.dot(s * tl);
    if (!(snn > 0.0)) return;
    const double keep = std::exp(-shadowDistance_[t] / params_.stressShadow);
    const Mat2 traction = snn * nl * nl.transpose() + snt * (nl * tl.transpose() + tl * nl.transpose());
    sigma_[t] = pack(s - keep * traction);
}

void CrackSurface::flushShadows(bool all, std::vector<int>* touched) {
    std::vector<std::array<int, 3>> waiting;
    for (const auto& p : pendingShadows_) {
        if (!all && tips_.count(p[0])) waiting.push_back(p);
        else shadowAcross(p[1], p[2], touched, tips_.count(p[0]) > 0);
    }
    pendingShadows_ = std::move(waiting);
}

void CrackSurface::flushTip(int tip, std::vector<int>* touched) {
    std::vector<std::array<int, 3>> waiting;
    for (const auto& p : pendingShadows_) {
        if (p[0] != tip) waiting.push_back(p);
        else shadowAcross(p[1], p[2], touched, true);
    }
    pendingShadows_ = std::move(waiting);
}

void CrackSurface::shadowAllCrackEdges() {
    if (!(params_.stressShadow > 0.0)) return;
    std::vector<EdgeKey> keys;
    for (const auto& [key, id] : crackEdges_) keys.push_back(key);
    std::sort(keys.begin(), keys.end());
    // Coincident copies of one crack edge (its two lips) shadow once.
    std::set<std::pair<int, int>> done;
    for (const EdgeKey& key : keys) {
        const int a = origin_[key.a], b = origin_[key.b];
        if (!done.insert({std::min(a, b), std::max(a, b)}).second) continue;
        shadowAcross(key.a, key.b, nullptr, false);
    }
}

void CrackSurface::validateInput(const TriangleMesh& mesh) const {
    const int nP = int(mesh.points.size());
    if (mesh.triangles.empty()) throw CrackInputError("broken mesh: it has no triangles");
    for (int v = 0; v < nP; ++v)
        if (!mesh.points[v].allFinite()) throw CrackInputError("broken mesh: " + elementName("point", v) + " is not finite");
    for (int t = 0; t < int(mesh.triangles.size()); ++t) {
        const Triangle& tri = mesh.triangles[t];
        for (int c : tri)
            if (c < 0 || c >= nP)
                throw CrackInputError("broken mesh: " + elementName("triangle", t) + " refers to point " +
                                      std::to_string(c) + " of " + std::to_string(nP));
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
            throw CrackInputError("broken mesh: " + elementName("triangle", t) + " repeats a corner");
        // Tiny triangles are fine (the clamp is there for them); zero area has no frame.
        const std::array<Vec3, 3> p{mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]};
        const ElementFrame frame = makeFrame(p);
        if (!(frame.area > 0.0) || !barycentricMatrix(frame.local).allFinite())
            throw CrackInputError("broken mesh: " + elementName("triangle", t) + " is degenerate (zero area)");
    }
    const EdgeTable edges = buildEdgeTable(mesh);
    for (std::size_t e = 0; e < edges.edges.size(); ++e) {
        const auto& ts = edges.edgeTriangles[e];
        const std::string name = "edge (" + std::to_string(edges.edges[e].a) + ", " + std::to_string(edges.edges[e].b) + ")";
        if (ts.size() > 2)
            throw CrackInputError("broken mesh: " + name + " is shared by " + std::to_string(ts.size()) +
                                  " triangles (non-manifold)");
        if (ts.size() == 2) {
            // Consistent orientation: the two triangles run through the edge in opposite directions.
            auto runsForward = [&](int t) {
                const Triangle& tri = mesh.triangles[t];
                for (int k = 0; k < 3; ++k)
                    if (tri[k] == edges.edges[e].a && tri[(k + 1) % 3] == edges.edges[e].b) return true;
                return false;
            };
            if (runsForward(ts[0]) == runsForward(ts[1]))
                throw CrackInputError("broken mesh: triangles " + std::to_string(ts[0]) + " and " + std::to_string(ts[1]) +
                                      " are oriented inconsistently across " + name);
        }
    }
    // Non-manifold vertices: the triangles around a point must form one fan.
    const auto around = pointTriangles(mesh);
    for (int v = 0; v < nP; ++v) {
        const auto& ts = around[v];
        if (ts.size() < 2) continue;
        std::vector<int> group(ts.size());
        std::iota(group.begin(), group.end(), 0);
        auto find = [&](int i) {
            while (group[i] != i) i = group[i] = group[group[i]];
            return i;
        };
        for (std::size_t i = 0; i < ts.size(); ++i)
            for (std::size_t j = i + 1; j < ts.size(); ++j) {
                int shared = 0;
                for (int a : mesh.triangles[ts[i]])
                    for (int b : mesh.triangles[ts[j]])
                        if (a == b) ++shared;
                if (shared >= 2) group[find(int(i))] = find(int(j));
            }
        for (std::size_t i = 1; i < ts.size(); ++i)
            if (find(int(i)) != find(0))
                throw CrackInputError("broken mesh: " + elementName("point", v) +
                                      " joins separate fans of triangles (non-manifold vertex)");
    }
}

void CrackSurface::setInitialStress(const TriangleMesh& input) {
    const StressSource& s = params_.stress;
    const int nT = int(tris_.size());
    if (s.type == StressSource::Type::isotropic) {
        for (int t = 0; t < nT; ++t) sigma_[t] = pack(s.magnitude * Mat2::Identity());
    } else if (s.type == StressSource::Type::directional) {
        for (int t = 0; t < nT; ++t) {
            const Vec2 d(s.direction.dot(frames_[t].u), s.direction.dot(frames_[t].v));
            sigma_[t] = pack(s.magnitude * d * d.transpose());
        }
    } else {
        auto tri = input.triangleData.find(s.fieldName);
        auto pnt = input.pointData.find(s.fieldName);
        const bool onTriangles = tri != input.triangleData.end() && tri->second.kind == FieldKind::symmTensor &&
                                 tri->second.values.size() == std::size_t(nT) * 6;
        const bool onPoints = pnt != input.pointData.end() && pnt->second.kind == FieldKind::symmTensor &&
                              pnt->second.values.size() == input.points.size() * 6;
        if (!onTriangles && !onPoints)
            throw CrackInputError("stress type field: the input has no symmetric-tensor field '" + s.fieldName +
                                  "' on its triangles or points");
        for (int t = 0; t < nT; ++t) {
            Mat3 xi;
            if (onTriangles) {
                xi = symmTensorAt(tri->second, t);
            } else {
                xi.setZero();
                for (int c : tris_[t]) xi += symmTensorAt(pnt->second, c) / 3.0;
            }
            if (!xi.allFinite())
                throw CrackInputError("stress field '" + s.fieldName + "' is not finite at " +
                                      elementName(onTriangles ? "triangle" : "a corner of triangle", t));
            sigma_[t] = pack(s.scale * toFrame(xi, frames_[t]));
        }
    }
}

void CrackSurface::updateElement(int t) {
    const std::array<Vec3, 3> p{points_[tris_[t][0]], points_[tris_[t][1]], points_[tris_[t][2]]};
    frames_[t] = makeFrame(p);
    ops_[t] = makeOperator(p, frames_[t], kappaMax_);
    RelaxElement& e = relaxElements_[t];
    for (int i = 0; i < 3; ++i)
        for (int l = 0; l < 2; ++l) {
            e.g[i][l] = ops_[t].gradients(i, l);
            e.ag[i][l] = -ops_[t].area * ops_[t].gradients(i, l);
            e.D[i][l] = ops_[t].toWorld(i, l);
        }
}

Mat2 CrackSurface::stress(int t) const { return unpack(sigma_[t]); }
Mat3 CrackSurface::worldStress(int t) const { return toWorld(stress(t), frames_[t]); }

// ---------------------------------------------------------------------------------------
// Failure

namespace {

// Force of one element on its corner c (3.8) for the stress `s`.
inline Vec3 cornerForce(const ElementOperator& op, const Mat2& s, int c) {
    return -op.area * (op.toWorld * (s * op.gradients.row(c).transpose()));
}

}  // namespace

Mat3 CrackSurface::rawSeparation(int v) const {
    SeparationSums sums;
    for (int t : vertexTris_[v]) {
        const int c = cornerOf(tris_[t], v);
        const StressParts parts = splitStress(stress(t));
        sums.add(cornerForce(ops_[t], parts.tensile, c), cornerForce(ops_[t], parts.compressive, c));
    }
    return sums.tensor();
}

Mat3 CrackSurface::separationTensor(int v) const {
    Mat3 zeta = rawSeparation(v);
    auto it = tips_.find(v);
    if (it != tips_.end()) zeta += it->second.boost;
    return zeta;
}

namespace {

// Symmetric accumulation of m(x) = x x^T / |x| (xx xy xz yy yz zz).
inline void addOuterOverNorm(double* m, const Vec3& x) {
    const double n2 = x.squaredNorm();
    if (n2 == 0.0) return;
    const double inv = 1.0 / std::sqrt(n2);
    m[0] += x(0) * x(0) * inv;
    m[1] += x(0) * x(1) * inv;
    m[2] += x(0) * x(2) * inv;
    m[3] += x(1) * x(1) * inv;
    m[4] += x(1) * x(2) * inv;
    m[5] += x(2) * x(2) * inv;
}

inline Mat3 symmetric(const double* m) {
    Mat3 r;
    r << m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5];
    return r;
}

// Per-node sums of eq 2.29 in 18 doubles: sum f+ (3), sum f- (3), sum m(f+) (6), sum m(f-) (6).
inline Mat3 separationFromSums(const double* s) {
    double ms[6] = {0, 0, 0, 0, 0, 0}, mc[6] = {0, 0, 0, 0, 0, 0};
    addOuterOverNorm(ms, Vec3(s[0], s[1], s[2]));
    addOuterOverNorm(mc, Vec3(s[3], s[4], s[5]));
    return 0.5 * (symmetric(s + 6) - symmetric(ms) + symmetric(mc) - symmetric(s + 12));
}

}  // namespace

void CrackSurface::computeAllSeparation(std::vector<Mat3>& zeta) const {
    const int nP = int(points_.size());
    std::vector<double>& sums = sumsScratch_;
    sums.assign(18 * std::size_t(nP), 0.0);
    for (int t = 0; t < int(tris_.size()); ++t) {
        const StressParts parts = splitStress(stress(t));
        const bool hasTension = parts.tensile.squaredNorm() > 0.0, hasCompression = parts.compressive.squaredNorm() > 0.0;
        for (int c = 0; c < 3; ++c) {
            double* s = sums.data() + 18 * std::size_t(tris_[t][c]);
            if (hasTension) {
                const Vec3 f = cornerForce(ops_[t], parts.tensile, c);
                for (int k = 0; k < 3; ++k) s[k] += f(k);
                addOuterOverNorm(s + 6, f);
            }
            if (hasCompression) {
                const Vec3 f = cornerForce(ops_[t], parts.compressive, c);
                for (int k = 0; k < 3; ++k) s[3 + k] += f(k);
                addOuterOverNorm(s + 12, f);
            }
        }
    }
    zeta.resize(nP);
    for (int v = 0; v < nP; ++v) zeta[v] = separationFromSums(sums.data() + 18 * std::size_t(v));
    for (const auto& [v, tip] : tips_) zeta[v] += tip.boost;
}

int CrackSurface::countFailingNodes() const {
    std::vector<Mat3> zeta;
    computeAllSeparation(zeta);
    int count = 0;
    for (int v = 0; v < int(points_.size()); ++v) {
        if (vertexTris_[v].size() < 2 || largestEigenBound(zeta[v]) <= toughness_[v]) continue;
        const PrincipalValue pv = largestEigen(zeta[v]);
        if (pv.value > threshold(v, pv.direction)) ++count;
    }
    return count;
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
        const std::size_t pointsBefore = points_.size(), trianglesBefore = tris_.size();
        const std::vector<Vec3> stressBefore = sigma_;
        iterate();
        if (physicalUnits && stats_.splits == splitsBefore) break;
        if (stats_.splits == splitsBefore && points_.size() == pointsBefore && tris_.size() == trianglesBefore &&
            sigma_ == stressBefore)
            break;
    }
    flushShadows(true, nullptr);
}

void CrackSurface::iterate() {
    // The queue holds exact values of v+ and, for nodes not evaluated yet, upper bounds
    // (Gershgorin): a bound at the top is replaced by the exact value, so the node split is
    // always the one with the largest v+ while most nodes never need an eigen-solve.
    // Tips left from the last iteration that no longer fail cast their crack's shadow first.
    std::vector<int> arrestedTips;
    for (const auto& p : pendingShadows_)
        if (const PrincipalValue pv = largestEigen(separationTensor(p[0])); !(pv.value > threshold(p[0], pv.direction)))
            arrestedTips.push_back(p[0]);
    for (int w : arrestedTips) flushTip(w, nullptr);
    std::vector<Mat3>& zeta = zetaScratch_;
    computeAllSeparation(zeta);
    std::priority_queue<QueueEntry> queue;
    std::vector<char> exact(points_.size(), 0);
    int candidates = 0;
    for (int v = 0; v < int(points_.size()); ++v) {
        // A node fails only with at least two incident triangles.
        if (vertexTris_[v].size() < 2) continue;
        const double bound = largestEigenBound(zeta[v]);
        if (bound <= toughness_[v]) continue;
        queue.push({bound, v, version_[v], queueRank(v)});
        ++candidates;
    }
    stats_.lastFailingNodes = candidates;
    stats_.maxFailingNodes = std::max(stats_.maxFailingNodes, candidates);

    std::vector<char> gaveUp(points_.size(), 0);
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
            if (pv.value > threshold(e.vertex, pv.direction))
                queue.push({pv.value, e.vertex, version_[e.vertex], queueRank(e.vertex)});
            continue;
        }
        const PrincipalValue pv = largestEigen(separationTensor(e.vertex));
        if (!(pv.value > threshold(e.vertex, pv.direction))) continue;
        touched.clear();
        const bool split = splitNode(e.vertex, pv, touched);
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
        gaveUp.resize(points_.size(), 0);
        exact.resize(points_.size(), 0);
        version_.resize(points_.size(), 0);
        std::vector<int> arrested;  // tips that no longer fail: their crack's shadow falls now
        auto reevaluate = [&](const std::vector<int>& nodes) {
            for (int w : nodes) {
                ++version_[w];
                gaveUp[w] = 0;
                exact[w] = 1;
                if (vertexTris_[w].size() < 2) continue;
                const Mat3 z = separationTensor(w);
                const PrincipalValue p = largestEigenBound(z) <= toughness_[w] ? PrincipalValue{} : largestEigen(z);
                if (p.value > threshold(w, p.direction)) queue.push({p.value, w, version_[w], queueRank(w)});
                else if (queueRank(w)) arrested.push_back(w);
            }
        };
        reevaluate(touched);
        if (!split && queueRank(e.vertex)) arrested.push_back(e.vertex);
        if (!arrested.empty()) {
            std::vector<int> shadowed;
            for (int w : arrested) flushTip(w, &shadowed);
            std::sort(shadowed.begin(), shadowed.end());
            shadowed.erase(std::unique(shadowed.begin(), shadowed.end()), shadowed.end());
            reevaluate(shadowed);
        }
        if (!split) gaveUp[e.vertex] = 1;
    }
    relax(params_.relaxationSteps);
    ++stats_.iterations;
}

namespace {

// Forces of one element with stress (sxx, sxy, syy) on its corners (3.8), added to force.
template <class Element>
inline void addElementForces(const Element& e, const int* tri, double sxx, double sxy, double syy,
                             double* __restrict force) {
    for (int c = 0; c < 3; ++c) {
        const double a0 = sxx * e.ag[c][0] + sxy * e.ag[c][1];
        const double a1 = sxy * e.ag[c][0] + syy * e.ag[c][1];
        double* f = force + 3 * std::size_t(tri[c]);
        f[0] += e.D[0][0] * a0 + e.D[0][1] * a1;
        f[1] += e.D[1][0] * a0 + e.D[1][1] * a1;
        f[2] += e.D[2][0] * a0 + e.D[2][1] * a1;
    }
}

}  // namespace

void CrackSurface::relax(int steps) {
    if (steps <= 0 || params_.relaxationRate == 0.0) return;
    const std::size_t nP = points_.size(), nT = tris_.size();
    const double dt = params_.relaxationRate;
    const RelaxElement* __restrict el = relaxElements_.data();
    const int* __restrict tris = tris_[0].data();
    double* __restrict sigma = sigma_[0].data();  // xx xy yy per element, contiguous
    static_assert(sizeof(Triangle) == 3 * sizeof(int) && sizeof(Vec3) == 3 * sizeof(double), "packed layout");
    forceScratch_.assign(3 * nP, 0.0);
    nextForceScratch_.resize(3 * nP);
    double* force = forceScratch_.data();
    double* next = nextForceScratch_.data();
    for (std::size_t t = 0; t < nT; ++t)
        addElementForces(el[t], tris + 3 * t, sigma[3 * t], sigma[3 * t + 1], sigma[3 * t + 2], force);
    for (int step = 0; step < steps; ++step) {
        const bool last = step + 1 == steps;
        if (!last) std::fill(next, next + 3 * nP, 0.0);
        for (std::size_t t = 0; t < nT; ++t) {
            const RelaxElement& e = el[t];
            const int* tri = tris + 3 * t;
            // Green-strain change for the virtual displacements d_i = dt F_i (3.14, 3.15):
            // d eps = sym( sum_i grad b_i (D^T d_i)^T ).
            double exx = 0, exy = 0, eyx = 0, eyy = 0;
            for (int c = 0; c < 3; ++c) {
                const double* f = force + 3 * std::size_t(tri[c]);
                const double d0 = dt * (e.D[0][0] * f[0] + e.D[1][0] * f[1] + e.D[2][0] * f[2]);
                const double d1 = dt * (e.D[0][1] * f[0] + e.D[1][1] * f[1] + e.D[2][1] * f[2]);
                exx += e.g[c][0] * d0;
                exy += e.g[c][0] * d1;
                eyx += e.g[c][1] * d0;
                eyy += e.g[c][1] * d1;
            }
            double* s = sigma + 3 * t;
            s[0] += exx;
            s[1] += 0.5 * (exy + eyx);
            s[2] += eyy;
            if (!last) addElementForces(e, tri, s[0], s[1], s[2], next);
        }
        if (!last) std::swap(force, next);
    }
}

// ---------------------------------------------------------------------------------------
// Topology

CrackSurface::Fan CrackSurface::orderedFan(int v) const {
    Fan fan;
    const auto& ts = vertexTris_[v];
    const int m = int(ts.size());
    if (m == 0) return fan;
    std::vector<int> a(m), b(m);
    for (int i = 0; i < m; ++i) {
        const Triangle& tri = tris_[ts[i]];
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

Vec3 CrackSurface::vertexNormal(const Fan& fan) const {
    Vec3 n = Vec3::Zero();
    for (int t : fan.tris) n += frames_[t].area * frames_[t].n;
    return n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ();
}

int CrackSurface::edgeTriangleCount(int a, int b) const {
    int count = 0;
    for (int t : vertexTris_[a]) count += cornerOf(tris_[t], b) >= 0;
    return count;
}

CrackSurface::Cut CrackSurface::findCut(int v, const Fan& fan, const Vec3& planeNormal, const Vec3& crackDir,
                                        double sideSign) const {
    const Vec3& P = points_[v];
    const int m = int(fan.tris.size());
    const int ringSize = int(fan.ring.size());
    double longest = 0.0;
    std::vector<double> s(ringSize);
    for (int j = 0; j < ringSize; ++j) {
        s[j] = planeNormal.dot(points_[fan.ring[j]] - P);
        longest = std::max(longest, (points_[fan.ring[j]] - P).norm());
    }
    const double eps = 1e-12 * longest;

    // Candidate crossings of the plane with the link; keep the one closest to the crack direction.
    const double minScore = std::cos(80.0 * kPi / 180.0);
    double bestScore = minScore;
    int bestVertex = -1, bestEdge = -1;
    double bestLambda = 0.0;
    for (int j = 0; j < ringSize; ++j) {
        if (std::abs(s[j]) > eps) continue;
        const Vec3 d = points_[fan.ring[j]] - P;
        const double score = sideSign * crackDir.dot(d) / d.norm();
        if (score > bestScore) { bestScore = score; bestVertex = j; bestEdge = -1; }
    }
    for (int k = 0; k < m; ++k) {
        const int ja = k, jb = fan.closed ? (k + 1) % m : k + 1;
        if (!((s[ja] > eps && s[jb] < -eps) || (s[ja] < -eps && s[jb] > eps))) continue;
        const double lambda = s[ja] / (s[ja] - s[jb]);
        const Vec3 q = points_[fan.ring[ja]] + lambda * (points_[fan.ring[jb]] - points_[fan.ring[ja]]);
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
    const Vec3 q = points_[a] + bestLambda * (points_[b] - points_[a]);
    const double thetaA = angleBetween(q - P, points_[a] - P), thetaB = angleBetween(q - P, points_[b] - P);
    // A crossing on a boundary link edge ends at the nearer corner (the crack joins there).
    if (edgeTriangleCount(a, b) < 2) return endAt(thetaA <= thetaB ? ja : jb);
    const double tolA = boundarySpoke(ja) ? params_.boundarySnapAngleDeg : params_.snapAngleDeg;
    const double tolB = boundarySpoke(jb) ? params_.boundarySnapAngleDeg : params_.snapAngleDeg;
    const bool snapA = thetaA < tolA || bestLambda < 0.02, snapB = thetaB < tolB || bestLambda > 0.98;
    if (snapA && (!snapB || thetaA <= thetaB)) return endAt(ja);
    if (snapB) return endAt(jb);
    Cut cut;
    cut.exists = true;
    cut.edgeA = a;
    cut.edgeB = b;
    cut.lambda = bestLambda;
    return cut;
}

int CrackSurface::insertOnEdge(int a, int b, double lambda, std::vector<int>& touched) {
    const int q = int(points_.size());
    points_.push_back((1.0 - lambda) * points_[a] + lambda * points_[b]);
    origin_.push_back(q);
    const double variation = drawVariation((1.0 - lambda) * points_[a] + lambda * points_[b]);
    version_.push_back(0);
    vertexTris_.emplace_back();
    for (std::size_t f = 0; f < pointFieldValues_.size(); ++f) {
        std::vector<double>& values = pointFieldValues_[f];
        const int n = componentCount(pointFieldKinds_[f]);
        for (int k = 0; k < n; ++k)
            values.push_back((1.0 - lambda) * values[std::size_t(a) * n + k] + lambda * values[std::size_t(b) * n + k]);
    }

    std::vector<int> onEdge;
    for (int t : vertexTris_[a])
        if (cornerOf(tris_[t], b) >= 0) onEdge.push_back(t);
    for (int t : onEdge) {
        const Triangle tri = tris_[t];
        int k = 0;
        while (!((tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a))) ++k;
        const int e0 = tri[k], e1 = tri[(k + 1) % 3], o = tri[(k + 2) % 3];
        const ElementFrame parentFrame = frames_[t];
        const Mat2 parentStress = stress(t);
        const bool shadows = shadowCell_ > 0.0;
        const Mat2 parentUnshadowed = shadows ? unpack(unshadowed_[t]) : Mat2::Zero();
        const Mat2 parentDirections = shadows ? shadowDirections_[t] : Mat2::Zero();
        const int t2 = int(tris_.size());
        tris_[t] = {e0, q, o};
        tris_.push_back({q, e1, o});
        parent_.push_back(parent_[t]);
        frames_.emplace_back();
        ops_.emplace_back();
        relaxElements_.emplace_back();
        sigma_.emplace_back();
        for (int child : {t, t2}) {
            updateElement(child);
            sigma_[child] = pack(rotateIntoChild(parentStress, parentFrame, frames_[child]));
            if (shadows) {
                if (child == t2) {
                    unshadowed_.emplace_back();
                    shadowDistance_.push_back(shadowDistance_[t]);
                    shadowDirections_.push_back(Mat2::Zero());
                }
                unshadowed_[child] = pack(rotateIntoChild(parentUnshadowed, parentFrame, frames_[child]));
                shadowDirections_[child] = rotateIntoChild(parentDirections, parentFrame, frames_[child]);
                addToShadowGrid(child);
            }
        }
        std::replace(vertexTris_[e1].begin(), vertexTris_[e1].end(), t, t2);
        vertexTris_[o].push_back(t2);
        vertexTris_[q].push_back(t);
        vertexTris_[q].push_back(t2);
        touched.insert(touched.end(), {e0, e1, o, q});
    }
    setResponse(q, variation);
    return q;
}

std::vector<int> CrackSurface::separateVertex(int v, std::vector<int>& touched) {
    const std::vector<int> ts = vertexTris_[v];
    const int m = int(ts.size());
    touched.push_back(v);
    if (m < 2) return {v};
    std::vector<std::array<int, 2>> others(m);
    for (int i = 0; i < m; ++i) {
        const Triangle& tri = tris_[ts[i]];
        const int c = cornerOf(tri, v);
        others[i] = {tri[(c + 1) % 3], tri[(c + 2) % 3]};
    }
    std::vector<int> group(m);
    std::iota(group.begin(), group.end(), 0);
    auto find = [&](int i) {
        while (group[i] != i) i = group[i] = group[group[i]];
        return i;
    };
    for (int i = 0; i < m; ++i)
        for (int j = i + 1; j < m; ++j)
            for (int w : others[i])
                if ((others[j][0] == w || others[j][1] == w) && !crackEdges_.count(EdgeKey(v, w)))
                    group[find(i)] = find(j);

    // Groups in order of their smallest triangle index; the first keeps v.
    std::map<int, std::vector<int>> byRoot;  // root -> member positions
    for (int i = 0; i < m; ++i) byRoot[find(i)].push_back(i);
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
    std::vector<int> keep;
    for (int i : groups[0]) keep.push_back(ts[i]);
    for (std::size_t g = 1; g < groups.size(); ++g) {
        const int nv = int(points_.size());
        points_.push_back(points_[v]);
        origin_.push_back(origin_[v]);
        copyResponse(v);
        version_.push_back(0);
        vertexTris_.emplace_back();
        for (std::size_t f = 0; f < pointFieldValues_.size(); ++f) {
            std::vector<double>& values = pointFieldValues_[f];
            const int n = componentCount(pointFieldKinds_[f]);
            for (int k = 0; k < n; ++k) values.push_back(values[std::size_t(v) * n + k]);
        }
        for (int i : groups[g]) {
            const int t = ts[i];
            tris_[t][cornerOf(tris_[t], v)] = nv;
            vertexTris_[nv].push_back(t);
            for (int w : others[i]) {
                auto it = crackEdges_.find(EdgeKey(v, w));
                if (it != crackEdges_.end()) crackEdges_[EdgeKey(nv, w)] = it->second;
            }
        }
        copies.push_back(nv);
        touched.push_back(nv);
    }
    vertexTris_[v] = keep;
    // Crack edges (v, w) whose triangles all moved to copies no longer exist.
    for (int i = 0; i < m; ++i)
        for (int w : others[i]) {
            auto it = crackEdges_.find(EdgeKey(v, w));
            if (it != crackEdges_.end() && edgeTriangleCount(v, w) == 0) crackEdges_.erase(it);
        }
    tips_.erase(v);
    return copies;
}

int CrackSurface::crackRoot(int id) const {
    while (crackParent_[id] != id) id = crackParent_[id] = crackParent_[crackParent_[id]];
    return id;
}

void CrackSurface::mergeCracks(int a, int b) {
    a = crackRoot(a);
    b = crackRoot(b);
    if (a != b) crackParent_[std::max(a, b)] = std::min(a, b);
}

int CrackSurface::findOrNewCrackId(int v) {
    auto tip = tips_.find(v);
    if (tip != tips_.end()) return crackRoot(tip->second.crackId);
    int id = -1;
    for (int t : vertexTris_[v]) {
        const Triangle& tri = tris_[t];
        for (int w : tri) {
            if (w == v) continue;
            auto it = crackEdges_.find(EdgeKey(v, w));
            if (it != crackEdges_.end()) id = id < 0 ? crackRoot(it->second) : std::min(id, crackRoot(it->second));
        }
    }
    if (id >= 0) return id;
    crackParent_.push_back(int(crackParent_.size()));
    return int(crackParent_.size()) - 1;
}

bool CrackSurface::splitNode(int v, const PrincipalValue& failure, std::vector<int>& touched) {
    const Fan fan = orderedFan(v);
    if (!fan.valid || fan.tris.size() < 2) return false;
    const Vec3 N = vertexNormal(fan);
    Vec3 planeNormal = failure.direction - failure.direction.dot(N) * N;
    if (planeNormal.norm() < 1e-3) return false;
    planeNormal.normalize();
    const Vec3 crackDir = N.cross(planeNormal);

    const Cut cuts[2] = {findCut(v, fan, planeNormal, crackDir, +1.0), findCut(v, fan, planeNormal, crackDir, -1.0)};
    const int cutCount = int(cuts[0].exists) + int(cuts[1].exists);
    if (cutCount < (fan.closed ? 2 : 1)) return false;
    if (cuts[0].exists && cuts[1].exists && cuts[0].vertex >= 0 && cuts[0].vertex == cuts[1].vertex) return false;

    const double excess = failure.value - threshold(v, failure.direction);
    const int crackId = findOrNewCrackId(v);
    std::vector<int> ends;
    for (const Cut& cut : cuts) {
        if (!cut.exists) continue;
        const int w = cut.vertex >= 0 ? cut.vertex : insertOnEdge(cut.edgeA, cut.edgeB, cut.lambda, touched);
        // A crack that reaches another crack (or that crack's tip) joins it.
        auto tip = tips_.find(w);
        if (tip != tips_.end()) mergeCracks(crackId, tip->second.crackId);
        for (int t : vertexTris_[w])
            for (int x : tris_[t]) {
                auto it = crackEdges_.find(EdgeKey(w, x));
                if (it != crackEdges_.end()) mergeCracks(crackId, it->second);
            }
        crackEdges_[EdgeKey(v, w)] = crackId;
        ends.push_back(w);
    }
    for (int t : vertexTris_[v])
        for (int x : tris_[t]) touched.push_back(x);

    const std::vector<int> copies = separateVertex(v, touched);
    for (int w : ends) {
        const std::vector<int> wCopies = separateVertex(w, touched);
        if (wCopies.size() == 1) {
            Tip& tip = tips_[w];
            tip.boost += params_.propagation * std::max(0.0, excess) * planeNormal * planeNormal.transpose();
            tip.crackId = crackId;
        }
    }
    // Edges marked but still between two triangles (no separation happened) are not cracks.
    bool opened = copies.size() > 1;
    for (int w : ends)
        for (int c : copies) {
            auto it = crackEdges_.find(EdgeKey(c, w));
            if (it != crackEdges_.end() && edgeTriangleCount(c, w) >= 2) crackEdges_.erase(it);
        }
    if (opened && params_.stressShadow > 0.0) {
        for (int w : ends) pendingShadows_.push_back({w, v, w});
        flushShadows(false, &touched);  // all but those ending at a tip
    }
    return opened;
}

// ---------------------------------------------------------------------------------------
// Crack sets

std::map<int, int> CrackSurface::crackNumbers() const {
    // Crack roots numbered 0, 1, ... in the order of their first edge (by vertex ids).
    std::vector<std::pair<EdgeKey, int>> raw(crackEdges_.begin(), crackEdges_.end());
    std::sort(raw.begin(), raw.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::map<int, int> numbers;
    for (const auto& [key, id] : raw) numbers.emplace(crackRoot(id), int(numbers.size()));
    return numbers;
}

std::vector<CrackSurface::CrackEdge> CrackSurface::crackEdges() const {
    const std::map<int, int> numbers = crackNumbers();
    std::vector<CrackEdge> out;
    for (const auto& [key, id] : crackEdges_) out.push_back({key.a, key.b, numbers.at(crackRoot(id))});
    std::sort(out.begin(), out.end(), [](const CrackEdge& x, const CrackEdge& y) {
        return x.a < y.a || (x.a == y.a && x.b < y.b);
    });
    return out;
}

int CrackSurface::crackCount() const {
    std::set<int> roots;
    for (const auto& [key, id] : crackEdges_) roots.insert(crackRoot(id));
    return int(roots.size());
}

std::vector<int> CrackSurface::tipVertices() const {
    std::vector<int> out;
    for (const auto& [v, tip] : tips_) out.push_back(v);
    std::sort(out.begin(), out.end());
    return out;
}

CrackSet CrackSurface::crackSet() const {
    // One crack point per origin (copies share it), numbered in origin order.
    const std::map<int, int> numbers = crackNumbers();
    std::map<std::pair<int, int>, int> edges;  // (origin a < origin b) -> crack number
    std::map<int, int> pointIndex;             // origin -> crack point
    for (const auto& [key, id] : crackEdges_) {
        const int a = origin_[key.a], b = origin_[key.b];
        edges.emplace(std::make_pair(std::min(a, b), std::max(a, b)), numbers.at(crackRoot(id)));
        pointIndex.emplace(a, -1);
        pointIndex.emplace(b, -1);
    }
    for (const auto& [v, tip] : tips_) pointIndex.emplace(origin_[v], -1);
    CrackSet set;
    for (auto& [o, index] : pointIndex) {
        index = int(set.points.size());
        set.points.push_back(points_[o]);
    }
    for (const auto& [ab, number] : edges) set.edges.push_back({pointIndex[ab.first], pointIndex[ab.second], number});
    for (int v : tipVertices()) {
        const Tip& tip = tips_.at(v);
        auto it = numbers.find(crackRoot(tip.crackId));
        const int number = it != numbers.end() ? it->second : int(numbers.size());  // a tip without edges
        set.tips.push_back({pointIndex[origin_[v]], number, tip.boost});
    }
    return set;
}

int CrackSurface::applyCrackSet(const CrackSet& cracks, double tolerance) {
    if (tolerance < 0) {
        Vec3 mn = Vec3::Constant(1e300), mx = Vec3::Constant(-1e300);
        for (const Vec3& p : points_) { mn = mn.cwiseMin(p); mx = mx.cwiseMax(p); }
        tolerance = 1e-9 * std::max((mx - mn).norm(), 1e-300);
    }
    // Hash grid of the mesh points with cells larger than the tolerance.
    const double cell = 4.0 * tolerance;
    auto keyOf = [&](const Vec3& p) {
        return std::array<long long, 3>{(long long)std::floor(p.x() / cell), (long long)std::floor(p.y() / cell),
                                        (long long)std::floor(p.z() / cell)};
    };
    std::map<std::array<long long, 3>, std::vector<int>> grid;
    for (int v = 0; v < int(points_.size()); ++v) grid[keyOf(points_[v])].push_back(v);
    std::vector<std::vector<int>> matches(cracks.points.size());
    for (std::size_t i = 0; i < cracks.points.size(); ++i) {
        const auto k = keyOf(cracks.points[i]);
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dz = -1; dz <= 1; ++dz) {
                    auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
                    if (it == grid.end()) continue;
                    for (int v : it->second)
                        if ((points_[v] - cracks.points[i]).norm() <= tolerance) matches[i].push_back(v);
                }
        std::sort(matches[i].begin(), matches[i].end());
    }

    std::map<int, int> idMap;  // crack id in the set -> raw id here
    auto rawId = [&](int setId) {
        auto it = idMap.find(setId);
        if (it != idMap.end()) return it->second;
        crackParent_.push_back(int(crackParent_.size()));
        return idMap[setId] = int(crackParent_.size()) - 1;
    };
    int missing = 0;
    std::set<int> endpoints;
    for (const CrackSet::Edge& e : cracks.edges) {
        bool found = false;
        if (e.a >= 0 && e.b >= 0 && e.a < int(matches.size()) && e.b < int(matches.size()))
            for (int va : matches[e.a])
                for (int vb : matches[e.b])
                    if (va != vb && edgeTriangleCount(va, vb) > 0) {
                        crackEdges_[EdgeKey(va, vb)] = rawId(e.crackId);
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
            for (int w : matches[tip.point]) single = single && (w == v || vertexTris_[w].empty());
            if (!single || vertexTris_[v].empty()) continue;
            tips_[v] = {tip.boost, rawId(tip.crackId)};
        }
    }
    version_.resize(points_.size(), 0);
    shadowAllCrackEdges();
    return missing;
}

int CrackSurface::openMarkedEdges(const std::set<int>& endpoints) {
    std::vector<int> touched;
    for (int v : endpoints) separateVertex(v, touched);
    // Edges still between two triangles could not be opened.
    std::vector<EdgeKey> interior;
    for (const auto& [key, id] : crackEdges_)
        if (edgeTriangleCount(key.a, key.b) >= 2) interior.push_back(key);
    std::sort(interior.begin(), interior.end());
    std::set<std::pair<int, int>> lostPairs;
    for (const EdgeKey& key : interior) {
        crackEdges_.erase(key);
        const int a = origin_[key.a], b = origin_[key.b];
        lostPairs.insert({std::min(a, b), std::max(a, b)});
    }
    version_.resize(points_.size(), 0);
    return int(lostPairs.size());
}

int CrackSurface::applyCrackEdges(const std::vector<CrackEdge>& edges) {
    std::map<int, int> idMap;  // given crack id -> raw id here
    int missing = 0;
    std::set<int> endpoints;
    for (const CrackEdge& e : edges) {
        const bool valid = e.a >= 0 && e.b >= 0 && e.a < pointCount() && e.b < pointCount() && e.a != e.b;
        if (!valid || edgeTriangleCount(e.a, e.b) == 0) {
            ++missing;
            continue;
        }
        auto it = idMap.find(e.crackId);
        if (it == idMap.end()) {
            crackParent_.push_back(int(crackParent_.size()));
            it = idMap.emplace(e.crackId, int(crackParent_.size()) - 1).first;
        }
        crackEdges_[EdgeKey(e.a, e.b)] = it->second;
        endpoints.insert(e.a);
        endpoints.insert(e.b);
    }
    missing += openMarkedEdges(endpoints);
    shadowAllCrackEdges();
    return missing;
}

// ---------------------------------------------------------------------------------------
// Output

TriangleMesh CrackSurface::cutMesh() const {
    TriangleMesh mesh;
    mesh.points = points_;
    mesh.triangles = tris_;
    for (std::size_t f = 0; f < pointFieldNames_.size(); ++f) {
        Field field;
        field.kind = pointFieldKinds_[f];
        field.values = pointFieldValues_[f];
        mesh.pointData[pointFieldNames_[f]] = std::move(field);
    }
    for (const auto& [name, source] : inputFields_.triangleData) {
        const int n = source.components();
        Field field = makeField(source.kind, tris_.size());
        for (std::size_t t = 0; t < tris_.size(); ++t)
            for (int k = 0; k < n; ++k) field.values[t * n + k] = source.values[std::size_t(parent_[t]) * n + k];
        mesh.triangleData[name] = std::move(field);
    }
    return mesh;
}

}  // namespace crevasse::cracks
