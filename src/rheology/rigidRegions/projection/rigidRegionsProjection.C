/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    What the bodies supply to the projection step of the solver
    (rigidPlasticInterFoam/rigidProjection.H, docs/sand.md):

    1. every face of a rigid cell carries the flux of its body's motion,
           phi_f = (v + w x (x_f - x_c)) . S_f,
       and is closed to the correction (open = 0): rigid motion is
       divergence free, so the rigid cells keep their volume (two rigid
       cells sharing a face are in the same body);
    2. the solver's potential equation
           laplacian(open, pRigid) = div(phi) - div(phi_p)
       (phi_p the flux the pressure solve left) has pRigid fixed at zero
       in the rigid cells, where p_rgh is fixed (potentialTypes) and in one
       cell of every pocket of other cells closed all round (fixPotential);
       its solver is the entry 'pRigid' of fvSolution, which a case with
       rigidity active must have (checkPotentialSolver), solved until it
       leaves no more divergence than the pressure solve did
       (potentialControls);
    3. after phi -= flux(pRigid), U -= reconstruct(flux(pRigid)), the
       bodies' cells get their rigid velocity (setRigidVelocity).

\*---------------------------------------------------------------------------*/

#include "rigidRegions.H"
#include "coupledNeighbour.H"
#include "globalIndex.H"
#include "wallFvPatch.H"
#include "symmetryPlaneFvPatch.H"
#include "symmetryFvPatch.H"
#include "fvMatrices.H"
#include "fvc.H"
#include "zeroGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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


