// Element algebra of the crack model: beta, node forces, stress split, separation tensor.
#include "crevasse/cracks/crackSurface.hpp"
#include "crevasse/cracks/element.hpp"
#include "crevasse/testSupport/testMeshes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

using namespace crevasse;
using namespace crevasse::cracks;

namespace {

std::array<Vec3, 3> someTriangle() { return {Vec3(0.1, 0.2, 0.3), Vec3(1.3, 0.4, 0.1), Vec3(0.5, 1.1, 0.9)}; }

}  // namespace

TEST(CrackElement, BetaMapsCornersToBarycentricUnitVectors) {
    const ElementFrame f = makeFrame(someTriangle());
    const Mat3 beta = barycentricMatrix(f.local);
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d b = beta * Eigen::Vector3d(f.local[i].x(), f.local[i].y(), 1.0);
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(b(j), i == j ? 1.0 : 0.0, 1e-12);
    }
    // Gradients of barycentric coordinates sum to zero; the offsets are 1/3 about the centroid.
    EXPECT_NEAR(beta.leftCols<2>().colwise().sum().norm(), 0.0, 1e-12);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(beta(j, 2), 1.0 / 3.0, 1e-12);
    // Frame: orthonormal, normal along the cross product.
    EXPECT_NEAR(f.u.dot(f.v), 0.0, 1e-14);
    EXPECT_NEAR(f.u.norm(), 1.0, 1e-14);
    const auto p = someTriangle();
    EXPECT_NEAR(f.n.dot((p[1] - p[0]).cross(p[2] - p[0]).normalized()), 1.0, 1e-14);
}

TEST(CrackElement, IsotropicForcesPointToOppositeEdgesWithHalfTheirLength) {
    const auto p = someTriangle();
    const ElementFrame f = makeFrame(p);
    const ElementOperator op = makeOperator(p, f, 0.0);
    const double c = 2.5;
    const auto forces = nodeForces(op, c * Mat2::Identity());
    Vec3 total = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
        total += forces[i];
        const Vec3 opposite = p[(i + 2) % 3] - p[(i + 1) % 3];
        // |f_i| = c |opposite edge| / 2, perpendicular to that edge, pointing from the node toward it.
        EXPECT_NEAR(forces[i].norm(), 0.5 * c * opposite.norm(), 1e-12);
        EXPECT_NEAR(forces[i].dot(opposite), 0.0, 1e-12);
        EXPECT_GT(forces[i].dot(p[(i + 1) % 3] - p[i]), 0.0);
        EXPECT_NEAR(forces[i].dot(f.n), 0.0, 1e-12);
    }
    EXPECT_NEAR(total.norm(), 0.0, 1e-12);
}

