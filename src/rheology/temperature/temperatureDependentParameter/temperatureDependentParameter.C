/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "temperatureDependentParameter.H"
#include "Constant.H"
#include "stringOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::temperatureDependentParameter::temperatureDependentParameter
(
    const fvMesh& mesh,
    const word& keyword,
    const dimensionSet& dims,
    rheologyParameters::sign condition
)
:
    keyword_(keyword),
    condition_(condition),
    dict_(),
    function_(),
    uniformValue_(0),
    varying_(false),
    field_
    (
        IOobject
        (
            keyword,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dims, Zero)
    )
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::temperatureDependentParameter::evaluate(const scalarField& T) const
{
    tmp<scalarField> tvalues(new scalarField(T.size()));
    scalarField& values = tvalues.ref();
    forAll(T, i)
    {
        values[i] = function_->value(T[i]);
        rheologyParameters::check
        (
            dict_, keyword_, values[i], condition_,
            "the value at T = " + Foam::name(T[i]) + " K"
        );
    }
    return tvalues;
}


void Foam::temperatureDependentParameter::checkNotNumberWord
(
    const dictionary& dict
) const
{
    const entry* ePtr = dict.findEntry(keyword_, keyType::LITERAL);
    if (!ePtr || !ePtr->isStream())
    {
        return;
    }
    // 'nan', 'inf', '-inf': OpenFOAM reads them as words, which
    // Function1::New would take for an unknown function type
    ITstream& is = ePtr->stream();
    label i = 0;
    if (is.size() > 1 && is[0].isPunctuation() && is[0].pToken() == token::SUBTRACT)
    {
        ++i;
    }
    if (i < is.size() && is[i].isWord())
    {
        word w(is[i].wordToken());
        w = stringOps::lower(w);
        if (w == "nan" || w == "inf" || w == "infinity")
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__,
                dict.name(), ePtr->startLineNumber(), ePtr->endLineNumber()
            )   << "Entry '" << keyword_ << "' in " << dict.name() << " is '"
                << (i ? "-" : "") << is[i].wordToken()
                << "': it must be a finite number (or a function of the"
                << " temperature)" << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::temperatureDependentParameter::read
(
    const dictionary& dict,
    bool required,
    bool withTemperature
)
{
    dict_ = dict;
    function_.clear();
    varying_ = false;
    uniformValue_ = 0;

    if (dict.found(keyword_) || required)
    {
        checkNotNumberWord(dict);

        // Missing and required: Function1::New names the keyword and file
        function_ = Function1<scalar>::New(keyword_, dict);

        if (isA<Function1Types::Constant<scalar>>(*function_))
        {
            uniformValue_ = function_->value(0);
            rheologyParameters::check
            (
                dict, keyword_, uniformValue_, condition_
            );
        }
        else if (!withTemperature)
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << keyword_ << "' in " << dict.name()
                << " is a function of temperature (" << function_->type()
                << "), which needs 'temperature { active true; ... }' in"
                << " constant/rheologyProperties; give a number otherwise"
                << exit(FatalIOError);
        }
        else
        {
            varying_ = true;
        }
    }

    field_.writeOpt() = varying_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
    if (!varying_)
    {
        field_ == dimensionedScalar(keyword_, field_.dimensions(), uniformValue_);
    }
}


void Foam::temperatureDependentParameter::update(const volScalarField& T)
{
    if (!varying_)
    {
        return;
    }

    field_.primitiveFieldRef() = evaluate(T.primitiveField());

    volScalarField::Boundary& bf = field_.boundaryFieldRef();
    forAll(bf, patchi)
    {
        if (!bf[patchi].coupled())
        {
            bf[patchi] = evaluate(T.boundaryField()[patchi]);
        }
    }
    // Coupled patches (processor, cyclic) get the neighbour cells' values
    field_.correctBoundaryConditions();
}


// ************************************************************************* //
