/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    Face values that take the smaller of the two cells' values: on an
    internal face min(f_P, f_N), on a coupled face the same with the cell
    across it, on other boundary faces min(f_P, f_b). Used where nothing
    may pass a face that one side does not have: the dense phase's elastic
    stress and heat conduct only through min(alpha_P, alpha_N), and the
    stiffness of a face is that of its softer cell.

SourceFiles
    faceMinimum.C

\*---------------------------------------------------------------------------*/

#ifndef faceMinimum_H
#define faceMinimum_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

//- min(f_P, f_N) on every face, a field named name with f's dimensions
tmp<surfaceScalarField> faceMinimum(const volScalarField& f, const word& name);

//- The face minimum of a volume fraction, bounded to [0, 1]
tmp<surfaceScalarField> faceFraction
(
    const volScalarField& alpha,
    const word& name
);

} // End namespace Foam

#endif
