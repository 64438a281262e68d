// Energy equation of the dense phase (constant/rheologyProperties
// 'temperature'): after the PIMPLE loop, with the MULES flux of the dense
// phase of the step (alphaPhi10, handed to the rheology in createRheology.H),
// so that its energy moves with it; then the parameters that are functions
// of the temperature. Nothing when the temperature is off.
rheology.solveTemperature();
