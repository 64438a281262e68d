#include "symmetricEigen.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::symmetricEigen(const symmTensor& S, vector& lambda, tensor& axes)
{
    scalar a[3][3] =
    {
        {S.xx(), S.xy(), S.xz()},
        {S.xy(), S.yy(), S.yz()},
        {S.xz(), S.yz(), S.zz()}
    };
    scalar v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (label sweep = 0; sweep < 50; ++sweep)
    {
        const scalar off = sqr(a[0][1]) + sqr(a[0][2]) + sqr(a[1][2]);
        const scalar diag = sqr(a[0][0]) + sqr(a[1][1]) + sqr(a[2][2]);
        if (off <= 1e-30*diag || off < VSMALL)
        {
            break;
        }
        for (label p = 0; p < 2; ++p)
        {
            for (label q = p + 1; q < 3; ++q)
            {
                if (mag(a[p][q]) < VSMALL) continue;
                // The rotation that zeroes a[p][q]
                const scalar theta = (a[q][q] - a[p][p])/(2*a[p][q]);
                const scalar t =
                    (theta >= 0 ? 1 : -1)/(mag(theta) + Foam::sqrt(sqr(theta) + 1));
                const scalar c = 1/Foam::sqrt(sqr(t) + 1);
                const scalar sn = t*c;
                for (label k = 0; k < 3; ++k)
                {
                    const scalar akp = a[k][p], akq = a[k][q];
                    a[k][p] = c*akp - sn*akq;
                    a[k][q] = sn*akp + c*akq;
                }
                for (label k = 0; k < 3; ++k)
                {
                    const scalar apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c*apk - sn*aqk;
                    a[q][k] = sn*apk + c*aqk;
                }
                for (label k = 0; k < 3; ++k)
                {
                    const scalar vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c*vkp - sn*vkq;
                    v[k][q] = sn*vkp + c*vkq;
                }
            }
        }
    }
    for (direction k = 0; k < 3; ++k)
    {
        lambda[k] = a[k][k];
        for (direction d = 0; d < 3; ++d)
        {
            axes(k, d) = v[d][k];   // eigenvector k is column k of v
        }
    }
}


// ************************************************************************* //
