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

    the cap at which the viscous stress 2 eta D is as large as the
    strain-rate estimate rho dx^2/dt D of the rigid test (strainRateStress.H):
    the capped cells are exactly those the rigid test holds, and at the cap
    the friction stress is the test's stress. Stable for
    any mu and dt.

    implicit false: the explicit Euler form of the thesis,
    u += dt/rho div(sigma_f) in the non-rigid dense cells (unstable for
    large mu or dt, as the thesis warns).

    A rheologyModel (rheologyModel.H): its fields (U, rho, p, alpha) come
    from rheologyFields. Built by the composite, not selected by name: it
    shares the Mohr-Coulomb criterion of 'rigidity' and its rigid cells.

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

#include "rheologyModel.H"
#include "mohrCoulomb.H"
#include "rigidRegions.H"

namespace Foam
{

class internalFriction
:
    public rheologyModel
{
    // Private data

        //- The Mohr-Coulomb criterion of 'rigidity' (tau_y)
        const mohrCoulomb& criterion_;

        //- The rigid regions: the explicit form skips their rigid cells
        const rigidRegions& rigidity_;

        bool implicit_;

public:

    //- Runtime type information: the sub-dictionary's keyword. A built-in
    //  model: built by the composite with the criterion and the rigid
    //  regions it shares, not from the run-time selection table
    TypeName("friction");


    internalFriction
    (
        const rheologyFields& fields,
        const dictionary& dict,
        const mohrCoulomb& criterion,
        const rigidRegions& rigidity
    );

    virtual ~internalFriction() = default;


    // Member Functions

        bool implicit() const { return implicit_; }

        //- The keywords read from 'friction' (the check of unknown ones,
        //  dictionaryKeywords.H): a new keyword read in read() is added here
        static wordList keywordList();

        virtual wordList keywords() const { return keywordList(); }

        virtual void read(const dictionary& dict);

        //- The capped effective viscosity eta [Pa s], zero outside the
        //  dense phase
        tmp<volScalarField> viscosity(const volVectorField& U) const;

        //- div(sigma_f) for the momentum equation; with rigidity active the
        //  explicit form skips its rigid cells
        virtual tmp<fvVectorMatrix> divStress(volVectorField& U) const;

        //- The friction stress sigma_f (implicit: 2 eta D) of the
        //  solver's U
        virtual tmp<volSymmTensorField> stress() const;
};

} // End namespace Foam

#endif
