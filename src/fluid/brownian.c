/* brownian: Brownian dynamics of the framed disk. See brownian.h. */
#include "brownian.h"

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stability.h"

extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void dpotri_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda, double *b, const int *ldb, int *info);
extern void dsygv_(const int *itype, const char *jobz, const char *uplo, const int *n, double *a, const int *lda, double *b, const int *ldb,
                   double *w, double *work, const int *lwork, int *info);
extern void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double *alpha, const double *a, const int *lda,
                   const double *b, const int *ldb, const double *beta, double *c, const int *ldc);
extern void dtrmv_(const char *uplo, const char *t, const char *diag, const int *n, const double *a, const int *lda, double *x, const int *incx);
extern void dtrsv_(const char *uplo, const char *t, const char *diag, const int *n, const double *a, const int *lda, double *x, const int *incx);
extern void dgetrf_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);
extern void dgetrs_(const char *t, const int *n, const int *nrhs, const double *a, const int *lda, const int *ipiv, double *b, const int *ldb, int *info);

struct sd_bd {
    sd_swimmer *sw;
    sd_model *md;
    sd_stokes st;
    sd_bd_opts o;
    int nv, nF, nq, *F, *ipiv, k_chol, have;
    double *xr, Z[3], *xl, *xref /* the shape (relative) at the last refresh */, *M, *R, *LR, *K, *Rd, *g, *rhs, *xi, *work, *div_held;
    double dt_k, drift_ratio; /* drift_ratio: the largest |k_BT div M_q| */
    double RZZi[9], zswim[3]; /* (R_q's frame block)^-1 at the refresh; the frame's displacement less the thermal force on it */
    long refreshes;
    sd_hess *h;
    gsl_rng *rng;
};

int sd_bd_dim(const sd_bd *b) { return b->nq; }
long sd_bd_refreshes(const sd_bd *b) { return b->refreshes; }
double sd_bd_drift_max(const sd_bd *b) { return b->drift_ratio; }
void sd_bd_swim_displacement(const sd_bd *b, double *d) { for (int c = 0; c < 3; c++) d[c] = b->zswim[c]; }

void sd_bd_free(sd_bd *b)
{
    if (!b) return;
    free(b->F); free(b->ipiv); free(b->xr); free(b->xl); free(b->xref); free(b->M); free(b->R); free(b->LR); free(b->K);
    free(b->Rd); free(b->g); free(b->rhs); free(b->xi); free(b->work); free(b->div_held);
    sd_hess_free(b->h);
    if (b->rng) gsl_rng_free(b->rng);
    free(b);
}

sd_bd *sd_bd_create(sd_swimmer *sw, const sd_stokes *st, const sd_bd_opts *o, char *err, size_t errlen)
{
    sd_bd *b = calloc(1, sizeof *b);
    if (!b) { snprintf(err, errlen, "out of memory"); return NULL; }
    b->sw = sw; b->md = sd_swimmer_model(sw); b->st = *st; b->o = *o;
    const sd_mesh *m = b->md->mesh;
    b->nv = m->nv;
    b->nF = sd_swimmer_nfree(sw);
    b->nq = 3 * b->nF + 3;
    const size_t n3 = 3 * (size_t)b->nv, nq = (size_t)b->nq;
    b->F = malloc(sizeof(int) * (size_t)b->nF);
    b->ipiv = malloc(sizeof(int) * nq);
    b->xr = malloc(sizeof(double) * n3); b->xl = malloc(sizeof(double) * n3); b->xref = malloc(sizeof(double) * n3);
    b->g = malloc(sizeof(double) * n3);
    b->M = o->free_draining ? NULL : malloc(sizeof(double) * n3 * n3);
    b->R = malloc(sizeof(double) * nq * nq); b->LR = malloc(sizeof(double) * nq * nq); b->K = malloc(sizeof(double) * nq * nq);
    b->work = malloc(sizeof(double) * nq * nq);
    b->Rd = calloc(nq, sizeof(double)); b->rhs = malloc(sizeof(double) * nq); b->xi = malloc(sizeof(double) * nq);
    b->h = sd_hess_create(m);
    b->rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!b->F || !b->ipiv || !b->xr || !b->xl || !b->xref || !b->g || (!o->free_draining && !b->M) || !b->R || !b->LR || !b->K || !b->work ||
        !b->Rd || !b->rhs || !b->xi || !b->h || !b->rng) {
        snprintf(err, errlen, "out of memory for the Brownian dynamics (%d beads)", b->nv);
        sd_bd_free(b);
        return NULL;
    }
    gsl_rng_set(b->rng, o->seed);
    b->o.div = NULL;
    if (o->drift_hold && o->div) {
        if (!(b->div_held = malloc(sizeof(double) * nq))) { snprintf(err, errlen, "out of memory"); sd_bd_free(b); return NULL; }
        memcpy(b->div_held, o->div, sizeof(double) * nq);
    }
    int q = 0;
    for (int i = 0; i < b->nv; i++) if (!b->md->fixed[3 * i]) b->F[q++] = i;
    if (q != b->nF) { snprintf(err, errlen, "the swimmer's free beads are not the model's unheld vertices"); sd_bd_free(b); return NULL; }
    return b;
}

