/*---------------------------------------------------------------------------*\
  Crevasse: free-surface extraction for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "freeSurfaceSettings.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::freeSurfaceSettings::stressType>
Foam::freeSurfaceSettings::stressTypeNames
({
    { stressType::none, "none" },
    { stressType::elastic, "elastic" },
    { stressType::pressureElastic, "pressureElastic" },
    { stressType::strainRate, "strainRate" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// A dictionary in the case that may be absent: empty then
Foam::dictionary readOptionalDict
(
    const Foam::Time& runTime,
    const Foam::word& name,
    const Foam::fileName& instance
)
{
    Foam::IOobject io
    (
        name,
        instance,
        runTime,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );

    if (!io.typeHeaderOk<Foam::IOdictionary>(true))
    {
        return Foam::dictionary();
    }
    return Foam::IOdictionary(io);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurfaceSettings::freeSurfaceSettings
(
    const Time& runTime,
    const word& dictName
)
:
    dictName(dictName),
    alphaName(),
    isoValue(0.5),
    velocityName("U"),
    stress(stressType::elastic),
    elasticName("sigmaE"),
    pressureName("p"),
    rho(-1),
    deltaT(-1),
    writeObj(false)
{
    const dictionary dict
    (
        readOptionalDict(runTime, dictName, runTime.system())
    );

    if (dict.empty())
    {
        Info<< "No system/" << dictName << ": using the defaults" << nl;
    }

    if (!dict.readIfPresent("field", alphaName))
    {
        const dictionary rheology
        (
            readOptionalDict
            (
                runTime,
                "rheologyProperties",
                runTime.constant()
            )
        );
        word phase;
        if (!rheology.readIfPresent("phase", phase))
        {
            FatalIOErrorInFunction(dict)
                << "No 'field' in system/" << dictName << " and no 'phase' in "
                << "constant/rheologyProperties: name the volume fraction "
                << "field of the dense phase with 'field'"
                << exit(FatalIOError);
        }
        alphaName = "alpha." + phase;
    }

    dict.readIfPresent("isoValue", isoValue);
    if (!(isoValue > 0 && isoValue < 1))
    {
        FatalIOErrorInFunction(dict)
            << "isoValue " << isoValue << " is not in (0, 1)"
            << exit(FatalIOError);
    }

    dict.readIfPresent("velocity", velocityName);
    stress = stressTypeNames.lookupOrDefault("stress", dict, stressType::elastic);
    dict.readIfPresent("elasticStress", elasticName);
    dict.readIfPresent("pressure", pressureName);

    if (dict.readIfPresent("rho", rho) && !(rho > 0))
    {
        FatalIOErrorInFunction(dict)
            << "rho " << rho << " is not positive" << exit(FatalIOError);
    }
    if (dict.readIfPresent("deltaT", deltaT) && !(deltaT > 0))
    {
        FatalIOErrorInFunction(dict)
            << "deltaT " << deltaT << " is not positive" << exit(FatalIOError);
    }

    wordList formats(1, word("vtp"));
    dict.readIfPresent("formats", formats);
    for (const word& format : formats)
    {
        if (format == "obj")
        {
            writeObj = true;
        }
        else if (format != "vtp")
        {
            FatalIOErrorInFunction(dict)
                << "Unknown format '" << format << "' in 'formats': "
                << "vtp and obj are known" << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::word Foam::freeSurfaceSettings::phaseName() const
{
    return alphaName.ext().empty() ? alphaName : alphaName.ext();
}


Foam::scalar Foam::freeSurfaceSettings::denseDensity(const Time& runTime) const
{
    if (rho > 0)
    {
        return rho;
    }

    const dictionary transport
    (
        readOptionalDict(runTime, "transportProperties", runTime.constant())
    );
    const word phase(phaseName());
    const dictionary* phaseDict = transport.findDict(phase);
    scalar value = -1;
    if (!phaseDict || !phaseDict->readIfPresent("rho", value) || !(value > 0))
    {
        FatalIOErrorInFunction(transport)
            << "stress strainRate needs the density of phase '" << phase
            << "': give 'rho' in system/" << dictName << " or "
            << phase << " { rho ...; } in constant/transportProperties"
            << exit(FatalIOError);
    }
    return value;
}


// ************************************************************************* //
