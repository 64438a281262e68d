// Frame continuity of the toughness (issue 18, item 5): in physical units the toughness
// variation 1 + v (2u - 1) is a lattice field (spacing flawSpacing, else stressShadow) of
// the material point's reference position X, which the tracker carries with the surface
// from frame to frame (docs/surfaceCracks.md, "Material points"). The first tests run with
// a shadow, the last two without (flawSpacing alone, as every tutorial). The independent reference is the analytic
// motion: a plate translated at constant velocity u has its material point of frame 0 at
// x - u t, whatever the tracker did; the negative control is the Eulerian field (X = x),
// which changes by order v as the plate moves through the lattice.
#include "crevasse/cracks/crackStress.hpp"
#include "crevasse/cracks/crackSurface.hpp"
#include "crevasse/retile/retile.hpp"
#include "crevasse/testSupport/implicit.hpp"
#include "crevasse/tracking/crackTracker.hpp"
#include "crevasse/tracking/trackerOptions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace crevasse;
using namespace crevasse::tracking;

namespace {

constexpr double kStrength = 1e5;  // Pa
constexpr double kShadow = 0.1;    // m: the lattice spacing of the variation
constexpr double kVariation = 0.05;

TrackerOptions physicalOptions() {
    TrackerOptions o;
    o.retile.vertices = 1200;
    o.retile.seed = 3;
    o.cracks.tensileStrength = kStrength;
    o.cracks.stressShadow = kShadow;
    o.cracks.toughnessVariation = kVariation;
    o.cracks.relaxationSteps = 0;
    o.cracks.iterations = 200;
    o.cracks.splitsPerIteration = 20;
    o.cracks.seed = 11;
    return o;
}

// The 1 m x 1 m plate z = 0 moved by `shift`, with the uniform velocity u and the stress
// sigma_xx = tension.
TriangleMesh plate(const Vec3& shift, const Vec3& u, double tension) {
    TriangleMesh mesh = heightFieldPatch([](double, double) { return 0.0; }, 0.0, 1.0, 30);
    for (Vec3& p : mesh.points) p += shift;
    Field velocity = makeField(FieldKind::vector, mesh.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
        for (int k = 0; k < 3; ++k) velocity.values[3 * i + k] = u[k];
    mesh.pointData["U"] = velocity;
    Field stress = makeField(FieldKind::symmTensor, mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) stress.values[6 * t] = tension;
    mesh.triangleData["stress"] = stress;
    return mesh;
}

Vec3 vectorAt(const TriangleMesh& mesh, const std::string& name, std::size_t i) {
    const std::vector<double>& v = mesh.pointData.at(name).values;
    return Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
}

double factorAt(const TriangleMesh& mesh, std::size_t i) { return mesh.pointData.at("toughnessFactor").values[i]; }

}  // namespace

// A plate translated rigidly at u = (0.07, 0.03, 0) m/s over four frames 1 s apart (0.23 m,
// over two lattice cells of L = 0.1 m, in all), cracking under 1.5 sigma_t along x: every node of every
// frame's cut surface (re-tiled vertices, crack points, inserted vertices and the copies of
// split ones) has the toughness factor of its material point at frame 0, x - u t, to 1e-9
// relative. Negative control: the Eulerian factor at x differs from it by order v (mean
// above v/4, largest above v).
TEST(MaterialPoint, TranslatedPlateKeepsEveryNodesToughness) {
    const TrackerOptions options = physicalOptions();
    CrackTracker tracker(options);
    const Vec3 u(0.07, 0.03, 0.0);
    int cracked = 0;
    for (int k = 0; k < 4; ++k) {
        const double t = k;
        const Frame frame = tracker.advance(plate(t * u, u, 1.5 * kStrength), t);
        const TriangleMesh& s = frame.surface;
        ASSERT_TRUE(s.pointData.count(cracks::kReferencePositionField));
        ASSERT_TRUE(s.pointData.count("toughnessFactor"));
        cracked += frame.statistics.splits;
        double worst = 0, eulerianSum = 0, eulerianMax = 0, carriedWorst = 0;
        for (std::size_t i = 0; i < s.points.size(); ++i) {
            const Vec3 X0 = s.points[i] - t * u;  // the material point at frame 0, by the motion
            const double expected = cracks::materialVariation(options.cracks, X0);
            worst = std::max(worst, std::abs(factorAt(s, i) / expected - 1.0));
            carriedWorst = std::max(carriedWorst, (vectorAt(s, cracks::kReferencePositionField, i) - X0).norm());
            const double eulerian = cracks::materialVariation(options.cracks, s.points[i]);
            eulerianSum += std::abs(eulerian - expected);
            eulerianMax = std::max(eulerianMax, std::abs(eulerian - expected));
        }
        const double eulerianMean = eulerianSum / double(s.points.size());
        std::printf("  frame %d: %zu nodes, %d splits; carried factor off by %.2e (X by %.2e m), "
                    "Eulerian off by %.4f mean, %.4f largest\n",
                    k, s.points.size(), frame.statistics.splits, worst, carriedWorst, eulerianMean, eulerianMax);
        EXPECT_LE(worst, 1e-9) << "frame " << k;
        if (k > 0) {
            EXPECT_GT(eulerianMean, 0.25 * kVariation) << "frame " << k << ": the Eulerian field hardly changed";
            EXPECT_GT(eulerianMax, kVariation) << "frame " << k;
        }
    }
    EXPECT_GT(cracked, 0) << "no cracks: the split nodes were not tested";
}

// A stationary plate: X = x in every frame, and the toughness factor is today's Eulerian
// one, 1 + v (2u(x) - 1), to round-off.
TEST(MaterialPoint, StationaryPlateKeepsTheEulerianToughness) {
    const TrackerOptions options = physicalOptions();
    CrackTracker tracker(options);
    for (int k = 0; k < 3; ++k) {
        const Frame frame = tracker.advance(plate(Vec3::Zero(), Vec3::Zero(), 1.5 * kStrength), double(k));
        const TriangleMesh& s = frame.surface;
        double worst = 0, carriedWorst = 0;
        for (std::size_t i = 0; i < s.points.size(); ++i) {
            carriedWorst = std::max(carriedWorst, (vectorAt(s, cracks::kReferencePositionField, i) - s.points[i]).norm());
            const double eulerian = cracks::materialVariation(options.cracks, s.points[i]);
            worst = std::max(worst, std::abs(factorAt(s, i) / eulerian - 1.0));
        }
        EXPECT_LE(carriedWorst, 1e-12) << "frame " << k;
        EXPECT_LE(worst, 1e-12) << "frame " << k;
    }
}

// The state file carries the surface and its reference positions: a run continued from a
// saved state gives the same reference positions and toughness factors, bit for bit, as
// the uninterrupted run. A version 2 state (no surface) still loads; its next frame starts
// every material point where it is (X = x).
TEST(MaterialPoint, StateRoundTripKeepsTheReferencePositions) {
    const TrackerOptions options = physicalOptions();
    const Vec3 u(0.07, 0.03, 0.0);
    auto frame = [&](int k) { return plate(double(k) * u, u, 1.5 * kStrength); };
    CrackTracker straight(options);
    straight.advance(frame(0), 0.0);
    straight.advance(frame(1), 1.0);
    const Frame expected = straight.advance(frame(2), 2.0);

    CrackTracker before(options);
    before.advance(frame(0), 0.0);
    before.advance(frame(1), 1.0);
    const std::string state = ::testing::TempDir() + "materialPointState";
    before.saveState(state);
    std::ifstream in(state);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "crevasseCrackTracker 3");
    CrackTracker after(options);
    after.loadState(state);
    const Frame resumed = after.advance(frame(2), 2.0);

