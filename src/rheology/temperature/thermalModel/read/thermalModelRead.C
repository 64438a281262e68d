/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The 'temperature' dictionary of thermalModel: its keywords, the checked
    parameters (rheologyParameters::read) and the field T of the start time.

\*---------------------------------------------------------------------------*/

#include "thermalModel.H"
#include "rheologyParameters.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::thermalModel::makeField(const dictionary& dict)
{
    if (TPtr_)
    {
        return;
    }

    const fvMesh& mesh = fields_.mesh;
    IOobject TIO
    (
        "T",
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );

    if (!TIO.typeHeaderOk<volScalarField>(true))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'active' in " << dict.name() << " switches the"
            << " temperature on, but there is no field T in "
            << mesh.time().timeName() << nl
            << "    give the initial temperature [K] in "
            << TIO.objectPath()
            << exit(FatalIOError);
    }

    Info<< "Reading temperature T" << endl;
    TPtr_.reset(new volScalarField(TIO, mesh));

    if (TPtr_->dimensions() != dimTemperature)
    {
        FatalIOErrorInFunction(dict)
            << "The field T in " << mesh.time().timeName()
            << " has dimensions " << TPtr_->dimensions()
            << ", not of a temperature [0 0 0 1 0 0 0]"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::thermalModel::keywordList()
{
    return
    {
        "active",
        "conductivity",
        "specificHeat",
        "heatTransferCoefficient",
        "emissivity",
        "ambientTemperature"
    };
}


void Foam::thermalModel::read(const dictionary& dict)
{
    rheologyModel::read(dict);

    using rheologyParameters::sign;
    conductivity_ = rheologyParameters::read
    (
        dict, "conductivity", sign::nonNegative, active_
    );
    specificHeat_ = rheologyParameters::read
    (
        dict, "specificHeat", sign::positive, active_, 1
    );
    heatTransferCoefficient_ = rheologyParameters::read
    (
        dict, "heatTransferCoefficient", sign::nonNegative, active_
    );
    emissivity_ = rheologyParameters::read
    (
        dict, "emissivity", sign::unitInterval, false, 0
    );
    ambientTemperature_ = rheologyParameters::read
    (
        dict, "ambientTemperature", sign::positive, active_, 1
    );

    if (active_)
    {
        if (!(density_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "The temperature in " << dict.name() << " needs the"
                << " positive density 'rho' of the dense phase in"
                << " constant/transportProperties, not " << density_
                << exit(FatalIOError);
        }
        makeField(dict);
    }
}


// ************************************************************************* //
