// Re-tiling end to end: vertex count, topology, distance to the input, angles,
// fixed points, reproducibility and refused input.
#include "crevasse/retile/quality.hpp"
#include "crevasse/retile/retile.hpp"
#include "crevasse/retile/surfaceDistance.hpp"
#include "crevasse/surface/checks.hpp"
#include "crevasse/surface/io.hpp"
#include "crevasse/surface/topology.hpp"
#include "testSurfaces.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <limits>

using namespace crevasse;

namespace {

RetileResult retiled(const TriangleMesh& mesh, int n, std::uint64_t seed = 7) {
    RetileOptions options;
    options.vertices = n;
    options.seed = seed;
    return retileSurface(mesh, options);
}

void expectSameTopology(const TriangleMesh& in, const TriangleMesh& out) {
    const TopologySummary a = topologySummary(in), b = topologySummary(out);
    EXPECT_EQ(b.nonManifoldEdges, 0);
    EXPECT_EQ(b.unusedPoints, 0);
    EXPECT_EQ(b.eulerCharacteristic, a.eulerCharacteristic);
    EXPECT_EQ(b.components, a.components);
    EXPECT_EQ(b.boundaryLoops, a.boundaryLoops);
    EXPECT_NO_THROW(validateRetileInput(out));   // 2-manifold, oriented, no zero-area triangle
    // The same facts from the surface library's independent checker.
    const MeshReport ri = checkMesh(in), ro = checkMesh(out);
    EXPECT_TRUE(ro.isClean()) << describe(ro);
    EXPECT_EQ(ro.eulerCharacteristic, ri.eulerCharacteristic);
    EXPECT_EQ(ro.components, ri.components);
    EXPECT_EQ(ro.boundaryLoops.size(), ri.boundaryLoops.size());
    EXPECT_TRUE(ro.unreferencedPoints.empty());
}

}  // namespace

TEST(Retile, SphereAt2000Vertices) {
    const TriangleMesh sphere = test::unitSphere(40);
    const RetileResult r = retiled(sphere, 2000);
    EXPECT_EQ(r.remainingOldVertices, 0);
    EXPECT_EQ(r.mesh.points.size(), 2000u);
    expectSameTopology(sphere, r.mesh);
    EXPECT_EQ(topologySummary(r.mesh).eulerCharacteristic, 2);
    const double diag = boundingBoxDiagonal(sphere);
    EXPECT_LE(maxVertexDistance(r.mesh, sphere), 1e-9 * diag);
    const DistanceStatistics d = hausdorffDistance(r.mesh, sphere, 20000);
    EXPECT_LT(d.hausdorff, 0.01 * diag);
    const AngleStatistics angles = angleStatistics(r.mesh);
    EXPECT_EQ(angles.degenerateTriangles, 0);
    EXPECT_GT(angles.smallestAngle, 1.0);
    EXPECT_GE(angles.fractionMinimumAtLeast20, 0.90);
    // No folds: neighbouring triangles of a 2000-vertex sphere turn by a few degrees only.
    EXPECT_LT(largestDihedralTurn(r.mesh), 20.0);
    // Chords of a convex surface: slightly less volume, but close.
    EXPECT_NEAR(enclosedVolume(r.mesh) / enclosedVolume(sphere), 1.0, 0.02);
    EXPECT_LT(enclosedVolume(r.mesh), enclosedVolume(sphere));
}

TEST(Retile, TorusKeepsGenusOne) {
    const TriangleMesh torus = test::torus(48);
    ASSERT_EQ(topologySummary(torus).eulerCharacteristic, 0);
    const RetileResult r = retiled(torus, 1200);
    EXPECT_EQ(r.remainingOldVertices, 0);
    EXPECT_EQ(r.mesh.points.size(), 1200u);
    expectSameTopology(torus, r.mesh);
    const double diag = boundingBoxDiagonal(torus);
    EXPECT_LE(maxVertexDistance(r.mesh, torus), 1e-9 * diag);
    EXPECT_LT(hausdorffDistance(r.mesh, torus, 20000).hausdorff, 0.01 * diag);
    EXPECT_GE(angleStatistics(r.mesh).fractionMinimumAtLeast20, 0.90);
    EXPECT_LT(largestDihedralTurn(r.mesh), 40.0);
}

