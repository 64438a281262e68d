#include "equivalentStress.H"

namespace Foam
{
    defineTypeNameAndDebug(equivalentStress, 0);
    defineRunTimeSelectionTable(equivalentStress, word);
}


Foam::autoPtr<Foam::equivalentStress>
Foam::equivalentStress::New(const dictionary& dict)
{
    const word modelType(dict.getOrDefault<word>("equivalentStress", "vonMises"));

    auto cstrIter = wordConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "equivalentStress",
            modelType,
            *wordConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<equivalentStress>(cstrIter()());
}


Foam::tmp<Foam::volScalarField>
Foam::equivalentStress::value(const volSymmTensorField& s) const
{
    tmp<volScalarField> tresult
    (
        new volScalarField
        (
            IOobject
            (
                "equivalent(" + s.name() + ')',
                s.time().timeName(),
                s.mesh()
            ),
            s.mesh(),
            dimensionedScalar(s.dimensions(), Zero)
        )
    );
    volScalarField& result = tresult.ref();

    forAll(s, celli)
    {
        result[celli] = value(s[celli]);
    }
    forAll(s.boundaryField(), patchi)
    {
        const fvPatchSymmTensorField& sp = s.boundaryField()[patchi];
        fvPatchScalarField& rp = result.boundaryFieldRef()[patchi];
        forAll(sp, facei)
        {
            rp[facei] = value(sp[facei]);
        }
    }
    return tresult;
}
