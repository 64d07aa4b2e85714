/* The "flow" task (fig 14, table 1): the fluid velocity around the two swimmers at the start of
 * each phase of their cycles, its zeros in the plane y = 0 (stagnation points, vortex centres),
 * and the pusher/puller parameter gamma = 2 p2 / (3 R^2 |v_CoM|) from the far field.
 *
 * The three instants of each swimmer ("the start of phase 1->2, 2->3, 3->1"):
 *   9-bead  the states 1, 2, 3 themselves, with the relative velocities of the phase that starts
 *           there (linear interpolation over T_sw/3: v_rel = 3 (x_next - x_state) / T_sw) and the
 *           rigid velocity that makes the swimmer force-free; forces f = M^-1 v.
 *   disk    one swelling cycle of the framed disk (as fig 10: alpha from 1 to alpha_max and back
 *           in swim.steps steps each way), every step integrated by the overdamped dynamics (the
 *           quasi-static protocol with snap_jump -> 0) and recorded. Only the snaps move the disk at
 *           elastic speed, so the instants are taken inside them: the snap up is the step of the
 *           steepest rise of the shape height on the way up, the snap back the steepest fall on
 *           the way down; state 1 is the instant the snap up's shape height has covered
 *           flow.snap_start of its change, state 2 the instant it has covered flow.snap_mid;
 *           state 3 is "the dome at the beginning of phase 3->1": the first instant of the snap
 *           back (dome -> flat), before the height has changed (flow.state3 = "snap_back"), or
 *           the dome at alpha_max as the first alpha step down begins ("alpha_max"). Forces are the
 *           bead forces of the dynamics (elastic and attraction on free beads, the rigid-body
 *           constraint forces on the frame), velocities in k_out/eta.
 *
 * Axisymmetry: the paper's P_2 projection assumes an axisymmetric flow. For every disk instant
 * the vertex heights are binned by radius (bins of one rim spacing 2 pi R / n_B) and the rms of
 * z - <z>(r) over the shape height is written as its asymmetry (0 for an axisymmetric shape).
 *
 * Streamlines: the in-plane field on the grid, integrated by src/fluid/stream.c (evenly spaced, the
 * separation a thirtieth of the window), as the series stream_<who>_<phase>/{x, z, line}.
 *
 * Far field: u_r on spheres of radius r about the centre of mass (Gauss-Legendre in cos(theta),
 * uniform in phi) is projected on P_0, P_1, P_2: c_l(r) = (2l+1)/(4 pi) \int u_r P_l dOmega. For a
 * force-free swimmer the 1/r (Stokeslet) part vanishes and c_2(r) = p_2/r^2 + O(1/r^4) (the 1/r^3
 * terms carry odd l only), so p_2 = r^2 c_2(r) at the largest radius; the change from the
 * previous radius is written as its uncertainty. Pushers have p_2 > 0 (fluid expelled along the
 * axis), whatever the direction of swimming.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "beads.h"
#include "checkpoint.h"
#include "mesh.h"
#include "stream.h"
#include "swim_shared.h"
#include "tasks.h"
#include "progress.h"

extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda, double *b, const int *ldb, int *info);

static const char *const phase_tag[3] = {"12", "23", "31"};

/* one instant of one swimmer: beads, their lab velocities and the forces on the fluid */
typedef struct {
    int n;
    double *x, *v, *f;
    double com[3], vcom[3];
    double t;     /* the instant: 9-bead t/T_sw; disk hydrodynamic time into the snap */
    double alpha; /* disk: swelling factor (9-bead: NAN) */
    double height;
} instant;

static void instant_free(instant *I) { free(I->x); free(I->v); free(I->f); }

static int instant_alloc(instant *I, int n)
{
    memset(I, 0, sizeof *I);
    I->n = n;
    I->x = calloc(3 * (size_t)n, sizeof(double)); I->v = calloc(3 * (size_t)n, sizeof(double)); I->f = calloc(3 * (size_t)n, sizeof(double));
    return !I->x || !I->v || !I->f;
}

static void instant_com(instant *I)
{
    for (int c = 0; c < 3; c++) {
        I->com[c] = I->vcom[c] = 0;
        for (int i = 0; i < I->n; i++) { I->com[c] += I->x[3 * i + c] / I->n; I->vcom[c] += I->v[3 * i + c] / I->n; }
    }
}

