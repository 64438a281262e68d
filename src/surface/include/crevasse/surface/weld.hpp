// Joining coincident points, e.g. the pieces of a surface extracted on several processors.
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <vector>

namespace crevasse {

// Merges points within `tolerance` (Euclidean distance; 0 = bit-identical coordinates,
// with -0 equal to +0). Points are visited in index order; each joins the nearest earlier
// kept point within tolerance (ties: the lower index), or is kept itself. A kept point keeps
// its position; its point data become the mean over the points merged into it. Kept points
// are renumbered in order of their first appearance. Triangles and line cells are renumbered;
// those that end up with a repeated point are dropped together with their data. Points with
// a non-finite coordinate are never merged. If oldToNew is given it receives, for every input
// point, its index in the result. Throws std::invalid_argument for a negative tolerance.
TriangleMesh weldPoints(const TriangleMesh& mesh, double tolerance, std::vector<int>* oldToNew = nullptr);

// The same mesh in an order that depends only on its geometry, not on how it was put
// together (e.g. from how many processor pieces): points sorted by their coordinates
// rounded to multiples of `quantum` (x, then y, then z; ties by the exact coordinates),
// each triangle rotated to start at its lowest point (orientation kept) and the
// triangles sorted, line cells likewise. Fields follow their points and cells.
// Throws std::invalid_argument for a quantum that is not positive.
TriangleMesh canonicalOrder(const TriangleMesh& mesh, double quantum);

}  // namespace crevasse
