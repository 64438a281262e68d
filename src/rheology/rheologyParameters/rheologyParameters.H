/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    Reading the parameters of the rheology models: a value that must be
    non-negative or positive is checked, and a bad one is a FatalIOError
    naming the dictionary (file) and the keyword.

SourceFiles
    rheologyParameters.C

\*---------------------------------------------------------------------------*/

#ifndef rheologyParameters_H
#define rheologyParameters_H

#include "dictionary.H"

namespace Foam
{
namespace rheologyParameters
{

//- The condition on a value: >= 0, > 0, or within [0, 1]
enum class sign { nonNegative, positive, unitInterval };

//- A FatalIOError naming dict (file) and keyword unless value satisfies
//  the condition; 'where' is added to the message when not empty (e.g. the
//  temperature at which a function of temperature gave the value)
void check
(
    const dictionary& dict,
    const word& keyword,
    scalar value,
    sign condition,
    const string& where = string::null
);

//- The value of keyword, which must satisfy the sign condition.
//  Required: a missing keyword is a FatalIOError. Not required: a missing
//  keyword gives deflt, a given one is still checked.
scalar read
(
    const dictionary& dict,
    const word& keyword,
    sign condition,
    bool required = true,
    scalar deflt = 0
);

} // End namespace rheologyParameters
} // End namespace Foam

#endif
