/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "crackGeometry.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

// The crack planes of the published edges: each edge a b swept by the
// depth d along the inward normal n, also up out of the material by d
// (where a crack has opened, its points lie on the surface down in the
// gap, and the lips of the gap above them are cut too)
Foam::List<Foam::crackGeometry::crackPlane>
Foam::crackGeometry::sweptPlanes
(
    const crackPlanes& published,
    const scalar d
)
{
    const vectorField& start = published.start();
    const vectorField& end = published.end();
    const vectorField& inward = published.inward();
    List<crackPlane> planes(start.size());
    forAll(start, i)
    {
        crackPlane& cp = planes[i];
        cp.a = start[i] - d*inward[i];
        cp.b = end[i] - d*inward[i];
        cp.c = end[i] + d*inward[i];
        cp.e = start[i] + d*inward[i];
        const vector m((cp.b - cp.a) ^ inward[i]);
        cp.normal = m/max(mag(m), VSMALL);
        cp.bounds = treeBoundBox(cp.a, cp.a);
        cp.bounds.add(cp.b);
        cp.bounds.add(cp.c);
        cp.bounds.add(cp.e);
    }
    return planes;
}


void Foam::crackGeometry::markCuts
(
    const fvMesh& mesh,
    const planeGrid& grid,
    const List<crackPlane>& planes,
    boolList& crackFaces,
    volScalarField& crackCut,
    volVectorField& crackNormal
)
{
    // The cell centres on both sides of every face
    const volVectorField& C = mesh.C();
    const labelUList& own = mesh.faceOwner();
    const labelUList& nei = mesh.faceNeighbour();
    const label nInternal = mesh.nInternalFaces();
    pointField neighbourCentre(mesh.nBoundaryFaces());
    for (label facei = nInternal; facei < mesh.nFaces(); ++facei)
    {
        neighbourCentre[facei - nInternal] = C[own[facei]];
    }
    syncTools::swapBoundaryFacePositions(mesh, neighbourCentre);

    scalarField& cut = crackCut.primitiveFieldRef();
    vectorField& normal = crackNormal.primitiveFieldRef();
    auto mark = [&](const label celli, const vector& n)
    {
        cut[celli] = 1;
        normal[celli] = n;
    };

    for (label facei = 0; facei < nInternal; ++facei)
    {
        const label i = grid.crossing(C[own[facei]], C[nei[facei]]);
        if (i >= 0)
        {
            crackFaces[facei] = true;
            mark(own[facei], planes[i].normal);
            mark(nei[facei], planes[i].normal);
        }
    }
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!pp.coupled()) continue;
        forAll(pp, j)
        {
            const label facei = pp.start() + j;
            const label i = grid.crossing
            (
                C[own[facei]], neighbourCentre[facei - nInternal]
            );
            if (i >= 0)
            {
                crackFaces[facei] = true;
                mark(own[facei], planes[i].normal);
            }
        }
    }
}


// ************************************************************************* //
