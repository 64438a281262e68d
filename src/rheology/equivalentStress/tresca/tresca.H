/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::equivalentStresses::tresca

Description
    Tresca equivalent stress (thesis eq 2.11): the largest difference of principal stresses

SourceFiles
    tresca.C

\*---------------------------------------------------------------------------*/

#ifndef equivalentStresses_tresca_H
#define equivalentStresses_tresca_H

#include "equivalentStress.H"

namespace Foam
{
namespace equivalentStresses
{

class tresca
:
    public equivalentStress
{
public:

    TypeName("tresca");

    tresca() = default;

    using equivalentStress::value;

    virtual scalar value(const symmTensor& s) const;
};

} // End namespace equivalentStresses
} // End namespace Foam

#endif