TEST(Retile, OpenPatchKeepsItsBoundary) {
    const TriangleMesh patch = test::wavyPatch(60);
    const RetileResult r = retiled(patch, 600);
    EXPECT_EQ(r.remainingOldVertices, 0);
    EXPECT_EQ(r.mesh.points.size(), 600u);
    EXPECT_EQ(r.boundaryCorners, 4);   // the square's corners
    EXPECT_GT(r.boundaryCandidates, 40);
    expectSameTopology(patch, r.mesh);
    EXPECT_EQ(topologySummary(r.mesh).boundaryLoops, 1);
    const double diag = boundingBoxDiagonal(patch);
    EXPECT_LE(maxVertexDistance(r.mesh, patch), 1e-9 * diag);
    EXPECT_LT(hausdorffDistance(r.mesh, patch, 20000).hausdorff, 0.01 * diag);
    // Boundary vertices of the result lie on the square's sides, corners are kept exactly.
    const EdgeTable edges = buildEdgeTable(r.mesh);
    int boundaryVertices = 0, corners = 0;
    std::vector<char> seen(r.mesh.points.size(), 0);
    for (std::size_t e = 0; e < edges.edges.size(); ++e) {
        if (!edges.isBoundary(int(e))) continue;
        for (int p : {edges.edges[e].a, edges.edges[e].b}) {
            if (seen[p]++) continue;
            ++boundaryVertices;
            const Vec3& q = r.mesh.points[p];
            const double toSide = std::min(1.0 - std::abs(q.x()), 1.0 - std::abs(q.y()));
            EXPECT_LE(std::abs(toSide), 1e-12) << "boundary vertex " << p;
            corners += std::abs(std::abs(q.x()) - 1.0) < 1e-15 && std::abs(std::abs(q.y()) - 1.0) < 1e-15;
        }
    }
    EXPECT_EQ(corners, 4);
    EXPECT_EQ(boundaryVertices, r.boundaryCandidates + r.boundaryCorners);
    // The projected area (onto z = 0) is the square's, 4, up to the boundary chords (straight here).
    double projected = 0;
    for (const Triangle& t : r.mesh.triangles) {
        const Vec3 &a = r.mesh.points[t[0]], &b = r.mesh.points[t[1]], &c = r.mesh.points[t[2]];
        projected += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    }
    EXPECT_NEAR(projected, 4.0, 1e-9);
}

TEST(Retile, MarchingCubesSurfaceCutByTheBoxKeepsItsBoundaryLoops) {
    // A sphere cut by three faces of the box: three circular boundary loops, chi = -1.
    const TriangleMesh cut = contourImplicit([](const Vec3& p) { return p.norm() - 1.0; }, Vec3(-0.8, -0.8, -0.8),
                                             Vec3(1.3, 1.3, 1.3), Eigen::Vector3i(40, 40, 40));
    ASSERT_EQ(topologySummary(cut).boundaryLoops, 3);
    const RetileResult r = retiled(cut, 1500);
    EXPECT_EQ(r.remainingOldVertices, 0);
    EXPECT_EQ(r.mesh.points.size(), 1500u);
    expectSameTopology(cut, r.mesh);
    const double diag = boundingBoxDiagonal(cut);
    EXPECT_LE(maxVertexDistance(r.mesh, cut), 1e-9 * diag);
    EXPECT_LT(hausdorffDistance(r.mesh, cut, 20000).hausdorff, 0.01 * diag);
    EXPECT_GE(angleStatistics(r.mesh).fractionMinimumAtLeast20, 0.90);
    // Every boundary vertex of the result lies on a boundary edge of the input (on a box face).
    const EdgeTable in = buildEdgeTable(cut), out = buildEdgeTable(r.mesh);
    for (std::size_t e = 0; e < out.edges.size(); ++e) {
        if (!out.isBoundary(int(e))) continue;
        const Vec3& p = r.mesh.points[out.edges[e].a];
        double nearest = 1e9;
        for (std::size_t f = 0; f < in.edges.size(); ++f) {
            if (!in.isBoundary(int(f))) continue;
            const Vec3& a = cut.points[in.edges[f].a];
            const Vec3 ab = cut.points[in.edges[f].b] - a;
            const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            nearest = std::min(nearest, (a + s * ab - p).norm());
        }
        EXPECT_LE(nearest, 1e-12 * diag);
        EXPECT_NEAR(std::min({p.x(), p.y(), p.z()}), -0.8, 1e-12);
    }
}

