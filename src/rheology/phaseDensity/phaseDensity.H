/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The density of a phase of constant/transportProperties, one function
    for the rheology (rigidPlasticRheology: which phase is the dense one,
    the thermal model's rho c_p) and the free surface (freeSurfaceSettings:
    the strain-rate stress estimate):
        phase { ...; rho 1000; }      (or rho [1 -3 0 0 0 0 0] 1000;)
    Header only (freeSurface does not link the rheology library).

\*---------------------------------------------------------------------------*/

#ifndef phaseDensity_H
#define phaseDensity_H

#include "dictionary.H"
#include "dimensionedScalar.H"

namespace Foam
{
namespace phaseDensity
{

//- Whether transportProperties gives 'rho' for the phase
inline bool given(const dictionary& transport, const word& phase)
{
    const dictionary* phaseDict = transport.findDict(phase);
    return phaseDict && phaseDict->found("rho");
}

//- The density [kg/m^3] of the phase; deflt when it is not given
inline scalar read
(
    const dictionary& transport,
    const word& phase,
    const scalar deflt
)
{
    if (!given(transport, phase))
    {
        return deflt;
    }
    return
        dimensionedScalar("rho", dimDensity, transport.subDict(phase))
       .value();
}

} // End namespace phaseDensity
} // End namespace Foam

#endif

// ************************************************************************* //
