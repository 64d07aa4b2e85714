/* growth: the critical mode's growth slope at alpha_c,f (growth.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growth.h"

extern void dposv_(const char *uplo, const int *n, const int *nrhs, double *a, const int *lda, double *b, const int *ldb, int *info);

double sd_flat_growth_slope(sd_flatinst *fi, sd_swimmer *sw, double acf, const double *xc, const double *v)
{
    sd_model *md = fi->md;
    const int n3 = fi->n3, nF = sd_swimmer_nfree(sw), m = 3 * nF;
    const double d = 1e-5;
    double *xp = malloc(sizeof(double) * (size_t)n3 * 2), *xm = xp ? xp + n3 : NULL;
    double *P = malloc(sizeof(double) * (size_t)(m + 3) * m), *A = malloc(sizeof(double) * (size_t)m * m), *y = malloc(sizeof(double) * m);
    int *fv = malloc(sizeof(int) * nF);
    double out = NAN;
    if (!xp || !P || !A || !y || !fv) goto done;
    memcpy(xp, xc, sizeof(double) * (size_t)n3);
    memcpy(xm, xc, sizeof(double) * (size_t)n3);
    if (sd_flat_branch_at(&fi->fb, acf, acf + d, xp, NULL) || sd_flat_branch_at(&fi->fb, acf, acf - d, xm, NULL)) goto done;
    sd_model_set_alpha(md, acf + d);
    const double lp = sd_mode_stiffness(md, xp, v);
    sd_model_set_alpha(md, acf - d);
    const double lm = sd_mode_stiffness(md, xm, v);
    sd_model_set_alpha(md, acf);
    const double Z0[3] = {0, 0, 0};
    sd_swimmer_set_state(sw, xc, Z0);
    char e[256];
    if (sd_swimmer_mobility_map(sw, P, e, sizeof e)) goto done;
    /* the free beads in the map's order: the coordinates the frame does not hold, vertex by vertex */
    int q = 0;
    for (int i = 0; i < md->mesh->nv && q < nF; i++) if (!md->fixed[3 * i]) fv[q++] = i;
    double vv = 0;
    for (int k = 0; k < m; k++) { y[k] = v[3 * fv[k / 3] + k % 3]; vv += y[k] * y[k]; }
    for (int j = 0; j < m; j++) for (int i = 0; i < m; i++) A[i + (size_t)j * m] = 0.5 * (P[i + (size_t)j * (m + 3)] + P[j + (size_t)i * (m + 3)]);
    double vy = 0;
    double *vc = malloc(sizeof(double) * m);
    if (!vc) goto done;
    memcpy(vc, y, sizeof(double) * m);
    int one = 1, info = 0;
    dposv_("L", &m, &one, A, &m, y, &m, &info);
    if (info == 0) {
        for (int k = 0; k < m; k++) vy += vc[k] * y[k];
        out = -((lp - lm) / (2 * d)) * vv / vy;
    }
    free(vc);
done:
    free(xp); free(P); free(A); free(y); free(fv);
    return out;
}