    ASSERT_EQ(resumed.surface.points.size(), expected.surface.points.size());
    EXPECT_EQ(resumed.surface.pointData.at(cracks::kReferencePositionField).values,
              expected.surface.pointData.at(cracks::kReferencePositionField).values);
    EXPECT_EQ(resumed.surface.pointData.at("toughnessFactor").values,
              expected.surface.pointData.at("toughnessFactor").values);
    // ... and they are the carried ones, not the positions.
    const TriangleMesh& s = resumed.surface;
    double off = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i)
        off = std::max(off, (vectorAt(s, cracks::kReferencePositionField, i) - (s.points[i] - 2.0 * u)).norm());
    EXPECT_LE(off, 1e-12);

    const std::string old = ::testing::TempDir() + "materialPointStateV2";
    std::ofstream(old) << "crevasseCrackTracker 2\ntime 1\nadvectedTime 1\nvelocities 0\nnormals 0\nopenings 0\n"
                          "crackSet\ncrevasseCrackSet 1\npoints 0\nedges 0\ntips 0\n";
    CrackTracker fromOld(options);
    fromOld.loadState(old);
    const Frame first = fromOld.advance(frame(2), 2.0);
    double moved = 0;
    for (std::size_t i = 0; i < first.surface.points.size(); ++i)
        moved = std::max(moved, (vectorAt(first.surface, cracks::kReferencePositionField, i) - first.surface.points[i]).norm());
    EXPECT_EQ(moved, 0.0);
}