TEST(Retile, NarrowBandDoesNotFold) {
    // A cylinder band only about two vertex spacings high (like the free surface of a
    // one-cell-thick 2D case): two boundary loops close together, chi = 0.
    const TriangleMesh band = contourImplicit([](const Vec3& p) { return std::hypot(p.x(), p.y()) - 1.0; },
                                              Vec3(-1.2, -1.2, 0.0), Vec3(1.2, 1.2, 0.07), Eigen::Vector3i(96, 96, 3));
    ASSERT_EQ(topologySummary(band).boundaryLoops, 2);
    const RetileResult r = retiled(band, 450);   // most of them on the two boundary loops
    EXPECT_EQ(r.remainingOldVertices, 0);
    EXPECT_EQ(r.mesh.points.size(), 450u);
    EXPECT_GT(r.freeCandidates, 20);
    expectSameTopology(band, r.mesh);
    EXPECT_LT(largestDihedralTurn(r.mesh), 30.0);   // no sliver standing across the band
    EXPECT_GT(angleStatistics(r.mesh).smallestAngle, 10.0);
    const AngleStatistics angles = angleStatistics(r.mesh);
    EXPECT_EQ(angles.degenerateTriangles, 0);
    EXPECT_GE(angles.fractionMinimumAtLeast20, 0.90);
    EXPECT_LT(hausdorffDistance(r.mesh, band, 20000).hausdorff, 0.01 * boundingBoxDiagonal(band));
}

TEST(Retile, FixedPointsBecomeVertices) {
    const TriangleMesh sphere = test::unitSphere(30);
    RetileOptions options;
    options.vertices = 800;
    options.seed = 3;
    const SurfaceDistance onSphere(sphere);
    for (int i = 0; i < 12; ++i) {
        const double a = 0.5 * i, z = -0.9 + 0.15 * i;
        options.fixedPoints.push_back(onSphere.closestPoint(Vec3(std::cos(a), std::sin(a), z)));
    }
    // A point exactly on an old vertex and one on an old edge.
    const Triangle& t0 = sphere.triangles[100];
    options.fixedPoints.push_back(sphere.points[t0[0]]);
    options.fixedPoints.push_back(0.5 * (sphere.points[t0[1]] + sphere.points[t0[2]]));
    const RetileResult r = retileSurface(sphere, options);
    EXPECT_EQ(r.fixedPoints, 14);
    EXPECT_EQ(r.remainingOldVertices, 0);
    EXPECT_EQ(r.mesh.points.size(), 800u + 14u);
    expectSameTopology(sphere, r.mesh);
    ASSERT_EQ(r.fixedVertex.size(), options.fixedPoints.size());
    for (std::size_t i = 0; i < options.fixedPoints.size(); ++i) {
        const Vec3& f = options.fixedPoints[i];
        EXPECT_LE((r.mesh.points[r.fixedVertex[i]] - f).norm(), 1e-12) << f.transpose();
    }
}

