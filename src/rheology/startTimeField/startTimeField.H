/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    startTimeField: how a model's own volume field starts: a uniform value
    at the start time, neither read nor written (the model sets its write
    option when it reads its dictionary), or, with readIfPresent, the field
    of the start time if it was written there (a restart).

\*---------------------------------------------------------------------------*/

#ifndef startTimeField_H
#define startTimeField_H

#include "volFields.H"

namespace Foam
{

template<class Type>
tmp<GeometricField<Type, fvPatchField, volMesh>> startTimeField
(
    const word& name,
    const fvMesh& mesh,
    const dimensioned<Type>& value,
    const bool readIfPresent = false
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (readIfPresent && io.typeHeaderOk<fieldType>(true))
    {
        return tmp<fieldType>::New(io, mesh);
    }
    io.readOpt() = IOobject::NO_READ;
    return tmp<fieldType>::New(io, mesh, value);
}

} // End namespace Foam

#endif
