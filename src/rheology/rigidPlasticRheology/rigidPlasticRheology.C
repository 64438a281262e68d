/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rigidPlasticRheology.H"
#include "rheologyParameters.H"
#include "dictionaryKeywords.H"
#include "floatingPointTrapsOff.H"
#include "OSspecific.H"
#include "fvm.H"
#include "fvc.H"
#include "IOmanip.H"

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
            << " with the keywords phase, elasticity, rigidity and friction"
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

const Foam::dictionary&
Foam::rigidPlasticRheology::modelDict(const word& name) const
{
    const dictionary* dictPtr = findDict(name);
    if (!dictPtr)
    {
        FatalIOErrorInFunction(*this)
            << "Sub-dictionary '" << name << "' not found in "
            << objectPath() << nl
            << "    each of elasticity, rigidity and friction needs at least"
            << " 'active true|false;'"
            << exit(FatalIOError);
    }
    return *dictPtr;
}


Foam::scalar Foam::rigidPlasticRheology::phaseDensity(const word& phase) const
{
    if (!mesh_.foundObject<IOdictionary>("transportProperties"))
    {
        return 0;
    }
    const dictionary& transport =
        mesh_.lookupObject<IOdictionary>("transportProperties");
    const dictionary* phaseDict = transport.findDict(phase);
    if (!phaseDict || !phaseDict->found("rho"))
    {
        return 0;
    }
    return dimensionedScalar("rho", dimDensity, *phaseDict).value();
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
        {"phase", "elasticity", "rigidity", "friction", "temperature", "cracks"}
    );
    check(modelDict("elasticity"), elasticStrain::keywords());
    check
    (
        modelDict("rigidity"),
        join({mohrCoulomb::keywords(), rigidRegions::keywords()})
    );
    check(modelDict("friction"), internalFriction::keywords());
    if (const dictionary* dictPtr = findDict("temperature"))
    {
        check(*dictPtr, thermalModel::keywords());
    }
    if (const dictionary* dictPtr = findDict("cracks"))
    {
        check(*dictPtr, crackFeedback::keywords());
    }
}


void Foam::rigidPlasticRheology::updateParameters()
{
    if (thermal_->active())
    {
        elasticity_->updateParameters(thermal_->T());
        criterion_->updateParameters(thermal_->T());
    }
}


