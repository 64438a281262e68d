// The shared helpers of src/surface: EditableMesh, UnionFind, PointGrid, the seeded samplers,
// barycentric coordinates and validateMesh, each against an independent reference
// (brute force, exact sums, hand-made defects).
#include "crevasse/surface/editableMesh.hpp"
#include "crevasse/surface/pointGrid.hpp"
#include "crevasse/surface/random.hpp"
#include "crevasse/surface/unionFind.hpp"
#include "crevasse/surface/validate.hpp"
#include "crevasse/testSupport/implicit.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

using namespace crevasse;

TEST(UnionFind, RootIsTheSmallestMemberWhateverTheJoinOrder) {
    // Sets {0 3 5 7}, {1 4}, {2}, {6 8 9}, joined in two different orders.
    const std::vector<std::pair<int, int>> joins{{7, 5}, {5, 3}, {3, 0}, {4, 1}, {9, 8}, {8, 6}};
    for (bool reversed : {false, true}) {
        UnionFind sets(10);
        std::vector<std::pair<int, int>> order = joins;
        if (reversed) std::reverse(order.begin(), order.end());
        for (const auto& [a, b] : order) EXPECT_TRUE(sets.join(a, b));
        EXPECT_FALSE(sets.join(0, 7));  // already one set
        const int expected[10] = {0, 1, 2, 0, 1, 0, 6, 0, 6, 6};
        for (int i = 0; i < 10; ++i) EXPECT_EQ(sets.find(i), expected[i]) << "element " << i;
        int roots = 0;
        for (int i = 0; i < 10; ++i) roots += sets.isRoot(i);
        EXPECT_EQ(roots, 4);
    }
    UnionFind grown;
    EXPECT_EQ(grown.add(), 0);
    EXPECT_EQ(grown.add(), 1);
    grown.join(1, 0);
    EXPECT_EQ(grown.find(1), 0);
}

TEST(PointGrid, NeighbourSearchFindsWhatBruteForceFinds) {
    // 2000 seeded points in a box that straddles 0 (negative cells); every point within one
    // cell size of a query is among forEachNear's items, and a box query returns exactly
    // the points of the cells it meets.
    std::mt19937_64 rng(11);
    std::vector<Vec3> points;
    for (int i = 0; i < 2000; ++i)
        points.emplace_back(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1, 0.5 * uniform01(rng) - 0.25);
    const double cell = 0.1;
    PointGrid grid(cell);
    for (int i = 0; i < int(points.size()); ++i) grid.insert(points[i], i);
    for (int q = 0; q < 50; ++q) {
        const Vec3& x = points[q * 37];
        std::set<int> near;
        grid.forEachNear(x, [&](int i) { EXPECT_TRUE(near.insert(i).second) << "item listed twice"; });
        int within = 0;
        for (int i = 0; i < int(points.size()); ++i)
            if ((points[i] - x).norm() <= cell) {
                ++within;
                EXPECT_TRUE(near.count(i)) << "point " << i << " at " << (points[i] - x).norm() << " missed";
            }
        EXPECT_GT(within, 0);
        EXPECT_LT(int(near.size()), int(points.size()) / 4);  // a neighbourhood, not everything
    }
    const Vec3 lo(-0.33, -0.1, -0.3), hi(0.21, 0.45, 0.3);
    std::vector<int> inBox;
    grid.forEachInBox(lo, hi, [&](int i) { inBox.push_back(i); });
    std::set<int> expected;
    for (int i = 0; i < int(points.size()); ++i) {
        const PointGrid::Cell c = grid.cellOf(points[i]), a = grid.cellOf(lo), b = grid.cellOf(hi);
        bool inside = true;
        for (int d = 0; d < 3; ++d) inside = inside && c[d] >= a[d] && c[d] <= b[d];
        if (inside) expected.insert(i);
    }
    EXPECT_EQ(std::set<int>(inBox.begin(), inBox.end()), expected);
    EXPECT_EQ(inBox.size(), expected.size());
}

TEST(PointGrid, ExactGridFindsEqualPositionsOnly) {
    // Cell size 0: -0 and +0 are one position, the next double is another.
    PointGrid grid(0.0);
    grid.insert(Vec3(0.0, 1.0, 2.0), 0);
    grid.insert(Vec3(-0.0, 1.0, 2.0), 1);
    grid.insert(Vec3(0.0, std::nextafter(1.0, 2.0), 2.0), 2);
    std::vector<int> found;
    grid.forEachAt(Vec3(0.0, 1.0, 2.0), [&](int i) { found.push_back(i); });
    EXPECT_EQ(found, (std::vector<int>{0, 1}));
}

