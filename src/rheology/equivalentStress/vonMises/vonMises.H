/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::equivalentStresses::vonMises

Description
    von Mises equivalent stress (thesis eq 2.12): sqrt(3 J2) = sqrt(3/2) |dev(s)|

SourceFiles
    vonMises.C

\*---------------------------------------------------------------------------*/

#ifndef equivalentStresses_vonMises_H
#define equivalentStresses_vonMises_H

#include "equivalentStress.H"

namespace Foam
{
namespace equivalentStresses
{

class vonMises
:
    public equivalentStress
{
public:

    TypeName("vonMises");

    vonMises() = default;

    using equivalentStress::value;

    virtual scalar value(const symmTensor& s) const;
};

} // End namespace equivalentStresses
} // End namespace Foam

#endif
