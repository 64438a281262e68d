/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "internalFriction.H"
#include "cellSize.H"
#include "fvm.H"
#include "fvc.H"
#include "Switch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(internalFriction, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::internalFriction::internalFriction
(
    const rheologyFields& fields,
    const dictionary& dict,
    const mohrCoulomb& criterion,
    const rigidRegions& rigidity
)
:
    rheologyModel(fields, dict),
    criterion_(criterion),
    rigidity_(rigidity),
    implicit_(true)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::internalFriction::keywordList()
{
    return {"active", "implicit"};
}


void Foam::internalFriction::read(const dictionary& dict)
{
    rheologyModel::read(dict);
    implicit_ = dict.getOrDefault<Switch>("implicit", true);
}


Foam::tmp<Foam::volScalarField>
Foam::internalFriction::viscosity(const volVectorField& U) const
{
    const fvMesh& mesh = fields_.mesh;
    const volScalarField& alpha = fields_.alpha;
    const volScalarField& rho = fields_.rho;
    const volScalarField& p = fields_.p;
    const volSymmTensorField D(symm(fvc::grad(U)));
    const equivalentStress& measure = criterion_.measure();
    const scalarField dx(cellSize(mesh));
    const scalar deltaT = mesh.time().deltaTValue();

    tmp<volScalarField> teta
    (
        new volScalarField
        (
            IOobject("frictionViscosity", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(dimPressure*dimTime, Zero)
        )
    );
    scalarField& eta = teta.ref().primitiveFieldRef();

    // eta = alpha min(tau_y/(2 sigma_v(D)), eta_max), eta_max = rho dx^2/(2 dt)
    forAll(eta, celli)
    {
        const scalar a = min(max(alpha[celli], scalar(0)), scalar(1));
        const scalar etaMax = 0.5*rho[celli]*sqr(dx[celli])/deltaT;
        const scalar sigmaV = measure.value(D[celli]);
        const scalar tauY = criterion_.yieldStress(celli, p[celli]);
        eta[celli] =
            a*(2*sigmaV*etaMax > tauY ? tauY/(2*sigmaV) : etaMax);
    }
    // Walls see the viscosity of their cell
    teta.ref().correctBoundaryConditions();
    volScalarField::Boundary& etaBf = teta.ref().boundaryFieldRef();
    forAll(etaBf, patchi)
    {
        if (!etaBf[patchi].coupled())
        {
            etaBf[patchi] = etaBf[patchi].patchInternalField();
        }
    }
    return teta;
}


Foam::tmp<Foam::volSymmTensorField> Foam::internalFriction::stress() const
{
    // sigma_f = 2 eta D
    const volVectorField& U = fields_.U;
    return 2*viscosity(U)*symm(fvc::grad(U));
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::internalFriction::divStress(volVectorField& U) const
{
    if (implicit_)
    {
        const volScalarField eta(viscosity(U));
        // div(eta (grad U + grad U^T)): the first part implicit
        return
        (
            fvm::laplacian(eta, U)
          + fvc::div(eta*dev2(T(fvc::grad(U))))
        );
    }

    // Explicit: sigma_f = tau_y D/sigma_v(D) in the plastic dense cells
    const fvMesh& mesh = fields_.mesh;
    const volScalarField& alpha = fields_.alpha;
    const volScalarField& p = fields_.p;
    const volScalarField* rigid =
        rigidity_.active() ? &rigidity_.rigid() : nullptr;
    const volSymmTensorField D(symm(fvc::grad(U)));
    const equivalentStress& measure = criterion_.measure();

    volSymmTensorField sigma
    (
        IOobject("frictionStress", mesh.time().timeName(), mesh),
        mesh,
        dimensionedSymmTensor(dimPressure, Zero)
    );
    forAll(sigma, celli)
    {
        const scalar sigmaV = measure.value(D[celli]);
        const bool plastic = !rigid || (*rigid)[celli] < 0.5;
        if (plastic && sigmaV > VSMALL)
        {
            const scalar a = min(max(alpha[celli], scalar(0)), scalar(1));
            sigma[celli] =
                a*criterion_.yieldStress(celli, p[celli])*D[celli]/sigmaV;
        }
    }
    sigma.correctBoundaryConditions();

    tmp<fvVectorMatrix> tEqn(new fvVectorMatrix(U, dimForce));
    tEqn.ref() += fvc::div(sigma);
    return tEqn;
}


// ************************************************************************* //
