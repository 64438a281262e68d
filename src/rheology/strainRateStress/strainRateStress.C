/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "strainRateStress.H"
#include "cellSize.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

Foam::tmp<Foam::volSymmTensorField> Foam::strainRateStress
(
    const volVectorField& U,
    const scalarField& rho,
    const scalar deltaT
)
{
    const fvMesh& mesh = U.mesh();
    tmp<volSymmTensorField> ttau
    (
        new volSymmTensorField
        (
            IOobject("strainRateStress", mesh.time().timeName(), mesh),
            symm(fvc::grad(U))
        )
    );
    volSymmTensorField& tau = ttau.ref();
    tau.dimensions().reset(dimPressure);

    // rho dx^2/dt: the factor of each cell
    const scalarField dx(cellSize(mesh));
    scalarField factor(dx.size());
    forAll(factor, celli)
    {
        factor[celli] = rho[celli]*sqr(dx[celli])/deltaT;
    }
    tau.primitiveFieldRef() *= factor;
    forAll(tau.boundaryField(), patchi)
    {
        symmTensorField& pf = tau.boundaryFieldRef()[patchi];
        const labelUList& faceCells = mesh.boundary()[patchi].faceCells();
        forAll(pf, i)
        {
            pf[i] *= factor[faceCells[i]];
        }
    }
    return ttau;
}


Foam::tmp<Foam::volSymmTensorField> Foam::strainRateStress
(
    const volVectorField& U,
    const scalar rho,
    const scalar deltaT
)
{
    return strainRateStress(U, scalarField(U.mesh().nCells(), rho), deltaT);
}


// ************************************************************************* //
