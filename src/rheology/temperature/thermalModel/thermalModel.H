/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::thermalModel

Description
    The temperature T of the dense phase (field "T" [K], read from the start
    time), carried with the dense phase, conducted through it and cooled at
    its free surface (docs/lava.md, which derives the discretisation):

        d(alpha T)/dt + div(alphaPhi T) - div(alpha_f kappa grad T)
          = - a_s (h + h_r(T)) (T - T_amb)/(rho c_p)

    alpha the dense phase fraction and alphaPhi its flux (the MULES flux of
    the step, rheologyFields::alphaPhi, so the energy of the dense phase
    moves with the dense phase and not with the air), kappa = k/(rho c_p)
    the thermal diffusivity, alpha_f = min(alpha_P, alpha_N) on a face (no
    conduction across a face to air), h the heat transfer coefficient of
    the surface, h_r = epsilon sigma_SB (T^2 + T_amb^2)(T + T_amb) the
    radiative one, and a_s = 2 alpha |grad alpha| the surface area per
    volume, on the dense side of the surface.

    One implicit Euler step per time step (correct(), after the PIMPLE
    loop), T times the dense phase's continuity equation subtracted:
        alpha^o ddt(T) + div(alphaPhi, T) - Sp(div(alphaPhi), T)
          - laplacian(alpha_f kappa, T) = - Sp(r, T) + r T_amb,
    r = a_s (h + h_r(T^o))/(rho c_p): bounded with Gauss upwind. The
    capacity alpha^o is kept above capacityMin: an empty cell keeps its T
    (the air has no energy equation; its T is a placeholder).

    A rheologyModel (rheologyModel.H) with no stress of its own: its
    fields (alpha, alphaPhi) come from rheologyFields, and the composite
    calls correct() at its own place (solveTemperature) and hands T to the
    parameters that are functions of it (temperatureDependentParameter).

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
    read/thermalModelRead.C (the dictionary and the field T)
    energyEquation/thermalModelEnergy.C (correct: the energy equation)
    report/thermalModelReport.C (the printed range and mean)

\*---------------------------------------------------------------------------*/

#ifndef thermalModel_H
#define thermalModel_H

#include "rheologyModel.H"

namespace Foam
{

class thermalModel
:
    public rheologyModel
{
    // Private data

        //- k [W/m/K]
        scalar conductivity_;

        //- c_p [J/kg/K]
        scalar specificHeat_;

        //- rho of the dense phase [kg/m^3]
        const scalar density_;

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

        //- A cell field of this step, neither read, written nor registered
        tmp<volScalarField::Internal> cellField
        (
            const word& name,
            const dimensionSet& dims
        ) const;

        //- The capacity of the time derivative: the old dense-phase
        //  fraction, kept within [capacityMin, 1]
        tmp<volScalarField::Internal> capacity
        (
            const volScalarField& alpha
        ) const;

        //- The surface cooling rate a_s (h + h_r)/(rho c_p) [1/s]
        tmp<volScalarField::Internal> coolingRate
        (
            const volScalarField& alpha,
            const volScalarField& T
        ) const;

        //- Print the range of T and the mean of the dense phase
        void report(const volScalarField& alpha, const volScalarField& T) const;


public:

    //- Runtime type information: the sub-dictionary's keyword. A built-in
    //  model: built by the composite with the density of the dense phase,
    //  not from the run-time selection table
    TypeName("temperature");

    //- Stefan-Boltzmann constant [W/m^2/K^4]
    static const scalar sigmaSB;

    //- Capacity floor of an empty cell
    static const scalar capacityMin;


    // Constructors

        //- Construct from the 'temperature' dictionary (a missing one is
        //  '{ active false; }'); density is that of the dense phase
        thermalModel
        (
            const rheologyFields& fields,
            const dictionary& dict,
            scalar density
        );


    //- Destructor
    virtual ~thermalModel() = default;


    // Member Functions

        //- Thermal diffusivity k/(rho c_p) [m^2/s]
        scalar diffusivity() const
        {
            return conductivity_/(density_*specificHeat_);
        }

        //- The temperature (only when active)
        const volScalarField& T() const;

        //- The keywords read from 'temperature' (the check of unknown ones,
        //  dictionaryKeywords.H): a new keyword read in read() is added here
        static wordList keywordList();

        virtual wordList keywords() const { return keywordList(); }

        //- Re-read (runTimeModifiable)
        virtual void read(const dictionary& dict);

        //- One step of the energy equation with the dense phase's flux of
        //  the step (rheologyFields::alphaPhi)
        virtual void correct();

        //- No force in the momentum equation: an empty matrix
        virtual tmp<fvVectorMatrix> divStress(volVectorField& U) const;

        //- No stress: zero
        virtual tmp<volSymmTensorField> stress() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
