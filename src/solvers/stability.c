/* stability: the Hessian in band storage (term by term by default, or the whole gradient differenced
 * over colour classes), banded Cholesky to place the shift, ARPACK for the extreme eigenvalues of the
 * shifted inverse. See stability.h. */
#include "stability.h"

#include <arpack/arpack.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* LAPACK (Fortran interface) */
extern void dpbtrf_(const char *uplo, const int *n, const int *kd, double *ab, const int *ldab, int *info);
extern void dgbtrf_(const int *m, const int *n, const int *kl, const int *ku, double *ab, const int *ldab, int *ipiv, int *info);
extern void dgbtrs_(const char *trans, const int *n, const int *kl, const int *ku, const int *nrhs, const double *ab,
                    const int *ldab, const int *ipiv, double *b, const int *ldb, int *info);
extern void dpbtrs_(const char *uplo, const int *n, const int *kd, const int *nrhs, const double *ab,
                    const int *ldab, double *b, const int *ldb, int *info);

struct sd_hess {
    const sd_mesh *m;
    int n;          /* 3 nv */
    int kd, ldab;   /* band half-width, leading dimension (kd + 1) */
    int *perm;      /* vertex -> position in band ordering */
    int *d2_off, *d2; /* vertices within two edges (including itself), CSR */
    int ncol, *col_off, *col; /* colour classes, CSR */
    double *ab;     /* lower band of H, column-major, ldab x n (band ordering) */
    double *fac;    /* Cholesky work copy */
    double *lu;     /* general-band LU of H (dgbtrf), (2 kd + kd + 1) x n, allocated on first use */
    int *ipiv;
    int lu_ok;      /* lu holds the factor of the current ab */
    int *held;      /* n flags: coordinates held in the last Hessian (original numbering) */
    double *xw, *gp, *gm;
    long nfev;
    int method;     /* SD_HESS_LOCAL (default) or SD_HESS_COLOURED */
    double *blk;    /* per-star bending blocks of the local method, blk_off[i] .. */
    size_t *blk_off;
    int has_fixed;  /* the last Hessian had held coordinates */
    int rigid;      /* ... and the model is a free disk, so rigid modes are still to be deflated */
};


typedef struct { int v; double x; } vx_t;
static int cmp_vx(const void *a, const void *b)
{
    const vx_t *p = a, *q = b;
    if (p->x != q->x) return p->x < q->x ? -1 : 1;
    return p->v - q->v;
}

void sd_hess_free(sd_hess *h)
{
    if (!h) return;
    free(h->perm); free(h->d2_off); free(h->d2); free(h->col_off); free(h->col);
    free(h->ab); free(h->fac); free(h->lu); free(h->ipiv); free(h->held); free(h->xw); free(h->gp); free(h->gm);
    free(h->blk); free(h->blk_off);
    free(h);
}

