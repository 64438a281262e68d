/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::herschelBulkley

Description
    A Herschel-Bulkley viscoplastic fluid (mud, debris flows, lava at low
    crystal content): above the yield stress tau_y the shear stress grows as
    a power of the shear rate,
        tau = tau_y + K gammaDot^n       (|tau| > tau_y),
    written as an effective viscosity of the dense phase, regularised by a
    largest viscosity mu_0 where the material has not yielded:
        mu = min(mu_0, (tau_y + K gammaDot^n)/gammaDot),
        gammaDot = sqrt(2) |D|,  D = symm(grad U),
    and div(alpha mu grad U) in the momentum equation, implicit
    (docs/newModel.md); stress() is alpha 2 mu D. The transpose part
    div(alpha mu grad U^T) is left out: explicit it is unstable at the
    large viscosity of the unyielded material, and it vanishes in a simple
    shear (the film test); where mu varies along the flow it is an error
    of the model.
    It adds to the Newtonian viscosity of the mixture (transportProperties):
    give the dense phase a small nu there.

    Dictionary: 'herschelBulkley' in constant/rheologyProperties
    \verbatim
    herschelBulkley
    {
        active       true;  // optional (default true)
        yieldStress  10;    // tau_y [Pa]     (>= 0)
        consistency  10;    // K [Pa s^n]     (> 0)
        flowIndex    0.5;   // n [-]          (> 0; 1: Bingham)
        maxViscosity 1000;  // mu_0 [Pa s]    (> 0): the unyielded limit
    }
    \endverbatim
    The plug creeps at the shear rate tau/mu_0: a larger mu_0 is more
    rigid. The viscosity is lagged (evaluated from U before the momentum
    solve), and a large contrast of mu between plug and sheared cells
    destabilises the pressure-velocity coupling: in the film test at
    dt = 0.01 s and dx = 2.5 mm, mu_0 = 20 Pa s is stable and 100 Pa s
    blows up (tests/regression/herschelBulkleyFilm).

SourceFiles
    herschelBulkley.C

\*---------------------------------------------------------------------------*/

#ifndef herschelBulkley_H
#define herschelBulkley_H

#include "rheologyModel.H"

namespace Foam
{

class herschelBulkley
:
    public rheologyModel
{
    // Private data

        //- tau_y [Pa]
        scalar yieldStress_;

        //- K [Pa s^n]
        scalar consistency_;

        //- n [-]
        scalar flowIndex_;

        //- mu_0 [Pa s]
        scalar maxViscosity_;


public:

    //- Runtime type information: the sub-dictionary's keyword
    TypeName("herschelBulkley");


    herschelBulkley(const rheologyFields& fields, const dictionary& dict);

    virtual ~herschelBulkley() = default;


    // Member Functions

        virtual wordList keywords() const;

        virtual void read(const dictionary& dict);

        //- alpha mu [Pa s], alpha the dense phase's fraction
        tmp<volScalarField> viscosity(const volVectorField& U) const;

        virtual tmp<fvVectorMatrix> divStress(volVectorField& U) const;

        virtual tmp<volSymmTensorField> stress() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
