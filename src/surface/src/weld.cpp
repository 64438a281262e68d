#include "crevasse/surface/weld.hpp"

#include "crevasse/surface/pointGrid.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>
#include <cmath>
#include <stdexcept>

namespace crevasse {

namespace {

template <typename Cell>
void keepWhereValid(std::vector<Cell>& cells, FieldMap& data, const std::vector<char>& keep) {
    std::vector<Cell> keptCells;
    for (std::size_t i = 0; i < cells.size(); ++i)
        if (keep[i]) keptCells.push_back(cells[i]);
    for (auto& entry : data) {
        Field& field = entry.second;
        const std::size_t n = std::size_t(field.components());
        if (field.values.size() != cells.size() * n) throw std::invalid_argument("weldPoints: field '" + entry.first + "' has the wrong size");
        std::vector<double> kept;
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (keep[i]) kept.insert(kept.end(), field.values.begin() + long(i * n), field.values.begin() + long((i + 1) * n));
        field.values = std::move(kept);
    }
    cells = std::move(keptCells);
}

}  // namespace

namespace {

// The kept point each point joins (see weldPoints); keptFrom receives the input index of
// each kept point.
std::vector<int> clusterPoints(const TriangleMesh& mesh, double tolerance, std::vector<int>& keptFrom) {
    const std::size_t nPoints = mesh.points.size();
    std::vector<int> target(nPoints, -1);
    // Kept points by position in cells of 2 x tolerance: the ball of radius tolerance around
    // a point meets at most 2 cells per axis. Tolerance 0: the exact grid (equal positions).
    // The candidates' visiting order does not matter: the nearest wins, then the lowest number.
    PointGrid keptGrid(2 * tolerance);
    const double tolerance2 = tolerance * tolerance;

    for (std::size_t i = 0; i < nPoints; ++i) {
        const Vec3& p = mesh.points[i];
        if (!p.allFinite()) {
            target[i] = int(keptFrom.size());
            keptFrom.push_back(int(i));
            continue;
        }
        int best = -1;
        double bestDistance2 = 0;
        auto consider = [&](int k) {
            const double d2 = (mesh.points[std::size_t(keptFrom[std::size_t(k)])] - p).squaredNorm();
            if (d2 <= tolerance2 && (best < 0 || d2 < bestDistance2 || (d2 == bestDistance2 && k < best))) {
                best = k;
                bestDistance2 = d2;
            }
        };
        if (tolerance > 0) keptGrid.forEachInBox(p - Vec3::Constant(tolerance), p + Vec3::Constant(tolerance), consider);
        else keptGrid.forEachAt(p, consider);
        if (best < 0) {
            best = int(keptFrom.size());
            keptFrom.push_back(int(i));
            keptGrid.insert(p, best);
        }
        target[i] = best;
    }

    return target;
}

}  // namespace

TriangleMesh weldPoints(const TriangleMesh& mesh, double tolerance, std::vector<int>* oldToNew) {
    if (!(tolerance >= 0)) throw std::invalid_argument("weldPoints: tolerance must be >= 0");
    const std::size_t nPoints = mesh.points.size();
    std::vector<int> keptFrom;  // input index of each kept point
    const std::vector<int> target = clusterPoints(mesh, tolerance, keptFrom);

    TriangleMesh result;
    result.points.reserve(keptFrom.size());
    for (int i : keptFrom) result.points.push_back(mesh.points[std::size_t(i)]);

    // Point data: mean over each kept point's cluster.
    std::vector<int> clusterSize(keptFrom.size(), 0);
    for (int t : target) ++clusterSize[std::size_t(t)];
    for (const auto& [name, field] : mesh.pointData) {
        const std::size_t n = std::size_t(field.components());
        if (field.values.size() != nPoints * n) throw std::invalid_argument("weldPoints: point field '" + name + "' has the wrong size");
        Field merged = makeField(field.kind, keptFrom.size());
        for (std::size_t i = 0; i < nPoints; ++i)
            for (std::size_t k = 0; k < n; ++k) merged.values[std::size_t(target[i]) * n + k] += field.values[i * n + k];
        for (std::size_t j = 0; j < keptFrom.size(); ++j)
            for (std::size_t k = 0; k < n; ++k) merged.values[j * n + k] /= clusterSize[j];
        result.pointData.emplace(name, std::move(merged));
    }

    auto remap = [&](int p) {
        if (p < 0 || std::size_t(p) >= nPoints) throw std::invalid_argument("weldPoints: point index out of range");
        return target[std::size_t(p)];
    };
    result.triangles = mesh.triangles;
    result.triangleData = mesh.triangleData;
    std::vector<char> keep(result.triangles.size());
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
        Triangle& tri = result.triangles[t];
        for (int& p : tri) p = remap(p);
        keep[t] = tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0];
    }
    keepWhereValid(result.triangles, result.triangleData, keep);
    result.lines = mesh.lines;
    result.lineData = mesh.lineData;
    keep.assign(result.lines.size(), 0);
    for (std::size_t l = 0; l < result.lines.size(); ++l) {
        Segment& s = result.lines[l];
        for (int& p : s) p = remap(p);
        keep[l] = s[0] != s[1];
    }
    keepWhereValid(result.lines, result.lineData, keep);
    if (oldToNew) *oldToNew = target;
    return result;
}

