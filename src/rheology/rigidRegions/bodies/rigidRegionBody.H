/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The bodies of the rigid regions (rigidRegions.H; docs/sand.md):

    rigidBodySums: what a body sums over its cells and wall faces, reduced
    over the processors as one list (reduceBodySums, one
    Pstream::listCombineGather/Scatter of plusEqOp, sent as a contiguous
    block). Its layout is 25 scalars, contiguous, in this order:
        mass (1), centre (3: the sum of m C, then the centre of mass),
        momentum (3), angularMomentum (3), inertia (6, a symmTensor),
        nCells (1), stickFaces (1), slipArea (3), frictionForce (1),
        contactArea (1), frictionArea (1), slipFaces (1);
    the counts are scalars so that the block is one type (exact up to
    2^53). rigidRegionBody: the sums, the distinct slip normals (merged,
    not summed: mergeSlipNormals) and the motion found for them.

    Functions (rigidRegionBody.C):
    - sumFirstMoments: mass, centre of mass, momentum and cell count, reduced
      (the moments about the centre need the centre);
    - sumSecondMoments: angular momentum and inertia about the centre (eqs
      2.33-2.36), each cell with its own inertia rho (tr(J) Id - J) and spin;
    - solveMotion: v = p/M and w with I w = L, about the empty direction
      only in 2D (the wall rule comes after: rigidWallContact.H).

SourceFiles
    rigidRegionBody.C

\*---------------------------------------------------------------------------*/

#ifndef rigidRegionBody_H
#define rigidRegionBody_H

#include "fvMesh.H"
#include "volFields.H"
#include "symmTensor.H"
#include <algorithm>

namespace Foam
{

struct rigidBodySums
{
    scalar mass = 0;
    vector centre = Zero;
    vector momentum = Zero;
    vector angularMomentum = Zero;
    symmTensor inertia = Zero;
    scalar nCells = 0;
    // Contacts with walls
    scalar stickFaces = 0;
    vector slipArea = Zero;         // sum of S_f of slip/friction faces
    scalar frictionForce = 0;       // sum of mu_w max(p, 0) |S_f|
    scalar contactArea = 0;         // sum of |S_f|
    scalar frictionArea = 0;        // sum of mu_w |S_f|
    scalar slipFaces = 0;

    //- The number of scalars of the layout
    static constexpr label nScalars = 25;

    //- The sums as one block of nScalars scalars
    const scalar* begin() const
    {
        return reinterpret_cast<const scalar*>(this);
    }
    scalar* begin() { return reinterpret_cast<scalar*>(this); }

    //- Add b's sums, scalar by scalar
    void operator+=(const rigidBodySums& b);
};

static_assert
(
    sizeof(rigidBodySums) == rigidBodySums::nScalars*sizeof(scalar),
    "rigidBodySums is a block of 25 scalars"
);

//- Sent as its 25 scalars
template<> struct is_contiguous<rigidBodySums> : std::true_type {};
template<> struct is_contiguous_scalar<rigidBodySums> : std::true_type {};

//- Equal in all 25 scalars (for the List I/O)
inline bool operator==(const rigidBodySums& a, const rigidBodySums& b)
{
    return std::equal(a.begin(), a.begin() + rigidBodySums::nScalars, b.begin());
}

inline bool operator!=(const rigidBodySums& a, const rigidBodySums& b)
{
    return !(a == b);
}

Ostream& operator<<(Ostream& os, const rigidBodySums& b);
Istream& operator>>(Istream& is, rigidBodySums& b);


//- The sums, wall normals and motion of one body
struct rigidRegionBody
:
    public rigidBodySums
{
    List<vector> slipNormals;       // distinct unit normals of slip faces
    // Result
    vector velocity = Zero;
    vector omega = Zero;

    //- The rigid velocity v + w x (x - centre) at x
    vector velocityAt(const vector& x) const
    {
        return velocity + (omega ^ (x - centre));
    }
};


//- Sum the sums part of the bodies over all processors
void reduceBodySums(List<rigidRegionBody>& bodies);

//- The velocity and rotation of a free body from its momenta
void solveMotion(const vector& emptyDir, rigidRegionBody& b);


//- The cells of the bodies (cellBody: the body of each cell, -1 outside),
//  and the sums over them
class rigidBodyCells
{
    const fvMesh& mesh_;

    const labelList& cellBody_;

public:

    rigidBodyCells(const fvMesh& mesh, const labelList& cellBody)
    :
        mesh_(mesh),
        cellBody_(cellBody)
    {}

    //- Mass, centre of mass, momentum and cell count of every body,
    //  reduced; the other sums are zero
    void sumFirstMoments(const volVectorField& U, const volScalarField& rho,
        List<rigidRegionBody>& bodies) const;

    //- Local (not reduced) angular momentum and inertia about the centres
    //  of the bodies, added to local; spin: each cell's own rotation
    void sumSecondMoments(const volVectorField& U, const volScalarField& rho,
        const vectorField& spin, const List<rigidRegionBody>& bodies,
        List<rigidRegionBody>& local) const;

    //- The wall contacts of the bodies' cells, added to the local sums
    //  (rigidWallContact.C)
    void sumWallContacts(const volVectorField& U, const volScalarField& p,
        List<rigidRegionBody>& local) const;
};


} // End namespace Foam

#endif