/* ---- the 9-bead swimmer ---------------------------------------------------------------- */
static int bead9_instant(const sd_stokes *st, double dz, int k, instant *I, char *err, size_t errlen)
{
    const int n = 9, N = 27;
    double xs[27], xn[27], dx[27], dZ[3];
    sd_bead9_shape(dz, (double)k, xs);
    sd_bead9_shape(dz, (double)(k + 1), xn);
    for (int q = 0; q < N; q++) dx[q] = 3.0 * (xn[q] - xs[q]); /* per unit T_sw */
    if (sd_stokes_rigid_translation(st, n, xs, dx, dZ, err, errlen)) return 1;
    if (instant_alloc(I, n)) { snprintf(err, errlen, "out of memory"); return 1; }
    memcpy(I->x, xs, sizeof xs);
    for (int i = 0; i < n; i++) for (int c = 0; c < 3; c++) I->v[3 * i + c] = dx[3 * i + c] + dZ[c];
    double M[27 * 27];
    sd_stokes_matrix(st, n, xs, M);
    memcpy(I->f, I->v, sizeof xs);
    int info, one = 1, NN = N;
    dpotrf_("L", &NN, M, &NN, &info);
    if (!info) dpotrs_("L", &NN, &one, M, &NN, I->f, &NN, &info);
    if (info) { snprintf(err, errlen, "9-bead mobility matrix not positive definite (LAPACK info %d)", info); return 1; }
    instant_com(I);
    I->t = k / 3.0;
    I->alpha = NAN;
    I->height = (k == 0 ? 0.0 : k == 1 ? dz : 2.0 * dz);
    return 0;
}

/* ---- the disk: a recorder for the integrator steps of a snap ---------------------------- */
typedef struct {
    int n3, len, cap;
    double *xr, *Z, *h, *t;
    int oom;
} recorder;

static void rec_obs(void *ctx, const sd_swimmer *sw, double t, const double *vrel, const double *U)
{
    recorder *r = ctx;
    if (r->oom) return;
    if (r->len == r->cap) {
        int cap = r->cap ? 2 * r->cap : 256;
        double *a = realloc(r->xr, sizeof(double) * (size_t)cap * r->n3), *b = a ? realloc(r->Z, sizeof(double) * 3 * cap) : NULL;
        if (a) r->xr = a;
        if (b) r->Z = b;
        double *c = b ? realloc(r->h, sizeof(double) * cap) : NULL;
        if (c) r->h = c;
        double *d = c ? realloc(r->t, sizeof(double) * cap) : NULL;
        if (d) r->t = d;
        if (!d) { r->oom = 1; return; }
        r->cap = cap;
    }
    sd_swimmer_get_state(sw, r->xr + (size_t)r->len * r->n3, r->Z + 3 * r->len);
    r->h[r->len] = sd_swimmer_height(sw);
    r->t[r->len] = t;
    r->len++;
}

/* the first recorded step whose height has covered `frac` of the change from the first to the last */
static int rec_pick(const recorder *r, double frac)
{
    const double h0 = r->h[0], h1 = r->h[r->len - 1], target = h0 + frac * (h1 - h0);
    for (int k = 0; k < r->len; k++)
        if ((h1 > h0 && r->h[k] >= target) || (h1 <= h0 && r->h[k] <= target)) return k;
    return r->len - 1;
}

/* the swimmer's present state as an instant I (allocated for its beads): lab velocities, forces,
 * positions; t, alpha and the shape height as given */
static int swimmer_instant(sd_swimmer *sw, double t, double alpha, double height, instant *I, char *err, size_t errlen)
{
    double U[3];
    if (sd_swimmer_velocity(sw, I->v, U, I->f, NULL)) { snprintf(err, errlen, "disk velocities failed (energy not finite)"); return 1; }
    for (int i = 0; i < I->n; i++) for (int c = 0; c < 3; c++) I->v[3 * i + c] += U[c];
    sd_swimmer_positions(sw, I->x);
    instant_com(I);
    I->t = t;
    I->alpha = alpha;
    I->height = height;
    return 0;
}

/* the instant k of the recording into I */
static int disk_state(sd_swimmer *sw, const recorder *r, int k, double alpha, instant *I, char *err, size_t errlen)
{
    sd_swimmer_set_state(sw, r->xr + (size_t)k * r->n3, r->Z + 3 * k);
    return swimmer_instant(sw, r->t[k], alpha, r->h[k], I, err, errlen);
}

/* After alpha step k whose integration rec recorded: if it is the steepest rise (way up) or fall
 * (way down) so far, its instants replace the earlier ones. The swimmer is left as it was. */
static int disk_snap(sd_swimmer *sw, const sd_params *p, const recorder *rec, int k, double alpha, instant I[3], double *alphas,
                     double *best_up, double *best_down, double *scratch, char *err, size_t errlen)
{
    const double dh = rec->h[rec->len - 1] - rec->h[0];
    const int upleg = k <= p->swim_steps;
    if (getenv("SD_DEBUG_FLOW") && fabs(dh) > 0.01)
        fprintf(stderr, "step %d alpha %.5f: %d steps, height %.4g -> %.4g, t %.4g\n", k, alpha, rec->len, rec->h[0], rec->h[rec->len - 1],
                rec->t[rec->len - 1]);
    if (!(upleg ? dh > *best_up : -dh > *best_down)) return 0;
    /* the instants are restored from the recording; the cycle then goes on from the saved state */
    double Zs[3];
    sd_swimmer_get_state(sw, scratch, Zs);
    int rc = 0;
    if (upleg) {
        rc = disk_state(sw, rec, rec_pick(rec, p->flow_snap_start), alpha, &I[0], err, errlen) ||
             disk_state(sw, rec, rec_pick(rec, p->flow_snap_mid), alpha, &I[1], err, errlen);
        alphas[0] = alpha;
        *best_up = dh;
    } else {
        /* state 3: the dome at the first instant of the snap back, before it flattens (or, with
         * flow.state3 = "alpha_max", taken at alpha_max: only the snap back's size is kept) */
        if (p->flow_state3 == SD_STATE3_SNAP_BACK) rc = disk_state(sw, rec, 0, alpha, &I[2], err, errlen);
        alphas[1] = alpha;
        *best_down = -dh;
    }
    sd_swimmer_set_state(sw, scratch, Zs);
    return rc;
}

