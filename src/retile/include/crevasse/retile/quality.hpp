// Mesh quality figures shared by the tests, the surfaceQuality command and the
// benchmark: topology counts, triangle angles, and the symmetric Hausdorff distance.
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace crevasse {

struct TopologySummary {
    int vertices = 0;          // points used by triangles
    int edges = 0;
    int triangles = 0;
    int eulerCharacteristic = 0;   // V - E + F over used points
    int components = 0;            // edge-connected
    int boundaryLoops = 0;
    int nonManifoldEdges = 0;      // on more than two triangles
    int unusedPoints = 0;
};
TopologySummary topologySummary(const TriangleMesh& mesh);

struct AngleStatistics {
    double smallestAngle = 0;     // degrees, over all triangles
    double largestAngle = 0;
    double meanMinimumAngle = 0;  // mean over triangles of their smallest angle
    double fractionMinimumAtLeast20 = 0;  // share of triangles whose smallest angle >= 20 deg
    int degenerateTriangles = 0;  // area <= 1e-12 * (longest edge)^2, or a non-finite corner
    std::array<int, 6> minimumAngleHistogram{};   // smallest angle in [0,10), [10,20) ... [50,60]
};
// Angles of triangle t in degrees.
std::array<double, 3> triangleAngles(const TriangleMesh& mesh, int t);
AngleStatistics angleStatistics(const TriangleMesh& mesh);

// Interior edges whose two triangles' normals differ by more than `degrees`
// (folds: on a smooth surface tiled finely these are errors).
int sharpEdges(const TriangleMesh& mesh, double degrees = 60.0);
// Largest angle between the normals of two triangles sharing an edge, degrees.
double largestDihedralTurn(const TriangleMesh& mesh);

struct DistanceStatistics {
    double aToB = 0;        // max over samples of a of the distance to b
    double bToA = 0;
    double hausdorff = 0;   // max of both
    double meanAToB = 0, meanBToA = 0;
    double diagonal = 0;    // bounding-box diagonal of b (the reference)
};
// Samples each surface at its vertices, its edge midpoints and `randomSamples`
// area-weighted random points (seeded), distance to the other by an AABB tree.
DistanceStatistics hausdorffDistance(const TriangleMesh& a, const TriangleMesh& b, int randomSamples = 20000,
                                     std::uint64_t seed = 1);
// Largest distance of a's vertices from surface b.
double maxVertexDistance(const TriangleMesh& a, const TriangleMesh& b);

// The figures above as (name, value) rows, and as a plain-text table (reference may be null).
std::vector<std::pair<std::string, std::string>> qualityRows(const TriangleMesh& mesh, const TriangleMesh* reference,
                                                             int randomSamples = 20000);
std::string qualityTable(const TriangleMesh& mesh, const TriangleMesh* reference, int randomSamples = 20000);

}  // namespace crevasse
