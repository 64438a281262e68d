/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    neighbourCellValues: a per-cell value seen from each boundary face, the
    value of the cell across the face: the other processor's (or the cyclic
    partner's) cell on a coupled face, the face's own cell on any other.
    Index: facei - nInternalFaces. One swap (syncTools::swapBoundaryFaceList)
    for all coupled patches.

\*---------------------------------------------------------------------------*/

#ifndef coupledNeighbour_H
#define coupledNeighbour_H

#include "polyMesh.H"
#include "syncTools.H"

namespace Foam
{

template<class Type>
List<Type> neighbourCellValues
(
    const polyMesh& mesh,
    const UList<Type>& cellValues
)
{
    const labelUList& own = mesh.faceOwner();
    const label nInternal = mesh.nInternalFaces();
    List<Type> values(mesh.nBoundaryFaces());
    forAll(values, i)
    {
        values[i] = cellValues[own[nInternal + i]];
    }
    syncTools::swapBoundaryFaceList(mesh, values);
    return values;
}

} // End namespace Foam

#endif
