// Crack growth on planar test meshes: directions, networks, topology, the clamp,
// reproducibility, crack sets and the output fields.
#include "crevasse/cracks/crackSurface.hpp"
#include "crevasse/cracks/output.hpp"
#include "crevasse/testSupport/testMeshes.hpp"
#include "crevasse/surface/checks.hpp"
#include "crevasse/testSupport/implicit.hpp"
#include "crevasse/surface/io.hpp"
#include "crevasse/surface/weld.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cfenv>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

using namespace crevasse;
using namespace crevasse::cracks;

namespace {

constexpr int kCells = 40;
constexpr double kSpacing = 1.0 / kCells;

CrackParameters isotropic(int iterations = 150) {
    CrackParameters p;
    p.toughness = 0.9 * kSpacing;  // v+ of an interior node is about stress x spacing
    p.iterations = iterations;
    p.seed = 3;
    return p;
}

CrackParameters directionalX(int iterations = 120) {
    CrackParameters p = isotropic(iterations);
    p.stress.type = StressSource::Type::directional;
    p.stress.direction = Vec3::UnitX();
    return p;
}

TriangleMesh irregularSquare(std::uint64_t seed = 11) { return jitteredGrid(kCells, 1.0, 0.3, seed, true); }

struct CrackGeometry {
    double length = 0.0;
    std::map<int, double> lengthById;
    std::vector<std::array<Vec3, 2>> segments;
};

CrackGeometry geometryOf(const TriangleMesh& out) {
    CrackGeometry g;
    const Field& ids = out.lineData.at("crackId");
    for (std::size_t i = 0; i < out.lines.size(); ++i) {
        const Vec3 a = out.points[out.lines[i][0]], b = out.points[out.lines[i][1]];
        g.length += (b - a).norm();
        g.lengthById[int(ids.values[i])] += (b - a).norm();
        g.segments.push_back({a, b});
    }
    return g;
}

bool onSquareBoundary(const Vec3& p) {
    return p.x() == 0.0 || p.y() == 0.0 || std::abs(p.x() - 1.0) < 1e-12 || std::abs(p.y() - 1.0) < 1e-12;
}

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

}  // namespace

// Directional stress along x: cracks open against x, so they run along y.
TEST(CrackGrowth, DirectionalStressCracksRunPerpendicularToTheStress) {
    CrackSurface cs(irregularSquare(), directionalX());
    cs.run();
    const CrackGeometry g = geometryOf(crackOutputMesh(cs));
    double aligned = 0.0;
    for (const auto& s : g.segments) {
        const Vec3 d = s[1] - s[0];
        const double angleToY = std::acos(std::min(1.0, std::abs(d.normalized().y()))) * 180.0 / 3.14159265358979;
        if (angleToY <= 20.0) aligned += d.norm();
    }
    std::cout << "[ facts    ] crack length " << g.length << ", within 20 deg of y: " << aligned / g.length << "\n";
    EXPECT_GT(g.length, 5.0);  // several crack lengths across the unit square
    EXPECT_GE(aligned / g.length, 0.8) << "aligned " << aligned << " of " << g.length;
}

// Isotropic stress: an irregular network; the cut mesh is a manifold whose boundary is the
// square's boundary plus pairs of coincident crack edges.
TEST(CrackGrowth, IsotropicStressFormsAManifoldNetwork) {
    const TriangleMesh input = irregularSquare();
    CrackSurface cs(input, isotropic());
    cs.run();
    const TriangleMesh out = crackOutputMesh(cs);
    const MeshReport report = checkMesh(out);
    EXPECT_TRUE(report.isClean()) << describe(report);

    // Boundary edges: on the square's sides, or crack edges, and every crack edge twice
    // (two coincident boundary edges between different copies).
    const EdgeTable edges = buildEdgeTable(out);
    std::map<std::pair<int, int>, int> crackSides;
    const auto& origin = cs.pointOrigin();
    int boundary = 0;
    for (std::size_t e = 0; e < edges.edges.size(); ++e) {
        if (!edges.isBoundary(int(e))) {
            EXPECT_FALSE(cs.isCrackEdge(edges.edges[e].a, edges.edges[e].b));
            continue;
        }
        ++boundary;
        const int a = edges.edges[e].a, b = edges.edges[e].b;
        if (cs.isCrackEdge(a, b)) {
            ++crackSides[{std::min(origin[a], origin[b]), std::max(origin[a], origin[b])}];
        } else {
            EXPECT_TRUE(onSquareBoundary(out.points[a]) && onSquareBoundary(out.points[b]))
                << "boundary edge (" << a << ", " << b << ") is neither a crack nor the square's side";
        }
    }
    EXPECT_EQ(crackSides.size(), out.lines.size());
    for (const auto& [key, sides] : crackSides) EXPECT_EQ(sides, 2);

    // A network: cracks meet at junctions, and most of the length is in connected networks.
    std::map<int, int> degree;  // crack point -> crack segments at it
    for (const auto& l : out.lines) {
        ++degree[l[0]];
        ++degree[l[1]];
    }
    int junctions = 0;
    for (const auto& [v, d] : degree) junctions += d >= 3;
    const CrackGeometry g = geometryOf(out);
    double largest = 0.0;
    for (const auto& [id, len] : g.lengthById) largest = std::max(largest, len);
    std::cout << "[ facts    ] " << out.lines.size() << " crack edges, length " << g.length << ", " << junctions
              << " junctions, largest network " << largest / g.length << " of the length, " << g.lengthById.size()
              << " networks, " << cs.tipVertices().size() << " tips, " << report.boundaryLoops.size()
              << " boundary loops, " << report.components << " components\n";
    EXPECT_GE(junctions, 20);
    EXPECT_GT(largest, 0.5 * g.length) << "largest network " << largest << " of " << g.length;

    for (int t = 0; t < cs.triangleCount(); ++t) ASSERT_TRUE(cs.stress(t).allFinite());
    for (const Vec3& p : out.points) ASSERT_TRUE(p.allFinite());
}

