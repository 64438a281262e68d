#include "crevasse/surface/topology.hpp"

namespace crevasse {

EdgeTable buildEdgeTable(const TriangleMesh& mesh) {
    EdgeTable table;
    const int nTri = int(mesh.triangles.size());
    table.triangleEdges.resize(nTri);
    table.index.reserve(std::size_t(nTri) * 2);
    for (int t = 0; t < nTri; ++t) {
        const Triangle& tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const EdgeKey key(tri[k], tri[(k + 1) % 3]);
            auto [it, inserted] = table.index.emplace(key, int(table.edges.size()));
            if (inserted) {
                table.edges.push_back(key);
                table.edgeTriangles.emplace_back();
            }
            table.edgeTriangles[it->second].push_back(t);
            table.triangleEdges[t][k] = it->second;
        }
    }
    return table;
}

std::vector<std::vector<int>> pointTriangles(const TriangleMesh& mesh) {
    std::vector<std::vector<int>> result(mesh.points.size());
    for (int t = 0; t < int(mesh.triangles.size()); ++t) {
        for (int p : mesh.triangles[t]) result[p].push_back(t);
    }
    return result;
}

}  // namespace crevasse