sd_hess *sd_hess_create(const sd_mesh *m)
{
    sd_hess *h = calloc(1, sizeof *h);
    if (!h) return NULL;
    const int nv = m->nv;
    h->m = m;
    h->n = 3 * nv;
    h->perm = malloc(sizeof(int) * (size_t)nv);
    h->d2_off = calloc((size_t)nv + 1, sizeof(int));
    int *mark = malloc(sizeof(int) * (size_t)nv);
    vx_t *ord = malloc(sizeof(vx_t) * (size_t)nv);
    if (!h->perm || !h->d2_off || !mark || !ord) goto fail;
    for (int i = 0; i < nv; i++) { ord[i].v = i; ord[i].x = m->x0[3 * i]; mark[i] = -1; }
    qsort(ord, (size_t)nv, sizeof *ord, cmp_vx);
    for (int k = 0; k < nv; k++) h->perm[ord[k].v] = k;
    /* distance-2 neighbourhoods: two passes (count, fill) */
    for (int pass = 0; pass < 2; pass++) {
        int cnt = 0;
        for (int i = 0; i < nv; i++) {
            int start = cnt;
            if (pass) h->d2[cnt] = i;
            cnt++;
            mark[i] = i + pass * nv;
            for (int s = m->vv_off[i]; s < m->vv_off[i + 1]; s++) {
                int j = m->vv[s];
                if (mark[j] != i + pass * nv) { mark[j] = i + pass * nv; if (pass) h->d2[cnt] = j; cnt++; }
                for (int t = m->vv_off[j]; t < m->vv_off[j + 1]; t++) {
                    int k = m->vv[t];
                    if (mark[k] != i + pass * nv) { mark[k] = i + pass * nv; if (pass) h->d2[cnt] = k; cnt++; }
                }
            }
            if (!pass) h->d2_off[i + 1] = cnt;
            (void)start;
        }
        if (!pass) {
            h->d2 = malloc(sizeof(int) * (size_t)cnt);
            if (!h->d2) goto fail;
            for (int i = 0; i < nv; i++) mark[i] = -1;
        }
    }
    /* band width */
    int bw = 0;
    for (int i = 0; i < nv; i++)
        for (int s = h->d2_off[i]; s < h->d2_off[i + 1]; s++) {
            int d = abs(h->perm[i] - h->perm[h->d2[s]]);
            if (d > bw) bw = d;
        }
    h->kd = 3 * bw + 2;
    h->ldab = h->kd + 1;
    /* greedy colouring: a vertex may share a colour only with vertices > 4 edges away,
     * i.e. outside the distance-2 neighbourhood of every vertex of its own distance-2 set */
    int *colour = malloc(sizeof(int) * (size_t)nv);
    int *used = calloc((size_t)nv + 1, sizeof(int));
    if (!colour || !used) { free(colour); free(used); goto fail; }
    int ncol = 0;
    for (int i = 0; i < nv; i++) colour[i] = -1;
    for (int i = 0; i < nv; i++) {
        for (int s = h->d2_off[i]; s < h->d2_off[i + 1]; s++) {
            int j = h->d2[s];
            for (int t = h->d2_off[j]; t < h->d2_off[j + 1]; t++) {
                int k = h->d2[t];
                if (colour[k] >= 0) used[colour[k]] = i + 1;
            }
        }
        int c = 0;
        while (used[c] == i + 1) c++;
        colour[i] = c;
        if (c + 1 > ncol) ncol = c + 1;
    }
    h->ncol = ncol;
    h->col_off = calloc((size_t)ncol + 1, sizeof(int));
    h->col = malloc(sizeof(int) * (size_t)nv);
    if (!h->col_off || !h->col) { free(colour); free(used); goto fail; }
    for (int i = 0; i < nv; i++) h->col_off[colour[i] + 1]++;
    for (int c = 0; c < ncol; c++) h->col_off[c + 1] += h->col_off[c];
    memset(used, 0, sizeof(int) * (size_t)ncol);
    for (int i = 0; i < nv; i++) h->col[h->col_off[colour[i]] + used[colour[i]]++] = i;
    free(colour); free(used);
    h->ab = calloc((size_t)h->ldab * (size_t)h->n, sizeof(double));
    h->fac = malloc(sizeof(double) * (size_t)h->ldab * (size_t)h->n);
    h->xw = malloc(sizeof(double) * (size_t)h->n);
    h->gp = malloc(sizeof(double) * (size_t)h->n);
    h->gm = malloc(sizeof(double) * (size_t)h->n);
    h->held = calloc((size_t)h->n, sizeof(int));
    if (!h->ab || !h->fac || !h->xw || !h->gp || !h->gm || !h->held) goto fail;
    free(mark); free(ord);
    return h;
fail:
    free(mark); free(ord);
    sd_hess_free(h);
    return NULL;
}

static inline int bidx(const sd_hess *h, int v, int c) { return 3 * h->perm[v] + c; }

/* accumulate into the lower band, (r, s) in band numbering */
static inline void band_add(sd_hess *h, int r, int s, double val)
{
    if (r < s) { int t = r; r = s; s = t; }
    h->ab[(size_t)(r - s) + (size_t)s * (size_t)h->ldab] += val;
}

sd_status sd_hess_compute(sd_hess *h, const sd_model *md, const double *x, double fd_step)
{
    return sd_hess_compute_held(h, md, x, fd_step, md->fixed);
}

/* The default step: 1e-4 l0; the coloured method differences the attraction too, and v_pot varies on the
 * scale sigma (its central second difference has relative error ~25 (step/sigma)^2; below z = -0.62 sigma
 * it is infinite), so there a sigma far below the mesh spacing needs the smaller step. */
static double default_step(const sd_hess *h, const sd_model *md, double fd_step, int coloured)
{
    double step = fd_step > 0 ? fd_step : 1e-4 * h->m->l0;
    if (coloured && fd_step <= 0 && md->w_att && md->lj_sigma > 0) step = fmin(step, 3e-3 * md->lj_sigma);
    return step;
}

