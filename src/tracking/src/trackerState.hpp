// The tracker's state file as data (internal to the tracking library; the fuzz target
// for the state file uses it too). Format: see CrackTracker::saveState.
#pragma once

#include "crevasse/cracks/crackSurface.hpp"
#include "crackOpening.hpp"
#include "crevasse/tracking/crackTracker.hpp"

#include <string>
#include <vector>

namespace crevasse::tracking {

// The re-tiled surface of the last frame as material: per vertex its position, velocity and
// reference position X (where its material point was when the surface was first seen). The
// next frame moves it with the flow and takes X from it (crackTracker.cpp).
struct MaterialSurface {
    std::vector<Vec3> points, velocity, reference;
    std::vector<Triangle> triangles;
};

struct TrackerState {
    double time = 0;
    double advectedTime = 0;
    std::vector<Vec3> velocity;  // one per crack point
    std::vector<Vec3> normal;    // one per crack point
    std::vector<CrackOpening> opening;  // one per crack point (all shut from a version 1 file)
    MaterialSurface surface;            // empty from a version 1 or 2 file
    cracks::CrackSet cracks;
};

// Throws TrackerError "<name>: line N: <what>" for anything but a complete, valid state.
TrackerState parseTrackerState(const std::string& text, const std::string& name);

}  // namespace crevasse::tracking
