#include "rankine.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equivalentStresses
{
    defineTypeNameAndDebug(rankine, 0);
    addToRunTimeSelectionTable(equivalentStress, rankine, word);
}
}


Foam::scalar Foam::equivalentStresses::rankine::value(const symmTensor& s) const
{
    return cmptMax(eigenValues(s));
}