TEST(CrackElement, StressSplitsIntoTensileAndCompressiveParts) {
    Mat2 s;
    s << 1.0, 2.0, 2.0, -2.0;  // eigenvalues 2 and -3
    const StressParts parts = splitStress(s);
    EXPECT_NEAR((parts.tensile + parts.compressive - s).norm(), 0.0, 1e-12);
    Eigen::SelfAdjointEigenSolver<Mat2> ep(parts.tensile), em(parts.compressive);
    EXPECT_NEAR(ep.eigenvalues()(1), 2.0, 1e-12);
    EXPECT_NEAR(ep.eigenvalues()(0), 0.0, 1e-12);
    EXPECT_NEAR(em.eigenvalues()(0), -3.0, 1e-12);
    EXPECT_NEAR(em.eigenvalues()(1), 0.0, 1e-12);
    // Eigenvector of +2 is (2, 1)/sqrt(5).
    const Vec2 e = Vec2(2, 1).normalized();
    EXPECT_NEAR((parts.tensile - 2.0 * e * e.transpose()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(splitStress(Mat2::Identity()).compressive.norm(), 0.0, 0.0);
    EXPECT_NEAR(splitStress(-Mat2::Identity()).tensile.norm(), 0.0, 0.0);
}

TEST(CrackElement, ClampCapsSingularValues) {
    // A sliver: height 1e-4 of its base.
    const std::array<Vec3, 3> p{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1e-4, 0)};
    const ElementFrame f = makeFrame(p);
    const Mat3 beta = barycentricMatrix(f.local);
    EXPECT_GT(largestSingularValue(beta), 1e4);
    const Mat3 clamped = clampSingularValues(beta, 10.0);
    Eigen::JacobiSVD<Mat3> svd(clamped);
    EXPECT_NEAR(svd.singularValues()(0), 10.0, 1e-9);
    EXPECT_NEAR(clamped.leftCols<2>().colwise().sum().norm(), 0.0, 1e-9);  // still no net force
    // Below the cap nothing changes.
    EXPECT_EQ((clampSingularValues(beta, 1e9) - beta).norm(), 0.0);
}

// Uniform stretch s along x on a regular grid of spacing h. The force of triangle e on an
// interior node i is f_e = -A s (d b_i/dx) e_x, and A |d b_i/dx| = |dy of the edge opposite
// i| / 2. All f_e are parallel to x and sum to zero (uniform stress, interior node), and
// sigma- = 0, so zeta = 1/2 sum_e m(f_e) = s/4 sum_e |dy_e| e_x e_x^T. The opposite edges
// form the node's link, a closed loop from y - h to y + h and back: sum |dy_e| = 4h, so
// zeta = s h e_x e_x^T: v+ = s h with n+ = e_x, every other component zero.
TEST(CrackSeparation, UniformStretchOnRegularGridGivesHandValue) {
    const int n = 8;
    const double size = 2.0, h = size / n, s = 3.0;
    const TriangleMesh mesh = jitteredGrid(n, size, 0.0, 1, false);
    CrackParameters p;
    p.stress.type = StressSource::Type::directional;
    p.stress.direction = Vec3::UnitX();
    p.stress.magnitude = s;
    p.toughnessVariation = 0.0;
    CrackSurface cs(mesh, p);
    Mat3 expected = Mat3::Zero();
    expected(0, 0) = s * h;
    for (int v : {4 * (n + 1) + 4, 2 * (n + 1) + 5, 6 * (n + 1) + 1}) {  // interior nodes
        const Mat3 zeta = cs.separationTensor(v);
        EXPECT_NEAR((zeta - expected).norm(), 0.0, 1e-12) << "node " << v << "\n" << zeta;
        const PrincipalValue pv = largestEigen(zeta);
        EXPECT_NEAR(pv.value, s * h, 1e-12);
        EXPECT_NEAR(std::abs(pv.direction.x()), 1.0, 1e-12);
    }
    // A corner node on the boundary x = 0: all forces pull along +x, f+ = sum f_e, so zeta_xx = 0.
    EXPECT_NEAR(cs.separationTensor(n + 1)(0, 0), 0.0, 1e-12);
}

// The same derivation holds on any planar mesh: zeta = s/4 sum_e |dy_e| e_x e_x^T.
TEST(CrackSeparation, UniformStretchOnJitteredGridFollowsTheLinkFormula) {
    const int n = 10;
    const double s = 0.7;
    const TriangleMesh mesh = jitteredGrid(n, 1.0, 0.3, 5, true);
    CrackParameters p;
    p.stress.type = StressSource::Type::directional;
    p.stress.direction = Vec3::UnitX();
    p.stress.magnitude = s;
    CrackSurface cs(mesh, p);
    for (int v : {5 * (n + 1) + 5, 3 * (n + 1) + 7}) {
        double sumDy = 0.0;
        for (int t = 0; t < int(mesh.triangles.size()); ++t) {
            const Triangle& tri = mesh.triangles[t];
            const int c = cornerOf(tri, v);
            if (c < 0) continue;
            sumDy += std::abs(mesh.points[tri[(c + 2) % 3]].y() - mesh.points[tri[(c + 1) % 3]].y());
        }
        const Mat3 zeta = cs.separationTensor(v);
        Mat3 expected = Mat3::Zero();
        expected(0, 0) = 0.25 * s * sumDy;
        EXPECT_NEAR((zeta - expected).norm(), 0.0, 1e-12) << zeta;
        EXPECT_NEAR(std::abs(largestEigen(zeta).direction.x()), 1.0, 1e-12);
    }
}

// Uniform compression does not separate interior nodes: there sum f- = 0, so
// zeta = -1/2 sum m(f-) has no positive eigenvalue. (At boundary nodes eq 2.29 itself
// allows a positive value: m(sum f) - sum m(f) is not negative for non-parallel forces.)
TEST(CrackSeparation, UniformCompressionDoesNotFailInside) {
    const int n = 6;
    const TriangleMesh mesh = jitteredGrid(n, 1.0, 0.3, 2, true);
    CrackParameters p;
    p.stress.magnitude = -1.0;
    CrackSurface cs(mesh, p);
    for (int j = 1; j < n; ++j)
        for (int i = 1; i < n; ++i) {
            const Mat3 zeta = cs.separationTensor(j * (n + 1) + i);
            EXPECT_LE(largestEigen(zeta).value, 1e-12);
            EXPECT_LT(zeta.trace(), -0.1 / n);
        }
}

// Relaxation: a uniform stress is in equilibrium at interior nodes, so triangles away from
// the boundary keep it exactly; near the free boundary it decreases, and the elastic
// energy sum A |sigma|^2 / 2 never grows.
TEST(CrackRelaxation, UniformStressRelaxesOnlyAtTheFreeBoundary) {
    const int n = 12;
    const TriangleMesh mesh = jitteredGrid(n, 1.0, 0.3, 3, true);
    CrackParameters p;
    p.relaxationRate = 0.05;
    CrackSurface cs(mesh, p);
    auto energy = [&] {
        double e = 0;
        for (int t = 0; t < cs.triangleCount(); ++t) e += 0.5 * cs.frame(t).area * cs.stress(t).squaredNorm();
        return e;
    };
    auto onBoundary = [&](int v) {
        const Vec3& q = mesh.points[v];
        return q.x() == 0.0 || q.y() == 0.0 || q.x() == 1.0 || q.y() == 1.0;
    };
    double previous = energy();
    cs.relax(1);
    int changedNearBoundary = 0;
    for (int t = 0; t < cs.triangleCount(); ++t) {
        bool touches = false;
        for (int c : mesh.triangles[t]) touches = touches || onBoundary(c);
        const double change = (cs.stress(t) - Mat2::Identity()).norm();
        if (!touches) EXPECT_LT(change, 1e-12) << "triangle " << t;
        if (touches && change > 1e-6) ++changedNearBoundary;
    }
    EXPECT_GT(changedNearBoundary, 4 * n);
    EXPECT_LT(energy(), previous);
    for (int k = 0; k < 20; ++k) {
        previous = energy();
        cs.relax(1);
        EXPECT_LE(energy(), previous * (1 + 1e-12));
    }
}

// kappa_avg (3.16): on a mesh without outliers c x the plain mean of the largest singular
// values; a sliver (kappa ~1e4 x the others) does not lift it (outliers are capped at
// c x median inside the mean).
TEST(CrackClamp, CapIsEightTimesTheMeanAndIgnoresOutliers) {
    const TriangleMesh mesh = jitteredGrid(20, 1.0, 0.1, 4, true);  // no kappa above 8 x median
    double sum = 0.0;
    for (int t = 0; t < int(mesh.triangles.size()); ++t) {
        const Triangle& tri = mesh.triangles[t];
        sum += largestSingularValue(
            barycentricMatrix(makeFrame({mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]}).local));
    }
    CrackParameters p;
    const CrackSurface plain(mesh, p);
    EXPECT_NEAR(plain.kappaMax(), 8.0 * sum / double(mesh.triangles.size()), 1e-9 * plain.kappaMax());
    TriangleMesh withSliver = mesh;
    const int sliver = insertSliver(withSliver, 100, 1e-6);
    const CrackSurface clamped(withSliver, p);
    EXPECT_LT(clamped.kappaMax(), 1.02 * plain.kappaMax());
    EXPECT_LE(largestSingularValue([&] {
                  Mat3 beta;
                  beta.leftCols<2>() = clamped.elementOperator(sliver).gradients;
                  beta.col(2).setConstant(1.0 / 3.0);
                  return beta;
              }()),
              clamped.kappaMax() * (1 + 1e-9));
}