// Splits carry the stress into the children rotated into their frames (3.11): without
// relaxation a uniform world stress stays the same world stress in every child.
TEST(CrackGrowth, SplitsKeepTheWorldStressOfTheParent) {
    CrackParameters p = directionalX(30);
    p.stress.direction = Vec3(1, 0.5, 0).normalized();
    p.relaxationSteps = 0;
    const TriangleMesh input = irregularSquare(5);
    CrackSurface cs(input, p);
    cs.run();
    ASSERT_GT(cs.triangleCount(), int(input.triangles.size()) + 50);
    const Mat3 expected = p.stress.direction * p.stress.direction.transpose();
    for (int t = 0; t < cs.triangleCount(); ++t) EXPECT_NEAR((cs.worldStress(t) - expected).norm(), 0.0, 1e-12);
}

// The relaxation's hot loop applies eq. 3.8 (addCornerForce) on flat arrays (crackStress.cpp);
// here one step (3.14, 3.15) is computed again from cornerForce, the reference form:
// d_n = dt sum_t f_t,n, d eps_t = sym(sum_i grad b_i (D^T d_i)^T). An irregular grid under
// a directional stress (its boundary nodes carry net forces). A flat kernel without the
// area factor or with D where D^T belongs is off by far more than the 1e-12 allowed.
TEST(CrackGrowth, RelaxationStepUsesTheElementForcesOfEq38) {
    CrackParameters p = directionalX(1);
    p.stress.direction = Vec3(1, 0.5, 0).normalized();
    const TriangleMesh input = irregularSquare(7);
    CrackSurface cs(input, p);
    const int nT = cs.triangleCount();
    std::vector<Vec3> force(static_cast<std::size_t>(cs.pointCount()), Vec3::Zero());
    std::vector<Mat2> before(static_cast<std::size_t>(nT));
    for (int t = 0; t < nT; ++t) {
        before[t] = cs.stress(t);
        for (int c = 0; c < 3; ++c) force[cs.triangles()[t][c]] += cornerForce(cs.elementOperator(t), before[t], c);
    }
    cs.relax(1);
    double largestChange = 0.0;
    for (int t = 0; t < nT; ++t) {
        const ElementOperator& op = cs.elementOperator(t);
        Mat2 strain = Mat2::Zero();
        for (int c = 0; c < 3; ++c) {
            const Vec2 d = op.toWorld.transpose() * (p.relaxationRate * force[cs.triangles()[t][c]]);
            strain += op.gradients.row(c).transpose() * d.transpose();
        }
        const Mat2 expected = before[t] + 0.5 * (strain + strain.transpose());
        largestChange = std::max(largestChange, (expected - before[t]).norm());
        EXPECT_NEAR((cs.stress(t) - expected).norm(), 0.0, 1e-12 * (1.0 + before[t].norm())) << "triangle " << t;
    }
    EXPECT_GT(largestChange, 1e-6);  // the step does change the boundary elements
}

// Cracks across a row of slivers (row 20 of an irregular grid moved to 1e-15 above row 19:
// cells of relative height 4e-14, as a re-tiler or a marching-cubes surface can leave them),
// with the floating-point traps on that the solver runs with: every element the splits make
// has a sound frame (hasSoundFrame), cracks get through the row, everything stays finite.
// (Here the cracks cross the row by snapping to its vertices; the edge-split guard itself,
// findCut's splitIsSound, is tested through hasSoundFrame in elementTest.cpp.)
TEST(CrackGrowth, CracksThroughARowOfSliversMakeNoDegenerateElement) {
    TriangleMesh mesh = irregularSquare(3);
    const int row = kCells / 2;
    for (int i = 0; i <= kCells; ++i)
        mesh.points[row * (kCells + 1) + i] = mesh.points[(row - 1) * (kCells + 1) + i] + Vec3(0, 1e-15, 0);
    int slivers = 0;
    for (int t = 0; t < int(mesh.triangles.size()); ++t) slivers += triangleArea(mesh, t) < 1e-12 * kSpacing * kSpacing;
    ASSERT_GE(slivers, kCells);
    CrackParameters p = directionalX(80);
    p.toughness = 0.5 * kSpacing;
    feclearexcept(FE_ALL_EXCEPT);
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    CrackSurface cs(mesh, p);
    cs.run();
    const TriangleMesh out = crackOutputMesh(cs, CrackOutputOptions{});
    fedisableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    ASSERT_GT(cs.statistics().splits, 20);
    for (int t = int(mesh.triangles.size()); t < cs.triangleCount(); ++t) {
        const Triangle& tri = cs.triangles()[t];
        EXPECT_TRUE(hasSoundFrame({cs.points()[tri[0]], cs.points()[tri[1]], cs.points()[tri[2]]})) << "new triangle " << t;
    }
    // Cracks on both sides of the sliver row (they run along y, across it).
    double below = 0, above = 0;
    for (std::size_t l = 0; l < out.lines.size(); ++l) {
        const double y = 0.5 * (out.points[out.lines[l][0]].y() + out.points[out.lines[l][1]].y());
        (y < 0.5 ? below : above) += (out.points[out.lines[l][1]] - out.points[out.lines[l][0]]).norm();
    }
    EXPECT_GT(below, 0.1);
    EXPECT_GT(above, 0.1);
    for (int t = 0; t < cs.triangleCount(); ++t) ASSERT_TRUE(cs.stress(t).allFinite()) << "triangle " << t;
    for (const Vec3& x : out.points) ASSERT_TRUE(x.allFinite());
}

