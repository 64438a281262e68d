/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::crackGeometry::planeGrid

Description
    The crack planes (crackFeedback.H: each published edge a b swept by the
    depth d along the inward normal n, into the material and as far out of
    it, the quadrilateral a - d n, b - d n, b + d n, a + d n as two
    triangles), and a grid of buckets of about their size that finds the
    plane a segment crosses.

SourceFiles
    crackPlaneGrid.C

\*---------------------------------------------------------------------------*/

#ifndef crackPlaneGrid_H
#define crackPlaneGrid_H

#include "treeBoundBox.H"
#include "DynamicList.H"

#include <map>
#include <tuple>

namespace Foam
{
namespace crackGeometry
{

//- Whether the segment p q crosses the triangle a b c (Moller-Trumbore)
bool segmentCrossesTriangle
(
    const point& p,
    const point& q,
    const point& a,
    const point& b,
    const point& c
);

//- A crack plane: the quadrilateral a - d n, b - d n, b + d n, a + d n as two
//  triangles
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


//- The planes bucketed on a grid of about their own size: which plane (the
//  first found) a segment crosses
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

    explicit planeGrid(const List<crackPlane>& planes);

    //- The plane the segment p q crosses, -1 if none
    label crossing(const point& p, const point& q) const;
};

} // End namespace crackGeometry
} // End namespace Foam

#endif

// ************************************************************************* //
