/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::coulombFrictionFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Coulomb friction against a solid wall, for U, as a wall traction on any
    material (rigid, elastic, viscous, frictional).

    For the velocity the wall is a slip wall: no flow through it and no
    tangential velocity gradient, so neither the viscous stress nor the
    elastic strain sees a jump to a wall velocity. The friction enters the
    momentum equation as a boundary force on the wall cells
    (addWallForce, called by the solver after the momentum predictor): on
    each face a shear stress mu_w N opposing the slip velocity u_s the
    predictor gives the wall cell, N = max(p_f - n.tau_c.n, 0) the normal
    load of the material (p and the normal part of its extra stress tau:
    viscous, elastic, internal friction, in the wall cell),

        F_f = -min(mu_w N |S_f|, A V |u_s|) u_s/|u_s|

    with A V the diagonal of the momentum matrix in the wall cell: the
    second bound is the force that stops the cell's slip within the step,
    so the friction never reverses the slip and the material sticks while
    mu_w p can hold it. The predictor is then solved again with the force.
    With 'momentumPredictor no' the slip is that of the last iterate.

    The elastic stress enters the momentum equation as an explicit face
    sum that includes the wall faces (elasticStrain::divStress); its
    tangential part on the faces of this wall is cancelled here, so that the
    wall takes no shear but the Coulomb friction.

    Rigid bodies get the same friction per contact face in rigidRegions
    (the body's momentum without these forces, then the body's Coulomb
    friction), so that a body sticks as a whole. mu_w = 0 is a slip wall.

Usage
    \table
        Property     | Description                    | Required | Default
        frictionCoefficient | mu_w [-], >= 0          | yes      |
        p            | pressure field                 | no       | p
    \endtable

    \verbatim
    floor
    {
        type                coulombFriction;
        frictionCoefficient 0.5;
    }
    \endverbatim

SourceFiles
    coulombFrictionFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombFrictionFvPatchVectorField_H
#define coulombFrictionFvPatchVectorField_H

#include "slipFvPatchFields.H"
#include "fvMatricesFwd.H"
#include "volFieldsFwd.H"

namespace Foam
{

class coulombFrictionFvPatchVectorField
:
    public slipFvPatchVectorField
{
    // Private data

        scalar frictionCoefficient_;
        word pName_;

        //- The friction force of the last addWallForce on each face [N]
        vectorField force_;

        //- The velocity change it gives the face's cell in the pressure
        //  correction, F/(A V) [m/s]
        vectorField velocityChange_;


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

        const word& pressureName() const { return pName_; }

        const vectorField& force() const { return force_; }

        const vectorField& velocityChange() const { return velocityChange_; }

        //- Whether U has a coulombFriction patch
        static bool found(const volVectorField& U);

        //- Add the friction force of every coulombFriction patch of U to
        //  the source of UEqn, from the present slip of the wall cells;
        //  tau: the extra stress of the material (normal load p - n.tau.n);
        //  wallShearStress: the stress whose face traction the momentum
        //  equation applies explicitly at wall faces (the elastic stress),
        //  whose tangential part a coulombFriction wall cancels
        static void addWallForce
        (
            fvVectorMatrix& UEqn,
            volVectorField& U,
            const volSymmTensorField& tau,
            const volSymmTensorField& wallShearStress
        );

        virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
