/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Description
    Restart safety: a run killed while writing a time folder leaves it with
    fields missing or cut short, and 'startFrom latestTime' would then stop
    on a missing field, or (phi, E missing) quietly restart from other
    values. Before anything is read, the start time folder, if a run wrote
    it (it has uniform/time), must hold every file the previous written
    time holds (or U, p_rgh, p, phi and alpha.<first phase> when there is
    none), each ending with
    OpenFOAM's end divider. Otherwise a FatalIOError names the folder, what
    is wrong with it, and the time folder to restart from.

    checkStartTime(runTime) is called after createTime.H, on every
    processor (their folders are checked together); then
    restoreStartTimeValue(runTime) takes the start time's exact value from
    its uniform/time, so that a restart adds its steps to the same number
    as the uninterrupted run.

\*---------------------------------------------------------------------------*/

#include "OSspecific.H"
#include "IFstream.H"
#include "IOdictionary.H"

#include <fstream>

namespace
{

//- Whether the file ends with OpenFOAM's end divider (written last, after
//  the data); a compressed file counts as complete
bool endsWithDivider(const Foam::fileName& file)
{
    if (file.hasExt("gz"))
    {
        return true;
    }
    const std::string divider
    (
        "// *************************************************************************"
        " //"
    );
    std::ifstream is(file.c_str(), std::ios::binary | std::ios::ate);
    if (!is)
    {
        return false;
    }
    const std::streamoff size = is.tellg();
    const std::streamoff tail = std::min<std::streamoff>(size, 256);
    std::string end(tail, '\0');
    is.seekg(size - tail);
    is.read(&end[0], tail);
    const std::size_t last = end.find_last_not_of(" \t\r\n");
    return
        last != std::string::npos
     && last + 1 >= divider.size()
     && end.compare(last + 1 - divider.size(), divider.size(), divider) == 0;
}


//- The field files of a time folder (the .gz extension dropped)
Foam::wordHashSet fieldFiles(const Foam::fileName& dir)
{
    Foam::wordHashSet names;
    for (const Foam::fileName& f : Foam::readDir(dir, Foam::fileName::FILE))
    {
        names.insert(f.hasExt("gz") ? f.lessExt() : f);
    }
    return names;
}


bool writtenByRun(const Foam::fileName& timeDir)
{
    return
        Foam::isFile(timeDir/"uniform"/"time")
     || Foam::isFile(timeDir/"uniform"/"time.gz");
}


void checkStartTime(const Foam::Time& runTime)
{
    using namespace Foam;

    const fileName timeDir(runTime.timePath());
    DynamicList<string> problems;
    word previousName;

    if (writtenByRun(timeDir))
    {
        // The previous time folder written by a run: its files are those a
        // write gives
        const instantList times(runTime.times());
        wordHashSet expected;
        for (label i = times.size() - 1; i >= 0; --i)
        {
            if (times[i].value() < runTime.value() - 1e-9*mag(runTime.value()))
            {
                const fileName dir(runTime.path()/times[i].name());
                if (previousName.empty())
                {
                    previousName = times[i].name();
                }
                if (writtenByRun(dir))
                {
                    expected = fieldFiles(dir);
                    break;
                }
            }
        }
        if (expected.empty())
        {
            // The first written time: the fields interFoam always writes
            expected = wordHashSet({"U", "p_rgh", "p", "phi"});
            IOobject transportIO
            (
                "transportProperties",
                runTime.constant(),
                runTime,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            );
            if (transportIO.typeHeaderOk<IOdictionary>(true))
            {
                const IOdictionary transport(transportIO);
                wordList phases;
                if (transport.readIfPresent("phases", phases) && phases.size())
                {
                    expected.insert("alpha." + phases[0]);
                }
            }
        }

        const wordHashSet present(fieldFiles(timeDir));
        for (const word& name : expected.sortedToc())
        {
            if (!present.found(name))
            {
                problems.append("no " + name);
            }
        }
        for (const fileName& f : readDir(timeDir, fileName::FILE))
        {
            if (!endsWithDivider(timeDir/f))
            {
                problems.append(f + " is cut short");
            }
        }
        if (!endsWithDivider(timeDir/"uniform"/"time"))
        {
            problems.append("uniform/time is cut short");
        }
    }

    // Every processor's findings, on every processor
    List<stringList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = stringList(problems);
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    stringList found;
    forAll(all, proci)
    {
        for (const string& p : all[proci])
        {
            found.append
            (
                Pstream::parRun()
              ? string("processor" + Foam::name(proci) + ": " + p)
              : p
            );
        }
    }
    if (found.empty())
    {
        return;
    }

    FatalIOError
    (
        FUNCTION_NAME, __FILE__, __LINE__, runTime.globalPath()/runTime.timeName()
    )   << "The start time folder " << runTime.timeName() << " of "
        << runTime.globalPath() << " is incomplete (a run killed while"
        << " writing it?): ";
    forAll(found, i)
    {
        FatalIOError<< (i ? ", " : "") << found[i].c_str();
    }
    FatalIOError<< nl << "    remove the time folder " << runTime.timeName()
        << (Pstream::parRun() ? " (of every processor*)" : "")
        << " to restart from "
        << (previousName.empty() ? word("the previous time") : previousName)
        << exit(FatalIOError);
}

//- The start time's value as the run that wrote it had it. OpenFOAM takes
//  the value of the folder's name ("0.05") when uniform/time's name agrees,
//  not the stored value (0.0500000000000000375, the sum of the steps), so a
//  restart would go on from a time off in its last digits: every later time,
//  and every interval between crack frames, then differs from the
//  uninterrupted run's by round-off. Restores the stored value when it has
//  the same name.
void restoreStartTimeValue(Foam::Time& runTime)
{
    using namespace Foam;
    IOobject timeIO
    (
        "time", runTime.timeName(), "uniform", runTime,
        IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
    );
    if (!timeIO.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }
    const IOdictionary timeDict(timeIO);
    scalar stored;
    if
    (
        timeDict.readIfPresent("value", stored)
     && stored != runTime.value()
     && runTime.timeName(stored) == runTime.timeName()
    )
    {
        runTime.setTime(stored, runTime.timeIndex());
    }
}

} // End anonymous namespace


// ************************************************************************* //