// A sliver next to the free boundary: the relaxation would blow its stress up (its
// gradients are ~1e4 / spacing); the clamp keeps it bounded, and the run fails about as
// many nodes as the same mesh without the sliver.
TEST(CrackGrowth, ClampStopsASliverFromBreakingEverything) {
    const TriangleMesh plain = irregularSquare(8);
    TriangleMesh mesh = plain;
    const int sliver = insertSliver(mesh, 2 * (kCells / 2), 1e-4);  // a triangle on the lower side
    ASSERT_LT(triangleArea(mesh, sliver), 1e-4 * kSpacing * kSpacing);

    CrackParameters p = isotropic(40);
    p.toughness = 1.1 * kSpacing;
    auto maxStressOf = [](const CrackSurface& cs, bool& finite) {
        double m = 0.0;
        finite = true;
        for (int t = 0; t < cs.triangleCount(); ++t) {
            finite = finite && cs.stress(t).allFinite();
            if (finite) m = std::max(m, cs.stress(t).norm());
        }
        return m;
    };
    CrackSurface baseline(plain, p), clamped(mesh, p);
    baseline.run();
    clamped.run();
    bool finite = true;
    const double maxBaseline = maxStressOf(baseline, finite);
    const double maxClamped = maxStressOf(clamped, finite);
    EXPECT_TRUE(finite);
    const int failingBaseline = baseline.countFailingNodes(), failing = clamped.countFailingNodes();
    std::cout << "[ facts    ] no sliver: " << failingBaseline << " of " << baseline.pointCount()
              << " nodes failing, max |sigma| " << maxBaseline << "; sliver, clamp on: " << failing << " of "
              << clamped.pointCount() << " failing, max |sigma| " << maxClamped << ", sliver |sigma| "
              << clamped.stress(sliver).norm() << " (kappa cap " << clamped.kappaMax() << ")\n";
    EXPECT_LT(failing, failingBaseline + 20 + failingBaseline / 10);
    EXPECT_LT(failing, clamped.pointCount() / 10);
    EXPECT_LT(maxClamped, 1.5 * maxBaseline);

    // Without the clamp the same run breaks down (shows that the check above has teeth).
    p.clampFactor = 0.0;
    CrackSurface unclamped(mesh, p);
    unclamped.run();
    const double maxUnclamped = maxStressOf(unclamped, finite);
    std::cout << "[ facts    ] sliver, clamp off: max |sigma| " << maxUnclamped << (finite ? "" : " (then NaN/inf)") << ", "
              << unclamped.countFailingNodes() << " nodes failing\n";
    EXPECT_TRUE(!finite || maxUnclamped > 100.0 * maxClamped) << maxUnclamped;
}

TEST(CrackGrowth, SameSeedGivesTheSameBytes) {
    const TriangleMesh input = irregularSquare();
    auto runToBytes = [&](std::uint64_t seed) {
        CrackParameters p = isotropic(60);
        p.seed = seed;
        CrackSurface cs(input, p);
        cs.run();
        return writeMeshToBuffer(crackOutputMesh(cs), MeshFormat::vtp) + formatCrackSet(cs.crackSet());
    };
    const std::string a = runToBytes(5), b = runToBytes(5), c = runToBytes(6);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
}

// Larger alpha: the tips carry more of the excess, cracks grow longer and fewer (3.12).
TEST(CrackGrowth, PropagationMakesLongerCracks) {
    auto meanLength = [](double alpha) {
        CrackParameters p = directionalX(100);
        p.toughness = 0.8 * kSpacing;
        p.propagation = alpha;
        CrackSurface cs(irregularSquare(), p);
        cs.run();
        // Length per crack start: count segments' end points of degree 1 (tips and ends) / 2.
        const TriangleMesh out = crackOutputMesh(cs);
        std::map<int, int> degree;
        for (const auto& l : out.lines) {
            ++degree[l[0]];
            ++degree[l[1]];
        }
        int ends = 0;
        for (const auto& [v, d] : degree) ends += d == 1;
        return geometryOf(out).length / std::max(1, ends);
    };
    const double straight = meanLength(0.95), jagged = meanLength(0.0);
    std::cout << "[ facts    ] length per crack end: alpha 0.95 " << straight << ", alpha 0 " << jagged << "\n";
    EXPECT_GT(straight, 2.5 * jagged) << straight << " vs " << jagged;
}

