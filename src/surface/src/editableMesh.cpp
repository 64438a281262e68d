// The mesh re-tiling and cracks edit (editableMesh.hpp).
#include "crevasse/surface/editableMesh.hpp"

#include <algorithm>

namespace crevasse {

EditableMesh::EditableMesh(const TriangleMesh& mesh) : points(mesh.points), pointTriangles(mesh.points.size()) {
    triangles.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) addTriangle(t);
}

int EditableMesh::addPoint(const Vec3& p) {
    points.push_back(p);
    pointTriangles.emplace_back();
    pointTriangles.back().reserve(8);
    return int(points.size()) - 1;
}

int EditableMesh::addTriangle(const Triangle& t) {
    const int id = int(triangles.size());
    triangles.push_back(t);
    alive.push_back(1);
    for (int p : t) pointTriangles[p].push_back(id);
    return id;
}

void EditableMesh::removeTriangle(int t) {
    alive[t] = 0;
    for (int p : triangles[t]) {
        auto& list = pointTriangles[p];
        list.erase(std::find(list.begin(), list.end(), t));
    }
}

bool EditableMesh::hasEdge(int a, int b) const {
    for (int t : pointTriangles[a])
        if (cornerOf(triangles[t], b) >= 0) return true;
    return false;
}

bool EditableMesh::hasTriangleOn(int a, int b, int c) const {
    for (int t : pointTriangles[a])
        if (cornerOf(triangles[t], b) >= 0 && cornerOf(triangles[t], c) >= 0) return true;
    return false;
}

std::vector<int> EditableMesh::trianglesOnEdge(int a, int b) const {
    std::vector<int> on;
    for (int t : pointTriangles[a])
        if (cornerOf(triangles[t], b) >= 0) on.push_back(t);
    return on;
}

int EditableMesh::edgeTriangleCount(int a, int b) const {
    int count = 0;
    for (int t : pointTriangles[a]) count += cornerOf(triangles[t], b) >= 0;
    return count;
}

std::vector<std::pair<int, int>> EditableMesh::splitEdge(int a, int b, int q) {
    std::vector<std::pair<int, int>> pairs;
    for (int t : trianglesOnEdge(a, b)) {
        const Triangle tri = triangles[t];
        int k = 0;
        while (!((tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a))) ++k;
        const int e0 = tri[k], e1 = tri[(k + 1) % 3], o = tri[(k + 2) % 3];
        const int t2 = int(triangles.size());
        triangles[t] = {e0, q, o};
        triangles.push_back({q, e1, o});
        alive.push_back(1);
        std::replace(pointTriangles[e1].begin(), pointTriangles[e1].end(), t, t2);
        pointTriangles[o].push_back(t2);
        pointTriangles[q].push_back(t);
        pointTriangles[q].push_back(t2);
        pairs.emplace_back(t, t2);
    }
    return pairs;
}

void EditableMesh::moveCorner(int t, int from, int to) {
    triangles[t][cornerOf(triangles[t], from)] = to;
    auto& list = pointTriangles[from];
    list.erase(std::find(list.begin(), list.end(), t));
    pointTriangles[to].push_back(t);
}

TriangleMesh EditableMesh::compact(std::vector<int>* newIndexOfPoint) const {
    std::vector<int> index(points.size(), -1);
    TriangleMesh out;
    for (std::size_t p = 0; p < points.size(); ++p) {
        if (pointTriangles[p].empty()) continue;
        index[p] = int(out.points.size());
        out.points.push_back(points[p]);
    }
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (!alive[t]) continue;
        const Triangle& tri = triangles[t];
        out.triangles.push_back({index[tri[0]], index[tri[1]], index[tri[2]]});
    }
    if (newIndexOfPoint) *newIndexOfPoint = index;
    return out;
}

}  // namespace crevasse