TEST(Retile, CrackEdgesBetweenFixedPointsAreKept) {
    // A crack: a polyline of fixed points along a circle of latitude, about one edge length apart.
    const TriangleMesh sphere = test::unitSphere(30);
    const SurfaceDistance onSphere(sphere);
    RetileOptions options;
    options.vertices = 1000;
    const double spacing = std::sqrt(2.0 * surfaceArea(sphere) / (std::sqrt(3.0) * options.vertices));
    const double z = 0.3, ring = std::sqrt(1 - z * z);
    const int count = 12;
    for (int i = 0; i < count; ++i) {
        const double a = i * spacing / ring;
        options.fixedPoints.push_back(onSphere.closestPoint(Vec3(ring * std::cos(a), ring * std::sin(a), z)));
        if (i > 0) options.fixedEdges.push_back({i - 1, i});
    }
    const RetileResult r = retileSurface(sphere, options);
    EXPECT_EQ(r.mesh.points.size(), 1000u + count);
    EXPECT_EQ(r.missingFixedEdges, 0);
    std::printf("crack edges restored by a flip: %d of %zu\n", r.restoredFixedEdges, options.fixedEdges.size());
    expectSameTopology(sphere, r.mesh);
    const EdgeTable edges = buildEdgeTable(r.mesh);
    for (const auto& e : options.fixedEdges)
        EXPECT_GE(edges.find(r.fixedVertex[e[0]], r.fixedVertex[e[1]]), 0) << e[0] << "-" << e[1];
}

TEST(Retile, TwoComponentsStayTwo) {
    TriangleMesh two = contourImplicit(
        [](const Vec3& p) {
            return std::min((p - Vec3(-1, 0, 0)).norm() - 0.7, (p - Vec3(1.2, 0, 0)).norm() - 0.3);
        },
        Vec3(-2, -1, -1), Vec3(2, 1, 1), Eigen::Vector3i(60, 30, 30));
    ASSERT_EQ(topologySummary(two).components, 2);
    const RetileResult r = retiled(two, 300);
    EXPECT_EQ(r.mesh.points.size(), 300u);
    expectSameTopology(two, r.mesh);
}

TEST(Retile, SameSeedSameResult) {
    const TriangleMesh sphere = test::unitSphere(24);
    const RetileResult a = retiled(sphere, 400, 11), b = retiled(sphere, 400, 11), c = retiled(sphere, 400, 12);
    ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
    ASSERT_EQ(a.mesh.triangles, b.mesh.triangles);
    for (std::size_t i = 0; i < a.mesh.points.size(); ++i) EXPECT_EQ(a.mesh.points[i], b.mesh.points[i]);
    EXPECT_NE(a.mesh.points, c.mesh.points);
}

TEST(Retile, PointDataIsInterpolated) {
    TriangleMesh sphere = test::unitSphere(20);
    Field height = makeField(FieldKind::scalar, sphere.points.size());
    for (std::size_t p = 0; p < sphere.points.size(); ++p) height.values[p] = 2.0 * sphere.points[p].z() + 1.0;
    sphere.pointData["height"] = height;
    Field id = makeField(FieldKind::scalar, sphere.triangles.size());
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t) id.values[t] = triangleCentre(sphere, int(t)).x();
    sphere.triangleData["x"] = id;
    const RetileResult r = retiled(sphere, 300);
    ASSERT_EQ(r.mesh.pointData.at("height").values.size(), r.mesh.points.size());
    for (std::size_t p = 0; p < r.mesh.points.size(); ++p)   // linear data: exact on the input's triangles
        EXPECT_NEAR(r.mesh.pointData.at("height").values[p], 2.0 * r.mesh.points[p].z() + 1.0, 1e-12);
    ASSERT_EQ(r.mesh.triangleData.at("x").values.size(), r.mesh.triangles.size());
    for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t)
        EXPECT_NEAR(r.mesh.triangleData.at("x").values[t], triangleCentre(r.mesh, int(t)).x(), 0.1);
}

