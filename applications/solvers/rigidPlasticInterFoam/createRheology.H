// The rheology of the dense phase (constant/rheologyProperties): after
// createAlphaFluxes.H, whose MULES flux alphaPhi10 the temperature moves with
Info<< "Reading rheologyProperties\n" << endl;
rigidPlasticRheology rheology
(
    mesh,
    wordList({mixture.phase1Name(), mixture.phase2Name()}),
    alphaPhi10
);

// The rigid projection's velocity potential (rigidProjection.H): kept from
// step to step as the start of the next solve, and written with the fields
// so that a restart starts from it too (its patch types always follow
// p_rgh's, rigidRegions::potentialTypes)
autoPtr<volScalarField> pRigidPtr;
if (rheology.rigidity().active())
{
    IOobject pRigidIO
    (
        "pRigid",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );
    const bool stored = pRigidIO.typeHeaderOk<volScalarField>(true);
    pRigidIO.readOpt() = IOobject::NO_READ;
    pRigidPtr.reset
    (
        new volScalarField
        (
            pRigidIO,
            mesh,
            dimensionedScalar(dimArea/dimTime, Zero),
            rigidRegions::potentialTypes(p_rgh)
        )
    );
    if (stored)
    {
        pRigidIO.readOpt() = IOobject::MUST_READ;
        pRigidIO.writeOpt() = IOobject::NO_WRITE;
        const volScalarField start(pRigidIO, mesh);
        pRigidPtr->primitiveFieldRef() = start.primitiveField();
        pRigidPtr->correctBoundaryConditions();
    }
}
