/*---------------------------------------------------------------------------*\
  Crevasse: free-surface extraction for OpenFOAM
-------------------------------------------------------------------------------
Application
    foamFreeSurface

Description
    Extracts the free surface of the dense phase, the iso-surface
    alpha = 0.5, as a closed (where the material does not touch the domain
    boundary) 2-manifold triangle mesh without zero-area triangles, with the
    velocity sampled at its vertices (point field "U") and the chosen stress
    at its triangle centres (triangle field "stress", a symmetric tensor;
    thesis 3.3.6). Triangles are counter-clockwise seen from outside the
    dense phase: normals point out of it.

    Writes postProcessing/freeSurface/<time>/surface.vtp (and surface.obj
    on request) and postProcessing/freeSurface/surface.vtp.series, which
    ParaView opens as a time series. In parallel the pieces of the
    processors are welded into one surface on the master.

    Settings: system/freeSurfaceDict (see freeSurfaceSettings.H and
    docs/freeSurface.md).

Usage
    foamFreeSurface [-case dir] [-time ranges | -latestTime] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "clockTime.H"

#include "freeSurfaceSettings.H"
#include "freeSurfaceExtraction.H"
#include "freeSurfaceAssembly.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Extract the free surface alpha = 0.5 of the dense phase as a closed"
        " 2-manifold triangle mesh with the velocity at its vertices and the"
        " stress at its triangle centres; settings in system/freeSurfaceDict"
    );
    timeSelector::addOptions(true, false);

    #include "setRootCase.H"
    #include "createTime.H"

    instantList timeDirs = timeSelector::select0(runTime, args);

    #include "createMesh.H"

    const freeSurfaceSettings settings(runTime);
    Info<< "Surface " << settings.alphaName << " = " << settings.isoValue
        << ", velocity " << settings.velocityName
        << ", stress "
        << freeSurfaceSettings::stressTypeNames[settings.stress] << nl;

    const fileName outputDir
    (
        runTime.globalPath()/"postProcessing"/"freeSurface"
    );

    // Round-off between the two sides of a processor face is far below
    // this; distinct iso points are at least ~1e-6 cell sizes apart
    const scalar weldTolerance = 1e-10*mesh.bounds().mag();

    // The fields named in the settings at every selected time, before
    // anything is written (a default 'stress elastic' without an elastic
    // stress falls back, saying so)
    List<freeSurfaceSettings::stressType> stressAt(timeDirs.size());
    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        freeSurfaceSettings timeSettings(settings);
        timeSettings.checkFields(mesh);
        stressAt[timei] = timeSettings.stress;
    }

    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        Info<< nl << "Time = " << runTime.timeName() << endl;

        mesh.readUpdate();

        freeSurfaceSettings timeSettings(settings);
        timeSettings.stress = stressAt[timei];

        clockTime clock;
        const freeSurfacePiece piece(extractFreeSurface(mesh, timeSettings));
        const scalar extractTime = returnReduce(clock.timeIncrement(), maxOp<scalar>());
        const scalar denseVolume = returnReduce(piece.denseVolume, sumOp<scalar>());
        const scalar maxAlpha = returnReduce(piece.maxAlpha, maxOp<scalar>());

        const crevasse::TriangleMesh surface
        (
            gatherFreeSurface(piece, weldTolerance)
        );
        const scalar gatherTime = clock.timeIncrement();

        if (Pstream::master())
        {
            if (surface.empty())
            {
                Info<< "    no free surface: "
                    << (maxAlpha < settings.isoValue
                        ? "no dense phase" : "no interface")
                    << " (largest " << settings.alphaName << " "
                    << maxAlpha << "); writing an empty surface" << nl;
            }
            else
            {
                reportFreeSurface(surface, denseVolume);
            }

            const fileName timeDir(outputDir/runTime.timeName());
            writeFreeSurface(surface, timeDir/"surface.vtp");
            if (timeSettings.writeObj)
            {
                writeFreeSurface(surface, timeDir/"surface.obj");
            }
            Info<< "    seconds: fields and extraction " << extractTime
                << ", gather and weld " << gatherTime
                << ", write " << clock.timeIncrement() << nl;
        }
    }

    if (Pstream::master() && timeDirs.size())
    {
        writeFreeSurfaceSeries(outputDir);
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
