// The stress solver of a CrackSurface (crackStress.hpp): set-up, element splits, node
// responses and thresholds, the separation tensor (2.29) from the element forces (3.8), and
// relaxation (3.14, 3.15). The stress shadow is in crackShadow.cpp.
#include "crevasse/cracks/crackStress.hpp"

#include "crackSurfaceDetail.hpp"
#include "crevasse/surface/random.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace crevasse::cracks {

using namespace detail;

// ---------------------------------------------------------------------------------------
// Set-up

CrackStress::CrackStress(const EditableMesh& mesh, const TriangleMesh& input, const CrackParameters& params)
    : params_(params), rng_(params.seed) {
    const int nP = int(mesh.points.size()), nT = int(mesh.triangles.size());
    // The toughness variation of each node at its material point's reference position.
    const auto reference = input.pointData.find(kReferencePositionField);
    const bool hasReference = reference != input.pointData.end() && reference->second.kind == FieldKind::vector &&
                              reference->second.values.size() == std::size_t(nP) * 3;
    std::vector<double> variation(nP);
    for (int v = 0; v < nP; ++v) {
        const double* X = hasReference ? &reference->second.values[std::size_t(v) * 3] : nullptr;
        variation[v] = drawVariation(X ? Vec3(X[0], X[1], X[2]) : mesh.points[v]);
    }

    // kappa_avg from the input triangles (3.16), then every operator is clamped to it. The
    // mean is taken over kappa_i capped at clampFactor x their median, so that a few slivers
    // (raw marching-cubes output has some with kappa ~1e5 x the median) cannot raise the cap;
    // without such outliers this is the plain mean of eq 3.16.
    frames_.resize(nT);
    ops_.resize(nT);
    relaxElements_.resize(nT);
    std::vector<double> kappa(nT);
    for (int t = 0; t < nT; ++t) {
        const std::array<Vec3, 3> p{mesh.points[mesh.triangles[t][0]], mesh.points[mesh.triangles[t][1]], mesh.points[mesh.triangles[t][2]]};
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
    for (int t = 0; t < nT; ++t) updateElement(mesh, t);
    for (int v = 0; v < nP; ++v) setResponse(mesh, v, variation[v]);

    sigma_.assign(nT, Vec3::Zero());
    setInitialStress(mesh, input);

    setUpShadow();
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
    return unitInterval(z);
}

}  // namespace

double materialVariation(const CrackParameters& params, const Vec3& referencePosition) {
    // The strength's scatter is a field of the material, not of the mesh nodes (a node per
    // draw would make the weakest node of a finer mesh weaker, and a node re-tiled in the
    // next frame would draw anew): uniform values on a lattice of spacing flawSpacing (or
    // stressShadow), trilinearly interpolated at the material point.
    const double h = strengthFieldSpacing(params);
    if (!(h > 0.0)) return 1.0;  // no length: only allowed without scatter (validate)
    const Vec3 g = referencePosition / h;
    const long long i = (long long)std::floor(g.x()), j = (long long)std::floor(g.y()), k = (long long)std::floor(g.z());
    const double fx = g.x() - i, fy = g.y() - j, fz = g.z() - k;
    double u = 0.0;
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            for (int c = 0; c < 2; ++c)
                u += (a ? fx : 1 - fx) * (b ? fy : 1 - fy) * (c ? fz : 1 - fz) *
                     latticeUniform(params.seed, i + a, j + b, k + c);
    return 1.0 + params.toughnessVariation * (2.0 * u - 1.0);
}

double CrackStress::drawVariation(const Vec3& referencePosition) {
    if (params_.tensileStrength > 0.0) return materialVariation(params_, referencePosition);
    return 1.0 + params_.toughnessVariation * (2.0 * uniform01(rng_) - 1.0);
}

void CrackStress::setInitialStress(const EditableMesh& mesh, const TriangleMesh& input) {
    const StressSource& s = params_.stress;
    const int nT = int(mesh.triangles.size());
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
                for (int c : mesh.triangles[t]) xi += symmTensorAt(pnt->second, c) / 3.0;
            }
            if (!xi.allFinite())
                throw CrackInputError("stress field '" + s.fieldName + "' is not finite at " +
                                      elementName(onTriangles ? "triangle" : "a corner of triangle", t));
            sigma_[t] = pack(s.scale * toFrame(xi, frames_[t]));
        }
    }
}

