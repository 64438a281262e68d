// The one mesh that re-tiling and cracks edit: a TriangleMesh's points and triangles with
// the point-triangle incidence kept up to date under local edits. Re-tiling removes
// triangles (marked dead) and adds them (insertion, vertex removal, edge flips); the crack
// solver splits edges and moves triangle corners to copies of a vertex (vertex
// separation). Both start from a TriangleMesh (the constructor) and end in one
// (compact(), or the crack solver's cutMesh()). The input's static adjacency (edge table,
// neighbours) is crevasse/surface/topology.hpp.
//
// Incidence order is part of the result (sums over a point's triangles run in this
// order): every edit below says where it puts the triangle numbers it adds.
#pragma once

#include "crevasse/surface/mesh.hpp"
#include "crevasse/surface/topology.hpp"

#include <utility>
#include <vector>

namespace crevasse {

struct EditableMesh {
    std::vector<Vec3> points;
    std::vector<Triangle> triangles;
    std::vector<char> alive;
    std::vector<std::vector<int>> pointTriangles;   // alive triangles at each point

    EditableMesh() = default;
    // The mesh's points and triangles; each point's triangles in increasing order.
    explicit EditableMesh(const TriangleMesh& mesh);
    int addPoint(const Vec3& p);
    // Appends t to the lists of its corners.
    int addTriangle(const Triangle& t);
    void removeTriangle(int t);
    bool hasEdge(int a, int b) const;
    bool hasTriangleOn(int a, int b, int c) const;   // any orientation
    // Alive triangles on the edge (a, b), in the order of a's list.
    std::vector<int> trianglesOnEdge(int a, int b) const;
    int edgeTriangleCount(int a, int b) const;
    // Splits every triangle on the edge (a, b) at the point q (added already): triangle t =
    // (e0, e1, o) with (e0, e1) the edge becomes (e0, q, o) and a new triangle t2 = (q, e1, o)
    // is appended; t2 takes t's place in e1's list and goes last in o's, q's list gets t, t2.
    // Returns the pairs (t, t2) in the order of a's list.
    std::vector<std::pair<int, int>> splitEdge(int a, int b, int q);
    // Corner `from` of triangle t becomes `to`: t leaves from's list (the others keep their
    // order) and goes last in to's.
    void moveCorner(int t, int from, int to);
    // Alive triangles over used points, renumbered in increasing index order.
    TriangleMesh compact(std::vector<int>* newIndexOfPoint = nullptr) const;
};

}  // namespace crevasse
