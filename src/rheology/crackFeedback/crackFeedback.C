/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "crackFeedback.H"
#include "rheologyModel.H"
#include "rheologyParameters.H"
#include "crackPlanes.H"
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



// The crack planes of the published edges: each edge a b swept by the
// depth d along the inward normal n, also up out of the material by d
// (where a crack has opened, its points lie on the surface down in the
// gap, and the lips of the gap above them are cut too)
List<crackPlane> sweptPlanes(const crackPlanes& published, const scalar d)
{
    const vectorField& start = published.start();
    const vectorField& end = published.end();
    const vectorField& inward = published.inward();
    List<crackPlane> planes(start.size());
    forAll(start, i)
    {
        crackPlane& cp = planes[i];
        cp.a = start[i] - d*inward[i];
        cp.b = end[i] - d*inward[i];
        cp.c = end[i] + d*inward[i];
        cp.e = start[i] + d*inward[i];
        const vector m((cp.b - cp.a) ^ inward[i]);
        cp.normal = m/max(mag(m), VSMALL);
        cp.bounds = treeBoundBox(cp.a, cp.a);
        cp.bounds.add(cp.b);
        cp.bounds.add(cp.c);
        cp.bounds.add(cp.e);
    }
    return planes;
}


// The planes bucketed on a grid of about their own size: which plane (the
// first found) a segment crosses
class planeGrid
{
    typedef std::tuple<label, label, label> key;

    const List<crackPlane>& planes_;
    scalar cell_;
    std::map<key, DynamicList<label>> grid_;

    key keyOf(const point& p) const
    {
        return key
        (
            label(std::floor(p.x()/cell_)),
            label(std::floor(p.y()/cell_)),
            label(std::floor(p.z()/cell_))
        );
    }

    //- Call f(x, y, z) for every grid cell of the box; stop when it is true
    template<class F>
    bool forCells(const treeBoundBox& bb, const F& f) const
    {
        const key lo(keyOf(bb.min()));
        const key hi(keyOf(bb.max()));
        for (label x = std::get<0>(lo); x <= std::get<0>(hi); ++x)
            for (label y = std::get<1>(lo); y <= std::get<1>(hi); ++y)
                for (label z = std::get<2>(lo); z <= std::get<2>(hi); ++z)
                    if (f(key(x, y, z))) return true;
        return false;
    }

public:

    explicit planeGrid(const List<crackPlane>& planes)
    :
        planes_(planes),
        cell_(SMALL)
    {
        scalar size = 0;
        for (const crackPlane& cp : planes)
        {
            size = max(size, cp.bounds.mag());
        }
        cell_ = max(size, SMALL);
        forAll(planes, i)
        {
            forCells
            (
                planes[i].bounds,
                [&](const key& k) { grid_[k].append(i); return false; }
            );
        }
    }

    //- The plane the segment p q crosses, -1 if none
    label crossing(const point& p, const point& q) const
    {
        treeBoundBox bb(p, p);
        bb.add(q);
        label found = -1;
        forCells
        (
            bb,
            [&](const key& k)
            {
                const auto it = grid_.find(k);
                if (it == grid_.end()) return false;
                for (const label i : it->second)
                {
                    if
                    (
                        planes_[i].bounds.overlaps(bb)
                     && planes_[i].crossedBy(p, q)
                    )
                    {
                        found = i;
                        return true;
                    }
                }
                return false;
            }
        );
        return found;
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


namespace
{

// The faces whose cell-centre segment crosses a plane (coupled faces: the
// centre on the other processor), and the cells on both sides of them
// (cut 1, normal the plane's)
void markCuts
(
    const fvMesh& mesh_,
    const planeGrid& grid,
    const List<crackPlane>& planes,
    boolList& crackFaces_,
    volScalarField& crackCut_,
    volVectorField& crackNormal_
)
{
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
    auto mark = [&](const label celli, const vector& n)
    {
        cut[celli] = 1;
        normal[celli] = n;
    };

    for (label facei = 0; facei < nInternal; ++facei)
    {
        const label i = grid.crossing(C[own[facei]], C[nei[facei]]);
        if (i >= 0)
        {
            crackFaces_[facei] = true;
            mark(own[facei], planes[i].normal);
            mark(nei[facei], planes[i].normal);
        }
    }
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (!pp.coupled()) continue;
        forAll(pp, j)
        {
            const label facei = pp.start() + j;
            const label i = grid.crossing
            (
                C[own[facei]], neighbourCentre[facei - nInternal]
            );
            if (i >= 0)
            {
                crackFaces_[facei] = true;
                mark(own[facei], planes[i].normal);
            }
        }
    }
}

} // End anonymous namespace


void Foam::crackFeedback::update()
{
    crackFaces_ = false;
    crackCut_ = dimensionedScalar(dimless, Zero);
    crackNormal_ = dimensionedVector(dimless, Zero);

    // The surfaceCracks function object registers the crack planes when it
    // is built, before the first step: none means no publisher
    const crackPlanes* published = crackPlanes::find(mesh_);
    if (!published)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'active' in " << dict_.name() << " switches the crack"
            << " feedback on, but no surfaceCracks function object publishes"
            << " the cracks (no '" << crackPlanes::typeName << "' in the"
            << " registry: was its library loaded, libs"
            << " (\"libcrevasseSurfaceCracks.so\")?)" << nl
            << "    the cracks come from the surfaceCracks function object"
            << " (docs/surfaceCracks.md)"
            << exit(FatalIOError);
    }

    const List<crackPlane> planes(sweptPlanes(*published, depth_));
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
