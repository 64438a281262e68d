/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::elasticStrain

Description
    Elasto-plastic flow of the dense phase (Goktekin, Bargteil & O'Brien
    2004; thesis chapter 3.2): the elastic strain E (volSymmTensorField,
    field "E", read from the start time when present, zero otherwise) is
    integrated by operator splitting,

        dE/dt = D - k_yr max(0, |E| - k_yp) E/|E| - (grad E).u      (3.4)

    or, with deviatoricFlow true (the default), the rule on dev E
    (Goktekin et al.), k_yr max(0, |dev E| - k_yp) dev E/|dev E|, and its
    stress sigma_e = k_em E (3.5) enters the momentum equation of
    the dense phase (3.6).

    One step of correct(), after the PIMPLE loop (U, phi, alpha at the new
    time), in this order:
    -# co-rotation (objective true): the old-time strain is turned with the
       material by the step's rotation, E0 <- R E0 R^T with
       R = exp(Omega dt), Omega = skew(L), L_ij = du_i/dx_j of the dense
       phase (below; exact Rodrigues formula, so a rigid rotation keeps |E|
       and builds no strain);
    -# transport and accumulation, one implicit Euler step of
           ddt(E) + div(phi, E) - Sp(div(phi), E) = alpha D,
       the convection scheme is div(phi,E) of fvSchemes (use a bounded one,
       e.g. Gauss limitedLinear 1 or Gauss upwind). With
       deviatoricFlow true (default) D is the isochoric strain rate (the trace over
       the solved directions removed: the material is incompressible),
       otherwise symm(grad U). With densePhaseStrainRate true (default)
       the gradient
       is the dense phase's: in the surface cells (alpha >=
       alphaMin, and alpha < 1 - alphaMin in the cell or a face neighbour)
       the velocity gradient is a least-squares one over the neighbours
       that hold dense phase (weights alpha/|d|^2), so the air exerts no
       elastic traction on the free surface; exact for linear velocities,
       so rigid motion builds no strain. Elsewhere it is grad(U) of
       fvSchemes. With false the gradient is the mixture's, grad U of
       fvSchemes, whose surface cells see the air's velocity (the free
       surface is glued to the air, and partly filled cells creep);
    -# plastic flow rule, on the deviator with deviatoricFlow true
       (default; Goktekin et al.; tr E does not flow), on E with false, integrated
       exactly over the step (the direction of dev E, or E, is fixed under
       the rule): where |dev E| > k_yp
           |dev E| <- k_yp + (|dev E| - k_yp) exp(-k_yr dt),
       stable for any k_yr dt. In simple shear the material yields at the
       shear stress k_em k_yp/sqrt(2) (|.| the Frobenius norm), and in
       steady shear flow carries tau = k_em k_yp/sqrt(2) + k_em/(2 k_yr)
       du/dy (a Bingham material; docs/elasticity.md);
    -# E = 0 where the dense phase is absent (alpha < 1e-3).

    The stress of the dense phase is alpha k_em E ("sigmaE", written with
    E; stress()). The momentum equation gets the divergence of the stress of
    the previous step's strain (explicit) as a face sum with face stress
    min(alpha_P, alpha_N) k_em E_f: no elastic traction across a face to
    air, so the free surface is traction-free and the air feels no elastic
    force. Stabilised by default by "both-sides diffusion": the compact
    implicit Laplacian of U minus the wide explicit one, coefficient
    k_em dt/2 (bothSidesDiffusion, default true). See docs/elasticity.md.

    The case needs the scheme div(phi,E) in fvSchemes and a solver for E in
    fvSolution.

    Modulus and yield strain are per cell (fields "modulus", "yieldStrain",
    written when they vary): numbers, or functions of the temperature (a
    Function1 of T, e.g. solidification; see temperatureDependentParameter)
    when the temperature model is active. On a face the stress and the
    both-sides diffusion use the smaller modulus of the two cells (for a
    uniform modulus this is the modulus itself).

    Time step: the elastic Courant number
        Co_e = 0.5 c_e dt sum_faces|S_f| / V,   c_e = sqrt(alpha k_em / rho)
    is kept below maxElasticCo (system/controlDict, default 0.5) when
    adjustTimeStep is on; with a fixed step above it the solver stops with
    a FatalIOError naming maxElasticCo and controlDict.

    Dictionary (sub-dictionary 'elasticity' of constant/rheologyProperties):
    \verbatim
    elasticity
    {
        active      true;
        modulus     2e5;    // k_em [Pa]    (> 0), or a Function1 of T
        yieldStrain 0.05;   // k_yp [-]     (>= 0), or a Function1 of T:
                            // |dev E| at yield; simple-shear yield
                            // stress k_em k_yp/sqrt(2) (here 7.1 kPa)
        flowRate    20;     // k_yr [1/s]   (>= 0): plastic viscosity
                            // k_em/(2 k_yr) in steady shear
        objective   true;   // co-rotational (objective) update, default true
        bothSidesDiffusion true;  // stabilisation of the momentum coupling
        densePhaseStrainRate true; // true (default): the strain rate of
                            // the dense phase (traction-free free surface);
                            // false: the mixture's
        deviatoricFlow true;      // true (default): the flow rule on dev E
                            // and the isochoric strain rate; false: the
                            // rule on |E| and symm(grad U)
    }
    \endverbatim

SourceFiles
    elasticStrain.C
    strainUpdate/elasticStrainUpdate.C (correct: the strain over a step)
    densePhaseGradient/densePhaseGradient.C (densePhaseStrainRate)
    momentum/elasticStrainMomentum.C (divStress, the elastic Courant number)

\*---------------------------------------------------------------------------*/

