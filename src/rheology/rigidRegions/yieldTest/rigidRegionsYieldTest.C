/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The rigid cells and the bodies they form (rigidRegions.H, items 1 and 2):
    the Mohr-Coulomb test in the dense cells, the surface cells next to a
    cell that holds, and the connected components of the rigid cells
    (OpenFOAM's regionSplit, global across processors), with the crack
    faces closed.

\*---------------------------------------------------------------------------*/

#include "rigidRegions.H"
#include "coupledNeighbour.H"
#include "regionSplit.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rigidRegions::markRigidCells()
{
    const volScalarField& alpha = fields_.alpha;
    const volScalarField& p = fields_.p;
    const symmTensorField& tau = testStress_.primitiveField();
    const equivalentStress& measure = criterion_.measure();
    scalarField& rigid = rigid_.primitiveFieldRef();

    // The Mohr-Coulomb test in the dense cells
    boolList holds(rigid.size(), false);
    forAll(rigid, celli)
    {
        holds[celli] =
            alpha[celli] > 0.5
         && measure.value(tau[celli])
          < criterion_.yieldStress(celli, p[celli]);
        rigid[celli] = holds[celli] ? 1 : 0;
    }

    // Partly filled surface cells (surfaceAlpha < alpha <= 0.5) next to a
    // cell that holds move with it: the surface layer of a body is part of
    // the body and is not dragged along by the air
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();
    auto surfaceCell = [&](label celli)
    {
        return alpha[celli] > surfaceAlpha_ && alpha[celli] <= 0.5;
    };
    forAll(nei, facei)
    {
        const label o = own[facei], n = nei[facei];
        if (holds[o] && surfaceCell(n)) rigid[n] = 1;
        if (holds[n] && surfaceCell(o)) rigid[o] = 1;
    }
    const boolList neighbourHolds(neighbourCellValues(mesh_, holds));
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (!pp.coupled())
        {
            continue;
        }
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            if (neighbourHolds[facei - nInternal] && surfaceCell(own[facei]))
            {
                rigid[own[facei]] = 1;
            }
        }
    }

    rigid_.correctBoundaryConditions();
}


Foam::boolList Foam::rigidRegions::blockedFaces() const
{
    const scalarField& rigid = rigid_.primitiveField();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();

    // Rigid state of the cells across coupled (processor, cyclic) faces
    boolList isRigid(rigid.size());
    forAll(rigid, celli)
    {
        isRigid[celli] = rigid[celli] > 0.5;
    }
    const boolList neighbourRigid(neighbourCellValues(mesh_, isRigid));

    // Faces between a rigid and a non-rigid cell separate regions, so that
    // the non-rigid cells join into few large regions
    boolList blocked(mesh_.nFaces(), false);
    forAll(nei, facei)
    {
        blocked[facei] = isRigid[own[facei]] != isRigid[nei[facei]];
    }
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (!pp.coupled())
        {
            continue;
        }
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            blocked[facei] =
                isRigid[own[facei]] != neighbourRigid[facei - nInternal];
        }
    }

    return blocked;
}


Foam::labelList Foam::rigidRegions::findBodies(label& nBodies)
{
    const scalarField& rigid = rigid_.primitiveField();
    const labelUList& own = mesh_.faceOwner();

    // Cracks separate the material on their two sides; cracksSplit: one
    // runs between two other cells
    boolList blocked(blockedFaces());
    bool cracksSplit = false;
    if (crackFaces_)
    {
        forAll(blocked, facei)
        {
            if ((*crackFaces_)[facei] && !blocked[facei])
            {
                blocked[facei] = true;
                cracksSplit = cracksSplit || rigid[own[facei]] < 0.5;
            }
        }
    }
    reduce(cracksSplit, orOp<bool>());
    const regionSplit regions(mesh_, blocked);

    // Regions holding rigid cells, compacted in region order
    boolList rigidRegion(regions.nRegions(), false);
    forAll(rigid, celli)
    {
        if (rigid[celli] > 0.5)
        {
            rigidRegion[regions[celli]] = true;
        }
    }
    Pstream::listCombineGather(rigidRegion, orEqOp<bool>());
    Pstream::listCombineScatter(rigidRegion);

    labelList regionBody(regions.nRegions(), -1);
    nBodies = 0;
    forAll(rigidRegion, regioni)
    {
        if (rigidRegion[regioni])
        {
            regionBody[regioni] = nBodies++;
        }
    }

    labelList cellBody(mesh_.nCells(), -1);
    forAll(rigid, celli)
    {
        if (rigid[celli] > 0.5)
        {
            cellBody[celli] = regionBody[regions[celli]];
        }
    }

    // The regions of the potential equation (fixPotential): a crack face
    // between two other cells is open to the potential, so its pockets are
    // split without the cracks (with them, every side of a crack was a
    // pocket of its own, and its anchor cell kept the divergence that the
    // crack's faces carried)
    if (cracksSplit)
    {
        const regionSplit potentialRegions(mesh_, blockedFaces());
        cellRegion_ = potentialRegions;
        nRegions_ = potentialRegions.nRegions();
    }
    else
    {
        cellRegion_ = regions;
        nRegions_ = regions.nRegions();
    }
    return cellBody;
}

// ************************************************************************* //
