// Surface cracks after Iben & O'Brien (2006), as the thesis (3.3) uses them.
//
// A CrackSurface owns a copy of the input mesh that it cuts: every triangle carries a
// constant 2x2 stress in its own frame; per iteration the nodes whose separation tensor
// exceeds their toughness go into a priority queue and up to eta of them are split, worst
// first; then R relaxation steps move stress away from the new crack boundaries.
//
// Vertex split (3.3.2): the fracture plane through node i has the normal n+ (eigenvector
// of zeta, projected into the node's tangent plane). It is cut against the node's link
// (the edges opposite i); on each side the crossing closest to the crack direction is
// used. The crossing snaps to an existing edge from i when the angle to it is below
// snapAngle (boundarySnapAngle if that edge is a boundary or crack edge; snapping to a
// boundary edge means the crack already runs there); a crossing on a boundary link edge
// always snaps to its nearer end. Otherwise a vertex is inserted on the link edge and
// both triangles of that edge are split; children inherit the stress rotated into their
// frames (3.11). The new edges are marked as crack edges and every touched vertex is
// re-separated: one copy per group of its triangles connected across non-crack edges.
// So crack edges become pairs of coincident boundary edges, a crack that reaches another
// crack or the mesh boundary separates the material there, and the mesh stays manifold.
// An interior node needs two cuts (one per side), a boundary node (mesh boundary or
// crack side) at least one; a node with fewer, or with fewer than two triangles, does not
// split. Vertices that end a crack without being separated are the crack tips: they get
// zeta' = zeta + alpha v* m(n+), v* = v+ - tau_i (3.12, 3.13), kept until the tip splits.
//
// The stress solver (element stresses, node thresholds, stress shadow, separation tensor,
// relaxation; relaxation, stability clamp and randomness are described there) is a
// CrackStress (crackStress.hpp). Ties in the queue go to the lower node index.
//
// Code: CrackSurface is the driver (set-up, the iteration and its queue, crack sets,
// output) in crackSurface.cpp; it owns the mesh, the CrackStress, the CrackRegistry (crack
// ids, tips and crack-set matching, crackRegistry.hpp) and the per-point records, and
// hands them to a CrackSplit (crackSplit.hpp/.cpp: fans, cuts, edge insertion, vertex
// separation, the vertex split) for each edit.
#pragma once

#include "crevasse/cracks/crackRegistry.hpp"
#include "crevasse/cracks/crackStress.hpp"
#include "crevasse/cracks/element.hpp"
#include "crevasse/cracks/parameters.hpp"
#include "crevasse/surface/editableMesh.hpp"
#include "crevasse/surface/mesh.hpp"
#include "crevasse/surface/topology.hpp"

#include <cstdint>
#include <queue>
#include <set>
#include <string>
#include <vector>

namespace crevasse::cracks {

struct CrackStatistics {
    int iterations = 0;
    int splits = 0;
    int failedSplits = 0;       // queue entries that could not be split
    int lastFailingNodes = 0;   // candidates (eigenvalue bound above toughness) at the start of the last iteration
    int maxFailingNodes = 0;    // the largest such count over all iterations (exact count: countFailingNodes)
};

// The input's point fields, carried along the cut (crackSplit.cpp): interpolated on inserted
// vertices, copied to the copies of a separated vertex.
struct CarriedPointFields {
    std::vector<std::string> names;
    std::vector<FieldKind> kinds;
    std::vector<std::vector<double>> values;  // per field, components per point
    void appendInterpolated(int a, int b, double lambda);  // (1 - lambda) a + lambda b
    void appendCopy(int v);
    // The vector field `name` at point v, `fallback` without such a field.
    Vec3 vectorAt(const std::string& name, int v, const Vec3& fallback) const;
};

class CrackSplit;

class CrackSurface {
public:
    // Validates the mesh (CrackInputError) and sets the element stresses from params.stress.
    CrackSurface(const TriangleMesh& input, const CrackParameters& params);

    // N_T iterations; each: up to eta splits, then R relaxation steps. Stops early after an
    // iteration that changed nothing (no split, no new vertex, the same stresses bit for bit).
    void run();
    void iterate();
    void relax(int steps) { stress_.relax(mesh_, steps); }

    // Re-cut crack edges given as geometry (a saved set, or tracked from a previous frame):
    // crack points are matched to mesh vertices by position (all coincident copies), each
    // crack edge whose end points are joined by a mesh edge is marked, then the vertices
    // are separated. Tips are restored. Returns the number of crack edges that were not
    // found in the mesh or could not be opened (a crack of one edge with no split node).
    int applyCrackSet(const CrackSet& cracks, double tolerance = -1.0);
    CrackSet crackSet() const;
    // The same with crack edges given directly as pairs of this mesh's vertices (e.g. the
    // restored edges of a re-tiled frame); returns the number not found or not openable.
    using CrackEdge = cracks::CrackEdge;
    int applyCrackEdges(const std::vector<CrackEdge>& edges);