/* Whole-gradient differences, many columns at a time (the colour classes). */
static int compute_coloured(sd_hess *h, const sd_model *md, const double *x, double step, const int *fixed)
{
    /* the colour classes are independent: threads take them in turn, each with its own
     * perturbed copy and gradients; the symmetrised entries of two colours can meet in one band
     * slot, so the accumulation is atomic (the sum is the same in any order up to rounding of
     * two terms, each entry receiving at most two contributions) */
    int bad = 0;
    long nfev = 0;
#pragma omp parallel reduction(+ : nfev) reduction(| : bad)
    {
        double *xw = malloc(sizeof(double) * (size_t)h->n), *gp = malloc(sizeof(double) * (size_t)h->n), *gm = malloc(sizeof(double) * (size_t)h->n);
        if (!xw || !gp || !gm) bad = 1;
        else memcpy(xw, x, sizeof(double) * (size_t)h->n);
#pragma omp for schedule(dynamic, 1)
        for (int cd = 0; cd < 3 * h->ncol; cd++) {
            const int c = cd / 3, d = cd % 3;
            if (bad) continue;
            /* (perturbing a fixed coordinate is harmless: its column is skipped below) */
            for (int s = h->col_off[c]; s < h->col_off[c + 1]; s++) xw[3 * h->col[s] + d] = x[3 * h->col[s] + d] + step;
            double Ep = sd_model_energy(md, xw, gp, NULL);
            for (int s = h->col_off[c]; s < h->col_off[c + 1]; s++) xw[3 * h->col[s] + d] = x[3 * h->col[s] + d] - step;
            double Em = sd_model_energy(md, xw, gm, NULL);
            for (int s = h->col_off[c]; s < h->col_off[c + 1]; s++) xw[3 * h->col[s] + d] = x[3 * h->col[s] + d];
            nfev += 2;
            if (!isfinite(Ep) || !isfinite(Em)) { bad = 1; continue; }
            for (int s = h->col_off[c]; s < h->col_off[c + 1]; s++) {
                int v = h->col[s];
                int col = bidx(h, v, d);
                if (fixed && fixed[3 * v + d]) continue;
                for (int t = h->d2_off[v]; t < h->d2_off[v + 1]; t++) {
                    int u = h->d2[t];
                    for (int e = 0; e < 3; e++) {
                        if (fixed && fixed[3 * u + e]) continue;
                        double val = (gp[3 * u + e] - gm[3 * u + e]) / (2.0 * step);
                        int row = bidx(h, u, e);
                        int r = row, q = col;
                        if (r < q) { int tt = r; r = q; q = tt; }
                        double add = row == col ? val : 0.5 * val;
#pragma omp atomic
                        h->ab[(size_t)(r - q) + (size_t)q * (size_t)h->ldab] += add;
                    }
                }
            }
        }
        free(xw); free(gp); free(gm);
    }
    h->nfev = nfev;
    return bad;
}

/* Term by term: springs and attraction analytic, bending star by star (each star's own gradient
 * differenced over its own 3 (deg + 1) coordinates, sd_bend_star_hessian). The stars are computed
 * in parallel into their own blocks and summed into the band in vertex order, so the result is the
 * same bit for bit on any number of threads. */
