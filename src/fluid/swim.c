/* swim: the framed disk as a force-free bead swimmer; Euler and RKF45 (GSL odeiv2) relaxation, the BDF
 * snap and the BDF-driven cycle. */
#include "swim.h"

#include "branch.h"
#include "progress.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void openblas_set_num_threads(int); /* (we link -lopenblas) */
extern int openblas_get_num_threads(void);
extern void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double *alpha, const double *a,
                   const int *lda, const double *b, const int *ldb, const double *beta, double *c, const int *ldc);
extern void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda, double *b,
                    const int *ldb, int *info);

struct sd_swimmer {
    sd_model *md;       /* not owned, but mutable (alpha) */
    sd_stokes st;
    sd_stokes_ws *ws;
    int nv, nB, nF;
    int *B, *F;         /* frame bead indices, free bead indices */
    double *xr;         /* 3 nv co-moving positions (frame beads at x0) */
    double Z[3];        /* frame displacement */
    double *L;          /* Cholesky factor of M_BB, 3nB x 3nB */
    double *G;          /* M_BB^-1 1, 3nB x 3 (column-major: 3 columns) */
    double Sinv[9];
    double *g, *fa, *xl, *v, *w; /* work */
    double *map_M, *map_K, *map_MFB, *map_AU; /* sd_swimmer_mobility_map's work, allocated at its first call */
    long products;
    double bdf_hold;    /* the BDF step grows only by at least this factor (sd_swimmer_set_bdf_hold) */
    int rt_warm;        /* shape steps by sd_stokes_rigid_translation_warm (sd_swimmer_set_rigid_warm) */
    sd_progress *pr;    /* not owned: where long snaps say how far they are (NULL: silent) */
};

void sd_swimmer_set_progress(sd_swimmer *sw, sd_progress *pr) { sw->pr = pr; }
void sd_swimmer_set_bdf_hold(sd_swimmer *sw, double hold) { sw->bdf_hold = hold; }
void sd_swimmer_set_rigid_warm(sd_swimmer *sw, int warm) { sw->rt_warm = warm; }

sd_model *sd_swimmer_model(sd_swimmer *sw) { return sw->md; }

void sd_swimmer_free(sd_swimmer *sw)
{
    if (!sw) return;
    sd_stokes_ws_free(sw->ws);
    free(sw->B); free(sw->F); free(sw->xr); free(sw->L); free(sw->G);
    free(sw->g); free(sw->fa); free(sw->xl); free(sw->v); free(sw->w);
    free(sw->map_M); free(sw->map_K); free(sw->map_MFB); free(sw->map_AU);
    free(sw);
}


sd_swimmer *sd_swimmer_create(const sd_model *md, const sd_stokes *st, char *err, size_t errlen)
{
    const sd_mesh *m = md->mesh;
    if (!md->fixed) { snprintf(err, errlen, "the swimming disk needs a frame (frame.enabled = true)"); return NULL; }
    sd_swimmer *sw = calloc(1, sizeof *sw);
    if (!sw) { snprintf(err, errlen, "out of memory"); return NULL; }
    sw->md = (sd_model *)md;
    sw->st = *st;
    sw->bdf_hold = 1.0;
    sw->nv = m->nv;
    const int n3 = 3 * m->nv;
    sw->B = malloc(sizeof(int) * m->nv);
    sw->F = malloc(sizeof(int) * m->nv);
    sw->xr = malloc(sizeof(double) * n3);
    sw->g = malloc(sizeof(double) * n3); sw->fa = malloc(sizeof(double) * n3);
    sw->xl = malloc(sizeof(double) * n3); sw->v = malloc(sizeof(double) * n3); sw->w = malloc(sizeof(double) * n3);
    sw->ws = sd_stokes_ws_create(m->nv, st->nthreads);
    if (!sw->B || !sw->F || !sw->xr || !sw->g || !sw->fa || !sw->xl || !sw->v || !sw->w || !sw->ws) goto oom;
    for (int i = 0; i < m->nv; i++) {
        if (md->fixed[3 * i]) sw->B[sw->nB++] = i; else sw->F[sw->nF++] = i;
    }
    memcpy(sw->xr, m->x0, sizeof(double) * n3);
    double dmin = sd_stokes_min_distance(m->nv, m->x0);
    if (dmin < 2.0 * st->a && st->kind == SD_MOB_PAPER) {
        snprintf(err, errlen, "beads overlap (closest pair %.4g apart, 2a = %.4g): the printed Rotne-Prager tensor is not positive "
                 "definite there; use stokes.mobility = \"rpy\" or a smaller stokes.a_over_l0", dmin, 2.0 * st->a);
        sd_swimmer_free(sw);
        return NULL;
    }
    /* M_BB and its Cholesky factor; G = M_BB^-1 1; S = 1^T G */
    const int nb3 = 3 * sw->nB;
    sw->L = malloc(sizeof(double) * (size_t)nb3 * nb3);
    sw->G = calloc((size_t)nb3 * 3, sizeof(double));
    double *xb = malloc(sizeof(double) * nb3);
    if (!sw->L || !sw->G || !xb) { free(xb); goto oom; }
    for (int k = 0; k < sw->nB; k++) memcpy(xb + 3 * k, m->x0 + 3 * sw->B[k], 3 * sizeof(double));
    sd_stokes_matrix(st, sw->nB, xb, sw->L); /* symmetric: row-major = column-major */
    free(xb);
    int info;
    dpotrf_("L", &nb3, sw->L, &nb3, &info);
    if (info != 0) { snprintf(err, errlen, "the frame beads' mobility matrix is not positive definite (LAPACK info %d)", info); sd_swimmer_free(sw); return NULL; }
    for (int k = 0; k < sw->nB; k++) for (int c = 0; c < 3; c++) sw->G[(size_t)c * nb3 + 3 * k + c] = 1.0;
    int three = 3;
    dpotrs_("L", &nb3, &three, sw->L, &nb3, sw->G, &nb3, &info);
    double S[9] = {0};
    for (int c = 0; c < 3; c++)
        for (int d = 0; d < 3; d++)
            for (int k = 0; k < sw->nB; k++) S[3 * d + c] += sw->G[(size_t)c * nb3 + 3 * k + d];
    sd_inv3(S, sw->Sinv);
    return sw;
oom:
    snprintf(err, errlen, "out of memory");
    sd_swimmer_free(sw);
    return NULL;
}

void sd_swimmer_positions(const sd_swimmer *sw, double *x)
{
    for (int i = 0; i < sw->nv; i++) for (int c = 0; c < 3; c++) x[3 * i + c] = sw->xr[3 * i + c] + sw->Z[c];
}

void sd_swimmer_com(const sd_swimmer *sw, double *com)
{
    com[0] = com[1] = com[2] = 0;
    for (int i = 0; i < sw->nv; i++) for (int c = 0; c < 3; c++) com[c] += sw->xr[3 * i + c];
    for (int c = 0; c < 3; c++) com[c] = com[c] / sw->nv + sw->Z[c];
}

double sd_swimmer_height(const sd_swimmer *sw) { return sd_shape_height(sw->md->mesh, sw->xr); }

void sd_swimmer_translate(sd_swimmer *sw, const double *d) { for (int c = 0; c < 3; c++) sw->Z[c] += d[c]; }

