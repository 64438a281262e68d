// Adaptive time step: interFoam's limits (maxCo, maxAlphaCo, growth at most
// 20% per step) and the rheology's own (the elastic wave speed, maxElasticCo);
// a fixed step (adjustTimeStep no) is checked against the rheology's limits
if (adjustTimeStep)
{
    scalar maxDeltaTFact =
        min(maxCo/(CoNum + SMALL), maxAlphaCo/(alphaCoNum + SMALL));

    if (rheology.active())
    {
        maxDeltaTFact = min(maxDeltaTFact, rheology.deltaTFactor());
    }

    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    runTime.setDeltaT(min(deltaTFact*runTime.deltaTValue(), maxDeltaT));

    Info<< "deltaT = " <<  runTime.deltaTValue() << endl;
}
else if (rheology.active())
{
    // A fixed step above the rheology's stability limit is refused
    rheology.checkFixedDeltaT();
}