/* One quasi-static cycle of the framed disk; the three instants from its two snaps. */
static int disk_instants(const sd_params *p, int nthreads, sd_progress *pr, instant I[3], sd_stokes *st_out, double *alphas,
                         char *err, size_t errlen)
{
    sd_mesh *m = NULL;
    sd_model *md = NULL;
    sd_swimmer *sw = NULL;
    gsl_rng *rng = NULL;
    double *xprev = NULL, *xnew = NULL, *save_xr = NULL;
    recorder rec = {0};
    int rc = 0;
    if (sd_swim_setup(p, nthreads, &m, &md, &sw, st_out, err, errlen)) { rc = 1; goto done; }
    rng = gsl_rng_alloc(gsl_rng_mt19937);
    const int n3 = 3 * m->nv, per = 2 * p->swim_steps;
    rec.n3 = n3;
    xprev = malloc(sizeof(double) * n3); xnew = malloc(sizeof(double) * n3); save_xr = malloc(sizeof(double) * n3);
    if (!rng || !xprev || !xnew || !save_xr) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    gsl_rng_set(rng, (unsigned long)p->seed);
    sd_progress_stage(pr, "disk: one swelling cycle, recording the snaps", per);
    /* every alpha step is integrated (snap_jump ~ 0), so the steepest rise on the way up and the
     * steepest fall on the way down are the two snaps, whatever their size */
    sd_params pd = *p;
    pd.snap_jump = 1e-6;
    double best_up = 0, best_down = 0, Zc[3];
    /* the checkpoint (checkpoint.h, tag "flow"), after an alpha step: the swimmer's state, the RNG,
     * the snaps found so far and their instants (allocated now, so that they have a place) */
    for (int q = 0; q < 3 && !rc; q++)
        if (instant_alloc(&I[q], m->nv)) { snprintf(err, errlen, "out of memory"); rc = 1; }
    if (rc) goto done;
    enum { NCK = 6 + 3 * 8 };
    sd_ckpt_part ck[NCK];
    int nck = 0;
    ck[nck++] = (sd_ckpt_part){save_xr, sizeof(double) * n3};
    ck[nck++] = (sd_ckpt_part){Zc, sizeof Zc};
    ck[nck++] = (sd_ckpt_part){gsl_rng_state(rng), gsl_rng_size(rng)};
    ck[nck++] = (sd_ckpt_part){&best_up, sizeof best_up};
    ck[nck++] = (sd_ckpt_part){&best_down, sizeof best_down};
    ck[nck++] = (sd_ckpt_part){alphas, 2 * sizeof(double)};
    for (int q = 0; q < 3; q++) {
        ck[nck++] = (sd_ckpt_part){I[q].x, sizeof(double) * n3};
        ck[nck++] = (sd_ckpt_part){I[q].v, sizeof(double) * n3};
        ck[nck++] = (sd_ckpt_part){I[q].f, sizeof(double) * n3};
        ck[nck++] = (sd_ckpt_part){I[q].com, sizeof I[q].com};
        ck[nck++] = (sd_ckpt_part){I[q].vcom, sizeof I[q].vcom};
        ck[nck++] = (sd_ckpt_part){&I[q].t, sizeof I[q].t};
        ck[nck++] = (sd_ckpt_part){&I[q].alpha, sizeof I[q].alpha};
        ck[nck++] = (sd_ckpt_part){&I[q].height, sizeof I[q].height};
    }
    int k0 = 1;
    long done = sd_ckpt_resuming() ? sd_ckpt_load("flow", ck, nck) : 0;
    if (done > 0 && done < per) {
        sd_swimmer_set_state(sw, save_xr, Zc);
        k0 = (int)done + 1;
        fprintf(stderr, "%sflow: resumed from its checkpoint after %ld of %d alpha steps\n", sd_msg_prefix(), done, per);
        for (int k = 1; k < k0; k++) sd_progress_step(pr, "(checkpoint)");
    }
    double last_ck = sd_wall_time();
    for (int k = k0; k <= per && !rc; k++) {
        double alpha = sd_swim_step_alpha(p, k);
        sd_model_set_alpha(md, alpha);
        memcpy(xprev, sd_swimmer_shape(sw), sizeof(double) * n3);
        if (p->flow_state3 == SD_STATE3_ALPHA_MAX && k == p->swim_steps + 1) {
            /* state 3 at alpha_max: the dome as the first alpha step down begins */
            if (swimmer_instant(sw, 0.0, alpha, sd_swimmer_height(sw), &I[2], err, errlen)) { rc = 1; break; }
        }
        if (p->kick_every || k == 1) sd_swimmer_kick(sw, p->delta_max, rng);
        sd_relax_dyn_info inf;
        int nsnap = 0;
        rec.len = 0;
        if (sd_qs_step(sw, md, &pd, xprev, xnew, &inf, &nsnap, rec_obs, &rec, err, errlen)) { rc = 1; break; }
        if (rec.oom) { snprintf(err, errlen, "out of memory recording the snap"); rc = 1; break; }
        char what[80];
        snprintf(what, sizeof what, "alpha=%.4f height=%.3f", alpha, sd_swimmer_height(sw));
        sd_progress_step(pr, what);
        if (nsnap && rec.len >= 3 && disk_snap(sw, p, &rec, k, alpha, I, alphas, &best_up, &best_down, save_xr, err, errlen)) {
            rc = 1;
            break;
        }
        if (k < per && sd_ckpt_due(&last_ck)) {
            sd_swimmer_get_state(sw, save_xr, Zc);
            sd_ckpt_save("flow", k, ck, nck);
        }
    }
    if (!rc && !(best_up > 0 && best_down > 0))
        snprintf(err, errlen, "the disk did not %s during the cycle (alpha_max = %g): no snap to take the flow field from",
                 best_up > 0 ? "flatten" : "buckle", p->swim_alpha_max), rc = 1;
done:
    free(rec.xr); free(rec.Z); free(rec.h); free(rec.t);
    free(xprev); free(xnew); free(save_xr);
    if (rng) gsl_rng_free(rng);
    sd_swimmer_free(sw);
    sd_model_free(md);
    sd_mesh_free(m);
    return rc;
}

