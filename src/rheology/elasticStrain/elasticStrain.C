/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
    The equations are derived in docs/elasticity.md.
\*---------------------------------------------------------------------------*/

#include "elasticStrain.H"
#include "rheologyModel.H"
#include "faceMinimum.H"
#include "rheologyParameters.H"
#include "Switch.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::scalar Foam::elasticStrain::alphaMin = 1e-3;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::elasticStrain::makeFields()
{
    if (EPtr_)
    {
        return;
    }

    IOobject strainIO
    (
        "E",
        mesh_.time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );

    if (strainIO.typeHeaderOk<volSymmTensorField>(true))
    {
        Info<< "Reading elastic strain E" << endl;
        EPtr_.reset(new volSymmTensorField(strainIO, mesh_));
    }
    else
    {
        Info<< "Elastic strain E: not in " << mesh_.time().timeName()
            << ", starting from zero" << endl;
        strainIO.readOpt() = IOobject::NO_READ;
        EPtr_.reset
        (
            new volSymmTensorField
            (
                strainIO,
                mesh_,
                dimensionedSymmTensor(dimless, Zero),
                zeroGradientFvPatchSymmTensorField::typeName
            )
        );
    }

    sigmaPtr_.reset
    (
        new volSymmTensorField
        (
            IOobject
            (
                "sigmaE",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh_,
            dimensionedSymmTensor(dimPressure, Zero)
        )
    );
}


const Foam::volScalarField& Foam::elasticStrain::alpha() const
{
    return mesh_.lookupObject<volScalarField>(alphaName_);
}


Foam::tmp<Foam::surfaceScalarField> Foam::elasticStrain::faceAlpha() const
{
    return faceFraction(alpha(), "alphaMinf");
}


Foam::tmp<Foam::surfaceScalarField> Foam::elasticStrain::faceModulus() const
{
    return faceMinimum(modulus_.field(), "modulusf");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::elasticStrain::elasticStrain
(
    const fvMesh& mesh,
    const word& alphaName,
    const dictionary& dict,
    bool withTemperature
)
:
    mesh_(mesh),
    alphaName_(alphaName),
    active_(false),
    modulus_
    (
        mesh, "modulus", dimPressure, rheologyParameters::sign::positive
    ),
    yieldStrain_
    (
        mesh, "yieldStrain", dimless, rheologyParameters::sign::nonNegative
    ),
    flowRate_(0),
    objective_(true),
    bothSidesDiffusion_(true),
    densePhaseStrainRate_(true),
    deviatoricFlow_(true),
    EPtr_(),
    sigmaPtr_()
{
    read(dict, withTemperature);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::elasticStrain::keywords()
{
    return
    {
        "active",
        "modulus", "modulusCoeffs",
        "yieldStrain", "yieldStrainCoeffs",
        "flowRate",
        "objective",
        "bothSidesDiffusion",
        "densePhaseStrainRate",
        "deviatoricFlow"
    };
}


void Foam::elasticStrain::read
(
    const dictionary& dict,
    bool withTemperature
)
{
    using rheologyParameters::sign;
    active_ = rheologyModel::readActive(dict);
    modulus_.read(dict, active_, withTemperature);
    yieldStrain_.read(dict, active_, withTemperature);
    flowRate_ =
        rheologyParameters::read(dict, "flowRate", sign::nonNegative, active_);
    objective_ = dict.getOrDefault<Switch>("objective", true);
    bothSidesDiffusion_ =
        dict.getOrDefault<Switch>("bothSidesDiffusion", true);
    // Defaults true: the traction-free free surface and the flow rule on
    // dev E (issue 15); false gives the mixture's strain rate and the
    // rule on |E|.
    densePhaseStrainRate_ =
        dict.getOrDefault<Switch>("densePhaseStrainRate", true);
    deviatoricFlow_ = dict.getOrDefault<Switch>("deviatoricFlow", true);

    if (active_)
    {
        makeFields();
    }
}


const Foam::volSymmTensorField& Foam::elasticStrain::E() const
{
    if (!EPtr_)
    {
        FatalErrorInFunction
            << "The elastic strain is only there when elasticity is active"
            << abort(FatalError);
    }
    return *EPtr_;
}


void Foam::elasticStrain::updateParameters(const volScalarField& T)
{
    modulus_.update(T);
    yieldStrain_.update(T);
}


Foam::tmp<Foam::volSymmTensorField> Foam::elasticStrain::stress() const
{
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            "sigmaE",
            alpha()*modulus_.field()*E()
        )
    );
}


void Foam::elasticStrain::updateStress()
{
    if (active_)
    {
        *sigmaPtr_ = stress();
    }
}


// ************************************************************************* //