/* R_q = A^T M^-1 A at lab positions xl (nq x nq, column-major, symmetric). Returns 0, or non-zero. */
static int assemble_R(sd_bd *b, const double *xl, double *R)
{
    const int n3 = 3 * b->nv, nq = b->nq, m = 3 * b->nF;
    memset(R, 0, sizeof(double) * (size_t)nq * nq);
    if (b->o.free_draining) {
        const double c = 6.0 * M_PI * b->st.eta * b->st.a;
        for (int a = 0; a < m; a++) { R[a + (size_t)a * nq] = c; R[a + (size_t)(m + a % 3) * nq] = R[(m + a % 3) + (size_t)a * nq] = c; }
        for (int c3 = 0; c3 < 3; c3++) R[(m + c3) + (size_t)(m + c3) * nq] = c * b->nv;
        return 0;
    }
    double *M = b->M;
    sd_stokes_matrix(&b->st, b->nv, xl, M);
    int info = 0;
    dpotrf_("L", &n3, M, &n3, &info);
    if (info) return 1;
    dpotri_("L", &n3, M, &n3, &info);
    if (info) return 1;
    for (int j = 0; j < n3; j++) for (int i = 0; i < j; i++) M[i + (size_t)j * n3] = M[j + (size_t)i * n3];
    /* row sums of M^-1 per Cartesian component: S[i][c] = sum_j Minv[i, 3j + c] */
    double *S = b->work; /* (n3 x 3 <= nq x nq) */
    for (int i = 0; i < n3; i++)
        for (int c = 0; c < 3; c++) {
            double s = 0;
            for (int j = c; j < n3; j += 3) s += M[i + (size_t)j * n3];
            S[i + (size_t)c * n3] = s;
        }
    for (int k = 0; k < b->nF; k++)
        for (int c = 0; c < 3; c++) {
            const int a = 3 * k + c, ia = 3 * b->F[k] + c;
            for (int l = 0; l < b->nF; l++)
                for (int e = 0; e < 3; e++) R[a + (size_t)(3 * l + e) * nq] = M[ia + (size_t)(3 * b->F[l] + e) * n3];
            for (int e = 0; e < 3; e++) R[a + (size_t)(m + e) * nq] = R[(m + e) + (size_t)a * nq] = S[ia + (size_t)e * n3];
        }
    for (int c = 0; c < 3; c++)
        for (int e = 0; e < 3; e++) {
            double s = 0;
            for (int i = c; i < n3; i += 3) s += S[i + (size_t)e * n3];
            R[(m + c) + (size_t)(m + e) * nq] = s;
        }
    return 0;
}

static void lab(const sd_bd *b, const double *xr, const double *Z, double *xl)
{
    for (int i = 0; i < b->nv; i++) for (int c = 0; c < 3; c++) xl[3 * i + c] = xr[3 * i + c] + Z[c];
}

/* M_q = R_q^-1 at lab positions xl into Mq */
static int mobility_at(sd_bd *b, const double *xl, double *Mq)
{
    const int nq = b->nq;
    int info = 0;
    if (assemble_R(b, xl, Mq)) return 1;
    dpotrf_("L", &nq, Mq, &nq, &info);
    if (info) return 1;
    dpotri_("L", &nq, Mq, &nq, &info);
    if (info) return 1;
    for (int j = 0; j < nq; j++) for (int i = 0; i < j; i++) Mq[i + (size_t)j * nq] = Mq[j + (size_t)i * nq];
    return 0;
}

