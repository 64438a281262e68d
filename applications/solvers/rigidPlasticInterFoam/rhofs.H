// Phase densities for the mass flux of the VoF alpha equation (alphaEqn.H)
const dimensionedScalar& rho1f(rho1);
const dimensionedScalar& rho2f(rho2);
