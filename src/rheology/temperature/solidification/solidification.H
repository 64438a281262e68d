/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::Function1Types::solidification

Description
    A material parameter as a function of temperature T across solidification
    (a scalar Function1): the liquid value above the liquidus, the solid
    value below the solidus, and between them a smooth step

        theta = (T_liquidus - T)/(T_liquidus - T_solidus)  clipped to [0, 1]
        s     = theta^2 (3 - 2 theta)     (zero slope at both ends)

        logarithmic:  v = v_liquid (v_solid/v_liquid)^s
        linear:       v = v_liquid + (v_solid - v_liquid) s

    The logarithmic step (default) suits moduli and strengths that change by
    orders of magnitude on cooling (it is linear in log v); it needs both
    values positive. Used for the temperature-dependent parameters of
    constant/rheologyProperties (modulus, yieldStrain, cohesion).

Usage
    \verbatim
    cohesion
    {
        type                solidification;
        liquidValue         10;     // value above the liquidus
        solidValue          1e5;    // value below the solidus
        liquidTemperature   1400;   // T_liquidus [K]
        solidTemperature    1000;   // T_solidus [K]  (< T_liquidus)
        interpolation       logarithmic;    // logarithmic (default) | linear
    }
    \endverbatim
    or 'cohesion solidification;' with the keywords in 'cohesionCoeffs'.

SourceFiles
    solidification.C

\*---------------------------------------------------------------------------*/

#ifndef Function1Types_solidification_H
#define Function1Types_solidification_H

#include "Function1.H"

namespace Foam
{
namespace Function1Types
{

class solidification
:
    public Function1<scalar>
{
    // Private data

        scalar liquidValue_;
        scalar solidValue_;
        scalar liquidTemperature_;
        scalar solidTemperature_;

        //- Step linear in log v (true) or in v
        bool logarithmic_;


    // Private Member Functions

        void read(const dictionary& coeffs);

        void operator=(const solidification&) = delete;


public:

    //- Runtime type information
    TypeName("solidification");


    // Constructors

        solidification(const word& entryName, const dictionary& dict);


    //- Destructor
    virtual ~solidification() = default;


    // Member Functions

        //- The value at temperature T
        virtual scalar value(const scalar T) const;

        //- Write in dictionary format
        virtual void writeData(Ostream& os) const;
};

} // End namespace Function1Types
} // End namespace Foam

#endif

// ************************************************************************* //
