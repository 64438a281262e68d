/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidRegions.H"
#include "startTimeField.H"
#include "rheologyModel.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::Enum<Foam::rigidRegions::stressSource>
Foam::rigidRegions::stressSourceNames
({
    { stressSource::strainRate, "strainRate" },
    { stressSource::elastic, "elastic" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidRegions::rigidRegions
(
    const fvMesh& mesh,
    const mohrCoulomb& criterion,
    const word& alphaName,
    const dictionary& dict
)
:
    mesh_(mesh),
    criterion_(criterion),
    alphaName_(alphaName),
    active_(false),
    stress_(stressSource::strainRate),
    report_(false),
    surfaceAlpha_(0.01),
    rigid_(startTimeField("rigid", mesh, dimensionedScalar(dimless, Zero))),
    rigidBody_
    (
        startTimeField
        (
            "rigidBody", mesh, dimensionedScalar("rigidBody", dimless, -1), true
        )
    ),
    spin_
    (
        startTimeField
        (
            "rigidSpin", mesh, dimensionedVector(dimless/dimTime, Zero), true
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
            "rigidityStress",
            mesh,
            dimensionedSymmTensor(dimPressure, Zero)
        )
    ),
    crackFaces_(nullptr)
{
    read(dict);
    mesh.setFluxRequired("pRigid");
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rigidRegions::report() const
{
    label nRigid = 0;
    for (const label bi : cellBody_)
    {
        if (bi >= 0) ++nRigid;
    }
    reduce(nRigid, sumOp<label>());
    Info<< "Rigid regions: " << nRigid << " rigid cells in "
        << bodies_.size() << " bodies" << endl;

    if (!report_)
    {
        return;
    }
    forAll(bodies_, bi)
    {
        const body& b = bodies_[bi];
        Info<< "    body " << bi << ": cells " << label(b.nCells)
            << " mass " << b.mass << " centre " << b.centre
            << " momentum " << b.momentum
            << " projected " << b.mass*b.velocity
            << " angularMomentum " << b.angularMomentum
            << " projected " << (b.inertia & b.omega)
            << " velocity " << b.velocity << " omega " << b.omega
            << " stick " << label(b.stickFaces)
            << " slip " << label(b.slipFaces)
            << " friction " << b.frictionForce
            << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::rigidRegions::keywords()
{
    return {"active", "stress", "report", "surfaceAlpha"};
}


void Foam::rigidRegions::read(const dictionary& dict)
{
    active_ = rheologyModel::readActive(dict);
    stress_ = stressSourceNames.getOrDefault("stress", dict, stressSource::strainRate);
    report_ = dict.getOrDefault<Switch>("report", false);
    surfaceAlpha_ = dict.getOrDefault<scalar>("surfaceAlpha", 0.01);
    const IOobject::writeOption w = active_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
    rigid_.writeOpt() = w;
    rigidBody_.writeOpt() = w;
    spin_.writeOpt() = w;
    testStress_.writeOpt() = w;
    if (active_)
    {
        checkPotentialSolver();
    }
}


void Foam::rigidRegions::correct
(
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& p,
    const volSymmTensorField& tau
)
{
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>(alphaName_);

    markRigidCells(alpha, p, tau);

    // The test stress in the dense cells, for the surface cracks to sample
    symmTensorField& s = testStress_.primitiveFieldRef();
    forAll(s, celli)
    {
        s[celli] = alpha[celli] > 0.5 ? tau[celli] : symmTensor::zero;
    }
    testStress_.correctBoundaryConditions();

    label nBodies = 0;
    cellBody_ = findBodies(nBodies);

    // The bodies' momentum without the wall friction the momentum equation
    // gave their wall cells: a body gets its Coulomb friction as a whole
    bodies_.setSize(nBodies);
    sumBodies(freeVelocity(U), rho, p);
    solveBodies();
    storeBodyFields();
    report();
}

// ************************************************************************* //