void sd_swimmer_get_state(const sd_swimmer *sw, double *xr, double *Z)
{
    memcpy(xr, sw->xr, sizeof(double) * 3 * (size_t)sw->nv);
    memcpy(Z, sw->Z, sizeof sw->Z);
}

void sd_swimmer_set_state(sd_swimmer *sw, const double *xr, const double *Z)
{
    memcpy(sw->xr, xr, sizeof(double) * 3 * (size_t)sw->nv);
    memcpy(sw->Z, Z, sizeof sw->Z);
}

sd_status sd_swimmer_velocity(sd_swimmer *sw, double *vrel, double *U, double *f_all, double *cons_err)
{
    const int nv = sw->nv, nb3 = 3 * sw->nB;
    double E = sd_model_energy(sw->md, sw->xr, sw->g, NULL);
    if (!isfinite(E)) return SD_ERROR;
    double *fa = f_all ? f_all : sw->fa;
    memset(fa, 0, sizeof(double) * 3 * nv);
    double FZ[3] = {0, 0, 0};
    for (int k = 0; k < sw->nF; k++)
        for (int c = 0; c < 3; c++) {
            fa[3 * sw->F[k] + c] = -sw->g[3 * sw->F[k] + c];
            FZ[c] += sw->g[3 * sw->F[k] + c]; /* the frame feels minus the total force on the free beads */
        }
    sd_swimmer_positions(sw, sw->xl);
    /* w = M_BF f_F */
    sd_stokes_apply_rows(&sw->st, sw->ws, nv, sw->xl, fa, sw->nB, sw->B, sw->w);
    sw->products++;
    double Gw[3] = {0, 0, 0};
    for (int c = 0; c < 3; c++) for (int r = 0; r < nb3; r++) Gw[c] += sw->G[(size_t)c * nb3 + r] * sw->w[r];
    double rhs[3] = {FZ[0] + Gw[0], FZ[1] + Gw[1], FZ[2] + Gw[2]};
    for (int c = 0; c < 3; c++) U[c] = sw->Sinv[3 * c] * rhs[0] + sw->Sinv[3 * c + 1] * rhs[1] + sw->Sinv[3 * c + 2] * rhs[2];
    /* lambda = G U - M_BB^-1 w */
    int one = 1, info;
    dpotrs_("L", &nb3, &one, sw->L, &nb3, sw->w, &nb3, &info);
    for (int k = 0; k < sw->nB; k++)
        for (int c = 0; c < 3; c++) {
            double lam = -sw->w[3 * k + c];
            for (int d = 0; d < 3; d++) lam += sw->G[(size_t)d * nb3 + 3 * k + c] * U[d];
            fa[3 * sw->B[k] + c] = lam;
        }
    if (sd_stokes_apply(&sw->st, sw->ws, nv, sw->xl, fa, sw->v)) return SD_ERROR; /* (the energy is finite: beads overlap) */
    sw->products++;
    double ce = 0;
    for (int k = 0; k < sw->nB; k++)
        for (int c = 0; c < 3; c++) ce = fmax(ce, fabs(sw->v[3 * sw->B[k] + c] - U[c]));
    if (cons_err) *cons_err = ce;
    memset(vrel, 0, sizeof(double) * 3 * nv);
    for (int k = 0; k < sw->nF; k++)
        for (int c = 0; c < 3; c++) vrel[3 * sw->F[k] + c] = sw->v[3 * sw->F[k] + c] - U[c];
    return SD_OK;
}

static double force_sum(const sd_swimmer *sw)
{
    double s = 0;
    for (int k = 0; k < sw->nF; k++) {
        const double *g = sw->g + 3 * sw->F[k];
        s += sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    }
    return s;
}

double *sd_swimmer_shape(sd_swimmer *sw) { return sw->xr; }

sd_status sd_swimmer_shape_step(sd_swimmer *sw, const double *xr_new, int nsub, char *err, size_t errlen)
{
    const int nv = sw->nv, N = 3 * nv;
    if (nsub < 1) nsub = 1;
    double *x0 = malloc(sizeof(double) * N), *xm = malloc(sizeof(double) * N), *dx = malloc(sizeof(double) * N);
    sd_status rc = SD_OK;
    if (!x0 || !xm || !dx) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; }
    if (!rc) memcpy(x0, sw->xr, sizeof(double) * N);
    for (int q = 0; q < nsub && !rc; q++) {
        /* midpoint rule on each of nsub equal pieces of the straight path */
        const double sm = (q + 0.5) / nsub;
        for (int k = 0; k < N; k++) {
            xm[k] = x0[k] + sm * (xr_new[k] - x0[k]) + sw->Z[k % 3];
            dx[k] = (xr_new[k] - x0[k]) / nsub;
        }
        double dZ[3];
        rc = (sw->rt_warm ? sd_stokes_rigid_translation_warm : sd_stokes_rigid_translation)(&sw->st, nv, xm, dx, dZ, err, errlen) ? SD_ERROR : SD_OK;
        for (int c = 0; !rc && c < 3; c++) sw->Z[c] += dZ[c];
    }
    if (!rc) memcpy(sw->xr, xr_new, sizeof(double) * N);
    free(x0); free(xm); free(dx);
    return rc;
}

void sd_swimmer_kick(sd_swimmer *sw, double dmax, void *rngp)
{
    gsl_rng *rng = rngp;
    if (dmax <= 0) return;
    double mean[3] = {0, 0, 0}, *d = sw->w;
    for (int k = 0; k < sw->nF; k++) {
        double u[3];
        gsl_ran_dir_3d(rng, &u[0], &u[1], &u[2]);
        double r = dmax * cbrt(gsl_rng_uniform(rng));
        for (int c = 0; c < 3; c++) { d[3 * k + c] = r * u[c]; mean[c] += r * u[c] / sw->nF; }
    }
    for (int k = 0; k < sw->nF; k++)
        for (int c = 0; c < 3; c++) sw->xr[3 * sw->F[k] + c] += d[3 * k + c] - mean[c];
}

/* ---- RKF45 through GSL odeiv2: y = (x_rel of the free beads, Z) ---- */
typedef struct { sd_swimmer *sw; double *vrel; int fail; int drive; double T, a0, a1; } ode_ctx;

static void unpack(sd_swimmer *sw, const double *y)
{
    for (int k = 0; k < sw->nF; k++) memcpy(sw->xr + 3 * sw->F[k], y + 3 * k, 3 * sizeof(double));
    memcpy(sw->Z, y + 3 * sw->nF, 3 * sizeof(double));
}

static int ode_rhs(double t, const double *y, double *dydt, void *p)
{
    ode_ctx *c = p;
    unpack(c->sw, y);
    if (c->drive) sd_model_set_alpha(c->sw->md, c->a0 + (c->a1 - c->a0) * fmin(1.0, fmax(0.0, t / c->T)));
    double U[3];
    if (sd_swimmer_velocity(c->sw, c->vrel, U, NULL, NULL)) { c->fail = 1; return GSL_EBADFUNC; }
    for (int k = 0; k < c->sw->nF; k++) memcpy(dydt + 3 * k, c->vrel + 3 * c->sw->F[k], 3 * sizeof(double));
    memcpy(dydt + 3 * c->sw->nF, U, 3 * sizeof(double));
    return GSL_SUCCESS;
}

