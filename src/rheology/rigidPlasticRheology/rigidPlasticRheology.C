/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidPlasticRheology.H"
#include "rheologyParameters.H"
#include "dictionaryKeywords.H"
#include "phaseDensity.H"
#include "floatingPointTrapsOff.H"
#include "OSspecific.H"
#include "fvm.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- The IOobject of constant/rheologyProperties: a missing file is an input
//  error of the case, reported as such
Foam::IOobject rheologyPropertiesIO(const Foam::fvMesh& mesh)
{
    Foam::IOobject io
    (
        "rheologyProperties",
        mesh.time().constant(),
        mesh,
        Foam::IOobject::MUST_READ_IF_MODIFIED,
        Foam::IOobject::NO_WRITE
    );

    // The case's own file (in parallel the processors read it there too)
    const Foam::fileName path
    (
        mesh.time().globalPath()/mesh.time().constant()/"rheologyProperties"
    );
    if (Foam::isDir(path))
    {
        Foam::FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, path
        )   << path << " is a folder, not a dictionary" << Foam::nl
            << "    rigidPlasticInterFoam needs the file"
            << " constant/rheologyProperties"
            << Foam::exit(Foam::FatalIOError);
    }
    if (!io.typeHeaderOk<Foam::IOdictionary>(true))
    {
        Foam::FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, io.objectPath()
        )   << "Cannot read " << io.objectPath() << Foam::nl
            << "    rigidPlasticInterFoam needs constant/rheologyProperties"
            << " with at least the keyword phase (docs/architecture.md)"
            << Foam::exit(Foam::FatalIOError);
    }

    // Parsed once without the overflow trap: a number too large for a
    // double is then a FatalIOError naming file and keyword, not a SIGFPE
    {
        const Foam::floatingPointTrapsOff noTraps;
        Foam::IOobject probe(io);
        probe.readOpt() = Foam::IOobject::MUST_READ;
        probe.registerObject() = false;
        Foam::IOdictionary parsed(probe);
    }
    return io;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::dictionary
Foam::rigidPlasticRheology::modelDict(const word& name) const
{
    if (const dictionary* dictPtr = findDict(name))
    {
        return *dictPtr;
    }
    dictionary off;
    off.name() = this->name() + '.' + name;
    off.add("active", false);
    return off;
}


void Foam::rigidPlasticRheology::makeFields()
{
    // The only place that finds the solver's fields by name
    fields_.reset
    (
        new rheologyFields
        {
            mesh_,
            phaseName_,
            mesh_.lookupObject<volScalarField>(alphaName()),
            mesh_.lookupObject<volScalarField>("rho"),
            mesh_.lookupObject<volScalarField>("p"),
            mesh_.lookupObjectRef<volVectorField>("U"),
            mesh_.lookupObjectRef<surfaceScalarField>("phi"),
            alphaPhi_
        }
    );
}


Foam::scalar Foam::rigidPlasticRheology::phaseDensity(const word& phase) const
{
    if (!mesh_.foundObject<IOdictionary>("transportProperties"))
    {
        return 0;
    }
    return Foam::phaseDensity::read
    (
        mesh_.lookupObject<IOdictionary>("transportProperties"), phase, 0
    );
}


Foam::scalar Foam::rigidPlasticRheology::densePhaseDensity() const
{
    return phaseDensity(phaseName_);
}


void Foam::rigidPlasticRheology::checkKeywords() const
{
    using dictionaryKeywords::check;
    using dictionaryKeywords::join;

    // The models list the keywords they read beside their read()
    check
    (
        *this,
        join
        ({
            {
                "phase", "elasticity", "rigidity", "friction", "temperature",
                "cracks"
            },
            rheologyModel::types()
        })
    );
    auto checkIfPresent = [this](const word& name, const wordList& keys)
    {
        if (const dictionary* dictPtr = findDict(name))
        {
            check(*dictPtr, keys);
        }
    };
    checkIfPresent("elasticity", elasticStrain::keywordList());
    checkIfPresent
    (
        "rigidity",
        join({mohrCoulomb::keywords(), rigidRegions::keywordList()})
    );
    checkIfPresent("friction", internalFriction::keywordList());
    checkIfPresent("temperature", thermalModel::keywordList());
    checkIfPresent("cracks", crackFeedback::keywords());
    // The selectable models check their own (rheologyModel::read)
}


void Foam::rigidPlasticRheology::updateParameters()
{
    if (thermal_->active())
    {
        elasticity_->updateParameters(thermal_->T());
        criterion_->updateParameters(thermal_->T());
    }
}


