/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::coulombFrictionFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Coulomb friction of a granular material against a solid wall, for U.

    No flow through the wall; the tangential velocity of the wall-adjacent
    cell is reduced by the impulse of the friction stress mu_w max(p, 0)
    over one time step, acting on the mass of the cell per unit wall area
    (rho V/|S_f|):

        dv = mu_w max(p, 0) dt |S_f|/(rho V)
        u_wall = u_t max(0, 1 - dv/|u_t|)

    so the material sticks (u_wall = 0) while the friction can hold it and
    slides with a reduced velocity otherwise. mu_w = 0 is a slip wall.
    Rigid bodies touching such a wall slide with the same friction (see
    rigidRegions).

Usage
    \table
        Property     | Description                    | Required | Default
        frictionCoefficient | mu_w [-], >= 0          | yes      |
        p            | pressure field                 | no       | p
        rho          | density field                  | no       | rho
    \endtable

    \verbatim
    floor
    {
        type                coulombFriction;
        frictionCoefficient 0.5;
        value               uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    coulombFrictionFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombFrictionFvPatchVectorField_H
#define coulombFrictionFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"

namespace Foam
{

class coulombFrictionFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    // Private data

        scalar frictionCoefficient_;
        word pName_;
        word rhoName_;

public:

    TypeName("coulombFriction");

    // Constructors

        coulombFrictionFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        coulombFrictionFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        coulombFrictionFvPatchVectorField
        (
            const coulombFrictionFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        coulombFrictionFvPatchVectorField
        (
            const coulombFrictionFvPatchVectorField&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombFrictionFvPatchVectorField(*this)
            );
        }

        coulombFrictionFvPatchVectorField
        (
            const coulombFrictionFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombFrictionFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        scalar frictionCoefficient() const { return frictionCoefficient_; }

        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