sd_status sd_bd_mobility(sd_bd *b, double *Mq, char *err, size_t errlen)
{
    sd_swimmer_get_state(b->sw, b->xr, b->Z);
    lab(b, b->xr, b->Z, b->xl);
    if (mobility_at(b, b->xl, Mq)) { snprintf(err, errlen, "the mobility is not positive definite (overlapping beads?)"); return SD_ERROR; }
    return SD_OK;
}

sd_status sd_bd_divergence(sd_bd *b, double h, double *d, char *err, size_t errlen)
{
    const int nq = b->nq, m = 3 * b->nF;
    double *Mp = malloc(sizeof(double) * (size_t)nq * nq * 2), *Mm = Mp ? Mp + (size_t)nq * nq : NULL, *x = malloc(sizeof(double) * 3 * (size_t)b->nv);
    sd_status rc = SD_OK;
    if (!Mp || !x) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    sd_swimmer_get_state(b->sw, b->xr, b->Z);
    lab(b, b->xr, b->Z, x);
    memset(d, 0, sizeof(double) * (size_t)nq);
    /* (the Z directions move every bead alike: M_q does not change along them) */
    for (int a = 0; a < m; a++) {
        const int ia = 3 * b->F[a / 3] + a % 3;
        const double x0 = x[ia];
        x[ia] = x0 + h;
        int r1 = mobility_at(b, x, Mp);
        x[ia] = x0 - h;
        int r2 = mobility_at(b, x, Mm);
        x[ia] = x0;
        if (r1 || r2) { snprintf(err, errlen, "the mobility is not positive definite near the state"); rc = SD_ERROR; goto done; }
        for (int r = 0; r < nq; r++) d[r] += (Mp[r + (size_t)a * nq] - Mm[r + (size_t)a * nq]) / (2 * h);
    }
done:
    free(Mp); free(x);
    return rc;
}

/* dT/dr_c (c = 0, 1, 2: D + 9 c, 3 x 3) of the pair mobility T(r) = mu0 (iso(d) I + rr(d) r r^T) of
 * sd_stokes_matrix (the same kinds, the same overlap branch), d = |r| */
static void pair_gradient(const sd_stokes *s, const double r[3], double D[27])
{
    const double mu0 = 1.0 / (6.0 * M_PI * s->eta * s->a), a = s->a, a34 = 0.75 * a;
    const double c3 = (s->kind == SD_MOB_RPY ? 0.5 : 0.25) * a * a * a, a2 = s->kind == SD_MOB_RPY ? 4.0 * a * a : 0.0;
    const double q2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2], d = sqrt(q2), id = 1.0 / d;
    double rr, diso, drr; /* rr(d) and the d-derivatives of iso and rr */
    if (q2 < a2) { rr = 3.0 / (32.0 * a * d); diso = -9.0 / (32.0 * a); drr = -3.0 / (32.0 * a * q2); }
    else {
        const double id2 = id * id;
        rr = id * id2 * (a34 - 3.0 * c3 * id2);
        diso = -id2 * (a34 + 3.0 * c3 * id2);
        drr = -3.0 * id2 * id2 * (a34 - 5.0 * c3 * id2);
    }
    for (int c = 0; c < 3; c++)
        for (int p = 0; p < 3; p++)
            for (int q = 0; q < 3; q++)
                D[9 * c + 3 * p + q] = mu0 * ((p == q ? diso * r[c] * id : 0.0) + drr * r[c] * id * r[p] * r[q] + rr * ((p == c ? r[q] : 0.0) + (q == c ? r[p] : 0.0)));
}