/* ---- analysis of one instant ---------------------------------------------------------- */
typedef struct {
    double p2, p2_prev, gamma, vcom, stokeslet, c0;
    int nzero;
    double zx[16], zz[16], ztype[16], zdist[16];
} analysis;

/* the in-plane velocity (u_x, u_z) at (x, 0, z) */
static void uxz(const sd_stokes *st, const instant *I, double x, double z, double *o)
{
    double p[3] = {x, 0, z}, u[3];
    sd_stokes_flow(st, I->n, I->x, I->f, 1, p, u);
    o[0] = u[0]; o[1] = u[2];
}

/* zeros of (u_x, u_z) on the grid, refined by Newton's method and classified by the Jacobian:
 * 1 saddle (a stagnation point), 2 vortex centre (complex eigenvalues), 3 node */
static void find_zeros(const sd_stokes *st, const instant *I, int ng, const double *gx, const double *gz, const double *U, analysis *A)
{
    const double hgrid = gx[1] - gx[0], fd = 1e-3 * hgrid;
    A->nzero = 0;
    for (int j = 0; j + 1 < ng; j++)
        for (int i = 0; i + 1 < ng; i++) {
            int cc[4] = {j * ng + i, j * ng + i + 1, (j + 1) * ng + i, (j + 1) * ng + i + 1};
            double mnx = INFINITY, mxx = -INFINITY, mnz = INFINITY, mxz = -INFINITY;
            for (int q = 0; q < 4; q++) {
                mnx = fmin(mnx, U[3 * cc[q]]); mxx = fmax(mxx, U[3 * cc[q]]);
                mnz = fmin(mnz, U[3 * cc[q] + 2]); mxz = fmax(mxz, U[3 * cc[q] + 2]);
            }
            if (!(mnx <= 0 && mxx >= 0 && mnz <= 0 && mxz >= 0)) continue;
            double x = gx[i] + 0.5 * hgrid, z = gz[j] + 0.5 * hgrid, J[4], o[2];
            int ok = 0;
            for (int it = 0; it < 30; it++) {
                double a[2], b[2];
                uxz(st, I, x, z, o);
                uxz(st, I, x + fd, z, a); uxz(st, I, x - fd, z, b);
                J[0] = (a[0] - b[0]) / (2 * fd); J[2] = (a[1] - b[1]) / (2 * fd);
                uxz(st, I, x, z + fd, a); uxz(st, I, x, z - fd, b);
                J[1] = (a[0] - b[0]) / (2 * fd); J[3] = (a[1] - b[1]) / (2 * fd);
                double det = J[0] * J[3] - J[1] * J[2];
                if (det == 0) break;
                double dx = (J[3] * o[0] - J[1] * o[1]) / det, dz = (-J[2] * o[0] + J[0] * o[1]) / det;
                x -= dx; z -= dz;
                if (fabs(dx) + fabs(dz) < 1e-10) { ok = 1; break; }
            }
            if (!ok || fabs(x - (gx[i] + 0.5 * hgrid)) > 1.5 * hgrid || fabs(z - (gz[j] + 0.5 * hgrid)) > 1.5 * hgrid) continue;
            /* outside the beads (a zero inside the bead layer is not a feature of the flow around the body) */
            double dmin = INFINITY;
            for (int b = 0; b < I->n; b++) {
                double ddx = x - I->x[3 * b], ddy = I->x[3 * b + 1], ddz = z - I->x[3 * b + 2];
                dmin = fmin(dmin, sqrt(ddx * ddx + ddy * ddy + ddz * ddz));
            }
            if (dmin < 2 * st->a) continue;
            int dup = 0;
            for (int q = 0; q < A->nzero; q++) if (hypot(A->zx[q] - x, A->zz[q] - z) < 0.5 * hgrid) dup = 1;
            if (dup || A->nzero == 16) continue;
            double det = J[0] * J[3] - J[1] * J[2], tr = J[0] + J[3];
            A->zx[A->nzero] = x; A->zz[A->nzero] = z; A->zdist[A->nzero] = dmin;
            A->ztype[A->nzero] = det < 0 ? 1 : (tr * tr - 4 * det < 0 ? 2 : 3);
            A->nzero++;
        }
}