// Stress transfer to the re-tiled mesh (issue 18): a linear stress field on a sphere,
// sampled at the input triangles' centroids as foamFreeSurface samples a cell value, is
// reproduced on a re-tiled mesh of 1500 vertices within 1 % (L2, area-weighted, relative to
// the field's norm), and the error falls about 4x when the input spacing is halved (second
// order). The reference is the field itself at the point of the sphere under each output
// triangle's centre. Negative control (computed here, and the rule retile.cpp used before):
// the value of the nearest input triangle is first order, its error falls only about 2x.
// Measured: see the printed lines.
TEST(Retile, TriangleDataTransferIsSecondOrder) {
    // sigma(x) = s0 (A + B x + C y + D z), a symmetric tensor linear in position [Pa].
    const double s0 = 1e5;  // 100 kPa, about the ice's crevassing tension
    auto stress = [&](const Vec3& x, double* out) {
        out[0] = s0 * (1.0 + 0.4 * x.x());            // xx
        out[1] = s0 * (0.3 * x.y() - 0.2 * x.z());    // xy
        out[2] = s0 * (0.1 + 0.2 * x.z());            // xz
        out[3] = s0 * (0.8 - 0.3 * x.y());            // yy
        out[4] = s0 * (0.25 * x.x());                 // yz
        out[5] = s0 * (0.5 + 0.35 * x.z() - 0.1 * x.x());  // zz
    };
    struct Errors { double transfer, nearest; };
    auto run = [&](int cells) {
        TriangleMesh sphere = test::unitSphere(cells);
        Field sigma = makeField(FieldKind::symmTensor, sphere.triangles.size());
        for (std::size_t t = 0; t < sphere.triangles.size(); ++t) stress(triangleCentre(sphere, int(t)), &sigma.values[6 * t]);
        sphere.triangleData["stress"] = sigma;
        RetileOptions options;
        options.vertices = 1500;
        options.seed = 7;
        options.interpolateTriangleData = true;  // the default
        const RetileResult r = retileSurface(sphere, options);
        RetileOptions copying = options;
        copying.interpolateTriangleData = false;  // the rule before: nearest input triangle
        const RetileResult rc = retileSurface(sphere, copying);
        EXPECT_EQ(rc.mesh.triangles, r.mesh.triangles);  // the same mesh, only the data differ
        const std::vector<double>& got = r.mesh.triangleData.at("stress").values;
        double err = 0.0, errNearest = 0.0, norm = 0.0;
        for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t) {
            const Vec3 centre = triangleCentre(r.mesh, int(t));
            const double area = 0.5 * (r.mesh.points[r.mesh.triangles[t][1]] - r.mesh.points[r.mesh.triangles[t][0]])
                                          .cross(r.mesh.points[r.mesh.triangles[t][2]] - r.mesh.points[r.mesh.triangles[t][0]])
                                          .norm();
            double ref[6];
            stress(centre.normalized(), ref);  // on the sphere, under the centre
            const double* copy = &rc.mesh.triangleData.at("stress").values[6 * t];
            for (int c = 0; c < 6; ++c) {
                const double weight = (c == 0 || c == 3 || c == 5) ? 1.0 : 2.0;  // tensor norm
                err += area * weight * std::pow(got[6 * t + c] - ref[c], 2);
                errNearest += area * weight * std::pow(copy[c] - ref[c], 2);
                norm += area * weight * ref[c] * ref[c];
            }
        }
        const Errors e{std::sqrt(err / norm), std::sqrt(errNearest / norm)};
        std::printf("  input %d cells (%zu triangles): L2 error %.3e, nearest-triangle copy %.3e\n", cells,
                    sphere.triangles.size(), e.transfer, e.nearest);
        return e;
    };
    const Errors coarse = run(16), fine = run(32);
    EXPECT_LT(coarse.transfer, 0.01);
    EXPECT_LT(fine.transfer, 0.01);
    const double order = coarse.transfer / fine.transfer, orderNearest = coarse.nearest / fine.nearest;
    std::printf("  error ratio for the input spacing halved: %.2f (nearest copy %.2f)\n", order, orderNearest);
    EXPECT_GT(order, 3.0);  // second order: 4
    EXPECT_LT(order, 6.0);
    EXPECT_LT(orderNearest, 3.0);  // the known-wrong rule: first order (2)
}

