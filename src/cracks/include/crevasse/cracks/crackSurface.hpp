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
// Relaxation (3.14, 3.15): node forces F_n (sum of 3.8 over the node's triangles) are the
// virtual displacement d_n = dt F_n (nodes do not move); each triangle's stress changes by
// its Green-strain change, d eps_ab = 1/2 sum_i (grad_a b_i (D^T d_i)_b + (D^T d_i)_a grad_b b_i).
//
// Stability (3.16, 3.17): kappa_avg = clampFactor x mean of the largest singular values of
// the input triangles' beta; every beta (input and split children) is capped at kappa_avg.
// In the mean each kappa_i is first capped at clampFactor x the median, so that the few
// slivers of a raw marching-cubes mesh (kappa up to 1e5 x the median) cannot lift the cap;
// on meshes without such outliers it is the plain mean.
//
// Randomness: only the per-node toughness variation tau_i = tau (1 + v (2u - 1)), drawn
// with mt19937_64(seed) for the input nodes in order and then for each inserted node; it
// breaks the symmetry of regular meshes. Ties in the queue go to the lower node index.
//
// Code: set-up, iteration and crack sets in crackSurface.cpp, the stress solver in
// crackStress.cpp, mesh editing in crackTopology.cpp; crack ids, tips and crack-set
// matching are a CrackRegistry (crackRegistry.hpp).
#pragma once

#include "crevasse/cracks/crackRegistry.hpp"
#include "crevasse/cracks/element.hpp"
#include "crevasse/cracks/parameters.hpp"
#include "crevasse/surface/editableMesh.hpp"
#include "crevasse/surface/mesh.hpp"
#include "crevasse/surface/pointGrid.hpp"
#include "crevasse/surface/random.hpp"
#include "crevasse/surface/topology.hpp"

#include <cstdint>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace crevasse::cracks {

// The input cannot be cracked (broken mesh, missing stress field); message names the element.
struct CrackInputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct CrackStatistics {
    int iterations = 0;
    int splits = 0;
    int failedSplits = 0;       // queue entries that could not be split
    int lastFailingNodes = 0;   // candidates (eigenvalue bound above toughness) at the start of the last iteration
    int maxFailingNodes = 0;    // the largest such count over all iterations (exact count: countFailingNodes)
};

class CrackSurface {
public:
    // Validates the mesh (CrackInputError) and sets the element stresses from params.stress.
    CrackSurface(const TriangleMesh& input, const CrackParameters& params);

    // N_T iterations; each: up to eta splits, then R relaxation steps. Stops early after an
    // iteration that changed nothing (no split, no new vertex, the same stresses bit for bit).
    void run();
    void iterate();
    void relax(int steps);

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
    Mat2 stress(int t) const;                         // in the element frame
    Mat3 worldStress(int t) const;                    // E sigma E^T
    const ElementFrame& frame(int t) const { return frames_[t]; }
    const ElementOperator& elementOperator(int t) const { return ops_[t]; }
    Mat3 separationTensor(int v) const;               // zeta at node v, with a tip's boost
    double toughness(int v) const { return toughness_[v]; }
    // h_i [m]: the v+ a unit uniaxial stress gives the node as it was made, averaged over
    // the stress directions in its tangent plane (about the mesh spacing); with
    // tensileStrength only (0 otherwise).
    double spacing(int v) const { return spacing_[v]; }
    // The node's failure threshold for the failure direction `direction` (toughness, or in
    // physical units sigma_t x the node's response to a unit uniaxial stress along it).
    double threshold(int v, const Vec3& direction) const;
    double kappaMax() const { return kappaMax_; }
    bool isCrackEdge(int a, int b) const { return registry_.isCrackEdge(a, b); }
    // Crack edges by current vertex ids with their (merged, renumbered) crack id, sorted.
    std::vector<CrackEdge> crackEdges() const { return registry_.numberedEdges(); }
    int crackCount() const { return registry_.crackCount(); }
    std::vector<int> tipVertices() const { return registry_.tipVertices(); }
    const CrackStatistics& statistics() const { return stats_; }
    int countFailingNodes() const;
    const CrackParameters& parameters() const { return params_; }

    // The cut mesh with the input's fields carried along (point fields interpolated on new
    // vertices, triangle fields copied from the parent triangle); no crack output fields.
    TriangleMesh cutMesh() const;

private:
    struct Fan {
        std::vector<int> tris;  // triangles around the node, counter-clockwise
        std::vector<int> ring;  // ring[k], ring[k+1] are the other corners of tris[k]
        bool closed = false;
        bool valid = false;
    };
    struct Cut {
        bool exists = false;
        int vertex = -1;            // cut ends at this existing vertex, or
        int edgeA = -1, edgeB = -1; // ... at a point inserted on this edge
        double lambda = 0.0;
    };
    using Tip = CrackRegistry::Tip;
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

