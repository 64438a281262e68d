/*---------------------------------------------------------------------------*\
  Crevasse: rigid-plastic and elasto-plastic flow for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::crackFeedback

Description
    Surface cracks acting back on the flow (thesis chapter 4, the missing
    piece it names). The surfaceCracks function object, running inside the
    solver, publishes the crack edges on the free surface every time step
    (the crackPlanes object in the mesh registry, crackPlanes.H: the ends of
    each crack edge and the unit normal into the dense phase there). Each
    edge a b, swept into the material by the crack depth d along the inward
    normal n, is a crack plane: the quadrilateral a - d n, b - d n,
    b + d n, a + d n. It reaches as far out of the material as into it:
    where a crack has opened, its points lie on the surface down in the
    gap, and the lips above them must be cut too.

    A face is a crack face when the segment between the centres of its two
    cells crosses a crack plane (coupled faces: the centre of the cell on
    the other processor); the cells on both sides of a crack face are cut.
    Then, in the cut cells,
        - the cohesion is zero (cohesion() is multiplied by 1 - crackCut);
        - with elasticity, the elastic strain across the crack is released:
          E <- P E P with P = I - m m, m the unit normal of the crack plane,
          so the crack faces carry no elastic traction (sigma m = 0);
    and the crack faces are closed to the flood fill of the rigid regions
    (rigidRegions::setCrackFaces), so the two sides of a crack are separate
    rigid bodies that can move apart.

    Fields written at write times: crackCut (1 in cut cells), crackNormal.

    Dictionary: 'cracks' in constant/rheologyProperties
    \verbatim
    cracks
    {
        active      true;
        depth       0.05;   // d [m] (> 0): how far a crack reaches below
                            // the surface
    }
    \endverbatim

SourceFiles
    crackFeedback.C (construction, read, update)
    crackFaces/crackGeometry.C (the crack faces and cut cells)
    planeGrid/crackPlaneGrid.C (the crack planes and their search grid)
    cells/crackFeedbackCells.C (cohesion cut, elastic strain released)
    publisher/crackFeedbackPublisher.C (the surfaceCracks function object)

\*---------------------------------------------------------------------------*/

#ifndef crackFeedback_H
#define crackFeedback_H

#include "volFields.H"
#include "boolList.H"
#include "crackPlanes.H"

namespace Foam
{

class crackFeedback
{
    // Private data

        const fvMesh& mesh_;

        //- The 'cracks' dictionary (for the errors)
        dictionary dict_;

        bool active_;

        //- d [m]
        scalar depth_;

        //- Faces a crack plane crosses (all faces, coupled ones included)
        boolList crackFaces_;

        //- 1 in the cells on either side of a crack face
        volScalarField crackCut_;

        //- Unit normal of the crack plane in the cut cells
        volVectorField crackNormal_;


    // Private Member Functions

        //- FatalIOError naming dict unless an enabled surfaceCracks
        //  function object (advecting every step) is in the controlDict's
        //  functions and function objects are on
        void checkPublisher(const dictionary& dict) const;

        //- The crack edges the surfaceCracks function object published;
        //  FatalIOError (naming 'cracks') when none registered them
        const crackPlanes& published() const;


public:

    //- Construct from the 'cracks' dictionary (null: not active)
    crackFeedback(const fvMesh& mesh, const dictionary* dict);

    //- The keywords read from 'cracks' (the check of unknown ones,
    //  dictionaryKeywords.H): a new keyword read in read() is added here
    static wordList keywords();

    //- Read the 'cracks' dictionary (null: not active)
    void read(const dictionary* dict);

    bool active() const { return active_; }

    //- Find the crack faces and cut cells of the published crack edges;
    //  FatalIOError (naming 'cracks' of rheologyProperties) when no
    //  surfaceCracks function object registered the crackPlanes
    void update();

    //- Cohesion times (1 - crackCut)
    void cutCohesion(volScalarField& cohesion) const;

    //- E <- P E P in the cut cells
    void releaseElasticStrain(volSymmTensorField& E) const;

    const boolList& crackFaces() const { return crackFaces_; }
};


} // End namespace Foam

#endif

// ************************************************************************* //
