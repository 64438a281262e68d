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


// ************************************************************************* //