/* streamlines stop inside a bead of the swimmer: (x, z) relative to the CoM, in the plane y = 0 */
typedef struct { const instant *I; double a; } bead_ctx;
static int in_bead(void *ctx, double x, double z)
{
    const bead_ctx *b = ctx;
    const double X = x + b->I->com[0], Z = z + b->I->com[2];
    for (int k = 0; k < b->I->n; k++) {
        const double dx = X - b->I->x[3 * k], dy = b->I->x[3 * k + 1], dz = Z - b->I->x[3 * k + 2];
        if (dx * dx + dy * dy + dz * dz < b->a * b->a) return 1;
    }
    return 0;
}

/* rms of z - <z>(r) over the shape height, bins of width dr in r (0: axisymmetric) */
static double asymmetry(const instant *I, double dr)
{
    const int nb = (int)(2.0 / dr) + 2;
    double *sz = calloc(nb, sizeof(double)), *sn = calloc(nb, sizeof(double));
    if (!sz || !sn) { free(sz); free(sn); return NAN; }
    double zmin = INFINITY, zmax = -INFINITY;
    for (int k = 0; k < I->n; k++) {
        const double r = hypot(I->x[3 * k] - I->com[0], I->x[3 * k + 1] - I->com[1]);
        int b = (int)(r / dr);
        if (b >= nb) b = nb - 1;
        sz[b] += I->x[3 * k + 2]; sn[b] += 1;
        zmin = fmin(zmin, I->x[3 * k + 2]); zmax = fmax(zmax, I->x[3 * k + 2]);
    }
    double ss = 0;
    for (int k = 0; k < I->n; k++) {
        const double r = hypot(I->x[3 * k] - I->com[0], I->x[3 * k + 1] - I->com[1]);
        int b = (int)(r / dr);
        if (b >= nb) b = nb - 1;
        const double d = I->x[3 * k + 2] - sz[b] / sn[b];
        ss += d * d;
    }
    free(sz); free(sn);
    return zmax > zmin ? sqrt(ss / I->n) / (zmax - zmin) : 0.0;
}

/* the series group/name (a failed earlier write, rc != 0, is passed through) */
static int put(sd_h5 *h, int rc, const char *group, const char *name, const double *v, size_t n, const char *units, const char *desc)
{
    char d[160];
    snprintf(d, sizeof d, "%s/%s", group, name);
    return rc || sd_h5_series(h, d, v, n, units, desc);
}

/* The evenly spaced streamlines of the in-plane field (u_x, u_z on the ng x ng grid of half
 * width L about the CoM) into stream_<who>_<phase>; a the bead radius (lines stop in a bead).
 * Returns 0, or non-zero (message in err). */
static int write_streamlines(sd_h5 *h, const char *who, int ph, const instant *I, double a, int ng, double L, const double *cux, const double *cuz,
                             char *err, size_t errlen)
{
    bead_ctx bc = {I, a};
    sd_stream_field F = {ng, -L, -L, 2 * L / (ng - 1), cux, cuz, in_bead, &bc};
    sd_lines SL;
    if (sd_stream_lines(&F, 2 * L / 30, 0, &SL)) { snprintf(err, errlen, "out of memory (streamlines)"); return 1; }
    /* the first point of every line is written twice: a plot breaks the line at the change of
     * the line number and drops that row (gnuplot draws no line through an undefined point) */
    const size_t m = (size_t)SL.npts + SL.nlines;
    double *lx = malloc(sizeof(double) * (m + 1)), *lz = malloc(sizeof(double) * (m + 1)), *ln = malloc(sizeof(double) * (m + 1));
    if (!lx || !lz || !ln) { free(lx); free(lz); free(ln); sd_lines_free(&SL); snprintf(err, errlen, "out of memory"); return 1; }
    size_t q = 0;
    for (int k = 0; k < SL.nlines; k++) {
        lx[q] = SL.x[SL.start[k]]; lz[q] = SL.z[SL.start[k]]; ln[q] = k; q++;
        for (int p = SL.start[k]; p < SL.start[k] + SL.len[k]; p++) { lx[q] = SL.x[p]; lz[q] = SL.z[p]; ln[q] = k; q++; }
    }
    char gs[96];
    snprintf(gs, sizeof gs, "stream_%s_%s", who, phase_tag[ph]);
    int rc = put(h, 0, gs, "x", lx, q, "R", "x - x_CoM of the streamline points (plane y = 0); the first point of each line twice");
    rc = put(h, rc, gs, "z", lz, q, "R", "z - z_CoM of the streamline points");
    rc = put(h, rc, gs, "line", ln, q, "1", "the streamline the point belongs to (0, 1, ...)");
    if (!rc && (sd_h5_attr_int(h, gs, "lines", SL.nlines) || sd_h5_attr_double(h, gs, "separation", 2 * L / 30))) rc = 1;
    free(ln);
    free(lx); free(lz); sd_lines_free(&SL);
    if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
    return rc;
}