static int compute_local(sd_hess *h, const sd_model *md, const double *x, double step, const int *fixed)
{
    const sd_mesh *m = h->m;
    const int nv = m->nv;
    if (!h->blk_off) {
        h->blk_off = malloc(sizeof(size_t) * ((size_t)nv + 1));
        if (!h->blk_off) return 1;
        h->blk_off[0] = 0;
        for (int i = 0; i < nv; i++) {
            if (m->vv_off[i + 1] - m->vv_off[i] + 1 > SD_STAR_MAX) { free(h->blk_off); h->blk_off = NULL; return 1; }
            size_t nl = 3 * (size_t)(m->vv_off[i + 1] - m->vv_off[i] + 1);
            h->blk_off[i + 1] = h->blk_off[i] + (m->boundary[i] ? 0 : nl * nl);
        }
        h->blk = malloc(sizeof(double) * (h->blk_off[nv] ? h->blk_off[nv] : 1));
        if (!h->blk) { free(h->blk_off); h->blk_off = NULL; return 1; }
    }
    int bad = 0;
    long nstar = 0;
#pragma omp parallel reduction(| : bad) reduction(+ : nstar)
    {
        double *xw = malloc(sizeof(double) * (size_t)h->n), *g = calloc((size_t)h->n, sizeof(double));
        if (!xw || !g) bad = 1;
        else memcpy(xw, x, sizeof(double) * (size_t)h->n);
#pragma omp for schedule(dynamic, 16)
        for (int i = 0; i < nv; i++) {
            if (bad || m->boundary[i]) continue;
            if (sd_bend_star_hessian(md, xw, i, step, g, h->blk + h->blk_off[i])) bad = 1;
            nstar += 6 * (m->vv_off[i + 1] - m->vv_off[i] + 1);
        }
        free(xw); free(g);
    }
    /* in full-gradient equivalents: one star gradient is 1/(interior vertices) of a bending gradient */
    long interior = 0;
    for (int i = 0; i < nv; i++) interior += !m->boundary[i];
    h->nfev = interior ? (nstar + interior - 1) / interior : 0;
    if (bad) return 1;
    /* bending: each star's block, symmetrised, into the lower band */
    for (int i = 0; i < nv; i++) {
        if (m->boundary[i]) continue;
        int vid[SD_STAR_MAX];
        const int ns = sd_star_vertices(m, i, vid, SD_STAR_MAX), nl = 3 * ns;
        const double *B = h->blk + h->blk_off[i];
        for (int q = 0; q < nl; q++) {
            int vq = vid[q / 3], dq = q % 3;
            if (fixed && fixed[3 * vq + dq]) continue;
            int s = bidx(h, vq, dq);
            for (int p = 0; p < nl; p++) {
                int vp = vid[p / 3], dp = p % 3;
                if (fixed && fixed[3 * vp + dp]) continue;
                int r = bidx(h, vp, dp);
                if (r == s) band_add(h, r, s, B[(size_t)q * nl + p]);
                else if (r > s) band_add(h, r, s, 0.5 * (B[(size_t)q * nl + p] + B[(size_t)p * nl + q]));
            }
        }
    }
    /* springs */
    if (md->active[SD_TERM_STRETCH])
        for (int e = 0; e < m->ne; e++) {
            int va = m->edge[2 * e], vb = m->edge[2 * e + 1];
            double K[9];
            sd_stretch_edge_hessian(md, x, e, K);
            if (!(isfinite(K[0]) && isfinite(K[4]) && isfinite(K[8]))) return 1;
            for (int p = 0; p < 3; p++)
                for (int q = 0; q < 3; q++) {
                    const int pa = fixed && fixed[3 * va + p], pb = fixed && fixed[3 * vb + p];
                    const int qa = fixed && fixed[3 * va + q], qb = fixed && fixed[3 * vb + q];
                    int ra = bidx(h, va, p), rb = bidx(h, vb, p), sa = bidx(h, va, q), sb = bidx(h, vb, q);
                    if (!pa && !qa && ra >= sa) band_add(h, ra, sa, K[3 * p + q]);
                    if (!pb && !qb && rb >= sb) band_add(h, rb, sb, K[3 * p + q]);
                    if (!pb && !qa) band_add(h, rb, sa, -K[3 * p + q]); /* (b,a) block; (a,b) is its transpose */
                }
        }
    /* attraction */
    if (md->active[SD_TERM_ATTRACT])
        for (int i = 0; i < nv; i++) {
            double hz = sd_attract_hessian_zz(md, x, i);
            if (!isfinite(hz)) return 1;
            if (hz != 0.0 && !(fixed && fixed[3 * i + 2])) band_add(h, bidx(h, i, 2), bidx(h, i, 2), hz);
        }
    return 0;
}

void sd_hess_set_method(sd_hess *h, sd_hess_method method) { h->method = method; }

sd_status sd_hess_compute_held(sd_hess *h, const sd_model *md, const double *x, double fd_step, const int *fixed)
{
    const sd_mesh *m = h->m;
    const int coloured = h->method == SD_HESS_COLOURED;
    const double step = default_step(h, md, fd_step, coloured);
    memset(h->ab, 0, sizeof(double) * (size_t)h->ldab * (size_t)h->n);
    h->lu_ok = 0;
    h->nfev = 0;
    int bad = coloured ? compute_coloured(h, md, x, step, fixed) : compute_local(h, md, x, step, fixed);
    if (bad) return SD_ERROR;
    /* Coordinates held by the frame are not degrees of freedom: their rows and columns stay zero
     * and a diagonal far above the spectrum keeps them out of the lowest eigenvalues. */
    h->has_fixed = fixed != NULL;
    for (int k = 0; k < h->n; k++) h->held[k] = fixed ? fixed[k] != 0 : 0;
    h->rigid = md->fixed == NULL; /* a free disk keeps its rigid modes whatever is held here */
    if (fixed) {
        double dmax = 0;
        for (int j = 0; j < h->n; j++) dmax = fmax(dmax, fabs(h->ab[(size_t)j * (size_t)h->ldab]));
        for (int v = 0; v < m->nv; v++)
            for (int d = 0; d < 3; d++)
                if (fixed[3 * v + d]) h->ab[(size_t)bidx(h, v, d) * (size_t)h->ldab] = 10.0 * dmax + 1.0;
    }
    return SD_OK;
}

double sd_hess_get(const sd_hess *h, int i, int j)
{
    int r = bidx(h, i / 3, i % 3), s = bidx(h, j / 3, j % 3);
    if (r < s) { int t = r; r = s; s = t; }
    if (r - s > h->kd) return 0.0;
    return h->ab[(size_t)(r - s) + (size_t)s * (size_t)h->ldab];
}

int sd_hess_bandwidth(const sd_hess *h) { return h->kd; }

