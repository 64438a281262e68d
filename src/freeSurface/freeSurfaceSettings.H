/*---------------------------------------------------------------------------*\
  Crevasse: free-surface extraction for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::freeSurfaceSettings

Description
    The settings of the free-surface extraction, read from
    system/freeSurfaceDict (foamFreeSurface) or system/surfaceCracksDict (the
    surfaceCracks function object); every keyword optional, a missing file
    gives the defaults:

    \verbatim
    field           alpha.sand;   // default: alpha.<phase>, phase from
                                  // constant/rheologyProperties
    isoValue        0.5;          // in (0, 1)
    velocity        U;            // sampled at the vertices
    stress          elastic;      // none | elastic | pressureElastic | strainRate
    elasticStress   sigmaE;       // elastic, pressureElastic: the elastic stress
                                  // (volSymmTensorField)
    pressure        p;            // pressureElastic: sigma = -p I + elastic
    rho             1000;         // strainRate: density of the dense phase;
                                  // default: <phase> { rho ..; } of
                                  // constant/transportProperties
    deltaT          1e-3;         // strainRate: time step; default: the
                                  // time's own (uniform/time or controlDict)
    formats         (vtp obj);    // default (vtp)
    \endverbatim

    strainRate is the rigid-test estimate of SPEC 1a:
    sigma = -rho D dx^2/dt with D = symm(grad U) and dx = cbrt(V_cell).

SourceFiles
    freeSurfaceSettings.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurfaceSettings_H
#define freeSurfaceSettings_H

#include "Time.H"
#include "dictionary.H"
#include "Enum.H"
#include "wordList.H"

namespace Foam
{

class freeSurfaceSettings
{
public:

    enum class stressType { none, elastic, pressureElastic, strainRate };

    static const Enum<stressType> stressTypeNames;

    //- The dictionary the settings come from (in system/)
    word dictName;

    //- Volume fraction field of the dense phase
    word alphaName;

    //- Iso value of the surface
    scalar isoValue;

    //- Velocity field
    word velocityName;

    //- Which stress to sample at the triangle centres
    stressType stress;

    //- Elastic stress field (volSymmTensorField)
    word elasticName;

    //- Pressure field (volScalarField)
    word pressureName;

    //- strainRate: density; negative when taken from transportProperties
    scalar rho;

    //- strainRate: time step; negative when taken from the time
    scalar deltaT;

    //- Write OBJ beside the VTP
    bool writeObj;

    //- Read system/<dictName> (or use the defaults) of the case
    explicit freeSurfaceSettings
    (
        const Time& runTime,
        const word& dictName = "freeSurfaceDict"
    );

    //- The density for the strainRate stress (from the settings or
    //  constant/transportProperties); FatalIOError if neither has it
    scalar denseDensity(const Time& runTime) const;

    //- The phase name: alpha.sand -> sand
    word phaseName() const;
};

} // End namespace Foam

#endif
