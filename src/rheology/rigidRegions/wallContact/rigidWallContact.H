/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The contacts of the rigid bodies with walls and symmetry planes, and the
    wall rule on their motion (rigidRegions.H, docs/sand.md section 3):

    - rigidBodyCells::sumWallContacts: per body, the faces of 'wall' patches (and symmetry
      planes) next to its cells: stick faces (a velocity condition that
      holds the material) or slip faces (slip, partialSlip, coulombFriction,
      symmetry) with their area, distinct unit normals and friction
      mu_w max(p, 0) |S_f|;
    - mergeSlipNormals: the distinct normals of all processors, sorted, so
      that the same body has the same list on every processor count;
    - applyWallRule: a body with a stick face is held, v = 0, w = 0; one
      with slip faces does not turn and moves into none of its walls,
          v' = v - sum lambda_k n_k, lambda_k >= 0, v'.n_k <= 0
      (Hildreth's coordinate ascent on the dual), then Coulomb friction
      reduces its velocity along the walls by
          |dv| = [dt sum(mu_w max(p, 0) |S_f|) + mu_m M sum(lambda_k)]/M
      down to zero (mu_m the area-weighted mean mu_w).

SourceFiles
    rigidWallContact.C

\*---------------------------------------------------------------------------*/

#ifndef rigidWallContact_H
#define rigidWallContact_H

#include "rigidRegionBody.H"

namespace Foam
{

//- The distinct slip normals of every body over all processors, sorted
void mergeSlipNormals(List<rigidRegionBody>& bodies);

//- Stick or slip with Coulomb friction, for a body with its free motion
void applyWallRule(const scalar deltaT, rigidRegionBody& b);

} // End namespace Foam

#endif
