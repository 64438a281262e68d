/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The two ways a model's own volume field starts:
    - uniformField: a uniform value at the start time, neither read nor
      written (the model sets its write option when it reads its
      dictionary);
    - readIfPresent: the field of the start time if it was written there
      (a restart), else uniformField.

\*---------------------------------------------------------------------------*/

#ifndef startTimeField_H
#define startTimeField_H

#include "volFields.H"

namespace Foam
{

//- The IOobject of a model's field at the start time, not written
inline IOobject startTimeIO
(
    const word& name,
    const fvMesh& mesh,
    const IOobject::readOption r
)
{
    return IOobject(name, mesh.time().timeName(), mesh, r, IOobject::NO_WRITE);
}


template<class Type>
tmp<GeometricField<Type, fvPatchField, volMesh>> uniformField
(
    const word& name,
    const fvMesh& mesh,
    const dimensioned<Type>& value
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    return tmp<fieldType>::New
    (
        startTimeIO(name, mesh, IOobject::NO_READ), mesh, value
    );
}


template<class Type>
tmp<GeometricField<Type, fvPatchField, volMesh>> readIfPresent
(
    const word& name,
    const fvMesh& mesh,
    const dimensioned<Type>& value
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    IOobject io(startTimeIO(name, mesh, IOobject::MUST_READ));
    if (io.typeHeaderOk<fieldType>(true))
    {
        return tmp<fieldType>::New(io, mesh);
    }
    return uniformField(name, mesh, value);
}

} // End namespace Foam

#endif
