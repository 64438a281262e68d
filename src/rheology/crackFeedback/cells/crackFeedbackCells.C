/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    What the cracks do in the cells they cut (crackFeedback.H): no
    cohesion, and no elastic strain across the crack plane.

\*---------------------------------------------------------------------------*/

#include "crackFeedback.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::crackFeedback::cutCohesion(volScalarField& cohesion) const
{
    cohesion.primitiveFieldRef() *= 1 - crackCut_.primitiveField();
    cohesion.correctBoundaryConditions();
}


void Foam::crackFeedback::releaseElasticStrain(volSymmTensorField& E) const
{
    const scalarField& cut = crackCut_.primitiveField();
    const vectorField& m = crackNormal_.primitiveField();
    symmTensorField& e = E.primitiveFieldRef();
    forAll(e, celli)
    {
        if (cut[celli] > 0.5)
        {
            const tensor P(tensor::I - (m[celli]*m[celli]));
            e[celli] = symm(P & e[celli] & P.T());
        }
    }
    E.correctBoundaryConditions();
}


// ************************************************************************* //
