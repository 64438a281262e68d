/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "solidification.H"
#include "Switch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace Function1Types
{
    makeScalarFunction1(solidification);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::Function1Types::solidification::read(const dictionary& coeffs)
{
    liquidValue_ = coeffs.get<scalar>("liquidValue");
    solidValue_ = coeffs.get<scalar>("solidValue");
    liquidTemperature_ = coeffs.get<scalar>("liquidTemperature");
    solidTemperature_ = coeffs.get<scalar>("solidTemperature");

    const word interpolation =
        coeffs.getOrDefault<word>("interpolation", "logarithmic");
    if (interpolation != "logarithmic" && interpolation != "linear")
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'interpolation' in " << coeffs.name() << " is '"
            << interpolation << "'; valid: logarithmic, linear"
            << exit(FatalIOError);
    }
    logarithmic_ = (interpolation == "logarithmic");

    if (!(solidTemperature_ < liquidTemperature_))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'solidTemperature' in " << coeffs.name()
            << " (" << solidTemperature_ << ") must be below"
            << " 'liquidTemperature' (" << liquidTemperature_ << ")"
            << exit(FatalIOError);
    }

    if (logarithmic_)
    {
        const char* bad =
            !(liquidValue_ > 0) ? "liquidValue"
          : !(solidValue_ > 0) ? "solidValue"
          : nullptr;
        if (bad)
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry '" << bad << "' in " << coeffs.name()
                << " must be positive for 'interpolation logarithmic'"
                << " (use 'interpolation linear' for a zero value)"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::Function1Types::solidification::solidification
(
    const word& entryName,
    const dictionary& dict
)
:
    Function1<scalar>(entryName),
    liquidValue_(0),
    solidValue_(0),
    liquidTemperature_(0),
    solidTemperature_(0),
    logarithmic_(true)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::Function1Types::solidification::value(const scalar T) const
{
    const scalar theta = min
    (
        max
        (
            (liquidTemperature_ - T)/(liquidTemperature_ - solidTemperature_),
            scalar(0)
        ),
        scalar(1)
    );
    const scalar s = theta*theta*(3 - 2*theta);

    if (logarithmic_)
    {
        return liquidValue_*Foam::pow(solidValue_/liquidValue_, s);
    }
    return liquidValue_ + (solidValue_ - liquidValue_)*s;
}


void Foam::Function1Types::solidification::writeData(Ostream& os) const
{
    Function1<scalar>::writeData(os);
    os  << token::END_STATEMENT << nl;

    os.beginBlock(word(this->name() + "Coeffs"));
    os.writeEntry("liquidValue", liquidValue_);
    os.writeEntry("solidValue", solidValue_);
    os.writeEntry("liquidTemperature", liquidTemperature_);
    os.writeEntry("solidTemperature", solidTemperature_);
    os.writeEntry
    (
        "interpolation",
        word(logarithmic_ ? "logarithmic" : "linear")
    );
    os.endBlock();
}


// ************************************************************************* //
