#include "crevasse/cracks/dictionary.hpp"

#include "crevasse/surface/fileIO.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace crevasse::cracks {

namespace {

std::string at(const std::string& name, int line) { return name + ": line " + std::to_string(line) + ": "; }

bool parseNumber(const std::string& text, double& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(value);
}

// Splits the text into tokens, with `{`, `}` and `;` kept as single-character words.
class Lexer {
public:
    Lexer(const std::string& text, const std::string& name) : text_(text), name_(name) {}

    std::vector<DictToken> run() {
        std::vector<DictToken> out;
        while (true) {
            skipSpaceAndComments();
            if (pos_ >= text_.size()) break;
            const char c = text_[pos_];
            DictToken tok;
            tok.line = line_;
            if (c == '(' || c == ')') {
                tok.kind = c == '(' ? DictToken::Kind::open : DictToken::Kind::close;
                tok.text = std::string(1, c);
                ++pos_;
            } else if (c == '{' || c == '}' || c == ';') {
                tok.kind = DictToken::Kind::word;
                tok.text = std::string(1, c);
                ++pos_;
            } else if (c == '"') {
                tok.kind = DictToken::Kind::string;
                ++pos_;
                while (pos_ < text_.size() && text_[pos_] != '"') {
                    if (text_[pos_] == '\n') throw DictionaryError(at(name_, tok.line) + "unterminated string");
                    tok.text += text_[pos_++];
                }
                if (pos_ >= text_.size()) throw DictionaryError(at(name_, tok.line) + "unterminated string");
                ++pos_;
            } else {
                while (pos_ < text_.size()) {
                    const char d = text_[pos_];
                    if (std::isspace(static_cast<unsigned char>(d)) || d == '(' || d == ')' || d == '{' ||
                        d == '}' || d == ';' || d == '"')
                        break;
                    if (d == '/' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*'))
                        break;
                    tok.text += d;
                    ++pos_;
                }
                double value;
                tok.kind = parseNumber(tok.text, value) ? DictToken::Kind::number : DictToken::Kind::word;
            }
            out.push_back(tok);
        }
        return out;
    }

private:
    void skipSpaceAndComments() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') {
                ++line_;
                ++pos_;
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                ++pos_;
            } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
                const int start = line_;
                pos_ += 2;
                while (pos_ + 1 < text_.size() && !(text_[pos_] == '*' && text_[pos_ + 1] == '/')) {
                    if (text_[pos_] == '\n') ++line_;
                    ++pos_;
                }
                if (pos_ + 1 >= text_.size()) throw DictionaryError(at(name_, start) + "unterminated /* comment");
                pos_ += 2;
            } else {
                break;
            }
        }
    }

    const std::string& text_;
    const std::string& name_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

}  // namespace

class DictParser {
public:
    DictParser(std::vector<DictToken> tokens, const std::string& name) : tokens_(std::move(tokens)), name_(name) {}

    Dictionary parseTop() {
        Dictionary dict = parseBody(1, false);
        return dict;
    }

private:
    bool isWord(std::size_t i, const char* w) const {
        return i < tokens_.size() && tokens_[i].kind == DictToken::Kind::word && tokens_[i].text == w;
    }

    Dictionary parseBody(int startLine, bool braced) {
        Dictionary dict;
        dict.name_ = name_;
        dict.line_ = startLine;
        while (true) {
            if (pos_ >= tokens_.size()) {
                if (braced) throw DictionaryError(at(name_, startLine) + "sub-dictionary opened here is not closed with '}'");
                return dict;
            }
            if (isWord(pos_, "}")) {
                if (!braced) throw DictionaryError(at(name_, tokens_[pos_].line) + "unexpected '}'");
                ++pos_;
                return dict;
            }
            const DictToken& key = tokens_[pos_];
            if (key.kind != DictToken::Kind::word || key.text == "{" || key.text == ";")
                throw DictionaryError(at(name_, key.line) + "expected a keyword, got '" + key.text + "'");
            ++pos_;
            DictEntry entry;
            entry.keyword = key.text;
            entry.line = key.line;
            if (isWord(pos_, "{")) {
                ++pos_;
                entry.subDict = std::make_shared<Dictionary>(parseBody(key.line, true));
            } else {
                int depth = 0;
                while (true) {
                    if (pos_ >= tokens_.size())
                        throw DictionaryError(at(name_, key.line) + "keyword '" + key.text + "': missing ';'");
                    const DictToken& t = tokens_[pos_];
                    if (t.kind == DictToken::Kind::word && (t.text == "{" || t.text == "}"))
                        throw DictionaryError(at(name_, t.line) + "keyword '" + key.text + "': missing ';' before '" +
                                              t.text + "'");
                    if (t.kind == DictToken::Kind::word && t.text == ";") {
                        if (depth != 0)
                            throw DictionaryError(at(name_, t.line) + "keyword '" + key.text + "': unbalanced '('");
                        ++pos_;
                        break;
                    }
                    if (t.kind == DictToken::Kind::open) ++depth;
                    if (t.kind == DictToken::Kind::close && --depth < 0)
                        throw DictionaryError(at(name_, t.line) + "keyword '" + key.text + "': unbalanced ')'");
                    entry.tokens.push_back(t);
                    ++pos_;
                }
            }
            for (const DictEntry& e : dict.entries_)
                if (e.keyword == entry.keyword)
                    throw DictionaryError(at(name_, entry.line) + "keyword '" + entry.keyword +
                                          "' given twice (first on line " + std::to_string(e.line) + ")");
            dict.entries_.push_back(std::move(entry));
        }
    }

