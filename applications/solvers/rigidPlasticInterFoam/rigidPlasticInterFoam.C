/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Application
    rigidPlasticInterFoam

Group
    grpMultiphaseSolvers

Description
    Solver for two incompressible, isothermal immiscible fluids using VOF
    phase-fraction based interface capturing (as interFoam), in which the
    dense phase may be a rigid-plastic or elasto-plastic material:

    - elastic strain transport with a plastic flow rule
      (Goktekin, Bargteil & O'Brien 2004);
    - Mohr-Coulomb rigid regions projected to rigid-body motion, and
      internal friction in the plastic regions (Zhu & Bridson 2005);
    - optionally the temperature of the dense phase, cooled at its free
      surface, with temperature-dependent modulus, yield strain and
      cohesion (a lava crust; docs/lava.md).

    The rheology is read from constant/rheologyProperties. With every model
    inactive the solver reproduces interFoam on a static mesh.

    The alpha equation and its controls are interFoam's (VoF), included from
    the OpenFOAM sources.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "IOmanip.H"
#include "fvcSmooth.H"
#include "rigidPlasticRheology.H"
#include "coulombFrictionFvPatchVectorField.H"
#include "startTimeCheck.H"
#include "profiling.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solver for two incompressible, isothermal immiscible fluids using"
        " VOF interface capturing, with a rigid-plastic / elasto-plastic"
        " dense phase (constant/rheologyProperties)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"

    // A start time folder cut short by a kill is refused before it is read
    checkStartTime(runTime);
    restoreStartTimeValue(runTime);

    #include "createMesh.H"
    #include "initContinuityErrs.H"
    #include "createPimpleControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "createAlphaFluxes.H"
    #include "createRheology.H"

    turbulence->validate();

    if (!LTS)
    {
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
    }

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    // A run that starts at its end time takes no step, and Time then never
    // reads the function objects: read them anyway, so that their start-up
    // checks (a crack state older than the start time) still stop it
    if (runTime.value() >= runTime.endTime().value() - 0.5*runTime.deltaTValue())
    {
        runTime.functionObjects().start();
    }

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"

        if (LTS)
        {
            #include "setRDeltaT.H"
        }
        else
        {
            #include "CourantNo.H"
            #include "alphaCourantNo.H"
            #include "setDeltaT.H"
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "alphaControls.H"
            #include "alphaEqnSubCycle.H"

            mixture.correct();

            if (pimple.frozenFlow())
            {
                continue;
            }

            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        // Temperature; elastic strain and plastic flow, rigid regions
        if (rheology.active())
        {
            #include "TEqn.H"
            // OpenFOAM's profiling (controlDict: profiling { active true; })
            addProfiling(rheologyCorrect, "rheology.correct()");
            rheology.findRigidBodies();
            #include "rigidProjection.H"
            rheology.correct();
            #include "densePhaseBudget.H"
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
