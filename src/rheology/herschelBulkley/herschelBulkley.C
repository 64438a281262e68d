/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "herschelBulkley.H"
#include "rheologyParameters.H"
#include "addToRunTimeSelectionTable.H"
#include "fvm.H"
#include "fvc.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(herschelBulkley, 0);
    addToRunTimeSelectionTable(rheologyModel, herschelBulkley, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::herschelBulkley::herschelBulkley
(
    const rheologyFields& fields,
    const dictionary& dict
)
:
    rheologyModel(fields, dict),
    yieldStress_(0),
    consistency_(0),
    flowIndex_(1),
    maxViscosity_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::herschelBulkley::keywords() const
{
    return
        {"active", "yieldStress", "consistency", "flowIndex", "maxViscosity"};
}


void Foam::herschelBulkley::read(const dictionary& dict)
{
    using rheologyParameters::sign;

    rheologyModel::read(dict);
    // Required when active, checked if given otherwise
    yieldStress_ =
        rheologyParameters::read(dict, "yieldStress", sign::nonNegative, active_);
    consistency_ =
        rheologyParameters::read(dict, "consistency", sign::positive, active_);
    flowIndex_ =
        rheologyParameters::read(dict, "flowIndex", sign::positive, active_, 1);
    maxViscosity_ =
        rheologyParameters::read(dict, "maxViscosity", sign::positive, active_);
}


Foam::tmp<Foam::volScalarField>
Foam::herschelBulkley::viscosity(const volVectorField& U) const
{
    const dimensionedScalar tauY("yieldStress", dimPressure, yieldStress_);
    const dimensionedScalar K("consistency", dimPressure, consistency_);
    const dimensionedScalar mu0
    (
        "maxViscosity", dimPressure*dimTime, maxViscosity_
    );
    // The unit shear rate: K gammaDot^n in Pa for any n
    const dimensionedScalar unitRate("unitRate", dimless/dimTime, 1);

    // gammaDot = sqrt(2) |D|: the shear rate of a simple shear
    const volScalarField gammaDot(sqrt(2.0)*mag(symm(fvc::grad(U))));

    // mu = min(mu_0, (tau_y + K gammaDot^n)/gammaDot)
    const volScalarField mu
    (
        min
        (
            mu0,
            (tauY + K*pow(gammaDot/unitRate, flowIndex_))
           /max(gammaDot, VSMALL*unitRate)
        )
    );
    const dimensionedScalar zero("zero", dimless, 0), one("one", dimless, 1);
    return min(max(fields_.alpha, zero), one)*mu;
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::herschelBulkley::divStress(volVectorField& U) const
{
    // div(eta grad U), implicit. The transpose part div(eta grad U^T)
    // (= grad U . grad eta, incompressible) is left out: explicit, it is
    // unstable at the viscosities of the unyielded material (a diffusion
    // number eta dt/(rho dx^2) of ~1600 in the film test, which blew up
    // with it), and it vanishes in a simple shear (herschelBulkley.H)
    return fvm::laplacian(viscosity(U), U);
}


Foam::tmp<Foam::volSymmTensorField> Foam::herschelBulkley::stress() const
{
    return 2*viscosity(fields_.U)*symm(fvc::grad(fields_.U));
}


// ************************************************************************* //
