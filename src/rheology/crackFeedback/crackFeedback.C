/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "crackFeedback.H"
#include "rheologyModel.H"
#include "rheologyParameters.H"
#include "crackGeometry.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::crackFeedback::crackFeedback
(
    const fvMesh& mesh,
    const dictionary* dict
)
:
    mesh_(mesh),
    dict_(),
    active_(false),
    depth_(0),
    crackFaces_(mesh.nFaces(), false),
    crackCut_
    (
        IOobject
        (
            "crackCut",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero)
    ),
    crackNormal_
    (
        IOobject
        (
            "crackNormal",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimless, Zero)
    )
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::crackFeedback::keywords()
{
    return {"active", "depth"};
}


void Foam::crackFeedback::read(const dictionary* dict)
{
    using rheologyParameters::sign;

    active_ = dict && rheologyModel::readActive(*dict);
    if (dict)
    {
        dict_ = *dict;
        depth_ =
            rheologyParameters::read(*dict, "depth", sign::positive, active_, 0);
    }
    if (active_)
    {
        checkPublisher(*dict);
    }
    const IOobject::writeOption w =
        active_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
    crackCut_.writeOpt() = w;
    crackNormal_.writeOpt() = w;
}


void Foam::crackFeedback::update()
{
    crackFaces_ = false;
    crackCut_ = dimensionedScalar(dimless, Zero);
    crackNormal_ = dimensionedVector(dimless, Zero);

    using namespace crackGeometry;
    const List<crackPlane> planes(sweptPlanes(published(), depth_));
    if (planes.empty())
    {
        return;
    }
    markCuts
    (
        mesh_, planeGrid(planes), planes, crackFaces_, crackCut_, crackNormal_
    );
    crackCut_.correctBoundaryConditions();
    crackNormal_.correctBoundaryConditions();
}


// ************************************************************************* //
