// The stress solver of CrackSurface: node responses and thresholds, the stress shadow,
// the separation tensor (2.29) from the element forces (3.8), and relaxation (3.14, 3.15).
#include "crevasse/cracks/crackSurface.hpp"

#include "crackSurfaceDetail.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace crevasse::cracks {

using namespace detail;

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
    for (int t : mesh_.pointTriangles[v]) N += frames_[t].area * frames_[t].n;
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
        for (int t : mesh_.pointTriangles[v]) {
            const Vec2 dl(d.dot(frames_[t].u), d.dot(frames_[t].v));
            const Mat2 unit = dl * dl.transpose();
            sums.add(cornerForce(ops_[t], unit, cornerOf(mesh_.triangles[t], v)), Vec3::Zero());
        }
        const double r = mesh_.pointTriangles[v].size() < 2 ? 0.0 : std::max(0.0, largestEigen(sums.tensor()).value);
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

void CrackSurface::addToShadowGrid(int t) { shadowGrid_.insert(frames_[t].centroid, t); }

void CrackSurface::shadowAcross(int a, int b, std::vector<int>* touched, bool arrestedAtB) {
    // Shear lag in a brittle layer (Hutchinson & Suo 1992): beside a straight crack the
    // traction across it, sigma_nn and sigma_nt, recovers as 1 - exp(-x/L) with the distance
    // x; sigma_tt along the crack is untouched, and a crack in compression carries its
    // normal stress. An element is shadowed by its nearest crack edge: one its centroid
    // projects onto, or an end of one seen within 45 degrees of the edge's normal (so the
    // wedges outside the kinks of a crack are covered; ahead of a crack nothing is). That is
    // a distance in metres, the same on any mesh.
    const double L = params_.stressShadow;
    const Vec3 P = mesh_.points[a], d = mesh_.points[b] - mesh_.points[a];
    const double len2 = d.squaredNorm();
    if (!(len2 > 0.0)) return;
    Vec3 N = Vec3::Zero();
    for (int t : mesh_.pointTriangles[a]) N += frames_[t].area * frames_[t].n;
    for (int t : mesh_.pointTriangles[b]) N += frames_[t].area * frames_[t].n;
    const Vec3 nWorld = d.cross(N);
    if (!(nWorld.norm() > 0.0)) return;
    const Vec3 n = nWorld.normalized();
    const double reach = kShadowReach * L;
    const Vec3 lo = P.cwiseMin(mesh_.points[b]) - Vec3::Constant(reach), hi = P.cwiseMax(mesh_.points[b]) + Vec3::Constant(reach);
    shadowStamp_.resize(mesh_.triangles.size(), 0);
    ++shadowVisit_;
    shadowGrid_.forEachInBox(lo, hi, [&](int t) {
        if (shadowStamp_[t] == shadowVisit_) return;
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
        double& nearest = shadowDistance_[t][shadowBin(t, n)];
        if (x < nearest) nearest = x;
        if (!(x < 1e300) && !(*std::min_element(shadowDistance_[t].begin(), shadowDistance_[t].end()) < 1e300)) return;
        const Vec3 before = sigma_[t];
        applyShadow(t);
        // Only a real change sends the corners back to the queue.
        if (touched && (sigma_[t] - before).norm() > 1e-6 * unshadowed_[t].norm())
            for (int c : mesh_.triangles[t]) touched->push_back(c);
    });
}

int CrackSurface::shadowBin(int t, const Vec3& normal) const {
    const Vec3& a = shadowAxis_[t];
    const Vec3 b = frames_[t].n.cross(a);
    double angle = std::atan2(normal.dot(b), normal.dot(a));  // of the edge normal, mod 180 degrees
    if (angle < 0.0) angle += kPi;
    int bin = int(std::floor(angle / kPi * kShadowBins + 0.5));
    return ((bin % kShadowBins) + kShadowBins) % kShadowBins;
}

void CrackSurface::applyShadow(int t) {
    // Each family of cracks relieves the traction across itself: with n the main crack
    // direction near the element (from shadowDirections_) and t along it, x_n the distance to
    // the nearest crack edge whose normal lies within 45 degrees of n and x_t to the nearest
    // one within 45 degrees of t,
    //   s_nn -> (1 - exp(-x_n/L)) s_nn   (if s_nn > 0),   s_tt -> (1 - exp(-x_t/L)) s_tt   (if s_tt > 0),
    //   s_nt -> (1 - exp(-x_n/L)) (1 - exp(-x_t/L)) s_nt   (each factor only where its normal stress is tensile).
    // With one family (parallel cracks, a single crack) this is the single-crack shadow; in
    // the corner where a crack meets another at a T both tractions go, so the stress inside
    // a crack polygon is relieved in every direction.
    const Mat2 s = unpack(unshadowed_[t]);
    sigma_[t] = unshadowed_[t];
    const Eigen::SelfAdjointEigenSolver<Mat2> directions(shadowDirections_[t]);
    if (!(directions.eigenvalues()(1) > 0.0)) return;
    const Vec2 nl = directions.eigenvectors().col(1);
    const Vec2 tl(-nl.y(), nl.x());
    // Angle of n about the element's shadow axis, in bins.
    const Vec3 nWorld = nl.x() * frames_[t].u + nl.y() * frames_[t].v;
    const Vec3& a = shadowAxis_[t];
    double angle = std::atan2(nWorld.dot(frames_[t].n.cross(a)), nWorld.dot(a)) / kPi * kShadowBins;
    double xn = 1e300, xt = 1e300;
    for (int k = 0; k < kShadowBins; ++k) {
        double offset = std::fmod(std::abs(k - angle), double(kShadowBins));  // bins between n and bin k, mod 180 degrees
        offset = std::min(offset, kShadowBins - offset);
        if (offset <= 0.25 * kShadowBins) xn = std::min(xn, shadowDistance_[t][k]);
        else xt = std::min(xt, shadowDistance_[t][k]);
    }
    double snn = nl.dot(s * nl), snt = nl.dot(s * tl), stt = tl.dot(s * tl);
    const double L = params_.stressShadow;
    if (snn > 0.0 && xn < 1e300) {
        const double keep = 1.0 - std::exp(-xn / L);
        snn *= keep;
        snt *= keep;
    }
    if (stt > 0.0 && xt < 1e300) {
        const double keep = 1.0 - std::exp(-xt / L);
        stt *= keep;
        snt *= keep;
    }
    sigma_[t] = pack(snn * nl * nl.transpose() + stt * tl * tl.transpose() + snt * (nl * tl.transpose() + tl * nl.transpose()));
}

