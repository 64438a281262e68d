/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::floatingPointTrapsOff

Description
    While it lives, no floating-point exception traps (FOAM_SIGFPE): for
    reading a dictionary. With the overflow trap on, a number that does not
    fit a double (modulus 1e400) kills the process with SIGFPE inside strtod;
    without it OpenFOAM's reader (and the geometry side's) refuses the
    number with an error naming the file and the keyword.

    Header only: used by the rheology and the free-surface libraries.

\*---------------------------------------------------------------------------*/

#ifndef floatingPointTrapsOff_H
#define floatingPointTrapsOff_H

#include <fenv.h>

namespace Foam
{

class floatingPointTrapsOff
{
    //- The traps that were on
    const int traps_;

public:

    floatingPointTrapsOff()
    :
        traps_(fegetexcept())
    {
        fedisableexcept(FE_ALL_EXCEPT);
    }

    ~floatingPointTrapsOff()
    {
        // The flags raised while off must not fire when the traps return
        feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(traps_);
    }

    floatingPointTrapsOff(const floatingPointTrapsOff&) = delete;
    void operator=(const floatingPointTrapsOff&) = delete;
};

} // End namespace Foam

#endif

// ************************************************************************* //
