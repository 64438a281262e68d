#include "coulombFrictionFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "rheologyParameters.H"

Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF, Zero),
    frictionCoefficient_(0),
    pName_("p"),
    rhoName_("rho")
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict, false),
    frictionCoefficient_
    (
        rheologyParameters::read
        (
            dict, "frictionCoefficient", rheologyParameters::sign::nonNegative
        )
    ),
    pName_(dict.getOrDefault<word>("p", "p")),
    rhoName_(dict.getOrDefault<word>("rho", "rho"))
{
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(vector::zero);
    }
}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    frictionCoefficient_(ptf.frictionCoefficient_),
    pName_(ptf.pName_),
    rhoName_(ptf.rhoName_)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    frictionCoefficient_(ptf.frictionCoefficient_),
    pName_(ptf.pName_),
    rhoName_(ptf.rhoName_)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    frictionCoefficient_(ptf.frictionCoefficient_),
    pName_(ptf.pName_),
    rhoName_(ptf.rhoName_)
{}


void Foam::coulombFrictionFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const vectorField n(patch().nf());
    const vectorField Uc(patchInternalField());
    const vectorField Ut(Uc - n*(n & Uc));

    const fvMesh& mesh = patch().boundaryMesh().mesh();
    const scalar deltaT = mesh.time().deltaTValue();

    // Before the pressure exists (first evaluation) the wall holds
    scalarField pw(patch().size(), Zero);
    if (db().foundObject<volScalarField>(pName_))
    {
        pw = patch().lookupPatchField<volScalarField, scalar>(pName_);
    }
    scalarField rhow(patch().size(), 1.0);
    if (db().foundObject<volScalarField>(rhoName_))
    {
        rhow = patch().lookupPatchField<volScalarField, scalar>(rhoName_);
    }

    const scalarField& V = mesh.V();
    const labelUList& faceCells = patch().faceCells();
    const scalarField magSf(patch().magSf());

    vectorField Uw(patch().size(), Zero);
    forAll(Uw, facei)
    {
        const scalar magUt = mag(Ut[facei]);
        if (magUt < VSMALL)
        {
            continue;
        }
        const scalar cellMassPerArea =
            rhow[facei]*V[faceCells[facei]]/magSf[facei];
        const scalar dv =
            frictionCoefficient_*max(pw[facei], scalar(0))*deltaT
           /max(cellMassPerArea, VSMALL);
        Uw[facei] = Ut[facei]*max(scalar(0), 1 - dv/magUt);
    }

    operator==(Uw);

    fixedValueFvPatchVectorField::updateCoeffs();
}


void Foam::coulombFrictionFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("frictionCoefficient", frictionCoefficient_);
    os.writeEntryIfDifferent<word>("p", "p", pName_);
    os.writeEntryIfDifferent<word>("rho", "rho", rhoName_);
    writeEntry("value", os);
}


namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        coulombFrictionFvPatchVectorField
    );
}
