#include "crevasse/surface/mesh.hpp"
#include "crevasse/surface/topology.hpp"

#include <gtest/gtest.h>

using namespace crevasse;

namespace {
// Unit cube made of 12 outward-oriented triangles.
TriangleMesh unitCube() {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) m.points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}
}  // namespace

TEST(Mesh, CubeAreaAndVolume) {
    const TriangleMesh cube = unitCube();
    EXPECT_NEAR(surfaceArea(cube), 6.0, 1e-14);
    EXPECT_NEAR(enclosedVolume(cube), 1.0, 1e-14);
    EXPECT_NEAR(boundingBoxDiagonal(cube), std::sqrt(3.0), 1e-14);
}

TEST(Topology, CubeIsClosedWithEulerCharacteristicTwo) {
    const TriangleMesh cube = unitCube();
    const EdgeTable edges = buildEdgeTable(cube);
    EXPECT_EQ(edges.edges.size(), 18u);
    for (std::size_t e = 0; e < edges.edges.size(); ++e) EXPECT_EQ(edges.edgeTriangles[e].size(), 2u);
    const long chi = long(cube.points.size()) - long(edges.edges.size()) + long(cube.triangles.size());
    EXPECT_EQ(chi, 2);
    const auto around = pointTriangles(cube);
    int incidences = 0;
    for (const auto& ts : around) incidences += int(ts.size());
    EXPECT_EQ(incidences, 36);
}
