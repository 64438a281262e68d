#include "crevasse/cracks/crackRegistry.hpp"

#include "crevasse/surface/pointGrid.hpp"

#include <algorithm>
#include <set>

namespace crevasse::cracks {

std::map<int, int> CrackRegistry::numbers() const {
    std::map<int, int> out;
    for (const auto& [key, id] : edges) out.emplace(root(id), label(id));
    return out;
}

std::vector<CrackEdge> CrackRegistry::numberedEdges() const {
    const std::map<int, int> number = numbers();
    std::vector<CrackEdge> out;
    for (const auto& [key, id] : edges) out.push_back({key.a, key.b, number.at(root(id))});
    std::sort(out.begin(), out.end(), [](const CrackEdge& x, const CrackEdge& y) {
        return x.a < y.a || (x.a == y.a && x.b < y.b);
    });
    return out;
}

int CrackRegistry::crackCount() const {
    std::set<int> roots;
    for (const auto& [key, id] : edges) roots.insert(root(id));
    return int(roots.size());
}

std::vector<int> CrackRegistry::tipVertices() const {
    std::vector<int> out;
    for (const auto& [v, tip] : tips) out.push_back(v);
    std::sort(out.begin(), out.end());
    return out;
}

CrackSet CrackRegistry::crackSet(const std::vector<Vec3>& points, const std::vector<int>& origin) const {
    const std::map<int, int> number = numbers();
    std::map<std::pair<int, int>, int> originEdges;  // (origin a < origin b) -> crack number
    std::map<int, int> pointIndex;                   // origin -> crack point
    for (const auto& [key, id] : edges) {
        const int a = origin[key.a], b = origin[key.b];
        originEdges.emplace(std::make_pair(std::min(a, b), std::max(a, b)), number.at(root(id)));
        pointIndex.emplace(a, -1);
        pointIndex.emplace(b, -1);
    }
    for (const auto& [v, tip] : tips) pointIndex.emplace(origin[v], -1);
    CrackSet set;
    for (auto& [o, index] : pointIndex) {
        index = int(set.points.size());
        set.points.push_back(points[o]);
    }
    for (const auto& [ab, n] : originEdges) set.edges.push_back({pointIndex[ab.first], pointIndex[ab.second], n});
    for (int v : tipVertices()) {
        const Tip& tip = tips.at(v);
        set.tips.push_back({pointIndex[origin[v]], label(tip.crackId), tip.boost});
    }
    return set;
}

int CrackRegistry::rawIdFor(std::map<int, int>& givenToRaw, int given) {
    auto it = givenToRaw.find(given);
    if (it != givenToRaw.end()) return it->second;
    nextLabel_ = std::max(nextLabel_, given + 1);
    return givenToRaw[given] = addCrack(given);
}

std::vector<std::vector<int>> matchCrackPoints(const std::vector<Vec3>& meshPoints,
                                               const std::vector<Vec3>& crackPoints, double tolerance) {
    PointGrid grid(4.0 * tolerance);  // cells larger than the tolerance: the 27 around a point cover it
    for (int v = 0; v < int(meshPoints.size()); ++v) grid.insert(meshPoints[v], v);
    std::vector<std::vector<int>> matches(crackPoints.size());
    for (std::size_t i = 0; i < crackPoints.size(); ++i) {
        grid.forEachNear(crackPoints[i], [&](int v) {
            if ((meshPoints[v] - crackPoints[i]).norm() <= tolerance) matches[i].push_back(v);
        });
        std::sort(matches[i].begin(), matches[i].end());
    }
    return matches;
}

}  // namespace crevasse::cracks
