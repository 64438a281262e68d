// libFuzzer target for one of the crack side's text formats, chosen at compile time by
// CREVASSE_FUZZ_TEXT: CrackDict (a crackSurface / surfaceCracksDict cracks dictionary,
// parsed and turned into CrackParameters), CrackSet (a saved crack set) or TrackerState
// (the crack tracker's state file). Any input must either parse or throw the format's own
// error type (DictionaryError / std::invalid_argument, CrackInputError, TrackerError);
// a crash, another exception, a sanitizer report, a huge allocation or a hang is a bug.
// A crack set that parses must also survive a write-read round trip unchanged.
#include "crevasse/cracks/dictionary.hpp"
#include "crevasse/cracks/output.hpp"
#include "crevasse/cracks/parameters.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#define CREVASSE_TEXT_CrackDict 1
#define CREVASSE_TEXT_CrackSet 2
#define CREVASSE_TEXT_TrackerState 3
#define CREVASSE_CONCAT2(a, b) a##b
#define CREVASSE_CONCAT(a, b) CREVASSE_CONCAT2(a, b)
#define CREVASSE_TEXT CREVASSE_CONCAT(CREVASSE_TEXT_, CREVASSE_FUZZ_TEXT)

#if CREVASSE_TEXT == CREVASSE_TEXT_TrackerState
#include "trackerState.hpp"
#endif

namespace {

[[maybe_unused]] bool sameSet(const crevasse::cracks::CrackSet& a, const crevasse::cracks::CrackSet& b) {
    if (a.points.size() != b.points.size() || a.edges.size() != b.edges.size() || a.tips.size() != b.tips.size())
        return false;
    for (std::size_t i = 0; i < a.points.size(); ++i)
        if (a.points[i] != b.points[i]) return false;
    for (std::size_t i = 0; i < a.edges.size(); ++i)
        if (a.edges[i].a != b.edges[i].a || a.edges[i].b != b.edges[i].b || a.edges[i].crackId != b.edges[i].crackId)
            return false;
    for (std::size_t i = 0; i < a.tips.size(); ++i)
        if (a.tips[i].point != b.tips[i].point || a.tips[i].crackId != b.tips[i].crackId || a.tips[i].boost != b.tips[i].boost)
            return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    using namespace crevasse::cracks;
#if CREVASSE_TEXT == CREVASSE_TEXT_CrackDict
    try {
        const CrackParameters p = readParameters(Dictionary::parse(text, "fuzz-input"));
        validate(p);  // what readParameters accepts must be valid
    } catch (const DictionaryError&) {
    } catch (const std::invalid_argument&) {
    }
#elif CREVASSE_TEXT == CREVASSE_TEXT_CrackSet
    try {
        const CrackSet set = parseCrackSet(text, "fuzz-input");
        if (!sameSet(set, parseCrackSet(formatCrackSet(set), "round trip"))) std::abort();
    } catch (const CrackInputError&) {
    }
#elif CREVASSE_TEXT == CREVASSE_TEXT_TrackerState
    try {
        (void)crevasse::tracking::parseTrackerState(text, "fuzz-input");
    } catch (const crevasse::tracking::TrackerError&) {
    }
#else
#error "define CREVASSE_FUZZ_TEXT as CrackDict, CrackSet or TrackerState"
#endif
    return 0;
}
