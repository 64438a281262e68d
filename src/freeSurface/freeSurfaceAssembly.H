/*---------------------------------------------------------------------------*\
  Crevasse: free-surface extraction for OpenFOAM
-------------------------------------------------------------------------------
Description
    The boundary between OpenFOAM and the geometry side: the pieces of the
    surface (one per processor) are gathered to the master, joined into one
    crevasse::TriangleMesh (point field "U", triangle field "stress") and
    their coincident processor-boundary points welded (crevasse::weldPoints)
    and put in the order of their geometry (crevasse::canonicalOrder: the
    same surface in serial and on any number of processors), then checked
    and written through the surface library (writeMesh).

SourceFiles
    freeSurfaceAssembly.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurfaceAssembly_H
#define freeSurfaceAssembly_H

#include "crevasse/surface/mesh.hpp"
#include "freeSurfaceExtraction.H"
#include "fileName.H"
#include "instantList.H"

namespace Foam
{

//- On the master: the whole surface; elsewhere: empty. Parallel pieces are
//  welded with the given tolerance (a length).
crevasse::TriangleMesh gatherFreeSurface
(
    const freeSurfacePiece& piece,
    const scalar weldTolerance
);

//- Print points, triangles, components, boundary loops, Euler
//  characteristic, area, enclosed volume of the mesh; FatalError if it is
//  not a clean 2-manifold (a bug, never expected)
void reportFreeSurface
(
    const crevasse::TriangleMesh& mesh,
    const scalar densePhaseVolume
);

//- Write the mesh (VTP, optionally OBJ); FatalError naming the file
void writeFreeSurface
(
    const crevasse::TriangleMesh& mesh,
    const fileName& file
);

//- Rewrite dir/<file>.series (ParaView's file series) listing every
//  <time>/<file> in dir
void writeFreeSurfaceSeries
(
    const fileName& dir,
    const word& file = "surface.vtp"
);

} // End namespace Foam

#endif