sd_status sd_swimmer_relax(sd_swimmer *sw, sd_integrator integ, double dt, double rk_tol, double force_tol, long max_steps,
                     sd_relax_dyn_info *info, char *err, size_t errlen)
{
    return sd_swimmer_relax_observed(sw, integ, dt, rk_tol, force_tol, max_steps, info, NULL, NULL, err, errlen);
}

sd_status sd_swimmer_relax_observed(sd_swimmer *sw, sd_integrator integ, double dt, double rk_tol, double force_tol, long max_steps,
                              sd_relax_dyn_info *info, sd_relax_observer obs, void *ctx, char *err, size_t errlen)
{
    const int n3 = 3 * sw->nv;
    const double lmax = 0.25 * sw->md->mesh->l0;
    memset(info, 0, sizeof *info);
    long p0 = sw->products;
    double *vrel = malloc(sizeof(double) * n3), U[3];
    if (!vrel) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    sd_status rc = SD_OK;
    if (integ == SD_INT_EULER) {
        double Eold = INFINITY;
        for (;;) {
            if (sd_swimmer_velocity(sw, vrel, U, NULL, NULL)) {
                /* (a finite energy: the mobility refused the positions) */
                const int finite = isfinite(sd_model_energy(sw->md, sw->xr, NULL, NULL));
                snprintf(err, errlen, finite ? "beads overlap under the printed mobility" : "energy not finite (blow-up)");
                rc = SD_ERROR;
                break;
            }
            if (obs) obs(ctx, sw, info->t, vrel, U);
            double E = sd_model_energy(sw->md, sw->xr, NULL, NULL), fs = force_sum(sw);
            info->force_sum = fs;
            if (!isfinite(fs)) { snprintf(err, errlen, "non-finite forces after %ld steps (blow-up)", info->steps); rc = SD_ERROR; break; }
            if (fs < force_tol) break;
            if (E > Eold * (1 + 1e-12) + 1e-18) {
                snprintf(err, errlen, "energy rose from %.10g to %.10g in explicit Euler step %ld (dt = %g beyond the stability limit; "
                         "reduce swim.dt or use swim.integrator = \"rkf45\")", Eold, E, info->steps, dt);
                rc = SD_ERROR;
                break;
            }
            Eold = E;
            if (info->steps >= max_steps) { snprintf(err, errlen, "not relaxed after %ld steps (sum |f| = %.3g > %.3g)", max_steps, fs, force_tol); rc = SD_NOT_CONVERGED; break; }
            double vmax = 0;
            for (int k = 0; k < n3; k++) vmax = fmax(vmax, fabs(vrel[k]));
            for (int c = 0; c < 3; c++) vmax = fmax(vmax, fabs(U[c]));
            if (vmax * dt > lmax) {
                snprintf(err, errlen, "time step too large: a bead would move %.3g > l0/4 in one step (dt = %g)", vmax * dt, dt);
                rc = SD_ERROR;
                break;
            }
            for (int k = 0; k < sw->nF; k++) for (int c = 0; c < 3; c++) sw->xr[3 * sw->F[k] + c] += dt * vrel[3 * sw->F[k] + c];
            for (int c = 0; c < 3; c++) sw->Z[c] += dt * U[c];
            info->t += dt;
            info->steps++;
        }
    } else {
        const size_t dim = 3 * (size_t)sw->nF + 3;
        double *y = malloc(sizeof(double) * dim);
        ode_ctx c = {sw, vrel, 0, 0, 0, 0, 0};
        gsl_odeiv2_system sys = {ode_rhs, NULL, dim, &c};
        gsl_odeiv2_step *s = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rkf45, dim);
        gsl_odeiv2_control *ctl = gsl_odeiv2_control_y_new(rk_tol, 0.0);
        gsl_odeiv2_evolve *ev = gsl_odeiv2_evolve_alloc(dim);
        if (!y || !s || !ctl || !ev) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; }
        for (int k = 0; !rc && k < sw->nF; k++) memcpy(y + 3 * k, sw->xr + 3 * sw->F[k], 3 * sizeof(double));
        if (!rc) memcpy(y + 3 * sw->nF, sw->Z, 3 * sizeof(double));
        double t = 0, h = dt;
        while (!rc) {
            unpack(sw, y);
            if (sd_swimmer_velocity(sw, vrel, U, NULL, NULL)) { snprintf(err, errlen, "energy not finite (blow-up)"); rc = SD_ERROR; break; }
            if (obs) obs(ctx, sw, t, vrel, U);
            double fs = force_sum(sw);
            info->force_sum = fs;
            if (!isfinite(fs)) { snprintf(err, errlen, "non-finite forces (blow-up)"); rc = SD_ERROR; break; }
            if (fs < force_tol) break;
            if (info->steps >= max_steps) { snprintf(err, errlen, "not relaxed after %ld steps (sum |f| = %.3g > %.3g)", max_steps, fs, force_tol); rc = SD_NOT_CONVERGED; break; }
            /* one adaptive step, its length bounded so no bead jumps by more than l0/4 */
            double vmax = 1e-300;
            for (int k = 0; k < n3; k++) vmax = fmax(vmax, fabs(vrel[k]));
            double hmax = lmax / vmax;
            if (h > hmax) h = hmax;
            int st = gsl_odeiv2_evolve_apply(ev, ctl, s, &sys, &t, t + hmax * 4, &h, y);
            if (st != GSL_SUCCESS || c.fail) { snprintf(err, errlen, "RKF45 step failed (GSL status %d): blow-up", st); rc = SD_ERROR; break; }
            info->steps++;
        }
        if (!rc) unpack(sw, y);
        info->t = t;
        free(y);
        if (ev) gsl_odeiv2_evolve_free(ev);
        if (ctl) gsl_odeiv2_control_free(ctl);
        if (s) gsl_odeiv2_step_free(s);
    }
    info->products = sw->products - p0;
    free(vrel);
    return rc;
}

double sd_permeability(const sd_mesh *m, const sd_stokes *st)
{
    const int n = m->nv, N = 3 * n;
    double *M = malloc(sizeof(double) * (size_t)N * N), *f = calloc(N, sizeof(double));
    const int nq = 4 * m->nt;
    double *q = malloc(sizeof(double) * 3 * (size_t)nq), *u = malloc(sizeof(double) * 3 * (size_t)nq);
    double ratio = NAN;
    if (!M || !f || !q || !u) goto done;
    sd_stokes_matrix(st, n, m->x0, M);
    for (int i = 0; i < n; i++) f[3 * i + 2] = 1.0; /* unit broadside velocity */
    int info, one = 1;
    dpotrf_("L", &N, M, &N, &info);
    if (info) goto done;
    dpotrs_("L", &N, &one, M, &N, f, &N, &info);
    for (int t = 0; t < m->nt; t++) {
        const double *a = m->x0 + 3 * m->tri[3 * t], *b = m->x0 + 3 * m->tri[3 * t + 1], *c = m->x0 + 3 * m->tri[3 * t + 2];
        for (int k = 0; k < 3; k++) {
            q[12 * t + k] = (a[k] + b[k] + c[k]) / 3.0;
            q[12 * t + 3 + k] = 0.5 * (a[k] + b[k]);
            q[12 * t + 6 + k] = 0.5 * (b[k] + c[k]);
            q[12 * t + 9 + k] = 0.5 * (c[k] + a[k]);
        }
    }
    sd_stokes_flow(st, n, m->x0, f, nq, q, u);
    double jS = 0, jP = 0;
    for (int t = 0; t < m->nt; t++) {
        const double *a = m->x0 + 3 * m->tri[3 * t], *b = m->x0 + 3 * m->tri[3 * t + 1], *c = m->x0 + 3 * m->tri[3 * t + 2];
        double A = 0.5 * fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
        /* quadrature: centroid weight 1/4, edge midpoints 1/4 each (exact for quadratics in the mean) */
        double uz = 0.25 * (u[12 * t + 2] + u[12 * t + 5] + u[12 * t + 8] + u[12 * t + 11]);
        jS += A * (uz - 1.0);
        jP += A * (0.0 - 1.0);
    }
    ratio = fabs(jS / jP);
done:
    free(M); free(f); free(q); free(u);
    return ratio;
}

