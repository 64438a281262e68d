/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::rigidRegions

Description
    Mohr-Coulomb rigid regions of the dense phase, projected to rigid-body
    motion (Zhu & Bridson 2005; thesis 2.5.2.2-2.5.2.5; docs/sand.md):

    1. a dense cell (alpha > 0.5) is rigid where the equivalent value of the
       test stress tau is below the yield stress c + mu max(p, 0); partly
       filled surface cells (surfaceAlpha < alpha <= 0.5) next to such a
       cell are rigid with it (yieldTest/rigidRegionsYieldTest.C);
    2. rigid cells joined through faces not crossed by a crack form bodies
       (regionSplit, global across processors);
    3. each body gets the velocity v + w x r that has its linear and angular
       momentum (eqs 2.33-2.36; bodies/rigidRegionBody.H) without the wall
       friction of the momentum equation; the walls then hold it or let it
       slide with Coulomb friction (wallContact/rigidWallContact.H).

    The test stress tau is supplied by the composite (setTestStress): the
    strain-rate estimate (stress strainRate) or the elastic stress k_em E
    (stress elastic, with elasticity on).

    A rheologyModel (rheologyModel.H), built by the composite with the
    Mohr-Coulomb criterion it shares with the internal friction. correct():
    the test and the bodies' motion, which the solver's rigidProjection.H
    then projects U and phi to (projection/rigidRegionsProjection.C).

    Dictionary: 'rigidity' in constant/rheologyProperties (with cohesion,
    frictionCoefficient and equivalentStress of mohrCoulomb.H)
    \verbatim
    rigidity
    {
        active      true;
        stress      strainRate;     // strainRate (default) | elastic
        report      false;          // print the bodies each step
        surfaceAlpha 0.01;          // surface cells joining a body
    }
    \endverbatim
    With rigidity active, system/fvSolution must have the solver entry
    'pRigid' of the projection's potential.

    Fields written: rigid (0/1), rigidBody (body id, -1 elsewhere),
    rigidSpin (the body's rotation in its rigid cells; rigidBody and
    rigidSpin are read at a restart), rigidityStress (the test stress).