// hasSoundFrame, the test findCut applies to the children of an edge split: a sliver of
// relative height 1e-14 split at its long edge's middle has children of that shape, which
// the plain "area > 0" test (the known-wrong variant, shown here) lets through; three
// collinear points give the exactly singular M of (3.7) that barycentricMatrix would divide by.
TEST(CrackElement, SoundFrameRejectsSliversAndCollinearPoints) {
    const auto p = someTriangle();
    EXPECT_TRUE(hasSoundFrame(p));
    const Vec3 a(0, 0, 0), b(1, 0, 0), o(0.5, 1e-14, 0), q = 0.5 * (a + b);
    EXPECT_GT(makeFrame({a, q, o}).area, 0.0);  // "area > 0" would accept the child
    EXPECT_FALSE(hasSoundFrame({a, q, o}));
    EXPECT_FALSE(hasSoundFrame({q, b, o}));
    EXPECT_TRUE(hasSoundFrame({a, q, Vec3(0.5, 1e-3, 0)}));  // a thin but fine child
    const ElementFrame line = makeFrame({a, b, Vec3(3, 0, 0)});
    Mat3 M;
    M << line.local[0].x(), line.local[1].x(), line.local[2].x(), line.local[0].y(), line.local[1].y(),
        line.local[2].y(), 1, 1, 1;
    EXPECT_EQ(M.determinant(), 0.0);
    EXPECT_FALSE(hasSoundFrame({a, b, Vec3(3, 0, 0)}));
}
