/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidWallContact.H"
#include "wallFvPatch.H"
#include "symmetryPlaneFvPatch.H"
#include "symmetryFvPatch.H"
#include "slipFvPatchFields.H"
#include "partialSlipFvPatchFields.H"
#include "coulombFrictionFvPatchVectorField.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Add the unit normal n to a list of distinct normals
void appendNormal(Foam::List<Foam::vector>& normals, const Foam::vector& n)
{
    for (const Foam::vector& m : normals)
    {
        if ((m & n) > 1 - 1e-10)
        {
            return;
        }
    }
    normals.append(n);
}


//- Merge the normal lists of two processors
struct mergeNormalsOp
{
    void operator()
    (
        Foam::List<Foam::vector>& a,
        const Foam::List<Foam::vector>& b
    ) const
    {
        for (const Foam::vector& n : b)
        {
            appendNormal(a, n);
        }
    }
};


//- The velocity nearest to v with v.n_k <= 0 for every unit normal n_k:
//  v - sum lambda_k n_k, lambda_k >= 0 (Hildreth's coordinate ascent on
//  the dual; one sweep for orthogonal normals). lambda: the velocity each
//  wall takes away
Foam::vector unilateral
(
    const Foam::vector& v,
    const Foam::List<Foam::vector>& normals,
    Foam::scalarList& lambda
)
{
    using namespace Foam;
    lambda.setSize(normals.size());
    lambda = 0;
    vector u(v);
    const scalar tolerance = 1e-15*(mag(v) + VSMALL);
    for (label sweep = 0; sweep < 1000; ++sweep)
    {
        scalar change = 0;
        forAll(normals, k)
        {
            const scalar l = max(lambda[k] + (u & normals[k]), scalar(0));
            u -= (l - lambda[k])*normals[k];
            change = max(change, mag(l - lambda[k]));
            lambda[k] = l;
        }
        if (change <= tolerance)
        {
            break;
        }
    }
    return u;
}


//- The directions friction does not act along: the normals of the walls a
//  body presses on or slides along (lambda > 0 or v.n = 0, not those it
//  leaves), orthonormalised, or the mean normal where there is none
Foam::List<Foam::vector> normalBasis
(
    const Foam::rigidRegionBody& b,
    const Foam::scalarList& lambda
)
{
    using namespace Foam;
    const scalar tolerance = 1e-12*mag(b.velocity);
    List<vector> basis;
    forAll(b.slipNormals, k)
    {
        const vector& n = b.slipNormals[k];
        if (lambda[k] > 0 || (b.velocity & n) > -tolerance)
        {
            vector e(n);
            for (const vector& q : basis)
            {
                e -= (e & q)*q;
            }
            if (mag(e) > 1e-6)
            {
                basis.append(e/mag(e));
            }
        }
    }
    const scalar magArea = mag(b.slipArea);
    if (basis.empty() && magArea > VSMALL)
    {
        basis.append(b.slipArea/magArea);
    }
    return basis;
}


//- Coulomb friction on the velocity along the walls, from the normal
//  impulse: pressure, and the momentum into the walls
void applyFriction
(
    const Foam::scalar deltaT,
    const Foam::scalarList& lambda,
    Foam::rigidRegionBody& b
)
{
    using namespace Foam;
    const scalar meanMu = b.frictionArea/max(b.contactArea, VSMALL);
    vector vt(b.velocity);
    for (const vector& q : normalBasis(b, lambda))
    {
        vt -= (vt & q)*q;
    }
    const scalar magVt = mag(vt);
    const scalar dv =
        deltaT*b.frictionForce/max(b.mass, VSMALL)
      + meanMu*sum(lambda);
    if (magVt > VSMALL)
    {
        b.velocity -= min(dv, magVt)*vt/magVt;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

void Foam::rigidBodyCells::sumWallContacts
(
    const volVectorField& U,
    const volScalarField& p,
    List<rigidRegionBody>& local
) const
{
    const fvPatchList& patches = mesh_.boundary();
    forAll(patches, patchi)
    {
        // A symmetry plane is a slip constraint for a body, as a slip wall
        const bool symmetry =
            isA<symmetryPlaneFvPatch>(patches[patchi])
         || isA<symmetryFvPatch>(patches[patchi]);
        if (!isA<wallFvPatch>(patches[patchi]) && !symmetry)
        {
            continue;
        }
        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        const bool slipping =
            symmetry
         || isA<slipFvPatchVectorField>(Up)
         || isA<partialSlipFvPatchVectorField>(Up);
        const coulombFrictionFvPatchVectorField* coulombPtr =
            isA<coulombFrictionFvPatchVectorField>(Up)
          ? &refCast<const coulombFrictionFvPatchVectorField>(Up)
          : nullptr;
        const scalar muW = coulombPtr ? coulombPtr->frictionCoefficient() : 0;

        const labelUList& faceCells = patches[patchi].faceCells();
        const vectorField& Sf = patches[patchi].Sf();
        const scalarField& pp = p.boundaryField()[patchi];
        forAll(faceCells, i)
        {
            const label bi = cellBody_[faceCells[i]];
            if (bi < 0)
            {
                continue;
            }
            rigidRegionBody& b = local[bi];
            if (coulombPtr || slipping)
            {
                b.slipArea += Sf[i];
                appendNormal(b.slipNormals, Sf[i]/mag(Sf[i]));
                b.frictionForce += muW*max(pp[i], scalar(0))*mag(Sf[i]);
                b.contactArea += mag(Sf[i]);
                b.frictionArea += muW*mag(Sf[i]);
                b.slipFaces += 1;
            }
            else
            {
                b.stickFaces += 1;
            }
        }
    }
}


void Foam::mergeSlipNormals(List<rigidRegionBody>& bodies)
{
    List<List<vector>> normals(bodies.size());
    forAll(bodies, bi)
    {
        normals[bi] = bodies[bi].slipNormals;
    }
    Pstream::listCombineGather(normals, mergeNormalsOp());
    Pstream::listCombineScatter(normals);
    forAll(bodies, bi)
    {
        // The same order on every processor count
        std::sort
        (
            normals[bi].begin(),
            normals[bi].end(),
            [](const vector& a, const vector& b)
            {
                if (a.x() != b.x()) return a.x() < b.x();
                if (a.y() != b.y()) return a.y() < b.y();
                return a.z() < b.z();
            }
        );
        bodies[bi].slipNormals = normals[bi];
    }
}


void Foam::applyWallRule(const scalar deltaT, rigidRegionBody& b)
{
    if (b.stickFaces > 0)
    {
        // Held by the wall
        b.velocity = Zero;
        b.omega = Zero;
    }
    else if (b.slipFaces > 0)
    {
        b.omega = Zero;
        // No velocity into any wall it touches: a unilateral constraint per
        // distinct contact normal (a corner holds the body on both walls,
        // not only along their mean normal)
        scalarList lambda;
        b.velocity = unilateral(b.velocity, b.slipNormals, lambda);
        applyFriction(deltaT, lambda, b);
    }
}

// ************************************************************************* //