double sd_hess_gershgorin(const sd_hess *h)
{
    double *rs = calloc((size_t)h->n, sizeof(double)), mx = 0;
    if (!rs) return NAN;
    for (int s = 0; s < h->n; s++)
        for (int d = 0; d <= h->kd && s + d < h->n; d++) {
            const double a = fabs(h->ab[(size_t)d + (size_t)s * (size_t)h->ldab]);
            rs[s + d] += a;
            if (d) rs[s] += a;
        }
    /* (a held coordinate's row holds only its diagonal, set far above the spectrum: left out) */
    for (int v = 0; v < h->m->nv; v++)
        for (int c = 0; c < 3; c++)
            if (!h->held[3 * v + c]) mx = fmax(mx, rs[bidx(h, v, c)]);
    free(rs);
    return mx;
}
int sd_hess_colours(const sd_hess *h) { return h->ncol; }
long sd_hess_nfev(const sd_hess *h) { return h->nfev; }

/* Cholesky of H - sigma I into h->fac; returns LAPACK info (0 = positive definite). */
static int shifted_cholesky(sd_hess *h, double sigma)
{
    memcpy(h->fac, h->ab, sizeof(double) * (size_t)h->ldab * (size_t)h->n);
    for (int j = 0; j < h->n; j++) h->fac[(size_t)j * (size_t)h->ldab] -= sigma;
    int info;
    dpbtrf_("L", &h->n, &h->kd, h->fac, &h->ldab, &info);
    return info;
}

/* Orthonormal basis of rigid motions of positions x (band numbering), 6 columns of length n. */
static void rigid_basis(const sd_hess *h, const double *x, double *Q)
{
    const int nv = h->m->nv, n = h->n;
    double cen[3] = {0, 0, 0};
    for (int i = 0; i < nv; i++) for (int c = 0; c < 3; c++) cen[c] += x[3 * i + c] / nv;
    memset(Q, 0, sizeof(double) * 6 * (size_t)n);
    for (int i = 0; i < nv; i++) {
        double r[3] = {x[3 * i] - cen[0], x[3 * i + 1] - cen[1], x[3 * i + 2] - cen[2]};
        for (int c = 0; c < 3; c++) Q[(size_t)c * n + bidx(h, i, c)] = 1.0;
        /* rotation about axis a: omega_a x r */
        for (int a = 0; a < 3; a++) {
            double w[3] = {0, 0, 0}, v[3];
            w[a] = 1.0;
            v[0] = w[1] * r[2] - w[2] * r[1];
            v[1] = w[2] * r[0] - w[0] * r[2];
            v[2] = w[0] * r[1] - w[1] * r[0];
            for (int c = 0; c < 3; c++) Q[(size_t)(3 + a) * n + bidx(h, i, c)] = v[c];
        }
    }
    /* modified Gram-Schmidt, twice for safety */
    for (int rep = 0; rep < 2; rep++)
        for (int k = 0; k < 6; k++) {
            double *q = Q + (size_t)k * n;
            for (int l = 0; l < k; l++) {
                const double *p = Q + (size_t)l * n;
                double d = 0;
                for (int i = 0; i < n; i++) d += p[i] * q[i];
                for (int i = 0; i < n; i++) q[i] -= d * p[i];
            }
            double nn = 0;
            for (int i = 0; i < n; i++) nn += q[i] * q[i];
            nn = sqrt(nn);
            for (int i = 0; i < n; i++) q[i] = nn > 0 ? q[i] / nn : 0.0;
        }
}

static void project(const double *Q, int n, double *v)
{
    for (int q = 0; q < 6; q++) {
        const double *p = Q + (size_t)q * n;
        double d = 0;
        for (int i = 0; i < n; i++) d += p[i] * v[i];
        for (int i = 0; i < n; i++) v[i] -= d * p[i];
    }
}

/* The largest eigenvalues of (H - sigma I)^-1 (factor in h->fac), restricted to the complement of
 * the columns of Q when Q is not NULL (rigid modes deflated): nev >= 2 of them are iterated for,
 * the nout largest returned in mu (descending), with their eigenvectors (band numbering, n each)
 * in vec when vec is not NULL. Returns 0, or non-zero. */
static int arpack_top_from(sd_hess *h, const double *Q, int nev, int nout, double *mu, double *vec, const double *start, int extra, char *err,
                           size_t errlen);
static int arpack_top(sd_hess *h, const double *Q, int nev, int nout, double *mu, double *vec, char *err, size_t errlen)
{
    return arpack_top_from(h, Q, nev, nout, mu, vec, NULL, 28, err, errlen);
}

/* arpack_top from the start vector start (band numbering, n; NULL: the deterministic one) with a
 * Lanczos basis of 2 nev + extra vectors */
