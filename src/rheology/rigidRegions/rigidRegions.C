#include "rigidRegions.H"
#include "rheologyModel.H"
#include "symmetricEigen.H"
#include "cellSize.H"
#include "regionSplit.H"
#include "syncTools.H"
#include "globalIndex.H"
#include "wallFvPatch.H"
#include "symmetryPlaneFvPatch.H"
#include "symmetryFvPatch.H"
#include "slipFvPatchFields.H"
#include "partialSlipFvPatchFields.H"
#include "coulombFrictionFvPatchVectorField.H"
#include "fvc.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::Enum<Foam::rigidRegions::stressSource>
Foam::rigidRegions::stressSourceNames
({
    { stressSource::strainRate, "strainRate" },
    { stressSource::elastic, "elastic" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Sum two bodies' accumulated quantities (for the parallel reduction)
struct sumBodyOp
{
    void operator()(Foam::rigidRegions::body& a, const Foam::rigidRegions::body& b) const
    {
        a.mass += b.mass;
        a.centre += b.centre;
        a.momentum += b.momentum;
        a.angularMomentum += b.angularMomentum;
        a.inertia += b.inertia;
        a.nCells += b.nCells;
        a.stickFaces += b.stickFaces;
        a.slipArea += b.slipArea;
        a.frictionForce += b.frictionForce;
        a.contactArea += b.contactArea;
        a.frictionArea += b.frictionArea;
        a.slipFaces += b.slipFaces;
    }
};


//- Reduce a list of bodies over all processors
void reduceBodies(Foam::List<Foam::rigidRegions::body>& bodies)
{
    using namespace Foam;
    if (!Pstream::parRun())
    {
        return;
    }
    // Pack into a scalar list: 1 + 3 + 3 + 3 + 6 + 1 + 1 + 3 + 1 + 1 + 1 + 1
    const label n = 25;
    scalarList buf(n*bodies.size(), Zero);
    forAll(bodies, bi)
    {
        const rigidRegions::body& b = bodies[bi];
        scalar* q = &buf[n*bi];
        label k = 0;
        q[k++] = b.mass;
        for (direction d = 0; d < 3; ++d) q[k++] = b.centre[d];
        for (direction d = 0; d < 3; ++d) q[k++] = b.momentum[d];
        for (direction d = 0; d < 3; ++d) q[k++] = b.angularMomentum[d];
        for (direction d = 0; d < 6; ++d) q[k++] = b.inertia[d];
        q[k++] = b.nCells;
        q[k++] = b.stickFaces;
        for (direction d = 0; d < 3; ++d) q[k++] = b.slipArea[d];
        q[k++] = b.frictionForce;
        q[k++] = b.contactArea;
        q[k++] = b.frictionArea;
        q[k++] = b.slipFaces;
    }
    Pstream::listCombineGather(buf, plusEqOp<scalar>());
    Pstream::listCombineScatter(buf);
    forAll(bodies, bi)
    {
        rigidRegions::body& b = bodies[bi];
        const scalar* q = &buf[n*bi];
        label k = 0;
        b.mass = q[k++];
        for (direction d = 0; d < 3; ++d) b.centre[d] = q[k++];
        for (direction d = 0; d < 3; ++d) b.momentum[d] = q[k++];
        for (direction d = 0; d < 3; ++d) b.angularMomentum[d] = q[k++];
        for (direction d = 0; d < 6; ++d) b.inertia[d] = q[k++];
        b.nCells = label(q[k++] + 0.5);
        b.stickFaces = label(q[k++] + 0.5);
        for (direction d = 0; d < 3; ++d) b.slipArea[d] = q[k++];
        b.frictionForce = q[k++];
        b.contactArea = q[k++];
        b.frictionArea = q[k++];
        b.slipFaces = label(q[k++] + 0.5);
    }
}


//- A field of the start time if it was written there (a restart), else
//  uniform value
template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>>
readIfPresent(const Foam::word& name, const Foam::fvMesh& mesh, const Foam::dimensioned<Type>& value)
{
    using namespace Foam;
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    IOobject io(name, mesh.time().timeName(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE);
    if (io.typeHeaderOk<fieldType>(true))
    {
        return tmp<fieldType>::New(io, mesh);
    }
    io.readOpt() = IOobject::NO_READ;
    return tmp<fieldType>::New(io, mesh, value);
}


//- Add the unit normal n to a list of distinct normals
void appendNormal(Foam::List<Foam::vector>& normals, const Foam::vector& n)
{
    for (const Foam::vector& m : normals)
    {
        if ((m & n) > 1 - 1e-10)
        {
            return;
        }
    }
    normals.append(n);
}


//- Merge the normal lists of two processors
struct mergeNormalsOp
{
    void operator()(Foam::List<Foam::vector>& a, const Foam::List<Foam::vector>& b) const
    {
        for (const Foam::vector& n : b)
        {
            appendNormal(a, n);
        }
    }
};


//- The velocity nearest to v with v.n_k <= 0 for every unit normal n_k:
//  v - sum lambda_k n_k, lambda_k >= 0 (Hildreth's coordinate ascent on
//  the dual; one sweep for orthogonal normals). lambda: the velocity each
//  wall takes away
Foam::vector unilateral
(
    const Foam::vector& v,
    const Foam::List<Foam::vector>& normals,
    Foam::scalarList& lambda
)
{
    using namespace Foam;
    lambda.setSize(normals.size());
    lambda = 0;
    vector u(v);
    const scalar tolerance = 1e-15*(mag(v) + VSMALL);
    for (label sweep = 0; sweep < 1000; ++sweep)
    {
        scalar change = 0;
        forAll(normals, k)
        {
            const scalar l = max(lambda[k] + (u & normals[k]), scalar(0));
            u -= (l - lambda[k])*normals[k];
            change = max(change, mag(l - lambda[k]));
            lambda[k] = l;
        }
        if (change <= tolerance)
        {
            break;
        }
    }
    return u;
}


//- w with I w = L on the directions where I is not singular
Foam::vector solveAngular(const Foam::symmTensor& I, const Foam::vector& L)
{
    using namespace Foam;
    const scalar scale = mag(tr(I));
    if (scale < VSMALL)
    {
        return Zero;
    }
    vector lambda;
    tensor axes;
    symmetricEigen(I, lambda, axes);
    vector w(Zero);
    for (direction k = 0; k < 3; ++k)
    {
        if (lambda[k] > 1e-10*scale)
        {
            const vector e(axes.row(k));
            w += ((e & L)/lambda[k])*e;
        }
    }
    return w;
}

} // End anonymous namespace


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
    rigid_
    (
        IOobject
        (
            "rigid",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero)
    ),
    rigidBody_
    (
        readIfPresent("rigidBody", mesh, dimensionedScalar("rigidBody", dimless, -1))
    ),
    spin_
    (
        readIfPresent("rigidSpin", mesh, dimensionedVector(dimless/dimTime, Zero))
    ),
    bodies_(),
    testStress_
    (
        IOobject
        (
            "rigidityStress",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedSymmTensor(dimPressure, Zero)
    ),
    crackFaces_(nullptr)
{
    read(dict);
    mesh.setFluxRequired("pRigid");
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rigidRegions::markRigidCells
(
    const volScalarField& alpha,
    const volScalarField& p,
    const volSymmTensorField& tau
)
{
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
    boolList neighbourHolds(mesh_.nBoundaryFaces(), false);
    for (label facei = nInternal; facei < mesh_.nFaces(); ++facei)
    {
        neighbourHolds[facei - nInternal] = holds[own[facei]];
    }
    syncTools::swapBoundaryFaceList(mesh_, neighbourHolds);
    forAll(mesh_.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                const label facei = pp.start() + i;
                if (neighbourHolds[facei - nInternal] && surfaceCell(own[facei]))
                {
                    rigid[own[facei]] = 1;
                }
            }
        }
    }

    rigid_.correctBoundaryConditions();
}


Foam::labelList Foam::rigidRegions::findBodies
(
    label& nBodies,
    labelList& cellRegion,
    label& nRegions
) const
{
    const scalarField& rigid = rigid_.primitiveField();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();

    // Rigid state of the cells across coupled (processor, cyclic) faces
    const label nBoundaryFaces = mesh_.nBoundaryFaces();
    boolList neighbourRigid(nBoundaryFaces, false);
    for (label facei = mesh_.nInternalFaces(); facei < mesh_.nFaces(); ++facei)
    {
        neighbourRigid[facei - mesh_.nInternalFaces()] = rigid[own[facei]] > 0.5;
    }
    syncTools::swapBoundaryFaceList(mesh_, neighbourRigid);

    // Faces between a rigid and a non-rigid cell separate regions, so that
    // the non-rigid cells join into few large regions
    boolList blockedFace(mesh_.nFaces(), false);
    forAll(nei, facei)
    {
        blockedFace[facei] = (rigid[own[facei]] > 0.5) != (rigid[nei[facei]] > 0.5);
    }
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                const label facei = pp.start() + i;
                blockedFace[facei] =
                    (rigid[own[facei]] > 0.5)
                 != neighbourRigid[facei - mesh_.nInternalFaces()];
            }
        }
    }

    // Cracks separate the material on their two sides
    if (crackFaces_)
    {
        forAll(blockedFace, facei)
        {
            blockedFace[facei] = blockedFace[facei] || (*crackFaces_)[facei];
        }
    }

    const regionSplit regions(mesh_, blockedFace);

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
    cellRegion = regions;
    nRegions = regions.nRegions();
    return cellBody;
}


