/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::equivalentStress

Description
    Reduction of a (shear) stress tensor to one equivalent value, the
    measure the Mohr-Coulomb test compares with c + mu p (thesis 2.2.3):
    run-time selectable by 'equivalentStress' in the 'rigidity' dictionary
    of constant/rheologyProperties:

    - vonMises: sqrt(1/2 [(s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2])   (eq 2.12)
    - tresca:   max(|s1-s2|, |s2-s3|, |s3-s1|)                   (eq 2.11)
    - rankine:  max(s1, s2, s3)                                   (eq 2.9)

    with s_i the principal values. Every measure is positively homogeneous
    of degree one, value(k*s) = k*value(s) for k >= 0, which the internal
    friction uses to scale its stress to the yield stress exactly.

SourceFiles
    equivalentStress.C

\*---------------------------------------------------------------------------*/

#ifndef equivalentStress_H
#define equivalentStress_H

#include "symmTensor.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class equivalentStress
{
public:

    //- Runtime type information
    TypeName("equivalentStress");

    declareRunTimeSelectionTable
    (
        autoPtr,
        equivalentStress,
        word,
        (),
        ()
    );

    //- Select by name; an unknown name is a FatalIOError naming the
    //  keyword 'equivalentStress' in dict
    static autoPtr<equivalentStress> New(const dictionary& dict);

    equivalentStress() = default;

    virtual ~equivalentStress() = default;

    //- The equivalent value of one stress tensor
    virtual scalar value(const symmTensor& s) const = 0;

    //- The equivalent value of a field, cell by cell
    tmp<volScalarField> value(const volSymmTensorField& s) const;
};

} // End namespace Foam

#endif
