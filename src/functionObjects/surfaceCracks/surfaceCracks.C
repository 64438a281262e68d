/*---------------------------------------------------------------------------*\
  Crevasse: surface cracks through an animation
\*---------------------------------------------------------------------------*/

#include "surfaceCracks.H"
#include "freeSurfaceExtraction.H"
#include "freeSurfaceAssembly.H"
#include "clockTime.H"
#include "OSspecific.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(surfaceCracks, 0);
    addToRunTimeSelectionTable(functionObject, surfaceCracks, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::word Foam::functionObjects::surfaceCracks::stateTimeName
(
    const scalar time,
    const bool inclusive
) const
{
    word best;
    scalar bestTime = -GREAT;
    // Time folders compare by value; a small tolerance for their names
    const scalar tol = 1e-9*max(mag(time), scalar(1));
    for (const fileName& sub : readDir(outputDir_, fileName::DIRECTORY))
    {
        scalar t = 0;
        if (!readScalar(sub, t) || !isFile(outputDir_/sub/"cracks.state"))
        {
            continue;
        }
        const bool allowed = inclusive ? t <= time + tol : t < time - tol;
        if (allowed && t > bestTime)
        {
            bestTime = t;
            best = sub;
        }
    }
    return best;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::surfaceCracks::surfaceCracks
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    dictName_("surfaceCracksDict"),
    settings_(),
    tracker_(),
    outputDir_(runTime.globalPath()/"postProcessing"/name)
{
    read(dict);
    restartFrom(runTime.value(), true);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::surfaceCracks::~surfaceCracks()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::surfaceCracks::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    dict.readIfPresent("dict", dictName_);

    settings_.reset(new freeSurfaceSettings(time_, dictName_));

    const fileName dictFile(time_.globalPath()/"system"/dictName_);
    if (!isFile(dictFile))
    {
        FatalIOErrorInFunction(dict)
            << "No " << dictFile << ": the settings of " << type()
            << " (a dictionary with sub-dictionaries retile, cracks and"
            << " tracking)" << exit(FatalIOError);
    }
    if (Pstream::master())
    {
        try
        {
            tracker_.reset(new crevasse::tracking::CrackTracker(dictFile));
        }
        catch (const std::exception& error)
        {
            FatalErrorInFunction
                << error.what() << exit(FatalError);
        }
        Info<< type() << ' ' << name() << ": surface "
            << settings_->alphaName << " = " << settings_->isoValue
            << ", stress "
            << freeSurfaceSettings::stressTypeNames[settings_->stress] << nl
            << "    " << tracker_->describeSettings().c_str() << nl;
    }
    return true;
}


bool Foam::functionObjects::surfaceCracks::restartFrom
(
    const scalar time,
    const bool inclusive
)
{
    bool restarted = false;
    if (Pstream::master())
    {
        tracker_->clearState();
        const word stateTime(stateTimeName(time, inclusive));
        if (!stateTime.empty())
        {
            const fileName state(outputDir_/stateTime/"cracks.state");
            try
            {
                tracker_->loadState(state);
            }
            catch (const std::exception& error)
            {
                FatalErrorInFunction
                    << error.what() << exit(FatalError);
            }
            Info<< type() << ' ' << name() << ": continuing the cracks of "
                << state << nl;
            restarted = true;
        }
    }
    return returnReduce(restarted, orOp<bool>());
}


bool Foam::functionObjects::surfaceCracks::execute()
{
    return true;
}


bool Foam::functionObjects::surfaceCracks::write()
{
    writeFrame();
    return true;
}


void Foam::functionObjects::surfaceCracks::writeFrame()
{
    const scalar time = time_.value();
    bool skip = false;
    if (Pstream::master())
    {
        skip = tracker_->hasState() && !(time > tracker_->stateTime());
    }
    Pstream::scatter(skip);
    if (skip)
    {
        Info<< type() << ' ' << name() << ": time " << time_.timeName()
            << " is not after the last frame's: skipped" << nl;
        return;
    }

    Info<< type() << ' ' << name() << ": frame at time " << time_.timeName()
        << nl;

    clockTime clock;
    const freeSurfacePiece piece(extractFreeSurface(mesh_, *settings_));
    // Round-off between the two sides of a processor face is far below this
    const scalar weldTolerance = 1e-10*mesh_.bounds().mag();
    const crevasse::TriangleMesh surface
    (
        gatherFreeSurface(piece, weldTolerance)
    );
    const scalar extractTime = clock.timeIncrement();

    if (!Pstream::master())
    {
        return;
    }

    crevasse::tracking::Frame frame;
    try
    {
        frame = tracker_->advance(surface, time);
    }
    catch (const std::exception& error)
    {
        FatalErrorInFunction
            << "Time " << time_.timeName() << ": " << error.what()
            << exit(FatalError);
    }
    const crevasse::tracking::FrameStatistics& stats = frame.statistics;

    const fileName timeDir(outputDir_/time_.timeName());
    writeFreeSurface(frame.surface, timeDir/"surface.vtp");
    writeFreeSurface(frame.cracks, timeDir/"cracks.vtp");
    try
    {
        tracker_->saveState(timeDir/"cracks.state");
    }
    catch (const std::exception& error)
    {
        FatalErrorInFunction << error.what() << exit(FatalError);
    }
    writeFreeSurfaceSeries(outputDir_, "surface.vtp");
    writeFreeSurfaceSeries(outputDir_, "cracks.vtp");

    const scalar kept =
        stats.previousLength > 0 ? stats.keptLength/stats.previousLength : 1;
    Info<< "    tracked " << stats.trackedPoints << " crack points ("
        << stats.lostPoints << " lost with the surface), kept "
        << 100*kept << " % of the crack length " << stats.previousLength
        << " (edges restored by flips " << stats.restoredEdges
        << ", along paths " << stats.reroutedEdges
        << ", missing " << stats.missingEdges << ")" << nl
        << "    grown: " << stats.splits << " splits, " << stats.cracks
        << " cracks, length " << stats.crackLength << nl
        << "    surface: " << stats.vertices << " vertices re-tiled, "
        << stats.triangles << " triangles cut, edge length "
        << stats.expectedEdgeLength << nl
        << "    seconds: extract " << extractTime;
    for (const auto& phase : stats.seconds)
    {
        Info<< ", " << phase.first.c_str() << ' ' << phase.second;
    }
    Info<< ", write " << clock.timeIncrement() << nl;
}


// ************************************************************************* //
