#include "crevasse/cracks/parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace crevasse::cracks {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
}

StressSource readStress(const Dictionary& d) {
    StressSource s;
    d.checkKeywords({"type", "magnitude", "direction", "field", "scale"});
    const std::string type = d.getWord("type");
    if (type == "isotropic") {
        s.type = StressSource::Type::isotropic;
        s.magnitude = d.getScalar("magnitude", 1.0);
    } else if (type == "directional") {
        s.type = StressSource::Type::directional;
        s.magnitude = d.getScalar("magnitude", 1.0);
        const std::vector<double> dir = d.getScalarList("direction");
        if (dir.size() != 3) d.fail("direction", "expected 3 components (x y z)");
        const Vec3 v(dir[0], dir[1], dir[2]);
        if (!(v.norm() > 0.0)) d.fail("direction", "must not be the zero vector");
        s.direction = v.normalized();
    } else if (type == "field") {
        s.type = StressSource::Type::field;
        s.fieldName = d.getWord("field", "stress");
        s.scale = d.getScalar("scale", 1.0);
    } else {
        d.fail("type", "unknown stress type '" + type + "' (isotropic, directional, field)");
    }
    return s;
}

// The threshold and its lengths: tensileStrength (or toughness), stressShadow, flawSpacing.
void readThreshold(const Dictionary& dict, CrackParameters& p) {
    p.toughness = dict.getScalar("toughness", p.toughness);
    if (dict.found("tensileStrength")) {
        if (dict.found("toughness"))
            dict.fail("tensileStrength", "give either tensileStrength [Pa] or toughness [N/m], not both");
        p.tensileStrength = dict.getScalar("tensileStrength");
        if (!(p.tensileStrength > 0.0)) dict.fail("tensileStrength", "must be > 0");
        // Physical units: the thesis relaxation (in element units) is off unless asked for.
        p.relaxationSteps = 0;
    }
    if (dict.found("stressShadow")) {
        p.stressShadow = dict.getScalar("stressShadow");
        if (!(p.stressShadow > 0.0)) dict.fail("stressShadow", "must be > 0");
    }
    if (dict.found("flawSpacing")) {
        // The raw toughness is a per-node force of the mesh, not a property of the material:
        // a correlation length of its scatter has no meaning there.
        if (!dict.found("tensileStrength"))
            dict.fail("flawSpacing", "only with tensileStrength [Pa] (the raw toughness's scatter is a draw per node)");
        p.flawSpacing = dict.getScalar("flawSpacing");
        if (!(p.flawSpacing > 0.0)) dict.fail("flawSpacing", "must be > 0");
    }
}

// With tensileStrength the scatter is a field of the material: it needs its length.
void requireStrengthFieldSpacing(const Dictionary& dict, const CrackParameters& p) {
    if (p.tensileStrength > 0.0 && p.toughnessVariation > 0.0 && !(strengthFieldSpacing(p) > 0.0))
        dict.fail("flawSpacing", "missing: with tensileStrength and toughnessVariation > 0 give flawSpacing [m], the "
                                 "correlation length of the strength's scatter (or a stressShadow, whose length is "
                                 "then used)");
}

}  // namespace

void validate(const CrackParameters& p) {
    require(std::isfinite(p.stress.magnitude), "stress magnitude must be finite");
    require(std::isfinite(p.stress.scale), "stress scale must be finite");
    require(p.toughness > 0.0 && std::isfinite(p.toughness), "toughness must be > 0");
    require(p.tensileStrength >= 0.0 && std::isfinite(p.tensileStrength), "tensileStrength must be > 0");
    require(p.stressShadow >= 0.0 && std::isfinite(p.stressShadow), "stressShadow must be > 0");
    require(p.flawSpacing >= 0.0 && std::isfinite(p.flawSpacing), "flawSpacing must be > 0");
    require(p.flawSpacing == 0.0 || p.tensileStrength > 0.0, "flawSpacing is only meaningful with tensileStrength");
    require(p.iterations >= 0 && p.iterations <= kMaxIterations, "iterations must lie in [0, " + std::to_string(kMaxIterations) + "]");
    require(p.splitsPerIteration >= 1 && p.splitsPerIteration <= kMaxSplitsPerIteration,
            "splitsPerIteration must lie in [1, " + std::to_string(kMaxSplitsPerIteration) + "]");
    require(p.relaxationSteps >= 0 && p.relaxationSteps <= kMaxRelaxationSteps,
            "relaxationSteps must lie in [0, " + std::to_string(kMaxRelaxationSteps) + "]");
    require(static_cast<long long>(p.iterations) * p.relaxationSteps <= kMaxRelaxationStepsInAll,
            "iterations x relaxationSteps must be at most " + std::to_string(kMaxRelaxationStepsInAll));
    require(p.relaxationRate >= 0.0 && std::isfinite(p.relaxationRate), "relaxationRate must be >= 0");
    require(p.propagation >= 0.0 && p.propagation <= 1.0, "propagation (alpha) must lie in [0, 1]");
    require(p.snapAngleDeg >= 0.0 && p.snapAngleDeg < 60.0, "snapAngle must lie in [0, 60) degrees");
    require(p.boundarySnapAngleDeg >= 0.0 && p.boundarySnapAngleDeg < 60.0,
            "boundarySnapAngle must lie in [0, 60) degrees");
    require(p.clampFactor == 0.0 || (p.clampFactor >= 1.0 && std::isfinite(p.clampFactor)),
            "clampFactor must be 0 (no clamp) or >= 1");
    require(p.toughnessVariation >= 0.0 && p.toughnessVariation < 1.0, "toughnessVariation must lie in [0, 1)");
    require(p.openWidth >= 0.0 && std::isfinite(p.openWidth), "openWidth must be >= 0");
    require(!(p.tensileStrength > 0.0 && p.toughnessVariation > 0.0) || strengthFieldSpacing(p) > 0.0,
            "tensileStrength with toughnessVariation > 0 needs flawSpacing (or stressShadow) > 0");
}

