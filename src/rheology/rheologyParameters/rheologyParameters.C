#include "rheologyParameters.H"
#include "error.H"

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
    const bool positive = (condition == sign::positive);

    if (positive ? !(value > 0) : !(value >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in " << dict.name()
            << " must be " << (positive ? "positive" : "non-negative")
            << ", not " << value
            << exit(FatalIOError);
    }
    return value;
}
