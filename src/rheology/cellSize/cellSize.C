#include "cellSize.H"

Foam::vector Foam::emptyDirection(const fvMesh& mesh)
{
    vector dir(Zero);
    if (mesh.nSolutionD() == 2)
    {
        const Vector<label>& solD = mesh.solutionD();
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] < 0)
            {
                dir[d] = 1;
            }
        }
    }
    return dir;
}


Foam::tmp<Foam::scalarField> Foam::cellSize(const fvMesh& mesh)
{
    const scalarField& V = mesh.V();

    if (mesh.nSolutionD() == 2)
    {
        const scalar depth = mag(cmptMultiply(mesh.bounds().span(), emptyDirection(mesh)));
        return sqrt(V/depth);
    }
    return pow(V, 1.0/3.0);
}


Foam::symmTensor Foam::cellSecondMoment(const fvMesh& mesh, const label celli)
{
    const pointField& points = mesh.points();
    const faceList& faces = mesh.faces();
    const vectorField& Cf = mesh.faceCentres();
    const labelUList& own = mesh.faceOwner();
    const vector& C = mesh.cellCentres()[celli];

    symmTensor J(Zero);
    for (const label facei : mesh.cells()[celli])
    {
        // Face normals point out of the owner
        const scalar orientation = own[facei] == celli ? 1 : -1;
        const face& f = faces[facei];
        const vector a(Cf[facei] - C);
        forAll(f, pi)
        {
            const vector b(points[f[pi]] - C);
            const vector c(points[f.nextLabel(pi)] - C);
            // Signed volume of the tetrahedron (C, Cf, b, c)
            const scalar Vt = orientation*(a & (b ^ c))/6;
            const vector s(a + b + c);
            J += (Vt/20)*(sqr(a) + sqr(b) + sqr(c) + sqr(s));
        }
    }
    return J;
}