sd_status sd_bd_divergence_exact(sd_bd *b, double *d, char *err, size_t errlen)
{
    const int nq = b->nq, m = 3 * b->nF, n3 = 3 * b->nv, nv = b->nv;
    memset(d, 0, sizeof(double) * (size_t)nq);
    if (b->o.free_draining) return SD_OK; /* (M_q constant) */
    double *Mq = malloc(sizeof(double) * (size_t)nq * nq), *C = malloc(sizeof(double) * (size_t)n3 * nq), *G = malloc(sizeof(double) * (size_t)n3 * nq);
    double *v = calloc((size_t)n3, sizeof(double)), *w = malloc(sizeof(double) * (size_t)nq);
    sd_status rc = SD_OK;
    if (!Mq || !C || !G || !v || !w) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    sd_swimmer_get_state(b->sw, b->xr, b->Z);
    lab(b, b->xr, b->Z, b->xl);
    /* R_q (into Mq), with B = M^-1 left in b->M */
    if (assemble_R(b, b->xl, Mq)) { snprintf(err, errlen, "the mobility is not positive definite (overlapping beads?)"); rc = SD_ERROR; goto done; }
    const double *B = b->M;
    /* C = B A: the free beads' columns of B, and the row sums per component for the frame's columns */
    for (int a = 0; a < m; a++) memcpy(C + (size_t)a * n3, B + (size_t)(3 * b->F[a / 3] + a % 3) * n3, sizeof(double) * (size_t)n3);
    for (int e = 0; e < 3; e++)
        for (int i = 0; i < n3; i++) {
            double s = 0;
            for (int j = e; j < n3; j += 3) s += B[i + (size_t)j * n3];
            C[i + (size_t)(m + e) * n3] = s;
        }
    int info = 0;
    dpotrf_("L", &nq, Mq, &nq, &info);
    if (!info) dpotri_("L", &nq, Mq, &nq, &info);
    if (info) { snprintf(err, errlen, "R_q is not positive definite"); rc = SD_ERROR; goto done; }
    for (int j = 0; j < nq; j++) for (int i = 0; i < j; i++) Mq[i + (size_t)j * nq] = Mq[j + (size_t)i * nq];
    {
        const double one = 1.0, zero = 0.0;
        dgemm_("N", "N", &n3, &nq, &nq, &one, C, &n3, Mq, &nq, &zero, G, &n3);
    }
    /* v = sum over the free coordinates a (bead i, component c) of D_a G[:, a], D_a = dM/dx_ic: the
     * pair blocks of bead i's rows and columns, T'(x_i - x_j) in both */
    for (int a = 0; a < m; a++) {
        const int i = b->F[a / 3], c = a % 3;
        const double *g = G + (size_t)a * n3;
        for (int j = 0; j < nv; j++) {
            if (j == i) continue;
            const double r[3] = {b->xl[3 * i] - b->xl[3 * j], b->xl[3 * i + 1] - b->xl[3 * j + 1], b->xl[3 * i + 2] - b->xl[3 * j + 2]};
            double D[27];
            pair_gradient(&b->st, r, D);
            const double *Dc = D + 9 * c;
            for (int p = 0; p < 3; p++)
                for (int q = 0; q < 3; q++) {
                    v[3 * i + p] += Dc[3 * p + q] * g[3 * j + q];
                    v[3 * j + p] += Dc[3 * p + q] * g[3 * i + q];
                }
        }
    }
    /* div = M_q C^T v */
    for (int a = 0; a < nq; a++) {
        double s = 0;
        for (int k = 0; k < n3; k++) s += C[k + (size_t)a * n3] * v[k];
        w[a] = s;
    }
    for (int r = 0; r < nq; r++) {
        double s = 0;
        for (int a = 0; a < nq; a++) s += Mq[r + (size_t)a * nq] * w[a];
        d[r] = s;
    }
done:
    free(Mq); free(C); free(G); free(v); free(w);
    return rc;
}

