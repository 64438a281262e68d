// The budget of the dense phase after each step with the rheology on: its
// volume sum(alpha V) and kinetic energy sum(alpha rho |U|^2/2 V), one log
// line "Dense phase <phase>: volume ... kineticEnergy ..." (the tests follow
// the conservation of the volume and the energy through it)
{
    const scalarField& V = mesh.V();
    const scalarField& a = rheology.fields().alpha.primitiveField();
    const scalar volume = gSum(a*V);
    const scalar kinetic =
        gSum(0.5*a*rho.primitiveField()*magSqr(U.primitiveField())*V);
    Info<< "Dense phase " << rheology.phaseName() << ": volume "
        << setprecision(15) << volume << " kineticEnergy " << kinetic
        << setprecision(IOstream::defaultPrecision()) << endl;
}
