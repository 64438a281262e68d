#include "vonMises.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equivalentStresses
{
    defineTypeNameAndDebug(vonMises, 0);
    addToRunTimeSelectionTable(equivalentStress, vonMises, word);
}
}


Foam::scalar Foam::equivalentStresses::vonMises::value(const symmTensor& s) const
{
    const symmTensor d(dev(s));
    return sqrt(1.5*magSqr(d));
}
