/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::equivalentStresses::rankine

Description
    Rankine equivalent stress (thesis eq 2.9): the largest principal stress

SourceFiles
    rankine.C

\*---------------------------------------------------------------------------*/

#ifndef equivalentStresses_rankine_H
#define equivalentStresses_rankine_H

#include "equivalentStress.H"

namespace Foam
{
namespace equivalentStresses
{

class rankine
:
    public equivalentStress
{
public:

    TypeName("rankine");

    rankine() = default;

    using equivalentStress::value;

    virtual scalar value(const symmTensor& s) const;
};

} // End namespace equivalentStresses
} // End namespace Foam

#endif
