/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    One step of the energy equation of the dense phase (thermalModel.H,
    docs/lava.md): the capacity of the time derivative, the surface cooling
    rate and the implicit Euler step with the dense phase's flux.

\*---------------------------------------------------------------------------*/

#include "thermalModel.H"
#include "faceMinimum.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField::Internal> Foam::thermalModel::capacity
(
    const volScalarField& alpha
) const
{
    // The old dense-phase fraction (see the header), kept above capacityMin
    // so that an empty cell keeps T
    const scalarField& alphaOld = alpha.oldTime().primitiveField();
    tmp<volScalarField::Internal> tcapacity
    (
        cellField("thermalCapacity", dimless)
    );
    volScalarField::Internal& capacity = tcapacity.ref();
    forAll(capacity, celli)
    {
        capacity[celli] =
            min(max(alphaOld[celli], capacityMin), scalar(1));
    }
    return tcapacity;
}


Foam::tmp<Foam::volScalarField::Internal> Foam::thermalModel::coolingRate
(
    const volScalarField& alpha,
    const volScalarField& T
) const
{
    // r = a_s (h + h_r)/(rho c_p) [1/s], with the surface area density of
    // the dense phase a_s = 2 alpha |grad alpha| and h_r linearised about
    // the old temperature
    const scalar rhoCp = density_*specificHeat_;
    const scalar Tamb = ambientTemperature_;
    tmp<volScalarField::Internal> trate
    (
        cellField("coolingRate", inv(dimTime))
    );
    volScalarField::Internal& rate = trate.ref();
    const volVectorField gradAlpha(fvc::grad(alpha));
    const scalarField& T0 = T.oldTime().primitiveField();
    forAll(rate, celli)
    {
        const scalar a = min(max(alpha[celli], scalar(0)), scalar(1));
        const scalar areaDensity = 2*a*mag(gradAlpha[celli]);
        const scalar Tc = max(T0[celli], scalar(0));
        const scalar hr =
            emissivity_*sigmaSB*(sqr(Tc) + sqr(Tamb))*(Tc + Tamb);
        rate[celli] = areaDensity*(heatTransferCoefficient_ + hr)/rhoCp;
    }
    return trate;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::thermalModel::correct()
{
    if (!active_)
    {
        return;
    }

    volScalarField& T = *TPtr_;
    const volScalarField& alpha = fields_.alpha;
    const surfaceScalarField& alphaPhi = fields_.alphaPhi;

    const tmp<volScalarField::Internal> tcapacity(capacity(alpha));

    // Conduction through the dense phase only: alpha_f kappa on the faces
    const surfaceScalarField kappaf
    (
        "kappaT",
        dimensionedScalar("kappa", dimViscosity, diffusivity())
       *faceFraction(alpha, "alphaMinT")
    );

    const tmp<volScalarField::Internal> trate(coolingRate(alpha, T));
    const volScalarField::Internal& rate = trate();

    const dimensionedScalar TambD("Tamb", dimTemperature, ambientTemperature_);

    fvScalarMatrix TEqn
    (
        tcapacity()*fvm::ddt(T)
      + fvm::div(alphaPhi, T, "div(phi,T)")
      - fvm::Sp(fvc::div(alphaPhi), T)
      - fvm::laplacian(kappaf, T)
     ==
      - fvm::Sp(rate, T)
      + rate*TambD
    );
    TEqn.relax();
    TEqn.solve();

    // Cells without dense phase keep their value (the air has no energy
    // equation of its own): resetting them to T_amb would cool the lava
    // that flows into them next
    T.correctBoundaryConditions();

    report(alpha, T);
}


// ************************************************************************* //