namespace
{

// The diagonal as the solver sees it: a cell open only through its boundary
// faces (a processor face, a face where the potential is fixed) has an
// equation too, but the matrix keeps those coefficients apart
// (internalCoeffs) until the solve. Taking diag alone, such cells were
// fixed and kept their divergence (on processor boundaries: in parallel only)
Foam::scalarField diagonalWithBoundaries(const Foam::fvScalarMatrix& eqn)
{
    Foam::scalarField diag(eqn.diag());
    const Foam::fvMesh& mesh = eqn.psi().mesh();
    forAll(eqn.internalCoeffs(), patchi)
    {
        const Foam::labelUList& cells = mesh.boundary()[patchi].faceCells();
        const Foam::scalarField& coeffs = eqn.internalCoeffs()[patchi];
        forAll(cells, i)
        {
            diag[cells[i]] += coeffs[i];
        }
    }
    return diag;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

Foam::vector Foam::rigidRegions::faceVelocity
(
    const label bodyA,
    const label bodyB,
    const point& x
) const
{
    // A face between two bodies (across a crack) moves with their mean:
    // the same flux from either side, in serial and across processors, so
    // the dense phase's volume is conserved when they separate (the owner's
    // body alone gave each processor its own flux on a processor face)
    if (bodyA >= 0 && bodyB >= 0 && bodyA != bodyB)
    {
        return 0.5*(bodies_[bodyA].velocityAt(x) + bodies_[bodyB].velocityAt(x));
    }
    return bodies_[bodyA >= 0 ? bodyA : bodyB].velocityAt(x);
}


Foam::tmp<Foam::surfaceScalarField>
Foam::rigidRegions::rigidFluxes(surfaceScalarField& phi) const
{
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();
    const vectorField& Cf = mesh_.Cf();
    const vectorField& Sf = mesh_.Sf();

    // The body of the cell across each coupled face
    const labelList neighbourBody(neighbourCellValues(mesh_, cellBody_));

    tmp<surfaceScalarField> topen
    (
        new surfaceScalarField
        (
            IOobject("rigidOpenFaces", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar("open", dimless, 1)
        )
    );
    surfaceScalarField& open = topen.ref();
    forAll(nei, facei)
    {
        const label bo = cellBody_[own[facei]], bn = cellBody_[nei[facei]];
        if (bo >= 0 || bn >= 0)
        {
            phi[facei] = faceVelocity(bo, bn, Cf[facei]) & Sf[facei];
            open[facei] = 0;
        }
    }
    surfaceScalarField::Boundary& phiBf = phi.boundaryFieldRef();
    surfaceScalarField::Boundary& openBf = open.boundaryFieldRef();
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& fp = mesh_.boundary()[patchi];
        // Walls keep their own flux (zero): the wall rule took the motion
        // into the wall out of the body's velocity (and symmetry planes: a
        // slip constraint, section 3 of docs/sand.md)
        const bool closed =
            isA<wallFvPatch>(fp)
         || isA<symmetryPlaneFvPatch>(fp)
         || isA<symmetryFvPatch>(fp);
        const vectorField& Cfp = fp.Cf();
        const vectorField& Sfp = fp.Sf();
        forAll(fp, i)
        {
            const label facei = fp.start() + i;
            const label bo = cellBody_[own[facei]];
            const label bn =
                fp.coupled() ? neighbourBody[facei - nInternal] : label(-1);
            if (bo >= 0 || bn >= 0)
            {
                if (fp.coupled() || !closed)
                {
                    phiBf[patchi][i] =
                        faceVelocity(bo, bn, Cfp[i]) & Sfp[i];
                }
                openBf[patchi][i] = 0;
            }
        }
    }
    return topen;
}


Foam::wordList Foam::rigidRegions::potentialTypes
(
    const volScalarField& p_rgh
)
{
    wordList types
    (
        p_rgh.boundaryField().size(),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(p_rgh.boundaryField(), patchi)
    {
        if (p_rgh.boundaryField()[patchi].fixesValue())
        {
            types[patchi] = fixedValueFvPatchScalarField::typeName;
        }
    }
    return types;
}


void Foam::rigidRegions::fixPotential(fvScalarMatrix& eqn) const
{
    const volScalarField& pRigid = eqn.psi();

    // Regions of other cells with a face where the potential is fixed
    boolList anchored(nRegions_, false);
    forAll(pRigid.boundaryField(), patchi)
    {
        if (pRigid.boundaryField()[patchi].fixesValue())
        {
            for (const label celli : mesh_.boundary()[patchi].faceCells())
            {
                anchored[cellRegion_[celli]] = true;
            }
        }
    }
    Pstream::listCombineGather(anchored, orEqOp<bool>());
    Pstream::listCombineScatter(anchored);

    // The lowest global cell of each region: the same choice in parallel
    const globalIndex globalCells(mesh_.nCells());
    labelList firstCell(nRegions_, labelMax);
    forAll(cellBody_, celli)
    {
        if (cellBody_[celli] < 0)
        {
            label& first = firstCell[cellRegion_[celli]];
            first = min(first, globalCells.toGlobal(celli));
        }
    }
    Pstream::listCombineGather(firstCell, minEqOp<label>());
    Pstream::listCombineScatter(firstCell);

    // A cell with no open face (every rigid cell) has no equation: it gets
    // a diagonal of the Laplacian's sign, a millionth of what its faces
    // would give it open. Not 1: multigrid sums the fine diagonals into its
    // coarse cells, and a rigid cell's made-up diagonal of the size of a
    // real one pins the coarse corrections of the open cells next to it
    // (GAMG then stalled at its iteration limit, residual 1e-2, while PCG
    // converged in 80 iterations on the same system)
    const scalarField openDiag
    (
        fvc::surfaceSum(mesh_.magSf()*mesh_.deltaCoeffs())().primitiveField()
    );
    scalarField& diag = eqn.diag();
    const scalarField fullDiag(diagonalWithBoundaries(eqn));

    labelList fixedCells(mesh_.nCells());
    label nFixed = 0;
    forAll(cellBody_, celli)
    {
        const label regioni = cellRegion_[celli];
        const bool pocketAnchor =
            cellBody_[celli] < 0
         && !anchored[regioni]
         && globalCells.toGlobal(celli) == firstCell[regioni];

        if (cellBody_[celli] >= 0 || pocketAnchor || fullDiag[celli] == 0)
        {
            fixedCells[nFixed++] = celli;
            if (diag[celli] == 0)
            {
                diag[celli] = -1e-6*openDiag[celli];
            }
        }
    }
    fixedCells.setSize(nFixed);
    eqn.setValues(fixedCells, scalarField(nFixed, Zero));
}


Foam::dictionary Foam::rigidRegions::potentialControls
(
    const fvScalarMatrix& eqn,
    const scalar pressureDivergence
) const
{
    // The divergence the solve may leave, sum|b - A x|: no more than the
    // pressure solve left of its own (reducing it further buys nothing the
    // flux keeps: the flux then still has the pressure solve's error, and
    // the potential solve, with p_rghFinal's tolerance, cost as much as
    // the pressure solve itself, docs/scaling.md), nor more than
    // maxPotentialRelTol of the divergence the rigid fluxes added, sum|b|.
    // OpenFOAM's residuals are both normalised by the same factor, so the
    // relTol that stops there is that over what the start leaves: the last
    // step's potential, which leaves less than zero does once the bodies
    // move steadily
    dictionary controls(mesh_.solverDict("pRigid"));
    const scalar rigidDivergence = gSum(mag(eqn.source()));
    if (rigidDivergence > 0)
    {
        const scalar target =
            min
            (
                max
                (
                    controls.lookupOrDefault<scalar>("relTol", 0)
                   *rigidDivergence,
                    pressureDivergence
                ),
                maxPotentialRelTol*rigidDivergence
            );
        const scalar startResidual = gSum(mag(eqn.residual()));
        controls.set
        (
            "relTol",
            startResidual > target ? target/startResidual : scalar(1)
        );
    }
    return controls;
}


void Foam::rigidRegions::setRigidVelocity(volVectorField& U) const
{
    const vectorField& C = mesh_.C();
    forAll(cellBody_, celli)
    {
        const label bi = cellBody_[celli];
        if (bi >= 0)
        {
            U[celli] = bodies_[bi].velocityAt(C[celli]);
        }
    }
    U.correctBoundaryConditions();
}

// ************************************************************************* //
