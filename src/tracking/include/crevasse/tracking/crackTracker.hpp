// Surface cracks through an animation (thesis 3.5): one CrackTracker carries the cracks
// of one surface from frame to frame. For each new frame (advance):
//
//   1. advect: every crack point of the previous frame moves with the surface velocity
//      between the two times (from where moveCrackPoints put them, if it did; Heun: x* = x + dt u_prev(x), projected onto the new surface,
//      then x' = x + dt/2 (u_prev(x) + u_new(x*))); the point is then projected onto the new
//      surface. A point farther from it than lostDistance (x the expected edge length) plus
//      the step's error estimate |x' - (x + dt u_prev(x))| has lost the surface under it:
//      the point and its crack edges are dropped;
//   2. re-tile the new surface (Turk) with the crack points fixed and the crack edges as
//      fixed edges: an edge the triangulation lost is restored by flipping the quad of the
//      two triangles between its ends (RetileOptions::fixedEdges); one that no flip restores
//      follows the shortest path of up to four mesh edges that stays near it;
//   3. reopen the crack edges (CrackSurface::applyCrackSet: the crack tips keep their
//      boost), then grow cracks with this frame's stress (the surface's triangle field
//      named in the crack parameters);
//   4. open: every crack point carries a width, w' = max(0, w + dt (r + r')/2) with the
//      opening rate r = (u(p+) - u(p-)) . c, c the crack's normal in the surface and p+-
//      the lips' material points, one expected edge length apart across the crack; a new
//      crack starts shut. A crack shut under compression for longer than healTime heals
//      (is not reopened in the next frame). The cut surface's lips are moved apart by the
//      width (crackOutputMesh pointWidth).
//
// The material points go with the surface: the previous frame's re-tiled surface moves by
// the Heun step of 1 (over the frame interval), and each vertex of the new re-tiled surface
// takes its reference position X (where its material point was when the surface was first
// seen) from it, X = X(p) + (x - p) at the closest point p, X = x where there is none
// within lostDistance; in physical units the toughness variation is a field of X, on the
// lattice of flawSpacing (docs/surfaceCracks.md, "Material points").
//
// The surface handed in is the free surface of the frame with the point field "U" (the
// velocity; without it the cracks stay where they are) and the stress field. The tracker
// only sees surfaces: OpenFOAM is on the other side (src/functionObjects/surfaceCracks).
//
// This header is C++11 so that the OpenFOAM side (compiled as C++11) can include it;
// the implementation is C++17.
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace crevasse {
namespace cracks {
class CrackSurface;
}
namespace tracking {

struct TrackerOptions;  // crevasse/tracking/trackerOptions.hpp (C++17)

// Bad settings or state files; the message names the file, line and keyword.
struct TrackerError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What one frame did, for the log.
struct FrameStatistics {
    double time = 0;
    int trackedPoints = 0;        // crack points carried from the previous frame
    int lostPoints = 0;           // ... dropped: no surface under them
    double previousLength = 0;    // crack length of the previous frame
    double keptLength = 0;        // ... of it reopened in this frame
    // The previous frame's cracks, moved with their velocity over the time between the
    // frames, against this frame's (matchCrackLength, within two expected edge lengths);
    // NaN in the first frame and where a frame has no cracks.
    double recall = 0, precision = 0;
    int restoredEdges = 0;        // crack edges restored by a flip after re-tiling
    int reroutedEdges = 0;        // crack edges run along a short path of mesh edges instead
    int missingEdges = 0;         // crack edges none of that could keep
    int splits = 0;               // new crack growth: vertex splits this frame
    // The cracks' opening (integrated from the velocity across them; new cracks start
    // shut): length-weighted mean and largest width [m], crack edges healed this frame.
    double meanWidth = 0, maxWidth = 0;
    int healedEdges = 0;
    // The network after growth (crevasse/cracks/crackStatistics.hpp): junctions by kind,
    // closed crack polygons and their mean number of sides.
    int tJunctions = 0, yJunctions = 0, otherJunctions = 0, polygons = 0;
    double meanSides = 0;
    double crackLength = 0;       // total crack length after growth
    int cracks = 0;               // connected crack networks after growth
    int vertices = 0;             // of the re-tiled surface
    int triangles = 0;            // of the cut surface
    double expectedEdgeLength = 0;
    std::vector<std::pair<std::string, double> > seconds;  // per phase
};

struct Frame {
    // The cut surface: triangles, point fields U, crackDistance, crackTip, referencePosition
    // (the material point's X), toughnessFactor, triangle fields of the input (stress) and
    // crackStress.
    TriangleMesh surface;
    // The cracks as line cells (one per crack edge) on their own points: point field U,
    // line fields crackId, crackLength and crackWidth (the cut surface has the point
    // field crackWidth too).
    TriangleMesh cracks;
    FrameStatistics statistics;
};

class CrackTracker {
public:
    explicit CrackTracker(const TrackerOptions& options);
    // The same with the options read from a dictionary file (readTrackerOptions: the
    // sub-dictionaries retile, cracks, tracking; see docs/surfaceCracks.md).
    explicit CrackTracker(const std::string& dictionaryFile);
    ~CrackTracker();
    CrackTracker(const CrackTracker&) = delete;
    CrackTracker& operator=(const CrackTracker&) = delete;

    // The next frame: the free surface at `time` (later than the last frame's).
    // An empty surface drops every crack. Throws TrackerError (or the re-tiling / crack
    // errors) for surfaces it cannot work on.
    Frame advance(const TriangleMesh& surface, double time);

    // The crack points of the last frame where they are now, and moving them: a solver
    // moves them with its velocity field every time step (positions and velocities at
    // `time`); the next advance() then advects only from `time` on.
    std::vector<Vec3> crackPoints() const;
    // The crack edges of the last frame: pairs of indices into crackPoints().
    std::vector<std::array<int, 2> > crackEdges() const;
    // The unit normal of the surface (out of the dense phase) at each crack point in
    // its frame (the triangle of the re-tiled surface under it); zero before any frame.
    std::vector<Vec3> crackNormals() const;
    void moveCrackPoints(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities, double time);

    // Whether a frame (or a loaded state) exists, and its time.
    bool hasState() const;
    double stateTime() const;
    // Crack points, edges, tips, the velocity and the opening at the crack points of the last frame,
    // and its re-tiled surface with the velocity and reference position at its vertices,
    // as text (written through a temporary file and renamed). loadState reads it back:
    // advancing from a loaded state gives the same frames as advancing without the break.
    void saveState(const std::string& path) const;
    void loadState(const std::string& path);
    void clearState();

    // A one-line summary of the settings, for the log.
    std::string describeSettings() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    void dropAllCracks(double time);
    // The state for the next frame: the crack set of `cut`, the velocity at its points.
    void keepState(const cracks::CrackSurface& cut, const TriangleMesh& retiled, double time);
};

// How the cracks of two frames lie on each other. `previous` and `next` are line cells;
// the points of `previous` are moved by dt times its point field U when present (the
// flow over the real time between the frames). Sampled at 8 points per edge:
//   recall     the fraction of the moved previous crack length within `distance` of a
//              crack of `next` (the cracks carried through the frame: the persistence);
//   precision  the fraction of the crack length of `next` within `distance` of a moved
//              previous crack (new growth lowers it; so does a crack that jumped).
// Each is NaN where the length it divides by is zero: undefined, not 1.
struct CrackLengthMatch {
    double recall = 0, precision = 0;
    double previousLength = 0, nextLength = 0;
};
CrackLengthMatch matchCrackLength(const TriangleMesh& previous, const TriangleMesh& next, double dt, double distance);

}  // namespace tracking
}  // namespace crevasse
