/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "crackPlaneGrid.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

bool Foam::crackGeometry::segmentCrossesTriangle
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


Foam::crackGeometry::planeGrid::planeGrid
(
    const List<crackPlane>& planes
)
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


Foam::label Foam::crackGeometry::planeGrid::crossing
(
    const point& p,
    const point& q
) const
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


// ************************************************************************* //