SourceFiles
    rigidRegions.C
    read/rigidRegionsRead.C (the dictionary)
    yieldTest/rigidRegionsYieldTest.C (the rigid cells and the bodies)
    motion/rigidRegionsMotion.C (the bodies' sums and rigid motion)
    projection/rigidRegionsProjection.C
    bodies/rigidRegionBody.C, wallContact/rigidWallContact.C

\*---------------------------------------------------------------------------*/

#ifndef rigidRegions_H
#define rigidRegions_H

#include "rheologyModel.H"
#include "mohrCoulomb.H"
#include "rigidRegionBody.H"
#include "Enum.H"

namespace Foam
{

class rigidRegions
:
    public rheologyModel
{
public:

    //- Where the stress of the rigid test comes from
    enum class stressSource { strainRate, elastic };

    static const Enum<stressSource> stressSourceNames;

    //- The motion and contacts of one body
    typedef rigidRegionBody body;


private:

    // Private data

        const fvMesh& mesh_;

        const mohrCoulomb& criterion_;

        stressSource source_;

        bool report_;

        //- Partly filled cells above this alpha next to a rigid cell join
        //  its body
        scalar surfaceAlpha_;

        //- rigid: 1 in rigid cells; rigidBody: body id, -1 elsewhere;
        //  rigidSpin: the body's rotation w after the last projection
        volScalarField rigid_;
        volScalarField rigidBody_;
        volVectorField spin_;

        //- The bodies, the body of each cell (-1 outside), the region of
        //  every cell in the potential equation's splitting (the bodies'
        //  without the crack faces) and their number
        List<body> bodies_;
        labelList cellBody_;
        labelList cellRegion_;
        label nRegions_;

        //- The test stress in the dense cells (the stress that cracks a
        //  body), zero elsewhere
        volSymmTensorField testStress_;

        //- Faces closed to the flood fill (cracks), or null
        const boolList* crackFaces_;


    // Private Member Functions

        //- Mark the rigid cells for the test stress
        void markRigidCells();

        //- The faces between rigid and other cells
        boolList blockedFaces() const;

        //- Connected components of the rigid cells: a body index per cell
        //  (-1 outside); sets cellRegion_ and nRegions_ (the potential's
        //  regions)
        labelList findBodies(label& nBodies);

        //- U without the wall friction the momentum equation gave the
        //  bodies' wall cells (coulombFriction::addWallForce)
        tmp<volVectorField> freeVelocity(const volVectorField& U) const;

        //- The spin of every cell: its body's last rotation where it was
        //  rigid at the last step, curl(U)/2 elsewhere
        tmp<vectorField> cellSpin(const volVectorField& U) const;

        //- Mass, momenta, inertia and wall contacts of every body, for the
        //  velocity Ufree
        void sumBodies(const volVectorField& Ufree);

        //- The rigid motion of each body, with the wall rule
        void solveBodies();

        //- rigidBody and rigidSpin from this step's bodies
        void storeBodyFields();

        void report() const;

        //- FatalIOError if fvSolution has no solver entry 'pRigid'
        void checkPotentialSolver() const;


public:

    //- Runtime type information: the sub-dictionary's keyword. A built-in
    //  model: built by the composite with the criterion it shares, not
    //  from the run-time selection table
    TypeName("rigidity");


    rigidRegions
    (
        const rheologyFields& fields,
        const dictionary& dict,
        const mohrCoulomb& criterion
    );

    virtual ~rigidRegions() = default;


    // Member Functions

        //- The keywords read from 'rigidity' by this class (mohrCoulomb
        //  reads the others): a new keyword read in read() is added here
        static wordList keywordList();

        //- With those of mohrCoulomb
        virtual wordList keywords() const;

        virtual void read(const dictionary& dict);

        stressSource testSource() const { return source_; }

        const volScalarField& rigid() const { return rigid_; }

        const List<body>& bodies() const { return bodies_; }

        label nBodies() const { return bodies_.size(); }

        //- Close these faces (all faces of the mesh) to the flood fill
        //  that finds the bodies (crackFeedback); null: none. The list
        //  must outlive the next correct().
        void setCrackFaces(const boolList* crackFaces)
        {
            crackFaces_ = crackFaces;
        }

        //- The stress of the next rigid test, kept in the dense cells
        void setTestStress(const volSymmTensorField& tau);

        //- Empty: the bodies are a projection, not a stress
        virtual tmp<fvVectorMatrix> divStress(volVectorField& U) const;

        //- The strain-rate estimate rho dx^2/dt D of the solver's U
        //  (strainRateStress.H)
        virtual tmp<volSymmTensorField> stress() const;

        //- The rigid cells for the test stress, their bodies and the
        //  bodies' rigid motion (from U without the wall friction)
        virtual void correct();


    // The projection step of the solver (rigidProjection.H)

        //- The bodies' fluxes on their cells' faces; returns the faces
        //  open to the potential correction (0 on the bodies' faces)
        tmp<surfaceScalarField> rigidFluxes(surfaceScalarField& phi) const;

        //- The velocity at x of a face between the cells of bodies A and B
        //  (-1: not rigid): the body's, or the mean of two bodies'
        vector faceVelocity
        (
            const label bodyA,
            const label bodyB,
            const point& x
        ) const;

        //- Fixed value where p_rgh is fixed, zero gradient elsewhere
        static wordList potentialTypes(const volScalarField& p_rgh);

        //- Zero in the rigid cells and in one cell of each closed pocket
        void fixPotential(fvScalarMatrix& eqn) const;

        //- The solver controls of the potential equation eqn (after
        //  fixPotential, solved from the potential eqn holds): those of
        //  fvSolution's 'pRigid' with relTol set so that the solve stops
        //  once the divergence it leaves is no more than pressureDivergence,
        //  what the pressure solve left (sum of |div(phi)| V), and at most
        //  maxPotentialRelTol of the divergence the rigid fluxes added
        dictionary potentialControls
        (
            const fvScalarMatrix& eqn,
            const scalar pressureDivergence
        ) const;

        //- The projection always takes out at least nine tenths of the
        //  divergence the rigid fluxes add (potentialControls)
        static constexpr scalar maxPotentialRelTol = 0.1;

        void setRigidVelocity(volVectorField& U) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
