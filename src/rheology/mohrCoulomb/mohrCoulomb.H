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

    The cohesion is per cell (field "cohesion", written when it varies): a
    number, or a function of the temperature (a Function1 of T, e.g.
    solidification, see temperatureDependentParameter) when the temperature
    model is active.

SourceFiles
    mohrCoulomb.C

\*---------------------------------------------------------------------------*/

#ifndef mohrCoulomb_H
#define mohrCoulomb_H

#include "equivalentStress.H"
#include "temperatureDependentParameter.H"
#include "volFields.H"

namespace Foam
{

class mohrCoulomb
{
    // Private data

        //- c [Pa] per cell
        temperatureDependentParameter cohesion_;
        scalar frictionCoefficient_;
        autoPtr<equivalentStress> measure_;

public:

    //- Construct from the 'rigidity' dictionary; the parameters are
    //  required when 'required', checked when given otherwise;
    //  withTemperature: the cohesion may be a function of T
    mohrCoulomb
    (
        const fvMesh& mesh,
        const dictionary& dict,
        bool required,
        bool withTemperature = false
    );

    //- The keywords read from 'rigidity' (with those of rigidRegions; the
    //  check of unknown ones, dictionaryKeywords.H): a new keyword read in
    //  read() is added here
    static wordList keywords();

    void read
    (
        const dictionary& dict,
        bool required,
        bool withTemperature = false
    );

    //- The cohesion per cell [Pa]
    const volScalarField& cohesion() const { return cohesion_.field(); }

    //- For a modifier after updateParameters (e.g. a crack mask)
    volScalarField& cohesion() { return cohesion_.field(); }

    const temperatureDependentParameter& cohesionParameter() const
    {
        return cohesion_;
    }

    scalar frictionCoefficient() const { return frictionCoefficient_; }

    //- The equivalent-stress measure
    const equivalentStress& measure() const { return *measure_; }

    //- Evaluate the temperature-dependent parameters from T
    void updateParameters(const volScalarField& T) { cohesion_.update(T); }

    //- tau_y = c + mu max(p, 0) in cell celli
    scalar yieldStress(const label celli, scalar p) const
    {
        return cohesion_[celli] + frictionCoefficient_*max(p, scalar(0));
    }
};

} // End namespace Foam

#endif
