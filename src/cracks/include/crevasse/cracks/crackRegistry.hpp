// The crack registry of a CrackSurface: which crack every crack edge belongs to, the
// crack tips with their boost, and the crack set as geometry (thesis 3.3.2, 3.5).
//
// Crack ids are raw numbers joined in a union-find when cracks meet (the root of a crack
// is its smallest raw id); for output they are numbered 0, 1, ... in the order of each
// crack's first edge by vertex ids. Crack edges and tips are keyed by the current vertex
// ids of the mesh; the mesh editing (CrackSplit, src/crackSplit.hpp) keeps them up to date.
#pragma once

#include "crevasse/cracks/element.hpp"
#include "crevasse/surface/mesh.hpp"
#include "crevasse/surface/topology.hpp"
#include "crevasse/surface/unionFind.hpp"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <vector>

namespace crevasse::cracks {

// Cracks as geometry: one entry per crack point (the copies of a split node share it).
struct CrackSet {
    std::vector<Vec3> points;
    struct Edge { int a = -1, b = -1, crackId = 0; };
    std::vector<Edge> edges;
    struct Tip { int point = -1; int crackId = 0; Mat3 boost = Mat3::Zero(); };
    std::vector<Tip> tips;
};

// A crack edge by mesh vertex ids and its crack id.
struct CrackEdge { int a, b, crackId; };

class CrackRegistry {
public:
    struct Tip { Mat3 boost = Mat3::Zero(); int crackId = 0; };

    std::unordered_map<EdgeKey, int, EdgeKeyHash> edges;  // crack edge -> raw crack id
    std::unordered_map<int, Tip> tips;                    // crack tip vertex -> its tip

    // A crack growing in this frame: the next free label.
    int newCrack() { return addCrack(nextLabel_++); }
    int root(int id) const { return ids_.find(id); }
    // Two cracks that met: one crack, with the older (smaller) label of the two.
    void merge(int a, int b) {
        const int l = std::min(label(a), label(b));
        ids_.join(a, b);
        labels_[std::size_t(root(a))] = l;
    }
    // The crack's label: its id in the output, kept from frame to frame (a crack of an
    // applied crack set keeps the id it had there; see rawIdFor).
    int label(int id) const { return labels_[std::size_t(root(id))]; }
    bool isCrackEdge(int a, int b) const { return edges.count(EdgeKey(a, b)) > 0; }

    // Crack root -> output number: its label.
    std::map<int, int> numbers() const;
    // The crack edges with their output numbers, sorted by vertex ids.
    std::vector<CrackEdge> numberedEdges() const;
    int crackCount() const;
    std::vector<int> tipVertices() const;  // sorted
    // One crack point per origin (the first copy of a vertex), numbered in origin order.
    CrackSet crackSet(const std::vector<Vec3>& points, const std::vector<int>& origin) const;

    // The raw id standing for crack `given` of a crack set being applied (a new crack the
    // first time a given id is seen), labelled `given`: the crack keeps its id, and cracks
    // that grow later get labels above every given one. (A label is reused only if the
    // crack that had the largest one was lost with its surface before the set was made.)
    int rawIdFor(std::map<int, int>& givenToRaw, int given);

private:
    int addCrack(int label) {
        labels_.push_back(label);
        return ids_.add();
    }
    mutable UnionFind ids_;
    std::vector<int> labels_;  // raw id -> label (valid at roots)
    int nextLabel_ = 0;
};

// For every crack point, the mesh points within `tolerance` of it (all coincident
// copies), in increasing order.
std::vector<std::vector<int>> matchCrackPoints(const std::vector<Vec3>& meshPoints,
                                               const std::vector<Vec3>& crackPoints, double tolerance);

}  // namespace crevasse::cracks