sd_status sd_swimmer_drive(sd_swimmer *sw, double T, double alpha0, double alpha1, double dt, double rk_tol, long max_steps,
                     sd_relax_dyn_info *info, char *err, size_t errlen)
{
    const size_t dim = 3 * (size_t)sw->nF + 3;
    const double lmax = 0.25 * sw->md->mesh->l0;
    memset(info, 0, sizeof *info);
    long p0 = sw->products;
    double *y = malloc(sizeof(double) * dim), *vrel = malloc(sizeof(double) * 3 * sw->nv);
    gsl_odeiv2_step *s = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rkf45, dim);
    gsl_odeiv2_control *ctl = gsl_odeiv2_control_y_new(rk_tol, 0.0);
    gsl_odeiv2_evolve *ev = gsl_odeiv2_evolve_alloc(dim);
    ode_ctx c = {sw, vrel, 0, 1, T, alpha0, alpha1};
    gsl_odeiv2_system sys = {ode_rhs, NULL, dim, &c};
    sd_status rc = SD_OK;
    if (!y || !vrel || !s || !ctl || !ev) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; }
    for (int k = 0; !rc && k < sw->nF; k++) memcpy(y + 3 * k, sw->xr + 3 * sw->F[k], 3 * sizeof(double));
    if (!rc) memcpy(y + 3 * sw->nF, sw->Z, 3 * sizeof(double));
    double t = 0, h = dt;
    while (!rc && t < T) {
        if (info->steps >= max_steps) { snprintf(err, errlen, "driven interval not finished after %ld steps", max_steps); rc = SD_NOT_CONVERGED; break; }
        /* bound the step so no bead jumps more than l0/4 */
        unpack(sw, y);
        sd_model_set_alpha(sw->md, alpha0 + (alpha1 - alpha0) * t / T);
        double U[3];
        if (sd_swimmer_velocity(sw, vrel, U, NULL, NULL)) { snprintf(err, errlen, "energy not finite (blow-up)"); rc = SD_ERROR; break; }
        double vmax = 1e-300;
        for (int k = 0; k < 3 * sw->nv; k++) vmax = fmax(vmax, fabs(vrel[k]));
        if (h > lmax / vmax) h = lmax / vmax;
        int st = gsl_odeiv2_evolve_apply(ev, ctl, s, &sys, &t, T, &h, y);
        if (st != GSL_SUCCESS || c.fail) { snprintf(err, errlen, "RKF45 step failed (GSL status %d): blow-up", st); rc = SD_ERROR; break; }
        info->steps++;
    }
    if (!rc) {
        unpack(sw, y);
        sd_model_set_alpha(sw->md, alpha1);
        sd_swimmer_velocity(sw, vrel, (double[3]){0, 0, 0}, NULL, NULL);
        info->force_sum = force_sum(sw);
    }
    info->t = t;
    info->products = sw->products - p0;
    free(y); free(vrel);
    if (ev) gsl_odeiv2_evolve_free(ev);
    if (ctl) gsl_odeiv2_control_free(ctl);
    if (s) gsl_odeiv2_step_free(s);
    return rc;
}

int sd_swimmer_nfree(const sd_swimmer *sw) { return sw->nF; }
long sd_swimmer_products(const sd_swimmer *sw) { return sw->products; }
const sd_stokes *sd_swimmer_stokes(const sd_swimmer *sw) { return &sw->st; }
void sd_swimmer_set_products(sd_swimmer *sw, long n) { sw->products = n; }

sd_status sd_swimmer_mobility_map(sd_swimmer *sw, double *P, char *err, size_t errlen)
{
    const int nv = sw->nv, N = 3 * nv, nb3 = 3 * sw->nB, m = 3 * sw->nF, dim = m + 3;
    /* kept between calls (one per Jacobian of a BDF snap): the 3nv x 3nv matrix is 87 MB at paper
     * quality, and allocated afresh it was new pages to fault in every time */
    if (!sw->map_M) {
        sw->map_M = malloc(sizeof(double) * (size_t)N * N);
        sw->map_K = malloc(sizeof(double) * (size_t)nb3 * (m ? m : 1));
        sw->map_MFB = malloc(sizeof(double) * (size_t)m * (nb3 ? nb3 : 1));
        sw->map_AU = malloc(sizeof(double) * 3 * (size_t)(m ? m : 1));
    }
    double *M = sw->map_M, *K = sw->map_K, *MFB = sw->map_MFB, *AU = sw->map_AU;
    if (!M || !K || !MFB || !AU) {
        free(sw->map_M); free(sw->map_K); free(sw->map_MFB); free(sw->map_AU);
        sw->map_M = sw->map_K = sw->map_MFB = sw->map_AU = NULL;
        snprintf(err, errlen, "out of memory for the mobility map (%d beads)", nv);
        return SD_ERROR;
    }
    sd_status rc = SD_OK;
    sd_swimmer_positions(sw, sw->xl);
    sd_stokes_matrix(&sw->st, nv, sw->xl, M); /* symmetric */
#define GB(r) (3 * sw->B[(r) / 3] + (r) % 3)
#define GF(j) (3 * sw->F[(j) / 3] + (j) % 3)
    for (int j = 0; j < m; j++)
        for (int r = 0; r < nb3; r++) K[r + (size_t)j * nb3] = M[(size_t)GB(r) * N + GF(j)];
    for (int r = 0; r < nb3; r++)
        for (int i = 0; i < m; i++) MFB[i + (size_t)r * m] = M[(size_t)GF(i) * N + GB(r)];
    /* K = M_BB^-1 M_BF */
    int info;
    dpotrs_("L", &nb3, &m, sw->L, &nb3, K, &nb3, &info);
    /* A_U = S^-1 (-1_F^T + 1_B^T K): the frame's velocity per unit free force */
    for (int j = 0; j < m; j++) {
        double rhs[3] = {0, 0, 0};
        rhs[j % 3] = -1.0;
        for (int k = 0; k < sw->nB; k++) for (int d = 0; d < 3; d++) rhs[d] += K[3 * k + d + (size_t)j * nb3];
        for (int c = 0; c < 3; c++) AU[c + 3 * (size_t)j] = sw->Sinv[3 * c] * rhs[0] + sw->Sinv[3 * c + 1] * rhs[1] + sw->Sinv[3 * c + 2] * rhs[2];
    }
    /* Lambda = G A_U - K (frame forces per unit free force), into K */
    for (int j = 0; j < m; j++)
        for (int r = 0; r < nb3; r++) {
            double l = -K[r + (size_t)j * nb3];
            for (int c = 0; c < 3; c++) l += sw->G[(size_t)c * nb3 + r] * AU[c + 3 * (size_t)j];
            K[r + (size_t)j * nb3] = l;
        }
    /* Vrel = M_FF + M_FB Lambda - 1 A_U, the first m rows of P; A_U its last three */
    for (int j = 0; j < m; j++) {
        for (int i = 0; i < m; i++) P[i + (size_t)j * dim] = M[(size_t)GF(i) * N + GF(j)] - AU[i % 3 + 3 * (size_t)j];
        for (int c = 0; c < 3; c++) P[m + c + (size_t)j * dim] = AU[c + 3 * (size_t)j];
    }
#undef GB
#undef GF
    if (nb3 > 0) {
        const double one = 1.0;
        dgemm_("N", "N", &m, &m, &nb3, &one, MFB, &m, K, &nb3, &one, P, &dim);
    }
    return rc;
}