    std::vector<DictToken> tokens_;
    const std::string& name_;
    std::size_t pos_ = 0;
};

Dictionary Dictionary::parse(const std::string& text, const std::string& name) {
    Lexer lexer(text, name);
    DictParser parser(lexer.run(), name);
    return parser.parseTop();
}

Dictionary Dictionary::readFile(const std::string& path) {
    std::string text;
    try {
        text = readFileBytes(path);
    } catch (const FileIOError& e) {
        const std::string what = e.what();  // "<path>: <why>"
        throw DictionaryError(path + ": dictionary file: " + what.substr(std::min(what.size(), path.size() + 2)));
    }
    return parse(text, path);
}

bool Dictionary::found(const std::string& keyword) const { return entry(keyword) != nullptr; }

const DictEntry* Dictionary::entry(const std::string& keyword) const {
    for (const DictEntry& e : entries_)
        if (e.keyword == keyword) return &e;
    return nullptr;
}

std::vector<std::string> Dictionary::keywords() const {
    std::vector<std::string> out;
    for (const DictEntry& e : entries_) out.push_back(e.keyword);
    return out;
}

void Dictionary::fail(const std::string& keyword, const std::string& what) const {
    const DictEntry* e = entry(keyword);
    throw DictionaryError(at(name_, e ? e->line : line_) + "keyword '" + keyword + "': " + what);
}

const DictEntry& Dictionary::require(const std::string& keyword) const {
    const DictEntry* e = entry(keyword);
    if (!e) throw DictionaryError(at(name_, line_) + "keyword '" + keyword + "' is missing");
    return *e;
}

double Dictionary::getScalar(const std::string& keyword) const {
    const DictEntry& e = require(keyword);
    if (e.subDict || e.tokens.size() != 1 || e.tokens[0].kind != DictToken::Kind::number)
        fail(keyword, "expected one number");
    double value = 0;
    parseNumber(e.tokens[0].text, value);
    return value;
}

double Dictionary::getScalar(const std::string& keyword, double fallback) const {
    return found(keyword) ? getScalar(keyword) : fallback;
}

long long Dictionary::getInteger(const std::string& keyword, long long fallback) const {
    if (!found(keyword)) return fallback;
    const DictEntry& e = require(keyword);
    if (e.subDict || e.tokens.size() != 1) fail(keyword, "expected one integer");
    const std::string& t = e.tokens[0].text;
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE) fail(keyword, "expected an integer, got '" + t + "'");
    return value;
}

std::string Dictionary::getWord(const std::string& keyword) const {
    const DictEntry& e = require(keyword);
    if (e.subDict || e.tokens.size() != 1 ||
        (e.tokens[0].kind != DictToken::Kind::word && e.tokens[0].kind != DictToken::Kind::string))
        fail(keyword, "expected one word");
    return e.tokens[0].text;
}

std::string Dictionary::getWord(const std::string& keyword, const std::string& fallback) const {
    return found(keyword) ? getWord(keyword) : fallback;
}

std::vector<double> Dictionary::getScalarList(const std::string& keyword) const {
    const DictEntry& e = require(keyword);
    if (e.subDict || e.tokens.size() < 2 || e.tokens.front().kind != DictToken::Kind::open ||
        e.tokens.back().kind != DictToken::Kind::close)
        fail(keyword, "expected a list of numbers in ( )");
    std::vector<double> values;
    for (std::size_t i = 1; i + 1 < e.tokens.size(); ++i) {
        double v = 0;
        if (e.tokens[i].kind != DictToken::Kind::number || !parseNumber(e.tokens[i].text, v))
            fail(keyword, "list entry '" + e.tokens[i].text + "' is not a number");
        values.push_back(v);
    }
    return values;
}

const Dictionary& Dictionary::subDict(const std::string& keyword) const {
    const DictEntry& e = require(keyword);
    if (!e.subDict) fail(keyword, "expected a sub-dictionary { ... }");
    return *e.subDict;
}

namespace {

// Edit distance with swaps of neighbouring letters (optimal string alignment), case-insensitive.
std::size_t editDistance(const std::string& a, const std::string& b) {
    auto lower = [](char c) { return char(std::tolower(static_cast<unsigned char>(c))); };
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

}  // namespace

std::string nearestKeyword(const std::string& keyword, const std::vector<std::string>& allowed) {
    std::string best;
    std::size_t bestDistance = std::string::npos;
    for (const std::string& a : allowed) {
        if (a == "FoamFile") continue;
        const std::size_t d = editDistance(keyword, a);
        if (d < bestDistance) {
            bestDistance = d;
            best = a;
        }
    }
    // Only a plausible misspelling: at most a third of the longer word changed.
    const std::size_t longer = std::max(keyword.size(), best.size());
    return bestDistance != std::string::npos && 3 * bestDistance <= longer ? best : std::string();
}

void Dictionary::checkKeywords(const std::vector<std::string>& allowed) const {
    for (const DictEntry& e : entries_) {
        bool ok = false;
        for (const std::string& a : allowed) ok = ok || a == e.keyword;
        if (!ok) {
            std::string list;
            for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
            const std::string nearest = nearestKeyword(e.keyword, allowed);
            fail(e.keyword, "unknown keyword" + (nearest.empty() ? std::string() : ", did you mean '" + nearest + "'?") +
                                " (known: " + list + ")");
        }
    }
}

}  // namespace crevasse::cracks
