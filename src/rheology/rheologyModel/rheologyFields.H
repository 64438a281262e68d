/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Struct
    Foam::rheologyFields

Description
    The solver's fields a rheology model works on, as references: built
    once by rigidPlasticRheology (the only place that finds them by name)
    and handed to every model, so that no model looks a field up by name.

\*---------------------------------------------------------------------------*/

#ifndef rheologyFields_H
#define rheologyFields_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

struct rheologyFields
{
    const fvMesh& mesh;

    //- The dense phase's name and volume fraction (alpha.<phase>)
    const word phaseName;
    const volScalarField& alpha;

    //- The mixture density [kg/m^3] and the pressure p [Pa]
    const volScalarField& rho;
    const volScalarField& p;

    //- Velocity and volume flux: a rigid projection changes them
    volVectorField& U;
    surfaceScalarField& phi;

    //- The volume flux of the dense phase over the step: the solver's MULES
    //  flux alphaPhi10 (createAlphaFluxes.H), updated by each step's alpha
    //  equation. It is alpha1's, the first phase of transportProperties,
    //  which the dense phase is in every case of the project
    const surfaceScalarField& alphaPhi;
};

} // End namespace Foam

#endif

// ************************************************************************* //
