/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "rheologyModel.H"
#include "Switch.H"
#include "dictionaryKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rheologyModel, 0);
    defineRunTimeSelectionTable(rheologyModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rheologyModel::rheologyModel
(
    const rheologyFields& fields,
    const dictionary& dict
)
:
    fields_(fields),
    active_(readActive(dict))
{}


Foam::autoPtr<Foam::rheologyModel> Foam::rheologyModel::New
(
    const word& type,
    const rheologyFields& fields,
    const dictionary& dict
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown rheology model '" << type << "' in " << dict.name()
            << nl << "    Valid models: " << types()
            << exit(FatalIOError);
    }
    return cstrIter()(fields, dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::rheologyModel::selectable(const word& type)
{
    return
        dictionaryConstructorTablePtr_
     && dictionaryConstructorTablePtr_->found(type);
}


Foam::wordList Foam::rheologyModel::types()
{
    return
        dictionaryConstructorTablePtr_
      ? dictionaryConstructorTablePtr_->sortedToc()
      : wordList();
}


bool Foam::rheologyModel::readActive(const dictionary& dict)
{
    return dict.getOrDefault<Switch>("active", true);
}


void Foam::rheologyModel::read(const dictionary& dict)
{
    // An unknown (misspelt) keyword first, before a missing parameter
    dictionaryKeywords::check(dict, keywords());
    active_ = readActive(dict);
}


// ************************************************************************* //
