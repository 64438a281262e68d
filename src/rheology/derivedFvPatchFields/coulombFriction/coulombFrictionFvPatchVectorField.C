#include "coulombFrictionFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "rheologyParameters.H"

Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    slipFvPatchVectorField(p, iF),
    frictionCoefficient_(0),
    pName_("p"),
    force_(p.size(), Zero),
    velocityChange_(p.size(), Zero)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    slipFvPatchVectorField(p, iF, dict),
    frictionCoefficient_
    (
        rheologyParameters::read
        (
            dict, "frictionCoefficient", rheologyParameters::sign::nonNegative
        )
    ),
    pName_(dict.getOrDefault<word>("p", "p")),
    force_(p.size(), Zero),
    velocityChange_(p.size(), Zero)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    slipFvPatchVectorField(ptf, p, iF, mapper),
    frictionCoefficient_(ptf.frictionCoefficient_),
    pName_(ptf.pName_),
    force_(p.size(), Zero),
    velocityChange_(p.size(), Zero)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf
)
:
    slipFvPatchVectorField(ptf),
    frictionCoefficient_(ptf.frictionCoefficient_),
    pName_(ptf.pName_),
    force_(ptf.force_),
    velocityChange_(ptf.velocityChange_)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    slipFvPatchVectorField(ptf, iF),
    frictionCoefficient_(ptf.frictionCoefficient_),
    pName_(ptf.pName_),
    force_(ptf.force_),
    velocityChange_(ptf.velocityChange_)
{}


bool Foam::coulombFrictionFvPatchVectorField::found(const volVectorField& U)
{
    for (const fvPatchVectorField& Up : U.boundaryField())
    {
        if (isA<coulombFrictionFvPatchVectorField>(Up))
        {
            return true;
        }
    }
    return false;
}


void Foam::coulombFrictionFvPatchVectorField::addWallForce
(
    fvVectorMatrix& UEqn,
    volVectorField& U,
    const volSymmTensorField& tau,
    const volSymmTensorField& wallShearStress
)
{
    const fvMesh& mesh = U.mesh();
    const scalarField& V = mesh.V();
    // The diagonal of the momentum equation per volume: a force F on a cell
    // changes its velocity in the pressure correction by F/(A V)
    const scalarField A(UEqn.A()().primitiveField());
    vectorField& source = UEqn.source();

    volVectorField::Boundary& Ubf = U.boundaryFieldRef();
    forAll(Ubf, patchi)
    {
        if (!isA<coulombFrictionFvPatchVectorField>(Ubf[patchi]))
        {
            continue;
        }
        coulombFrictionFvPatchVectorField& Up =
            refCast<coulombFrictionFvPatchVectorField>(Ubf[patchi]);
        const fvPatch& patch = Up.patch();

        const scalarField& pw =
            patch.lookupPatchField<volScalarField, scalar>(Up.pName_);
        const vectorField n(patch.nf());
        const scalarField magSf(patch.magSf());
        const vectorField& Sf = patch.Sf();
        const labelUList& faceCells = patch.faceCells();

        forAll(faceCells, facei)
        {
            const label celli = faceCells[facei];
            const vector Uc(U[celli]);
            const vector ut(Uc - n[facei]*(n[facei] & Uc));
            const scalar slip = mag(ut);

            vector F(Zero);
            vector du(Zero);
            if (slip > VSMALL)
            {
                // Coulomb: mu_w N opposing the slip, at most what stops it
                const scalar stopForce = A[celli]*V[celli]*slip;
                const scalar normalLoad =
                    pw[facei] - (n[facei] & tau[celli] & n[facei]);
                const scalar coulombForce =
                    Up.frictionCoefficient_*max(normalLoad, scalar(0))
                   *magSf[facei];
                F = -min(coulombForce, stopForce)*ut/slip;
                du = F/(A[celli]*V[celli]);
            }
            // The wall takes no other shear: cancel the tangential traction
            // that the explicit stress of the material puts on the wall face
            const vector t(Sf[facei] & wallShearStress[celli]);
            source[celli] -= t - n[facei]*(n[facei] & t);

            source[celli] += F;
            Up.force_[facei] = F;
            Up.velocityChange_[facei] = du;
        }
    }
}


void Foam::coulombFrictionFvPatchVectorField::write(Ostream& os) const
{
    slipFvPatchVectorField::write(os);
    os.writeEntry("frictionCoefficient", frictionCoefficient_);
    os.writeEntryIfDifferent<word>("p", "p", pName_);
}


namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        coulombFrictionFvPatchVectorField
    );
}
