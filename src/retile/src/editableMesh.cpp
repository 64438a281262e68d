// A triangle mesh with local edits (remove / add triangles) and point-triangle incidence.
#include "crevasse/retile/steps.hpp"

#include <algorithm>

namespace crevasse::retile {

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

}  // namespace crevasse::retile
