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

SourceFiles
    rigidPlasticRheology.C

\*---------------------------------------------------------------------------*/

#ifndef rigidPlasticRheology_H
#define rigidPlasticRheology_H

#include "IOdictionary.H"
#include "volFields.H"
#include "Enum.H"
#include "Switch.H"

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

        // Elasticity
        bool elasticityActive_;
        scalar modulus_;
        scalar yieldStrain_;
        scalar flowRate_;
        bool objective_;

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

        //- A non-negative (or positive) parameter: required when the model
        //  is active, checked when given otherwise
        scalar readParameter
        (
            const dictionary& dict,
            const word& keyword,
            bool required,
            bool positive,
            scalar deflt
        ) const;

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

        bool elasticityActive() const { return elasticityActive_; }
        bool rigidityActive() const { return rigidityActive_; }
        bool frictionActive() const { return frictionActive_; }

        //- Any model on: otherwise the solver is plain interFoam
        bool active() const
        {
            return elasticityActive_ || rigidityActive_ || frictionActive_;
        }

        scalar modulus() const { return modulus_; }
        scalar yieldStrain() const { return yieldStrain_; }
        scalar flowRate() const { return flowRate_; }
        bool objective() const { return objective_; }
        scalar cohesion() const { return cohesion_; }
        scalar frictionCoefficient() const { return frictionCoefficient_; }
        equivalentStressType equivalentStress() const
        {
            return equivalentStress_;
        }
        bool frictionImplicit() const { return frictionImplicit_; }

        //- Re-read after a change of the file (runTimeModifiable)
        virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
