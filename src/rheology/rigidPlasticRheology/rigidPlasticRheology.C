/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidPlasticRheology.H"
#include "rheologyParameters.H"
#include "fvm.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::Enum<Foam::rigidPlasticRheology::equivalentStressType>
Foam::rigidPlasticRheology::equivalentStressTypeNames
({
    { equivalentStressType::vonMises, "vonMises" },
    { equivalentStressType::tresca, "tresca" },
    { equivalentStressType::rankine, "rankine" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- The IOobject of constant/rheologyProperties: a missing file is an input
//  error of the case, reported as such
Foam::IOobject rheologyPropertiesIO(const Foam::fvMesh& mesh)
{
    Foam::IOobject io
    (
        "rheologyProperties",
        mesh.time().constant(),
        mesh,
        Foam::IOobject::MUST_READ_IF_MODIFIED,
        Foam::IOobject::NO_WRITE
    );

    if (!io.typeHeaderOk<Foam::IOdictionary>(true))
    {
        Foam::FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, io.objectPath()
        )   << "Cannot read " << io.objectPath() << Foam::nl
            << "    rigidPlasticInterFoam needs constant/rheologyProperties"
            << " with the keywords phase, elasticity, rigidity and friction"
            << Foam::exit(Foam::FatalIOError);
    }
    return io;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary&
Foam::rigidPlasticRheology::modelDict(const word& name) const
{
    const dictionary* dictPtr = findDict(name);
    if (!dictPtr)
    {
        FatalIOErrorInFunction(*this)
            << "Sub-dictionary '" << name << "' not found in "
            << objectPath() << nl
            << "    each of elasticity, rigidity and friction needs at least"
            << " 'active true|false;'"
            << exit(FatalIOError);
    }
    return *dictPtr;
}


void Foam::rigidPlasticRheology::rejectUnimplemented(const word& model) const
{
    FatalIOErrorInFunction(*this)
        << "'" << model << " { active true; }' in " << objectPath()
        << " is not implemented in this version of rigidPlasticInterFoam:"
        << " set 'active false;'"
        << exit(FatalIOError);
}


void Foam::rigidPlasticRheology::readControls()
{
    phaseName_ = get<word>("phase");
    if (!phaseNames_.found(phaseName_))
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'phase' in " << objectPath() << " is '" << phaseName_
            << "', which is not a phase of constant/transportProperties" << nl
            << "    Valid phases: " << phaseNames_
            << exit(FatalIOError);
    }

    if (elasticity_)
    {
        elasticity_->read(modelDict("elasticity"));
    }
    else
    {
        elasticity_.reset
        (
            new elasticStrain(mesh_, alphaName(), modelDict("elasticity"))
        );
    }

    {
        const dictionary& dict = modelDict("rigidity");
        rigidityActive_ = dict.get<Switch>("active");
        const bool req = rigidityActive_;
        cohesion_ = rheologyParameters::read
        (
            dict, "cohesion", rheologyParameters::sign::nonNegative, req
        );
        frictionCoefficient_ = rheologyParameters::read
        (
            dict, "frictionCoefficient", rheologyParameters::sign::nonNegative,
            req
        );
        equivalentStress_ =
            req
          ? equivalentStressTypeNames.get("equivalentStress", dict)
          : equivalentStressTypeNames.getOrDefault
            (
                "equivalentStress",
                dict,
                equivalentStressType::vonMises
            );
    }

    {
        const dictionary& dict = modelDict("friction");
        frictionActive_ = dict.get<Switch>("active");
        frictionImplicit_ = dict.getOrDefault<Switch>("implicit", true);
    }

    // The models come with the next versions: say so rather than ignore them
    if (elasticity_->active()) rejectUnimplemented("elasticity");
    if (rigidityActive_) rejectUnimplemented("rigidity");
    if (frictionActive_) rejectUnimplemented("friction");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidPlasticRheology::rigidPlasticRheology
(
    const fvMesh& mesh,
    const wordList& phaseNames
)
:
    IOdictionary(rheologyPropertiesIO(mesh)),
    mesh_(mesh),
    phaseNames_(phaseNames),
    phaseName_(),
    elasticity_(),
    rigidityActive_(false),
    cohesion_(0),
    frictionCoefficient_(0),
    equivalentStress_(equivalentStressType::vonMises),
    frictionActive_(false),
    frictionImplicit_(true)
{
    readControls();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::fvVectorMatrix>
Foam::rigidPlasticRheology::divStress(volVectorField& U) const
{
    tmp<fvVectorMatrix> tEqn
    (
        new fvVectorMatrix(U, dimForce)
    );

    // elasticity: the divergence of the elastic stress (eq 3.6)

    return tEqn;
}


void Foam::rigidPlasticRheology::correct()
{
    // elasticity: strain update (eq 3.4)
}


Foam::scalar Foam::rigidPlasticRheology::deltaTFactor() const
{
    scalar factor = GREAT;

    // elasticity: the elastic Courant number limit (maxElasticCo)

    return factor;
}


bool Foam::rigidPlasticRheology::read()
{
    if (regIOobject::read())
    {
        readControls();
        return true;
    }
    return false;
}


// ************************************************************************* //