void Foam::rigidPlasticRheology::readPhase()
{
    const word phase(get<word>("phase"));
    if (fields_ && phase != phaseName_)
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'phase' in " << objectPath() << " changed from '"
            << phaseName_ << "' to '" << phase << "' during the run"
            << exit(FatalIOError);
    }
    phaseName_ = phase;
    if (!phaseNames_.found(phaseName_))
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'phase' in " << objectPath() << " is '" << phaseName_
            << "', which is not a phase of constant/transportProperties" << nl
            << "    Valid phases: " << phaseNames_
            << exit(FatalIOError);
    }
    // The rheology is that of the dense phase: naming the light one (air)
    // would make the air rigid or elastic
    for (const word& other : phaseNames_)
    {
        if (other != phaseName_ && phaseDensity(other) > densePhaseDensity())
        {
            FatalIOErrorInFunction(*this)
                << "Entry 'phase' in " << objectPath() << " is '"
                << phaseName_ << "' (rho " << densePhaseDensity()
                << " kg/m^3 in constant/transportProperties), lighter than '"
                << other << "' (rho " << phaseDensity(other) << " kg/m^3)"
                << nl << "    the rheology is that of the dense phase: set"
                << " 'phase " << other << ";'"
                << exit(FatalIOError);
        }
    }
}


void Foam::rigidPlasticRheology::readBuiltInModels()
{
    // The temperature first: the other parameters may be functions of it
    const dictionary temperatureDict(modelDict("temperature"));
    if (thermal_)
    {
        thermal_->read(temperatureDict);
    }
    else
    {
        thermal_.reset
        (
            new thermalModel(*fields_, temperatureDict, densePhaseDensity())
        );
    }
    const bool withTemperature = thermal_->active();

    const dictionary elasticityDict(modelDict("elasticity"));
    const dictionary rigidityDict(modelDict("rigidity"));
    const dictionary frictionDict(modelDict("friction"));
    const bool needCriterion =
        rheologyModel::readActive(rigidityDict)
     || rheologyModel::readActive(frictionDict);

    if (elasticity_)
    {
        elasticity_->read(elasticityDict, withTemperature);
        criterion_->read(rigidityDict, needCriterion, withTemperature);
        rigidity_->read(rigidityDict);
        friction_->read(frictionDict);
        return;
    }
    elasticity_.reset
    (
        new elasticStrain(*fields_, elasticityDict, withTemperature)
    );
    criterion_.reset
    (
        new mohrCoulomb(mesh_, rigidityDict, needCriterion, withTemperature)
    );
    rigidity_.reset
    (
        new rigidRegions(*fields_, rigidityDict, *criterion_)
    );
    friction_.reset
    (
        new internalFriction(*fields_, frictionDict, *criterion_, *rigidity_)
    );
}


void Foam::rigidPlasticRheology::readCracks()
{
    if
    (
        rigidity_->active()
     && rigidity_->testSource() == rigidRegions::stressSource::elastic
     && !elasticity_->active()
    )
    {
        const dictionary rigidityDict(modelDict("rigidity"));
        FatalIOErrorInFunction(rigidityDict)
            << "Entry 'stress elastic' in " << rigidityDict.name()
            << " needs 'elasticity { active true; }'"
            << exit(FatalIOError);
    }

    const dictionary* cracksDict = findDict("cracks");
    if (cracks_)
    {
        cracks_->read(cracksDict);
    }
    else
    {
        cracks_.reset(new crackFeedback(mesh_, cracksDict));
    }
    if (cracks_->active() && !rigidity_->active() && !elasticity_->active())
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'cracks { active true; }' in " << objectPath()
            << " acts on the rigid regions and the elastic strain: it needs"
            << " 'rigidity' or 'elasticity' active" << exit(FatalIOError);
    }
}


void Foam::rigidPlasticRheology::readSelectableModels()
{
    // One model per sub-dictionary named by a selectable type, in the
    // order of the file; a re-read re-reads them (and builds new ones)
    for (const entry& e : *this)
    {
        if (!e.isDict() || !rheologyModel::selectable(e.keyword()))
        {
            continue;
        }
        const label i = modelTypes_.find(e.keyword());
        if (i >= 0)
        {
            models_[i].read(e.dict());
        }
        else
        {
            modelTypes_.append(e.keyword());
            models_.append(rheologyModel::New(e.keyword(), *fields_, e.dict()));
        }
    }
    // A sub-dictionary removed at run time: the model is off
    forAll(models_, i)
    {
        if (!findDict(modelTypes_[i]))
        {
            models_[i].read(modelDict(modelTypes_[i]));
        }
    }
}


void Foam::rigidPlasticRheology::listStressModels()
{
    stressModels_.clear();
    stressModels_.append(elasticity_.get());
    stressModels_.append(friction_.get());
    for (rheologyModel& model : models_)
    {
        stressModels_.append(&model);
    }
}