// The crack solver itself: a node's factor is the field at its reference position (the
// input's point field), for the input nodes and for the nodes the cracks insert (their X
// interpolated along the edge, as the cut mesh carries it). With the raw toughness (the
// thesis's units) the field changes nothing: the factors are the seeded draws.
TEST(MaterialPoint, CrackNodesTakeTheFieldAtTheirReferencePosition) {
    RetileOptions r;
    r.vertices = 1200;
    r.seed = 3;
    TriangleMesh mesh = retileSurface(plate(Vec3::Zero(), Vec3::Zero(), 0.0), r).mesh;
    const Vec3 offset(0.37, -0.21, 0.05);
    Field X = makeField(FieldKind::vector, mesh.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
        for (int k = 0; k < 3; ++k) X.values[3 * i + k] = mesh.points[i][k] + offset[k];
    TriangleMesh withX = mesh;
    withX.pointData[cracks::kReferencePositionField] = X;

    cracks::CrackParameters p = physicalOptions().cracks;
    p.stress.type = cracks::StressSource::Type::directional;
    p.stress.magnitude = 1.5 * kStrength;
    p.stress.direction = Vec3::UnitX();
    cracks::CrackSurface c(withX, p);
    c.run();
    ASSERT_GT(c.pointCount(), int(mesh.points.size())) << "no node inserted or split";
    const TriangleMesh cut = c.cutMesh();
    double worst = 0, eulerian = 0;
    for (int v = 0; v < c.pointCount(); ++v) {
        const Vec3 Xv = vectorAt(cut, cracks::kReferencePositionField, std::size_t(v));
        worst = std::max(worst, std::abs(c.toughnessFactor(v) - cracks::materialVariation(p, Xv)));
        eulerian = std::max(eulerian, std::abs(c.toughnessFactor(v) - cracks::materialVariation(p, c.points()[v])));
    }
    EXPECT_LE(worst, 1e-15);
    EXPECT_GT(eulerian, kVariation) << "the offset should have moved the field";

    cracks::CrackParameters raw = p;
    raw.tensileStrength = 0.0;
    raw.toughness = 0.02;
    raw.stressShadow = 0.0;
    cracks::CrackSurface a(mesh, raw), b(withX, raw);
    for (int v = 0; v < a.pointCount(); ++v) ASSERT_EQ(a.toughnessFactor(v), b.toughnessFactor(v)) << "node " << v;
}

namespace {

// The physical options without a stress shadow: the strength's scatter on the lattice of
// flawSpacing alone (what every tutorial uses).
TrackerOptions flawOptions() {
    TrackerOptions o = physicalOptions();
    o.cracks.stressShadow = 0.0;
    o.cracks.flawSpacing = kShadow;
    return o;
}

struct CarriedFactors {
    int matched = 0;       // nodes of a later frame at the material point of a node of frame 0
    double largest = 0.0;  // largest |factor there - factor of that frame-0 node|
    double mean = 0.0;
    double fieldWorst = 0.0;  // largest |factor - materialVariation(x - u t)| (physical units)
    int splits = 0;
};

// Frames 0, 1, 2 of the plate translated at u, cracking under `tension` along x. A node of
// frame k is the material point of a frame-0 node j when x_i - u t = x_j to 1e-9 m: the
// crack points, which the tracker advects (exactly, at a uniform velocity) and re-tiles as
// fixed vertices, and their copies on the lips.
CarriedFactors carryThroughFrames(const TrackerOptions& options, const Vec3& u, double tension) {
    CrackTracker tracker(options);
    CarriedFactors r;
    TriangleMesh first;
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double t = k;
        const Frame frame = tracker.advance(plate(t * u, u, tension), t);
        const TriangleMesh& s = frame.surface;
        r.splits += frame.statistics.splits;
        for (std::size_t i = 0; i < s.points.size(); ++i) {
            const Vec3 X0 = s.points[i] - t * u;
            if (options.cracks.tensileStrength > 0.0)
                r.fieldWorst =
                    std::max(r.fieldWorst, std::abs(factorAt(s, i) - cracks::materialVariation(options.cracks, X0)));
            if (k == 0) continue;
            for (std::size_t j = 0; j < first.points.size(); ++j) {
                if ((first.points[j] - X0).norm() > 1e-9) continue;
                const double d = std::abs(factorAt(s, i) - factorAt(first, j));
                r.largest = std::max(r.largest, d);
                sum += d;
                ++r.matched;
                break;
            }
        }
        if (k == 0) first = s;
    }
    r.mean = r.matched ? sum / r.matched : 0.0;
    return r;
}

}  // namespace

