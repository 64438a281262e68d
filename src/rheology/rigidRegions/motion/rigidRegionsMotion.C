/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The sums of the bodies and their rigid motion (rigidRegions.H, item 3;
    the sums: bodies/rigidRegionBody.H, the wall rule:
    wallContact/rigidWallContact.H), the fields that carry a body's
    rotation to the next step (rigidBody, rigidSpin), and the report.

\*---------------------------------------------------------------------------*/

#include "rigidRegions.H"
#include "rigidWallContact.H"
#include "cellSize.H"
#include "coulombFrictionFvPatchVectorField.H"
#include "fvc.H"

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


void Foam::rigidRegions::sumBodies(const volVectorField& U)
{
    const volScalarField& rho = fields_.rho;
    const volScalarField& p = fields_.p;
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


// ************************************************************************* //