void Foam::rigidPlasticRheology::readControls()
{
    readPhase();
    if (!fields_)
    {
        makeFields();
    }
    checkKeywords();
    readSelectableModels();
    readBuiltInModels();
    readCracks();
    listStressModels();
    updateParameters();

    stress_.writeOpt() = active() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidPlasticRheology::rigidPlasticRheology
(
    const fvMesh& mesh,
    const wordList& phaseNames,
    const surfaceScalarField& alphaPhi
)
:
    IOdictionary(rheologyPropertiesIO(mesh)),
    mesh_(mesh),
    phaseNames_(phaseNames),
    alphaPhi_(alphaPhi),
    phaseName_(),
    elasticity_(),
    criterion_(),
    rigidity_(),
    friction_(),
    thermal_(),
    cracks_(),
    fields_(),
    models_(),
    modelTypes_(),
    stressModels_(),
    stress_
    (
        IOobject
        (
            "stress",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedSymmTensor(dimPressure, Zero)
    )
{
    readControls();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::rigidPlasticRheology::anySelectableActive() const
{
    for (const rheologyModel& model : models_)
    {
        if (model.active())
        {
            return true;
        }
    }
    return false;
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::rigidPlasticRheology::divStress(volVectorField& U) const
{
    tmp<fvVectorMatrix> tEqn
    (
        new fvVectorMatrix(U, dimForce)
    );

    // elasticity (eq 3.6), friction (eqs 2.37, 2.38), the selectable
    // models (e.g. herschelBulkley), in that order
    for (const rheologyModel& model : stressModels_)
    {
        if (model.active())
        {
            tEqn.ref() += model.divStress(U);
        }
    }

    return tEqn;
}


Foam::tmp<Foam::volSymmTensorField> Foam::rigidPlasticRheology::wallStress
(
    const volVectorField& U,
    const volScalarField& muEff
) const
{
    tmp<volSymmTensorField> ttau(2*muEff*symm(fvc::grad(U)));
    for (const rheologyModel& model : stressModels_)
    {
        if (model.active())
        {
            ttau.ref() += model.stress();
        }
    }
    return ttau;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::rigidPlasticRheology::elasticWallStress() const
{
    if (elasticity_->active())
    {
        return elasticity_->stress();
    }
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            IOobject("elasticWallStress", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedSymmTensor(dimPressure, Zero)
        )
    );
}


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
    if (cracks_->active())
    {
        correctCracks();
    }

    // Rigid regions (thesis 2.5.2.5): after the pressure correction; the
    // solver then projects U and phi to their motion (rigidProjection.H)
    if (rigidity_->active())
    {
        correctRigidity();
    }
}


void Foam::rigidPlasticRheology::correct()
{
    // elasticity: strain update (eq 3.4) from the velocity and flux after
    // the rigid projection, so that a rigid body stores no strain from the
    // motion the projection discarded
    elasticity_->correct();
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


Foam::tmp<Foam::volSymmTensorField>
Foam::rigidPlasticRheology::shearStress() const
{
    if (elasticity_->active())
    {
        // k_em E: weighted by alpha below
        return elasticity_->modulus()*elasticity_->E();
    }
    if (friction_->active())
    {
        return friction_->stress();
    }
    if (anySelectableActive())
    {
        // The selectable models' stresses (alpha-weighted already)
        tmp<volSymmTensorField> ttau
        (
            new volSymmTensorField
            (
                IOobject("shearStress", mesh_.time().timeName(), mesh_),
                mesh_,
                dimensionedSymmTensor(dimPressure, Zero)
            )
        );
        for (const rheologyModel& model : models_)
        {
            if (model.active())
            {
                ttau.ref() += model.stress();
            }
        }
        return ttau;
    }
    return rigidity_->stress();
}


Foam::scalar Foam::rigidPlasticRheology::deltaTFactor() const
{
    // e.g. elasticity's elastic Courant number limit (maxElasticCo)
    scalar factor = GREAT;
    for (const rheologyModel& model : stressModels_)
    {
        if (model.active())
        {
            factor = min(factor, model.deltaTFactor());
        }
    }

    return factor;
}


void Foam::rigidPlasticRheology::checkFixedDeltaT() const
{
    if (elasticity_->active())
    {
        elasticity_->checkFixedDeltaT();
    }
}


bool Foam::rigidPlasticRheology::read()
{
    bool changed = false;
    {
        const floatingPointTrapsOff noTraps;
        changed = regIOobject::read();
    }
    if (changed)
    {
        readControls();
        return true;
    }
    return false;
}


// ************************************************************************* //
