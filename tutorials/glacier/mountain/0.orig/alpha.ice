/*--------------------------------*- C++ -*----------------------------------*\
  Crevasse: glacier over a bumpy bed (tutorials/glacier/mountain)
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      alpha.ice;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

dimensions      [0 0 0 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    "(bed|sides|ends|atmosphere)" { type zeroGradient; }
}
