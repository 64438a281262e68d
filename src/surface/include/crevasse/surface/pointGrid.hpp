// A uniform grid of cubic cells holding items (point or element numbers) by position: the
// neighbour searches of re-tiling (repulsion, boundary walls), crack matching, the crack
// stress shadow and welding (weld.cpp).
//
// Only the cells that hold items are stored (a hash map from the cell's integer
// coordinates). Queries visit the cells of a box in x, then y, then z order and, in each
// cell, the items in the order they were inserted: deterministic.
//
// Cell indices beyond +-2^62 are clamped there (no integer overflow for any coordinate and
// cell size; the far cells merge, so a query still finds every item, only more of them).
// A cell size of 0 is the exact grid: every distinct position (-0 = +0) is a cell of its
// own, for finding exact duplicates (forEachAt; a box has no meaning there).
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace crevasse {

class PointGrid {
public:
    using Cell = std::array<long long, 3>;

    PointGrid() = default;
    explicit PointGrid(double cellSize) : cellSize_(cellSize) {}

    double cellSize() const { return cellSize_; }
    Cell cellOf(const Vec3& p) const {
        if (cellSize_ == 0.0) return {exactIndex(p.x()), exactIndex(p.y()), exactIndex(p.z())};
        return {index(p.x()), index(p.y()), index(p.z())};
    }
    void insert(const Vec3& p, int item) { cells_[cellOf(p)].push_back(item); }
    // An item with an extent (an edge, a triangle): listed in every cell its box [lo, hi] meets.
    void insertInBox(const Vec3& lo, const Vec3& hi, int item) {
        const Cell a = cellOf(lo), b = cellOf(hi);
        for (long long i = a[0]; i <= b[0]; ++i)
            for (long long j = a[1]; j <= b[1]; ++j)
                for (long long k = a[2]; k <= b[2]; ++k) cells_[{i, j, k}].push_back(item);
    }
    bool empty() const { return cells_.empty(); }
    void clear() { cells_.clear(); }

    // The items of one cell (empty if none).
    const std::vector<int>& itemsIn(const Cell& cell) const {
        static const std::vector<int> none;
        const auto it = cells_.find(cell);
        return it == cells_.end() ? none : it->second;
    }
    // f(item) for the items of every cell that meets the box [lo, hi].
    template <class F>
    void forEachInBox(const Vec3& lo, const Vec3& hi, F&& f) const {
        const Cell a = cellOf(lo), b = cellOf(hi);
        for (long long i = a[0]; i <= b[0]; ++i)
            for (long long j = a[1]; j <= b[1]; ++j)
                for (long long k = a[2]; k <= b[2]; ++k)
                    for (int item : itemsIn({i, j, k})) f(item);
    }
    // f(item) for the items of the cell of p (in the exact grid: the items at p).
    template <class F>
    void forEachAt(const Vec3& p, F&& f) const {
        for (int item : itemsIn(cellOf(p))) f(item);
    }
    // f(item) for the items of the cell of p and its 26 neighbours.
    template <class F>
    void forEachNear(const Vec3& p, F&& f) const {
        const Cell c = cellOf(p);
        for (long long i = -1; i <= 1; ++i)
            for (long long j = -1; j <= 1; ++j)
                for (long long k = -1; k <= 1; ++k)
                    for (int item : itemsIn({c[0] + i, c[1] + j, c[2] + k})) f(item);
    }

private:
    long long index(double x) const {
        const double limit = 4611686018427387904.0;  // 2^62
        const double i = std::floor(x / cellSize_);
        if (i != i) return 0;  // NaN (an infinite coordinate over an infinite cell)
        return (long long)(i < -limit ? -limit : i > limit ? limit : i);
    }
    static long long exactIndex(double x) {
        if (x == 0) x = 0;  // -0 and +0 are one position
        long long bits;
        std::memcpy(&bits, &x, sizeof bits);
        return bits;
    }
    struct CellHash {
        std::size_t operator()(const Cell& c) const {
            std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the three indices
            for (long long v : c) h = (h ^ std::uint64_t(v)) * 1099511628211ULL;
            return std::size_t(h ^ (h >> 31));
        }
    };
    double cellSize_ = 1.0;
    std::unordered_map<Cell, std::vector<int>, CellHash> cells_;
};

}  // namespace crevasse
