// The rheology of the dense phase (constant/rheologyProperties): after
// createAlphaFluxes.H, whose MULES flux alphaPhi10 the temperature moves with
Info<< "Reading rheologyProperties\n" << endl;
rigidPlasticRheology rheology
(
    mesh,
    wordList({mixture.phase1Name(), mixture.phase2Name()}),
    alphaPhi10
);
