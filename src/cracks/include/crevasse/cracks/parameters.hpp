// Parameters of the crack generator (thesis table 3.1) and how they are read from an
// OpenFOAM-style dictionary:
//
//     stress                              // sigma: where the element stresses come from
//     {
//         type       isotropic;           // isotropic: sigma = c I (3.18)
//         magnitude  1;                   //   c
//         // type    directional;         // directional: sigma = c d_loc d_loc^T (3.19), d unit,
//         // direction (1 0 0);           //   d_loc = d projected into the element frame
//         // type    field;               // field: the input's per-triangle symmTensor,
//         // field   stress;              //   rotated into each frame (3.20-3.22), times
//         // scale   1;                   //   scale (point data is averaged if no triangle data)
//     }
//     toughness           0.02;   // tau   (> 0): a node fails when v+ of zeta exceeds it [N/m]
//     // tensileStrength  1e5;    // sigma_t [Pa] (> 0; instead of toughness): tau_i = sigma_t h_i,
//                                 //   h_i the node's spacing (its link's perimeter / 2 pi), so a
//                                 //   node fails where the stress passes sigma_t on any mesh
//     // stressShadow     0.05;   // L [m] (> 0): a crack relieves the traction across it in the
//                                 //   elements beside it by exp(-x/L), x their distance to it
//     // flawSpacing      0.05;   // [m] (> 0; only with tensileStrength): the correlation length
//                                 //   of the strength's scatter, the lattice spacing of the field
//                                 //   1 + v (2u(X) - 1) of the material point X (materialVariation);
//                                 //   default stressShadow; with v > 0 one of the two is required
//     iterations          150;    // N_T   (0 ... 100000; the run stops early once an
//                                 //        iteration changes nothing: no split, same stress;
//                                 //        with tensileStrength, at the first that splits nothing)
//     splitsPerIteration  6;      // eta   (1 ... 1000000)
//     relaxationSteps     3;      // R     (0 ... 10000; N_T x R at most 10000000)
//     relaxationRate      0.005;  // dt    (>= 0; explicit steps: diverge above ~0.15)
//     propagation         0.95;   // alpha in [0, 1]
//     snapAngle           15;     // degrees: use an existing edge closer than this
//     boundarySnapAngle   25;     // degrees: the same toward a boundary or crack edge
//     clampFactor         8;      // c of kappa_avg = c mean(kappa_i) (3.16); 0 = no clamp
//     toughnessVariation  0.05;   // tau_i = tau (1 + v (2u - 1)), u seeded uniform in [0, 1): a
//                                 //   draw per node with toughness, a field of the material
//                                 //   point with tensileStrength (flawSpacing)
//     seed                0;
//     openWidth           0;      // > 0: move the two sides of every crack apart by this
//
// Defaults are the thesis author's presets (tau 0.02, alpha 0.95, 6 splits, rate 0.005,
// 3 relaxation steps, 150 iterations). Node forces are stress times length, so tau is a
// force: it must be chosen for the mesh spacing (v+ of a uniformly stretched interior
// node is about stress x spacing). tensileStrength, stressShadow and flawSpacing give the same
// model in physical units, independent of the mesh spacing (src/cracks/README.md, "Physical
// units"); there the toughness scatter is a field of the material point, carried with it from
// frame to frame (docs/surfaceCracks.md, "Material points").
// With tensileStrength, iterations is a maximum: the run stops at the first iteration in
// which no node fails (when relaxation is off; read from a dictionary, tensileStrength
// turns relaxationSteps to 0 unless it is given).
#pragma once

#include "crevasse/cracks/dictionary.hpp"
#include "crevasse/surface/mesh.hpp"

#include <cstdint>
#include <string>

namespace crevasse::cracks {

// Upper bounds of the counts (a larger value is refused naming the keyword).
constexpr int kMaxIterations = 100000;
constexpr int kMaxSplitsPerIteration = 1000000;
constexpr int kMaxRelaxationSteps = 10000;
constexpr long long kMaxRelaxationStepsInAll = 10000000;  // iterations x relaxationSteps

struct StressSource {
    enum class Type { isotropic, directional, field } type = Type::isotropic;
    double magnitude = 1.0;
    Vec3 direction = Vec3::UnitX();  // unit vector (directional)
    std::string fieldName = "stress";
    double scale = 1.0;
};

struct CrackParameters {
    StressSource stress;
    double toughness = 0.02;
    double tensileStrength = 0.0;  // sigma_t [Pa]; > 0 replaces toughness by sigma_t x spacing
    double stressShadow = 0.0;     // L [m]; 0 = no stress shadow
    double flawSpacing = 0.0;      // [m]; the lattice of the strength's scatter; 0 = stressShadow's
    int iterations = 150;
    int splitsPerIteration = 6;
    int relaxationSteps = 3;
    double relaxationRate = 0.005;
    double propagation = 0.95;
    double snapAngleDeg = 15.0;
    double boundarySnapAngleDeg = 25.0;
    double clampFactor = 8.0;
    double toughnessVariation = 0.05;
    std::uint64_t seed = 0;
    double openWidth = 0.0;
};

// Throws std::invalid_argument naming the parameter when a value is out of range (or
// tensileStrength with a scatter but no length for it: flawSpacing).
void validate(const CrackParameters& p);

// The lattice spacing of the strength's scatter with tensileStrength: flawSpacing if given,
// else stressShadow (0: neither, allowed only without scatter).
inline double strengthFieldSpacing(const CrackParameters& p) {
    return p.flawSpacing > 0.0 ? p.flawSpacing : p.stressShadow;
}

// Reads a dictionary (missing keywords keep their defaults) and validates it; errors are
// DictionaryError naming file, line and keyword.
CrackParameters readParameters(const Dictionary& dict);
CrackParameters readParametersFile(const std::string& path);

}  // namespace crevasse::cracks
