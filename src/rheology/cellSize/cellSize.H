/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The size dx of each cell: V^(1/3) in 3D; in a 2D (one cell thick) case
    sqrt(V/depth), with depth the extent of the mesh in its empty direction,
    so that a square cell of a planar case has dx equal to its side.

    cellSecondMoment: the second moment of a cell's volume about its centre,
        J = integral over the cell of (x - C)(x - C)^T dV,
    exact for any polyhedral cell with planar (or triangulated) faces: the
    cell is cut into tetrahedra (C, face centre, two neighbouring points of
    the face), each with
        J_t = V_t/20 (sum_i v_i v_i^T + (sum_i v_i)(sum_i v_i)^T),
    v_i its vertices relative to C (0 for C itself; Tonon 2004, J. Math.
    Stat. 1(1) 8-11). A box of sides a, b, c: J = V/12 diag(a^2, b^2, c^2);
    a cube of side dx: V dx^2/12 Id, so that its inertia rho (tr(J) Id - J)
    is m dx^2/6 about each axis.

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

//- The second moment of the volume of cell celli about its centre C:
//  integral of (x - C)(x - C)^T dV [m^5]
symmTensor cellSecondMoment(const fvMesh& mesh, const label celli);

} // End namespace Foam

#endif
