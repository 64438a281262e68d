#include "rheologyParameters.H"
#include "error.H"

#include <cmath>

Foam::scalar Foam::rheologyParameters::read
(
    const dictionary& dict,
    const word& keyword,
    sign condition,
    bool required,
    scalar deflt
)
{
    if (!required && !dict.found(keyword))
    {
        return deflt;
    }

    const scalar value = dict.get<scalar>(keyword);
    check(dict, keyword, value, condition);
    return value;
}


void Foam::rheologyParameters::check
(
    const dictionary& dict,
    const word& keyword,
    scalar value,
    sign condition,
    const string& where
)
{
    if (!std::isfinite(value))
    {
        // Before the sign: NaN fails every comparison, and an infinite
        // modulus or cohesion would overflow (SIGFPE) in the first step
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in " << dict.name()
            << " must be a finite number, not " << value;
        if (!where.empty())
        {
            FatalIOError<< " (" << where.c_str() << ")";
        }
        FatalIOError<< exit(FatalIOError);
    }

    bool valid = false;
    const char* requirement = "";
    switch (condition)
    {
        case sign::nonNegative:
            valid = (value >= 0);
            requirement = "non-negative";
            break;
        case sign::positive:
            valid = (value > 0);
            requirement = "positive";
            break;
        case sign::unitInterval:
            valid = (value >= 0 && value <= 1);
            requirement = "within [0, 1]";
            break;
    }

    if (!valid)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in " << dict.name()
            << " must be " << requirement << ", not " << value;
        if (!where.empty())
        {
            FatalIOError<< " (" << where.c_str() << ")";
        }
        FatalIOError<< exit(FatalIOError);
    }
}
