/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
    The equations are derived in docs/lava.md.
\*---------------------------------------------------------------------------*/

#include "thermalModel.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(thermalModel, 0);
}

const Foam::scalar Foam::thermalModel::sigmaSB = 5.670374419e-8;

const Foam::scalar Foam::thermalModel::capacityMin = 1e-8;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::thermalModel::thermalModel
(
    const rheologyFields& fields,
    const dictionary& dict,
    scalar density
)
:
    rheologyModel(fields, dict),
    conductivity_(0),
    specificHeat_(1),
    density_(density),
    heatTransferCoefficient_(0),
    emissivity_(0),
    ambientTemperature_(0),
    TPtr_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::volScalarField& Foam::thermalModel::T() const
{
    if (!TPtr_)
    {
        FatalErrorInFunction
            << "The temperature is only there when it is active"
            << abort(FatalError);
    }
    return *TPtr_;
}


Foam::tmp<Foam::volScalarField::Internal> Foam::thermalModel::cellField
(
    const word& name,
    const dimensionSet& dims
) const
{
    const fvMesh& mesh = fields_.mesh;
    return tmp<volScalarField::Internal>::New
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar(dims, Zero)
    );
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::thermalModel::divStress(volVectorField& U) const
{
    return tmp<fvVectorMatrix>(new fvVectorMatrix(U, dimForce));
}


Foam::tmp<Foam::volSymmTensorField> Foam::thermalModel::stress() const
{
    const fvMesh& mesh = fields_.mesh;
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            IOobject("thermalStress", mesh.time().timeName(), mesh),
            mesh,
            dimensionedSymmTensor(dimPressure, Zero)
        )
    );
}


// ************************************************************************* //
