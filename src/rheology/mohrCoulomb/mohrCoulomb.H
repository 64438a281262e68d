/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::mohrCoulomb

Description
    The Mohr-Coulomb yield criterion of the dense phase (thesis eq 2.10):
    a cell holds (is rigid) while the equivalent value of its shear stress
    stays below the yield stress

        tau_y = c + mu max(p, 0)

    c the cohesion [Pa], mu the friction coefficient [-], p the pressure.
    Read from the 'rigidity' sub-dictionary of constant/rheologyProperties
    (cohesion, frictionCoefficient, equivalentStress); the internal friction
    uses the same criterion, so that its stress equals the yield stress.

SourceFiles
    mohrCoulomb.C

\*---------------------------------------------------------------------------*/

#ifndef mohrCoulomb_H
#define mohrCoulomb_H

#include "equivalentStress.H"
#include "volFields.H"

namespace Foam
{

class mohrCoulomb
{
    // Private data

        scalar cohesion_;
        scalar frictionCoefficient_;
        autoPtr<equivalentStress> measure_;

public:

    //- Construct from the 'rigidity' dictionary; the parameters are
    //  required when 'required', checked when given otherwise
    mohrCoulomb(const dictionary& dict, bool required);

    void read(const dictionary& dict, bool required);

    scalar cohesion() const { return cohesion_; }
    scalar frictionCoefficient() const { return frictionCoefficient_; }

    //- The equivalent-stress measure
    const equivalentStress& measure() const { return *measure_; }

    //- tau_y = c + mu max(p, 0)
    scalar yieldStress(scalar p) const
    {
        return cohesion_ + frictionCoefficient_*max(p, scalar(0));
    }
};

} // End namespace Foam

#endif
