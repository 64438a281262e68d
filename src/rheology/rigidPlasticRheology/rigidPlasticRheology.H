/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::rigidPlasticRheology

Description
    The rheology of the dense phase of rigidPlasticInterFoam, read from
    constant/rheologyProperties:

    \verbatim
    phase       sand;       // the dense phase: its field is alpha.sand

    elasticity              // elastic strain transport, plastic flow rule
    {
        active      false;
        modulus     2e5;    // k_em [Pa]          (> 0)
        yieldStrain 0.05;   // k_yp [-]           (>= 0)
        flowRate    20;     // k_yr [1/s]         (>= 0)
        objective   true;   // co-rotational update of the stored strain
    }

    rigidity                // Mohr-Coulomb rigid regions
    {
        active      false;
        cohesion    5;      // c [Pa]             (>= 0)
        frictionCoefficient 0.6;    // mu [-]     (>= 0)
        equivalentStress vonMises;  // vonMises | tresca | rankine
    }

    friction                // internal friction of the plastic cells
    {
        active      false;
        implicit    true;   // effective viscosity (true) or explicit stress
    }
    \endverbatim

    Every sub-dictionary needs its 'active' switch; the parameters of an
    active model are required, those of an inactive one are checked if given.
    With every model inactive the solver is interFoam.

    Rigidity and friction share the Mohr-Coulomb criterion of 'rigidity'
    (cohesion, frictionCoefficient, equivalentStress), which are required
    when either is active. With rigidity on, 'stress elastic;' in 'rigidity'
    takes the stress of the rigid test from the elasticity model.

    Fields written when a model is active: stress (-p I + tau, tau the
    elastic, friction or strain-rate-estimate shear stress of the dense
    phase), rigid, rigidBody (rigidity), E and sigmaE (elasticity).

    The solver calls, per time step:
    - divStress(U): the rheology's stresses in the momentum equation;
    - correct(): after the PIMPLE loop, update the elastic strain and
      project the rigid regions.

SourceFiles
    rigidPlasticRheology.C

\*---------------------------------------------------------------------------*/

#ifndef rigidPlasticRheology_H
#define rigidPlasticRheology_H

#include "IOdictionary.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "Switch.H"
#include "elasticStrain.H"
#include "mohrCoulomb.H"
#include "rigidRegions.H"
#include "internalFriction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class rigidPlasticRheology Declaration
\*---------------------------------------------------------------------------*/

class rigidPlasticRheology
:
    public IOdictionary
{
    // Private data

        const fvMesh& mesh_;

        //- The phases of the two-phase mixture
        const wordList phaseNames_;

        //- Name of the dense phase
        word phaseName_;

        //- Elastic strain and plastic flow
        autoPtr<elasticStrain> elasticity_;

        //- The Mohr-Coulomb yield criterion of rigidity and friction
        autoPtr<mohrCoulomb> criterion_;

        //- Mohr-Coulomb rigid regions
        autoPtr<rigidRegions> rigidity_;

        //- Internal friction of the plastic cells
        autoPtr<internalFriction> friction_;

        //- The stress of the dense phase, -p I + tau ("stress"), written
        volSymmTensorField stress_;


    // Private Member Functions

        //- The sub-dictionary, or a FatalIOError naming it
        const dictionary& modelDict(const word& name) const;

        void readControls();

        //- The shear stress of the dense phase: elastic, friction or the
        //  strain-rate estimate, by what is active
        tmp<volSymmTensorField> shearStress() const;

        rigidPlasticRheology(const rigidPlasticRheology&) = delete;
        void operator=(const rigidPlasticRheology&) = delete;


public:

    // Constructors

        //- Read constant/rheologyProperties; phaseNames are the phases of
        //  the two-phase mixture, one of which must be named by 'phase'
        rigidPlasticRheology(const fvMesh& mesh, const wordList& phaseNames);


    // Member Functions

        const word& phaseName() const { return phaseName_; }

        //- Name of the dense phase's volume fraction field
        word alphaName() const { return "alpha." + phaseName_; }

        const elasticStrain& elasticity() const { return *elasticity_; }
        const mohrCoulomb& criterion() const { return *criterion_; }
        const rigidRegions& rigidity() const { return *rigidity_; }
        const internalFriction& friction() const { return *friction_; }

        //- Any model on: otherwise the solver is plain interFoam
        bool active() const
        {
            return
                elasticity_->active() || rigidity_->active()
             || friction_->active();
        }


        // Evolution

            //- Stresses of the rheology in the momentum equation of
            //  ddt(rho, U) form: add to the left-hand side as
            //  UEqn -= divStress(U). Only call when active().
            tmp<fvVectorMatrix> divStress(volVectorField& U) const;

            //- After the PIMPLE loop: elastic strain update, rigid regions
            void correct();

            //- Largest factor by which the time step may change for the
            //  rheology's stability limits (e.g. maxElasticCo); GREAT if none
            scalar deltaTFactor() const;

            //- Re-read after a change of the file (runTimeModifiable)
            virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