namespace {

// Field values reordered: out[k] = in[order[k]].
FieldMap permuteFields(const FieldMap& fields, const std::vector<int>& order) {
    FieldMap out;
    for (const auto& [name, field] : fields) {
        const int nc = field.components();
        Field f = makeField(field.kind, order.size());
        for (std::size_t k = 0; k < order.size(); ++k)
            for (int c = 0; c < nc; ++c) f.values[k * nc + c] = field.values[std::size_t(order[k]) * nc + c];
        out[name] = std::move(f);
    }
    return out;
}

// Cells (triangles or lines) renumbered through newIndex, rotated to start at their lowest
// point, and the permutation that sorts them.
template <std::size_t N>
std::vector<int> sortedCells(std::vector<std::array<int, N>>& cells, const std::vector<int>& newIndex) {
    for (auto& cell : cells) {
        for (int& p : cell) p = newIndex[p];
        if (N == 3) std::rotate(cell.begin(), std::min_element(cell.begin(), cell.end()), cell.end());
    }
    std::vector<int> order(cells.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cells[a] < cells[b]; });
    std::vector<std::array<int, N>> sorted(cells.size());
    for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = cells[order[k]];
    cells = std::move(sorted);
    return order;
}

}  // namespace

TriangleMesh canonicalOrder(const TriangleMesh& mesh, double quantum) {
    if (!(quantum > 0.0)) throw std::invalid_argument("canonicalOrder: quantum must be positive");
    const std::size_t n = mesh.points.size();
    std::vector<std::array<double, 3>> rounded(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) rounded[i][k] = std::round(mesh.points[i][k] / quantum);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const Vec3 &pa = mesh.points[a], &pb = mesh.points[b];
        return std::tie(rounded[a][0], rounded[a][1], rounded[a][2], pa.x(), pa.y(), pa.z()) <
               std::tie(rounded[b][0], rounded[b][1], rounded[b][2], pb.x(), pb.y(), pb.z());
    });
    std::vector<int> newIndex(n);
    for (std::size_t k = 0; k < n; ++k) newIndex[order[k]] = int(k);

    TriangleMesh result;
    result.points.resize(n);
    for (std::size_t k = 0; k < n; ++k) result.points[k] = mesh.points[order[k]];
    result.pointData = permuteFields(mesh.pointData, order);
    result.triangles = mesh.triangles;
    result.triangleData = permuteFields(mesh.triangleData, sortedCells(result.triangles, newIndex));
    result.lines = mesh.lines;
    result.lineData = permuteFields(mesh.lineData, sortedCells(result.lines, newIndex));
    return result;
}

}  // namespace crevasse
