// A small reader for OpenFOAM dictionary syntax, enough for the crack parameters:
//
//     // comment            /* block comment */
//     keyword  value;       numbers, words and "strings"
//     keyword  (1 0 0);     a list of values
//     keyword  { type directional; direction (1 0 0); }   a sub-dictionary
//
// An optional FoamFile { ... } header is accepted and ignored. Errors throw
// DictionaryError with "<file>: line N: ..." and, where it applies, the keyword.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace crevasse::cracks {

struct DictionaryError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct DictToken {
    enum class Kind { word, number, string, open, close } kind = Kind::word;  // open/close: ( )
    std::string text;
    int line = 0;
};

class Dictionary;

struct DictEntry {
    std::string keyword;
    int line = 0;
    std::vector<DictToken> tokens;          // value tokens (for a plain entry)
    std::shared_ptr<Dictionary> subDict;    // set for a sub-dictionary entry
};

class Dictionary {
public:
    // Parse text; `name` (the file name) is used in error messages.
    static Dictionary parse(const std::string& text, const std::string& name);
    static Dictionary readFile(const std::string& path);

    const std::string& name() const { return name_; }
    bool found(const std::string& keyword) const;
    const DictEntry* entry(const std::string& keyword) const;  // nullptr if missing
    std::vector<std::string> keywords() const;                  // in file order

    // Typed look-ups; with a default, a missing keyword gives the default.
    double getScalar(const std::string& keyword) const;
    double getScalar(const std::string& keyword, double fallback) const;
    long long getInteger(const std::string& keyword, long long fallback) const;
    std::string getWord(const std::string& keyword) const;
    std::string getWord(const std::string& keyword, const std::string& fallback) const;
    std::vector<double> getScalarList(const std::string& keyword) const;
    const Dictionary& subDict(const std::string& keyword) const;

    // Error naming this dictionary's file, the line of `keyword` and the keyword.
    [[noreturn]] void fail(const std::string& keyword, const std::string& what) const;
    // Rejects keywords not in `allowed` (catches misspelt parameters), naming the nearest
    // allowed keyword when the unknown one looks like a misspelling of it.
    void checkKeywords(const std::vector<std::string>& allowed) const;

private:
    std::string name_;
    int line_ = 0;  // line where this (sub-)dictionary starts
    std::vector<DictEntry> entries_;
    const DictEntry& require(const std::string& keyword) const;
    friend class DictParser;
};

// The keyword of `allowed` nearest to `keyword` (edit distance, case-insensitive) if at
// most a third of its letters differ; empty otherwise.
std::string nearestKeyword(const std::string& keyword, const std::vector<std::string>& allowed);

}  // namespace crevasse::cracks
