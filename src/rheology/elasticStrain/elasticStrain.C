#include "elasticStrain.H"
#include "rheologyParameters.H"
#include "Switch.H"

Foam::elasticStrain::elasticStrain
(
    const fvMesh& mesh,
    const word& alphaName,
    const dictionary& dict
)
:
    mesh_(mesh),
    alphaName_(alphaName),
    active_(false),
    modulus_(0),
    yieldStrain_(0),
    flowRate_(0),
    objective_(true)
{
    read(dict);
}


void Foam::elasticStrain::read(const dictionary& dict)
{
    using rheologyParameters::sign;
    active_ = dict.get<Switch>("active");
    modulus_ =
        rheologyParameters::read(dict, "modulus", sign::positive, active_);
    yieldStrain_ =
        rheologyParameters::read(dict, "yieldStrain", sign::nonNegative, active_);
    flowRate_ =
        rheologyParameters::read(dict, "flowRate", sign::nonNegative, active_);
    objective_ = dict.getOrDefault<Switch>("objective", true);
}
