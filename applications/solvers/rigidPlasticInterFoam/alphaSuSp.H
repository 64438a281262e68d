// Sources of the VoF alpha equation (alphaEqn.H): none, the phases are
// incompressible and do not change into each other.
zeroField Su;
zeroField Sp;
zeroField divU;
