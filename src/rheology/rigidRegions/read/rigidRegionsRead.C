/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The construction of the rigid regions (rigidRegions.H) and their
    dictionary 'rigidity': the keywords this class reads and read().

\*---------------------------------------------------------------------------*/

#include "rigidRegions.H"
#include "startTimeField.H"
#include "dictionaryKeywords.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rigidRegions, 0);
}

const Foam::Enum<Foam::rigidRegions::stressSource>
Foam::rigidRegions::stressSourceNames
({
    { stressSource::strainRate, "strainRate" },
    { stressSource::elastic, "elastic" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidRegions::rigidRegions
(
    const rheologyFields& fields,
    const dictionary& dict,
    const mohrCoulomb& criterion
)
:
    rheologyModel(fields, dict),
    mesh_(fields.mesh),
    criterion_(criterion),
    source_(stressSource::strainRate),
    report_(false),
    surfaceAlpha_(0.01),
    rigid_
    (
        startTimeField("rigid", mesh_, dimensionedScalar(dimless, Zero))
    ),
    rigidBody_
    (
        startTimeField
        (
            "rigidBody", mesh_, dimensionedScalar("rigidBody", dimless, -1),
            true
        )
    ),
    spin_
    (
        startTimeField
        (
            "rigidSpin", mesh_, dimensionedVector(dimless/dimTime, Zero), true
        )
    ),
    bodies_(),
    cellBody_(),
    cellRegion_(),
    nRegions_(0),
    testStress_
    (
        startTimeField
        (
            "rigidityStress", mesh_, dimensionedSymmTensor(dimPressure, Zero)
        )
    ),
    crackFaces_(nullptr)
{
    read(dict);
    mesh_.setFluxRequired("pRigid");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::rigidRegions::keywordList()
{
    return {"active", "stress", "report", "surfaceAlpha"};
}


Foam::wordList Foam::rigidRegions::keywords() const
{
    return dictionaryKeywords::join({mohrCoulomb::keywords(), keywordList()});
}


void Foam::rigidRegions::read(const dictionary& dict)
{
    rheologyModel::read(dict);
    source_ =
        stressSourceNames.getOrDefault
        (
            "stress", dict, stressSource::strainRate
        );
    report_ = dict.getOrDefault<Switch>("report", false);
    surfaceAlpha_ = dict.getOrDefault<scalar>("surfaceAlpha", 0.01);
    const IOobject::writeOption w =
        active_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
    rigid_.writeOpt() = w;
    rigidBody_.writeOpt() = w;
    spin_.writeOpt() = w;
    testStress_.writeOpt() = w;
    if (active_)
    {
        checkPotentialSolver();
    }
}


// ************************************************************************* //