CrackParameters readParameters(const Dictionary& dict) {
    dict.checkKeywords({"FoamFile", "stress", "toughness", "iterations", "splitsPerIteration", "relaxationSteps",
                        "relaxationRate", "propagation", "snapAngle", "boundarySnapAngle", "clampFactor",
                        "toughnessVariation", "seed", "openWidth", "tensileStrength", "stressShadow", "flawSpacing"});
    CrackParameters p;
    if (dict.found("stress")) p.stress = readStress(dict.subDict("stress"));
    readThreshold(dict, p);
    // Counts are bounded before they become ints: a huge count is a typing error, not hours of work.
    auto boundedCount = [&](const char* keyword, int fallback, long long lowest, long long highest) {
        const long long n = dict.getInteger(keyword, fallback);
        if (n < lowest || n > highest)
            dict.fail(keyword, std::to_string(n) + " is out of range [" + std::to_string(lowest) + ", " +
                                   std::to_string(highest) + "]");
        return int(n);
    };
    p.iterations = boundedCount("iterations", p.iterations, 0, kMaxIterations);
    p.splitsPerIteration = boundedCount("splitsPerIteration", p.splitsPerIteration, 1, kMaxSplitsPerIteration);
    p.relaxationSteps = boundedCount("relaxationSteps", p.relaxationSteps, 0, kMaxRelaxationSteps);
    if (static_cast<long long>(p.iterations) * p.relaxationSteps > kMaxRelaxationStepsInAll)
        dict.fail(dict.found("relaxationSteps") ? "relaxationSteps" : "iterations",
                  "iterations x relaxationSteps = " + std::to_string(p.iterations) + " x " +
                      std::to_string(p.relaxationSteps) + " is more than " + std::to_string(kMaxRelaxationStepsInAll) +
                      " relaxation steps in all");
    p.relaxationRate = dict.getScalar("relaxationRate", p.relaxationRate);
    p.propagation = dict.getScalar("propagation", p.propagation);
    p.snapAngleDeg = dict.getScalar("snapAngle", p.snapAngleDeg);
    p.boundarySnapAngleDeg = dict.getScalar("boundarySnapAngle", p.boundarySnapAngleDeg);
    p.clampFactor = dict.getScalar("clampFactor", p.clampFactor);
    p.toughnessVariation = dict.getScalar("toughnessVariation", p.toughnessVariation);
    const long long seed = dict.getInteger("seed", 0);
    if (seed < 0) dict.fail("seed", "must be >= 0");
    p.seed = std::uint64_t(seed);
    p.openWidth = dict.getScalar("openWidth", p.openWidth);

    // Range checks, reported against the keyword that carries the value.
    struct Check { const char* keyword; bool ok; const char* what; };
    const Check checks[] = {
        {"toughness", p.toughness > 0.0, "must be > 0"},
        {"iterations", p.iterations >= 0, "must be >= 0"},
        {"splitsPerIteration", p.splitsPerIteration >= 1, "must be >= 1"},
        {"relaxationSteps", p.relaxationSteps >= 0, "must be >= 0"},
        {"relaxationRate", p.relaxationRate >= 0.0, "must be >= 0"},
        {"propagation", p.propagation >= 0.0 && p.propagation <= 1.0, "must lie in [0, 1]"},
        {"snapAngle", p.snapAngleDeg >= 0.0 && p.snapAngleDeg < 60.0, "must lie in [0, 60) degrees"},
        {"boundarySnapAngle", p.boundarySnapAngleDeg >= 0.0 && p.boundarySnapAngleDeg < 60.0,
         "must lie in [0, 60) degrees"},
        {"clampFactor", p.clampFactor == 0.0 || p.clampFactor >= 1.0, "must be 0 (no clamp) or >= 1"},
        {"toughnessVariation", p.toughnessVariation >= 0.0 && p.toughnessVariation < 1.0, "must lie in [0, 1)"},
        {"openWidth", p.openWidth >= 0.0, "must be >= 0"},
    };
    for (const Check& c : checks)
        if (!c.ok) dict.fail(c.keyword, c.what);
    // The threshold: a material's tensile strength [Pa], or the expert's raw toughness [N/m];
    // exactly one of the two (both: the error above).
    if (!dict.found("tensileStrength") && !dict.found("toughness"))
        dict.fail("tensileStrength",
                  "missing: give the material's tensileStrength [Pa] (or the raw threshold toughness [N/m])");
    requireStrengthFieldSpacing(dict, p);
    validate(p);
    return p;
}

CrackParameters readParametersFile(const std::string& path) { return readParameters(Dictionary::readFile(path)); }

}  // namespace crevasse::cracks