static int arpack_top_from(sd_hess *h, const double *Q, int nev, int nout, double *mu, double *vec, const double *start, int extra, char *err,
                           size_t errlen)
{
    const int n = h->n;
    /* Near-degenerate clusters (the six rigid modes of a state that is an equilibrium only to
     * the minimiser's tolerance) make a strict tolerance expensive; eigenvalue errors go as the
     * square of the residual, so 1e-9 gives lambda to far better than the sweep needs. */
    const double tol = 1e-9;
    if (n < 4) { snprintf(err, errlen, "problem too small for ARPACK"); return 1; }
    if (nev < 2) nev = 2;
    if (nev > n - 2) nev = n - 2;
    if (nout > nev) nout = nev;
    int ncv = 2 * nev + extra < n ? 2 * nev + extra : n;
    int lworkl = ncv * (ncv + 8), iparam[11] = {0}, ipntr[11] = {0}, info = 1, ido = 0;
    double *resid = malloc(sizeof(double) * (size_t)n), *V = malloc(sizeof(double) * (size_t)n * (size_t)ncv);
    double *workd = malloc(sizeof(double) * 3 * (size_t)n), *workl = malloc(sizeof(double) * (size_t)lworkl);
    double *d = malloc(sizeof(double) * (size_t)nev), *Z = malloc(sizeof(double) * (size_t)n * (size_t)nev);
    /* zeroed: dseupd_c reads every entry (to Fortran logicals) even with howmny = "A" (valgrind) */
    int *sel = calloc((size_t)ncv, sizeof(int)), rc = 0;
    if (!resid || !V || !workd || !workl || !d || !Z || !sel) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    /* a deterministic start vector, so results do not depend on ARPACK's internal RNG state */
    for (int i = 0; i < n; i++) resid[i] = 1.0 + 0.5 * sin(1.7 * i + 0.3);
    if (start) {
        /* the given start with a tenth of the deterministic one: no symmetry of the start (an
         * axisymmetric mode's) keeps the Lanczos basis from another symmetry's lower mode */
        double s2 = 0, r2 = 0;
        for (int i = 0; i < n; i++) { s2 += start[i] * start[i]; r2 += resid[i] * resid[i]; }
        if (s2 > 0 && isfinite(s2))
            for (int i = 0; i < n; i++) resid[i] = start[i] / sqrt(s2) + 0.1 * resid[i] / sqrt(r2);
    }
    if (Q) project(Q, n, resid);
    iparam[0] = 1; iparam[2] = 5000; iparam[6] = 1;
    for (;;) {
        dsaupd_c(&ido, "I", n, "LA", nev, tol, resid, ncv, V, n, iparam, ipntr, workd, workl, lworkl, &info);
        if (ido != 1 && ido != -1) break;
        double *in = workd + ipntr[0] - 1, *out = workd + ipntr[1] - 1;
        memcpy(out, in, sizeof(double) * (size_t)n);
        if (Q) project(Q, n, out);
        int one = 1, inf2;
        dpbtrs_("L", &n, &h->kd, &one, h->fac, &h->ldab, out, &n, &inf2);
        if (Q) project(Q, n, out);
    }
    /* info 1: iteration limit, or (as seen with the deflated operator) an invariant subspace
     * exhausted; the Ritz values counted converged in iparam[4] are still valid */
    if (info != 0 && !(info == 1 && iparam[4] >= 1)) {
        snprintf(err, errlen, "ARPACK dsaupd failed (info %d, %d iterations, %d converged%s)", info, iparam[2], iparam[4],
                 Q ? ", rigid modes deflated" : "");
        rc = 1;
        goto done;
    }
    dseupd_c(vec != NULL, "A", sel, d, Z, n, 0.0, "I", n, "LA", nev, tol, resid, ncv, V, n, iparam, ipntr, workd, workl, lworkl, &info);
    if (info != 0 || iparam[4] < nout) { snprintf(err, errlen, "ARPACK dseupd failed (info %d, %d converged)", info, iparam[4]); rc = 1; goto done; }
    /* dseupd returns the Ritz values ascending: take them from the top */
    int nconv = iparam[4] < nev ? iparam[4] : nev;
    for (int k = 0; k < nout; k++) {
        int src = nconv - 1 - k;
        mu[k] = d[src];
        if (vec) memcpy(vec + (size_t)k * n, Z + (size_t)src * n, sizeof(double) * (size_t)n);
    }
done:
    free(resid); free(V); free(workd); free(workl); free(d); free(Z); free(sel);
    return rc;
}

/* A shift sigma strictly below the spectrum (Cholesky of H - sigma I succeeds; the factor is left
 * in h->fac), placed close below the lowest eigenvalue so that Lanczos separates it well. */
