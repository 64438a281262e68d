/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    The publisher of the crack edges (crackFeedback.H): the surfaceCracks
    function object, which must be in the controlDict, on and advecting
    every step, and must have registered the crackPlanes.

\*---------------------------------------------------------------------------*/

#include "crackFeedback.H"
#include "crackPlanes.H"
#include "Time.H"
#include "Switch.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::crackFeedback::checkPublisher(const dictionary& dict) const
{
    // The crack edges come from the surfaceCracks function object: without
    // one (or with function objects off) the feedback would be silently off
    const Time& runTime = mesh_.time();
    const dictionary* functions = runTime.controlDict().findDict("functions");
    bool found = false;
    bool advects = false;
    if (functions)
    {
        for (const entry& e : *functions)
        {
            if
            (
                e.isDict()
             && e.dict().getOrDefault<word>("type", word::null)
             == "surfaceCracks"
             && e.dict().getOrDefault<Switch>("enabled", true)
            )
            {
                found = true;
                advects =
                    advects
                 || e.dict().getOrDefault<Switch>("advectEveryStep", true);
            }
        }
    }

    string why;
    if (!found)
    {
        why =
            "there is no (enabled) surfaceCracks function object in the"
            " functions of " + runTime.controlDict().name();
    }
    else if (!advects)
    {
        why =
            "the surfaceCracks function object of "
          + runTime.controlDict().name()
          + " has 'advectEveryStep false': it publishes no cracks in a run";
    }
    else if (!runTime.functionObjects().status())
    {
        why = "function objects are off (-noFunctionObjects)";
    }
    if (!why.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'active' in " << dict.name() << " switches the crack"
            << " feedback on, but " << why.c_str() << nl
            << "    the cracks come from the surfaceCracks function object"
            << " (docs/surfaceCracks.md)"
            << exit(FatalIOError);
    }
}


const Foam::crackPlanes& Foam::crackFeedback::published() const
{
    // The surfaceCracks function object registers the crack planes when it
    // is built, before the first step: none means no publisher
    const crackPlanes* planes = crackPlanes::find(mesh_);
    if (!planes)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'active' in " << dict_.name() << " switches the crack"
            << " feedback on, but no surfaceCracks function object publishes"
            << " the cracks (no '" << crackPlanes::typeName << "' in the"
            << " registry: was its library loaded, libs"
            << " (\"libcrevasseSurfaceCracks.so\")?)" << nl
            << "    the cracks come from the surfaceCracks function object"
            << " (docs/surfaceCracks.md)"
            << exit(FatalIOError);
    }
    return *planes;
}


// ************************************************************************* //
