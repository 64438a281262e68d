// Rigid-body projection (thesis 2.5.2.2-2.5.2.5, docs/sand.md): after the
// rigid test found the bodies and their rigid motion
// (rheology.findRigidBodies(): cracks first, then the Mohr-Coulomb test),
// before the elastic strain update, which then stores no strain from the
// motion the projection discarded.
//
// 1. The faces of the bodies' cells carry their body's flux and are closed
//    (open = 0); 2. a velocity potential makes the flux divergence free in
//    the other cells again:
//        laplacian(open, pRigid) = div(phi) - div(phi_p),
//    the divergence step 1 added to what the pressure solve left (phi_p, at
//    its own tolerance: the right-hand side is exactly zero away from the
//    bodies, so the tolerance of the pRigid solve measures the projection);
//    pRigid is zero in the rigid cells, where p_rgh is fixed and in one cell
//    of every closed pocket; its solver is the entry 'pRigid' of
//    system/fvSolution (required with rigidity active: rigidRegions::read),
//    it starts from the last step's potential (createRheology.H) and stops
//    once it leaves no more divergence than the pressure solve did
//    (rigidRegions::potentialControls, docs/sand.md);
// 3. phi -= flux(pRigid), U -= reconstruct(flux(pRigid)), and rigid motion
//    in the bodies' cells.
if (rheology.rigidity().active() && rheology.rigidity().nBodies() > 0)
{
    const rigidRegions& rigidity = rheology.rigidity();

    const volScalarField divPressureSolve(fvc::div(phi));
    const scalar pressureDivergence =
        gSum(mag(divPressureSolve.primitiveField())*mesh.V());

    const surfaceScalarField open(rigidity.rigidFluxes(phi));

    volScalarField& pRigid = pRigidPtr.ref();

    fvScalarMatrix pRigidEqn
    (
        fvm::laplacian(open, pRigid) == fvc::div(phi) - divPressureSolve
    );
    rigidity.fixPotential(pRigidEqn);
    pRigidEqn.solve(rigidity.potentialControls(pRigidEqn, pressureDivergence));

    // The flux of the Laplacian as assembled, not of the solved matrix:
    // fixing a cell (setValues) zeroed its faces' coefficients in that
    // matrix, so its flux left out the faces between a fixed and an open
    // cell, whose equations held them (their divergence stayed), and on a
    // processor face only the fixed cell's side did so (the two sides'
    // fluxes differed and the dense phase's volume changed)
    const surfaceScalarField correction
    (
        fvScalarMatrix(fvm::laplacian(open, pRigid)).flux()
    );
    phi -= correction;
    U -= fvc::reconstruct(correction);
    rigidity.setRigidVelocity(U);
}