void CrackSurface::flushShadows(bool all, std::vector<int>* touched) {
    std::vector<std::array<int, 3>> waiting;
    for (const auto& p : pendingShadows_) {
        if (!all && registry_.tips.count(p[0])) waiting.push_back(p);
        else shadowAcross(p[1], p[2], touched, registry_.tips.count(p[0]) > 0);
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
    for (const auto& [key, id] : registry_.edges) keys.push_back(key);
    std::sort(keys.begin(), keys.end());
    // Coincident copies of one crack edge (its two lips) shadow once.
    std::set<std::pair<int, int>> done;
    for (const EdgeKey& key : keys) {
        const int a = origin_[key.a], b = origin_[key.b];
        if (!done.insert({std::min(a, b), std::max(a, b)}).second) continue;
        shadowAcross(key.a, key.b, nullptr, false);
    }
}

// ---------------------------------------------------------------------------------------
// Failure

Mat3 CrackSurface::rawSeparation(int v) const {
    SeparationSums sums;
    for (int t : mesh_.pointTriangles[v]) {
        const int c = cornerOf(mesh_.triangles[t], v);
        const StressParts parts = splitStress(stress(t));
        sums.add(cornerForce(ops_[t], parts.tensile, c), cornerForce(ops_[t], parts.compressive, c));
    }
    return sums.tensor();
}

Mat3 CrackSurface::separationTensor(int v) const {
    Mat3 zeta = rawSeparation(v);
    auto it = registry_.tips.find(v);
    if (it != registry_.tips.end()) zeta += it->second.boost;
    return zeta;
}

// zeta at every node (eq. 2.29 with the forces of 3.8), the same SeparationSums and
// cornerForce as rawSeparation, here accumulated triangle by triangle.
void CrackSurface::computeAllSeparation(std::vector<Mat3>& zeta) const {
    const int nP = int(mesh_.points.size());
    std::vector<SeparationSums>& sums = sumsScratch_;
    sums.assign(std::size_t(nP), SeparationSums{});
    for (int t = 0; t < int(mesh_.triangles.size()); ++t) {
        const StressParts parts = splitStress(stress(t));
        const bool hasTension = parts.tensile.squaredNorm() > 0.0, hasCompression = parts.compressive.squaredNorm() > 0.0;
        for (int c = 0; c < 3; ++c) {
            SeparationSums& s = sums[std::size_t(mesh_.triangles[t][c])];
            if (hasTension) s.addTensile(cornerForce(ops_[t], parts.tensile, c));
            if (hasCompression) s.addCompressive(cornerForce(ops_[t], parts.compressive, c));
        }
    }
    zeta.resize(nP);
    for (int v = 0; v < nP; ++v) zeta[v] = sums[std::size_t(v)].tensor();
    for (const auto& [v, tip] : registry_.tips) zeta[v] += tip.boost;
}

int CrackSurface::countFailingNodes() const {
    std::vector<Mat3> zeta;
    computeAllSeparation(zeta);
    int count = 0;
    for (int v = 0; v < int(mesh_.points.size()); ++v) {
        if (mesh_.pointTriangles[v].size() < 2 || largestEigenBound(zeta[v]) <= toughness_[v]) continue;
        const PrincipalValue pv = largestEigen(zeta[v]);
        if (pv.value > threshold(v, pv.direction)) ++count;
    }
    return count;
}

namespace {

// Forces of one element with stress (sxx, sxy, syy) on its corners (3.8), added to force:
// cornerForce's f = -A D sigma grad b_c on the flat copy of the operators (ag = -A grad b),
// for the relaxation's hot loop (the 100k-triangle bench frame). The two differ only in the
// order of rounding; changing either would change every result in the last bits.
// Test CrackGrowth.RelaxationStepUsesTheElementForcesOfEq38 holds them together.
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
    const std::size_t nP = mesh_.points.size(), nT = mesh_.triangles.size();
    const double dt = params_.relaxationRate;
    const RelaxElement* __restrict el = relaxElements_.data();
    const int* __restrict tris = mesh_.triangles[0].data();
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

}  // namespace crevasse::cracks
