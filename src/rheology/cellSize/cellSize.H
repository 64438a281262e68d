/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The size dx of each cell: V^(1/3) in 3D; in a 2D (one cell thick) case
    sqrt(V/depth), with depth the extent of the mesh in its empty direction,
    so that a square cell of a planar case has dx equal to its side.

SourceFiles
    cellSize.C

\*---------------------------------------------------------------------------*/

#ifndef cellSize_H
#define cellSize_H

#include "volFields.H"
#include "scalarField.H"

namespace Foam
{

tmp<scalarField> cellSize(const fvMesh& mesh);

//- The unit normal of the empty direction of a 2D case, zero in 3D
vector emptyDirection(const fvMesh& mesh);

} // End namespace Foam

#endif
