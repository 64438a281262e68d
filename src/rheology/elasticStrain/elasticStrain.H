/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::elasticStrain

Description
    Elasto-plastic flow of the dense phase (Goktekin, Bargteil & O'Brien
    2004; thesis chapter 3.2): the elastic strain E (volSymmTensorField,
    field "E", read from the start time when present, zero otherwise) is
    integrated by operator splitting,

        dE/dt = D - k_yr max(0, |E| - k_yp) E/|E| - (grad E).u      (3.4)

    and its stress sigma_e = k_em E (3.5) enters the momentum equation of
    the dense phase (3.6).

    Dictionary (sub-dictionary 'elasticity' of constant/rheologyProperties):
    \verbatim
    elasticity
    {
        active      true;
        modulus     2e5;    // k_em [Pa]    (> 0)
        yieldStrain 0.05;   // k_yp [-]     (>= 0)
        flowRate    20;     // k_yr [1/s]   (>= 0)
        objective   true;   // co-rotational (objective) update, default true
    }
    \endverbatim

SourceFiles
    elasticStrain.C

\*---------------------------------------------------------------------------*/

#ifndef elasticStrain_H
#define elasticStrain_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatricesFwd.H"

namespace Foam
{

class elasticStrain
{
    // Private data

        const fvMesh& mesh_;

        //- Name of the dense phase's volume fraction field (alpha.<phase>)
        const word alphaName_;

        //- Switched on
        bool active_;

        //- k_em [Pa]
        scalar modulus_;

        //- k_yp [-]
        scalar yieldStrain_;

        //- k_yr [1/s]
        scalar flowRate_;

        //- Co-rotational update
        bool objective_;


public:

    // Constructors

        //- Construct from the 'elasticity' dictionary. The parameters of an
        //  active model are required; those of an inactive one are checked
        //  when given. Fields are made only when active.
        elasticStrain
        (
            const fvMesh& mesh,
            const word& alphaName,
            const dictionary& dict
        );


    // Member Functions

        bool active() const { return active_; }
        scalar modulus() const { return modulus_; }
        scalar yieldStrain() const { return yieldStrain_; }
        scalar flowRate() const { return flowRate_; }
        bool objective() const { return objective_; }

        //- Re-read the parameters (runTimeModifiable)
        void read(const dictionary& dict);
};

} // End namespace Foam

#endif
