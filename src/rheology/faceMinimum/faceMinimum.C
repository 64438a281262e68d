/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "faceMinimum.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::faceMinimum
(
    const volScalarField& f,
    const word& name
)
{
    const fvMesh& mesh = f.mesh();
    tmp<surfaceScalarField> tfm
    (
        new surfaceScalarField
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensionedScalar(f.dimensions(), Zero)
        )
    );
    surfaceScalarField& fm = tfm.ref();

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    scalarField& fmi = fm.primitiveFieldRef();
    forAll(fmi, facei)
    {
        fmi[facei] = min(f[own[facei]], f[nei[facei]]);
    }

    surfaceScalarField::Boundary& fmb = fm.boundaryFieldRef();
    forAll(fmb, patchi)
    {
        const fvPatchScalarField& fp = f.boundaryField()[patchi];
        if (fp.size() == 0)
        {
            continue;
        }
        const scalarField fIn(fp.patchInternalField());
        const scalarField fOut
        (
            fp.coupled() ? fp.patchNeighbourField()() : scalarField(fp)
        );
        fmb[patchi] = min(fIn, fOut);
    }

    return tfm;
}


Foam::tmp<Foam::surfaceScalarField> Foam::faceFraction
(
    const volScalarField& alpha,
    const word& name
)
{
    tmp<surfaceScalarField> taf(faceMinimum(alpha, name));
    surfaceScalarField& af = taf.ref();
    scalarField& afi = af.primitiveFieldRef();
    afi = min(max(afi, scalar(0)), scalar(1));
    forAll(af.boundaryField(), patchi)
    {
        scalarField& afp = af.boundaryFieldRef()[patchi];
        afp = min(max(afp, scalar(0)), scalar(1));
    }
    return taf;
}


// ************************************************************************* //