    // Inspection (tests, output).
    int pointCount() const { return int(mesh_.points.size()); }
    int triangleCount() const { return int(mesh_.triangles.size()); }
    const std::vector<Vec3>& points() const { return mesh_.points; }
    const std::vector<Triangle>& triangles() const { return mesh_.triangles; }
    const std::vector<int>& pointOrigin() const { return origin_; }  // first copy of each point
    Mat2 stress(int t) const { return stress_.stress(t); }  // in the element frame
    Mat3 worldStress(int t) const { return stress_.worldStress(t); }  // E sigma E^T
    const ElementFrame& frame(int t) const { return stress_.frame(t); }
    const ElementOperator& elementOperator(int t) const { return stress_.elementOperator(t); }
    // zeta at node v, with a tip's boost
    Mat3 separationTensor(int v) const { return stress_.separationTensor(mesh_, registry_, v); }
    double toughness(int v) const { return stress_.toughness(v); }
    // 1 + v (2u - 1) of node v: its share of the toughness variation (in physical units a
    // field of its reference position, kReferencePositionField).
    double toughnessFactor(int v) const { return stress_.toughnessFactor(v); }
    // h_i [m]: the v+ a unit uniaxial stress gives the node as it was made, averaged over
    // the stress directions in its tangent plane (about the mesh spacing); with
    // tensileStrength only (0 otherwise).
    double spacing(int v) const { return stress_.spacing(v); }
    // The node's failure threshold for the failure direction `direction` (toughness, or in
    // physical units sigma_t x the node's response to a unit uniaxial stress along it).
    double threshold(int v, const Vec3& direction) const { return stress_.threshold(v, direction); }
    double kappaMax() const { return stress_.kappaMax(); }
    bool isCrackEdge(int a, int b) const { return registry_.isCrackEdge(a, b); }
    // Crack edges by current vertex ids with their (merged, renumbered) crack id, sorted.
    std::vector<CrackEdge> crackEdges() const { return registry_.numberedEdges(); }
    int crackCount() const { return registry_.crackCount(); }
    std::vector<int> tipVertices() const { return registry_.tipVertices(); }
    const CrackStatistics& statistics() const { return stats_; }
    int countFailingNodes() const { return stress_.countFailingNodes(mesh_, registry_); }
    const CrackParameters& parameters() const { return params_; }

    // The cut mesh with the input's fields carried along (point fields interpolated on new
    // vertices, triangle fields copied from the parent triangle); no crack output fields.
    TriangleMesh cutMesh() const;

private:
    struct QueueEntry {
        double value;
        int vertex;
        std::uint32_t version;
        int rank = 0;  // 1: a crack tip in physical units, split before any other node
        bool operator<(const QueueEntry& o) const {  // max-heap on rank, value, then lower vertex
            if (rank != o.rank) return rank < o.rank;
            return value < o.value || (value == o.value && vertex > o.vertex);
        }
    };
    // The nodes whose eigenvalue bound of zeta passes their least threshold (iteration start).
    std::priority_queue<QueueEntry> candidateQueue(const std::vector<Mat3>& zeta);
    void flushArrestedTips();
    // The queue's order: v+ itself with the raw toughness (the thesis), the overstress
    // v+ / tau_i(n+) in physical units (the node whose stress across its crack plane is
    // farthest above the strength fails first, not the node with the widest spacing).
    // With the node's least threshold and the Gershgorin bound this is an upper bound.
    double priority(int v, double value, double tau) const {
        (void)v;
        return params_.tensileStrength > 0.0 ? value / tau : value;
    }
    int queueRank(int v) const { return params_.stressShadow > 0.0 && registry_.tips.count(v) ? 1 : 0; }

    void validateInput(const TriangleMesh& input) const;
    int openMarkedEdges(const std::set<int>& endpoints);  // separate; returns edges left interior
    // The mesh editing of a split on this surface's state (crackSplit.hpp).
    CrackSplit editor();

    CrackParameters params_;
    // The mesh being cut: the shared EditableMesh of src/surface (all triangles alive).
    EditableMesh mesh_;
    // Per point: its first copy, and its version in the iteration's queue.
    std::vector<int> origin_;
    std::vector<std::uint32_t> version_;
    std::vector<int> parent_;  // input triangle each triangle descends from
    CarriedPointFields pointFields_;
    TriangleMesh inputFields_;  // input triangle fields (copied by parent) and field kinds
    CrackStress stress_;        // element stresses, node thresholds, shadow, relaxation
    CrackRegistry registry_;    // crack edges, tips and crack ids
    mutable std::vector<Mat3> zetaScratch_;  // zeta per node, reused between iterations
    CrackStatistics stats_;
};

}  // namespace crevasse::cracks
