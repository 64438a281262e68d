/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::crackPlanes

Description
    The typed coupling between the surfaceCracks function object (the
    publisher) and the rheology's crackFeedback (the reader): the crack
    edges on the free surface of one frame, registered once in the mesh
    registry under crackPlanes::typeName ("crackPlanes"), the only name of
    the coupling.

    Each edge i is start()[i] - end()[i] with inward()[i] the unit normal
    into the dense phase there (minus the frame's surface normal); the
    same on every processor. frameTime() is the time of the tracker's
    frame the edges belong to (the crack points are advected from there
    every step); -1 before the first frame.

    The function object registers the object in its constructor
    (publisher()), so that a run whose 'cracks' are active but whose
    function object was not built (not in controlDict, or its library not
    loaded) finds none (find() returns null) and crackFeedback stops with
    a FatalIOError. Never written.

SourceFiles
    crackPlanes.C

\*---------------------------------------------------------------------------*/

#ifndef crackPlanes_H
#define crackPlanes_H

#include "regIOobject.H"
#include "vectorField.H"

namespace Foam
{

class crackPlanes
:
    public regIOobject
{
    // Private data

        vectorField start_;
        vectorField end_;
        vectorField inward_;
        scalar frameTime_;


public:

    //- The type name, also the object's name in the registry
    TypeName("crackPlanes");


    //- Construct empty in the registry (not yet stored)
    explicit crackPlanes(const objectRegistry& obr);

    //- The registered object of obr, made and stored on first use: for
    //  the publisher
    static crackPlanes& publisher(const objectRegistry& obr);

    //- The registered object of obr, or null when nobody publishes
    static const crackPlanes* find(const objectRegistry& obr);


    // Member Functions

        //- Replace the edges by those of the frame at frameTime
        void set
        (
            const vectorField& start,
            const vectorField& end,
            const vectorField& inward,
            const scalar frameTime
        );

        label size() const { return start_.size(); }
        const vectorField& start() const { return start_; }
        const vectorField& end() const { return end_; }
        const vectorField& inward() const { return inward_; }
        scalar frameTime() const { return frameTime_; }

        //- Never written
        virtual bool writeData(Ostream&) const { return true; }
};

} // End namespace Foam

#endif

// ************************************************************************* //