static int place_shift(sd_hess *h, double *sigma_out, char *err, size_t errlen)
{
    const int n = h->n;
    /* scale of the spectrum from the diagonal */
    double dmax = 0;
    for (int j = 0; j < n; j++) dmax = fmax(dmax, fabs(h->ab[(size_t)j * (size_t)h->ldab]));
    if (!(dmax > 0) || !isfinite(dmax)) { snprintf(err, errlen, "Hessian is zero or not finite"); return 1; }
    /* sigma strictly below the spectrum: Cholesky of H - sigma I must succeed */
    double sigma = -1e-6 * dmax;
    int tries = 0;
    while (shifted_cholesky(h, sigma) != 0) {
        sigma *= 4.0;
        if (++tries > 40) { snprintf(err, errlen, "no shift makes H - sigma I positive definite"); return 1; }
    }
    /* the lowest eigenvalue lies in (sigma, sigma/4]: narrow the gap (in log scale) so that
     * Lanczos separates it well from the rest of the spectrum */
    if (tries > 0) {
        double hi = sigma / 4.0;
        for (int k = 0; k < 3; k++) {
            double mid = -sqrt(sigma * hi);
            if (shifted_cholesky(h, mid) == 0) sigma = mid; else hi = mid;
        }
        shifted_cholesky(h, sigma);
    }
    *sigma_out = sigma;
    return 0;
}

sd_status sd_hess_lowest(sd_hess *h, const double *x, double *lambda_min, double *lambda_nonrigid, char *err, size_t errlen)
{
    const int n = h->n;
    double sigma;
    if (place_shift(h, &sigma, err, errlen)) return SD_ERROR;
    double mu, *Q = NULL;
    sd_status rc = SD_OK;
    if (h->has_fixed && !h->rigid && lambda_nonrigid) {
        /* a clamped disk has no rigid modes: both numbers are the lowest eigenvalue */
        double l;
#pragma omp critical(sd_arpack)
        rc = arpack_top(h, NULL, 2, 1, &mu, NULL, err, errlen) ? SD_ERROR : SD_OK;
        if (rc) return rc;
        l = sigma + 1.0 / mu;
        if (lambda_min) *lambda_min = l;
        *lambda_nonrigid = l;
        return SD_OK;
    }
    if (lambda_nonrigid) {
        Q = malloc(sizeof(double) * 6 * (size_t)n);
        if (!Q) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
        rigid_basis(h, x, Q);
    }
    /* ARPACK keeps its state in Fortran SAVE variables: it is not re-entrant, so threads
     * (the two sweep directions) take turns here */
#pragma omp critical(sd_arpack)
    {
        if (lambda_min) {
            rc = arpack_top(h, NULL, 2, 1, &mu, NULL, err, errlen) ? SD_ERROR : SD_OK;
            if (!rc) *lambda_min = sigma + 1.0 / mu;
        }
        if (!rc && lambda_nonrigid) {
            rc = arpack_top(h, Q, 2, 1, &mu, NULL, err, errlen) ? SD_ERROR : SD_OK;
            if (!rc) *lambda_nonrigid = sigma + 1.0 / mu;
        }
    }
    free(Q);
    return rc;
}

sd_status sd_hess_lowest_modes(sd_hess *h, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen)
{
    return sd_hess_lowest_modes_from(h, x, nev, lambda, vec, NULL, err, errlen);
}

sd_status sd_hess_lowest_modes_from(sd_hess *h, const double *x, int nev, double *lambda, double *vec, const double *start, char *err, size_t errlen)
{
    const int n = h->n;
    double sigma, *mu = malloc(sizeof(double) * (size_t)nev), *Z = vec ? malloc(sizeof(double) * (size_t)n * (size_t)nev) : NULL;
    double *Q = h->rigid ? malloc(sizeof(double) * 6 * (size_t)n) : NULL;
    sd_status rc = SD_OK;
    if (!mu || (vec && !Z) || (h->rigid && !Q)) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    if (place_shift(h, &sigma, err, errlen)) { rc = SD_ERROR; goto done; }
    if (Q) rigid_basis(h, x, Q);
    double *sb = start ? malloc(sizeof(double) * (size_t)n) : NULL;
    if (start && !sb) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    if (sb) {
        /* the start in band numbering (held coordinates 0) */
        for (int v = 0; v < h->m->nv; v++)
            for (int c = 0; c < 3; c++) sb[bidx(h, v, c)] = h->held[3 * v + c] ? 0.0 : start[3 * v + c];
    }
#pragma omp critical(sd_arpack)
    rc = arpack_top_from(h, Q, nev + 1 > 2 ? nev + 1 : 2, nev, mu, Z, sb, sb ? 8 : 28, err, errlen) ? SD_ERROR : SD_OK;
    free(sb);
    if (rc) goto done;
    for (int k = 0; k < nev; k++) {
        lambda[k] = sigma + 1.0 / mu[k];
        if (!vec) continue;
        /* back to the original numbering, held coordinates exactly zero */
        for (int v = 0; v < h->m->nv; v++)
            for (int c = 0; c < 3; c++) {
                int i = 3 * v + c;
                vec[(size_t)k * n + i] = h->held[i] ? 0.0 : Z[(size_t)k * n + bidx(h, v, c)];
            }
    }
done:
    free(mu); free(Z); free(Q);
    return rc;
}

