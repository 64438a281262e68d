/*---------------------------------------------------------------------------*\
  Crevasse: free-surface extraction for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "freeSurfaceSettings.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "dictionaryKeywords.H"
#include "floatingPointTrapsOff.H"
#include "OSspecific.H"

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

// A dictionary in the case that may be absent: empty then. One that is
// there but is a folder or has no FoamFile header is a FatalIOError (not
// the defaults); read without the overflow trap (floatingPointTrapsOff.H)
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

    // The case's own file (in parallel the processors read it there too)
    const Foam::fileName path(runTime.globalPath()/instance/name);
    if (Foam::isDir(path))
    {
        Foam::FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
            << path << " is a folder, not a dictionary"
            << Foam::exit(Foam::FatalIOError);
    }
    if (!Foam::isFile(path))
    {
        return Foam::dictionary();
    }
    if (!io.typeHeaderOk<Foam::IOdictionary>(true))
    {
        Foam::FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
            << "Cannot read " << path << ": not an OpenFOAM dictionary"
            << " (no FoamFile header, or not readable)"
            << Foam::exit(Foam::FatalIOError);
    }
    const Foam::floatingPointTrapsOff noTraps;
    return Foam::IOdictionary(io);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wordList Foam::freeSurfaceSettings::keywords()
{
    return
    {
        "field",
        "isoValue",
        "velocity",
        "stress",
        "elasticStress",
        "pressure",
        "rho",
        "deltaT",
        "formats"
    };
}


Foam::freeSurfaceSettings::freeSurfaceSettings
(
    const Time& runTime,
    const word& dictName,
    const wordList& otherKeywords
)
:
    dictName(dictName),
    dictPath(runTime.globalPath()/runTime.system()/dictName),
    alphaName(),
    isoValue(0.5),
    velocityName("U"),
    stress(stressType::elastic),
    stressGiven(false),
    elasticStressGiven(false),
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
    else
    {
        dictPath = dict.name();
    }
    dictionaryKeywords::check
    (
        dict,
        dictionaryKeywords::join({keywords(), otherKeywords})
    );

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
            << "Entry 'isoValue' in " << dictPath << ": " << isoValue
            << " is not in (0, 1)" << exit(FatalIOError);
    }

    dict.readIfPresent("velocity", velocityName);
    stressGiven = dict.found("stress");
    stress = stressTypeNames.lookupOrDefault("stress", dict, stressType::elastic);
    elasticStressGiven = dict.readIfPresent("elasticStress", elasticName);
    dict.readIfPresent("pressure", pressureName);

    if (dict.readIfPresent("rho", rho) && !(rho > 0 && rho < GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rho' in " << dictPath << ": " << rho
            << " is not a positive finite number" << exit(FatalIOError);
    }
    if (dict.readIfPresent("deltaT", deltaT) && !(deltaT > 0 && deltaT < GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'deltaT' in " << dictPath << ": " << deltaT
            << " is not a positive finite number" << exit(FatalIOError);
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
                << "Unknown format '" << format << "' in 'formats' of "
                << dictPath << ": vtp and obj are known"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace
{

// Whether field name of FieldType is registered or in the current time
template<class FieldType>
bool fieldThere(const Foam::fvMesh& mesh, const Foam::word& name)
{
    if (mesh.foundObject<FieldType>(name))
    {
        return true;
    }
    Foam::IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
    return Foam::returnReduce
    (
        io.typeHeaderOk<FieldType>(true), Foam::andOp<bool>()
    );
}

} // End anonymous namespace


void Foam::freeSurfaceSettings::checkFields(const fvMesh& mesh)
{
    const word where
    (
        mesh.foundObject<volScalarField>(alphaName)
      ? word("the registry of the run")
      : word("time " + mesh.time().timeName())
    );
    auto missing = [&](const word& keyword, const word& name, const word& type)
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, dictPath)
            << "Entry '" << keyword << "' in " << dictPath << " names the "
            << type << " " << name << ", which is not in " << where
            << " of " << mesh.time().globalPath()
            << exit(FatalIOError);
    };

    if (!fieldThere<volScalarField>(mesh, alphaName))
    {
        missing("field", alphaName, volScalarField::typeName);
    }
    if (!fieldThere<volVectorField>(mesh, velocityName))
    {
        missing("velocity", velocityName, volVectorField::typeName);
    }

    const bool elastic =
        stress == stressType::elastic || stress == stressType::pressureElastic;
    if (elastic && !fieldThere<volSymmTensorField>(mesh, elasticName))
    {
        if (!stressGiven && !elasticStressGiven)
        {
            // The default stress: a case without elasticity (or its time 0)
            // has no elastic stress. The strain-rate estimate needs the
            // density; without it there is no stress to sample
            const dictionary transport
            (
                readOptionalDict
                (
                    mesh.time(), "transportProperties", mesh.time().constant()
                )
            );
            const dictionary* phaseDict = transport.findDict(phaseName());
            const bool haveDensity =
                rho > 0 || (phaseDict && phaseDict->found("rho"));
            stress = haveDensity ? stressType::strainRate : stressType::none;
            Info<< "Note: no elastic stress " << elasticName << " in " << where
                << " (elasticity off?): the default 'stress elastic' of "
                << dictPath << " falls back to 'stress "
                << stressTypeNames[stress] << "'" << nl;
            return;
        }
        missing
        (
            elasticStressGiven ? "elasticStress" : "stress",
            elasticName,
            volSymmTensorField::typeName
        );
    }
    if
    (
        stress == stressType::pressureElastic
     && !fieldThere<volScalarField>(mesh, pressureName)
    )
    {
        missing("pressure", pressureName, volScalarField::typeName);
    }
}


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