void Foam::rigidRegions::sumBodies
(
    const labelList& cellBody,
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& p
)
{
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();

    // Mass and centre of mass
    forAll(cellBody, celli)
    {
        const label bi = cellBody[celli];
        if (bi >= 0)
        {
            const scalar m = rho[celli]*V[celli];
            body& b = bodies_[bi];
            b.mass += m;
            b.centre += m*C[celli];
            b.momentum += m*U[celli];
            b.nCells += 1;
        }
    }
    {
        // Reduce mass, centre and momentum first: the moments need the centre
        List<body> firstMoments(bodies_);
        reduceBodies(firstMoments);
        forAll(bodies_, bi)
        {
            body& b = bodies_[bi];
            b = body();
            b.mass = firstMoments[bi].mass;
            b.centre = firstMoments[bi].centre/max(firstMoments[bi].mass, VSMALL);
            b.momentum = firstMoments[bi].momentum;
            b.nCells = firstMoments[bi].nCells;
        }
    }

    // Angular momentum and inertia about the centre, wall contacts: local
    // sums, reduced below. Each cell is a body of its own shape, not a
    // point: its own inertia rho (tr(J) Id - J) from the second moment J of
    // its volume about its centre (cellSecondMoment; m dx^2/6 per axis for a
    // cube of side dx), and its own spin s in the angular momentum, so that
    // no body is singular (one cell, one row of cells) and the projection
    // keeps the angular momentum of the cells. The spin of a cell that was
    // rigid at the last step is its body's rotation then (rigidSpin): the
    // momentum equation puts no couple on a cell, so nothing else changed
    // it; half the curl of U there would see the air next to the body's
    // surface cells (measured: a 5 x 4 x 3 cell block tumbling in air lost
    // 15 % of its angular momentum in 10 steps). Other cells: curl(U)/2,
    // the local rotation of the flow.
    const volVectorField curlSpin(0.5*fvc::curl(U));
    const scalarField& wasRigid = rigidBody_.primitiveField();
    const vectorField& lastSpin = spin_.primitiveField();
    vectorField spin(curlSpin.primitiveField());
    forAll(spin, celli)
    {
        if (wasRigid[celli] > -0.5)
        {
            spin[celli] = lastSpin[celli];
        }
    }
    List<body> local(bodies_.size());
    forAll(cellBody, celli)
    {
        const label bi = cellBody[celli];
        if (bi >= 0)
        {
            const scalar m = rho[celli]*V[celli];
            const symmTensor J(rho[celli]*cellSecondMoment(mesh_, celli));
            const symmTensor cellInertia(tr(J)*symmTensor::I - J);
            const vector r(C[celli] - bodies_[bi].centre);
            local[bi].angularMomentum +=
                m*(r ^ U[celli]) + (cellInertia & spin[celli]);
            local[bi].inertia +=
                m*(magSqr(r)*symmTensor::I - sqr(r)) + cellInertia;
        }
    }

    const fvPatchList& patches = mesh_.boundary();
    forAll(patches, patchi)
    {
        // A symmetry plane is a slip constraint for a body, as a slip wall
        const bool symmetry =
            isA<symmetryPlaneFvPatch>(patches[patchi])
         || isA<symmetryFvPatch>(patches[patchi]);
        if (!isA<wallFvPatch>(patches[patchi]) && !symmetry)
        {
            continue;
        }
        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        const bool slipping =
            symmetry
         || isA<slipFvPatchVectorField>(Up)
         || isA<partialSlipFvPatchVectorField>(Up);
        const coulombFrictionFvPatchVectorField* coulombPtr =
            isA<coulombFrictionFvPatchVectorField>(Up)
          ? &refCast<const coulombFrictionFvPatchVectorField>(Up)
          : nullptr;

        const labelUList& faceCells = patches[patchi].faceCells();
        const vectorField& Sf = patches[patchi].Sf();
        const scalarField& pp = p.boundaryField()[patchi];
        forAll(faceCells, i)
        {
            const label bi = cellBody[faceCells[i]];
            if (bi < 0)
            {
                continue;
            }
            if (coulombPtr || slipping)
            {
                const scalar muW =
                    coulombPtr ? coulombPtr->frictionCoefficient() : 0;
                local[bi].slipArea += Sf[i];
                appendNormal(local[bi].slipNormals, Sf[i]/mag(Sf[i]));
                local[bi].frictionForce += muW*max(pp[i], scalar(0))*mag(Sf[i]);
                local[bi].contactArea += mag(Sf[i]);
                local[bi].frictionArea += muW*mag(Sf[i]);
                local[bi].slipFaces += 1;
            }
            else
            {
                local[bi].stickFaces += 1;
            }
        }
    }
    reduceBodies(local);
    {
        List<List<vector>> normals(local.size());
        forAll(local, bi)
        {
            normals[bi] = local[bi].slipNormals;
        }
        Pstream::listCombineGather(normals, mergeNormalsOp());
        Pstream::listCombineScatter(normals);
        forAll(local, bi)
        {
            // The same order on every processor count
            std::sort
            (
                normals[bi].begin(),
                normals[bi].end(),
                [](const vector& a, const vector& b)
                {
                    if (a.x() != b.x()) return a.x() < b.x();
                    if (a.y() != b.y()) return a.y() < b.y();
                    return a.z() < b.z();
                }
            );
            local[bi].slipNormals = normals[bi];
        }
    }

    forAll(bodies_, bi)
    {
        body& b = bodies_[bi];
        b.angularMomentum = local[bi].angularMomentum;
        b.inertia = local[bi].inertia;
        b.stickFaces = local[bi].stickFaces;
        b.slipArea = local[bi].slipArea;
        b.slipNormals = local[bi].slipNormals;
        b.frictionForce = local[bi].frictionForce;
        b.contactArea = local[bi].contactArea;
        b.frictionArea = local[bi].frictionArea;
        b.slipFaces = local[bi].slipFaces;
    }
}


