#include "mohrCoulomb.H"
#include "rheologyParameters.H"

Foam::mohrCoulomb::mohrCoulomb(const dictionary& dict, bool required)
:
    cohesion_(0),
    frictionCoefficient_(0),
    measure_()
{
    read(dict, required);
}


void Foam::mohrCoulomb::read(const dictionary& dict, bool required)
{
    using rheologyParameters::sign;
    cohesion_ =
        rheologyParameters::read(dict, "cohesion", sign::nonNegative, required);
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