TEST(PointGrid, FarCoordinatesAreClampedNotOverflowed) {
    // Indices beyond 2^62 cells merge into the last cell: still found by a box query.
    PointGrid grid(1e-3);
    const Vec3 far(1e300, -1e300, 0.5);
    grid.insert(far, 7);
    std::vector<int> found;
    grid.forEachInBox(far, far, [&](int i) { found.push_back(i); });
    EXPECT_EQ(found, std::vector<int>{7});
    EXPECT_EQ(grid.cellOf(far)[0], 4611686018427387904LL);
    EXPECT_EQ(grid.cellOf(far)[1], -4611686018427387904LL);
}

TEST(Random, UniformBarycentricIsUniformOverTheTriangle) {
    // The mean of uniform points of a triangle is its centroid (1/3 each) and the mean of
    // b0^2 is 1/6 (integral over the simplex); a sampler without the square root (b0 = 1 - u)
    // would give a mean b0 of 1/2: 30 standard errors away.
    std::mt19937_64 rng(5);
    const int n = 200000;
    Vec3 sum = Vec3::Zero();
    double sumSquare = 0;
    for (int i = 0; i < n; ++i) {
        const Vec3 b = uniformBarycentric(rng);
        ASSERT_GE(b.minCoeff(), 0.0);
        ASSERT_NEAR(b.sum(), 1.0, 1e-15);
        sum += b;
        sumSquare += b[0] * b[0];
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k] / n, 1.0 / 3, 0.003);  // standard error 0.0005
    EXPECT_NEAR(sumSquare / n, 1.0 / 6, 0.003);
}

TEST(Random, PickByCumulativeFollowsTheWeights) {
    const std::vector<double> weights{1, 0, 3, 6};
    std::vector<double> cumulative;
    double sum = 0;
    for (double w : weights) cumulative.push_back(sum += w);
    std::mt19937_64 rng(2);
    std::vector<int> count(weights.size(), 0);
    const int n = 100000;
    for (int i = 0; i < n; ++i) ++count[pickByCumulative(cumulative, rng)];
    EXPECT_EQ(count[1], 0);  // zero weight, never picked
    for (std::size_t k = 0; k < weights.size(); ++k) EXPECT_NEAR(double(count[k]) / n, weights[k] / sum, 0.006);
    // The same seed gives the same sequence (reproducible outputs).
    std::mt19937_64 a(9), b(9);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(uniform01(a), uniform01(b));
    EXPECT_EQ(unitInterval(~std::uint64_t(0)), 1.0 - std::ldexp(1.0, -53));  // below 1
}

TEST(Barycentric, CoordinatesReproduceThePoint) {
    const Vec3 a(0.2, -1, 3), b(2, 0.5, 2.5), c(-0.5, 1.5, 4);
    const Vec3 w(0.2, 0.5, 0.3);
    const Vec3 x = w[0] * a + w[1] * b + w[2] * c;
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 got = barycentricCoordinates(a, b, c, x + 0.7 * n);  // off the plane: projected
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], w[k], 1e-14);
    const Vec3 degenerate = barycentricCoordinates(a, a, a, x);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(degenerate[k], 1.0 / 3);
}

