/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/
// The steps of a time step after the PIMPLE loop: the temperature, the
// cracks and the rigid test (findRigidBodies), the strain update (correct)

#include "rigidPlasticRheology.H"
#include "rheologyParameters.H"
#include "dictionaryKeywords.H"
#include "phaseDensity.H"
#include "floatingPointTrapsOff.H"
#include "OSspecific.H"
#include "fvm.H"
#include "fvc.H"
#include "profiling.H"

void Foam::rigidPlasticRheology::solveTemperature()
{
    if (thermal_->active())
    {
        // Energy equation of the dense phase, then the parameters from T
        thermal_->correct();
        updateParameters();
    }
}


void Foam::rigidPlasticRheology::correctCracks()
{
    cracks_->update();
    volScalarField& c = criterion_->cohesion();
    if (!criterion_->cohesionParameter().varying())
    {
        // The uniform value: last step's cut cells are whole again
        c = dimensionedScalar
        (
            c.name(),
            c.dimensions(),
            criterion_->cohesionParameter().uniformValue()
        );
    }
    cracks_->cutCohesion(c);
    if (elasticity_->active())
    {
        // The stored strain, released across the cracks of this step
        // before the rigid test takes its stress
        cracks_->releaseElasticStrain(elasticity_->E());
    }
    rigidity_->setCrackFaces(&cracks_->crackFaces());
}


void Foam::rigidPlasticRheology::correctRigidity()
{
    // The test takes the elastic stress of the stored strain, the stress
    // the momentum equation of this step applied (elasticStrain::divStress)
    const tmp<volSymmTensorField> tau
    (
        rigidity_->testSource() == rigidRegions::stressSource::elastic
      ? elasticity_->stress()
      : rigidity_->stress()
    );
    rigidity_->setTestStress(tau());
    rigidity_->correct();
}


void Foam::rigidPlasticRheology::findRigidBodies()
{
    // Surface cracks: no cohesion in the cells they cut, no elastic strain
    // across them, no rigid body across them
    // (OpenFOAM's profiling names each step: bench/solver/scaling's shares)
    if (cracks_->active())
    {
        addProfiling(crackCut, "rheology.cracks");
        correctCracks();
    }

    // Rigid regions (thesis 2.5.2.5): after the pressure correction; the
    // solver then projects U and phi to their motion (rigidProjection.H)
    if (rigidity_->active())
    {
        addProfiling(rigidTest, "rheology.rigidity");
        correctRigidity();
    }
}


void Foam::rigidPlasticRheology::correct()
{
    // elasticity: strain update (eq 3.4) from the velocity and flux after
    // the rigid projection, so that a rigid body stores no strain from the
    // motion the projection discarded
    {
        addProfiling(strainUpdate, "rheology.elasticity");
        elasticity_->correct();
    }
    if (cracks_->active() && elasticity_->active())
    {
        // and none across the cracks from this step's rate either
        cracks_->releaseElasticStrain(elasticity_->E());
        elasticity_->updateStress();
    }

    for (rheologyModel& model : models_)
    {
        if (model.active())
        {
            model.correct();
        }
    }

    if (mesh_.time().writeTime())
    {
        stress_ = fields_->alpha*(shearStress() - fields_->p*symmTensor::I);
    }
}


// ************************************************************************* //
