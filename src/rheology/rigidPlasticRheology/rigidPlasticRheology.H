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
#include "Enum.H"
#include "Switch.H"
#include "elasticStrain.H"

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
public:

    //- Reduction of a stress to one equivalent value (thesis eqs 2.9-2.12)
    enum class equivalentStressType { vonMises, tresca, rankine };

    static const Enum<equivalentStressType> equivalentStressTypeNames;


private:

    // Private data

        const fvMesh& mesh_;

        //- The phases of the two-phase mixture
        const wordList phaseNames_;

        //- Name of the dense phase
        word phaseName_;

        //- Elastic strain and plastic flow
        autoPtr<elasticStrain> elasticity_;

        // Rigidity
        bool rigidityActive_;
        scalar cohesion_;
        scalar frictionCoefficient_;
        equivalentStressType equivalentStress_;

        // Friction
        bool frictionActive_;
        bool frictionImplicit_;


    // Private Member Functions

        //- The sub-dictionary, or a FatalIOError naming it
        const dictionary& modelDict(const word& name) const;

        void readControls();

        //- FatalIOError for a model switched on that this version lacks
        void rejectUnimplemented(const word& model) const;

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

        bool rigidityActive() const { return rigidityActive_; }
        bool frictionActive() const { return frictionActive_; }

        //- Any model on: otherwise the solver is plain interFoam
        bool active() const
        {
            return
                elasticity_->active() || rigidityActive_ || frictionActive_;
        }

        scalar cohesion() const { return cohesion_; }
        scalar frictionCoefficient() const { return frictionCoefficient_; }
        equivalentStressType equivalentStress() const
        {
            return equivalentStress_;
        }
        bool frictionImplicit() const { return frictionImplicit_; }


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
