/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::rigidRegions

Description
    Mohr-Coulomb rigid regions of the dense phase, projected to rigid-body
    motion (Zhu & Bridson 2005; thesis 2.5.2.2-2.5.2.5):

    1. a dense cell (alpha > 0.5) is rigid where the equivalent value of its
       shear stress tau is below the yield stress c + mu max(p, 0); partly
       filled surface cells (surfaceAlpha < alpha <= 0.5) next to such a
       cell are rigid with it, so that the air does not drag the surface
       layer of a body along;
    2. rigid cells joined through faces form bodies R_i: OpenFOAM's
       regionSplit, global across processors;
    3. each body gets the velocity v + w x r that has its linear and angular
       momentum (eqs 2.33-2.36), each cell with its own inertia
       I_c = rho (tr(J) Id - J) from the second moment J of its volume
       (cellSecondMoment; m dx^2/6 per axis for a cube) and its own spin s:
       M v = sum m u, I w = sum (r x m u + I_c s),
       I = sum (m (|r|^2 Id - r r^T) + I_c) about the centre of mass, so I
       is never singular; s is the rotation of the cell's body at the last
       step where the cell was rigid then (rigidSpin), curl(U)/2 elsewhere;
       in a 2D case w is about the empty direction only.

    The momentum of a body is taken without the Coulomb forces the
    momentum equation gave its wall cells (coulombFriction::addWallForce):
    the body gets its Coulomb friction as a whole, below.

    Bodies and walls (faces of 'wall' patches next to a body's cells; the
    rule and its equations: wallContact/rigidWallContact.H): a body
    touching a wall whose velocity condition holds the material (noSlip,
    fixedValue, ...) sticks to it, v = 0, w = 0; one touching only slip or
    coulombFriction walls or symmetry planes does not turn, moves into none
    of them (a unilateral constraint per distinct contact normal) and is
    slowed by the Coulomb friction of the normal impulse the walls give it.
    So a heap at rest stays at rest and no body slides or turns through a
    wall. A body starts to move again where its cells yield.

    The shear stress is the strain-rate estimate tau = rho dx^2/dt D, the
    stress that would cancel this step's deformation (thesis 2.5.2.5), or,
    with elasticity on and 'stress elastic;', the elastic stress k_em E.

    Dictionary: the 'rigidity' sub-dictionary of constant/rheologyProperties
    \verbatim
    rigidity
    {
        active      true;
        cohesion    5;              // c [Pa]
        frictionCoefficient 0.6;    // mu [-]
        equivalentStress vonMises;  // vonMises | tresca | rankine
        stress      strainRate;     // strainRate (default) | elastic
        report      false;          // print the bodies each step
        surfaceAlpha 0.01;          // surface cells joining a body
    }
    \endverbatim

    The potential solve of the projection has its own solver entry,
    'pRigid' in the 'solvers' of system/fvSolution; with rigidity active a
    missing one is a FatalIOError naming fvSolution and pRigid.

    Fields written: rigid (0/1), rigidBody (body id, -1 elsewhere),
    rigidSpin (the rotation of the body of each rigid cell, zero elsewhere;
    rigidBody and rigidSpin are read at a restart).

    The projection of U and phi to the bodies' motion is a step of the
    solver (rigidProjection.H of rigidPlasticInterFoam, after the rigid
    test, before the elastic update): this class supplies the bodies and
    the pieces of that step (rigidFluxes, potentialTypes, fixPotential,
    setRigidVelocity: projection/rigidRegionsProjection.C).

