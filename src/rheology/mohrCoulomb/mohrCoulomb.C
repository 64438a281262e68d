#include "mohrCoulomb.H"
#include "rheologyParameters.H"

Foam::mohrCoulomb::mohrCoulomb
(
    const fvMesh& mesh,
    const dictionary& dict,
    bool required,
    bool withTemperature
)
:
    cohesion_
    (
        mesh, "cohesion", dimPressure, rheologyParameters::sign::nonNegative
    ),
    frictionCoefficient_(0),
    measure_()
{
    read(dict, required, withTemperature);
}


Foam::wordList Foam::mohrCoulomb::keywords()
{
    return
    {
        "cohesion", "cohesionCoeffs",
        "frictionCoefficient",
        "equivalentStress"
    };
}


void Foam::mohrCoulomb::read
(
    const dictionary& dict,
    bool required,
    bool withTemperature
)
{
    using rheologyParameters::sign;
    cohesion_.read(dict, required, withTemperature);
    frictionCoefficient_ = rheologyParameters::read
    (
        dict, "frictionCoefficient", sign::nonNegative, required
    );
    if (required && !dict.found("equivalentStress"))
    {
        // Reported by get<word>, naming the keyword and the file
        dict.get<word>("equivalentStress");
    }
    measure_ = equivalentStress::New(dict);
}
