/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The strain-rate estimate of the stress (thesis 2.5.2.5, docs/sand.md
    section 2): the stress that would cancel this step's deformation,

        tau = rho dx^2/dt D,      D = symm(grad U),

    tension positive like every stress of the project (an extension rate
    is resisted by a tension; docs/sand.md says why not the thesis' sign),

    dx the cell size (cellSize.H: V^(1/3), sqrt(V/depth) in a 2D case).
    The one definition of the rigid test (rigidRegions, stress strainRate)
    and of the free surface's 'stress strainRate' (freeSurfaceExtraction).
    Boundary values: those of D with the factor of the face's cell.

SourceFiles
    strainRateStress.C

\*---------------------------------------------------------------------------*/

#ifndef strainRateStress_H
#define strainRateStress_H

#include "volFields.H"

namespace Foam
{

//- tau = rho dx^2/dt D of the velocity U, rho per cell [kg/m^3]
tmp<volSymmTensorField> strainRateStress
(
    const volVectorField& U,
    const scalarField& rho,
    const scalar deltaT
);

//- The same with a uniform density
tmp<volSymmTensorField> strainRateStress
(
    const volVectorField& U,
    const scalar rho,
    const scalar deltaT
);

} // End namespace Foam

#endif

// ************************************************************************* //
