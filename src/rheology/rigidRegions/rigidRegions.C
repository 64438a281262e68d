/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidRegions.H"
#include "rigidWallContact.H"
#include "startTimeField.H"
#include "cellSize.H"
#include "coulombFrictionFvPatchVectorField.H"
#include "fvc.H"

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
    rigid_(uniformField("rigid", mesh, dimensionedScalar(dimless, Zero))),
    rigidBody_
    (
        readIfPresent("rigidBody", mesh, dimensionedScalar("rigidBody", dimless, -1))
    ),
    spin_
    (
        readIfPresent("rigidSpin", mesh, dimensionedVector(dimless/dimTime, Zero))
    ),
    bodies_(),
    cellBody_(),
    cellRegion_(),
    nRegions_(0),
    testStress_
    (
        uniformField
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

Foam::tmp<Foam::volVectorField>
Foam::rigidRegions::freeVelocity(const volVectorField& U) const
{
    // A body gets its Coulomb friction as a whole, per contact face
    // (applyWallRule), so that it sticks as a whole where its friction can
    // hold it
    tmp<volVectorField> tUfree(new volVectorField("Ufree", U));
    volVectorField& Ufree = tUfree.ref();
    forAll(Ufree.boundaryField(), patchi)
    {
        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        if (isA<coulombFrictionFvPatchVectorField>(Up))
        {
            const vectorField& du =
                refCast<const coulombFrictionFvPatchVectorField>(Up)
               .velocityChange();
            const labelUList& faceCells = Up.patch().faceCells();
            forAll(faceCells, i)
            {
                if (cellBody_[faceCells[i]] >= 0)
                {
                    Ufree[faceCells[i]] -= du[i];
                }
            }
        }
    }
    return tUfree;
}


Foam::tmp<Foam::vectorField>
Foam::rigidRegions::cellSpin(const volVectorField& U) const
{
    // Each cell is a body of its own shape, not a point, with its own spin
    // s in the angular momentum, so that no body is singular (one cell, one
    // row of cells) and the projection keeps the angular momentum of the
    // cells. The spin of a cell that was rigid at the last step is its
    // body's rotation then (rigidSpin): the momentum equation puts no
    // couple on a cell, so nothing else changed it; half the curl of U
    // there would see the air next to the body's surface cells (measured: a
    // 5 x 4 x 3 cell block tumbling in air lost 15 % of its angular
    // momentum in 10 steps). Other cells: curl(U)/2, the local rotation of
    // the flow.
    const volVectorField curlSpin(0.5*fvc::curl(U));
    const scalarField& wasRigid = rigidBody_.primitiveField();
    const vectorField& lastSpin = spin_.primitiveField();
    tmp<vectorField> tspin(new vectorField(curlSpin.primitiveField()));
    vectorField& spin = tspin.ref();
    forAll(spin, celli)
    {
        if (wasRigid[celli] > -0.5)
        {
            spin[celli] = lastSpin[celli];
        }
    }
    return tspin;
}


void Foam::rigidRegions::sumBodies
(
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& p
)
{
    const rigidBodyCells cells(mesh_, cellBody_);

    // Mass, centre and momentum first: the moments need the centre
    cells.sumFirstMoments(U, rho, bodies_);

    // Angular momentum and inertia about the centre, wall contacts: local
    // sums, reduced together
    List<body> local(bodies_.size());
    cells.sumSecondMoments(U, rho, cellSpin(U), bodies_, local);
    cells.sumWallContacts(U, p, local);
    reduceBodySums(local);
    mergeSlipNormals(local);

    forAll(bodies_, bi)
    {
        body& b = bodies_[bi];
        const body& l = local[bi];
        b.angularMomentum = l.angularMomentum;
        b.inertia = l.inertia;
        b.stickFaces = l.stickFaces;
        b.slipArea = l.slipArea;
        b.slipNormals = l.slipNormals;
        b.frictionForce = l.frictionForce;
        b.contactArea = l.contactArea;
        b.frictionArea = l.frictionArea;
        b.slipFaces = l.slipFaces;
    }
}


void Foam::rigidRegions::solveBodies()
{
    const vector emptyDir(emptyDirection(mesh_));
    const scalar deltaT = mesh_.time().deltaTValue();
    for (body& b : bodies_)
    {
        solveMotion(emptyDir, b);
        applyWallRule(deltaT, b);
    }
}


void Foam::rigidRegions::storeBodyFields()
{
    scalarField& id = rigidBody_.primitiveFieldRef();
    vectorField& spin = spin_.primitiveFieldRef();
    forAll(cellBody_, celli)
    {
        const label bi = cellBody_[celli];
        id[celli] = bi;
        spin[celli] = bi >= 0 ? bodies_[bi].omega : Zero;
    }
    rigidBody_.correctBoundaryConditions();
    spin_.correctBoundaryConditions();
}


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


void Foam::rigidRegions::checkPotentialSolver() const
{
    const dictionary& solvers = mesh_.solutionDict().subDict("solvers");
    if (!solvers.found("pRigid"))
    {
        FatalIOErrorInFunction(solvers)
            << "With 'rigidity { active true; }' the potential of the"
            << " rigid-body projection needs its solver entry 'pRigid' in"
            << " 'solvers' of "
            << static_cast<const fvSolution&>(mesh_).objectPath()
            << " (e.g. the settings of p_rghFinal: pRigid { $p_rghFinal; })"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::rigidRegions::keywords()
{
    return {"active", "stress", "report", "surfaceAlpha"};
}


void Foam::rigidRegions::read(const dictionary& dict)
{
    active_ = dict.get<Switch>("active");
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


Foam::tmp<Foam::volSymmTensorField> Foam::rigidRegions::strainRateStress
(
    const volVectorField& U,
    const volScalarField& rho
) const
{
    const scalarField dx(cellSize(mesh_));
    const scalar deltaT = mesh_.time().deltaTValue();

    tmp<volSymmTensorField> ttau
    (
        new volSymmTensorField
        (
            IOobject("strainRateStress", mesh_.time().timeName(), mesh_),
            symm(fvc::grad(U))
        )
    );
    volSymmTensorField& tau = ttau.ref();
    tau.dimensions().reset(dimPressure);
    forAll(tau, celli)
    {
        tau[celli] *= rho[celli]*sqr(dx[celli])/deltaT;
    }
    // The boundary values are not used
    tau.boundaryFieldRef() = symmTensor::zero;
    return ttau;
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
