#include "internalFriction.H"
#include "rheologyModel.H"
#include "cellSize.H"
#include "fvm.H"
#include "fvc.H"
#include "Switch.H"

Foam::internalFriction::internalFriction
(
    const fvMesh& mesh,
    const mohrCoulomb& criterion,
    const word& alphaName,
    const dictionary& dict
)
:
    mesh_(mesh),
    criterion_(criterion),
    alphaName_(alphaName),
    active_(false),
    implicit_(true)
{
    read(dict);
}


Foam::wordList Foam::internalFriction::keywords()
{
    return {"active", "implicit"};
}


void Foam::internalFriction::read(const dictionary& dict)
{
    active_ = rheologyModel::readActive(dict);
    implicit_ = dict.getOrDefault<Switch>("implicit", true);
}


Foam::tmp<Foam::volScalarField> Foam::internalFriction::viscosity
(
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& p
) const
{
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>(alphaName_);
    const volSymmTensorField D(symm(fvc::grad(U)));
    const equivalentStress& measure = criterion_.measure();
    const scalarField dx(cellSize(mesh_));
    const scalar deltaT = mesh_.time().deltaTValue();

    tmp<volScalarField> teta
    (
        new volScalarField
        (
            IOobject("frictionViscosity", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimPressure*dimTime, Zero)
        )
    );
    scalarField& eta = teta.ref().primitiveFieldRef();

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


Foam::tmp<Foam::volSymmTensorField> Foam::internalFriction::stress
(
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& p
) const
{
    return 2*viscosity(U, rho, p)*symm(fvc::grad(U));
}


Foam::tmp<Foam::fvVectorMatrix> Foam::internalFriction::divStress
(
    volVectorField& U,
    const volScalarField& rho,
    const volScalarField& p,
    const volScalarField* rigid
) const
{
    if (implicit_)
    {
        const volScalarField eta(viscosity(U, rho, p));
        // div(eta (grad U + grad U^T)): the first part implicit
        return
        (
            fvm::laplacian(eta, U)
          + fvc::div(eta*dev2(T(fvc::grad(U))))
        );
    }

    // Explicit: sigma_f = tau_y D/sigma_v(D) in the plastic dense cells
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>(alphaName_);
    const volSymmTensorField D(symm(fvc::grad(U)));
    const equivalentStress& measure = criterion_.measure();

    volSymmTensorField sigma
    (
        IOobject("frictionStress", mesh_.time().timeName(), mesh_),
        mesh_,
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