/* ---- the BDF's step-size control ----
 * The absolute error test of every component against tol, as GSL's standard control makes it
 * (gsl_odeiv2_control_y_new: a step whose largest error exceeds 1.1 tol is retried shorter, by the
 * factor 0.9 (tol/err)^(1/q), no smaller than 1/5; below 0.5 tol the next step may grow by 0.9
 * (tol/err)^(1/(q+1)), no more than 5 times), with one difference: the step grows only when it may
 * grow by at least the factor hold, else it is kept. The BDF's iteration matrix I - gamma J is factored
 * again whenever gamma (the step over the method's leading coefficient) has moved by 20 % (GSL's
 * msbdf), so a step that creeps up by small factors costs an LU factorisation each time; a held step
 * reuses it. hold = 1 is GSL's standard control exactly. */
typedef struct { double tol, hold; long changes; } held_ctl;
static void *held_alloc(void) { return calloc(1, sizeof(held_ctl)); }
static int held_init(void *vs, double eps_abs, double eps_rel, double a_y, double a_dydt)
{
    (void)eps_rel; (void)a_y; (void)a_dydt;
    if (!(eps_abs > 0)) return GSL_EINVAL;
    ((held_ctl *)vs)->tol = eps_abs;
    return GSL_SUCCESS;
}
static int held_hadjust(void *vs, size_t dim, unsigned int ord, const double y[], const double yerr[], const double yp[], double *h)
{
    held_ctl *s = vs;
    (void)y; (void)yp;
    double e = DBL_MIN;
    for (size_t i = 0; i < dim; i++) e = fmax(e, fabs(yerr[i]) / s->tol);
    if (e > 1.1) { *h *= fmax(0.9 / pow(e, 1.0 / ord), 0.2); s->changes++; return GSL_ODEIV_HADJ_DEC; }
    if (e < 0.5) {
        const double r = fmin(0.9 / pow(e, 1.0 / (ord + 1.0)), 5.0);
        if (r >= s->hold && r > 1.0) { *h *= r; s->changes++; return GSL_ODEIV_HADJ_INC; }
    }
    return GSL_ODEIV_HADJ_NIL;
}
static int held_errlevel(void *vs, const double y, const double dydt, const double h, const size_t ind, double *errlev)
{
    (void)y; (void)dydt; (void)h; (void)ind;
    *errlev = ((const held_ctl *)vs)->tol;
    return GSL_SUCCESS;
}
static int held_set_driver(void *vs, const gsl_odeiv2_driver *d) { (void)vs; (void)d; return GSL_SUCCESS; }
static void held_free(void *vs) { free(vs); }
static const gsl_odeiv2_control_type held_type = {"held", held_alloc, held_init, held_hadjust, held_errlevel, held_set_driver, held_free};

/* GSL's msbdf driver at absolute tolerance tol with the held control; NULL when out of memory */
static gsl_odeiv2_driver *bdf_driver(gsl_odeiv2_system *sys, double tol, double hold)
{
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(sys, gsl_odeiv2_step_msbdf, 1e-3, tol, 0.0);
    gsl_odeiv2_control *c = d ? gsl_odeiv2_control_alloc(&held_type) : NULL;
    if (!c || gsl_odeiv2_control_init(c, tol, 0.0, 1.0, 0.0)) {
        if (c) gsl_odeiv2_control_free(c);
        if (d) gsl_odeiv2_driver_free(d);
        return NULL;
    }
    ((held_ctl *)c->state)->hold = hold;
    gsl_odeiv2_control_free(d->c);
    d->c = c;
    gsl_odeiv2_control_set_driver(c, d);
    return d;
}

/* ---- the snap by BDF ---- */
typedef struct {
    sd_swimmer *sw;
    sd_hess *h;
    double *P, *J, *vrel;
    int *cstart, *cpl;  /* the free beads each free bead's Hessian block couples to (CSR over free beads; NULL: dense) */
    double *H;          /* dense: the free block of the Hessian (3 nF x 3 nF) */
    long jac;
    int fail;
    sd_alpha_of_t af;  /* the swelling's time dependence (NULL: alpha fixed) */
    const void *actx;
    char err[256];
} snap_ctx;

static int snap_rhs(double t, const double *y, double *dydt, void *vp)
{
    snap_ctx *c = vp;
    sd_swimmer *sw = c->sw;
    unpack(sw, y);
    if (c->af) sd_model_set_alpha(sw->md, c->af(t, c->actx));
    double U[3];
    if (sd_swimmer_velocity(sw, c->vrel, U, NULL, NULL)) { c->fail = 1; return GSL_EBADFUNC; }
    for (int k = 0; k < sw->nF; k++) memcpy(dydt + 3 * k, c->vrel + 3 * sw->F[k], 3 * sizeof(double));
    memcpy(dydt + 3 * sw->nF, U, 3 * sizeof(double));
    return GSL_SUCCESS;
}

/* The free beads whose Hessian blocks can be nonzero against each free bead: those within two edges of
 * it (the stars of the bending energy, which couple every two vertices of one star; the springs couple
 * neighbours, the attraction only a vertex with itself). CSR over the free beads: cpl[cstart[k] ..
 * cstart[k+1]) for free bead k. Returns 0, or non-zero on allocation failure. */
static int coupling_pattern(const sd_swimmer *sw, int **cstart, int **cpl)
{
    const sd_mesh *m = sw->md->mesh;
    int *fof = malloc(sizeof(int) * (size_t)m->nv), *mark = malloc(sizeof(int) * (size_t)m->nv), vid[SD_STAR_MAX];
    int *st = calloc((size_t)sw->nF + 1, sizeof(int)), cap = 64 * sw->nF, n = 0, *l = malloc(sizeof(int) * (size_t)cap);
    int rc = 1;
    if (!fof || !mark || !st || !l) goto done;
    for (int i = 0; i < m->nv; i++) { fof[i] = -1; mark[i] = -1; }
    for (int k = 0; k < sw->nF; k++) fof[sw->F[k]] = k;
    for (int k = 0; k < sw->nF; k++) {
        const int a = sw->F[k];
        st[k] = n;
        /* the stars that contain a: a's own and its neighbours' */
        int na = sd_star_vertices(m, a, vid, SD_STAR_MAX), nb_[SD_STAR_MAX];
        if (na < 0) goto done;
        memcpy(nb_, vid, sizeof(int) * (size_t)na);
        for (int q = 0; q < na; q++) {
            int vs[SD_STAR_MAX], ns = sd_star_vertices(m, nb_[q], vs, SD_STAR_MAX);
            if (ns < 0) goto done;
            for (int r = 0; r < ns; r++) {
                const int b = vs[r];
                if (fof[b] < 0 || mark[b] == k) continue;
                mark[b] = k;
                if (n == cap) { int *t = realloc(l, sizeof(int) * (size_t)(cap *= 2)); if (!t) goto done; l = t; }
                l[n++] = fof[b];
            }
        }
    }
    st[sw->nF] = n;
    rc = 0;
done:
    free(fof); free(mark);
    if (rc) { free(st); free(l); st = NULL; l = NULL; }
    *cstart = st; *cpl = l;
    return rc;
}

