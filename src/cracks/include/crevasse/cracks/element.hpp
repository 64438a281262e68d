// One triangle of the crack model (Iben & O'Brien 2006, thesis 3.3.1): its planar frame,
// the barycentric matrix beta, the forces a constant 2x2 stress exerts on its corners, and
// the separation tensor assembled at a node from those forces.
//
// Conventions (equation numbers of the thesis):
// - Frame: u along the first edge (corner 0 -> 1), n the unit normal, v = n x u. The local
//   2D corner coordinates m_i are taken relative to the centroid, so beta = [G | 1/3]
//   with the gradient block G (rows: d b_i / d(x, y)) orthogonal to (1, 1, 1).
// - beta = [m1 m2 m3; 1 1 1]^-1 (3.7); beta_jl for l = 0, 1 is the in-plane gradient of
//   the barycentric coordinate b_j.
// - f_i = -A sum_j p_j sum_kl beta_jl beta_ik sigma_kl (3.8) = -A D sigma grad b_i, where
//   D = sum_j p_j beta_j,0:2 is the 3x2 map from frame to world (the frame itself when
//   beta is not clamped).
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <Eigen/Core>

#include <array>

namespace crevasse::cracks {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;

struct ElementFrame {
    Vec3 centroid = Vec3::Zero();
    Vec3 u = Vec3::UnitX(), v = Vec3::UnitY(), n = Vec3::UnitZ();
    std::array<Vec2, 3> local;  // corner coordinates m_i in (u, v) about the centroid
    double area = 0.0;
    Mat32 axes() const { Mat32 e; e << u, v; return e; }
};

// Frame of the triangle (p0, p1, p2); area 0 (and an arbitrary frame) if degenerate.
ElementFrame makeFrame(const std::array<Vec3, 3>& p);

// beta (3.7) for corner coordinates m; the matrix must be invertible (non-zero area).
Mat3 barycentricMatrix(const std::array<Vec2, 3>& m);

// Whether beta (3.7) can be built on the triangle without dividing by (nearly) zero: the
// determinant of its frame coordinates (twice its area) above kSoundShape times its longest
// edge squared, i.e. no angle below ~1e-12 rad. Decided without any division. A split of
// a sliver's edge can leave children whose determinant rounds to zero (beta = M^-1 then
// divides by zero: a trapped floating-point exception inside the solver).
inline constexpr double kSoundShape = 1e-12;
bool hasSoundFrame(const std::array<Vec3, 3>& p);

// Largest singular value kappa of beta (3.16).
double largestSingularValue(const Mat3& beta);

// Caps the singular values of beta at kappaMax and rebuilds it (3.17). Unchanged when
// all singular values are below the cap (or kappaMax <= 0, meaning no clamp).
Mat3 clampSingularValues(const Mat3& beta, double kappaMax);

// Everything the force and relaxation formulas need of one element.
struct ElementOperator {
    double area = 0.0;
    Mat32 gradients = Mat32::Zero();  // row i: grad b_i in the frame (beta_i,0:2, possibly clamped)
    Mat32 toWorld = Mat32::Zero();    // D = sum_j p_j beta_j,0:2
};

ElementOperator makeOperator(const std::array<Vec3, 3>& p, const ElementFrame& frame, double kappaMax);

// Eq. 3.8 on one corner, the one place it is written: f += D (sigma ag), with
// ag = -A grad b_c of the corner and D = toWorld. Plain doubles, so that the node
// responses and split decisions (cornerForce) and the relaxation's hot loop over all
// elements (CrackStress::relax) round alike, bit for bit.
inline void addCornerForce(const double (&D)[3][2], const double (&ag)[2], double s00, double s01, double s10,
                           double s11, double* f) {
    const double a0 = s00 * ag[0] + s01 * ag[1];
    const double a1 = s10 * ag[0] + s11 * ag[1];
    f[0] += D[0][0] * a0 + D[0][1] * a1;
    f[1] += D[1][0] * a0 + D[1][1] * a1;
    f[2] += D[2][0] * a0 + D[2][1] * a1;
}

// Force of a constant stress (2x2 in the frame) on corner c (3.8): -A D sigma grad b_c.
inline Vec3 cornerForce(const ElementOperator& op, const Mat2& sigma, int c) {
    const double D[3][2] = {{op.toWorld(0, 0), op.toWorld(0, 1)},
                            {op.toWorld(1, 0), op.toWorld(1, 1)},
                            {op.toWorld(2, 0), op.toWorld(2, 1)}};
    const double ag[2] = {-op.area * op.gradients(c, 0), -op.area * op.gradients(c, 1)};
    double f[3] = {0.0, 0.0, 0.0};
    addCornerForce(D, ag, sigma(0, 0), sigma(0, 1), sigma(1, 0), sigma(1, 1), f);
    return Vec3(f[0], f[1], f[2]);
}
// The same on the three corners.
std::array<Vec3, 3> nodeForces(const ElementOperator& op, const Mat2& sigma);

// Tensile and compressive parts by the eigen-decomposition of sigma (3.9, 3.10).
struct StressParts {
    Mat2 tensile = Mat2::Zero();
    Mat2 compressive = Mat2::Zero();
};
StressParts splitStress(const Mat2& sigma);

// m(x) = x x^T / |x|, zero for x = 0.
Mat3 outerOverNorm(const Vec3& x);

// Per-node accumulation of the separation tensor (2.29):
// zeta = 1/2 ( -m(sum f+) + sum m(f+) + m(sum f-) - sum m(f-) ).
struct SeparationSums {
    Vec3 tensileSum = Vec3::Zero();
    Vec3 compressiveSum = Vec3::Zero();
    Mat3 tensileOuter = Mat3::Zero();
    Mat3 compressiveOuter = Mat3::Zero();

    void addTensile(const Vec3& force) {
        tensileSum += force;
        tensileOuter += outerOverNorm(force);
    }
    void addCompressive(const Vec3& force) {
        compressiveSum += force;
        compressiveOuter += outerOverNorm(force);
    }
    void add(const Vec3& tensileForce, const Vec3& compressiveForce) {
        addTensile(tensileForce);
        addCompressive(compressiveForce);
    }
    Mat3 tensor() const {
        return 0.5 * (-outerOverNorm(tensileSum) + tensileOuter + outerOverNorm(compressiveSum) - compressiveOuter);
    }
};

// Largest eigenvalue of a symmetric 3x3 tensor and its unit eigenvector.
struct PrincipalValue {
    double value = 0.0;
    Vec3 direction = Vec3::UnitX();
};
PrincipalValue largestEigen(const Mat3& zeta);

// Cheap upper bound of the largest eigenvalue (Gershgorin), to skip most eigen-solves.
double largestEigenBound(const Mat3& zeta);

// Stress conversions between a frame and world coordinates: sigma = E^T S E, S = E sigma E^T
// (3.11, 3.20-3.22 with E = [u v] the in-plane direction cosines).
Mat2 toFrame(const Mat3& worldStress, const ElementFrame& frame);
Mat3 toWorld(const Mat2& sigma, const ElementFrame& frame);
// Stress of a parent element expressed in the frame of a coplanar child (3.11).
Mat2 rotateIntoChild(const Mat2& sigma, const ElementFrame& parent, const ElementFrame& child);

}  // namespace crevasse::cracks
