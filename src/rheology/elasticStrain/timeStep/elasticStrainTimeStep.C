/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The time-step limit of explicit elasticity (docs/elasticity.md): the
    elastic Courant number 0.5 c_e dt sum_f |S_f|/V, c_e = sqrt(alpha k_em/rho),
    below maxElasticCo (controlDict, default 0.5); a fixed step above it is
    refused.

\*---------------------------------------------------------------------------*/

#include "elasticStrain.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::elasticStrain::maxElasticCo() const
{
    const scalar maxCo =
        mesh_.time().controlDict().getOrDefault<scalar>("maxElasticCo", 0.5);

    if (maxCo <= 0)
    {
        FatalIOErrorInFunction(mesh_.time().controlDict())
            << "maxElasticCo must be positive, not " << maxCo
            << exit(FatalIOError);
    }
    return maxCo;
}


Foam::scalar Foam::elasticStrain::courantNumber() const
{
    const volScalarField& alpha1 = alpha();
    const volScalarField& rho = mesh_.lookupObject<volScalarField>("rho");

    // 0.5 sum_f |S_f| / V: the inverse cell size of the other Courant numbers
    const scalarField sumMagSf
    (
        fvc::surfaceSum(mesh_.magSf())().primitiveField()
    );
    const scalarField& V = mesh_.V();
    const scalar dt = mesh_.time().deltaTValue();

    scalar maxCo = 0;
    forAll(V, celli)
    {
        const scalar a = max(alpha1[celli], scalar(0));
        if (a > 0)
        {
            const scalar ce = Foam::sqrt(a*modulus_[celli]/rho[celli]);
            maxCo = max(maxCo, 0.5*ce*dt*sumMagSf[celli]/V[celli]);
        }
    }
    reduce(maxCo, maxOp<scalar>());

    Info<< "Elastic Courant Number max: " << maxCo << endl;

    return maxCo;
}


Foam::scalar Foam::elasticStrain::deltaTFactor() const
{
    if (!active_)
    {
        return GREAT;
    }

    const scalar maxCo = maxElasticCo();
    return maxCo/(courantNumber() + SMALL);
}


void Foam::elasticStrain::checkFixedDeltaT() const
{
    if (!active_)
    {
        return;
    }

    // Explicit elasticity is unstable above the limit: a fixed step that
    // exceeds it is refused, not run into a blow-up
    const scalar maxCo = maxElasticCo();
    const scalar Co = courantNumber();
    if (Co > maxCo)
    {
        const scalar dt = mesh_.time().deltaTValue();
        FatalIOErrorInFunction(mesh_.time().controlDict())
            << "The fixed time step deltaT " << dt << " s (adjustTimeStep no)"
            << " gives an elastic Courant number " << Co
            << ", above maxElasticCo " << maxCo << " in "
            << mesh_.time().controlDict().name() << nl
            << "    explicit elasticity is unstable there (the elastic wave"
            << " would cross more than a cell per step): set deltaT below "
            << dt*maxCo/Co << " s, or 'adjustTimeStep yes;', or raise"
            << " maxElasticCo if you know the case is stable"
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