// Issue 18, item 5, without a stress shadow (every tutorial: tensileStrength and flawSpacing):
// the plate translated between frames keeps the toughness factor of its material points.
// Every node of every frame has the factor frame 0 gave its material point, the field at
// x - u t, to 1e-12; the nodes that are the same material point as a node of frame 0 (the
// carried crack points) have that node's factor, to 1e-12.
// Negative control: the old behaviour, a seeded draw per node in every frame, fails this.
// tensileStrength without stressShadow drew uniform01(rng_) per node, as the raw toughness
// still does (CrackStress::drawVariation); run in those units the same carried points have
// factors that differ from frame 0's by order v (mean above v/4). Checked against the old
// drawVariation itself (tensileStrength without stressShadow drawing per node): the first
// part fails, the carried points off by 0.098 and the field by 0.098.
TEST(MaterialPoint, TranslatedPlateWithoutShadowKeepsTheToughness) {
    const Vec3 u(0.07, 0.03, 0.0);
    const double kLoad = 0.97 * kStrength;  // without a shadow: only the weaker material cracks
    const CarriedFactors field = carryThroughFrames(flawOptions(), u, kLoad);
    std::printf("  flawSpacing: %d carried nodes, factors off by %.2e largest; field off by %.2e; %d splits\n",
                field.matched, field.largest, field.fieldWorst, field.splits);
    EXPECT_GT(field.splits, 0) << "no cracks";
    EXPECT_GT(field.matched, 20) << "too few carried crack points to compare";
    EXPECT_LE(field.largest, 1e-12);
    EXPECT_LE(field.fieldWorst, 1e-12);

    TrackerOptions drawn = flawOptions();
    drawn.cracks.tensileStrength = 0.0;
    drawn.cracks.flawSpacing = 0.0;
    drawn.cracks.toughness = kStrength / std::sqrt(double(drawn.retile.vertices));  // sigma_t x edge
    const CarriedFactors control = carryThroughFrames(drawn, u, kLoad);
    std::printf("  per-node draw: %d carried nodes, factors off by %.4f mean, %.4f largest\n", control.matched,
                control.mean, control.largest);
    ASSERT_GT(control.matched, 20) << "the control has too few carried crack points";
    EXPECT_GT(control.mean, 0.25 * kVariation) << "the per-node draw should have redrawn the carried points";
}