namespace {

TriangleMesh square() {  // two triangles, counter-clockwise from +z
    TriangleMesh m;
    m.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

MeshDefect::Kind kindOf(const TriangleMesh& m) {
    const auto d = validateMesh(m, [&](int t) { return !(triangleArea(m, t) > 0); });
    EXPECT_TRUE(d.has_value());
    return d ? d->kind : MeshDefect::Kind::noTriangles;
}

}  // namespace

TEST(ValidateMesh, EveryDefectIsNamedWithItsElement) {
    using Kind = MeshDefect::Kind;
    const TriangleMesh sphere = contourImplicit([](const Vec3& x) { return x.norm() - 1; }, Vec3(-1.2, -1.2, -1.2),
                                                Vec3(1.2, 1.2, 1.2), Eigen::Vector3i(8, 8, 8));
    EXPECT_FALSE(validateMesh(sphere, nullptr).has_value());
    EXPECT_FALSE(validateMesh(square(), nullptr).has_value());

    EXPECT_EQ(kindOf(TriangleMesh()), Kind::noTriangles);
    TriangleMesh m = square();
    m.points[2].y() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(kindOf(m), Kind::nonFinitePoint);
    m = square();
    m.triangles[1] = {0, 2, 7};
    EXPECT_EQ(kindOf(m), Kind::pointOutOfRange);
    EXPECT_EQ(validateMesh(m, nullptr)->point, 7);
    EXPECT_EQ(validateMesh(m, nullptr)->triangle, 1);
    m = square();
    m.triangles[1] = {3, 2, 3};
    EXPECT_EQ(kindOf(m), Kind::repeatedPoint);
    EXPECT_EQ(validateMesh(m, nullptr)->point, 3);
    m = square();
    m.points[3] = Vec3(2, 2, 0);  // on the line through 0 and 2
    EXPECT_EQ(kindOf(m), Kind::degenerate);
    EXPECT_FALSE(validateMesh(m, nullptr).has_value());  // no degenerate test given
    m = square();
    m.triangles[1] = {0, 3, 2};  // wound the other way
    EXPECT_EQ(kindOf(m), Kind::inconsistentEdge);
    EXPECT_EQ(validateMesh(m, nullptr)->edge, EdgeKey(0, 2));
    m = square();
    m.points.push_back(Vec3(0.5, 0.5, 1));
    m.triangles.push_back({2, 0, 4});  // a fin on edge (0, 2)
    EXPECT_EQ(kindOf(m), Kind::nonManifoldEdge);
    EXPECT_EQ(validateMesh(m, nullptr)->triangles, (std::vector<int>{0, 1, 2}));
    // Two squares sharing only point 2: a bow-tie, two fans at point 2.
    m = square();
    m.points.push_back(Vec3(2, 1, 0));
    m.points.push_back(Vec3(2, 2, 0));
    m.points.push_back(Vec3(1, 2, 0));
    m.triangles.push_back({2, 4, 5});
    m.triangles.push_back({2, 5, 6});
    EXPECT_EQ(kindOf(m), Kind::nonManifoldVertex);
    EXPECT_EQ(validateMesh(m, nullptr)->point, 2);
    EXPECT_EQ(validateMesh(m, nullptr)->fans, 2);
}

// Two triangles on the edge (0, 1) of a unit square: split at its midpoint, the four
// triangles cover the same area, every point's list holds exactly its triangles, in the
// documented order (t2 in t's place at e1, last at o; t then t2 at q).
TEST(EditableMesh, SplitEdgeAndMoveCornerKeepTheIncidence) {
    TriangleMesh square;
    square.points = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    square.triangles = {{0, 2, 1}, {0, 1, 3}};
    EditableMesh mesh(square);
    EXPECT_EQ(mesh.pointTriangles[0], (std::vector<int>{0, 1}));
    EXPECT_EQ(mesh.edgeTriangleCount(0, 1), 2);
    const int q = mesh.addPoint(Vec3(0.5, 0.5, 0));
    const auto pairs = mesh.splitEdge(0, 1, q);
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[0], std::make_pair(0, 2));
    EXPECT_EQ(pairs[1], std::make_pair(1, 3));
    // (0 2 1): edge (1, 0) is its edge 2 -> e0 = 1, e1 = 0, o = 2
    EXPECT_EQ(mesh.triangles[0], (Triangle{1, q, 2}));
    EXPECT_EQ(mesh.triangles[2], (Triangle{q, 0, 2}));
    EXPECT_EQ(mesh.triangles[1], (Triangle{0, q, 3}));
    EXPECT_EQ(mesh.triangles[3], (Triangle{q, 1, 3}));
    EXPECT_EQ(mesh.pointTriangles[0], (std::vector<int>{2, 1}));
    EXPECT_EQ(mesh.pointTriangles[1], (std::vector<int>{0, 3}));
    EXPECT_EQ(mesh.pointTriangles[2], (std::vector<int>{0, 2}));
    EXPECT_EQ(mesh.pointTriangles[3], (std::vector<int>{1, 3}));
    EXPECT_EQ(mesh.pointTriangles[q], (std::vector<int>{0, 2, 1, 3}));
    EXPECT_EQ(mesh.edgeTriangleCount(0, 1), 0);
    EXPECT_EQ(mesh.edgeTriangleCount(q, 2), 2);
    double area = 0;
    const TriangleMesh out = mesh.compact();
    for (int t = 0; t < int(out.triangles.size()); ++t) area += triangleArea(out, t);
    EXPECT_NEAR(area, 1.0, 1e-15);
    // Against a rebuild from scratch: the same incidence sets.
    for (int p = 0; p < int(mesh.points.size()); ++p) {
        std::vector<int> listed = mesh.pointTriangles[p], fresh = pointTriangles(out)[p];
        std::sort(listed.begin(), listed.end());
        EXPECT_EQ(listed, fresh) << "point " << p;
    }
    // A copy of q takes triangle 1's corner: q's list loses 1, the copy lists it.
    const int copy = mesh.addPoint(mesh.points[q]);
    mesh.moveCorner(1, q, copy);
    EXPECT_EQ(mesh.triangles[1], (Triangle{0, copy, 3}));
    EXPECT_EQ(mesh.pointTriangles[q], (std::vector<int>{0, 2, 3}));
    EXPECT_EQ(mesh.pointTriangles[copy], (std::vector<int>{1}));
    EXPECT_EQ(mesh.trianglesOnEdge(q, 3), (std::vector<int>{3}));
    EXPECT_EQ(mesh.trianglesOnEdge(copy, 3), (std::vector<int>{1}));
}