void Foam::rigidRegions::solveBodies()
{
    const vector emptyDir(emptyDirection(mesh_));
    const scalar deltaT = mesh_.time().deltaTValue();

    forAll(bodies_, bi)
    {
        body& b = bodies_[bi];
        b.velocity = b.momentum/max(b.mass, VSMALL);

        if (mag(emptyDir) > 0)
        {
            // 2D: rotation about the empty direction only
            const scalar Iee = emptyDir & b.inertia & emptyDir;
            b.omega =
                Iee > VSMALL
              ? ((emptyDir & b.angularMomentum)/Iee)*emptyDir
              : vector::zero;
            // and no translation out of the plane
            b.velocity -= (b.velocity & emptyDir)*emptyDir;
        }
        else
        {
            // The cells' own inertia makes I positive definite; the
            // eigen-decomposition only where it is still ill-conditioned
            const scalar trI = tr(b.inertia);
            if (det(b.inertia) > 1e-9*pow3(trI/3))
            {
                b.omega = inv(b.inertia) & b.angularMomentum;
            }
            else
            {
                b.omega = solveAngular(b.inertia, b.angularMomentum);
            }
        }

        if (b.stickFaces > 0)
        {
            // Held by the wall
            b.velocity = Zero;
            b.omega = Zero;
        }
        else if (b.slipFaces > 0)
        {
            b.omega = Zero;
            // No velocity into any wall it touches: a unilateral
            // constraint per distinct contact normal (a corner holds the
            // body on both walls, not only along their mean normal)
            scalarList lambda;
            b.velocity = unilateral(b.velocity, b.slipNormals, lambda);

            // Coulomb friction on the velocity along the walls, from the
            // normal impulse: pressure, and the momentum into the walls.
            // Along the walls: without its components along the normals of
            // the walls it presses on or slides along (lambda > 0 or
            // v.n = 0, not those it leaves), or along the mean normal
            // where there is none
            const scalar meanMu =
                b.frictionArea/max(b.contactArea, VSMALL);
            const scalar tolerance = 1e-12*mag(b.velocity);
            List<vector> basis;
            forAll(b.slipNormals, k)
            {
                const vector& n = b.slipNormals[k];
                if (lambda[k] > 0 || (b.velocity & n) > -tolerance)
                {
                    vector e(n);
                    for (const vector& q : basis)
                    {
                        e -= (e & q)*q;
                    }
                    if (mag(e) > 1e-6)
                    {
                        basis.append(e/mag(e));
                    }
                }
            }
            const scalar magArea = mag(b.slipArea);
            if (basis.empty() && magArea > VSMALL)
            {
                basis.append(b.slipArea/magArea);
            }
            vector vt(b.velocity);
            for (const vector& q : basis)
            {
                vt -= (vt & q)*q;
            }
            const scalar magVt = mag(vt);
            const scalar dv =
                deltaT*b.frictionForce/max(b.mass, VSMALL)
              + meanMu*sum(lambda);
            if (magVt > VSMALL)
            {
                b.velocity -= min(dv, magVt)*vt/magVt;
            }
        }
    }
}


