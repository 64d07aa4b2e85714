/* stream: evenly spaced streamlines against closed forms. A rigid rotation (circles), a uniform
 * translation (straight lines) and a Stokeslet in its meridian plane, whose streamlines are the
 * level sets of the Stokes stream function psi = x^2 / r (force along z); and the spacing rule:
 * no two lines closer than d_test. */
#include "tests.h"
#include "stream.h"

#include <math.h>
#include <stdlib.h>

typedef struct { double *ux, *uz; sd_stream_field f; } field;

static void field_make(field *F, int n, double L, int kind)
{
    F->ux = malloc(sizeof(double) * n * n); F->uz = malloc(sizeof(double) * n * n);
    const double h = 2 * L / (n - 1);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            const double x = -L + i * h, z = -L + j * h, r = hypot(x, z) + 1e-300;
            double ux, uz;
            if (kind == 0) { ux = -z * 0.713; uz = x * 0.713; }             /* rotation, omega = 0.713 */
            else if (kind == 1) { ux = 1.37; uz = 0.41; }                   /* translation */
            else { ux = x * z / (r * r * r); uz = 1 / r + z * z / (r * r * r); } /* Stokeslet, F along z */
            F->ux[j * n + i] = ux; F->uz[j * n + i] = uz;
        }
    F->f = (sd_stream_field){n, -L, -L, h, F->ux, F->uz, NULL, NULL};
}

static int core(void *ctx, double x, double z) { return hypot(x, z) < *(double *)ctx; }

/* the largest relative change along a line of the invariant inv (and the number of lines) */
static double worst(const sd_lines *S, double (*inv)(double, double), int *nl)
{
    double w = 0;
    *nl = S->nlines;
    for (int k = 0; k < S->nlines; k++) {
        const int a = S->start[k];
        const double i0 = inv(S->x[a], S->z[a]);
        for (int p = a; p < a + S->len[k]; p++) w = fmax(w, fabs(inv(S->x[p], S->z[p]) - i0) / (fabs(i0) + 1e-3));
    }
    return w;
}
static double radius(double x, double z) { return hypot(x, z); }
static double offset(double x, double z) { return z - 0.41 / 1.37 * x; }
static double psi(double x, double z) { return x * x / hypot(x, z); }

START_TEST(test_stream_closed_forms)
{
    field F;
    sd_lines S;
    int nl;
    /* rotation: circles (the bilinear interpolation of a linear field is exact: RK4 error only) */
    field_make(&F, 41, 1.5, 0);
    ck_assert_int_eq(sd_stream_lines(&F.f, 0.1, 0, &S), 0);
    double w = worst(&S, radius, &nl);
    ck_assert_msg(nl >= 8 && w < 1e-3, "rotation: %d lines, radius changes by %g", nl, w);
    /* every pair of lines at least d_test apart (points of different lines) */
    double dmin = INFINITY;
    for (int k = 0; k < S.nlines; k++)
        for (int l = k + 1; l < S.nlines; l++)
            for (int p = S.start[k]; p < S.start[k] + S.len[k]; p += 3)
                for (int q = S.start[l]; q < S.start[l] + S.len[l]; q += 3) dmin = fmin(dmin, hypot(S.x[p] - S.x[q], S.z[p] - S.z[q]));
    ck_assert_msg(dmin > 0.5 * 0.1 * 0.9, "lines %g apart, d_test = %g", dmin, 0.05);
    sd_lines_free(&S); free(F.ux); free(F.uz);
    /* translation: straight lines covering the square */
    field_make(&F, 21, 1.0, 1);
    ck_assert_int_eq(sd_stream_lines(&F.f, 0.2, 0, &S), 0);
    w = worst(&S, offset, &nl);
    ck_assert_msg(nl >= 8 && w < 1e-6, "translation: %d lines, offset changes by %g", nl, w);
    sd_lines_free(&S); free(F.ux); free(F.uz);
    /* Stokeslet: psi = x^2/r constant along each line, outside a core of radius 0.25 */
    field_make(&F, 201, 1.5, 2);
    double rc = 0.25;
    F.f.excluded = core; F.f.ctx = &rc;
    ck_assert_int_eq(sd_stream_lines(&F.f, 0.12, 0, &S), 0);
    w = worst(&S, psi, &nl);
    ck_assert_msg(nl >= 10 && w < 0.02, "Stokeslet: %d lines, psi changes by %g (relative)", nl, w);
    /* and a wrong closed form is rejected: the lines of the Stokeslet are not circles */
    ck_assert_msg(worst(&S, radius, &nl) > 0.1, "Stokeslet lines look like circles");
    sd_lines_free(&S); free(F.ux); free(F.uz);
}
END_TEST

Suite *suite_stream(void)
{
    Suite *s = suite_create("stream");
    TCase *tc = tcase_create("stream");
    tcase_add_test(tc, test_stream_closed_forms);
    suite_add_tcase(s, tc);
    return s;
}