static int write_instant(sd_h5 *h, const sd_params *p, const sd_stokes *st, const char *who, int ph, const instant *I, double ybead,
                         analysis *A, char *err, size_t errlen)
{
    const int ng = p->flow_grid, np = ng * ng;
    const double L = p->flow_half_width;
    double *gx = malloc(sizeof(double) * ng), *gz = malloc(sizeof(double) * ng), *pts = malloc(sizeof(double) * 3 * np),
           *u = malloc(sizeof(double) * 3 * np), *col = malloc(sizeof(double) * 6 * np);
    int rc = 0;
    if (!gx || !gz || !pts || !u || !col) { snprintf(err, errlen, "out of memory"); rc = 1; goto out; }
    for (int i = 0; i < ng; i++) { gx[i] = I->com[0] - L + 2 * L * i / (ng - 1); gz[i] = I->com[2] - L + 2 * L * i / (ng - 1); }
    for (int j = 0; j < ng; j++)
        for (int i = 0; i < ng; i++) { double *q = pts + 3 * (j * ng + i); q[0] = gx[i]; q[1] = 0; q[2] = gz[j]; }
    sd_stokes_flow(st, I->n, I->x, I->f, np, pts, u);
    for (int k = 0; k < 3 * np; k++)
        if (!isfinite(u[k])) { snprintf(err, errlen, "%s phase %s: non-finite flow velocity", who, phase_tag[ph]); rc = 1; goto out; }
    /* columns: x, z (relative to the CoM), u_x, u_z, |u| (3D), grid row */
    double *cx = col, *cz = col + np, *cux = col + 2 * np, *cuz = col + 3 * np, *cs = col + 4 * np;
    for (int k = 0; k < np; k++) {
        cx[k] = pts[3 * k] - I->com[0]; cz[k] = pts[3 * k + 2] - I->com[2];
        cux[k] = u[3 * k]; cuz[k] = u[3 * k + 2];
        cs[k] = sqrt(u[3 * k] * u[3 * k] + u[3 * k + 1] * u[3 * k + 1] + u[3 * k + 2] * u[3 * k + 2]);
    }
    char g[96];
    const char *vu = !strcmp(who, "disk") ? "k_out / eta" : "R / T_sw";
    snprintf(g, sizeof g, "flow_%s_%s", who, phase_tag[ph]);
    struct { const char *n; const double *v; const char *u, *d; } S[] = {
        {"x", cx, "R", "x - x_CoM of the grid point (plane y = 0), row-major with z the slow index"},
        {"z", cz, "R", "z - z_CoM of the grid point"},
        {"u_x", cux, vu, "fluid velocity, x component (lab frame: fluid at rest at infinity)"},
        {"u_z", cuz, vu, "fluid velocity, z component"},
        {"speed", cs, vu, "|u| (all three components)"},
    };
    for (size_t q = 0; q < 5 && !rc; q++) {
        rc = put(h, rc, g, S[q].n, S[q].v, np, S[q].u, S[q].d);
    }
    /* evenly spaced streamlines of the in-plane field */
    if (!rc && write_streamlines(h, who, ph, I, st->a, ng, L, cux, cuz, err, errlen)) { rc = 1; goto out; }
    if (!rc && (sd_h5_attr_int(h, g, "grid_points_per_side", ng) || sd_h5_attr_double(h, g, "instant", I->t) ||
                (isfinite(I->alpha) && sd_h5_attr_double(h, g, "alpha", I->alpha)) || sd_h5_attr_double(h, g, "shape_height", I->height)))
        rc = 1;
    /* the swimmer's cross-section: beads within ybead of the plane */
    if (!rc) {
        int nb = 0;
        for (int b = 0; b < I->n; b++) if (fabs(I->x[3 * b + 1]) <= ybead) nb++;
        double *bx = malloc(sizeof(double) * (nb + 1)), *bz = malloc(sizeof(double) * (nb + 1));
        if (!bx || !bz) { free(bx); free(bz); snprintf(err, errlen, "out of memory"); rc = 1; goto out; }
        nb = 0;
        for (int b = 0; b < I->n; b++)
            if (fabs(I->x[3 * b + 1]) <= ybead) { bx[nb] = I->x[3 * b] - I->com[0]; bz[nb] = I->x[3 * b + 2] - I->com[2]; nb++; }
        snprintf(g, sizeof g, "beads_%s_%s", who, phase_tag[ph]);
        rc = put(h, rc, g, "x", bx, nb, "R", "x - x_CoM of the beads within the cross-section |y| <= y_cut");
        rc = put(h, rc, g, "z", bz, nb, "R", "z - z_CoM of those beads");
        if (!rc && sd_h5_attr_double(h, g, "y_cut", ybead)) rc = 1;
        free(bx); free(bz);
    }
    if (rc) { snprintf(err, errlen, "%s", sd_h5_error(h)); goto out; }
    /* far field */
    const int nr = p->n_r_far;
    double *p2r = malloc(sizeof(double) * nr), *skr = malloc(sizeof(double) * nr), *c0r = malloc(sizeof(double) * nr);
    double fsum = 0;
    for (int b = 0; b < 3 * I->n; b++) fsum += fabs(I->f[b]);
    for (int k = 0; k < nr; k++) {
        double c[3], r = p->flow_r_far[k];
        sd_stokes_legendre(st, I->n, I->x, I->f, I->com, r, c);
        p2r[k] = r * r * c[2];
        skr[k] = 4 * M_PI * r * fabs(c[1]) / fsum; /* Stokeslet strength 4 pi eta r c_1 over sum |f_i| */
        c0r[k] = r * r * c[0];
    }
    A->p2 = p2r[nr - 1];
    A->p2_prev = nr > 1 ? p2r[nr - 2] : NAN;
    A->stokeslet = skr[nr - 1];
    A->c0 = c0r[nr - 1];
    A->vcom = sqrt(I->vcom[0] * I->vcom[0] + I->vcom[1] * I->vcom[1] + I->vcom[2] * I->vcom[2]);
    A->gamma = 2 * A->p2 / (3 * A->vcom); /* R = 1 */
    snprintf(g, sizeof g, "farfield_%s_%s", who, phase_tag[ph]);
    const char *pu = !strcmp(who, "disk") ? "k_out R^2 / eta" : "R^3 / T_sw";
    rc = put(h, 0, g, "r", p->flow_r_far, nr, "R", "radius of the sphere about the CoM");
    rc = put(h, rc, g, "p2", p2r, nr, pu, "r^2 c_2(r): the dipole coefficient p2 as seen at radius r");
    rc = put(h, rc, g, "stokeslet", skr, nr, "1", "4 pi eta r |c_1(r)| / sum_i |f_i|: the Stokeslet strength seen at r, relative to the forces");
    rc = put(h, rc, g, "source", c0r, nr, pu, "r^2 c_0(r) (zero for an incompressible flow without sources)");
    free(p2r); free(skr); free(c0r);
    if (rc) { snprintf(err, errlen, "%s", sd_h5_error(h)); goto out; }
    find_zeros(st, I, ng, gx, gz, u, A);
    {   /* always written (possibly empty), so the exports of every instant exist */
        double zx[16], zz[16];
        for (int q = 0; q < A->nzero; q++) { zx[q] = A->zx[q] - I->com[0]; zz[q] = A->zz[q] - I->com[2]; }
        snprintf(g, sizeof g, "zeros_%s_%s", who, phase_tag[ph]);
        rc = put(h, 0, g, "x", zx, A->nzero, "R", "x - x_CoM of a zero of the in-plane velocity");
        rc = put(h, rc, g, "z", zz, A->nzero, "R", "z - z_CoM of the zero");
        rc = put(h, rc, g, "type", A->ztype, A->nzero, "1", "1 saddle (stagnation point), 2 vortex centre, 3 node");
        rc = put(h, rc, g, "bead_distance", A->zdist, A->nzero, "R", "distance to the nearest bead centre");
        if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
        for (int q = 0; q < A->nzero; q++) { A->zx[q] = zx[q]; A->zz[q] = zz[q]; }
    }
out:
    free(gx); free(gz); free(pts); free(u); free(col);
    return rc;
}

