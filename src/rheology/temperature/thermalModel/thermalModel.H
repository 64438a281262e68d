/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::thermalModel

Description
    The temperature T of the dense phase (field "T" [K], read from the start
    time), carried with the dense phase, conducted through it and cooled at
    its free surface (docs/lava.md):

        d(alpha T)/dt + div(alphaPhi T) - div(alpha_f kappa grad T)
          = - a_s (h + h_r(T)) (T - T_amb)/(rho c_p)

    alpha the dense phase fraction and alphaPhi its flux (the MULES flux of
    the step, so the energy of the dense phase moves with the dense phase
    and not with the air), kappa = k/(rho c_p) the thermal diffusivity,
    alpha_f = min(alpha_P, alpha_N) on a face (no conduction across a face
    to air), h the heat transfer coefficient of the surface, and
    h_r = epsilon sigma_SB (T^2 + T_amb^2)(T + T_amb) the radiative one, so
    that h_r (T - T_amb) = epsilon sigma_SB (T^4 - T_amb^4).

    a_s = 2 alpha |grad alpha| is the surface area per volume given to the
    dense phase: its integral over a cell layer across the surface is the
    surface area (integral of 2 alpha over alpha from 0 to 1 is 1), like
    that of |grad alpha|, but it lies on the dense side (zero in air), so
    the heat is taken from the dense phase; for a surface on a cell face it
    is all in the dense cell below.

    Discretisation (one implicit Euler step after the PIMPLE loop, with the
    fluxes of the step): subtracting T times the dense phase's continuity
    equation (which the MULES flux satisfies) gives

        alpha^o ddt(T) + div(alphaPhi, T) - Sp(div(alphaPhi), T)
          - laplacian(alpha_f kappa, T) = - Sp(r, T) + r T_amb,

    r = a_s (h + h_r(T^o))/(rho c_p). Every coefficient is non-negative,
    so with a bounded convection scheme (Gauss upwind) T stays between
    T_amb and the largest initial or boundary temperature. The capacity
    alpha^o is kept above 1e-8: an empty cell keeps its value, and lava
    flowing into it brings its own temperature (a cell gets the dense
    phase's temperature, not a mixture with the air's). The air has no
    energy equation: its T is a placeholder (initial T_amb, or the last
    temperature of the lava that left the cell), its effect is h.

    The case needs div(phi,T) (the scheme of the alphaPhi flux; use
    Gauss upwind for boundedness) in fvSchemes and a solver for T in
    fvSolution. The density of the dense phase is its 'rho' in
    constant/transportProperties.

    Dictionary (sub-dictionary 'temperature' of constant/rheologyProperties,
    optional: without it temperature is off)
    \verbatim
    temperature
    {
        active                  true;
        conductivity            2;      // k [W/m/K]            (>= 0)
        specificHeat            1000;   // c_p [J/kg/K]         (> 0)
        heatTransferCoefficient 50;     // h [W/m^2/K]          (>= 0)
        emissivity              0.9;    // epsilon [-]   (0..1, default 0)
        ambientTemperature      300;    // T_amb [K]            (> 0)
    }
    \endverbatim

SourceFiles
    thermalModel.C

\*---------------------------------------------------------------------------*/

#ifndef thermalModel_H
#define thermalModel_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

class thermalModel
{
    // Private data

        const fvMesh& mesh_;

        //- Name of the dense phase's volume fraction field (alpha.<phase>)
        const word alphaName_;

        bool active_;

        //- k [W/m/K]
        scalar conductivity_;

        //- c_p [J/kg/K]
        scalar specificHeat_;

        //- rho of the dense phase [kg/m^3]
        scalar density_;

        //- h [W/m^2/K]
        scalar heatTransferCoefficient_;

        //- epsilon [-]
        scalar emissivity_;

        //- T_amb [K]
        scalar ambientTemperature_;

        //- The temperature (made when active)
        autoPtr<volScalarField> TPtr_;


    // Private Member Functions

        //- Read T from the start time; a missing file is a FatalIOError
        //  naming the dictionary
        void makeField(const dictionary& dict);

        //- The capacity of the time derivative: the old alpha, floored at
        //  capacityMin
        tmp<volScalarField::Internal> capacity
        (
            const volScalarField& alpha
        ) const;

        //- The surface cooling rate a_s (h + h_r)/(rho c_p) [1/s], h_r
        //  linearised about the old temperature
        tmp<volScalarField::Internal> coolingRate
        (
            const volScalarField& alpha
        ) const;


public:

    //- Stefan-Boltzmann constant [W/m^2/K^4]
    static const scalar sigmaSB;

    //- Capacity floor of an empty cell
    static const scalar capacityMin;


    // Constructors

        //- Construct from the 'temperature' dictionary (null: inactive);
        //  density is that of the dense phase
        thermalModel
        (
            const fvMesh& mesh,
            const word& alphaName,
            scalar density,
            const dictionary* dictPtr
        );


    // Member Functions

        bool active() const { return active_; }
        scalar conductivity() const { return conductivity_; }
        scalar specificHeat() const { return specificHeat_; }
        scalar heatTransferCoefficient() const
        {
            return heatTransferCoefficient_;
        }
        scalar emissivity() const { return emissivity_; }
        scalar ambientTemperature() const { return ambientTemperature_; }

        //- Thermal diffusivity k/(rho c_p) [m^2/s]
        scalar diffusivity() const
        {
            return conductivity_/(density_*specificHeat_);
        }

        //- The temperature (only when active)
        const volScalarField& T() const;

        //- One step of the energy equation with the dense phase's flux of
        //  the step (the solver's MULES flux alphaPhi)
        void correct(const surfaceScalarField& alphaPhi);

        //- Re-read (runTimeModifiable); dictPtr null: inactive
        //- The keywords read from 'temperature' (the check of unknown ones,
        //  dictionaryKeywords.H): a new keyword read in read() is added here
        static wordList keywords();

        void read(const dictionary* dictPtr);
};

} // End namespace Foam

#endif

// ************************************************************************* //