static int snap_jac(double t, const double *y, double *dfdy, double *dfdt, void *vp)
{
    snap_ctx *c = vp;
    sd_swimmer *sw = c->sw;
    const int m = 3 * sw->nF, dim = m + 3;
    unpack(sw, y);
    if (c->af) sd_model_set_alpha(sw->md, c->af(t, c->actx));
    if (sd_hess_compute(c->h, sw->md, sw->xr, 0.0) || sd_swimmer_mobility_map(sw, c->P, c->err, sizeof c->err)) {
        if (!c->err[0]) snprintf(c->err, sizeof c->err, "Jacobian: energy not finite");
        c->fail = 1;
        return GSL_EBADFUNC;
    }
    if (!c->cstart) {
        /* dense: J = -P H by one matrix product */
        for (int j = 0; j < m; j++)
            for (int i = 0; i < m; i++) c->H[i + (size_t)j * m] = sd_hess_get(c->h, 3 * sw->F[i / 3] + i % 3, 3 * sw->F[j / 3] + j % 3);
        const double mone = -1.0, zero = 0.0;
        dgemm_("N", "N", &dim, &m, &m, &mone, c->P, &dim, c->H, &m, &zero, c->J, &dim);
    } else
    /* J = -P H, H sparse: column j of J sums the columns of P over the free coordinates coupled to j */
#pragma omp parallel for schedule(static)
    for (int jb = 0; jb < sw->nF; jb++)
        for (int cj = 0; cj < 3; cj++) {
            const int j = 3 * jb + cj, gj = 3 * sw->F[jb] + cj;
            double *Jj = c->J + (size_t)j * dim;
            memset(Jj, 0, sizeof(double) * (size_t)dim);
            for (int q = c->cstart[jb]; q < c->cstart[jb + 1]; q++) {
                const int lb = c->cpl[q];
                for (int ci = 0; ci < 3; ci++) {
                    const double hij = sd_hess_get(c->h, 3 * sw->F[lb] + ci, gj);
                    if (hij == 0.0) continue;
                    const double *Pi = c->P + (size_t)(3 * lb + ci) * dim;
                    for (int r = 0; r < dim; r++) Jj[r] -= hij * Pi[r];
                }
            }
        }
    for (int r = 0; r < dim; r++) {
        for (int q = 0; q < m; q++) dfdy[(size_t)r * dim + q] = c->J[r + (size_t)q * dim];
        for (int q = m; q < dim; q++) dfdy[(size_t)r * dim + q] = 0.0; /* the frame's position does not enter */
        dfdt[r] = 0.0; /* (msbdf's Newton matrix uses dfdy alone) */
    }
    c->jac++;
    return GSL_SUCCESS;
}

static double grad_norm_free(sd_swimmer *sw)
{
    double E = sd_model_energy(sw->md, sw->xr, sw->g, NULL), s = 0;
    if (!isfinite(E)) return INFINITY;
    for (int k = 0; k < sw->nF; k++) for (int c = 0; c < 3; c++) s += sw->g[3 * sw->F[k] + c] * sw->g[3 * sw->F[k] + c];
    return sqrt(s);
}

/* Twice the area of each triangle of shape x (nt values). */
static void tri_areas2(const sd_mesh *m, const double *x, double *A)
{
    for (int q = 0; q < m->nt; q++) {
        const int *v = m->tri + 3 * q;
        double u[3], w[3];
        for (int k = 0; k < 3; k++) { u[k] = x[3 * v[1] + k] - x[3 * v[0] + k]; w[k] = x[3 * v[2] + k] - x[3 * v[0] + k]; }
        double n0 = u[1] * w[2] - u[2] * w[1], n1 = u[2] * w[0] - u[0] * w[2], n2 = u[0] * w[1] - u[1] * w[0];
        A[q] = sqrt(n0 * n0 + n1 * n1 + n2 * n2);
    }
}

/* The smallest triangle area of shape x relative to the same triangle's area in the flat reference
 * mesh (A0: tri_areas2 of m->x0), and which triangle. A triangle collapsing to a line is where the
 * spring mesh folds over: the discrete bending energy is singular there (1 / A_i) and no integrator
 * can follow the state. A is nt values of scratch. */
static double min_area_ratio(const sd_mesh *m, const double *x, const double *A0, double *A, int *which)
{
    double rmin = INFINITY;
    tri_areas2(m, x, A);
    for (int q = 0; q < m->nt; q++)
        if (A[q] / A0[q] < rmin) { rmin = A[q] / A0[q]; if (which) *which = q; }
    return rmin;
}

/* During a snap, before the new state is known: whether the disk has fallen back into the state it
 * started from (SD_SNAP_DECAYED), or whether Newton from the current shape finds the new stable state
 * (1, x* in xstar, its lowest eigenvalue in info); else 0 (neither yet). Newton is tried once the forces are small
 * and the shape is well away from where it started (else it would find the state it leaves); after a
 * failed try, only when the forces have fallen tenfold more (*next_try). The state found must be
 * stable and not the start; an unstable one is a stall (info, the last in xsad). */
static int look_for_new_state(sd_swimmer *sw, sd_branch *br, const double *xfrom, double seed, double newton_tol, double t, double *next_try,
                              double *xn, double *xsad, double *xstar, sd_snap_info *info)
{
    const int n3 = 3 * sw->nv;
    double gn = grad_norm_free(sw), away = 0;
    for (int k = 0; k < n3; k++) away = fmax(away, fabs(sw->xr[k] - xfrom[k]));
    /* a stable state (to this seed) the disk falls back into: no snap here */
    if (away < 0.1 * seed && gn < newton_tol * 100.0) return SD_SNAP_DECAYED;
    if (!(away > 2.0 * seed && gn < fmin(*next_try, 1e-3))) return 0;
    memcpy(xn, sw->xr, sizeof(double) * (size_t)n3);
    sd_newton_info ni;
    info->newton_tries++;
    char e2[256] = "";
    sd_status r = sd_branch_newton(br, sw->md->alpha, xn, newton_tol, 30, &ni, e2, sizeof e2);
    double lam = NAN, from = 0;
    for (int k = 0; k < n3; k++) from = fmax(from, fabs(xn[k] - xfrom[k]));
    if (r == SD_OK && from > 2.0 * seed && sd_branch_modes_current(br, xn, 1, &lam, NULL, e2, sizeof e2) == SD_OK && lam > 0) {
        info->lambda_new = lam;
        memcpy(xstar, xn, sizeof(double) * (size_t)n3);
        return 1;
    }
    *next_try = 0.1 * gn;
    if (r == SD_OK && from > 2.0 * seed && lam <= 0) {
        /* a stall: an unstable equilibrium within Newton's reach of the path (a new one when farther
         * than twice the seed from the last) */
        double d = INFINITY;
        if (info->stalls) { d = 0; for (int k = 0; k < n3; k++) d = fmax(d, fabs(xn[k] - xsad[k])); }
        if (d > 2.0 * seed) { info->stalls++; memcpy(xsad, xn, sizeof(double) * (size_t)n3); }
        if (!(info->stall_force <= gn)) { info->stall_force = gn; info->stall_t = t; info->stall_lambda = lam; }
    }
    return 0;
}

