/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
    The equations are derived in docs/lava.md.
\*---------------------------------------------------------------------------*/

#include "thermalModel.H"
#include "rheologyModel.H"
#include "faceMinimum.H"
#include "rheologyParameters.H"
#include "Switch.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::scalar Foam::thermalModel::sigmaSB = 5.670374419e-8;

const Foam::scalar Foam::thermalModel::capacityMin = 1e-8;



// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::thermalModel::makeField(const dictionary& dict)
{
    if (TPtr_)
    {
        return;
    }

    IOobject TIO
    (
        "T",
        mesh_.time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );

    if (!TIO.typeHeaderOk<volScalarField>(true))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'active' in " << dict.name() << " switches the"
            << " temperature on, but there is no field T in "
            << mesh_.time().timeName() << nl
            << "    give the initial temperature [K] in "
            << TIO.objectPath()
            << exit(FatalIOError);
    }

    Info<< "Reading temperature T" << endl;
    TPtr_.reset(new volScalarField(TIO, mesh_));

    if (TPtr_->dimensions() != dimTemperature)
    {
        FatalIOErrorInFunction(dict)
            << "The field T in " << mesh_.time().timeName()
            << " has dimensions " << TPtr_->dimensions()
            << ", not of a temperature [0 0 0 1 0 0 0]"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::thermalModel::thermalModel
(
    const fvMesh& mesh,
    const word& alphaName,
    scalar density,
    const dictionary* dictPtr
)
:
    mesh_(mesh),
    alphaName_(alphaName),
    active_(false),
    conductivity_(0),
    specificHeat_(1),
    density_(density),
    heatTransferCoefficient_(0),
    emissivity_(0),
    ambientTemperature_(0),
    TPtr_()
{
    read(dictPtr);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::thermalModel::keywords()
{
    return
    {
        "active",
        "conductivity",
        "specificHeat",
        "heatTransferCoefficient",
        "emissivity",
        "ambientTemperature"
    };
}


void Foam::thermalModel::read(const dictionary* dictPtr)
{
    if (!dictPtr)
    {
        active_ = false;
        return;
    }

    using rheologyParameters::sign;
    const dictionary& dict = *dictPtr;
    active_ = rheologyModel::readActive(dict);

    conductivity_ = rheologyParameters::read
    (
        dict, "conductivity", sign::nonNegative, active_
    );
    specificHeat_ = rheologyParameters::read
    (
        dict, "specificHeat", sign::positive, active_, 1
    );
    heatTransferCoefficient_ = rheologyParameters::read
    (
        dict, "heatTransferCoefficient", sign::nonNegative, active_
    );
    emissivity_ = rheologyParameters::read
    (
        dict, "emissivity", sign::unitInterval, false, 0
    );
    ambientTemperature_ = rheologyParameters::read
    (
        dict, "ambientTemperature", sign::positive, active_, 1
    );

    if (active_)
    {
        if (!(density_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "The temperature in " << dict.name() << " needs the"
                << " positive density 'rho' of the dense phase in"
                << " constant/transportProperties, not " << density_
                << exit(FatalIOError);
        }
        makeField(dict);
    }
}


const Foam::volScalarField& Foam::thermalModel::T() const
{
    if (!TPtr_)
    {
        FatalErrorInFunction
            << "The temperature is only there when it is active"
            << abort(FatalError);
    }
    return *TPtr_;
}


Foam::tmp<Foam::volScalarField::Internal> Foam::thermalModel::cellField
(
    const word& name,
    const dimensionSet& dims
) const
{
    return tmp<volScalarField::Internal>::New
    (
        IOobject
        (
            name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dims, Zero)
    );
}


Foam::tmp<Foam::volScalarField::Internal> Foam::thermalModel::capacity
(
    const volScalarField& alpha
) const
{
    // The old dense-phase fraction (see the header), kept above capacityMin
    // so that an empty cell keeps T
    const scalarField& alphaOld = alpha.oldTime().primitiveField();
    tmp<volScalarField::Internal> tcapacity
    (
        cellField("thermalCapacity", dimless)
    );
    volScalarField::Internal& capacity = tcapacity.ref();
    forAll(capacity, celli)
    {
        capacity[celli] =
            min(max(alphaOld[celli], capacityMin), scalar(1));
    }
    return tcapacity;
}


Foam::tmp<Foam::volScalarField::Internal> Foam::thermalModel::coolingRate
(
    const volScalarField& alpha,
    const volScalarField& T
) const
{
    // r = a_s (h + h_r)/(rho c_p) [1/s], with the surface area density of
    // the dense phase a_s = 2 alpha |grad alpha| and h_r linearised about
    // the old temperature
    const scalar rhoCp = density_*specificHeat_;
    const scalar Tamb = ambientTemperature_;
    tmp<volScalarField::Internal> trate
    (
        cellField("coolingRate", inv(dimTime))
    );
    volScalarField::Internal& rate = trate.ref();
    const volVectorField gradAlpha(fvc::grad(alpha));
    const scalarField& T0 = T.oldTime().primitiveField();
    forAll(rate, celli)
    {
        const scalar a = min(max(alpha[celli], scalar(0)), scalar(1));
        const scalar areaDensity = 2*a*mag(gradAlpha[celli]);
        const scalar Tc = max(T0[celli], scalar(0));
        const scalar hr =
            emissivity_*sigmaSB*(sqr(Tc) + sqr(Tamb))*(Tc + Tamb);
        rate[celli] = areaDensity*(heatTransferCoefficient_ + hr)/rhoCp;
    }
    return trate;
}


void Foam::thermalModel::report
(
    const volScalarField& alpha,
    const volScalarField& T
) const
{
    // The energy of the dense phase, rho c_p sum(alpha T V) [J]
    const scalarField& V = mesh_.V();
    const scalarField a(min(max(alpha.primitiveField(), scalar(0)), scalar(1)));
    const scalar dense = gSum(a*V);
    Info<< "Temperature: min " << gMin(T.primitiveField())
        << " max " << gMax(T.primitiveField())
        << " mean (dense) " << setprecision(15)
        << gSum(a*T.primitiveField()*V)/max(dense, VSMALL)
        << setprecision(IOstream::defaultPrecision()) << endl;
}


void Foam::thermalModel::correct(const surfaceScalarField& alphaPhi)
{
    if (!active_)
    {
        return;
    }

    volScalarField& T = *TPtr_;
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);

    const tmp<volScalarField::Internal> tcapacity(capacity(alpha));

    // Conduction through the dense phase only: alpha_f kappa on the faces
    const surfaceScalarField kappaf
    (
        "kappaT",
        dimensionedScalar("kappa", dimViscosity, diffusivity())
       *faceFraction(alpha, "alphaMinT")
    );

    const tmp<volScalarField::Internal> trate(coolingRate(alpha, T));
    const volScalarField::Internal& rate = trate();

    const dimensionedScalar TambD("Tamb", dimTemperature, ambientTemperature_);

    fvScalarMatrix TEqn
    (
        tcapacity()*fvm::ddt(T)
      + fvm::div(alphaPhi, T, "div(phi,T)")
      - fvm::Sp(fvc::div(alphaPhi), T)
      - fvm::laplacian(kappaf, T)
     ==
      - fvm::Sp(rate, T)
      + rate*TambD
    );
    TEqn.relax();
    TEqn.solve();

    // Cells without dense phase keep their value (the air has no energy
    // equation of its own): resetting them to T_amb would cool the lava
    // that flows into them next
    T.correctBoundaryConditions();

    report(alpha, T);
}


// ************************************************************************* //