    // Set-up.
    void validateInput(const TriangleMesh& input) const;
    void setInitialStress(const TriangleMesh& input);
    void updateElement(int t);
    double drawVariation(const Vec3& x);  // 1 + v (2u - 1)
    // v+ of node v under a unit uniaxial stress along its kResponseDirections tangent
    // directions (its star as it is now); sets response_, responseAxis_, spacing_, toughness_.
    void setResponse(int v, double variation);
    void copyResponse(int from);
    // Stress shadow of the crack edge (a, b): the traction across it is relieved in the
    // elements beside it by exp(-x/L); corners of changed elements go to `touched`.
    void shadowAcross(int a, int b, std::vector<int>* touched, bool arrestedAtB);
    void shadowAllCrackEdges();
    // Shadows of crack edges that end at a tip wait until the tip has moved on (split or
    // been joined), or the run ends: a running crack's tip is not in its own shadow.
    void flushShadows(bool all, std::vector<int>* touched);
    void flushTip(int tip, std::vector<int>* touched);
    void addToShadowGrid(int t);

    // Failure.
    Mat3 rawSeparation(int v) const;
    void computeAllSeparation(std::vector<Mat3>& zeta) const;

    // Topology.
    Fan orderedFan(int v) const;
    Vec3 vertexNormal(const Fan& fan) const;
    bool splitNode(int v, const PrincipalValue& failure, std::vector<int>& touched);
    Cut findCut(int v, const Fan& fan, const Vec3& planeNormal, const Vec3& crackDir, double sideSign) const;
    // Whether every child of splitting (a, b) at lambda has a sound frame (hasSoundFrame).
    bool splitIsSound(int a, int b, double lambda) const;
    int insertOnEdge(int a, int b, double lambda, std::vector<int>& touched);
    std::vector<int> separateVertex(int v, std::vector<int>& touched);
    int findOrNewCrackId(int v);
    int openMarkedEdges(const std::set<int>& endpoints);  // separate; returns edges left interior

    CrackParameters params_;
    // The mesh being cut: the shared EditableMesh of src/surface (all triangles alive).
    EditableMesh mesh_;
    std::vector<int> origin_;
    std::vector<double> toughness_;
    std::vector<double> spacing_;  // h_i [m], carried to copies
    static constexpr int kResponseDirections = 12;  // every 15 degrees over 180
    std::vector<double> response_;      // kResponseDirections per node [m]
    std::vector<Vec3> responseAxis_;    // the tangent direction of angle 0
    std::vector<Vec3> responseNormal_;  // the node's normal when it was made
    std::vector<double> variation_;     // 1 + v (2u - 1)
    // Element centroids bucketed on a grid of the shadow's reach (stressShadow > 0); an
    // element may be listed in a cell it has left (queries check the real centroid).
    double shadowCell_ = 0.0;
    PointGrid shadowGrid_;
    std::vector<std::uint32_t> shadowStamp_;
    std::uint32_t shadowVisit_ = 0;
    std::vector<std::array<int, 3>> pendingShadows_;  // (tip, a, b)
    // Per element: the stress without shadow (frame), the distance to the nearest crack edge
    // for each of kShadowBins directions of the edge's normal (angle about shadowAxis_, a
    // world tangent direction of the element, kept by its children, which lie in its plane),
    // and the crack directions near it.
    static constexpr int kShadowBins = 8;  // 22.5 degrees each over 180
    std::vector<Vec3> unshadowed_;
    std::vector<std::array<double, kShadowBins>> shadowDistance_;
    std::vector<Vec3> shadowAxis_;
    int shadowBin(int t, const Vec3& normal) const;
    std::vector<Mat2> shadowDirections_;  // sum of weight n n^T (frame) of the crack edges near it
    void applyShadow(int t);
    std::vector<int> parent_;  // input triangle each triangle descends from
    std::vector<ElementFrame> frames_;
    std::vector<ElementOperator> ops_;
    std::vector<Vec3> sigma_;  // xx xy yy in the element frame
    CrackRegistry registry_;  // crack edges, tips and crack ids
    // Input point fields, carried to new vertices (interpolated) and copies.
    std::vector<std::string> pointFieldNames_;
    std::vector<FieldKind> pointFieldKinds_;
    std::vector<std::vector<double>> pointFieldValues_;
    TriangleMesh inputFields_;  // input triangle fields (copied by parent) and field kinds
    std::vector<std::uint32_t> version_;
    // Flat per-element copy of what relaxation reads (kept in step with ops_), and scratch
    // buffers reused between iterations (no allocation churn in the loop).
    struct RelaxElement {
        double g[3][2];   // grad b_i
        double ag[3][2];  // -A grad b_i
        double D[3][2];   // toWorld
    };
    std::vector<RelaxElement> relaxElements_;
    std::vector<double> forceScratch_, nextForceScratch_;
    mutable std::vector<Mat3> zetaScratch_;
    mutable std::vector<SeparationSums> sumsScratch_;  // per node
    double kappaMax_ = 0.0;
    std::mt19937_64 rng_;
    CrackStatistics stats_;
};

}  // namespace crevasse::cracks
