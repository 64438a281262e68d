/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The line thermalModel prints after each temperature step: the range of
    T and the mean temperature of the dense phase (its energy over
    rho c_p and its volume), to 15 digits for the tests' energy budgets.

\*---------------------------------------------------------------------------*/

#include "thermalModel.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::thermalModel::report
(
    const volScalarField& alpha,
    const volScalarField& T
) const
{
    // The energy of the dense phase, rho c_p sum(alpha T V) [J]
    const scalarField& V = fields_.mesh.V();
    const scalarField a(min(max(alpha.primitiveField(), scalar(0)), scalar(1)));
    const scalar dense = gSum(a*V);
    Info<< "Temperature: min " << gMin(T.primitiveField())
        << " max " << gMax(T.primitiveField())
        << " mean (dense) " << setprecision(15)
        << gSum(a*T.primitiveField()*V)/max(dense, VSMALL)
        << setprecision(IOstream::defaultPrecision()) << endl;
}


// ************************************************************************* //