/* R_q, its Cholesky factor, the left-hand side's factor and the drift at the current state */
static int refresh(sd_bd *b, double dt, char *err, size_t errlen)
{
    const int nq = b->nq;
    int info = 0;
    lab(b, b->xr, b->Z, b->xl);
    if (assemble_R(b, b->xl, b->R)) { snprintf(err, errlen, "Brownian dynamics: the mobility is not positive definite (overlapping beads?)"); return 1; }
    memcpy(b->LR, b->R, sizeof(double) * (size_t)nq * nq);
    dpotrf_("L", &nq, b->LR, &nq, &info);
    if (info) { snprintf(err, errlen, "Brownian dynamics: R_q is not positive definite"); return 1; }
    for (int j = 0; j < nq; j++) for (int i = 0; i < j; i++) b->LR[i + (size_t)j * nq] = 0.0;
    if (sd_hess_compute(b->h, b->md, b->xr, 0.0)) { snprintf(err, errlen, "Brownian dynamics: the Hessian is not finite"); return 1; }
    memcpy(b->K, b->R, sizeof(double) * (size_t)nq * nq);
    for (int k = 0; k < b->nF; k++)
        for (int c = 0; c < 3; c++)
            for (int l = 0; l < b->nF; l++)
                for (int e = 0; e < 3; e++)
                    b->K[(3 * k + c) + (size_t)(3 * l + e) * nq] += b->o.theta * dt * sd_hess_get(b->h, 3 * b->F[k] + c, 3 * b->F[l] + e);
    memcpy(b->work, b->K, sizeof(double) * (size_t)nq * nq);
    dpotrf_("L", &nq, b->work, &nq, &info);
    b->k_chol = info == 0;
    if (b->k_chol) memcpy(b->K, b->work, sizeof(double) * (size_t)nq * nq);
    else {
        dgetrf_(&nq, &nq, b->K, &nq, b->ipiv, &info);
        if (info) { snprintf(err, errlen, "Brownian dynamics: R_q + theta dt H is singular (dt = %.3g)", dt); return 1; }
    }
    memset(b->Rd, 0, sizeof(double) * (size_t)nq);
    if (b->o.drift && !b->o.free_draining) {
        double *d = b->rhs; /* (scratch) */
        if (b->o.drift_hold && b->div_held) memcpy(d, b->div_held, sizeof(double) * (size_t)nq);
        else if (sd_bd_divergence_exact(b, d, err, errlen)) return 1;
        if (b->o.drift_hold && !b->div_held) {
            if (!(b->div_held = malloc(sizeof(double) * (size_t)nq))) { snprintf(err, errlen, "out of memory"); return 1; }
            memcpy(b->div_held, d, sizeof(double) * (size_t)nq);
        }
        for (int r = 0; r < nq; r++) { double s = 0; for (int a = 0; a < nq; a++) s += b->R[r + (size_t)a * nq] * d[a]; b->Rd[r] = b->o.kT * s; }
        /* the largest drift velocity |k_BT div M_q| seen at a refresh */
        double nd = 0;
        for (int a = 0; a < nq; a++) nd += b->o.kT * b->o.kT * d[a] * d[a];
        b->drift_ratio = fmax(b->drift_ratio, sqrt(nd));
    }
    {
        /* the frame block of R_q (3 x 3, symmetric positive definite) inverted */
        const int m = 3 * b->nF;
        gsl_matrix *A = gsl_matrix_alloc(3, 3), *Ai = gsl_matrix_alloc(3, 3);
        gsl_permutation *pm = gsl_permutation_alloc(3);
        int sg = 0, bad = !A || !Ai || !pm;
        for (int i = 0; i < 3 && !bad; i++) for (int j = 0; j < 3; j++) gsl_matrix_set(A, i, j, b->R[(m + i) + (size_t)(m + j) * nq]);
        if (!bad) bad = gsl_linalg_LU_decomp(A, pm, &sg) || gsl_linalg_LU_invert(A, pm, Ai);
        for (int i = 0; i < 3 && !bad; i++) for (int j = 0; j < 3; j++) b->RZZi[i + 3 * j] = gsl_matrix_get(Ai, i, j);
        gsl_matrix_free(A); gsl_matrix_free(Ai); gsl_permutation_free(pm);
        if (bad) { snprintf(err, errlen, "Brownian dynamics: the frame's block of R_q is singular"); return 1; }
    }
    memcpy(b->xref, b->xr, sizeof(double) * 3 * (size_t)b->nv);
    b->dt_k = dt;
    b->have = 1;
    b->refreshes++;
    return 0;
}

