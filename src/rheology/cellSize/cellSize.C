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
