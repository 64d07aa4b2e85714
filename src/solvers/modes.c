/* modes: one well-defined seed vector from the lowest Hessian modes (see modes.h). */
#include "modes.h"

#include <gsl/gsl_eigen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int sd_rings_init(sd_rings *r, const sd_mesh *m, int nrings)
{
    memset(r, 0, sizeof *r);
    r->nv = m->nv;
    r->nrings = nrings > 1 ? nrings : 1;
    r->ring = malloc(sizeof(int) * (size_t)m->nv);
    r->count = calloc((size_t)r->nrings, sizeof(double));
    r->ref = malloc(sizeof(double) * 3 * (size_t)m->nv);
    if (!r->ring || !r->count || !r->ref) { sd_rings_free(r); return 1; }
    for (int i = 0; i < m->nv; i++) {
        const double x = m->x0[3 * i], y = m->x0[3 * i + 1];
        int b = (int)(hypot(x, y) * r->nrings);
        if (b >= r->nrings) b = r->nrings - 1;
        r->ring[i] = b;
        r->count[b] += 1;
        /* smooth over the disk, with no rotation or mirror symmetry of the lattice */
        for (int c = 0; c < 3; c++) r->ref[3 * i + c] = sin(1.3 + 2.9 * x + 4.7 * y + 1.1 * c + 3.7 * x * y + 2.3 * x * x);
    }
    return 0;
}

void sd_rings_free(sd_rings *r)
{
    free(r->ring); free(r->count); free(r->ref);
    r->ring = NULL; r->count = NULL; r->ref = NULL;
}

/* ring sums of the z part of v into s (nrings) */
static void ring_sums(const sd_rings *r, const double *v, double *s)
{
    memset(s, 0, sizeof(double) * (size_t)r->nrings);
    for (int i = 0; i < r->nv; i++) s[r->ring[i]] += v[3 * i + 2];
}

double sd_mode_axisymmetry(const sd_rings *r, const double *v)
{
    double *s = malloc(sizeof(double) * (size_t)r->nrings), tot = 0, axi = 0;
    if (!s) return NAN;
    ring_sums(r, v, s);
    for (int i = 0; i < r->nv; i++) tot += v[3 * i + 2] * v[3 * i + 2];
    for (int b = 0; b < r->nrings; b++) if (r->count[b] > 0) axi += s[b] * s[b] / r->count[b];
    free(s);
    return tot > 0 ? axi / tot : 0.0;
}

static int same_cluster(double a, double b)
{
    return fabs(b - a) <= SD_MODE_CLUSTER_REL * fmax(fabs(a), fabs(b)) + SD_MODE_CLUSTER_ABS;
}

static double dot(int n, const double *a, const double *b)
{
    double s = 0;
    for (int k = 0; k < n; k++) s += a[k] * b[k];
    return s;
}

/* The cluster spanned by the s columns of V (n3 each; orthonormalised here): *ext gets the extreme
 * (largest if maximise, else smallest) axisymmetric Rayleigh quotient over its span, v its unit
 * representative: the mode itself for a simple eigenvalue, else the projection of the reference field
 * on the span (the extreme's eigenvector where the field is orthogonal to it). */
