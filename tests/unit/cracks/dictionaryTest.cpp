// The OpenFOAM-style parameter dictionary.
#include "crevasse/cracks/dictionary.hpp"
#include "crevasse/cracks/parameters.hpp"

#include <gtest/gtest.h>

using namespace crevasse;
using namespace crevasse::cracks;

namespace {

std::string errorOf(const std::string& text) {
    try {
        readParameters(Dictionary::parse(text, "crackDict"));
    } catch (const DictionaryError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(CrackDictionary, ReadsAllParameters) {
    const std::string text = R"(
FoamFile { version 2.0; format ascii; class dictionary; object crackDict; }
/* the thesis presets,
   with a directional load */
stress
{
    type      directional;   // sigma = d d^T
    direction (2 0 0);
    magnitude 3;
}
toughness 0.05; iterations 20; splitsPerIteration 4; relaxationSteps 7;
relaxationRate 1e-3; propagation 0.5; snapAngle 10; boundarySnapAngle 20;
clampFactor 4; toughnessVariation 0; seed 42; openWidth 0.01;
)";
    const CrackParameters p = readParameters(Dictionary::parse(text, "crackDict"));
    EXPECT_EQ(p.stress.type, StressSource::Type::directional);
    EXPECT_EQ(p.stress.direction, Vec3(1, 0, 0));
    EXPECT_EQ(p.stress.magnitude, 3.0);
    EXPECT_EQ(p.toughness, 0.05);
    EXPECT_EQ(p.iterations, 20);
    EXPECT_EQ(p.splitsPerIteration, 4);
    EXPECT_EQ(p.relaxationSteps, 7);
    EXPECT_EQ(p.relaxationRate, 1e-3);
    EXPECT_EQ(p.propagation, 0.5);
    EXPECT_EQ(p.snapAngleDeg, 10.0);
    EXPECT_EQ(p.boundarySnapAngleDeg, 20.0);
    EXPECT_EQ(p.clampFactor, 4.0);
    EXPECT_EQ(p.toughnessVariation, 0.0);
    EXPECT_EQ(p.seed, 42u);
    EXPECT_EQ(p.openWidth, 0.01);

    const CrackParameters field =
        readParameters(Dictionary::parse("stress { type field; field sigma; scale 2; } toughness 0.02;", "d"));
    EXPECT_EQ(field.stress.type, StressSource::Type::field);
    EXPECT_EQ(field.stress.fieldName, "sigma");
    EXPECT_EQ(field.stress.scale, 2.0);
    const CrackParameters defaults = readParameters(Dictionary::parse("toughness 0.02;", "d"));
    EXPECT_EQ(defaults.toughness, 0.02);
    EXPECT_EQ(defaults.propagation, 0.95);
    EXPECT_EQ(defaults.splitsPerIteration, 6);
    EXPECT_EQ(defaults.relaxationRate, 0.005);
    EXPECT_EQ(defaults.relaxationSteps, 3);
    EXPECT_EQ(defaults.iterations, 150);
    EXPECT_EQ(defaults.clampFactor, 8.0);
}

TEST(CrackDictionary, ErrorsNameFileLineAndKeyword) {
    EXPECT_EQ(errorOf("toughness 0;"), "crackDict: line 1: keyword 'toughness': must be > 0");
    EXPECT_EQ(errorOf("\n\ntoughness -1;"), "crackDict: line 3: keyword 'toughness': must be > 0");
    EXPECT_EQ(errorOf("propagation 1.5;"), "crackDict: line 1: keyword 'propagation': must lie in [0, 1]");
    EXPECT_EQ(errorOf("propagation -0.1;"), "crackDict: line 1: keyword 'propagation': must lie in [0, 1]");
    EXPECT_EQ(errorOf("toughness abc;"), "crackDict: line 1: keyword 'toughness': expected one number");
    EXPECT_EQ(errorOf("iterations 1.5;"), "crackDict: line 1: keyword 'iterations': expected an integer, got '1.5'");
    EXPECT_EQ(errorOf("toughness 0.1\niterations 3;"),
              "crackDict: line 1: keyword 'toughness': expected one number");
    EXPECT_EQ(errorOf("toughness 0.1"), "crackDict: line 1: keyword 'toughness': missing ';'");
    EXPECT_EQ(errorOf("tougness 0.1;").rfind("crackDict: line 1: keyword 'tougness': unknown keyword", 0), 0u);
    EXPECT_EQ(errorOf("seed 1;\nseed 2;"), "crackDict: line 2: keyword 'seed' given twice (first on line 1)");
    EXPECT_EQ(errorOf("stress\n{\n  type twisted;\n}"),
              "crackDict: line 3: keyword 'type': unknown stress type 'twisted' (isotropic, directional, field)");
    EXPECT_EQ(errorOf("stress { type directional; direction (1 0); }"),
              "crackDict: line 1: keyword 'direction': expected 3 components (x y z)");
    EXPECT_EQ(errorOf("stress { type directional; direction (0 0 0); }"),
              "crackDict: line 1: keyword 'direction': must not be the zero vector");
    EXPECT_EQ(errorOf("stress { magnitude 2; }"), "crackDict: line 1: keyword 'type' is missing");
    EXPECT_EQ(errorOf("stress 1;"), "crackDict: line 1: keyword 'stress': expected a sub-dictionary { ... }");
    EXPECT_EQ(errorOf("stress { type isotropic;"), "crackDict: line 1: sub-dictionary opened here is not closed with '}'");
    EXPECT_EQ(errorOf("/* open"), "crackDict: line 1: unterminated /* comment");
    EXPECT_EQ(errorOf("clampFactor 0.5;"), "crackDict: line 1: keyword 'clampFactor': must be 0 (no clamp) or >= 1");
    EXPECT_EQ(errorOf("splitsPerIteration 0;"),
              "crackDict: line 1: keyword 'splitsPerIteration': 0 is out of range [1, 1000000]");
    EXPECT_NO_THROW(readParameters(Dictionary::parse("clampFactor 0; // no clamp\ntoughness 0.02;", "d")));
    // The threshold: tensileStrength or toughness, exactly one.
    EXPECT_EQ(errorOf("iterations 3;\nseed 1;"),
              "crackDict: line 1: keyword 'tensileStrength': missing: give the material's tensileStrength [Pa] (or "
              "the raw threshold toughness [N/m])");
    EXPECT_EQ(errorOf("toughness 0.1;\ntensileStrength 1e5;"),
              "crackDict: line 2: keyword 'tensileStrength': give either tensileStrength [Pa] or toughness [N/m], not both");
    EXPECT_EQ(errorOf("tensileStrength 0;"), "crackDict: line 1: keyword 'tensileStrength': must be > 0");
    EXPECT_EQ(errorOf("stressShadow -1;"), "crackDict: line 1: keyword 'stressShadow': must be > 0");
}

TEST(CrackDictionary, PhysicalUnits) {
    const CrackParameters p = readParameters(Dictionary::parse("tensileStrength 2e5; stressShadow 0.3;", "d"));
    EXPECT_EQ(p.tensileStrength, 2e5);
    EXPECT_EQ(p.stressShadow, 0.3);
    EXPECT_EQ(p.relaxationSteps, 0);  // the thesis relaxation works in element units: off unless asked for
    EXPECT_EQ(p.flawSpacing, 0.0);
    EXPECT_EQ(strengthFieldSpacing(p), 0.3);  // the shadow's length when no flawSpacing is given
    EXPECT_EQ(readParameters(Dictionary::parse("tensileStrength 2e5; flawSpacing 0.1; relaxationSteps 2;", "d"))
                  .relaxationSteps,
              2);
}

// flawSpacing, the correlation length of the strength's scatter (issue 18, item 5): with
// tensileStrength it sets the lattice (over stressShadow's); with a scatter and no length the
// dictionary is refused naming it; with the raw toughness it is refused (no meaning there).
TEST(CrackDictionary, FlawSpacing) {
    const CrackParameters p = readParameters(Dictionary::parse("tensileStrength 2e5; flawSpacing 0.04;", "d"));
    EXPECT_EQ(p.flawSpacing, 0.04);
    EXPECT_EQ(strengthFieldSpacing(p), 0.04);
    const CrackParameters both =
        readParameters(Dictionary::parse("tensileStrength 2e5; stressShadow 0.3; flawSpacing 0.04;", "d"));
    EXPECT_EQ(strengthFieldSpacing(both), 0.04);
    EXPECT_NO_THROW(readParameters(Dictionary::parse("tensileStrength 2e5; toughnessVariation 0;", "d")));
    EXPECT_EQ(errorOf("iterations 3;\ntensileStrength 2e5;"),
              "crackDict: line 1: keyword 'flawSpacing': missing: with tensileStrength and toughnessVariation > 0 "
              "give flawSpacing [m], the correlation length of the strength's scatter (or a stressShadow, whose "
              "length is then used)");
    EXPECT_EQ(errorOf("tensileStrength 2e5;\nflawSpacing 0;"), "crackDict: line 2: keyword 'flawSpacing': must be > 0");
    EXPECT_EQ(errorOf("toughness 0.02;\nflawSpacing 0.1;"),
              "crackDict: line 2: keyword 'flawSpacing': only with tensileStrength [Pa] (the raw toughness's scatter "
              "is a draw per node)");
    EXPECT_EQ(errorOf("tensileStrength 2e5; flawSpacing 0.1; flawSpacng 1;").rfind(
                  "crackDict: line 1: keyword 'flawSpacng': unknown keyword, did you mean 'flawSpacing'?", 0),
              0u);
    // The same rules for parameters set in code (CrackSurface validates them).
    CrackParameters code;
    code.tensileStrength = 2e5;
    EXPECT_THROW(validate(code), std::invalid_argument);
    code.flawSpacing = 0.1;
    EXPECT_NO_THROW(validate(code));
    code.tensileStrength = 0.0;
    EXPECT_THROW(validate(code), std::invalid_argument);
}

TEST(CrackDictionary, MissingFileIsAnError) {
    try {
        readParametersFile("/nonexistent/crackDict");
        FAIL();
    } catch (const DictionaryError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "/nonexistent/crackDict: dictionary file: cannot open for reading: No such file or directory");
    }
}

// Issue 16: counts are bounded before they become ints; misspelt keywords name the nearest.
TEST(CrackDictionary, CountsHaveUpperBounds) {
    EXPECT_EQ(errorOf("iterations 2000000000;"),
              "crackDict: line 1: keyword 'iterations': 2000000000 is out of range [0, 100000]");
    EXPECT_EQ(errorOf("iterations 4294967297;"),  // 2^32 + 1: would be 1 as an int
              "crackDict: line 1: keyword 'iterations': 4294967297 is out of range [0, 100000]");
    EXPECT_EQ(errorOf("relaxationSteps 10001;"),
              "crackDict: line 1: keyword 'relaxationSteps': 10001 is out of range [0, 10000]");
    EXPECT_EQ(errorOf("iterations -1;"), "crackDict: line 1: keyword 'iterations': -1 is out of range [0, 100000]");
    EXPECT_EQ(errorOf("iterations 100000;\nrelaxationSteps 10000;"),
              "crackDict: line 2: keyword 'relaxationSteps': iterations x relaxationSteps = 100000 x 10000 is more "
              "than 10000000 relaxation steps in all");
    EXPECT_NO_THROW(readParameters(Dictionary::parse("iterations 100000; relaxationSteps 100; toughness 1;", "d")));
    EXPECT_NO_THROW(readParameters(Dictionary::parse("iterations 1000; relaxationSteps 10000; toughness 1;", "d")));
    CrackParameters p;
    p.iterations = 100001;
    EXPECT_THROW(validate(p), std::invalid_argument);
}

TEST(CrackDictionary, UnknownKeywordsNameTheNearestOne) {
    EXPECT_EQ(errorOf("tougness 0.1;").rfind(
                  "crackDict: line 1: keyword 'tougness': unknown keyword, did you mean 'toughness'? (known: ", 0),
              0u);
    EXPECT_NE(errorOf("stress { tpye isotropic; }").find("'tpye': unknown keyword, did you mean 'type'?"), std::string::npos);
    EXPECT_NE(errorOf("Iterations 3;").find("did you mean 'iterations'?"), std::string::npos);
    // Nothing near: no guess.
    const std::string far = errorOf("viscosity 3;");
    EXPECT_NE(far.find("'viscosity': unknown keyword (known: "), std::string::npos) << far;
    EXPECT_EQ(nearestKeyword("relaxationStep", {"relaxationSteps", "relaxationRate"}), "relaxationSteps");
    EXPECT_EQ(nearestKeyword("xyz", {"seed", "toughness"}), "");
}