sd_status sd_hess_factor(sd_hess *h, char *err, size_t errlen)
{
    const int n = h->n, kd = h->kd, ldlu = 3 * kd + 1;
    if (!h->lu) {
        h->lu = malloc(sizeof(double) * (size_t)ldlu * (size_t)n);
        h->ipiv = malloc(sizeof(int) * (size_t)n);
        if (!h->lu || !h->ipiv) { free(h->lu); free(h->ipiv); h->lu = NULL; h->ipiv = NULL; snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    }
    /* general band storage: A(i, j) at row kl + ku + i - j of column j (kl = ku = kd), the top kd
     * rows left for the fill-in of partial pivoting */
    memset(h->lu, 0, sizeof(double) * (size_t)ldlu * (size_t)n);
    for (int j = 0; j < n; j++)
        for (int r = j; r <= j + kd && r < n; r++) {
            double a = h->ab[(size_t)(r - j) + (size_t)j * (size_t)h->ldab];
            h->lu[(size_t)(2 * kd + r - j) + (size_t)j * ldlu] = a;   /* A(r, j) */
            h->lu[(size_t)(2 * kd + j - r) + (size_t)r * ldlu] = a;   /* A(j, r) */
        }
    int info;
    dgbtrf_(&n, &n, &kd, &kd, h->lu, &ldlu, h->ipiv, &info);
    if (info != 0) { snprintf(err, errlen, "the Hessian is singular (banded LU, LAPACK info %d)", info); return SD_ERROR; }
    h->lu_ok = 1;
    return SD_OK;
}

sd_status sd_hess_logdet(sd_hess *h, double *logabs, int *sign, char *err, size_t errlen)
{
    const int n = h->n, kd = h->kd, ldlu = 3 * kd + 1;
    if (!h->lu_ok && sd_hess_factor(h, err, errlen)) return SD_ERROR;
    double s = 0;
    int sg = 1;
    for (int j = 0; j < n; j++) {
        const double u = h->lu[(size_t)(2 * kd) + (size_t)j * ldlu];
        if (u < 0) sg = -sg;
        if (h->ipiv[j] != j + 1) sg = -sg;
        s += log(fabs(u));
    }
    /* a held coordinate's row and column hold only its diagonal: det H = det H_free * prod d_held */
    for (int v = 0; v < h->m->nv; v++)
        for (int c = 0; c < 3; c++)
            if (h->held[3 * v + c]) s -= log(h->ab[(size_t)bidx(h, v, c) * (size_t)h->ldab]);
    *logabs = s;
    *sign = sg;
    return SD_OK;
}

sd_status sd_hess_solve(sd_hess *h, double *b, char *err, size_t errlen)
{
    const int n = h->n, kd = h->kd, ldlu = 3 * kd + 1, one = 1;
    if (!h->lu_ok && sd_hess_factor(h, err, errlen)) return SD_ERROR;
    double *w = h->xw;
    for (int v = 0; v < h->m->nv; v++)
        for (int c = 0; c < 3; c++) w[bidx(h, v, c)] = h->held[3 * v + c] ? 0.0 : b[3 * v + c];
    int info;
    dgbtrs_("N", &n, &kd, &kd, &one, h->lu, &ldlu, h->ipiv, w, &n, &info);
    for (int v = 0; v < h->m->nv; v++)
        for (int c = 0; c < 3; c++) b[3 * v + c] = h->held[3 * v + c] ? 0.0 : w[bidx(h, v, c)];
    for (int k = 0; k < n; k++)
        if (!isfinite(b[k])) { snprintf(err, errlen, "the Hessian solve gave a non-finite result"); return SD_ERROR; }
    return SD_OK;
}

void sd_hess_apply(const sd_hess *h, const double *x, double *y)
{
    const int n = h->n;
    double *xb = malloc(sizeof(double) * (size_t)n), *yb = calloc((size_t)n, sizeof(double));
    if (!xb || !yb) { free(xb); free(yb); for (int k = 0; k < n; k++) y[k] = NAN; return; }
    for (int v = 0; v < h->m->nv; v++) for (int c = 0; c < 3; c++) xb[bidx(h, v, c)] = h->held[3 * v + c] ? 0.0 : x[3 * v + c];
    for (int j = 0; j < n; j++)
        for (int r = j; r <= j + h->kd && r < n; r++) {
            double a = h->ab[(size_t)(r - j) + (size_t)j * (size_t)h->ldab];
            yb[r] += a * xb[j];
            if (r != j) yb[j] += a * xb[r];
        }
    for (int v = 0; v < h->m->nv; v++) for (int c = 0; c < 3; c++) y[3 * v + c] = h->held[3 * v + c] ? 0.0 : yb[bidx(h, v, c)];
    free(xb); free(yb);
}