static int represent(const sd_rings *r, int n3, int s, double *V, int maximise, double *v, double *ext)
{
    /* modified Gram-Schmidt: the solver's vectors are orthonormal to its tolerance, the quotient needs them exactly so */
    for (int j = 0; j < s; j++) {
        double *vj = V + (size_t)j * n3;
        for (int q = 0; q < j; q++) {
            const double *vq = V + (size_t)q * n3, d = dot(n3, vq, vj);
            for (int k = 0; k < n3; k++) vj[k] -= d * vq[k];
        }
        const double nn = sqrt(dot(n3, vj, vj));
        if (!(nn > 0)) return 1;
        for (int k = 0; k < n3; k++) vj[k] /= nn;
    }
    const int nb = r->nrings;
    double *S = malloc(sizeof(double) * (size_t)s * nb);
    gsl_matrix *M = gsl_matrix_alloc((size_t)s, (size_t)s), *E = gsl_matrix_alloc((size_t)s, (size_t)s);
    gsl_vector *mu = gsl_vector_alloc((size_t)s);
    gsl_eigen_symmv_workspace *w = gsl_eigen_symmv_alloc((size_t)s);
    int rc = 0;
    if (!S || !M || !E || !mu || !w) { rc = 1; goto done; }
    for (int j = 0; j < s; j++) ring_sums(r, V + (size_t)j * n3, S + (size_t)j * nb);
    for (int j = 0; j < s; j++)
        for (int q = 0; q < s; q++) {
            double a = 0;
            for (int b = 0; b < nb; b++) if (r->count[b] > 0) a += S[(size_t)j * nb + b] * S[(size_t)q * nb + b] / r->count[b];
            gsl_matrix_set(M, (size_t)j, (size_t)q, a);
        }
    gsl_eigen_symmv(M, mu, E, w);
    gsl_eigen_symmv_sort(mu, E, maximise ? GSL_EIGEN_SORT_VAL_DESC : GSL_EIGEN_SORT_VAL_ASC);
    *ext = gsl_vector_get(mu, 0);
    if (s == 1) { memcpy(v, V, sizeof(double) * (size_t)n3); goto done; }
    memset(v, 0, sizeof(double) * (size_t)n3);
    for (int j = 0; j < s; j++) {
        const double c = dot(n3, r->ref, V + (size_t)j * n3);
        for (int k = 0; k < n3; k++) v[k] += c * V[(size_t)j * n3 + k];
    }
    if (!(sqrt(dot(n3, v, v)) > 1e-8 * sqrt(dot(n3, r->ref, r->ref))))
        for (int j = 0; j < s; j++) {
            const double e = gsl_matrix_get(E, (size_t)j, 0);
            for (int k = 0; k < n3; k++) v[k] += e * V[(size_t)j * n3 + k];
        }
    const double nn = sqrt(dot(n3, v, v));
    for (int k = 0; k < n3; k++) v[k] /= nn;
done:
    free(S);
    if (M) gsl_matrix_free(M);
    if (E) gsl_matrix_free(E);
    if (mu) gsl_vector_free(mu);
    if (w) gsl_eigen_symmv_free(w);
    return rc;
}

