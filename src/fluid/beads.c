/* beads: the 9-bead swimmer. See beads.h. */
#include "beads.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void sd_bead9_shape(double dz, double s, double *x)
{
    static const double ring[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    /* heights of (centre, inner ring, frame) in the three states */
    static const double h[3][3] = {{0, 0, 0}, {1, 1, 0}, {2, 1, 0}};
    int p = (int)floor(s);
    if (p > 2) p = 2;
    if (p < 0) p = 0;
    double u = s - p;
    const double *A = h[p], *B = h[(p + 1) % 3];
    double hc = dz * (A[0] + u * (B[0] - A[0])), hi = dz * (A[1] + u * (B[1] - A[1]));
    x[0] = x[1] = 0; x[2] = hc;
    for (int k = 0; k < 4; k++) {
        x[3 * (1 + k)] = 0.5 * ring[k][0]; x[3 * (1 + k) + 1] = 0.5 * ring[k][1]; x[3 * (1 + k) + 2] = hi;
        x[3 * (5 + k)] = ring[k][0]; x[3 * (5 + k) + 1] = ring[k][1]; x[3 * (5 + k) + 2] = 0.0;
    }
}

int sd_bead9_cycle(const sd_stokes *s, double dz, int steps, double *z, double *dphase, double *net, char *err, size_t errlen)
{
    double Z[3] = {0, 0, 0}, xa[27], xb[27], xm[27], dx[27];
    double zc0 = 0;
    sd_bead9_shape(dz, 0, xa);
    for (int i = 0; i < 9; i++) zc0 += xa[3 * i + 2] / 9;
    if (z) z[0] = 0;
    double zprev = 0;
    for (int p = 0; p < 3; p++) {
        double zstart = zprev;
        for (int k = 0; k < steps; k++) {
            double s0 = p + (double)k / steps, s1 = p + (double)(k + 1) / steps;
            sd_bead9_shape(dz, s0, xa);
            sd_bead9_shape(dz, s1 < 3 ? s1 : 2.999999999999, xb);
            if (s1 >= 3) sd_bead9_shape(dz, 0, xb); /* the end of phase 3 is state 1 */
            double xmid[27];
            sd_bead9_shape(dz, 0.5 * (s0 + s1), xmid);
            for (int q = 0; q < 27; q++) { xm[q] = xmid[q] + Z[q % 3]; dx[q] = xb[q] - xa[q]; }
            double dZ[3];
            if (sd_stokes_rigid_translation(s, 9, xm, dx, dZ, err, errlen)) return 1;
            for (int c = 0; c < 3; c++) Z[c] += dZ[c];
            double zc = Z[2] - zc0;
            for (int i = 0; i < 9; i++) zc += xb[3 * i + 2] / 9;
            zprev = zc;
            if (z) z[p * steps + k + 1] = zc;
        }
        if (dphase) dphase[p] = zprev - zstart;
    }
    *net = zprev;
    return 0;
}
