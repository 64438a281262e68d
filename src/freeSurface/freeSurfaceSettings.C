/*---------------------------------------------------------------------------*\
  Crevasse: free-surface extraction for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "freeSurfaceSettings.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "dictionaryKeywords.H"
#include "phaseDensity.H"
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


// A dictionary of constant/: the solver's own copy when the settings are
// made inside a solver (the surfaceCracks function object: the solver read
// rheologyProperties and transportProperties once), else the file
Foam::dictionary caseDict(const Foam::Time& runTime, const Foam::word& name)
{
    const Foam::objectRegistry* meshPtr =
        runTime.cfindObject<Foam::objectRegistry>
        (
            Foam::polyMesh::defaultRegion
        );
    if (meshPtr && meshPtr->foundObject<Foam::IOdictionary>(name))
    {
        return meshPtr->lookupObject<Foam::IOdictionary>(name);
    }
    return readOptionalDict(runTime, name, runTime.constant());
}


// A positive finite number of the dictionary, if given: a FatalIOError
// naming the file and keyword otherwise
void readPositive
(
    const Foam::dictionary& dict,
    const Foam::fileName& dictPath,
    const Foam::word& keyword,
    Foam::scalar& value
)
{
    if (dict.readIfPresent(keyword, value) && !(value > 0 && value < Foam::GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in " << dictPath << ": " << value
            << " is not a positive finite number" << Foam::exit(Foam::FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::freeSurfaceSettings::readAlphaName(const dictionary& dict)
{
    if (dict.readIfPresent("field", alphaName))
    {
        return;
    }
    word phase;
    if (!rheologyDict.readIfPresent("phase", phase))
    {
        FatalIOErrorInFunction(dict)
            << "No 'field' in system/" << dictName << " and no 'phase' in "
            << "constant/rheologyProperties: name the volume fraction "
            << "field of the dense phase with 'field'"
            << exit(FatalIOError);
    }
    alphaName = "alpha." + phase;
}


void Foam::freeSurfaceSettings::readFormats(const dictionary& dict)
{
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
    writeObj(false),
    rheologyDict(),
    transportDict()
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

    // The case's dictionaries, read once here
    rheologyDict = caseDict(runTime, "rheologyProperties");
    transportDict = caseDict(runTime, "transportProperties");

    readAlphaName(dict);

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

    readPositive(dict, dictPath, "rho", rho);
    readPositive(dict, dictPath, "deltaT", deltaT);
    readFormats(dict);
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
            const bool haveDensity =
                rho > 0 || phaseDensity::given(transportDict, phaseName());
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


Foam::scalar Foam::freeSurfaceSettings::denseDensity() const
{
    if (rho > 0)
    {
        return rho;
    }

    const word phase(phaseName());
    const scalar value = phaseDensity::read(transportDict, phase, -1);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(transportDict)
            << "stress strainRate needs the density of phase '" << phase
            << "': give 'rho' in system/" << dictName << " or "
            << phase << " { rho ...; } in constant/transportProperties"
            << exit(FatalIOError);
    }
    return value;
}


// ************************************************************************* //
