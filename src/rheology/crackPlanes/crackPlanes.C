/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "crackPlanes.H"
#include "objectRegistry.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(crackPlanes, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::crackPlanes::crackPlanes(const objectRegistry& obr)
:
    regIOobject
    (
        IOobject
        (
            typeName,
            obr.time().timeName(),
            obr,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    start_(),
    end_(),
    inward_(),
    frameTime_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::crackPlanes& Foam::crackPlanes::publisher(const objectRegistry& obr)
{
    crackPlanes* ptr = obr.getObjectPtr<crackPlanes>(typeName);
    if (!ptr)
    {
        ptr = new crackPlanes(obr);
        ptr->store();
    }
    return *ptr;
}


const Foam::crackPlanes* Foam::crackPlanes::find(const objectRegistry& obr)
{
    return obr.findObject<crackPlanes>(typeName);
}


void Foam::crackPlanes::set
(
    const vectorField& start,
    const vectorField& end,
    const vectorField& inward,
    const scalar frameTime
)
{
    start_ = start;
    end_ = end;
    inward_ = inward;
    frameTime_ = frameTime;
}


// ************************************************************************* //