// The crack set survives a text round trip, and re-cutting it on the welded (uncut) mesh
// reproduces the same cut topology: the path crack tracking uses.
TEST(CrackSets, RoundTripAndReopenOnTheWeldedMesh) {
    CrackSurface cs(irregularSquare(), isotropic(50));
    cs.run();
    const CrackSet set = cs.crackSet();
    ASSERT_GT(set.edges.size(), 50u);
    const std::string text = formatCrackSet(set);
    EXPECT_EQ(formatCrackSet(parseCrackSet(text, "set")), text);

    const TriangleMesh cut = cs.cutMesh();
    const TriangleMesh welded = weldPoints(cut, 0.0);
    ASSERT_LT(welded.points.size(), cut.points.size());
    CrackSurface reopened(welded, isotropic(0));
    EXPECT_EQ(reopened.applyCrackSet(set), 0);
    EXPECT_EQ(reopened.pointCount(), cs.pointCount());
    EXPECT_EQ(reopened.crackEdges().size(), cs.crackEdges().size());
    EXPECT_EQ(reopened.tipVertices().size(), cs.tipVertices().size());
    EXPECT_EQ(checkMesh(reopened.cutMesh()).boundaryLoops.size(), checkMesh(cut).boundaryLoops.size());
    EXPECT_EQ(formatCrackSet(reopened.crackSet()), text);

    // The same by vertex pairs of the welded mesh (what a tracker that restored the edges has).
    std::map<std::array<double, 3>, int> vertexAt;
    for (int v = 0; v < int(welded.points.size()); ++v)
        vertexAt[{welded.points[v].x(), welded.points[v].y(), welded.points[v].z()}] = v;
    std::vector<CrackSurface::CrackEdge> byVertex;
    for (const auto& e : set.edges) {
        const Vec3 a = set.points[e.a], b = set.points[e.b];
        byVertex.push_back({vertexAt.at({a.x(), a.y(), a.z()}), vertexAt.at({b.x(), b.y(), b.z()}), e.crackId});
    }
    byVertex.push_back({0, 0, 1});  // not an edge
    CrackSurface direct(welded, isotropic(0));
    EXPECT_EQ(direct.applyCrackEdges(byVertex), 1);
    EXPECT_EQ(direct.pointCount(), cs.pointCount());
    EXPECT_EQ(direct.crackEdges().size(), cs.crackEdges().size());

    // Edges that the mesh does not have (lost by a re-tiling, say) are counted, not cut.
    CrackSet withLost = set;
    withLost.points.push_back(Vec3(0.5, 0.5, 0.25));  // no mesh vertex there
    withLost.edges.push_back({0, int(withLost.points.size()) - 1, 0});
    CrackSurface partly(welded, isotropic(0));
    EXPECT_EQ(partly.applyCrackSet(withLost), 1);
    EXPECT_EQ(partly.crackEdges().size(), cs.crackEdges().size());
}

// Without cracks the distance field is the bounding-box diagonal everywhere.
TEST(CrackOutput, NoCracksGiveTheDiagonalAsDistance) {
    CrackParameters p = isotropic(5);
    p.toughness = 100.0;
    CrackSurface cs(irregularSquare(), p);
    cs.run();
    const TriangleMesh out = crackOutputMesh(cs);
    EXPECT_TRUE(out.lines.empty());
    for (double d : out.pointData.at("crackDistance").values) EXPECT_NEAR(d, std::sqrt(2.0), 1e-12);
}