void Foam::rigidRegions::project
(
    const labelList& cellBody,
    const labelList& cellRegion,
    const label nRegions,
    volVectorField& U,
    surfaceScalarField& phi
) const
{
    const vectorField& C = mesh_.C();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();

    // The body of the cell across each coupled face
    labelList neighbourBody(mesh_.nBoundaryFaces(), -1);
    for (label facei = nInternal; facei < mesh_.nFaces(); ++facei)
    {
        neighbourBody[facei - nInternal] = cellBody[own[facei]];
    }
    syncTools::swapBoundaryFaceList(mesh_, neighbourBody);

    // The divergence the pressure solve left, at its own tolerance: the
    // potential below corrects only what the rigid fluxes add to it, so its
    // right-hand side is exactly zero away from the bodies and its
    // tolerance measures the projection, not the pressure solve's residual
    const volScalarField divPressureSolve(fvc::div(phi));

    // 1. Every face of a rigid cell carries the flux of its body's motion.
    //    Rigid motion is divergence free, so the rigid cells keep their
    //    volume; the faces that carry it are closed to the correction below.
    //    (Two rigid cells sharing a face are in the same body.)
    const vectorField& Cf = mesh_.Cf();
    const vectorField& Sf = mesh_.Sf();
    surfaceScalarField open
    (
        IOobject("rigidOpenFaces", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("open", dimless, 1)
    );
    auto rigidFlux = [this](label bi, const vector& x, const vector& S)
    {
        const body& b = bodies_[bi];
        return (b.velocity + (b.omega ^ (x - b.centre))) & S;
    };
    forAll(nei, facei)
    {
        label bi = cellBody[own[facei]];
        if (bi < 0) bi = cellBody[nei[facei]];
        if (bi >= 0)
        {
            phi[facei] = rigidFlux(bi, Cf[facei], Sf[facei]);
            open[facei] = 0;
        }
    }
    surfaceScalarField::Boundary& phiBf = phi.boundaryFieldRef();
    surfaceScalarField::Boundary& openBf = open.boundaryFieldRef();
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& fp = mesh_.boundary()[patchi];
        const label start = fp.start();
        const vectorField& Cfp = fp.Cf();
        const vectorField& Sfp = fp.Sf();
        forAll(fp, i)
        {
            const label facei = start + i;
            label bi = cellBody[own[facei]];
            if (fp.coupled() && bi < 0)
            {
                bi = neighbourBody[facei - nInternal];
            }
            if (bi >= 0)
            {
                // Walls keep their own flux (zero): the wall rule took the
                // motion into the wall out of the body's velocity
                // (and symmetry planes: a slip constraint, section 3 of
                // docs/sand.md)
                const bool closed =
                    isA<wallFvPatch>(fp)
                 || isA<symmetryPlaneFvPatch>(fp)
                 || isA<symmetryFvPatch>(fp);
                if (fp.coupled() || !closed)
                {
                    phiBf[patchi][i] = rigidFlux(bi, Cfp[i], Sfp[i]);
                }
                openBf[patchi][i] = 0;
            }
        }
    }

    // 2. A velocity potential makes the flux divergence free in the other
    //    cells again: laplacian(open, phiR) = div(phi) - div(phi_p), the
    //    divergence step 1 added to what the pressure solve left (phi_p),
    //    with phiR = 0 in the rigid cells (whose faces are closed) and where
    //    p_rgh is fixed
    const volScalarField& p_rgh = mesh_.lookupObject<volScalarField>("p_rgh");
    wordList potentialTypes
    (
        p_rgh.boundaryField().size(),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(p_rgh.boundaryField(), patchi)
    {
        if (p_rgh.boundaryField()[patchi].fixesValue())
        {
            potentialTypes[patchi] = fixedValueFvPatchScalarField::typeName;
        }
    }
    volScalarField phiR
    (
        IOobject("pRigid", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimArea/dimTime, Zero),
        potentialTypes
    );

    fvScalarMatrix phiREqn
    (
        fvm::laplacian(open, phiR) == fvc::div(phi) - divPressureSolve
    );

    // Fixed at zero: the rigid cells, and one cell of every region of other
    // cells that is closed all round (a pocket between bodies and walls,
    // with no face where the potential is fixed), whose potential is
    // otherwise determined only up to a constant.
    boolList anchored(nRegions, false);
    forAll(phiR.boundaryField(), patchi)
    {
        if (phiR.boundaryField()[patchi].fixesValue())
        {
            for (const label celli : mesh_.boundary()[patchi].faceCells())
            {
                anchored[cellRegion[celli]] = true;
            }
        }
    }
    Pstream::listCombineGather(anchored, orEqOp<bool>());
    Pstream::listCombineScatter(anchored);

    // The lowest global cell of each region: the same choice in parallel
    const globalIndex globalCells(mesh_.nCells());
    labelList firstCell(nRegions, labelMax);
    forAll(cellBody, celli)
    {
        if (cellBody[celli] < 0)
        {
            label& first = firstCell[cellRegion[celli]];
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
    scalarField& diag = phiREqn.diag();
    labelList fixedCells(mesh_.nCells());
    label nFixed = 0;
    forAll(cellBody, celli)
    {
        const label regioni = cellRegion[celli];
        const bool pocketAnchor =
            cellBody[celli] < 0
         && !anchored[regioni]
         && globalCells.toGlobal(celli) == firstCell[regioni];

        if (cellBody[celli] >= 0 || pocketAnchor || diag[celli] == 0)
        {
            fixedCells[nFixed++] = celli;
            if (diag[celli] == 0)
            {
                diag[celli] = -1e-6*openDiag[celli];
            }
        }
    }
    fixedCells.setSize(nFixed);
    phiREqn.setValues(fixedCells, scalarField(nFixed, Zero));

    const dictionary& solvers = mesh_.solutionDict().subDict("solvers");
    phiREqn.solve
    (
        mesh_.solverDict(solvers.found("pRigid") ? "pRigid" : "p_rghFinal")
    );

    const surfaceScalarField correction(phiREqn.flux());
    phi -= correction;

    // 3. The cell velocities: rigid motion in the bodies, the potential
    //    correction elsewhere
    U -= fvc::reconstruct(correction);
    forAll(cellBody, celli)
    {
        const label bi = cellBody[celli];
        if (bi >= 0)
        {
            const body& b = bodies_[bi];
            U[celli] = b.velocity + (b.omega ^ (C[celli] - b.centre));
        }
    }
    U.correctBoundaryConditions();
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
    volVectorField& U,
    surfaceScalarField& phi,
    const volScalarField& rho,
    const volScalarField& p,
    const volSymmTensorField& tau
)
{
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>(alphaName_);

    markRigidCells(alpha, p, tau);

    // The test stress in the dense cells, for the surface cracks to sample
    {
        symmTensorField& s = testStress_.primitiveFieldRef();
        forAll(s, celli)
        {
            s[celli] = alpha[celli] > 0.5 ? tau[celli] : symmTensor::zero;
        }
        testStress_.correctBoundaryConditions();
    }

    label nBodies = 0;
    labelList cellRegion;
    label nRegions = 0;
    const labelList cellBody(findBodies(nBodies, cellRegion, nRegions));

    // The bodies' momentum without the wall friction the momentum equation
    // gave their wall cells (coulombFriction::addWallForce): a body gets
    // its Coulomb friction as a whole, per contact face (solveBodies), so
    // that it sticks as a whole where its friction can hold it
    volVectorField Ufree("Ufree", U);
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
                if (cellBody[faceCells[i]] >= 0)
                {
                    Ufree[faceCells[i]] -= du[i];
                }
            }
        }
    }

    bodies_.setSize(nBodies);
    bodies_ = body();
    sumBodies(cellBody, Ufree, rho, p);
    solveBodies();
    if (nBodies > 0)
    {
        project(cellBody, cellRegion, nRegions, U, phi);
    }

    scalarField& id = rigidBody_.primitiveFieldRef();
    vectorField& spin = spin_.primitiveFieldRef();
    forAll(cellBody, celli)
    {
        id[celli] = cellBody[celli];
        spin[celli] = cellBody[celli] >= 0 ? bodies_[cellBody[celli]].omega : Zero;
    }
    rigidBody_.correctBoundaryConditions();
    spin_.correctBoundaryConditions();

    label nRigid = 0;
    forAll(cellBody, celli)
    {
        if (cellBody[celli] >= 0) ++nRigid;
    }
    reduce(nRigid, sumOp<label>());
    Info<< "Rigid regions: " << nRigid << " rigid cells in " << nBodies
        << " bodies" << endl;

    if (report_)
    {
        forAll(bodies_, bi)
        {
            const body& b = bodies_[bi];
            Info<< "    body " << bi << ": cells " << b.nCells
                << " mass " << b.mass << " centre " << b.centre
                << " momentum " << b.momentum
                << " projected " << b.mass*b.velocity
                << " angularMomentum " << b.angularMomentum
                << " projected " << (b.inertia & b.omega)
                << " velocity " << b.velocity << " omega " << b.omega
                << " stick " << b.stickFaces << " slip " << b.slipFaces
                << " friction " << b.frictionForce
                << endl;
        }
    }
}