sd_status sd_bd_step(sd_bd *b, double dt, char *err, size_t errlen)
{
    const int nq = b->nq, m = 3 * b->nF, n3 = 3 * b->nv;
    sd_swimmer_get_state(b->sw, b->xr, b->Z);
    /* (the shape relative to the frame decides: the matrices do not change when the whole swimmer moves) */
    int need = !b->have || dt != b->dt_k;
    for (int k = 0; k < n3 && !need; k++) if (fabs(b->xr[k] - b->xref[k]) > b->o.refresh) need = 1;
    if (need && refresh(b, dt, err, errlen)) return SD_ERROR;
    const double E = sd_model_energy(b->md, b->xr, b->g, NULL);
    if (!isfinite(E)) { snprintf(err, errlen, "Brownian dynamics: the energy is not finite (a vertex in the attraction's wall, or a triangle degenerate)"); return SD_ERROR; }
    const double s = sqrt(2.0 * b->o.kT * dt);
    for (int a = 0; a < nq; a++) b->xi[a] = gsl_ran_gaussian_ziggurat(b->rng, 1.0);
    /* the noise L_R xi (BLAS dtrmv, in place), its frame rows the thermal force on the frame */
    int info = 0, one = 1;
    dtrmv_("L", "N", "N", &nq, b->LR, &nq, b->xi, &one);
    for (int r = 0; r < nq; r++) b->rhs[r] = (r < m ? -dt * b->g[3 * b->F[r / 3] + r % 3] : 0.0) + dt * b->Rd[r] + s * b->xi[r];
    double fZ[3];
    for (int c = 0; c < 3; c++) fZ[c] = s * b->xi[m + c];
    /* (the factor's two triangular solves, as dpotrs with one right-hand side) */
    if (b->k_chol) { dtrsv_("L", "N", "N", &nq, b->K, &nq, b->rhs, &one); dtrsv_("L", "T", "N", &nq, b->K, &nq, b->rhs, &one); }
    else dgetrs_("N", &nq, &one, b->K, &nq, b->ipiv, b->rhs, &nq, &info);
    if (info) { snprintf(err, errlen, "Brownian dynamics: the implicit solve failed"); return SD_ERROR; }
    for (int a = 0; a < m; a++) b->xr[3 * b->F[a / 3] + a % 3] += b->rhs[a];
    for (int c = 0; c < 3; c++) b->Z[c] += b->rhs[m + c];
    /* (the frame's row of the step: R_Zs dx + R_ZZ dZ = dt k_BT (R div M)_Z + f_Z; less R_ZZ^-1 f_Z,
     * the displacement that the shape's own path and the drift give) */
    for (int c = 0; c < 3; c++) b->zswim[c] += b->rhs[m + c] - (b->RZZi[c] * fZ[0] + b->RZZi[c + 3] * fZ[1] + b->RZZi[c + 6] * fZ[2]);
    for (int k = 0; k < n3; k++)
        if (!isfinite(b->xr[k])) { snprintf(err, errlen, "Brownian dynamics: non-finite state (blow-up; lower the step)"); return SD_ERROR; }
    sd_swimmer_set_state(b->sw, b->xr, b->Z);
    return SD_OK;
}

sd_status sd_bd_growth_rates(sd_bd *b, int k, double *mu, char *err, size_t errlen)
{
    const int nq = b->nq;
    sd_swimmer_get_state(b->sw, b->xr, b->Z);
    lab(b, b->xr, b->Z, b->xl);
    double *A = calloc((size_t)nq * nq, sizeof(double)), *B = malloc(sizeof(double) * (size_t)nq * nq), *w = malloc(sizeof(double) * (size_t)nq);
    int lwork = 64 * nq, info = 0, one = 1;
    sd_status rc = SD_OK;
    double *work = malloc(sizeof(double) * (size_t)lwork);
    if (!A || !B || !w || !work) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    if (assemble_R(b, b->xl, B)) { snprintf(err, errlen, "the mobility is not positive definite (overlapping beads?)"); rc = SD_ERROR; goto done; }
    if (sd_hess_compute(b->h, b->md, b->xr, 0.0)) { snprintf(err, errlen, "the Hessian is not finite"); rc = SD_ERROR; goto done; }
    for (int kk = 0; kk < b->nF; kk++)
        for (int c = 0; c < 3; c++)
            for (int l = 0; l < b->nF; l++)
                for (int e = 0; e < 3; e++)
                    A[(3 * kk + c) + (size_t)(3 * l + e) * nq] = sd_hess_get(b->h, 3 * b->F[kk] + c, 3 * b->F[l] + e);
    dsygv_(&one, "N", "L", &nq, A, &nq, B, &nq, w, work, &lwork, &info);
    if (info) { snprintf(err, errlen, "the generalised eigenproblem failed (LAPACK dsygv info %d)", info); rc = SD_ERROR; goto done; }
    for (int q = 0; q < k && q < nq; q++) mu[q] = -w[q];
done:
    free(A); free(B); free(w); free(work);
    return rc;
}