void CrackStress::updateElement(const EditableMesh& mesh, int t) {
    const std::array<Vec3, 3> p{mesh.points[mesh.triangles[t][0]], mesh.points[mesh.triangles[t][1]], mesh.points[mesh.triangles[t][2]]};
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

Mat2 CrackStress::stress(int t) const { return unpack(sigma_[t]); }
Mat3 CrackStress::worldStress(int t) const { return toWorld(stress(t), frames_[t]); }

void CrackStress::splitElement(const EditableMesh& mesh, int t, int t2) {
    // t's frame and stresses are still its own until its children are updated here.
    const ElementFrame parentFrame = frames_[t];
    const Mat2 parentStress = stress(t);
    const bool shadows = shadowCell_ > 0.0;
    const Mat2 parentUnshadowed = shadows ? unpack(unshadowed_[t]) : Mat2::Zero();
    const Mat2 parentDirections = shadows ? shadowDirections_[t] : Mat2::Zero();
    frames_.emplace_back();
    ops_.emplace_back();
    relaxElements_.emplace_back();
    sigma_.emplace_back();
    for (int child : {t, t2}) {
        updateElement(mesh, child);
        sigma_[child] = pack(rotateIntoChild(parentStress, parentFrame, frames_[child]));
        if (shadows) {
            if (child == t2) {
                unshadowed_.emplace_back();
                shadowDistance_.push_back(shadowDistance_[t]);
                shadowAxis_.push_back(shadowAxis_[t]);
                shadowDirections_.push_back(Mat2::Zero());
            }
            unshadowed_[child] = pack(rotateIntoChild(parentUnshadowed, parentFrame, frames_[child]));
            shadowDirections_[child] = rotateIntoChild(parentDirections, parentFrame, frames_[child]);
            addToShadowGrid(child);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Nodes

void CrackStress::setResponse(const EditableMesh& mesh, int v, double variation) {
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
    for (int t : mesh.pointTriangles[v]) N += frames_[t].area * frames_[t].n;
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
        for (int t : mesh.pointTriangles[v]) {
            const Vec2 dl(d.dot(frames_[t].u), d.dot(frames_[t].v));
            const Mat2 unit = dl * dl.transpose();
            sums.add(cornerForce(ops_[t], unit, cornerOf(mesh.triangles[t], v)), Vec3::Zero());
        }
        const double r = mesh.pointTriangles[v].size() < 2 ? 0.0 : std::max(0.0, largestEigen(sums.tensor()).value);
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
    // No response (fewer than two triangles, no area): no stress scales to a strength here
    if (!hasResponse(v)) toughness_[v] = std::numeric_limits<double>::infinity();
}

void CrackStress::copyResponse(int from) {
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

double CrackStress::threshold(int v, const Vec3& direction) const {
    if (!(params_.tensileStrength > 0.0)) return toughness_[v];
    if (!hasResponse(v)) return std::numeric_limits<double>::infinity();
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

// ---------------------------------------------------------------------------------------
// Failure

Mat3 CrackStress::rawSeparation(const EditableMesh& mesh, int v) const {
    SeparationSums sums;
    for (int t : mesh.pointTriangles[v]) {
        const int c = cornerOf(mesh.triangles[t], v);
        const StressParts parts = splitStress(stress(t));
        sums.add(cornerForce(ops_[t], parts.tensile, c), cornerForce(ops_[t], parts.compressive, c));
    }
    return sums.tensor();
}

Mat3 CrackStress::separationTensor(const EditableMesh& mesh, const CrackRegistry& registry, int v) const {
    Mat3 zeta = rawSeparation(mesh, v);
    auto it = registry.tips.find(v);
    if (it != registry.tips.end()) zeta += it->second.boost;
    return zeta;
}

// zeta at every node (eq. 2.29 with the forces of 3.8), the same SeparationSums and
// cornerForce as rawSeparation, here accumulated triangle by triangle.
void CrackStress::computeAllSeparation(const EditableMesh& mesh, const CrackRegistry& registry, std::vector<Mat3>& zeta) const {
    const int nP = int(mesh.points.size());
    std::vector<SeparationSums>& sums = sumsScratch_;
    sums.assign(std::size_t(nP), SeparationSums{});
    for (int t = 0; t < int(mesh.triangles.size()); ++t) {
        const StressParts parts = splitStress(stress(t));
        const bool hasTension = parts.tensile.squaredNorm() > 0.0, hasCompression = parts.compressive.squaredNorm() > 0.0;
        for (int c = 0; c < 3; ++c) {
            SeparationSums& s = sums[std::size_t(mesh.triangles[t][c])];
            if (hasTension) s.addTensile(cornerForce(ops_[t], parts.tensile, c));
            if (hasCompression) s.addCompressive(cornerForce(ops_[t], parts.compressive, c));
        }
    }
    zeta.resize(nP);
    for (int v = 0; v < nP; ++v) zeta[v] = sums[std::size_t(v)].tensor();
    for (const auto& [v, tip] : registry.tips) zeta[v] += tip.boost;
}

int CrackStress::countFailingNodes(const EditableMesh& mesh, const CrackRegistry& registry) const {
    std::vector<Mat3> zeta;
    computeAllSeparation(mesh, registry, zeta);
    int count = 0;
    for (int v = 0; v < int(mesh.points.size()); ++v) {
        if (mesh.pointTriangles[v].size() < 2 || largestEigenBound(zeta[v]) <= toughness_[v]) continue;
        const PrincipalValue pv = largestEigen(zeta[v]);
        if (pv.value > threshold(v, pv.direction)) ++count;
    }
    return count;
}

// ---------------------------------------------------------------------------------------
// Relaxation

namespace {

// Forces of one element with stress (sxx, sxy, syy) on its corners (3.8), added to force:
// addCornerForce, the same arithmetic as cornerForce, on the flat copy of the operators.
template <class Element>
inline void addElementForces(const Element& e, const int* tri, double sxx, double sxy, double syy,
                             double* __restrict force) {
    for (int c = 0; c < 3; ++c) addCornerForce(e.D, e.ag[c], sxx, sxy, sxy, syy, force + 3 * std::size_t(tri[c]));
}

}  // namespace

void CrackStress::relax(const EditableMesh& mesh, int steps) {
    if (steps <= 0 || params_.relaxationRate == 0.0) return;
    const std::size_t nP = mesh.points.size(), nT = mesh.triangles.size();
    const double dt = params_.relaxationRate;
    const RelaxElement* __restrict el = relaxElements_.data();
    const int* __restrict tris = mesh.triangles[0].data();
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
