/*---------------------------------------------------------------------------*\
  Crevasse: surface cracks through an animation
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::surfaceCracks

Group
    grpCrevasseFunctionObjects

Description
    Surface cracks of the dense phase, carried from frame to frame (thesis
    3.5, 3.6). At each of its times (writeControl; default the write times)
    the free surface is extracted (as foamFreeSurface does), the cracks of
    the previous frame are advected with the surface velocity between the
    two times and projected onto the new surface, the surface is re-tiled
    with the crack points fixed, lost crack edges are restored, the cracks
    are reopened and grown with this time's stress
    (crevasse::tracking::CrackTracker).

    Writes, per time, to postProcessing/<name>/<time>/:
        surface.vtp     the cut surface (point fields U, crackDistance,
                        crackTip; triangle fields stress, crackStress)
        cracks.vtp      the crack edges as lines (point field U; line fields
                        crackId, crackLength)
        cracks.state    the crack points, edges, tips and velocities, from
                        which a later run continues
    and postProcessing/<name>/surface.vtp.series and cracks.vtp.series,
    which ParaView plays as an animation.

    Timing: one line per frame in the log,
    \verbatim
    surfaceCracks timing at 1.25 [s, cpu/clock]: extract 0.11/0.12,
        gather 0.01/0.01, retile 0.71, crack 0.20, track 0.06 (tracker
        0.97/0.98), write 0.04/0.04, frame 1.13/1.15
    \endverbatim
    (one line in the log): extract is the slowest processor's extraction
    of its piece, gather the master's gathering and welding (with the wait
    for the other processors), retile, crack and track the tracker's
    phases (clock only: re-tiling; growing the cracks; advecting,
    projecting and reopening the old cracks and the new state), tracker
    their sum, write the files of the frame. At the end of the run the
    frames' and the per-step advection's clock time and their share of the
    run's clock time are printed.

    Advection: inside a solver the crack points move with the velocity field
    every time step, with the dense phase's velocity alpha U / alpha
    (interpolationCellPoint at the points; forward Euler over each step), so
    the cracks follow the flow between the frames however it changes; the
    frame then only projects them onto the new surface.
    Applied to written times (foamSurfaceCracks), or with
    advectEveryStep false, they move with the surface velocities of the two
    frames (Heun's method over the interval).

    Feedback: inside a solver the crack edges are put into the mesh
    registry after every step and frame (publishCracks), where the rheology
    finds them when 'cracks { active true; }' is set in
    constant/rheologyProperties (crackFeedback.H).

    Restart: on construction the state of the latest time in
    postProcessing/<name> that is not after the start time is read back, so a
    restarted run continues with the same cracks. A state that is older than
    the start time (the run was killed after writing a time folder and
    before its frame), that holds another time than its folder's or whose
    points lie outside the mesh (another case's), or that cannot be read
    (truncated, empty, garbage) stops the run with a FatalIOError naming it
    and what to remove.

    Every error in the settings (system/surfaceCracksDict: an unknown
    keyword, a bad value, a field that is not there) is a FatalIOError at
    start-up, naming the file and the keyword.

    Runs in parallel: each processor extracts its piece, the master welds
    them and carries the cracks.

    Asynchronous (asynchronous true): the master hands the welded surface
    to the tracker on a worker thread and the solver goes on; the frame is
    finished (joined, its files written, its lines printed) at the next
    time step's execute(), before the crack points are advected, and at
    the end of the run. The frames are the same as without (the tracker
    gets the same surface and crack points); the rheology's crack feedback
    sees a frame's cracks one time step later (after the step during
    which the frame was made) instead of in that step.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        surfaceCracks
        {
            type            surfaceCracks;
            libs            ("libcrevasseSurfaceCracks.so");
            writeControl    writeTime;
            dict            surfaceCracksDict;  // in system/ (default)
            advectEveryStep true;               // default
            restart         true;               // default: continue the cracks
                                                // of an earlier run
            asynchronous    false;              // default: see below
        }
    }
    \endverbatim

    system/surfaceCracksDict: the surface keywords of system/freeSurfaceDict
    (field, isoValue, velocity, stress, ...; freeSurfaceSettings.H) and the
    sub-dictionaries retile, cracks and tracking (docs/surfaceCracks.md).

    foamSurfaceCracks applies the same to the written times of a case.

SourceFiles
    surfaceCracks.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_surfaceCracks_H
#define functionObjects_surfaceCracks_H

#include "fvMeshFunctionObject.H"
#include "freeSurfaceSettings.H"
#include "meshSearch.H"
#include "clockTime.H"
#include "Pair.H"
#include "autoPtr.H"
#include "boundBox.H"

#include "crevasse/tracking/crackTracker.hpp"

#include <exception>
#include <initializer_list>
#include <memory>
#include <thread>

namespace Foam
{
namespace functionObjects
{

class surfaceCracks
:
    public fvMeshFunctionObject
{
    // Private Data

        //- The settings dictionary, in system/
        word dictName_;

        //- Free-surface extraction settings (from the same dictionary)
        autoPtr<freeSurfaceSettings> settings_;

        //- The crack tracker (master only)
        std::unique_ptr<crevasse::tracking::CrackTracker> tracker_;

        //- postProcessing/<name>
        fileName outputDir_;

        //- Move the crack points with the velocity field every time step
        bool advectEveryStep_;

        //- Cell search for the advection (built on first use)
        autoPtr<meshSearch> search_;

        //- The tracker's part of a frame on a worker thread beside the
        //  solver (master only), finished at the next step
        bool asynchronous_;

        //- A frame handed to the tracker: its input and result
        struct pendingFrame
        {
            crevasse::TriangleMesh surface;
            scalar time = 0;
            word timeName;
            Pair<scalar> extractSeconds{0, 0};
            Pair<scalar> gatherSeconds{0, 0};
            Pair<scalar> trackerSeconds{0, 0};
            crevasse::tracking::Frame result;
            std::exception_ptr error;
        };

        //- The worker thread of the frame in the making (asynchronous)
        std::thread frameWorker_;

        //- The frame in the making (master only)
        std::unique_ptr<pendingFrame> pending_;

        //- Frames made, and the (cpu, clock) time [s] spent in them and in
        //  the advection of the crack points (for the share of the run,
        //  end())
        clockTime runClock_;
        label nFrames_;
        Pair<scalar> frameSeconds_;
        Pair<scalar> advectSeconds_;

        //- The function object's timeStart (-GREAT without one): frames exist
        //  from there on
        scalar timeStart_;


    // Private Member Functions

        //- The latest time in outputDir_ with a state file, not after
        //  (inclusive) or before (not inclusive) the given time; -1 if none
        word stateTimeName(const scalar time, const bool inclusive) const;

        //- FatalIOError (naming the state file) unless the loaded state is
        //  of its folder's time, its points lie in bounds (the mesh's) and,
        //  inclusive (a solver's restart), its time is the start time
        void checkState
        (
            const fileName& state,
            const word& stateTime,
            const scalar time,
            const bool inclusive,
            const boundBox& bounds
        ) const;

        //- Move the crack points over the last time step
        void advectCrackPoints();

        //- On the master: hand the extracted surface to the tracker
        //  (carry the cracks onto it, grow them): on the worker thread
        //  (asynchronous) or here, then finishFrame(). The extraction's
        //  and gathering's (cpu, clock) seconds are for the timing line
        void trackFrame
        (
            crevasse::TriangleMesh&& surface,
            const Pair<scalar>& extractSeconds,
            const Pair<scalar>& gatherSeconds
        );

        //- The tracker's part of a frame: geometry only, no OpenFOAM (it
        //  may run on the worker thread); errors are kept in the frame
        static void runTracker
        (
            crevasse::tracking::CrackTracker& tracker,
            pendingFrame& frame
        );

        //- Wait for the frame in the making, if any, write its files and
        //  print its statistics and timing line (master); every use of
        //  the tracker starts with this
        void finishFrame();

        //- The frame's files: surface.vtp, cracks.vtp, cracks.state and
        //  the .series files
        void writeFrameFiles(const pendingFrame& frame) const;

        //- The frame's statistics lines in the log
        static void printStatistics(const pendingFrame& frame);

        //- The frame's timing line in the log: the phases, the writing and
        //  (asynchronous) the solver's wait
        void printTiming
        (
            const pendingFrame& frame,
            const Pair<scalar>& writeSeconds,
            const Pair<scalar>& waitSeconds
        ) const;

        //- Put the crack edges into the mesh registry for the rheology
        //  (crackFeedback): the crackPlanes object (crackPlanes.H: the
        //  edges, the unit normal into the dense phase, minus the frame's
        //  surface normal at the ends, and the frame's time), on every
        //  processor
        void publishCracks();

        surfaceCracks(const surfaceCracks&) = delete;
        void operator=(const surfaceCracks&) = delete;


public:

    //- Runtime type information
    TypeName("surfaceCracks");


    // Constructors

        surfaceCracks
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~surfaceCracks();


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Move the crack points with the velocity field (every time step)
        virtual bool execute();

        //- Make the frame of the current time
        virtual bool write();

        //- Print the frames' and the advection's share of the run's clock
        //  time
        virtual bool end();

        //- Drop the cracks and continue from the state of the latest time
        //  before (strictly, or not after) the given one if there is one;
        //  returns whether there was
        bool restartFrom(const scalar time, const bool inclusive);

        //- FatalIOError if a frame folder at or before the start time has
        //  no crack state (a frame cut short)
        void checkNoFrameCutShort(const scalar time, const bool inclusive) const;

        //- Make and write the frame of the current time (skipped when it is
        //  not after the last frame's)
        void writeFrame();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