SourceFiles
    rigidRegions.C
    yieldTest/rigidRegionsYieldTest.C (the rigid cells and the bodies)
    motion/rigidRegionsMotion.C (the bodies' sums and rigid motion)
    projection/rigidRegionsProjection.C
    bodies/rigidRegionBody.C (the per-body sums and their reduction)
    wallContact/rigidWallContact.C (contacts and the wall rule)

\*---------------------------------------------------------------------------*/

#ifndef rigidRegions_H
#define rigidRegions_H

#include "mohrCoulomb.H"
#include "rigidRegionBody.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatricesFwd.H"
#include "Enum.H"

namespace Foam
{

class rigidRegions
{
public:

    //- Where the shear stress of the rigid test comes from
    enum class stressSource { strainRate, elastic };

    static const Enum<stressSource> stressSourceNames;

    //- The motion and contacts of one body
    typedef rigidRegionBody body;


private:

    // Private data

        const fvMesh& mesh_;

        const mohrCoulomb& criterion_;

        const word alphaName_;

        bool active_;

        stressSource stress_;

        bool report_;

        //- Partly filled cells above this alpha next to a rigid cell join
        //  its body
        scalar surfaceAlpha_;

        //- 1 in rigid cells, 0 elsewhere
        volScalarField rigid_;

        //- Body id in rigid cells, -1 elsewhere (read at a restart: the
        //  cells whose spin is known)
        volScalarField rigidBody_;

        //- The spin of each rigid cell: its body's rotation w after the
        //  last projection (zero elsewhere; read at a restart)
        volVectorField spin_;

        //- The bodies of the last correct()
        List<body> bodies_;

        //- The body of each cell (-1 outside) of the last correct()
        labelList cellBody_;

        //- The region of every cell in the splitting that found the bodies
        //  (the other cells form regions too), and their number
        labelList cellRegion_;
        label nRegions_;

        //- The stress of the rigid test of the last correct(), in the
        //  dense cells (the stress a rigid body holds, which cracks it)
        volSymmTensorField testStress_;

        //- Faces closed to the flood fill (cracks), or null
        const boolList* crackFaces_;


    // Private Member Functions

        //- Mark the rigid cells
        void markRigidCells
        (
            const volScalarField& alpha,
            const volScalarField& p,
            const volSymmTensorField& tau
        );

        //- The faces the flood fill does not cross: between rigid and
        //  other cells, and the crack faces
        boolList blockedFaces() const;

        //- Connected components of the rigid cells: a body index per cell
        //  (-1 outside), the same in serial and parallel up to numbering;
        //  sets cellRegion_ and nRegions_
        labelList findBodies(label& nBodies);

        //- U without the wall friction the momentum equation gave the
        //  bodies' wall cells (coulombFriction::addWallForce)
        tmp<volVectorField> freeVelocity(const volVectorField& U) const;

        //- The spin of every cell: its body's last rotation where it was
        //  rigid at the last step, curl(U)/2 elsewhere
        tmp<vectorField> cellSpin(const volVectorField& U) const;

        //- Mass, momenta, inertia and wall contacts of every body
        void sumBodies
        (
            const volVectorField& U,
            const volScalarField& rho,
            const volScalarField& p
        );

        //- The rigid motion of each body, with the wall rule
        void solveBodies();

        //- rigidBody and rigidSpin from this step's bodies
        void storeBodyFields();

        //- Print the bodies
        void report() const;

        //- FatalIOError if fvSolution has no solver entry 'pRigid'
        void checkPotentialSolver() const;


public:

    //- Close these faces (all faces of the mesh) to the flood fill that
    //  finds the bodies, e.g. the faces cracks cross (crackFeedback); null:
    //  none. The list must outlive the next correct().
    void setCrackFaces(const boolList* crackFaces) { crackFaces_ = crackFaces; }

    //- Construct from the 'rigidity' dictionary
    rigidRegions
    (
        const fvMesh& mesh,
        const mohrCoulomb& criterion,
        const word& alphaName,
        const dictionary& dict
    );

    bool active() const { return active_; }

    stressSource stress() const { return stress_; }

    const volScalarField& rigid() const { return rigid_; }

    const List<body>& bodies() const { return bodies_; }

    label nBodies() const { return bodies_.size(); }

    //- The strain-rate estimate of the shear stress, rho dx^2/dt D
    tmp<volSymmTensorField> strainRateStress
    (
        const volVectorField& U,
        const volScalarField& rho
    ) const;

    //- Find the rigid regions for the shear stress tau, their bodies and
    //  the bodies' rigid motion (from U without the wall friction); the
    //  solver then projects U and phi to it (rigidProjection.H)
    void correct
    (
        const volVectorField& U,
        const volScalarField& rho,
        const volScalarField& p,
        const volSymmTensorField& tau
    );


    // The projection step of the solver (rigidProjection.H)

        //- Every face of a body's cell gets the flux of the body's motion
        //  (walls and symmetry planes keep theirs); returns the faces left
        //  open to the potential correction (1, 0 on the bodies' faces)
        tmp<surfaceScalarField> rigidFluxes(surfaceScalarField& phi) const;

        //- The patch types of the potential: fixed value where p_rgh is
        //  fixed, zero gradient elsewhere
        static wordList potentialTypes(const volScalarField& p_rgh);

        //- Fix the potential at zero in the rigid cells and in one cell of
        //  every pocket of other cells closed all round
        void fixPotential(fvScalarMatrix& eqn) const;

        //- U in the bodies' cells from their rigid motion
        void setRigidVelocity(volVectorField& U) const;


    //- The keywords read from 'rigidity' (with those of mohrCoulomb; the
    //  check of unknown ones, dictionaryKeywords.H): a new keyword read in
    //  read() is added here
    static wordList keywords();

    void read(const dictionary& dict);
};

} // End namespace Foam

#endif
