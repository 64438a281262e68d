/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    Eigenvalues and unit eigenvectors of a symmetric tensor by cyclic Jacobi
    rotations: robust for repeated and zero eigenvalues (the inertia
    diag(0, a, a) of a body one cell or one row of cells wide, the normal
    matrix of a least-squares gradient whose neighbours span a plane only),
    where OpenFOAM's closed-form eigenValues() fails.

    symmetricEigen(S, lambda, axes): S = sum_k lambda_k a_k a_k^T with a_k
    row k of axes.

SourceFiles
    symmetricEigen.C

\*---------------------------------------------------------------------------*/

#ifndef symmetricEigen_H
#define symmetricEigen_H

#include "symmTensor.H"
#include "tensor.H"

namespace Foam
{

void symmetricEigen(const symmTensor& S, vector& lambda, tensor& axes);

} // End namespace Foam

#endif

// ************************************************************************* //
