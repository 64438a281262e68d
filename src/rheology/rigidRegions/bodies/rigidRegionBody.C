/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidRegionBody.H"
#include "symmetricEigen.H"
#include "cellSize.H"
#include "FixedList.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- w with I w = L on the directions where I is not singular
Foam::vector solveAngular(const Foam::symmTensor& I, const Foam::vector& L)
{
    using namespace Foam;
    const scalar scale = mag(tr(I));
    if (scale < VSMALL)
    {
        return Zero;
    }
    vector lambda;
    tensor axes;
    symmetricEigen(I, lambda, axes);
    vector w(Zero);
    for (direction k = 0; k < 3; ++k)
    {
        if (lambda[k] > 1e-10*scale)
        {
            const vector e(axes.row(k));
            w += ((e & L)/lambda[k])*e;
        }
    }
    return w;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Sums  * * * * * * * * * * * * * * * * * //

void Foam::rigidBodySums::operator+=(const rigidBodySums& b)
{
    scalar* a = begin();
    const scalar* q = b.begin();
    for (label k = 0; k < nScalars; ++k)
    {
        a[k] += q[k];
    }
}


Foam::Ostream& Foam::operator<<(Ostream& os, const rigidBodySums& b)
{
    os  << FixedList<scalar, rigidBodySums::nScalars>(b.begin());
    return os;
}


Foam::Istream& Foam::operator>>(Istream& is, rigidBodySums& b)
{
    FixedList<scalar, rigidBodySums::nScalars> values(is);
    std::copy(values.cbegin(), values.cend(), b.begin());
    return is;
}


void Foam::reduceBodySums(List<rigidRegionBody>& bodies)
{
    if (!Pstream::parRun())
    {
        return;
    }
    List<rigidBodySums> sums(bodies.size());
    forAll(bodies, bi)
    {
        sums[bi] = bodies[bi];
    }
    Pstream::listCombineGather(sums, plusEqOp<rigidBodySums>());
    Pstream::listCombineScatter(sums);
    forAll(bodies, bi)
    {
        static_cast<rigidBodySums&>(bodies[bi]) = sums[bi];
    }
}


void Foam::rigidBodyCells::sumFirstMoments
(
    const volVectorField& U,
    const volScalarField& rho,
    List<rigidRegionBody>& bodies
) const
{
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    bodies = rigidRegionBody();
    forAll(cellBody_, celli)
    {
        const label bi = cellBody_[celli];
        if (bi >= 0)
        {
            const scalar m = rho[celli]*V[celli];
            rigidRegionBody& b = bodies[bi];
            b.mass += m;
            b.centre += m*C[celli];
            b.momentum += m*U[celli];
            b.nCells += 1;
        }
    }
    reduceBodySums(bodies);
    for (rigidRegionBody& b : bodies)
    {
        b.centre /= max(b.mass, VSMALL);
    }
}


void Foam::rigidBodyCells::sumSecondMoments
(
    const volVectorField& U,
    const volScalarField& rho,
    const vectorField& spin,
    const List<rigidRegionBody>& bodies,
    List<rigidRegionBody>& local
) const
{
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    forAll(cellBody_, celli)
    {
        const label bi = cellBody_[celli];
        if (bi >= 0)
        {
            const scalar m = rho[celli]*V[celli];
            const symmTensor J(rho[celli]*cellSecondMoment(mesh_, celli));
            const symmTensor cellInertia(tr(J)*symmTensor::I - J);
            const vector r(C[celli] - bodies[bi].centre);
            local[bi].angularMomentum +=
                m*(r ^ U[celli]) + (cellInertia & spin[celli]);
            local[bi].inertia +=
                m*(magSqr(r)*symmTensor::I - sqr(r)) + cellInertia;
        }
    }
}


void Foam::solveMotion(const vector& emptyDir, rigidRegionBody& b)
{
    b.velocity = b.momentum/max(b.mass, VSMALL);

    if (mag(emptyDir) > 0)
    {
        // 2D: rotation about the empty direction only
        const scalar Iee = emptyDir & b.inertia & emptyDir;
        b.omega =
            Iee > VSMALL
          ? ((emptyDir & b.angularMomentum)/Iee)*emptyDir
          : vector::zero;
        // and no translation out of the plane
        b.velocity -= (b.velocity & emptyDir)*emptyDir;
    }
    else
    {
        // The cells' own inertia makes I positive definite; the
        // eigen-decomposition only where it is still ill-conditioned
        const scalar trI = tr(b.inertia);
        if (det(b.inertia) > 1e-9*pow3(trI/3))
        {
            b.omega = inv(b.inertia) & b.angularMomentum;
        }
        else
        {
            b.omega = solveAngular(b.inertia, b.angularMomentum);
        }
    }
}

// ************************************************************************* //