/* the snap's last steps kept for its arrival time */
#define NHIST 256

/* The arrival time of a snap from its last steps (a ring of nmax, n of them taken; states 3 nv):
 * where the distance max |x - x*| first fell below arrive_tol for good, interpolated log-linearly
 * between the two steps around that crossing (the distance is exponential in t on the final
 * approach). Not the end of the step at which Newton first found x* (the integration's end):
 * when that is tried depends on the forces, and the BDF's last steps are up to a third of t, so
 * that time moves by a whole step with rounding. */
static double arrival_time(const double *ht, const double *hx, long n, int nmax, int n3, const double *xstar, double arrive_tol)
{
    const long lo = n > nmax ? n - nmax : 0;
    double d_in = NAN, t_in = NAN;
    for (long k = n - 1; k >= lo; k--) {
        const double *x = hx + (size_t)(k % nmax) * n3;
        double d = 0;
        for (int q = 0; q < n3; q++) d = fmax(d, fabs(x[q] - xstar[q]));
        const double tk = ht[k % nmax];
        if (d < arrive_tol) { d_in = d; t_in = tk; continue; }
        /* k is the last step outside: the crossing lies in (t_k, t_in) */
        if (!(d_in > 0)) return t_in;
        return tk + (t_in - tk) * log(d / arrive_tol) / log(d / d_in);
    }
    return t_in; /* inside for every step kept (or the first step): its time */
}

sd_status sd_swimmer_snap(sd_swimmer *sw, sd_branch *br, double tol, const double *xfrom, double newton_tol, double arrive_tol,
                    long max_steps, double *xstar, sd_snap_info *info, sd_relax_observer obs, void *ctx, char *err, size_t errlen)
{
    const int n3 = 3 * sw->nv, m = 3 * sw->nF;
    const size_t dim = (size_t)m + 3;
    memset(info, 0, sizeof *info);
    info->lambda_new = NAN;
    long p0 = sw->products;
    double t_arrive = NAN;
    long nhist = 0;
    double *hist_t = malloc(sizeof(double) * NHIST), *hist_x = malloc(sizeof(double) * NHIST * (size_t)n3);
    snap_ctx c = {.sw = sw, .h = sd_hess_create(sw->md->mesh)};
    c.P = malloc(sizeof(double) * dim * (size_t)m);
    /* (the snap forms -P H by one dense product: where its BDF steps fall moves with the product's
     * rounding, and tests/regress/machine/tolerances.tsv states the spread of the arrival time this leaves) */
    c.H = malloc(sizeof(double) * (size_t)m * (size_t)m);
    c.J = malloc(sizeof(double) * dim * (size_t)m);
    c.vrel = malloc(sizeof(double) * (size_t)n3);
    double *y = malloc(sizeof(double) * dim), *xn = malloc(sizeof(double) * (size_t)n3), *xsad = malloc(sizeof(double) * (size_t)n3);
    const sd_mesh *mesh = sw->md->mesh;
    double *A0 = malloc(sizeof(double) * 2 * (size_t)mesh->nt); /* reference areas, then scratch */
    gsl_odeiv2_system sys = {snap_rhs, snap_jac, dim, &c};
    gsl_odeiv2_driver *d = NULL;
    sd_status rc = SD_OK;
    int have = 0;
    /* the Jacobian's dense product and the BDF's LU factorisations (most of the snap's time) on the
     * run's threads, for a large system (with OpenMP's threads waiting passively: blaskernel.h) */
    const int blas_threads = dim >= SD_DENSE_LARGE_N && sw->st.nthreads > 1, blas0 = openblas_get_num_threads();
    if (blas_threads) openblas_set_num_threads(sw->st.nthreads);
    if (!c.h || !c.P || !c.H || !c.J || !c.vrel || !y || !xn || !xsad || !A0 || !hist_t || !hist_x) { snprintf(err, errlen, "out of memory for the snap (%d beads)", sw->nv); rc = SD_ERROR; goto done; }
    tri_areas2(mesh, mesh->x0, A0);
    d = bdf_driver(&sys, tol, sw->bdf_hold);
    if (!d) { snprintf(err, errlen, "out of memory for the BDF integrator"); rc = SD_ERROR; goto done; }
    for (int k = 0; k < sw->nF; k++) memcpy(y + 3 * k, sw->xr + 3 * sw->F[k], 3 * sizeof(double));
    memcpy(y + m, sw->Z, 3 * sizeof(double));
    double t = 0, h = 1e-3, next_try = INFINITY, seed = 0;
    info->stalls = 0; info->stall_force = info->stall_t = info->stall_lambda = NAN;
    for (int k = 0; k < n3; k++) seed = fmax(seed, fabs(sw->xr[k] - xfrom[k]));
    if (obs) { double U[3]; if (!sd_swimmer_velocity(sw, c.vrel, U, NULL, NULL)) obs(ctx, sw, 0.0, c.vrel, U); }
    for (;;) {
        if (info->steps >= max_steps) {
            snprintf(err, errlen, "the snap did not arrive within %ld BDF steps (t = %.4g eta R/k_out, %s)", max_steps, t,
                     have ? "the new state was found" : "no new stable state found yet");
            rc = SD_NOT_CONVERGED;
            break;
        }
        int st = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &sys, &t, 1e12, &h, y);
        if (st != GSL_SUCCESS || c.fail) {
            snprintf(err, errlen, "BDF step failed at t = %.4g (GSL status %d%s%s): blow-up or a state the energy refuses", t, st,
                     c.err[0] ? ": " : "", c.err);
            rc = SD_ERROR;
            break;
        }
        info->steps++;
        unpack(sw, y);
        hist_t[nhist % NHIST] = t;
        memcpy(hist_x + (size_t)(nhist % NHIST) * n3, sw->xr, sizeof(double) * (size_t)n3);
        nhist++;
        if (t >= 1e12) {
            /* the dynamics has come to rest (the integration's end) without arriving: say where it stopped */
            double away = 0, dist = 0;
            for (int k = 0; k < n3; k++) {
                away = fmax(away, fabs(sw->xr[k] - xfrom[k]));
                if (have) dist = fmax(dist, fabs(sw->xr[k] - xstar[k]));
            }
            if (have)
                snprintf(err, errlen, "the snap came to rest %.3g R from the Newton-converged new state (swim.arrive_tol = %.3g)", dist, arrive_tol);
            else
                snprintf(err, errlen, "the snap came to rest %.3g R from where it started, within 2 swim.seed_amp = %.3g R of it, so no new "
                         "state was accepted: the seed is not small against the snap; lower swim.seed_amp", away, 2.0 * seed);
            rc = SD_NOT_CONVERGED;
            break;
        }
        for (size_t k = 0; k < dim; k++)
            if (!isfinite(y[k])) { snprintf(err, errlen, "non-finite state in the snap (blow-up) at t = %.4g", t); rc = SD_ERROR; goto done; }
        int tq = -1;
        double ar = min_area_ratio(mesh, sw->xr, A0, A0 + mesh->nt, &tq);
        if (ar < 1e-3) {
            snprintf(err, errlen, "the mesh folds over at t = %.4g eta R/k_out of the snap: triangle %d has shrunk to %.1e of its reference area "
                     "(BDF step %.1e); the discrete bending energy is singular there and this snap cannot be followed on this mesh", t, tq, ar, h);
            rc = SD_MESH_FOLDED;
            goto done;
        }
        if (obs) { double U[3]; if (!sd_swimmer_velocity(sw, c.vrel, U, NULL, NULL)) obs(ctx, sw, t, c.vrel, U); }
        if (!have) {
            const int r = look_for_new_state(sw, br, xfrom, seed, newton_tol, t, &next_try, xn, xsad, xstar, info);
            if (r == SD_SNAP_DECAYED) { snprintf(err, errlen, "the seed decays: the disk returns to the state it started from"); rc = SD_SNAP_DECAYED; break; }
            have = r;
        }
        if (sw->pr) {
            char what[160];
            snprintf(what, sizeof what, "snap: t = %.4g eta R/k_out (step %.2g), %ld BDF steps, %d Newton tries, %s", t, h, info->steps, info->newton_tries,
                     have ? "arriving at the new state" : "new state not found yet");
            sd_progress_note(sw->pr, what);
        }
        if (have) {
            double dist = 0;
            for (int k = 0; k < n3; k++) dist = fmax(dist, fabs(sw->xr[k] - xstar[k]));
            if (dist < arrive_tol) {
                info->arrive = dist;
                t_arrive = arrival_time(hist_t, hist_x, nhist, NHIST, n3, xstar, arrive_tol);
                break;
            }
        }
    }
    if (!rc) {
        /* the last stretch (shorter than arrive_tol) by force-free kinematics */
        rc = sd_swimmer_shape_step(sw, xstar, 1, err, errlen);
    }
