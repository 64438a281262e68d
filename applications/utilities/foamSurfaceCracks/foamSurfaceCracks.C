/*---------------------------------------------------------------------------*\
  Crevasse: surface cracks through an animation
-------------------------------------------------------------------------------
Application
    foamSurfaceCracks

Description
    Applies the surfaceCracks function object to the written times of a
    case, in time order: for each time the free surface is extracted, the
    cracks of the previous time are advected with the surface velocity,
    projected, kept through the re-tiling and reopened, then grown with this
    time's stress (thesis 3.5).

    Writes postProcessing/surfaceCracks/<time>/{surface,cracks}.vtp and
    cracks.state, and the .series files ParaView plays. Settings:
    system/surfaceCracksDict (docs/surfaceCracks.md).

    The first selected time continues from the crack state of the latest
    earlier time in postProcessing/surfaceCracks if there is one (-time
    '2:' after a run up to 2 goes on with its cracks); -fresh starts without.

Usage
    foamSurfaceCracks [-case dir] [-time ranges | -latestTime] [-fresh]
        [-dict surfaceCracksDict] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "surfaceCracks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Surface cracks over the written times: extract the free surface,"
        " carry the previous time's cracks onto it, grow them with this"
        " time's stress; settings in system/surfaceCracksDict"
    );
    timeSelector::addOptions(false, true);   // 0/ only with -withZero
    argList::addOption
    (
        "dict",
        "name",
        "The settings dictionary in system/ (default surfaceCracksDict)"
    );
    argList::addBoolOption
    (
        "fresh",
        "Start without cracks, not from an earlier time's crack state"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    instantList timeDirs = timeSelector::select0(runTime, args);
    if (timeDirs.empty())
    {
        FatalErrorInFunction
            << "No times selected in " << runTime.globalPath()
            << exit(FatalError);
    }

    #include "createMesh.H"

    dictionary functionDict;
    functionDict.add("type", functionObjects::surfaceCracks::typeName);
    functionDict.add("dict", args.opt<word>("dict", "surfaceCracksDict"));
    functionDict.add("restart", false);

    runTime.setTime(timeDirs[0], 0);
    functionObjects::surfaceCracks cracks("surfaceCracks", runTime, functionDict);
    if (!args.found("fresh"))
    {
        // The first selected time's frame is made again, from the one before
        cracks.restartFrom(timeDirs[0].value(), false);
    }

    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        Info<< nl << "Time = " << runTime.timeName() << endl;
        mesh.readUpdate();
        cracks.writeFrame();
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
