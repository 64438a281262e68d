/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::internalFriction

Description
    Internal friction of the plastic (flowing) dense phase (thesis 2.5.2.4,
    eqs 2.37, 2.38): a stress along the strain rate D whose equivalent value
    is the Mohr-Coulomb yield stress tau_y = c + mu max(p, 0),

        sigma_f = tau_y D/sigma_v(D),

    sigma_v the equivalent-stress measure of the rigidity model, so that at
    the switch between rigid and plastic the plastic stress equals the
    rigid threshold. It opposes the deformation, as a viscosity does
    (the thesis prints -mu p D/|D| with its own sign convention).

    implicit true (default): as an effective viscosity in the momentum
    equation, div(2 eta D) with

        eta = alpha min(tau_y/(2 sigma_v(D)), eta_max),
        eta_max = rho dx^2/(2 dt),

    the cap at which the viscous stress 2 eta D equals the strain-rate
    estimate rho dx^2/dt D of the rigid test: the capped cells are exactly
    those the rigid test holds. Stable for any mu and dt.

    implicit false: the explicit Euler form of the thesis,
    u += dt/rho div(sigma_f) in the non-rigid dense cells (unstable for
    large mu or dt, as the thesis warns).

    Dictionary: 'friction' in constant/rheologyProperties (cohesion and
    frictionCoefficient are those of 'rigidity').
    \verbatim
    friction
    {
        active      true;
        implicit    true;
    }
    \endverbatim

SourceFiles
    internalFriction.C

\*---------------------------------------------------------------------------*/

#ifndef internalFriction_H
#define internalFriction_H

#include "mohrCoulomb.H"
#include "volFields.H"
#include "fvMatrices.H"

namespace Foam
{

class internalFriction
{
    // Private data

        const fvMesh& mesh_;
        const mohrCoulomb& criterion_;
        const word alphaName_;
        bool active_;
        bool implicit_;

public:

    internalFriction
    (
        const fvMesh& mesh,
        const mohrCoulomb& criterion,
        const word& alphaName,
        const dictionary& dict
    );

    bool active() const { return active_; }
    bool implicit() const { return implicit_; }

    //- The keywords read from 'friction' (the check of unknown ones,
    //  dictionaryKeywords.H): a new keyword read in read() is added here
    static wordList keywords();

    void read(const dictionary& dict);

    //- The capped effective viscosity eta [Pa s], zero outside the dense
    //  phase
    tmp<volScalarField> viscosity
    (
        const volVectorField& U,
        const volScalarField& rho,
        const volScalarField& p
    ) const;

    //- The friction stress sigma_f (implicit: 2 eta D)
    tmp<volSymmTensorField> stress
    (
        const volVectorField& U,
        const volScalarField& rho,
        const volScalarField& p
    ) const;

    //- div(sigma_f) for the momentum equation; rigid (may be null) are the
    //  cells the explicit form skips
    tmp<fvVectorMatrix> divStress
    (
        volVectorField& U,
        const volScalarField& rho,
        const volScalarField& p,
        const volScalarField* rigid
    ) const;
};

} // End namespace Foam

#endif
