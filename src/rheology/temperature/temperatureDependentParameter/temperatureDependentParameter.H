/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::temperatureDependentParameter

Description
    A parameter of the rheology (modulus, yieldStrain, cohesion) that may be
    a function of the temperature T of the dense phase, held per cell as a
    volScalarField.

    The keyword is read as a Function1 of T, so a plain number keeps working
    and any run-time selectable Function1 type may be used:
    \verbatim
    modulus     2e5;                            // uniform
    modulus     table ((1000 1e6) (1400 2e3));  // (T value) pairs
    modulus     { type solidification; liquidValue 2e3; solidValue 1e6;
                  liquidTemperature 1400; solidTemperature 1000; }
    \endverbatim
    A constant is uniform: the field holds it everywhere and is not written.
    Any other function needs the temperature model
    (temperature { active true; }): the field is evaluated from T after each
    temperature step (boundary values from the boundary values of T) and
    written with the other fields under the name of the keyword. Every value
    is checked against the parameter's condition (>= 0 or > 0): a bad one is
    a FatalIOError naming the dictionary, the keyword and the temperature.

SourceFiles
    temperatureDependentParameter.C

\*---------------------------------------------------------------------------*/

#ifndef temperatureDependentParameter_H
#define temperatureDependentParameter_H

#include "Function1.H"
#include "volFields.H"
#include "rheologyParameters.H"

namespace Foam
{

class temperatureDependentParameter
{
    // Private data

        const word keyword_;

        const rheologyParameters::sign condition_;

        //- A copy of the dictionary it was read from (for error messages)
        dictionary dict_;

        //- The function of T; null when the keyword was not given
        autoPtr<Function1<scalar>> function_;

        //- The value when the function is a constant (or absent)
        scalar uniformValue_;

        //- Not a constant: evaluated from T
        bool varying_;

        //- The value per cell
        volScalarField field_;


    // Private Member Functions

        //- Evaluate the function at T, checking every value
        tmp<scalarField> evaluate(const scalarField& T) const;

        //- FatalIOError naming dict and keyword when the value is the word
        //  nan or inf (not a number, not a function type)
        void checkNotNumberWord(const dictionary& dict) const;

        temperatureDependentParameter
        (
            const temperatureDependentParameter&
        ) = delete;
        void operator=(const temperatureDependentParameter&) = delete;


public:

    // Constructors

        //- A uniform zero field named after the keyword, of the given
        //  dimensions; read() sets it
        temperatureDependentParameter
        (
            const fvMesh& mesh,
            const word& keyword,
            const dimensionSet& dims,
            rheologyParameters::sign condition
        );


    // Member Functions

        //- Read the keyword from dict. Required: missing is a FatalIOError;
        //  otherwise missing gives zero. A function of T (not a constant)
        //  needs withTemperature, else it is a FatalIOError.
        void read(const dictionary& dict, bool required, bool withTemperature);

        //- A function of T (not uniform)
        bool varying() const { return varying_; }

        //- The uniform value (only meaningful when !varying())
        scalar uniformValue() const { return uniformValue_; }

        //- Evaluate from the temperature field (no-op when uniform)
        void update(const volScalarField& T);

        const volScalarField& field() const { return field_; }

        //- For modifiers applied after update() (e.g. a crack mask)
        volScalarField& field() { return field_; }

        //- The value in a cell
        scalar operator[](const label celli) const { return field_[celli]; }
};

} // End namespace Foam

#endif

// ************************************************************************* //