TEST(RetileInput, NonManifoldEdgeIsNamed) {
    TriangleMesh m;
    m.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)};
    m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    try {
        retiled(m, 10);
        FAIL() << "no error";
    } catch (const RetileError& e) {
        EXPECT_NE(std::string(e.what()).find("non-manifold edge (0 1)"), std::string::npos) << e.what();
    }
}

TEST(RetileInput, BadInputIsRefused) {
    const TriangleMesh sphere = test::unitSphere(12);
    EXPECT_THROW(retiled(TriangleMesh{}, 10), RetileError);
    EXPECT_THROW(retiled(sphere, 3), RetileError);
    EXPECT_THROW(retiled(sphere, int(sphere.triangles.size()) * 11), RetileError);
    TriangleMesh nan = sphere;
    nan.points[5].y() = std::nan("");
    try {
        retiled(nan, 100);
        FAIL() << "no error";
    } catch (const RetileError& e) {
        EXPECT_NE(std::string(e.what()).find("point 5"), std::string::npos) << e.what();
    }
    TriangleMesh flipped = sphere;
    std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
    EXPECT_THROW(retiled(flipped, 100), RetileError);
    RetileOptions far;
    far.vertices = 100;
    far.fixedPoints = {Vec3(5, 0, 0)};
    EXPECT_THROW(retileSurface(sphere, far), RetileError);
}

TEST(Retile, FoamFreeSurfaceStrip) {
    const TriangleMesh surface = readMesh(std::string(CREVASSE_RETILE_TEST_DATA) + "/columnCollapseFreeSurface.vtp");
    ASSERT_EQ(topologySummary(surface).boundaryLoops, 1);
    for (int n : {300, 1000}) {
        const RetileResult r = retiled(surface, n);
        EXPECT_EQ(r.remainingOldVertices, 0);
        EXPECT_EQ(int(r.mesh.points.size()), n);
        expectSameTopology(surface, r.mesh);
        const double diag = boundingBoxDiagonal(surface);
        EXPECT_LE(maxVertexDistance(r.mesh, surface), 1e-9 * diag);
        EXPECT_LT(hausdorffDistance(r.mesh, surface, 20000).hausdorff, 0.01 * diag);
        const AngleStatistics angles = angleStatistics(r.mesh);
        EXPECT_EQ(angles.degenerateTriangles, 0);
        EXPECT_GE(angles.fractionMinimumAtLeast20, 0.90);
        EXPECT_LT(largestDihedralTurn(r.mesh), 30.0);
    }
}

// A free surface from foamFreeSurface (or any surface file): set CREVASSE_RETILE_SURFACE to
// its path to run this check; skipped otherwise (foamFreeSurface output is not part of the
// unit tests yet).
TEST(Retile, SurfaceFileFromTheEnvironment) {
    const char* path = std::getenv("CREVASSE_RETILE_SURFACE");
    if (!path || !*path) GTEST_SKIP() << "CREVASSE_RETILE_SURFACE not set (e.g. a foamFreeSurface output)";
    const TriangleMesh surface = readMesh(path);
    const RetileResult r = retiled(surface, 2000);
    EXPECT_EQ(r.remainingOldVertices, 0);
    expectSameTopology(surface, r.mesh);
    const double diag = boundingBoxDiagonal(surface);
    EXPECT_LE(maxVertexDistance(r.mesh, surface), 1e-9 * diag);
    EXPECT_LT(hausdorffDistance(r.mesh, surface, 20000).hausdorff, 0.01 * diag);
    EXPECT_EQ(angleStatistics(r.mesh).degenerateTriangles, 0);
}