sd_status sd_task_flow(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen)
{
    const sd_params *p = &s->p;
    instant B[3], D[3];
    memset(B, 0, sizeof B); memset(D, 0, sizeof D);
    int rc = 0;
    sd_stokes sb = {p->b9_a, 1.0, p->mobility ? SD_MOB_PAPER : SD_MOB_RPY, nthreads}, sdk;
    for (int k = 0; k < 3 && !rc; k++) rc = bead9_instant(&sb, p->b9_dz, k, &B[k], err, errlen);
    double alphas[2] = {NAN, NAN};
    if (!rc) rc = disk_instants(p, nthreads, pr, D, &sdk, alphas, err, errlen);
    if (rc) goto done;
    sd_progress_stage(pr, "flow fields and far fields", 6);
    for (int w = 0; w < 2 && !rc; w++)
        for (int k = 0; k < 3 && !rc; k++) {
            const char *who = w ? "disk" : "bead9";
            const instant *I = w ? &D[k] : &B[k];
            const sd_stokes *st = w ? &sdk : &sb;
            analysis A;
            /* the 9-bead's cross-section holds the beads on the x axis; the disk's the beads within half a spacing */
            double ycut = w ? 0.5 * 2 * M_PI / p->n_B : 1e-9;
            if (write_instant(h, p, st, who, k, I, ycut, &A, err, errlen)) { rc = 1; break; }
            char name[64], desc[200];
            double F[3] = {0, 0, 0}, fs = 0;
            for (int b = 0; b < I->n; b++) for (int c = 0; c < 3; c++) { F[c] += I->f[3 * b + c]; fs += fabs(I->f[3 * b + c]); }
            struct { const char *suffix; double v; const char *u, *d; } R[] = {
                {"", A.gamma, "1", "gamma = 2 p2 / (3 R^2 |v_CoM|) at the start of the phase (pushers > 0)"},
                {"_p2", A.p2, w ? "k_out R^2 / eta" : "R^3 / T_sw", "dipole coefficient of u_r (P2, 1/r^2) at the largest radius"},
                {"_p2_change", fabs(A.p2 - A.p2_prev) / fabs(A.p2), "1", "relative change of r^2 c_2 between the two largest radii (not written where p2 vanishes: |gamma| < 1e-12)"},
                {"_vcom", I->vcom[2], w ? "k_out / eta" : "R / T_sw", "z velocity of the centre of mass"},
                {"_stokeslet", A.stokeslet, "1", "Stokeslet strength 4 pi eta r |c_1| at the largest radius over sum |f_i| (0 for a force-free swimmer)"},
                {"_force_total", sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]) / fs, "1", "|sum f_i| / sum |f_i|"},
                {"_zeros", A.nzero, "1", "zeros of the in-plane velocity found in the plane y = 0 (outside the beads)"},
                {"_asymmetry", w ? asymmetry(I, 2 * M_PI / p->n_B) : 0.0, "1",
                 "disk: rms of z - <z>(r) over the shape height (bins of one rim spacing; 0 = axisymmetric); 9-bead: not computed, written as 0"},
                {"_height", I->height, "R", "shape height at the instant"},
            };
            for (size_t q = 0; q < sizeof R / sizeof R[0] && !rc; q++) {
                /* a relative change of a dipole that vanishes (the flat 9-bead state: p2 = 0 to rounding)
                 * is rounding over rounding: not written */
                if (q == 2 && !(fabs(A.gamma) > 1e-12)) continue;
                /* gamma_<who>_<phase> (the table's key), the rest <who>_<phase>_<what> */
                if (q == 0) snprintf(name, sizeof name, "gamma_%s_%s", who, phase_tag[k]);
                else snprintf(name, sizeof name, "%s_%s%s", who, phase_tag[k], R[q].suffix);
                if (sd_h5_result(h, name, R[q].v, R[q].u, R[q].d)) rc = 1;
            }
            /* the stagnation point on the axis (a saddle with |x| small), nearest to the CoM */
            int best = -1;
            for (int q = 0; q < A.nzero; q++)
                if (A.ztype[q] == 1 && fabs(A.zx[q]) < 0.05 && (best < 0 || fabs(A.zz[q]) < fabs(A.zz[best]))) best = q;
            snprintf(name, sizeof name, "%s_%s_stagnation_z", who, phase_tag[k]);
            if (!rc && best >= 0 && sd_h5_result(h, name, A.zz[best], "R", "z - z_CoM of the stagnation point on the axis (nearest the CoM)")) rc = 1;
            int vort = -1;
            for (int q = 0; q < A.nzero; q++) if (A.ztype[q] == 2 && A.zx[q] > 0 && (vort < 0 || A.zz[q] < A.zz[vort])) vort = q;
            if (!rc && vort >= 0) {
                snprintf(name, sizeof name, "%s_%s_vortex_x", who, phase_tag[k]);
                rc = sd_h5_result(h, name, A.zx[vort], "R", "x - x_CoM of the lowest vortex centre at x > 0 (the vortex ring's cross-section)");
                snprintf(name, sizeof name, "%s_%s_vortex_z", who, phase_tag[k]);
                if (!rc) rc = sd_h5_result(h, name, A.zz[vort], "R", "z - z_CoM of that vortex centre");
            }
            if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
            snprintf(desc, sizeof desc, "%s phase %s", who, phase_tag[k]);
            sd_progress_step(pr, desc);
        }
    if (!rc) rc = sd_h5_result(h, "disk_alpha_snap_up", alphas[0], "1", "alpha of the disk's snap into the dome (states 1, 2)") ||
                  sd_h5_result(h, "disk_alpha_snap_down", alphas[1], "1", "alpha of the disk's snap back to flat (state 3)");
    if (rc && !err[0]) snprintf(err, errlen, "%s", sd_h5_error(h));
done:
    for (int k = 0; k < 3; k++) { instant_free(&B[k]); instant_free(&D[k]); }
    return rc ? SD_ERROR : SD_OK;
}
