#include "tresca.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equivalentStresses
{
    defineTypeNameAndDebug(tresca, 0);
    addToRunTimeSelectionTable(equivalentStress, tresca, word);
}
}


Foam::scalar Foam::equivalentStresses::tresca::value(const symmTensor& s) const
{
    const vector e(eigenValues(s));
    return cmptMax(e) - cmptMin(e);
}
