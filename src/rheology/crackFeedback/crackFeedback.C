/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "crackFeedback.H"
#include "rheologyParameters.H"
#include "IOField.H"
#include "syncTools.H"
#include "treeBoundBox.H"
#include "Time.H"
#include "Switch.H"

#include <map>
#include <tuple>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// Whether the segment p q crosses the triangle a b c (Moller-Trumbore)
bool segmentCrossesTriangle
(
    const point& p,
    const point& q,
    const point& a,
    const point& b,
    const point& c
)
{
    const vector d(q - p);
    const vector e1(b - a);
    const vector e2(c - a);
    const vector h(d ^ e2);
    const scalar det = e1 & h;
    if (mag(det) < VSMALL)
    {
        return false;   // parallel to the plane
    }
    const vector s(p - a);
    const scalar u = (s & h)/det;
    if (u < 0 || u > 1)
    {
        return false;
    }
    const vector k(s ^ e1);
    const scalar v = (d & k)/det;
    if (v < 0 || u + v > 1)
    {
        return false;
    }
    const scalar t = (e2 & k)/det;
    return t >= 0 && t <= 1;
}


// A crack plane: the quadrilateral a - d n, b - d n, b + d n, a + d n as two
// triangles
struct crackPlane
{
    point a, b, c, e;   // a - d n, b - d n, b + d n, a + d n
    vector normal;      // unit, perpendicular to the plane
    treeBoundBox bounds;

