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

enum class sign { nonNegative, positive };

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