done:
    info->t = isfinite(t_arrive) ? t_arrive : t;
    info->jacobians = c.jac;
    info->products = sw->products - p0;
    if (blas_threads) openblas_set_num_threads(blas0);
    if (d) gsl_odeiv2_driver_free(d);
    sd_hess_free(c.h);
    free(c.P); free(c.H); free(c.J); free(c.vrel); free(y); free(xn); free(xsad); free(A0);
    free(hist_t); free(hist_x);
    return rc;
}

/* ---- driven dynamics by BDF ---- */
struct sd_bdf {
    snap_ctx c;
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *d;
    double *y, *A0, t, h;
    long steps;
};

void sd_bdf_free(sd_bdf *b)
{
    if (!b) return;
    if (b->d) gsl_odeiv2_driver_free(b->d);
    sd_hess_free(b->c.h);
    free(b->c.P); free(b->c.cstart); free(b->c.cpl); free(b->c.J); free(b->c.vrel); free(b->y); free(b->A0);
    free(b);
}

sd_bdf *sd_bdf_create(sd_swimmer *sw, sd_alpha_of_t af, const void *actx, double t0, double tol, char *err, size_t errlen)
{
    const int m = 3 * sw->nF;
    const size_t dim = (size_t)m + 3;
    const sd_mesh *mesh = sw->md->mesh;
    sd_bdf *b = calloc(1, sizeof *b);
    if (!b) { snprintf(err, errlen, "out of memory for the BDF integrator"); return NULL; }
    b->c = (snap_ctx){.sw = sw, .h = sd_hess_create(mesh), .af = af, .actx = actx};
    b->c.P = malloc(sizeof(double) * dim * (size_t)m);
    coupling_pattern(sw, &b->c.cstart, &b->c.cpl);
    b->c.J = malloc(sizeof(double) * dim * (size_t)m);
    b->c.vrel = malloc(sizeof(double) * 3 * (size_t)sw->nv);
    b->y = malloc(sizeof(double) * dim);
    b->A0 = malloc(sizeof(double) * 2 * (size_t)mesh->nt);
    b->sys = (gsl_odeiv2_system){snap_rhs, snap_jac, dim, &b->c};
    if (b->c.h && b->c.P && b->c.cstart && b->c.J && b->c.vrel && b->y && b->A0)
        b->d = bdf_driver(&b->sys, tol, sw->bdf_hold);
    if (!b->d) { snprintf(err, errlen, "out of memory for the BDF integrator (%d beads)", sw->nv); sd_bdf_free(b); return NULL; }
    tri_areas2(mesh, mesh->x0, b->A0);
    for (int k = 0; k < sw->nF; k++) memcpy(b->y + 3 * k, sw->xr + 3 * sw->F[k], 3 * sizeof(double));
    memcpy(b->y + m, sw->Z, 3 * sizeof(double));
    b->t = t0;
    b->h = 1e-3;
    if (af) sd_model_set_alpha(sw->md, af(t0, actx));
    return b;
}

sd_status sd_bdf_step(sd_bdf *b, double t1, double *t, double *hstep, char *err, size_t errlen)
{
    sd_swimmer *sw = b->c.sw;
    const sd_mesh *mesh = sw->md->mesh;
    const size_t dim = 3 * (size_t)sw->nF + 3;
    const double t_before = b->t;
    int st = gsl_odeiv2_evolve_apply(b->d->e, b->d->c, b->d->s, &b->sys, &b->t, t1, &b->h, b->y);
    if (st != GSL_SUCCESS || b->c.fail) {
        snprintf(err, errlen, "BDF step failed at t = %.6g eta R/k_out (GSL status %d%s%s): blow-up or a state the energy refuses", b->t, st,
                 b->c.err[0] ? ": " : "", b->c.err);
        return SD_ERROR;
    }
    for (size_t k = 0; k < dim; k++)
        if (!isfinite(b->y[k])) { snprintf(err, errlen, "non-finite state in the BDF integration (blow-up) at t = %.6g eta R/k_out", b->t); return SD_ERROR; }
    unpack(sw, b->y);
    if (b->c.af) sd_model_set_alpha(sw->md, b->c.af(b->t, b->c.actx));
    int tq = -1;
    double ar = min_area_ratio(mesh, sw->xr, b->A0, b->A0 + mesh->nt, &tq);
    if (ar < 1e-3) {
        snprintf(err, errlen, "the mesh folds over at t = %.6g eta R/k_out: triangle %d has shrunk to %.1e of its reference area; the discrete "
                 "bending energy is singular there and this motion cannot be followed on this mesh", b->t, tq, ar);
        return SD_MESH_FOLDED;
    }
    b->steps++;
    *t = b->t;
    if (hstep) *hstep = b->t - t_before;
    return SD_OK;
}

long sd_bdf_jacobians(const sd_bdf *b) { return b->c.jac; }
long sd_bdf_step_changes(const sd_bdf *b) { return ((const held_ctl *)b->d->c->state)->changes; }
long sd_bdf_steps(const sd_bdf *b) { return b->steps; }
