/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    Unknown keywords in a project dictionary (rheologyProperties and its
    sub-dictionaries, freeSurfaceDict, surfaceCracksDict) are refused: a
    misspelt parameter would otherwise be ignored and its default used
    without a word. The error names the file, the keyword, its line and the
    nearest valid keyword.

    Each model lists the keywords it reads in a static keywords() beside
    its read(); a model that reads a new keyword adds it there.

    Keywords starting with '_' are free: they hold values for $-macros.

    Header only: used by the rheology and the free-surface libraries.

\*---------------------------------------------------------------------------*/

#ifndef dictionaryKeywords_H
#define dictionaryKeywords_H

#include "dictionary.H"
#include "wordList.H"
#include "error.H"

#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

namespace Foam
{
namespace dictionaryKeywords
{

//- Levenshtein distance between a and b (insertions, deletions and
//  substitutions of one character)
inline label editDistance(const std::string& a, const std::string& b)
{
    std::vector<label> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        row[j] = label(j);
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        label diagonal = row[0];
        row[0] = label(i);
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const label above = row[j];
            const label substitute =
                diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
            diagonal = above;
        }
    }
    return row[b.size()];
}


//- The valid keyword nearest to keyword (case-insensitive edit distance)
inline word nearest(const word& keyword, const wordList& valid)
{
    auto lower = [](std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(), ::tolower);
        return s;
    };
    word best;
    label bestDistance = labelMax;
    for (const word& candidate : valid)
    {
        const label d = editDistance(lower(keyword), lower(candidate));
        if (d < bestDistance)
        {
            bestDistance = d;
            best = candidate;
        }
    }
    return best;
}


//- FatalIOError for the first keyword of dict that is not in valid (nor
//  'FoamFile' nor starting with '_'), naming the file, the line, the keyword
//  and the nearest valid one
inline void check(const dictionary& dict, const wordList& valid)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if
        (
            valid.found(key)
         || key == "FoamFile"
         || (!key.empty() && key[0] == '_')
        )
        {
            continue;
        }
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__,
            dict.name(), e.startLineNumber(), e.endLineNumber()
        )   << "Unknown keyword '" << key << "' in " << dict.name()
            << ": did you mean '" << nearest(key, valid) << "'?" << nl
            << "    valid keywords: " << flatOutput(valid)
            << exit(FatalIOError);
    }
}


//- The union of keyword lists (a dictionary read by several models)
inline wordList join(std::initializer_list<wordList> lists)
{
    DynamicList<word> all;
    for (const wordList& list : lists)
    {
        all.append(list);
    }
    return wordList(std::move(all));
}

} // End namespace dictionaryKeywords
} // End namespace Foam

#endif

// ************************************************************************* //
