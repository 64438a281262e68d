/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
    The equations are derived in docs/elasticity.md.
\*---------------------------------------------------------------------------*/

#include "elasticStrain.H"
#include "faceMinimum.H"
#include "rheologyParameters.H"
#include "Switch.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"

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
        "bothSidesDiffusion"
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

    // The plain (Gauss linear) gradient: exact for rigid motion, so a
    // rigidly moving or turning body builds no strain, at its surface too
    const volTensorField gradU(fvc::grad(U));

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
        alpha1*symm(gradU)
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


Foam::scalar Foam::elasticStrain::deltaTFactor() const
{
    if (!active_)
    {
        return GREAT;
    }

    const scalar maxElasticCo =
        mesh_.time().controlDict().getOrDefault<scalar>("maxElasticCo", 0.5);

    if (maxElasticCo <= 0)
    {
        FatalIOErrorInFunction(mesh_.time().controlDict())
            << "maxElasticCo must be positive, not " << maxElasticCo
            << exit(FatalIOError);
    }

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

    return maxElasticCo/(maxCo + SMALL);
}


// ************************************************************************* //
