// The mesh editing of a crack split (thesis 3.3.2, described in crackSurface.hpp): fans,
// the cut of a fracture plane against a node's link, edge insertion, vertex separation and
// the vertex split, on a CrackSurface's EditableMesh. A CrackSplit holds no state of its
// own: it edits the surface's mesh, per-point records (origin, carried fields), per-triangle
// parents and crack registry, and tells the CrackStress about new elements and nodes.
#pragma once

#include "crevasse/cracks/crackSurface.hpp"

#include <vector>

namespace crevasse::cracks {

class CrackSplit {
public:
    CrackSplit(EditableMesh& mesh, std::vector<int>& origin, std::vector<int>& parent, CarriedPointFields& fields,
               CrackRegistry& registry, CrackStress& stress, const CrackParameters& params)
        : mesh_(mesh), origin_(origin), parent_(parent), fields_(fields), registry_(registry), stress_(stress),
          params_(params) {}

    // Splits node v along the failure plane of `failure` (eigenvector of zeta); every vertex
    // it touches goes to `touched`. False if the node could not be split (the mesh may still
    // have been refined).
    bool splitNode(int v, const PrincipalValue& failure, std::vector<int>& touched);
    // One copy of v per group of its triangles connected across non-crack edges (the first
    // group keeps v); returns v and its new copies.
    std::vector<int> separateVertex(int v, std::vector<int>& touched);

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

    Fan orderedFan(int v) const;
    Vec3 vertexNormal(const Fan& fan) const;
    Cut findCut(int v, const Fan& fan, const Vec3& planeNormal, const Vec3& crackDir, double sideSign) const;
    // Whether every child of splitting (a, b) at lambda has a sound frame (hasSoundFrame).
    bool splitIsSound(int a, int b, double lambda) const;
    int insertOnEdge(int a, int b, double lambda, std::vector<int>& touched);
    int findOrNewCrackId(int v);

    EditableMesh& mesh_;
    std::vector<int>& origin_;
    std::vector<int>& parent_;
    CarriedPointFields& fields_;
    CrackRegistry& registry_;
    CrackStress& stress_;
    const CrackParameters& params_;
};

}  // namespace crevasse::cracks