// Continue growing from a saved state: the output's crackStress plus the crack set.
TEST(CrackSets, ContinueFromTheOutput) {
    CrackSurface first(irregularSquare(), isotropic(40));
    first.run();
    const TriangleMesh out = crackOutputMesh(first);
    const CrackSet set = first.crackSet();

    CrackParameters p = isotropic(40);
    p.stress.type = StressSource::Type::field;
    p.stress.fieldName = "crackStress";
    CrackSurface next(out, p);
    EXPECT_EQ(next.applyCrackSet(set), 0);
    for (int t = 0; t < first.triangleCount(); ++t)
        ASSERT_NEAR((next.worldStress(t) - first.worldStress(t)).norm(), 0.0, 1e-12);
    const std::size_t before = next.crackEdges().size();
    EXPECT_EQ(before, first.crackEdges().size());
    next.run();
    EXPECT_GT(next.crackEdges().size(), before + 100);
    // The earlier cracks are all still there.
    const CrackSet grown = next.crackSet();
    auto key = [](const Vec3& a, const Vec3& b) {
        std::array<double, 6> k{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
        if (std::make_tuple(a.x(), a.y(), a.z()) > std::make_tuple(b.x(), b.y(), b.z()))
            k = {b.x(), b.y(), b.z(), a.x(), a.y(), a.z()};
        return k;
    };
    std::set<std::array<double, 6>> grownKeys;
    for (const auto& e : grown.edges) grownKeys.insert(key(grown.points[e.a], grown.points[e.b]));
    for (const auto& e : set.edges) EXPECT_TRUE(grownKeys.count(key(set.points[e.a], set.points[e.b])));
}

TEST(CrackOutput, DistanceFieldIsTheDistanceToTheNearestCrackEdge) {
    CrackSurface cs(irregularSquare(), directionalX(40));
    cs.run();
    const TriangleMesh out = crackOutputMesh(cs);
    const CrackGeometry g = geometryOf(out);
    ASSERT_FALSE(g.segments.empty());
    const Field& d = out.pointData.at("crackDistance");
    double maxError = 0.0, maxDistance = 0.0;
    for (std::size_t v = 0; v < out.points.size(); ++v) {
        double best = 1e300;
        for (const auto& s : g.segments) best = std::min(best, segmentDistance(out.points[v], s[0], s[1]));
        maxError = std::max(maxError, std::abs(best - d.values[v]));
        maxDistance = std::max(maxDistance, best);
    }
    EXPECT_LT(maxError, 1e-12);
    EXPECT_GT(maxDistance, 2 * kSpacing);
    for (const auto& l : out.lines) EXPECT_EQ(d.values[l[0]], 0.0);
    // Crack lengths per line cell: the sum over a crack's cells.
    const Field& ids = out.lineData.at("crackId");
    const Field& lengths = out.lineData.at("crackLength");
    for (std::size_t i = 0; i < out.lines.size(); ++i)
        EXPECT_NEAR(lengths.values[i], g.lengthById.at(int(ids.values[i])), 1e-12);
}

TEST(CrackOutput, OpeningMovesTheTwoSidesApart) {
    CrackSurface cs(irregularSquare(), directionalX(40));
    cs.run();
    const double width = 0.2 * kSpacing;
    const TriangleMesh closed = crackOutputMesh(cs), open = crackOutputMesh(cs, {width});
    const auto& origin = cs.pointOrigin();
    std::map<int, std::vector<int>> copies;
    for (int v = 0; v < cs.pointCount(); ++v) copies[origin[v]].push_back(v);
    std::vector<double> gaps;
    for (const auto& [o, vs] : copies) {
        if (vs.size() != 2) continue;
        const double gap = (open.points[vs[0]] - open.points[vs[1]]).norm();
        EXPECT_LT(gap, 1.0 * width + 1e-12);
        gaps.push_back(gap);
    }
    ASSERT_GT(gaps.size(), 20u);
    std::sort(gaps.begin(), gaps.end());
    EXPECT_GT(gaps[gaps.size() / 2], 0.8 * width);  // most copies open by about the width
    for (int v : cs.tipVertices()) EXPECT_EQ((open.points[v] - closed.points[v]).norm(), 0.0);
    // Opening flips no triangle and keeps at least a fifth of each area.
    for (int t = 0; t < int(open.triangles.size()); ++t) {
        EXPECT_GT(triangleNormal(open, t).z(), 0.0);
        EXPECT_GE(triangleArea(open, t), 0.2 * triangleArea(closed, t) * (1 - 1e-9));
    }
}

TEST(CrackStress, FieldSourceRotatesTheTensorIntoEachFrame) {
    TriangleMesh mesh = irregularSquare(4);
    const Vec3 d = Vec3(0.6, 0.8, 0.0);
    Field stress = makeField(FieldKind::symmTensor, mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const double v[6] = {d.x() * d.x(), d.x() * d.y(), 0.0, d.y() * d.y(), 0.0, 5.0};  // zz is out of plane
        for (int k = 0; k < 6; ++k) stress.values[t * 6 + k] = 2.0 * v[k];
    }
    mesh.triangleData["stress"] = stress;
    CrackParameters field = isotropic(0), directional = isotropic(0);
    field.stress.type = StressSource::Type::field;
    directional.stress.type = StressSource::Type::directional;
    directional.stress.direction = d;
    directional.stress.magnitude = 2.0;
    const CrackSurface a(mesh, field), b(mesh, directional);
    for (int t = 0; t < a.triangleCount(); ++t) EXPECT_NEAR((a.stress(t) - b.stress(t)).norm(), 0.0, 1e-12);

    // Point data is averaged onto the triangles when there is no triangle field.
    TriangleMesh onPoints = irregularSquare(4);
    Field ps = makeField(FieldKind::symmTensor, onPoints.points.size());
    for (std::size_t v = 0; v < onPoints.points.size(); ++v) ps.values[v * 6 + 0] = onPoints.points[v].x();
    onPoints.pointData["stress"] = ps;
    const CrackSurface c(onPoints, field);
    for (int t = 0; t < c.triangleCount(); ++t) {
        const Mat3 s = c.worldStress(t);
        EXPECT_NEAR(s(0, 0), triangleCentre(onPoints, t).x(), 1e-12);
    }
}

TEST(CrackInput, BadInputIsRejectedWithAClearMessage) {
    auto message = [](const TriangleMesh& mesh, const CrackParameters& p) -> std::string {
        try {
            CrackSurface cs(mesh, p);
        } catch (const std::exception& e) {
            return e.what();
        }
        return "";
    };
    const TriangleMesh good = jitteredGrid(4, 1.0, 0.2, 1);
    CrackParameters field = isotropic(1);
    field.stress.type = StressSource::Type::field;
    EXPECT_NE(message(good, field).find("no symmetric-tensor field 'stress'"), std::string::npos);

    CrackParameters p = isotropic(1);
    p.toughness = 0.0;
    EXPECT_NE(message(good, p).find("toughness"), std::string::npos);
    p = isotropic(1);
    p.propagation = 1.5;
    EXPECT_NE(message(good, p).find("propagation"), std::string::npos);

    TriangleMesh fin = good;  // a third triangle on the edge that triangles 0 and 1 share
    std::vector<int> shared;
    for (int a : fin.triangles[0])
        if (cornerOf(fin.triangles[1], a) >= 0) shared.push_back(a);
    ASSERT_EQ(shared.size(), 2u);
    fin.points.emplace_back(0.1, 0.1, 1.0);
    fin.triangles.push_back({shared[0], shared[1], int(fin.points.size()) - 1});
    EXPECT_NE(message(fin, isotropic(1)).find("non-manifold"), std::string::npos) << message(fin, isotropic(1));
    TriangleMesh flipped = good;
    std::swap(flipped.triangles[3][0], flipped.triangles[3][1]);
    EXPECT_NE(message(flipped, isotropic(1)).find("oriented inconsistently"), std::string::npos);
    TriangleMesh nan = good;
    nan.points[2].x() = std::nan("");
    EXPECT_NE(message(nan, isotropic(1)).find("point 2 is not finite"), std::string::npos);
    TriangleMesh flat = good;
    flat.points[6] = flat.points[5];
    EXPECT_NE(message(flat, isotropic(1)).find("degenerate"), std::string::npos);
    TriangleMesh bowtie;  // two triangles sharing only point 0
    bowtie.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
    bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
    EXPECT_NE(message(bowtie, isotropic(1)).find("non-manifold vertex"), std::string::npos);
    EXPECT_NE(message(TriangleMesh{}, isotropic(1)).find("no triangles"), std::string::npos);
}

TEST(CrackSets, MalformedFilesNameTheLine) {
    auto message = [](const std::string& text) -> std::string {
        try {
            parseCrackSet(text, "c.txt");
        } catch (const CrackInputError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(message("crevasseCrackSet 1\npoints 0\nedges 0\ntips 0\n"), "");
    EXPECT_NE(message("hello\n").find("c.txt: line 1: not a crack set"), std::string::npos);
    EXPECT_NE(message("crevasseCrackSet 1\npoints 2\n0 0 0\n1 1 x\n").find("c.txt: line 4: point 1"), std::string::npos);
    EXPECT_NE(message("crevasseCrackSet 1\npoints 1\n0 0 0\nedges 1\n0 3 0\n").find("line 5: edge 0: point index out of range"),
              std::string::npos);
    EXPECT_NE(message("crevasseCrackSet 1\npoints 99999999\n").find("larger than the file"), std::string::npos);
    EXPECT_NE(message("crevasseCrackSet 1\npoints 1\n0 0 0\n").find("unexpected end of file"), std::string::npos);
}

// A closed curved surface (sphere from marching tetrahedra): the network forms on it too;
// the cut mesh stays manifold and all its boundary edges are crack edges.
TEST(CrackGrowth, CracksOnAClosedCurvedSurface) {
    const TriangleMesh sphere =
        contourImplicit([](const Vec3& p) { return p.norm() - 0.8; }, Vec3::Constant(-1), Vec3::Constant(1),
                        Eigen::Vector3i(24, 24, 24));
    ASSERT_TRUE(checkMesh(sphere).isClosed());
    double meanEdge = 0.0;
    for (const auto& t : sphere.triangles) meanEdge += (sphere.points[t[1]] - sphere.points[t[0]]).norm();
    meanEdge /= double(sphere.triangles.size());
    CrackParameters p;
    p.toughness = 0.6 * meanEdge;
    p.iterations = 100;
    CrackSurface cs(sphere, p);
    cs.run();
    const TriangleMesh out = crackOutputMesh(cs);
    const MeshReport report = checkMesh(out);
    EXPECT_TRUE(report.isClean()) << describe(report);
    const EdgeTable edges = buildEdgeTable(out);
    int boundary = 0;
    for (std::size_t e = 0; e < edges.edges.size(); ++e) {
        if (!edges.isBoundary(int(e))) continue;
        ++boundary;
        EXPECT_TRUE(cs.isCrackEdge(edges.edges[e].a, edges.edges[e].b));
    }
    EXPECT_EQ(boundary, 2 * int(out.lines.size()));
    EXPECT_GT(out.lines.size(), 300u);
    // Cut, not moved: every point still lies on the sphere's polyhedral surface, and
    // every triangle keeps its outward orientation.
    for (int t = 0; t < int(out.triangles.size()); ++t) EXPECT_GT(triangleNormal(out, t).dot(triangleCentre(out, t)), 0.0);
    EXPECT_NEAR(surfaceArea(out), surfaceArea(sphere), 1e-9 * surfaceArea(sphere));
    for (int t = 0; t < cs.triangleCount(); ++t) ASSERT_TRUE(cs.stress(t).allFinite());
    std::cout << "[ facts    ] sphere: " << sphere.triangles.size() << " -> " << out.triangles.size() << " triangles, "
              << out.lines.size() << " crack edges, " << report.components << " pieces\n";
}

// Many settings, including extreme ones (everything failing, no snapping, alpha 1, regular
// grids): the cut mesh is always a clean manifold whose boundary is the square's boundary
// plus coincident pairs of crack edges, and nothing becomes NaN.
TEST(CrackGrowth, ExtremeSettingsKeepTheMeshSound) {
    struct Setting { double tauOverSpacing, alpha, snap, boundarySnap, jitter; bool randomDiagonals; int type; };
    const Setting settings[] = {
        {0.2, 0.95, 15, 25, 0.3, true, 0}, {0.2, 1.0, 0, 0, 0.3, true, 1}, {0.5, 0.0, 30, 40, 0.0, false, 0},
        {0.9, 1.0, 15, 25, 0.0, true, 1},  {0.4, 0.5, 5, 5, 0.35, true, 2},  {0.7, 0.95, 15, 25, 0.1, false, 2},
    };
    int run = 0;
    for (const Setting& s : settings) {
        CrackParameters p;
        const int n = 16;
        p.toughness = s.tauOverSpacing / n;
        p.propagation = s.alpha;
        p.snapAngleDeg = s.snap;
        p.boundarySnapAngleDeg = s.boundarySnap;
        p.iterations = 60;
        p.splitsPerIteration = 8;
        p.seed = std::uint64_t(run);
        if (s.type == 1) {
            p.stress.type = StressSource::Type::directional;
            p.stress.direction = Vec3(1, 2, 0).normalized();
        }
        if (s.type == 2) p.stress.magnitude = 1.0;
        const TriangleMesh input = jitteredGrid(n, 1.0, s.jitter, 100 + run, s.randomDiagonals);
        for (int t = 0; t < int(input.triangles.size()); ++t) ASSERT_GT(triangleNormal(input, t).z(), 0.0);
        CrackSurface cs(input, p);
        cs.run();
        const TriangleMesh out = crackOutputMesh(cs, {0.1 / n});
        const TriangleMesh closed = cs.cutMesh();
        const MeshReport report = checkMesh(closed);
        EXPECT_TRUE(report.isClean()) << "setting " << run << ": " << describe(report);
        const EdgeTable edges = buildEdgeTable(closed);
        int crackBoundary = 0;
        for (std::size_t e = 0; e < edges.edges.size(); ++e) {
            const int a = edges.edges[e].a, b = edges.edges[e].b;
            if (!edges.isBoundary(int(e))) {
                EXPECT_FALSE(cs.isCrackEdge(a, b)) << "setting " << run;
            } else if (cs.isCrackEdge(a, b)) {
                ++crackBoundary;
            } else {
                EXPECT_TRUE(onSquareBoundary(closed.points[a]) && onSquareBoundary(closed.points[b])) << "setting " << run;
            }
        }
        EXPECT_EQ(crackBoundary, 2 * int(out.lines.size())) << "setting " << run;
        EXPECT_GT(out.lines.size(), 10u) << "setting " << run;
        for (const Vec3& q : out.points) ASSERT_TRUE(q.allFinite());
        for (int t = 0; t < cs.triangleCount(); ++t) {
            ASSERT_TRUE(cs.stress(t).allFinite());
            EXPECT_GT(triangleNormal(out, t).z(), 0.0) << "setting " << run << " triangle " << t;
        }
        ++run;
    }
}

// Input fields travel with the cut: point fields are interpolated on inserted vertices
// (exact for a linear field) and copied to vertex copies; triangle fields come from the
// parent triangle, whose area contains the child.
TEST(CrackOutput, InputFieldsAreCarriedThroughTheCut) {
    TriangleMesh input = irregularSquare(6);
    Field velocity = makeField(FieldKind::vector, input.points.size());
    for (std::size_t v = 0; v < input.points.size(); ++v) {
        const Vec3& q = input.points[v];
        velocity.values[3 * v + 0] = 1.0 + q.x();
        velocity.values[3 * v + 1] = 2.0 * q.y() - q.x();
        velocity.values[3 * v + 2] = 0.5;
    }
    input.pointData["velocity"] = velocity;
    Field parent = makeField(FieldKind::scalar, input.triangles.size());
    for (std::size_t t = 0; t < input.triangles.size(); ++t) parent.values[t] = double(t);
    input.triangleData["parent"] = parent;

    CrackSurface cs(input, isotropic(40));
    cs.run();
    const TriangleMesh out = crackOutputMesh(cs);
    ASSERT_GT(out.points.size(), input.points.size() + 100);
    const Field& v = out.pointData.at("velocity");
    for (std::size_t i = 0; i < out.points.size(); ++i) {
        const Vec3& q = out.points[i];
        EXPECT_NEAR(v.values[3 * i + 0], 1.0 + q.x(), 1e-12);
        EXPECT_NEAR(v.values[3 * i + 1], 2.0 * q.y() - q.x(), 1e-12);
        EXPECT_NEAR(v.values[3 * i + 2], 0.5, 1e-12);
    }
    const Field& p = out.triangleData.at("parent");
    for (int t = 0; t < int(out.triangles.size()); ++t) {
        const Triangle& par = input.triangles[std::size_t(p.values[t])];
        const Vec3 c = triangleCentre(out, t);
        // Barycentric coordinates of the child's centre in the parent: all >= 0.
        const Vec3 a = input.points[par[0]], b = input.points[par[1]], d = input.points[par[2]];
        const double area = (b - a).cross(d - a).z();
        const double l0 = (b - c).cross(d - c).z() / area, l1 = (d - c).cross(a - c).z() / area;
        EXPECT_GE(l0, -1e-12);
        EXPECT_GE(l1, -1e-12);
        EXPECT_GE(1.0 - l0 - l1, -1e-12);
    }
}

// Other shapes: a torus (closed, genus 1) under directional stress and a bumpy open
// height field under isotropic stress stay clean manifolds; opening flips no triangle.
TEST(CrackGrowth, CracksOnATorusAndABumpyPatch) {
    const TriangleMesh torus = contourImplicit(
        [](const Vec3& p) {
            const double ring = std::sqrt(p.x() * p.x() + p.y() * p.y()) - 0.6;
            return std::sqrt(ring * ring + p.z() * p.z()) - 0.25;
        },
        Vec3::Constant(-1), Vec3::Constant(1), Eigen::Vector3i(26, 26, 14));
    const TriangleMesh bumps =
        heightFieldPatch([](double x, double y) { return 0.2 * std::sin(5 * x + 1) * std::cos(4 * y); }, 0, 1, 40);
    int shape = 0;
    for (const TriangleMesh* mesh : {&torus, &bumps}) {
        double meanEdge = 0.0;
        for (const auto& t : mesh->triangles) meanEdge += (mesh->points[t[1]] - mesh->points[t[0]]).norm();
        meanEdge /= double(mesh->triangles.size());
        CrackParameters p;
        p.toughness = 0.5 * meanEdge;
        p.iterations = 80;
        p.seed = 9;
        if (shape == 0) {
            p.stress.type = StressSource::Type::directional;
            p.stress.direction = Vec3(1, 0.3, 0.4).normalized();
        }
        CrackSurface cs(*mesh, p);
        cs.run();
        const TriangleMesh closed = cs.cutMesh(), open = crackOutputMesh(cs, {0.1 * meanEdge});
        const MeshReport report = checkMesh(closed);
        EXPECT_TRUE(report.isClean()) << "shape " << shape << ": " << describe(report);
        EXPECT_GT(open.lines.size(), 100u) << "shape " << shape;
        const EdgeTable edges = buildEdgeTable(closed);
        for (std::size_t e = 0; e < edges.edges.size(); ++e)
            if (!edges.isBoundary(int(e))) EXPECT_FALSE(cs.isCrackEdge(edges.edges[e].a, edges.edges[e].b));
        for (int t = 0; t < cs.triangleCount(); ++t) {
            ASSERT_TRUE(cs.stress(t).allFinite());
            EXPECT_GT(triangleNormal(open, t).dot(triangleNormal(closed, t)), 0.0) << "shape " << shape;
        }
        EXPECT_NEAR(surfaceArea(closed), surfaceArea(*mesh), 1e-9 * surfaceArea(*mesh));
        ++shape;
    }
}

// Issue 16: run() stops once an iteration changes nothing, and stopping changes nothing.
namespace {
void expectSameState(const CrackSurface& a, const CrackSurface& b) {
    ASSERT_EQ(a.pointCount(), b.pointCount());
    ASSERT_EQ(a.triangleCount(), b.triangleCount());
    const auto ea = a.crackEdges(), eb = b.crackEdges();
    ASSERT_EQ(ea.size(), eb.size());
    for (std::size_t i = 0; i < ea.size(); ++i) {
        EXPECT_EQ(ea[i].a, eb[i].a);
        EXPECT_EQ(ea[i].b, eb[i].b);
    }
    for (int t = 0; t < a.triangleCount(); ++t) ASSERT_TRUE(a.stress(t) == b.stress(t)) << "triangle " << t;
}
}  // namespace

TEST(CrackGrowth, RunStopsWhenNothingChangesAndTheResultIsTheSame) {
    const TriangleMesh mesh = irregularSquare();
    // Below the toughness, without relaxation: the first iteration changes nothing.
    CrackParameters calm = isotropic(kMaxIterations);
    calm.stress.magnitude = 0.5;
    calm.relaxationSteps = 0;
    CrackSurface quiet(mesh, calm);
    quiet.run();
    EXPECT_EQ(quiet.statistics().iterations, 1);
    EXPECT_EQ(quiet.statistics().splits, 0);
    // Above it, without relaxation: cracks grow until no node can split, then the run stops
    // far before its 100000 iterations; more iterations by hand give exactly the same state.
    CrackParameters frozen = isotropic(kMaxIterations);
    frozen.relaxationSteps = 0;
    CrackSurface stopped(mesh, frozen);
    stopped.run();
    const int used = stopped.statistics().iterations;
    std::cout << "[ facts    ] no relaxation: stopped after " << used << " of " << kMaxIterations << " iterations, "
              << stopped.statistics().splits << " splits\n";
    EXPECT_GT(stopped.statistics().splits, 10);
    EXPECT_LT(used, 2000);
    CrackSurface byHand(mesh, frozen);
    for (int i = 0; i < used + 20; ++i) byHand.iterate();
    expectSameState(stopped, byHand);
    // With relaxation (the defaults): run() equals the same number of iterate() calls.
    CrackSurface relaxed(mesh, isotropic(60));
    relaxed.run();
    CrackSurface relaxedByHand(mesh, isotropic(60));
    for (int i = 0; i < relaxed.statistics().iterations; ++i) relaxedByHand.iterate();
    expectSameState(relaxed, relaxedByHand);
}

// A corner of the open surface with a single triangle gains a second one when the edge
// across from it is split. Its strength response r(d) (v+ under a unit stress), computed
// with the one triangle, was zero, so its threshold sigma_t r(d) was zero and the queue's
// v+/tau divided by zero: SIGFPE under OpenFOAM's floating-point traps (FOAM_SIGFPE, the
// function object and foamSurfaceCracks; the 10^6-cell glacier's third frame), an infinite
// priority without them. Runs with the traps on, in a child process, on open grids cracked
// far past their strength (negative control: before the response was recomputed, seeds
// of these grids died of SIGFPE).
TEST(CrackGrowthDeathTest, PhysicalUnitsNeverDivideByAZeroThreshold) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
        CrackParameters p;
        p.tensileStrength = 0.2;  // Pa, against an isotropic 1 Pa: every node fails
        p.stress.magnitude = 1.0;
        p.stressShadow = seed % 2 ? 0.1 : 0.0;
        p.flawSpacing = 0.1;  // the strength's scatter, on the shadow's lattice of the odd seeds
        p.iterations = 60;
        p.splitsPerIteration = 8;
        p.seed = seed;
        const TriangleMesh input = jitteredGrid(12, 1.0, 0.3, 200 + seed, true);
        EXPECT_EXIT(
            {
                feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
                CrackSurface cs(input, p);
                cs.run();
                std::exit(cs.triangleCount() > int(input.triangles.size()) ? 0 : 2);
            },
            ::testing::ExitedWithCode(0), "")
            << "seed " << seed;
    }
}
