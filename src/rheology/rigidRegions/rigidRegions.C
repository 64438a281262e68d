/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidRegions.H"
#include "strainRateStress.H"
#include "profiling.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::rigidRegions::setTestStress(const volSymmTensorField& tau)
{
    // Only the dense cells are tested, and sampled by the surface cracks
    const volScalarField& alpha = fields_.alpha;
    symmTensorField& s = testStress_.primitiveFieldRef();
    forAll(s, celli)
    {
        s[celli] = alpha[celli] > 0.5 ? tau[celli] : symmTensor::zero;
    }
    testStress_.correctBoundaryConditions();
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::rigidRegions::divStress(volVectorField& U) const
{
    return tmp<fvVectorMatrix>(new fvVectorMatrix(U, dimForce));
}


Foam::tmp<Foam::volSymmTensorField> Foam::rigidRegions::stress() const
{
    return strainRateStress
    (
        fields_.U, fields_.rho.primitiveField(), mesh_.time().deltaTValue()
    );
}


void Foam::rigidRegions::correct()
{
    // (each step named for OpenFOAM's profiling: bench/solver/scaling)
    {
        addProfiling(yieldTest, "rigidity.yieldTest");
        markRigidCells();
    }

    label nBodies = 0;
    {
        addProfiling(floodFill, "rigidity.floodFill");
        cellBody_ = findBodies(nBodies);
    }

    // The bodies' momentum without the wall friction the momentum equation
    // gave their wall cells: a body gets its Coulomb friction as a whole
    addProfiling(bodyMotion, "rigidity.bodies");
    bodies_.setSize(nBodies);
    sumBodies(freeVelocity(fields_.U));
    solveBodies();
    storeBodyFields();
    report();
}


// ************************************************************************* //
