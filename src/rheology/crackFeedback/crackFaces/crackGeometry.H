/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Namespace
    Foam::crackGeometry

Description
    Which faces the published crack edges cross (crackFeedback.H): a face
    is a crack face when the segment between the centres of its two cells
    crosses a crack plane (planeGrid/crackPlaneGrid.H; coupled faces: the
    centre on the other processor).

SourceFiles
    crackGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef crackGeometry_H
#define crackGeometry_H

#include "crackPlanes.H"
#include "crackPlaneGrid.H"
#include "volFields.H"
#include "boolList.H"

namespace Foam
{
namespace crackGeometry
{

//- The crack planes of the published edges, swept by the depth d
List<crackPlane> sweptPlanes(const crackPlanes& published, const scalar d);


//- The faces whose cell-centre segment crosses a plane (coupled faces:
//  the centre on the other processor), and the cells on both sides of them
//  (cut 1, normal the plane's)
void markCuts
(
    const fvMesh& mesh,
    const planeGrid& grid,
    const List<crackPlane>& planes,
    boolList& crackFaces,
    volScalarField& crackCut,
    volVectorField& crackNormal
);

} // End namespace crackGeometry
} // End namespace Foam

#endif

// ************************************************************************* //