#ifndef elasticStrain_H
#define elasticStrain_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatricesFwd.H"
#include "temperatureDependentParameter.H"

namespace Foam
{

class elasticStrain
{
    // Private data

        const fvMesh& mesh_;

        //- Name of the dense phase's volume fraction field (alpha.<phase>)
        const word alphaName_;

        //- Switched on
        bool active_;

        //- k_em [Pa] per cell
        temperatureDependentParameter modulus_;

        //- k_yp [-] per cell
        temperatureDependentParameter yieldStrain_;

        //- k_yr [1/s]
        scalar flowRate_;

        //- Co-rotational update
        bool objective_;

        //- Both-sides diffusion in the momentum equation
        bool bothSidesDiffusion_;

        //- The strain rate of the dense phase (one-sided at the surface,
        //  isochoric) instead of the mixture's
        bool densePhaseStrainRate_;

        //- The flow rule on dev E and the isochoric strain rate, instead
        //  of the rule on |E| and symm(grad U)
        bool deviatoricFlow_;

        //- The elastic strain E (made when active)
        autoPtr<volSymmTensorField> EPtr_;

        //- The elastic stress alpha k_em E, for output
        autoPtr<volSymmTensorField> sigmaPtr_;


    // Private Member Functions

        //- Make E (read from the time directory if present) and sigmaE
        void makeFields();

        const volScalarField& alpha() const;

        //- The smaller dense-phase fraction of the two cells of each face
        tmp<surfaceScalarField> faceAlpha() const;

        //- The smaller modulus of the two cells of each face
        tmp<surfaceScalarField> faceModulus() const;

        //- The velocity gradient of the dense phase (OpenFOAM's layout,
        //  du_j/dx_i): the gradient scheme's in cells with dense phase all
        //  round, a least-squares gradient over the neighbours holding
        //  dense phase (weights alpha/|d|^2) in the surface cells
        tmp<volTensorField> densePhaseGradU(const volVectorField& U) const;

        //- The strain rate without its volumetric part, D - tr(D)/n I_n
        //  over the n solved directions: the material is incompressible
        tmp<volSymmTensorField> isochoricStrainRate
        (
            const volTensorField& gradU
        ) const;

        //- Turn E.oldTime() with the material over the step
        void rotate(const volTensorField& gradU);

        //- Apply the plastic flow rule over the time step
        void plasticFlow();

        //- No strain in the cells without dense phase (alpha < alphaMin)
        void clearEmptyCells();


public:

    //- Volume fraction below which a cell holds no dense phase (E = 0)
    static const scalar alphaMin;


    // Constructors

        //- Construct from the 'elasticity' dictionary. The parameters of an
        //  active model are required; those of an inactive one are checked
        //  when given. Fields are made only when active. withTemperature:
        //  modulus and yield strain may be functions of T.
        elasticStrain
        (
            const fvMesh& mesh,
            const word& alphaName,
            const dictionary& dict,
            bool withTemperature = false
        );


    // Member Functions

        bool active() const { return active_; }
        //- k_em per cell [Pa]
        const volScalarField& modulus() const { return modulus_.field(); }

        //- k_yp per cell [-]
        const volScalarField& yieldStrain() const
        {
            return yieldStrain_.field();
        }

        const temperatureDependentParameter& modulusParameter() const
        {
            return modulus_;
        }

        const temperatureDependentParameter& yieldStrainParameter() const
        {
            return yieldStrain_;
        }

        scalar flowRate() const { return flowRate_; }
        bool objective() const { return objective_; }
        bool bothSidesDiffusion() const { return bothSidesDiffusion_; }
        bool densePhaseStrainRate() const { return densePhaseStrainRate_; }
        bool deviatoricFlow() const { return deviatoricFlow_; }

        //- The elastic strain (only when active)
        const volSymmTensorField& E() const;

        //- The elastic strain, for a modifier (the crack release; only
        //  when active)
        volSymmTensorField& E()
        {
            return const_cast<volSymmTensorField&>
            (
                static_cast<const elasticStrain&>(*this).E()
            );
        }

        //- The elastic stress of the dense phase, alpha k_em E [Pa]
        tmp<volSymmTensorField> stress() const;

        //- The elastic force in the momentum equation of ddt(rho, U) form
        //  (dimensions of force): add to the rheology's matrix, which the
        //  solver subtracts from the left-hand side
        tmp<fvVectorMatrix> divStress(volVectorField& U) const;

        //- After the PIMPLE loop and the rigid projection: the strain update
        //  of eq 3.4
        void correct();

        //- Recompute the written stress sigmaE from E (after a change of E
        //  outside correct(), e.g. its release across cracks)
        void updateStress();

        //- maxElasticCo of system/controlDict (default 0.5; > 0, or a
        //  FatalIOError)
        scalar maxElasticCo() const;

        //- The largest elastic Courant number of the present time step
        //  (printed)
        scalar courantNumber() const;

        //- Largest factor by which the time step may change for the
        //  elastic Courant number limit maxElasticCo
        scalar deltaTFactor() const;

        //- With a fixed time step (adjustTimeStep no): a FatalIOError
        //  naming maxElasticCo and controlDict when the step's elastic
        //  Courant number is above maxElasticCo
        void checkFixedDeltaT() const;

        //- Evaluate the temperature-dependent parameters from T
        void updateParameters(const volScalarField& T);

        //- Re-read the parameters (runTimeModifiable)
        //- The keywords read from 'elasticity' (the check of unknown ones,
        //  dictionaryKeywords.H): a new keyword read in read() is added here
        static wordList keywords();

        void read(const dictionary& dict, bool withTemperature = false);
};

} // End namespace Foam

#endif