void Foam::rigidPlasticRheology::readControls()
{
    phaseName_ = get<word>("phase");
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

    checkKeywords();

    // The temperature first: the other parameters may be functions of it
    const dictionary* temperatureDict = findDict("temperature");
    if (thermal_)
    {
        thermal_->read(temperatureDict);
    }
    else
    {
        thermal_.reset
        (
            new thermalModel
            (
                mesh_, alphaName(), densePhaseDensity(), temperatureDict
            )
        );
    }
    const bool withTemperature = thermal_->active();

    if (elasticity_)
    {
        elasticity_->read(modelDict("elasticity"), withTemperature);
    }
    else
    {
        elasticity_.reset
        (
            new elasticStrain
            (
                mesh_, alphaName(), modelDict("elasticity"), withTemperature
            )
        );
    }

    const dictionary& rigidityDict = modelDict("rigidity");
    const dictionary& frictionDict = modelDict("friction");
    const bool needCriterion =
        rigidityDict.get<Switch>("active") || frictionDict.get<Switch>("active");

    if (criterion_)
    {
        criterion_->read(rigidityDict, needCriterion, withTemperature);
        rigidity_->read(rigidityDict);
        friction_->read(frictionDict);
    }
    else
    {
        criterion_.reset
        (
            new mohrCoulomb(mesh_, rigidityDict, needCriterion, withTemperature)
        );
        rigidity_.reset
        (
            new rigidRegions(mesh_, *criterion_, alphaName(), rigidityDict)
        );
        friction_.reset
        (
            new internalFriction(mesh_, *criterion_, alphaName(), frictionDict)
        );
    }

    if
    (
        rigidity_->active()
     && rigidity_->stress() == rigidRegions::stressSource::elastic
     && !elasticity_->active()
    )
    {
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

    updateParameters();

    stress_.writeOpt() = active() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidPlasticRheology::rigidPlasticRheology
(
    const fvMesh& mesh,
    const wordList& phaseNames
)
:
    IOdictionary(rheologyPropertiesIO(mesh)),
    mesh_(mesh),
    phaseNames_(phaseNames),
    phaseName_(),
    elasticity_(),
    criterion_(),
    rigidity_(),
    friction_(),
    thermal_(),
    cracks_(),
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

Foam::tmp<Foam::fvVectorMatrix>
Foam::rigidPlasticRheology::divStress(volVectorField& U) const
{
    tmp<fvVectorMatrix> tEqn
    (
        new fvVectorMatrix(U, dimForce)
    );

    // elasticity: the divergence of the elastic stress (eq 3.6)
    if (elasticity_->active())
    {
        tEqn.ref() += elasticity_->divStress(U);
    }

    // Internal friction of the plastic cells (eqs 2.37, 2.38)
    if (friction_->active())
    {
        tEqn.ref() += friction_->divStress
        (
            U,
            mesh_.lookupObject<volScalarField>("rho"),
            mesh_.lookupObject<volScalarField>("p"),
            rigidity_->active() ? &rigidity_->rigid() : nullptr
        );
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
    if (elasticity_->active())
    {
        ttau.ref() += elasticity_->stress();
    }
    if (friction_->active())
    {
        ttau.ref() += friction_->stress
        (
            U,
            mesh_.lookupObject<volScalarField>("rho"),
            mesh_.lookupObject<volScalarField>("p")
        );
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


void Foam::rigidPlasticRheology::solveTemperature
(
    const surfaceScalarField& alphaPhi
)
{
    if (thermal_->active())
    {
        // Energy equation of the dense phase, then the parameters from T
        thermal_->correct(alphaPhi);
        updateParameters();
    }
}


void Foam::rigidPlasticRheology::findRigidBodies()
{
    // Surface cracks: no cohesion in the cells they cut, no elastic strain
    // across them, no rigid body across them
    if (cracks_->active())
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
            cracks_->releaseElasticStrain
            (
                mesh_.lookupObjectRef<volSymmTensorField>("E")
            );
        }
        rigidity_->setCrackFaces(&cracks_->crackFaces());
    }

    const volScalarField& rho = mesh_.lookupObject<volScalarField>("rho");
    const volScalarField& p = mesh_.lookupObject<volScalarField>("p");

    // Rigid regions (thesis 2.5.2.5): after the pressure correction. The
    // test takes the elastic stress of the stored strain, the stress the
    // momentum equation of this step applied (elasticStrain::divStress)
    if (rigidity_->active())
    {
        const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
        const tmp<volSymmTensorField> tau
        (
            rigidity_->stress() == rigidRegions::stressSource::elastic
          ? elasticity_->stress()
          : rigidity_->strainRateStress(U, rho)
        );
        rigidity_->correct(U, rho, p, tau());
    }
}


void Foam::rigidPlasticRheology::correct()
{
    const volScalarField& rho = mesh_.lookupObject<volScalarField>("rho");
    const volScalarField& p = mesh_.lookupObject<volScalarField>("p");

    // elasticity: strain update (eq 3.4) from the velocity and flux after
    // the rigid projection, so that a rigid body stores no strain from the
    // motion the projection discarded
    elasticity_->correct();
    if (cracks_->active() && elasticity_->active())
    {
        // and none across the cracks from this step's rate either
        cracks_->releaseElasticStrain
        (
            mesh_.lookupObjectRef<volSymmTensorField>("E")
        );
        elasticity_->updateStress();
    }

    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName());

    // The budget of the dense phase: its volume and kinetic energy
    {
        const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
        const scalarField& V = mesh_.V();
        const scalarField& a = alpha.primitiveField();
        const scalar volume = gSum(a*V);
        const scalar kinetic =
            gSum(0.5*a*rho.primitiveField()*magSqr(U.primitiveField())*V);
        Info<< "Dense phase " << phaseName_ << ": volume "
            << setprecision(15) << volume << " kineticEnergy " << kinetic
            << setprecision(IOstream::defaultPrecision()) << endl;
    }

    if (mesh_.time().writeTime())
    {
        stress_ = alpha*(shearStress() - p*symmTensor::I);
    }
}


Foam::tmp<Foam::volSymmTensorField>
Foam::rigidPlasticRheology::shearStress() const
{
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const volScalarField& rho = mesh_.lookupObject<volScalarField>("rho");
    const volScalarField& p = mesh_.lookupObject<volScalarField>("p");

    if (elasticity_->active())
    {
        // k_em E: weighted by alpha below
        return
            elasticity_->modulus()
           *mesh_.lookupObject<volSymmTensorField>("E");
    }
    if (friction_->active())
    {
        return friction_->stress(U, rho, p);
    }
    return rigidity_->strainRateStress(U, rho);
}


Foam::scalar Foam::rigidPlasticRheology::deltaTFactor() const
{
    scalar factor = GREAT;

    // elasticity: the elastic Courant number limit (maxElasticCo)
    if (elasticity_->active())
    {
        factor = min(factor, elasticity_->deltaTFactor());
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