    bool crossedBy(const point& p, const point& q) const
    {
        return
            segmentCrossesTriangle(p, q, a, b, c)
         || segmentCrossesTriangle(p, q, a, c, e);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::crackFeedback::crackFeedback
(
    const fvMesh& mesh,
    const dictionary* dict
)
:
    mesh_(mesh),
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
    ),
    nPlanes_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::crackFeedback::keywords()
{
    return {"active", "depth"};
}


void Foam::crackFeedback::checkPublisher(const dictionary& dict) const
{
    // The crack edges come from the surfaceCracks function object: without
    // one (or with function objects off) the feedback would be silently off
    const Time& runTime = mesh_.time();
    const dictionary* functions = runTime.controlDict().findDict("functions");
    bool found = false;
    bool advects = false;
    if (functions)
    {
        for (const entry& e : *functions)
        {
            if
            (
                e.isDict()
             && e.dict().getOrDefault<word>("type", word::null)
             == "surfaceCracks"
             && e.dict().getOrDefault<Switch>("enabled", true)
            )
            {
                found = true;
                advects =
                    advects
                 || e.dict().getOrDefault<Switch>("advectEveryStep", true);
            }
        }
    }

    string why;
    if (!found)
    {
        why =
            "there is no (enabled) surfaceCracks function object in the"
            " functions of " + runTime.controlDict().name();
    }
    else if (!advects)
    {
        why =
            "the surfaceCracks function object of "
          + runTime.controlDict().name()
          + " has 'advectEveryStep false': it publishes no cracks in a run";
    }
    else if (!runTime.functionObjects().status())
    {
        why = "function objects are off (-noFunctionObjects)";
    }
    if (!why.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'active' in " << dict.name() << " switches the crack"
            << " feedback on, but " << why.c_str() << nl
            << "    the cracks come from the surfaceCracks function object"
            << " (docs/surfaceCracks.md)"
            << exit(FatalIOError);
    }
}


void Foam::crackFeedback::read(const dictionary* dict)
{
    using rheologyParameters::sign;

    active_ = dict && dict->get<bool>("active");
    if (dict)
    {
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
    nPlanes_ = 0;

    const word names[3] =
        {"crackSegmentStart", "crackSegmentEnd", "crackSegmentInward"};
    if (!mesh_.foundObject<vectorIOField>(names[0]))
    {
        return;
    }
    const vectorIOField& start = mesh_.lookupObject<vectorIOField>(names[0]);
    const vectorIOField& end = mesh_.lookupObject<vectorIOField>(names[1]);
    const vectorIOField& inward = mesh_.lookupObject<vectorIOField>(names[2]);

    // The planes, bucketed on a grid of about their own size
    List<crackPlane> planes(start.size());
    scalar size = 0;
    forAll(start, i)
    {
        crackPlane& cp = planes[i];
        // Also up out of the material by the depth: where a crack has
        // opened, its points lie on the surface down in the gap, and the
        // lips of the gap above them are cut too
        cp.a = start[i] - depth_*inward[i];
        cp.b = end[i] - depth_*inward[i];
        cp.c = end[i] + depth_*inward[i];
        cp.e = start[i] + depth_*inward[i];
        const vector m((cp.b - cp.a) ^ inward[i]);
        cp.normal = m/max(mag(m), VSMALL);
        cp.bounds = treeBoundBox(cp.a, cp.a);
        cp.bounds.add(cp.b);
        cp.bounds.add(cp.c);
        cp.bounds.add(cp.e);
        size = max(size, cp.bounds.mag());
    }
    nPlanes_ = planes.size();
    if (planes.empty())
    {
        return;
    }
    const scalar cell = max(size, SMALL);
    typedef std::tuple<label, label, label> key;
    auto keyOf = [cell](const point& p)
    {
        return key
        (
            label(std::floor(p.x()/cell)),
            label(std::floor(p.y()/cell)),
            label(std::floor(p.z()/cell))
        );
    };
    std::map<key, DynamicList<label>> grid;
    forAll(planes, i)
    {
        const key lo(keyOf(planes[i].bounds.min()));
        const key hi(keyOf(planes[i].bounds.max()));
        for (label x = std::get<0>(lo); x <= std::get<0>(hi); ++x)
            for (label y = std::get<1>(lo); y <= std::get<1>(hi); ++y)
                for (label z = std::get<2>(lo); z <= std::get<2>(hi); ++z)
                    grid[key(x, y, z)].append(i);
    }

    // The cell centres on both sides of every face
    const volVectorField& C = mesh_.C();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();
    pointField neighbourCentre(mesh_.nBoundaryFaces());
    for (label facei = nInternal; facei < mesh_.nFaces(); ++facei)
    {
        neighbourCentre[facei - nInternal] = C[own[facei]];
    }
    syncTools::swapBoundaryFacePositions(mesh_, neighbourCentre);

    scalarField& cut = crackCut_.primitiveFieldRef();
    vectorField& normal = crackNormal_.primitiveFieldRef();
    auto test = [&](const label facei, const point& p, const point& q)
    {
        treeBoundBox bb(p, p);
        bb.add(q);
        const key lo(keyOf(bb.min()));
        const key hi(keyOf(bb.max()));
        for (label x = std::get<0>(lo); x <= std::get<0>(hi); ++x)
            for (label y = std::get<1>(lo); y <= std::get<1>(hi); ++y)
                for (label z = std::get<2>(lo); z <= std::get<2>(hi); ++z)
                {
                    const auto it = grid.find(key(x, y, z));
                    if (it == grid.end()) continue;
                    for (const label i : it->second)
                    {
                        if (planes[i].bounds.overlaps(bb) && planes[i].crossedBy(p, q))
                        {
                            return i;
                        }
                    }
                }
        return label(-1);
    };

    auto mark = [&](const label celli, const vector& n)
    {
        cut[celli] = 1;
        normal[celli] = n;
    };

    for (label facei = 0; facei < nInternal; ++facei)
    {
        const label i = test(facei, C[own[facei]], C[nei[facei]]);
        if (i >= 0)
        {
            crackFaces_[facei] = true;
            mark(own[facei], planes[i].normal);
            mark(nei[facei], planes[i].normal);
        }
    }
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if (!pp.coupled()) continue;
        forAll(pp, j)
        {
            const label facei = pp.start() + j;
            const label i =
                test(facei, C[own[facei]], neighbourCentre[facei - nInternal]);
            if (i >= 0)
            {
                crackFaces_[facei] = true;
                mark(own[facei], planes[i].normal);
            }
        }
    }
    crackCut_.correctBoundaryConditions();
    crackNormal_.correctBoundaryConditions();
}


void Foam::crackFeedback::cutCohesion(volScalarField& cohesion) const
{
    cohesion.primitiveFieldRef() *= 1 - crackCut_.primitiveField();
    cohesion.correctBoundaryConditions();
}


void Foam::crackFeedback::releaseElasticStrain(volSymmTensorField& E) const
{
    const scalarField& cut = crackCut_.primitiveField();
    const vectorField& m = crackNormal_.primitiveField();
    symmTensorField& e = E.primitiveFieldRef();
    forAll(e, celli)
    {
        if (cut[celli] > 0.5)
        {
            const tensor P(tensor::I - (m[celli]*m[celli]));
            e[celli] = symm(P & e[celli] & P.T());
        }
    }
    E.correctBoundaryConditions();
}


// ************************************************************************* //