namespace {

struct FactorStatistics {
    double mean = 0.0, spread = 0.0;  // over the values (spread: standard deviation)
};

FactorStatistics statistics(const std::vector<double>& values) {
    FactorStatistics s;
    for (double f : values) s.mean += f;
    s.mean /= double(values.size());
    for (double f : values) s.spread += (f - s.mean) * (f - s.mean);
    s.spread = std::sqrt(s.spread / double(values.size()));
    return s;
}

// The factors of the nodes of the 1 m plate re-tiled to `vertices` (X = x).
std::vector<double> nodeFactors(const cracks::CrackParameters& p, int vertices) {
    RetileOptions r;
    r.vertices = vertices;
    r.seed = 5;
    r.maxVerticesPerTriangle = 1e9;
    const TriangleMesh mesh = retileSurface(plate(Vec3::Zero(), Vec3::Zero(), 0.0), r).mesh;
    const cracks::CrackSurface c(mesh, p);
    std::vector<double> f(std::size_t(c.pointCount()));
    for (int v = 0; v < c.pointCount(); ++v) f[std::size_t(v)] = c.toughnessFactor(v);
    return f;
}

}  // namespace

// The strength's scatter is a property of the material, not of the re-tiling: the mean and
// the spread (standard deviation) of the toughness factor over the plate are the same on
// 1000 and 8000 vertices and equal to those of the field itself over the plate (a 400 x 400
// midpoint quadrature), two-sided. Tolerances from the node sampling: the spread of the
// factor is about 2 v / sqrt(27) = 0.019 (bilinear interpolation of uniform values in the
// lattice plane z = 0), so 1000 nodes give its mean to about 0.019 / sqrt(1000) = 6e-4
// (independent samples; the re-tiling's even spacing does better) and its spread to about
// 1 / sqrt(2000) = 2 %: 2e-3 and 10 %. (A draw per node has a mean and spread independent of
// the resolution too, 1.000 and v / sqrt(3) = 0.029: the old drawVariation fails only the
// comparison with the field; what it lacks is the carrying, the test above.)
TEST(MaterialPoint, FactorStatisticsDoNotDependOnTheResolution) {
    cracks::CrackParameters p = flawOptions().cracks;
    p.stress.magnitude = 0.0;
    std::vector<double> quadrature;
    const int n = 400;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            quadrature.push_back(cracks::materialVariation(p, Vec3((i + 0.5) / n, (j + 0.5) / n, 0.0)));
    const FactorStatistics field = statistics(quadrature);
    const FactorStatistics coarse = statistics(nodeFactors(p, 1000)), fine = statistics(nodeFactors(p, 8000));
    std::printf("  factor mean / spread: field %.5f / %.5f, 1000 vertices %.5f / %.5f, 8000 vertices %.5f / %.5f\n",
                field.mean, field.spread, coarse.mean, coarse.spread, fine.mean, fine.spread);
    EXPECT_GT(field.spread, 0.25 * kVariation) << "the field has hardly any scatter";
    EXPECT_NEAR(coarse.mean, fine.mean, 2e-3);
    EXPECT_NEAR(coarse.spread / fine.spread, 1.0, 0.1);
    for (const FactorStatistics& s : {coarse, fine}) {
        EXPECT_NEAR(s.mean, field.mean, 2e-3);
        EXPECT_NEAR(s.spread / field.spread, 1.0, 0.1);
    }
}
