/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::rheologyModel

Description
    The interface of a run-time selectable rheology model of the dense
    phase (docs/architecture.md, docs/newModel.md). A model is selected by
    the keyword of its sub-dictionary in constant/rheologyProperties, which
    is its TypeName:
    \verbatim
    herschelBulkley         // the model's TypeName
    {
        active      true;   // optional (default true): false switches it off
        ...                 // the model's parameters, listed in keywords()
    }
    \endverbatim
    A sub-dictionary present builds the model; 'active false;' switches it
    off (its parameters are then checked if given, not required). This is
    the rule of every sub-dictionary of the file (readActive()).

    The model gets the solver's fields as references (rheologyFields) and
    supplies, per time step:
    - divStress(U): its stress in the momentum equation of ddt(rho, U) form,
      added as UEqn -= divStress(U);
    - correct(): after the PIMPLE loop, its own state (default nothing);
    - deltaTFactor(): the largest factor the time step may grow by for its
      stability limits (default GREAT: none);
    - stress(): its (deviatoric) stress [Pa], for the written 'stress' field
      and the normal load of coulombFriction walls.

    A new model: copy src/rheology/herschelBulkley, rename, add its .C to
    src/rheology/Make/files (docs/newModel.md).

SourceFiles
    rheologyModel.C

\*---------------------------------------------------------------------------*/

#ifndef rheologyModel_H
#define rheologyModel_H

#include "rheologyFields.H"
#include "fvMatrices.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class rheologyModel
{
protected:

    // Protected data

        //- The fields of the solver
        const rheologyFields& fields_;

        //- Switched on (readActive)
        bool active_;


public:

    //- Runtime type information
    TypeName("rheologyModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            rheologyModel,
            dictionary,
            (const rheologyFields& fields, const dictionary& dict),
            (fields, dict)
        );


    // Constructors

        //- Construct; reads 'active' (the derived model reads the rest)
        rheologyModel(const rheologyFields& fields, const dictionary& dict);

        //- The model of the sub-dictionary dict, whose keyword 'type' is
        //  (a FatalIOError naming the file and the valid models otherwise)
        static autoPtr<rheologyModel> New
        (
            const word& type,
            const rheologyFields& fields,
            const dictionary& dict
        );

        //- Whether type is a selectable model (a sub-dictionary keyword)
        static bool selectable(const word& type);

        //- The selectable models
        static wordList types();

        //- The on/off rule of every sub-dictionary of rheologyProperties:
        //  'active' is optional and defaults to true
        static bool readActive(const dictionary& dict);


    //- Destructor
    virtual ~rheologyModel() = default;


    // Member Functions

        bool active() const { return active_; }

        //- The keywords of the sub-dictionary (the check of unknown ones,
        //  dictionaryKeywords.H); 'active' is always allowed
        virtual wordList keywords() const = 0;

        //- Re-read the sub-dictionary: the base checks for unknown
        //  keywords (FatalIOError naming the nearest valid one) and reads
        //  'active'; a derived read() calls it first, and the derived
        //  constructor calls read()
        virtual void read(const dictionary& dict);

        //- After the PIMPLE loop
        virtual void correct() {}

        //- The model's stress in the momentum equation: UEqn -= divStress(U)
        virtual tmp<fvVectorMatrix> divStress(volVectorField& U) const = 0;

        //- Largest factor by which the time step may change
        virtual scalar deltaTFactor() const { return GREAT; }

        //- The model's (deviatoric) stress [Pa]
        virtual tmp<volSymmTensorField> stress() const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
