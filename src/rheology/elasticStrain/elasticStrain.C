/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
    The equations are derived in docs/elasticity.md.
\*---------------------------------------------------------------------------*/

#include "elasticStrain.H"
#include "symmetricEigen.H"
#include "faceMinimum.H"
#include "rheologyParameters.H"
#include "Switch.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::scalar Foam::elasticStrain::alphaMin = 1e-3;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- exp(K) for a skew tensor K (Rodrigues): I + sin(t)/t K + (1-cos t)/t^2 K^2,
//  t = |axial vector of K|
Foam::tensor skewExp(const Foam::tensor& K)
{
    using namespace Foam;
    const scalar theta =
        Foam::sqrt(sqr(K.zy()) + sqr(K.xz()) + sqr(K.yx()));

    scalar a, b;
    if (theta < 1e-4)
    {
        // Series: the closed form loses digits for small angles
        const scalar t2 = theta*theta;
        a = 1 - t2/6;
        b = 0.5 - t2/24;
    }
    else
    {
        a = Foam::sin(theta)/theta;
        b = (1 - Foam::cos(theta))/(theta*theta);
    }
    return tensor(I) + a*K + b*(K & K);
}


//- The pseudo-inverse of a symmetric positive semi-definite tensor (the
//  normal matrix of a least-squares gradient): by symmetricEigen (Jacobi),
//  S = V diag(lambda) V^T, inverse sum_k v_k v_k^T/lambda_k over the
//  eigenvalues above relTol times the largest. A direction without
//  neighbours (the empty direction of a 2D mesh, the normal of a sheet one
//  cell thick) gets no gradient instead of an infinite one. P is set to the
//  projector onto the directions kept, sum_k v_k v_k^T.
Foam::symmTensor pseudoInverse
(
    const Foam::symmTensor& S,
    const Foam::scalar relTol,
    Foam::symmTensor& P
)
{
    using namespace Foam;
    vector lambda;
    tensor axes;
    symmetricEigen(S, lambda, axes);

    const scalar lambdaMax = cmptMax(lambda);
    symmTensor inv(Zero);
    P = Zero;
    for (direction k = 0; k < 3; ++k)
    {
        if (lambda[k] > 0 && lambda[k] > relTol*lambdaMax)
        {
            const vector vk(axes(k, 0), axes(k, 1), axes(k, 2));
            inv += sqr(vk)/lambda[k];
            P += sqr(vk);
        }
    }
    return inv;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::elasticStrain::makeFields()
{
    if (EPtr_)
    {
        return;
    }

    IOobject strainIO
    (
        "E",
        mesh_.time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );

    if (strainIO.typeHeaderOk<volSymmTensorField>(true))
    {
        Info<< "Reading elastic strain E" << endl;
        EPtr_.reset(new volSymmTensorField(strainIO, mesh_));
    }
    else
    {
        Info<< "Elastic strain E: not in " << mesh_.time().timeName()
            << ", starting from zero" << endl;
        strainIO.readOpt() = IOobject::NO_READ;
        EPtr_.reset
        (
            new volSymmTensorField
            (
                strainIO,
                mesh_,
                dimensionedSymmTensor(dimless, Zero),
                zeroGradientFvPatchSymmTensorField::typeName
            )
        );
    }

    sigmaPtr_.reset
    (
        new volSymmTensorField
        (
            IOobject
            (
                "sigmaE",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh_,
            dimensionedSymmTensor(dimPressure, Zero)
        )
    );
}


const Foam::volScalarField& Foam::elasticStrain::alpha() const
{
    return mesh_.lookupObject<volScalarField>(alphaName_);
}


Foam::tmp<Foam::surfaceScalarField> Foam::elasticStrain::faceAlpha() const
{
    return faceFraction(alpha(), "alphaMinf");
}


Foam::tmp<Foam::surfaceScalarField> Foam::elasticStrain::faceModulus() const
{
    return faceMinimum(modulus_.field(), "modulusf");
}


Foam::tmp<Foam::volTensorField>
Foam::elasticStrain::densePhaseGradU(const volVectorField& U) const
{
    // The gradient of the fvSchemes entry grad(U) (Gauss linear: exact for
    // rigid motion) in the cells with dense phase all round, a copy (a
    // cached gradient is not to be changed)
    tmp<volTensorField> tgradU
    (
        new volTensorField("densePhaseGradU", fvc::grad(U))
    );
    volTensorField& gradU = tgradU.ref();

    const volScalarField& alpha1 = alpha();
    const scalarField& a = alpha1.primitiveField();
    const vectorField& Ui = U.primitiveField();
    const vectorField& C = mesh_.cellCentres();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();

    // The surface cells: dense phase in the cell (alpha >= alphaMin) and
    // less than all of it (alpha < 1 - alphaMin) in the cell or in one of
    // its face neighbours (boundary values included)
    scalarField minAlpha(a);
    forAll(own, facei)
    {
        minAlpha[own[facei]] = min(minAlpha[own[facei]], a[nei[facei]]);
        minAlpha[nei[facei]] = min(minAlpha[nei[facei]], a[own[facei]]);
    }
    forAll(alpha1.boundaryField(), patchi)
    {
        const fvPatchScalarField& ap = alpha1.boundaryField()[patchi];
        const labelUList& fc = ap.patch().faceCells();
        const scalarField aN
        (
            ap.coupled() ? ap.patchNeighbourField()() : scalarField(ap)
        );
        forAll(fc, i)
        {
            minAlpha[fc[i]] = min(minAlpha[fc[i]], aN[i]);
        }
    }

    bitSet surface(a.size());
    forAll(a, celli)
    {
        surface.set
        (
            celli, a[celli] >= alphaMin && minAlpha[celli] < 1 - alphaMin
        );
    }
    // (over all processors: the boundary update below communicates)
    if (!returnReduce(surface.any(), orOp<bool>()))
    {
        return tgradU;
    }

    // Weighted least squares over the neighbours that hold dense phase:
    // minimise sum_N w_N |U_N - U_P - d_N.G|^2, w_N = alpha_N/|d_N|^2,
    // alpha_N >= alphaMin (air neighbours do not count), d_N = C_N - C_P
    // (a boundary face: its centre and value). Normal equations
    // (sum w d d) G = sum w d (U_N - U_P): exact for any linear velocity,
    // so rigid translation and rotation still build no strain
    symmTensorField dd(a.size(), Zero);
    tensorField rhs(a.size(), Zero);

    auto add = [&]
    (
        const label celli,
        const vector& d,
        const vector& dU,
        const scalar alphaN
    )
    {
        if (alphaN >= alphaMin)
        {
            const scalar w = min(alphaN, scalar(1))/magSqr(d);
            dd[celli] += w*sqr(d);
            rhs[celli] += w*(d*dU);
        }
    };

    forAll(own, facei)
    {
        const label o = own[facei];
        const label n = nei[facei];
        const vector d(C[n] - C[o]);
        if (surface[o])
        {
            add(o, d, Ui[n] - Ui[o], a[n]);
        }
        if (surface[n])
        {
            add(n, -d, Ui[o] - Ui[n], a[o]);
        }
    }

    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        const fvPatchScalarField& ap = alpha1.boundaryField()[patchi];
        const fvPatch& patch = Up.patch();
        const labelUList& fc = patch.faceCells();

        if (Up.coupled())
        {
            // Cell centre to the neighbour's cell centre (cyclic, processor)
            const vectorField d(patch.delta());
            const vectorField UN(Up.patchNeighbourField());
            const scalarField aN(ap.patchNeighbourField());
            forAll(fc, i)
            {
                if (surface[fc[i]])
                {
                    add(fc[i], d[i], UN[i] - Ui[fc[i]], aN[i]);
                }
            }
        }
        else
        {
            const vectorField& Cf = patch.Cf();
            forAll(fc, i)
            {
                if (surface[fc[i]])
                {
                    add(fc[i], Cf[i] - C[fc[i]], Up[i] - Ui[fc[i]], ap[i]);
                }
            }
        }
    }

    // Where the neighbours do not span every direction (a cell with one
    // neighbour holding dense phase, a sheet one cell thick) only the
    // derivatives along the directions they span are known: the gradient
    // is projected on them on both sides, G <- P G P (P the projector on
    // the spanned directions), so that D = P symm(G) P and the spin
    // P skew(G) P hold only known components, and a rigid rotation (G
    // skew) still builds no strain
    tensorField& G = gradU.primitiveFieldRef();
    for (const label celli : surface)
    {
        symmTensor P;
        const symmTensor inv(pseudoInverse(dd[celli], 1e-9, P));
        G[celli] = (inv & rhs[celli]) & P;
    }
    gradU.correctBoundaryConditions();

    return tgradU;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::elasticStrain::isochoricStrainRate(const volTensorField& gradU) const
{
    // D - tr(D)/n I_n over the n directions the mesh solves (3D: dev(D);
    // 2D: plane strain, D_zz stays 0)
    const Vector<label>& solved = mesh_.solutionD();
    symmTensor In(Zero);
    In.xx() = solved.x() == 1 ? 1 : 0;
    In.yy() = solved.y() == 1 ? 1 : 0;
    In.zz() = solved.z() == 1 ? 1 : 0;
    const scalar n = max(mesh_.nSolutionD(), 1);

    tmp<volSymmTensorField> tD
    (
        new volSymmTensorField("densePhaseD", symm(gradU))
    );
    symmTensorField& D = tD.ref().primitiveFieldRef();
    forAll(D, celli)
    {
        D[celli] -= (tr(D[celli])/n)*In;
    }
    return tD;
}


void Foam::elasticStrain::rotate(const volTensorField& gradU)
{
    // The old-time strain, stored for this time step now if not yet: the
    // ddt scheme then integrates from the rotated strain. The first call
    // of a run makes the old-time field, the second marks it stored for
    // this time index (otherwise the ddt scheme's own oldTime() call would
    // store E over the rotated field in the first step after a (re)start)
    EPtr_->oldTime();
    volSymmTensorField& E0 = EPtr_->oldTime();
    const scalar dt = mesh_.time().deltaTValue();

    symmTensorField& E0i = E0.primitiveFieldRef();
    forAll(E0i, celli)
    {
        // gradU_ij = du_j/dx_i (OpenFOAM): the spin is skew(L), L = gradU^T
        const tensor Omega(skew(gradU[celli].T()));
        E0i[celli] = transform(skewExp(dt*Omega), E0i[celli]);
    }
    E0.correctBoundaryConditions();
}


void Foam::elasticStrain::plasticFlow()
{
    volSymmTensorField& E = *EPtr_;
    const scalar decay = Foam::exp(-flowRate_*mesh_.time().deltaTValue());

    symmTensorField& Ei = E.primitiveFieldRef();
    if (deviatoricFlow_)
    {
        // On the deviator (Goktekin et al.): tr(E) does not flow
        forAll(Ei, celli)
        {
            const symmTensor Ed(dev(Ei[celli]));
            const scalar magEd = mag(Ed);
            const scalar kYp = yieldStrain_[celli];
            if (magEd > kYp)
            {
                Ei[celli] -= (1 - (kYp + (magEd - kYp)*decay)/magEd)*Ed;
            }
        }
    }
    else
    {
        // On E (the thesis' eq 3.4 as written)
        forAll(Ei, celli)
        {
            const scalar magE = mag(Ei[celli]);
            const scalar kYp = yieldStrain_[celli];
            if (magE > kYp)
            {
                Ei[celli] *= (kYp + (magE - kYp)*decay)/magE;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::elasticStrain::elasticStrain
(
    const fvMesh& mesh,
    const word& alphaName,
    const dictionary& dict,
    bool withTemperature
)
:
    mesh_(mesh),
    alphaName_(alphaName),
    active_(false),
    modulus_
    (
        mesh, "modulus", dimPressure, rheologyParameters::sign::positive
    ),
    yieldStrain_
    (
        mesh, "yieldStrain", dimless, rheologyParameters::sign::nonNegative
    ),
    flowRate_(0),
    objective_(true),
    bothSidesDiffusion_(true),
    densePhaseStrainRate_(true),
    deviatoricFlow_(true),
    EPtr_(),
    sigmaPtr_()
{
    read(dict, withTemperature);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::elasticStrain::keywords()
{
    return
    {
        "active",
        "modulus", "modulusCoeffs",
        "yieldStrain", "yieldStrainCoeffs",
        "flowRate",
        "objective",
        "bothSidesDiffusion",
        "densePhaseStrainRate",
        "deviatoricFlow"
    };
}


void Foam::elasticStrain::read
(
    const dictionary& dict,
    bool withTemperature
)
{
    using rheologyParameters::sign;
    active_ = dict.get<Switch>("active");
    modulus_.read(dict, active_, withTemperature);
    yieldStrain_.read(dict, active_, withTemperature);
    flowRate_ =
        rheologyParameters::read(dict, "flowRate", sign::nonNegative, active_);
    objective_ = dict.getOrDefault<Switch>("objective", true);
    bothSidesDiffusion_ =
        dict.getOrDefault<Switch>("bothSidesDiffusion", true);
    // Defaults true: the traction-free free surface and the flow rule on
    // dev E (issue 15); false gives the mixture's strain rate and the
    // rule on |E|.
    densePhaseStrainRate_ =
        dict.getOrDefault<Switch>("densePhaseStrainRate", true);
    deviatoricFlow_ = dict.getOrDefault<Switch>("deviatoricFlow", true);

    if (active_)
    {
        makeFields();
    }
}


const Foam::volSymmTensorField& Foam::elasticStrain::E() const
{
    if (!EPtr_)
    {
        FatalErrorInFunction
            << "The elastic strain is only there when elasticity is active"
            << abort(FatalError);
    }
    return *EPtr_;
}


void Foam::elasticStrain::updateParameters(const volScalarField& T)
{
    modulus_.update(T);
    yieldStrain_.update(T);
}


Foam::tmp<Foam::volSymmTensorField> Foam::elasticStrain::stress() const
{
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            "sigmaE",
            alpha()*modulus_.field()*E()
        )
    );
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::elasticStrain::divStress(volVectorField& U) const
{
    tmp<fvVectorMatrix> tEqn(new fvVectorMatrix(U, dimForce));
    fvVectorMatrix& eqn = tEqn.ref();

    // The dense phase on both sides of a face: no elastic traction acts
    // across a face to air, so the free surface is traction-free and the
    // air feels no elastic force
    const surfaceScalarField af(faceAlpha());
    const surfaceScalarField kEm(faceModulus());

    // Eq 3.6: the force density div(sigma_e) [N/m^3] of the stored strain,
    // sigma_e = k_em E on the faces (k_em the smaller of the two cells')
    eqn += fvc::surfaceIntegrate
    (
        mesh_.Sf() & (af*kEm*fvc::interpolate(E()))
    );

    if (bothSidesDiffusion_)
    {
        // Both-sides diffusion: the compact implicit Laplacian of U minus
        // the wide explicit one, div(interpolate(grad U)), with the
        // coefficient of the shear stress that one step's strain rate adds,
        // k_em dt/2. The two agree on smooth fields (to O(dx^2)); the
        // difference damps the odd-even modes of the collocated coupling.
        const surfaceScalarField kappa
        (
            "kappaE",
            af*0.5*kEm*mesh_.time().deltaT()
        );
        eqn += fvm::laplacian(kappa, U);
        eqn -= fvc::surfaceIntegrate
        (
            kappa*(mesh_.Sf() & fvc::interpolate(fvc::grad(U)))
        );
    }

    return tEqn;
}


void Foam::elasticStrain::correct()
{
    if (!active_)
    {
        return;
    }

    volSymmTensorField& E = *EPtr_;
    const volScalarField& alpha1 = alpha();
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const surfaceScalarField& phi =
        mesh_.lookupObject<surfaceScalarField>("phi");

    // densePhaseStrainRate: the velocity gradient of the dense phase,
    // one-sided (least squares over the neighbours that hold dense phase) in
    // the surface cells, so the air exerts no elastic traction. Otherwise
    // the mixture's (the plain gradient scheme, Gauss linear). Both are
    // exact for rigid motion, so a rigidly moving or turning body builds no
    // strain. deviatoricFlow: the strain rate accumulated is the isochoric
    // part (the trace of either gradient in the interface cells is no
    // volume change of the incompressible material, and the flow rule on
    // dev E would never release it); otherwise symm(grad U)
    const volTensorField gradU
    (
        densePhaseStrainRate_
      ? densePhaseGradU(U)
      : tmp<volTensorField>(new volTensorField("gradU", fvc::grad(U)))
    );
    const volSymmTensorField D
    (
        deviatoricFlow_
      ? isochoricStrainRate(gradU)
      : tmp<volSymmTensorField>(new volSymmTensorField("D", symm(gradU)))
    );

    // 1. Co-rotation of the stored strain over the step
    if (objective_)
    {
        rotate(gradU);
    }

    // 2. Transport with the flow and accumulation of the strain rate
    //    of the dense phase (eq 3.4, first and last terms)
    fvSymmTensorMatrix EEqn
    (
        fvm::ddt(E)
      + fvm::div(phi, E)
      - fvm::Sp(fvc::div(phi), E)
     ==
        alpha1*D
    );
    EEqn.relax();
    EEqn.solve();

    // 3. Plastic flow rule (eq 3.4, second term), exact over the step
    if (flowRate_ > 0)
    {
        plasticFlow();
    }

    // 4. No strain where there is no dense phase
    {
        symmTensorField& Ei = E.primitiveFieldRef();
        const scalarField& alphai = alpha1.primitiveField();
        forAll(Ei, celli)
        {
            if (alphai[celli] < alphaMin)
            {
                Ei[celli] = Zero;
            }
        }
    }
    E.correctBoundaryConditions();

    // The stress for output (and for the rigidity test)
    *sigmaPtr_ = stress();

    Info<< "Elastic strain: max |E| = " << gMax(mag(E.primitiveField())())
        << endl;
}


void Foam::elasticStrain::updateStress()
{
    if (active_)
    {
        *sigmaPtr_ = stress();
    }
}


Foam::scalar Foam::elasticStrain::maxElasticCo() const
{
    const scalar maxCo =
        mesh_.time().controlDict().getOrDefault<scalar>("maxElasticCo", 0.5);

    if (maxCo <= 0)
    {
        FatalIOErrorInFunction(mesh_.time().controlDict())
            << "maxElasticCo must be positive, not " << maxCo
            << exit(FatalIOError);
    }
    return maxCo;
}


Foam::scalar Foam::elasticStrain::courantNumber() const
{
    const volScalarField& alpha1 = alpha();
    const volScalarField& rho = mesh_.lookupObject<volScalarField>("rho");

    // 0.5 sum_f |S_f| / V: the inverse cell size of the other Courant numbers
    const scalarField sumMagSf
    (
        fvc::surfaceSum(mesh_.magSf())().primitiveField()
    );
    const scalarField& V = mesh_.V();
    const scalar dt = mesh_.time().deltaTValue();

    scalar maxCo = 0;
    forAll(V, celli)
    {
        const scalar a = max(alpha1[celli], scalar(0));
        if (a > 0)
        {
            const scalar ce = Foam::sqrt(a*modulus_[celli]/rho[celli]);
            maxCo = max(maxCo, 0.5*ce*dt*sumMagSf[celli]/V[celli]);
        }
    }
    reduce(maxCo, maxOp<scalar>());

    Info<< "Elastic Courant Number max: " << maxCo << endl;

    return maxCo;
}


Foam::scalar Foam::elasticStrain::deltaTFactor() const
{
    if (!active_)
    {
        return GREAT;
    }

    const scalar maxCo = maxElasticCo();
    return maxCo/(courantNumber() + SMALL);
}


void Foam::elasticStrain::checkFixedDeltaT() const
{
    if (!active_)
    {
        return;
    }

    // Explicit elasticity is unstable above the limit: a fixed step that
    // exceeds it is refused, not run into a blow-up
    const scalar maxCo = maxElasticCo();
    const scalar Co = courantNumber();
    if (Co > maxCo)
    {
        const scalar dt = mesh_.time().deltaTValue();
        FatalIOErrorInFunction(mesh_.time().controlDict())
            << "The fixed time step deltaT " << dt << " s (adjustTimeStep no)"
            << " gives an elastic Courant number " << Co
            << ", above maxElasticCo " << maxCo << " in "
            << mesh_.time().controlDict().name() << nl
            << "    explicit elasticity is unstable there (the elastic wave"
            << " would cross more than a cell per step): set deltaT below "
            << dt*maxCo/Co << " s, or 'adjustTimeStep yes;', or raise"
            << " maxElasticCo if you know the case is stable"
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