int sd_seed_select(const sd_rings *r, int n3, int nev, int ncand, const double *lam, const double *vec, sd_seed_rule rule,
                   int unstable_only, double *v, sd_seed_info *info, char *err, size_t errlen)
{
    sd_seed_info in = {.first = -1, .gap = INFINITY};
    double *V = malloc(sizeof(double) * (size_t)nev * n3), *cand = malloc(sizeof(double) * (size_t)n3), *pick = malloc(sizeof(double) * (size_t)n3);
    int rc = 0;
    if (!V || !cand || !pick) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    /* (an eigenvalue zero to 1e-8 of the largest computed, as at a root alpha_c,f, is marginal: its
     * sign is rounding) */
    double lscale = 0;
    for (int k = 0; k < nev; k++) lscale = fmax(lscale, fabs(lam[k]));
    for (int k = 0; k < ncand && k < nev; k++) if (lam[k] < -1e-8 * lscale) in.unstable++;
    double best = NAN;
    for (int a = 0; a < ncand && a < nev;) {
        int e = a + 1;
        while (e < nev && same_cluster(lam[e - 1], lam[e])) e++;
        const int complete = e < nev, first = a;
        a = e;
        if (!complete) continue;
        double lm = 0;
        for (int k = first; k < e; k++) lm += lam[k];
        lm /= e - first;
        if (in.clusters > 0 && (rule == SD_SEED_LOWEST || (unstable_only && !(lm < 0)))) { in.clusters++; continue; }
        in.clusters++;
        memcpy(V, vec + (size_t)first * n3, sizeof(double) * (size_t)(e - first) * n3);
        double ext = 0;
        if (represent(r, n3, e - first, V, rule != SD_SEED_NONAXISYMMETRIC, cand, &ext)) { snprintf(err, errlen, "mode selection: a degenerate basis or out of memory"); rc = 1; goto done; }
        /* the first cluster, then one whose seed is clearly more (less) axisymmetric; ties keep the lower cluster */
        const double ax = sd_mode_axisymmetry(r, cand);
        const int take = in.first < 0 || (rule == SD_SEED_AXISYMMETRIC && ax > best + 1e-9) || (rule == SD_SEED_NONAXISYMMETRIC && ax < best - 1e-9);
        if (!take) continue;
        best = ax;
        in.first = first; in.size = e - first; in.lambda = lm; in.axisymmetry = ax; in.span_axisymmetry = ext;
        double gap = INFINITY;
        if (first > 0) gap = fmin(gap, lam[first] - lam[first - 1]);
        gap = fmin(gap, lam[e] - lam[e - 1]);
        in.gap = gap / fmax(fabs(lm), SD_MODE_CLUSTER_ABS);
        memcpy(pick, cand, sizeof(double) * (size_t)n3);
    }
    if (in.first < 0) {
        snprintf(err, errlen, "mode selection: the %d lowest modes hold no complete cluster of (nearly) equal eigenvalues below mode %d; ask for more modes", nev, ncand);
        rc = 1;
        goto done;
    }
    /* the sign: mean z positive where it is significant, else a positive overlap with the reference field */
    double sz = 0, az = 0;
    for (int k = 2; k < n3; k += 3) { sz += pick[k]; az += fabs(pick[k]); }
    const double sg = fabs(sz) > 1e-8 * az ? sz : dot(n3, r->ref, pick);
    for (int k = 0; k < n3; k++) v[k] = sg < 0 ? -pick[k] : pick[k];
done:
    free(V); free(cand); free(pick);
    if (info) *info = in;
    return rc;
}

int sd_modes_spread(const sd_rings *r, int n3, int nev, int ncand, const double *lam, const double *vec, double *v, int *nmodes, char *err, size_t errlen)
{
    double *V = malloc(sizeof(double) * (size_t)nev * n3), *cand = malloc(sizeof(double) * (size_t)n3);
    int rc = 0, used = 0;
    if (!V || !cand) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    memset(v, 0, sizeof(double) * (size_t)n3);
    for (int a = 0; a < ncand && a < nev;) {
        int e = a + 1;
        while (e < nev && same_cluster(lam[e - 1], lam[e])) e++;
        const int first = a, size = e - a;
        a = e;
        if (e >= nev) break; /* (a cluster that may continue past the computed modes) */
        memcpy(V, vec + (size_t)first * n3, sizeof(double) * (size_t)size * n3);
        double ext;
        if (represent(r, n3, size, V, 1, cand, &ext)) { snprintf(err, errlen, "mode spread: a degenerate basis or out of memory"); rc = 1; goto done; }
        double sz = 0, az = 0;
        for (int k = 2; k < n3; k += 3) { sz += cand[k]; az += fabs(cand[k]); }
        const double sg = fabs(sz) > 1e-8 * az ? sz : dot(n3, r->ref, cand), w = (sg < 0 ? -1.0 : 1.0) * sqrt((double)size);
        for (int k = 0; k < n3; k++) v[k] += w * cand[k];
        used += size;
    }
    if (used == 0) { snprintf(err, errlen, "mode spread: the %d lowest modes hold no complete cluster below mode %d; ask for more modes", nev, ncand); rc = 1; goto done; }
    const double nn = sqrt(dot(n3, v, v));
    for (int k = 0; k < n3; k++) v[k] /= nn;
done:
    free(V); free(cand);
    if (nmodes) *nmodes = used;
    return rc;
}
