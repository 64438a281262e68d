// Adjacency of a triangle mesh: edges, edge-triangle and vertex-triangle incidence.
// Every algorithm that walks the mesh (checks, re-tiling, cracks) uses these.
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace crevasse {

// Undirected edge key with a < b.
struct EdgeKey {
    int a = -1, b = -1;
    EdgeKey() = default;
    EdgeKey(int u, int v) : a(u < v ? u : v), b(u < v ? v : u) {}
    bool operator==(const EdgeKey& o) const { return a == o.a && b == o.b; }
    bool operator<(const EdgeKey& o) const { return a < o.a || (a == o.a && b < o.b); }
};

struct EdgeKeyHash {
    std::size_t operator()(const EdgeKey& e) const {
        return std::hash<std::uint64_t>()((std::uint64_t(std::uint32_t(e.a)) << 32) | std::uint32_t(e.b));
    }
};

// Unique undirected edges, numbered in order of first appearance
// (triangle by triangle, edges (0,1), (1,2), (2,0)): deterministic.
struct EdgeTable {
    std::vector<EdgeKey> edges;
    std::vector<std::vector<int>> edgeTriangles;       // triangles on each edge
    std::vector<std::array<int, 3>> triangleEdges;     // edge k of triangle t joins corners k and k+1
    std::unordered_map<EdgeKey, int, EdgeKeyHash> index;

    int find(int u, int v) const {
        auto it = index.find(EdgeKey(u, v));
        return it == index.end() ? -1 : it->second;
    }
    bool isBoundary(int e) const { return edgeTriangles[e].size() == 1; }
};

EdgeTable buildEdgeTable(const TriangleMesh& mesh);

// Triangles around each point, in increasing triangle order.
std::vector<std::vector<int>> pointTriangles(const TriangleMesh& mesh);

// Position (0, 1, 2) of point p in triangle t, or -1.
inline int cornerOf(const Triangle& tri, int p) {
    return tri[0] == p ? 0 : tri[1] == p ? 1 : tri[2] == p ? 2 : -1;
}

}  // namespace crevasse
