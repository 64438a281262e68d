// The stress solver of a CrackSurface (thesis 3.3): per element its frame, operator and
// constant 2x2 stress; per node its toughness variation, its response to a unit stress and
// so its failure threshold; the stress shadow of the crack edges; the separation tensor
// and relaxation. It owns the per-element and per-node arrays; the mesh (an EditableMesh
// that CrackSplit edits) and the crack registry are passed in, read only.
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
// Randomness: only the per-node toughness variation tau_i = tau (1 + v (2u - 1)); it breaks
// the symmetry of regular meshes. In physical units (tensileStrength) it is a lattice field
// of the material of spacing flawSpacing (default stressShadow), evaluated at the node's
// reference position X (materialVariation), so it goes with the material from frame to
// frame; with the raw toughness it is drawn with mt19937_64(seed) for the input nodes in
// order and then for each inserted node.
//
// Code: set-up, element splits, node responses, separation and relaxation in
// crackStress.cpp, the stress shadow in crackShadow.cpp.
#pragma once

#include "crevasse/cracks/crackRegistry.hpp"
#include "crevasse/cracks/element.hpp"
#include "crevasse/cracks/parameters.hpp"
#include "crevasse/surface/editableMesh.hpp"
#include "crevasse/surface/mesh.hpp"
#include "crevasse/surface/pointGrid.hpp"

#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace crevasse::cracks {

// The input cannot be cracked (broken mesh, missing stress field); message names the element.
struct CrackInputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The input's point field of the material points' reference positions X (where each was
// when the surface was first seen; the crack tracker carries it from frame to frame). In
// physical units the toughness variation is a field of X, so a node's strength goes with
// the material; without the field X is the node's position.
inline const char* const kReferencePositionField = "referencePosition";

// 1 + v (2u(X) - 1) in physical units (tensileStrength > 0): u uniform values of the seed on a
// lattice of spacing L = strengthFieldSpacing (flawSpacing, else stressShadow), trilinear at
// the reference position X; 1 where there is no L (only allowed with v = 0).
double materialVariation(const CrackParameters& params, const Vec3& referencePosition);

class CrackStress {
public:
    CrackStress() = default;
    // Frames, operators (clamped at kappa_avg), node responses and the initial stress from
    // params.stress for every element of `mesh`, a copy of `input` (CrackInputError if the
    // stress field is missing or not finite); draws the input nodes' toughness variation.
    CrackStress(const EditableMesh& mesh, const TriangleMesh& input, const CrackParameters& params);

    // Elements.
    Mat2 stress(int t) const;      // in the element frame
    Mat3 worldStress(int t) const; // E sigma E^T
    const ElementFrame& frame(int t) const { return frames_[t]; }
    const ElementOperator& elementOperator(int t) const { return ops_[t]; }
    const std::vector<Vec3>& elementStresses() const { return sigma_; }  // xx xy yy per element
    double kappaMax() const { return kappaMax_; }
    // Triangle t of `mesh` was split into t and t2 (appended): both get new frames and
    // operators and inherit t's stress (and shadow state) rotated into their frames (3.11).
    void splitElement(const EditableMesh& mesh, int t, int t2);

    // Nodes.
    // 1 + v (2u - 1) for a new node of reference position X (materialVariation in physical
    // units, else the next seeded draw).
    double drawVariation(const Vec3& referencePosition);
    // v+ of node v under a unit uniaxial stress along its kResponseDirections tangent
    // directions (its star in `mesh` as it is now); sets its response, spacing, toughness.
    void setResponse(const EditableMesh& mesh, int v, double variation);
    void copyResponse(int from);  // a copy of node `from` appended
    double toughness(int v) const { return toughness_[v]; }
    double toughnessFactor(int v) const { return variation_[v]; }  // 1 + v (2u - 1)
    double spacing(int v) const { return spacing_[v]; }
    double variation(int v) const { return variation_[v]; }
    // Physical units: whether node v responds to a stress (its star had two triangles with
    // area when its response was set); a node that does not cannot fail (threshold infinite).
    bool hasResponse(int v) const { return !(params_.tensileStrength > 0.0) || spacing_[v] > 0.0; }
    double threshold(int v, const Vec3& direction) const;

    // Failure: zeta at node v, without and with a tip's boost, and at every node.
    Mat3 rawSeparation(const EditableMesh& mesh, int v) const;
    Mat3 separationTensor(const EditableMesh& mesh, const CrackRegistry& registry, int v) const;
    void computeAllSeparation(const EditableMesh& mesh, const CrackRegistry& registry, std::vector<Mat3>& zeta) const;
    int countFailingNodes(const EditableMesh& mesh, const CrackRegistry& registry) const;

    // R relaxation steps (3.14, 3.15).
    void relax(const EditableMesh& mesh, int steps);

    // Stress shadow (stressShadow > 0). The crack edge (a, b) relieves the traction across
    // it in the elements beside it by exp(-x/L); corners of changed elements go to `touched`.
    void shadowAcross(const EditableMesh& mesh, int a, int b, std::vector<int>* touched, bool arrestedAtB);
    // Every crack edge once (coincident copies by `origin` shadow once), in key order.
    void shadowAllCrackEdges(const EditableMesh& mesh, const CrackRegistry& registry, const std::vector<int>& origin);
    // Shadows of crack edges that end at a tip wait until the tip has moved on (split or
    // been joined), or the run ends: a running crack's tip is not in its own shadow.
    void addPendingShadow(int tip, int a, int b) { pendingShadows_.push_back({tip, a, b}); }
    const std::vector<std::array<int, 3>>& pendingShadows() const { return pendingShadows_; }  // (tip, a, b)
    void flushShadows(const EditableMesh& mesh, const CrackRegistry& registry, bool all, std::vector<int>* touched);
    void flushTip(const EditableMesh& mesh, int tip, std::vector<int>* touched);

private:
    void updateElement(const EditableMesh& mesh, int t);
    void setInitialStress(const EditableMesh& mesh, const TriangleMesh& input);
    void setUpShadow();
    void addToShadowGrid(int t);
    int shadowBin(int t, const Vec3& normal) const;
    void applyShadow(int t);

    CrackParameters params_;
    std::mt19937_64 rng_;
    // Per node.
    std::vector<double> toughness_;
    std::vector<double> spacing_;  // h_i [m], carried to copies
    static constexpr int kResponseDirections = 12;  // every 15 degrees over 180
    std::vector<double> response_;      // kResponseDirections per node [m]
    std::vector<Vec3> responseAxis_;    // the tangent direction of angle 0
    std::vector<Vec3> responseNormal_;  // the node's normal when it was made
    std::vector<double> variation_;     // 1 + v (2u - 1)
    // Per element.
    std::vector<ElementFrame> frames_;
    std::vector<ElementOperator> ops_;
    std::vector<Vec3> sigma_;  // xx xy yy in the element frame
    double kappaMax_ = 0.0;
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
    std::vector<Mat2> shadowDirections_;  // sum of weight n n^T (frame) of the crack edges near it
    // Flat per-element copy of what relaxation reads (kept in step with ops_), and scratch
    // buffers reused between iterations (no allocation churn in the loop).
    struct RelaxElement {
        double g[3][2];   // grad b_i
        double ag[3][2];  // -A grad b_i
        double D[3][2];   // toWorld
    };
    std::vector<RelaxElement> relaxElements_;
    std::vector<double> forceScratch_, nextForceScratch_;
    mutable std::vector<SeparationSums> sumsScratch_;  // per node
};

}  // namespace crevasse::cracks
