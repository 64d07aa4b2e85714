/* The swim task with swim.integrator = "brownian": one Brownian trajectory of the framed disk at the
 * fixed swelling fluid.alpha and temperature fluid.kT (src/fluid/brownian.h: generalised coordinates, the
 * exact constrained mobility, hydrodynamic or free-draining, a linearly implicit step).
 *
 * The trajectory starts from the flat equilibrium at fluid.alpha (Newton, the frame held) and runs
 * for fluid.duration, or until it escapes with fluid.stop_at_escape: a first-passage run. Escaped is
 * a shape height above fluid.escape_dz (fluid.escape = "height"), or past the saddle towards the
 * dome (fluid.escape = "saddle": the band's states at fluid.alpha by kramers.h, whose Kramers-Langer
 * rate the run then gives beside its first-passage time). With fluid.alpha_rate > 0 alpha rises from
 * fluid.alpha at that rate (a swelling sweep under noise; each step taken at the alpha of its start),
 * and alpha_escape is where the disk snapped. The seed is relax.seed. Output: brownian/ (t, z_com,
 * dz, the frame's z and the energy every fluid.sample_dt), the lowest modes of the start and their
 * sampled variances against k_BT / lambda (equipartition), and results.
 *
 * With fluid.trajectories = N > 0 the run is an ensemble: the set-up (the flat state, its modes, the
 * band's states) is made once and N independent trajectories run from it on the run's threads, one
 * trajectory per thread at a time, each with its own model, swimmer and noise (trajectory k, 1..N,
 * seeded relax.seed + k: the single run with that seed, step for step, whatever the thread count).
 * Output: trajectories/ (one row per trajectory), brownian_modes/ (the start's) and the set's results
 * (the mean first passage and its standard error, the counts). With fluid.carry and fluid.carry_join
 * > 0 the carries follow the noisy phases: a reference (the earliest escape to +z) carried alone at
 * swim.snap_tol / 100, then the others, each taking the rest of its cycle from the reference where
 * its shape meets the reference's (carry()).
 */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branch.h"
#include "brownian.h"
#include "kramers.h"
#include "mesh.h"
#include "swim.h"
#include "swim_cont.h"
#include "swim_shared.h"
#include "progress.h"

enum { B_T, B_ZCOM, B_DZ, B_ZF, B_E, B_NCOL };
static const char *const b_name[B_NCOL] = {"t", "z_com", "dz", "frame_z", "energy"};
static const char *const b_unit[B_NCOL] = {"eta R / k_out", "R", "R", "R", "k_out R^2"};
static const char *const b_desc[B_NCOL] = {"time since the start", "z of the centre of mass (mean bead position), relative to the start",
                                           "shape height max z - min z", "the frame's displacement Z_z", "the elastic and attraction energy"};

/* The escape past the saddle (fluid.escape = "saddle"): the band's states at alpha (kramers.h) and
 * the coordinate s(x) = (x - x_f).(x_u - x_f) / |x_u - x_f|^2, 0 at the flat state, 1 at the saddle
 * and s_d at the dome; escaped when s > (1 + s_d) / 2, halfway on to the dome. */
typedef struct {
    sd_kl *kl;
    sd_kl_point pt;
    double *X;           /* the flat state, the saddle, the dome (3 x 3 nv) */
    double norm, thr;    /* |x_u - x_f|^2 and the threshold on s */
    int n3;
} escape_t;

static int escape_init(escape_t *es, const sd_swim_env *env, double alpha, char *err, size_t errlen)
{
    const int n3 = es->n3 = 3 * env->m->nv;
    char e[512] = "";
    const sd_kl_input in = sd_swim_kl_input(env);
    es->kl = sd_kl_create(&in, err, errlen);
    if (!es->kl) return 1;
    es->X = malloc(sizeof(double) * 3 * (size_t)n3);
    if (!es->X) { snprintf(err, errlen, "out of memory"); return 1; }
    if (sd_kl_at(es->kl, alpha, &es->pt, es->X, e, sizeof e)) { snprintf(err, errlen, "the saddle at fluid.alpha = %g: %s", alpha, e); return 1; }
    double uu = 0, ud = 0;
    for (int q = 0; q < n3; q++) { const double u = es->X[n3 + q] - es->X[q]; uu += u * u; ud += u * (es->X[2 * n3 + q] - es->X[q]); }
    es->norm = uu;
    es->thr = 0.5 * (1.0 + ud / uu);
    sd_model_set_alpha(env->md, alpha);
    return 0;
}

static int escape_passed(const escape_t *es, const double *xr)
{
    const int n3 = es->n3;
    double su = 0;
    for (int q = 0; q < n3; q++) su += (xr[q] - es->X[q]) * (es->X[n3 + q] - es->X[q]);
    return su / es->norm > es->thr;
}

/* The escape in a sweep (fluid.escape = "saddle", fluid.alpha_rate > 0): the band's states (flat,
 * saddle, dome) at G alphas at the centres of G equal parts of (alpha_c3,f, alpha_c,f), linearly
 * interpolated at the current alpha (clamped to the outer two beyond them), and the coordinate
 * p(x) = (x - x_f).(x_d - x_f) / |x_d - x_f|^2 along the line from the flat state to the dome, 0 at
 * the flat state, p_s at the saddle and 1 at the dome; escaped when p > (p_s + 1) / 2, halfway
 * from the saddle on to the dome. This surface is defined across the whole band (at alpha_c,f the
 * saddle meets the flat state and it is halfway to the dome; at the fold the saddle meets the dome);
 * past alpha_c,f there is no saddle and the height counts (fluid.escape_dz). */
typedef struct {
    int G, n3;
    double afold, acf, *alpha, *X; /* X: G x 3 x n3 */
} sweep_band;

static int sweep_band_init(sweep_band *sb, const sd_swim_env *env, int G, char *err, size_t errlen)
{
    const int n3 = sb->n3 = 3 * env->m->nv;
    const sd_kl_input in = sd_swim_kl_input(env);
    sd_kl *kl = sd_kl_create(&in, err, errlen);
    if (!kl) return 1;
    sb->G = G;
    sb->afold = sd_kl_alpha_fold(kl); sb->acf = sd_kl_alpha_cf(kl);
    sb->alpha = malloc(sizeof(double) * (size_t)G);
    sb->X = malloc(sizeof(double) * 3 * (size_t)n3 * (size_t)G);
    int rc = 0;
    if (!sb->alpha || !sb->X) { snprintf(err, errlen, "out of memory"); rc = 1; }
    if (!rc && !(sb->acf > sb->afold)) { snprintf(err, errlen, "fluid.escape = \"saddle\" in a sweep: the scene's disk has no band (alpha_c3,f %.6g, alpha_c,f %.6g)", sb->afold, sb->acf); rc = 1; }
    for (int g = 0; g < G && !rc; g++) {
        sd_kl_point pt;
        char e[512] = "";
        sb->alpha[g] = sb->afold + (sb->acf - sb->afold) * (g + 0.5) / G;
        if (sd_kl_at(kl, sb->alpha[g], &pt, sb->X + (size_t)g * 3 * n3, e, sizeof e)) {
            snprintf(err, errlen, "the band's states at alpha = %.8g (fluid.escape = \"saddle\" in a sweep): %s", sb->alpha[g], e); rc = 1;
        }
    }
    sd_kl_free(kl);
    sd_model_set_alpha(env->md, env->p->fluid_alpha);
    return rc;
}

static int sweep_passed(const sweep_band *sb, double alpha, const double *xr)
{
    const int n3 = sb->n3, G = sb->G;
    int g = 0;
    while (g < G - 2 && alpha > sb->alpha[g + 1]) g++;
    const double w = G > 1 ? (alpha - sb->alpha[g]) / (sb->alpha[g + 1] - sb->alpha[g]) : 0.0, w1 = G > 1 ? fmin(1.0, fmax(0.0, w)) : 0.0;
    const double *A = sb->X + (size_t)g * 3 * n3, *B = G > 1 ? A + 3 * (size_t)n3 : A;
    double dd = 0, sd = 0, xd = 0;
    for (int q = 0; q < n3; q++) {
        const double f = (1 - w1) * A[q] + w1 * B[q], sa = (1 - w1) * A[n3 + q] + w1 * B[n3 + q], d = (1 - w1) * A[2 * n3 + q] + w1 * B[2 * n3 + q] - f;
        dd += d * d; sd += (sa - f) * d; xd += (xr[q] - f) * d;
    }
    return xd / dd > 0.5 * (sd / dd + 1.0);
}

/* the linear swelling cycle of a sweep: alpha = 1 + r t up to alpha_max at T / 2, down to 1 at T */
typedef struct { double r, amax, T; } sweep_law;

static double sweep_alpha(double t, const void *ctx)
{
    const sweep_law *L = ctx;
    if (t <= 0.5 * L->T) return 1.0 + L->r * t;
    if (t <= L->T) return L->amax - L->r * (t - 0.5 * L->T);
    return 1.0;
}

enum { NM = 10 };

/* what every trajectory shares: the scene, the start (the flat state at fluid.alpha) and its lowest
 * modes, the escape past the saddle (NULL: by height) */
typedef struct {
    const sd_params *p;
    const sd_mesh *m;
    const double *x, *vec, *lam;
    int nm;
    const escape_t *es;
    const sweep_band *sb; /* the escape in a sweep past the band's saddles (NULL: by height) */
    const double *div;    /* fluid.drift_hold: div M_q at the start (NULL: each trajectory computes it) */
    double wall_start, wall_band, wall_div; /* the set-up's wall times: the start and its modes, the band's states, the divergence */
    int defer;            /* fluid.carry_join > 0 in an ensemble: the trajectories' carries after the reference's */
} bd_setup;

/* one trajectory's outcome */
typedef struct {
    double t_escape, a_escape, z_escape, duration, dzmax, dzcom, var[NM], wall, drift_max;
    long refreshes;
    /* fluid.carry: alpha at the height event (fluid.escape_dz passed; NAN: never), the net per cycle
     * (carry()), where the height fell below fluid.escape_dz after alpha_max (NAN: never), the height
     * at the end, the BDF steps and the carry's wall time */
    double a_height, net, a_down, dz_end, carry_steps, carry_wall;
    int carried;
    double frame_z, frame_z_swim; /* the frame's z at the end of the noisy phase, and its part without the thermal force's (sd_bd_swim_displacement) */
    /* fluid.carry_join > 0 in an ensemble: the carry deferred until the reference's is done: its start
     * (the shape and the frame, 3 nv + 3), alpha, height event and noisy part; where it joined the
     * reference (t / T; NAN: carried alone to the end) */
    double *x_carry, a_from, a_height_noisy, pre, t_join;
    int is_ref; /* the reference carry */
} bd_traj;

/* fluid.carry_join: the reference carry's tolerance, REF_TOL swim.snap_tol (its tail is every joined
 * trajectory's: its error is theirs in common, so it is held well below the own parts' errors) */
enum { REF_TOL_INV = 100 };
#define REF_TOL (1.0 / REF_TOL_INV)

/* fluid.carry_join: the reference carry, every BDF step's time, shape (relative to the frame) and
 * the centre of mass's z, and the step indices of its height and snap-down events (-1: none) */
typedef struct {
    int n, ncap, k_height, k_down, n3;
    double *t, *x, *comz, a_height, a_down, dz_end;
} carry_ref;

static int ref_push(carry_ref *R, double t, const double *x, double comz)
{
    if (R->n == R->ncap) {
        const int nc = R->ncap ? 2 * R->ncap : 1024;
        double *a = realloc(R->t, sizeof(double) * (size_t)nc), *b = a ? realloc(R->comz, sizeof(double) * (size_t)nc) : NULL;
        if (a) R->t = a;
        if (b) R->comz = b;
        double *c = b ? realloc(R->x, sizeof(double) * (size_t)nc * (size_t)R->n3) : NULL;
        if (!c) return 1;
        R->x = c; R->ncap = nc;
    }
    R->t[R->n] = t; R->comz[R->n] = comz;
    memcpy(R->x + (size_t)R->n * R->n3, x, sizeof(double) * (size_t)R->n3);
    R->n++;
    return 0;
}

/* max |x - x_ref(t)| over the coordinates, x_ref linear between the reference's steps k - 1 and k
 * (t_{k-1} <= t <= t_k) */
static double ref_distance(const carry_ref *R, int k, double t, const double *x)
{
    const double *b = R->x + (size_t)k * R->n3;
    double d = 0;
    if (k == 0 || t >= R->t[k]) { for (int q = 0; q < R->n3; q++) d = fmax(d, fabs(x[q] - b[q])); return d; }
    const double *a = b - R->n3, w = (t - R->t[k - 1]) / (R->t[k] - R->t[k - 1]);
    for (int q = 0; q < R->n3; q++) d = fmax(d, fabs(x[q] - ((1 - w) * a[q] + w * b[q])));
    return d;
}

/* the brownian/ columns of a single run (n rows, ncap allocated) */
typedef struct { double *col[B_NCOL]; int n, ncap; } bd_series;

/* fluid.carry: the escaped state of swimmer sw (model md) carried on without noise through the rest
 * of the sweep's swelling cycle (sweep_law, period T = 2 (alpha_max - 1) / fluid.alpha_rate) by the
 * dynamic protocol's BDF (tolerance swim.snap_tol), from the escape's alpha a_esc on the way up to
 * alpha = 1 at t = T: the dome phase and the snap down, whose barriers are many k_BT, deterministic.
 * The net per cycle is pre + z_com(T) - z_com(escape), pre the noisy phase's part: the frame's
 * displacement less the thermal force's (sd_bd_swim_displacement: the same mean, without the
 * frame's free diffusion) plus the change of the shape's own mean z (relative to the frame) from
 * the start to the escape. a_height: the height event in the noisy phase (NAN: not yet).
 * rec (NULL: none): every step recorded, the reference of fluid.carry_join. ref (NULL: none): the
 * reference; once the shape comes within 100 fluid.carry_join of the reference's (interpolated
 * between its steps) the steps land on the reference's step times, and where the shape is within
 * fluid.carry_join of the reference's there the trajectory joins it: the rest of its cycle is the
 * reference's (the same deterministic dynamics from the same shape at the same time, the frame
 * translated), its net the own part so far plus the reference's centre-of-mass change from there
 * on, its events the reference's after the join (T->t_join: the join's t / T). Returns SD_OK, or
 * the failure's code. */
static sd_status carry(const bd_setup *S, sd_model *md, sd_swimmer *sw, double a_esc, double a_height, double pre, carry_ref *rec, const carry_ref *ref,
                       bd_traj *T, char *err, size_t errlen)
{
    const sd_params *p = S->p;
    const sd_mesh *m = S->m;
    const double w0 = omp_get_wtime(), r = p->fluid_alpha_rate;
    const sweep_law L = {r, p->swim_alpha_max, 2.0 * (p->swim_alpha_max - 1.0) / r};
    double com0[3], com[3], t = (a_esc - 1.0) / r, hs = 0;
    char e[512] = "";
    sd_swimmer_com(sw, com0);
    sd_bdf *bdf = sd_bdf_create(sw, sweep_alpha, &L, t, rec ? REF_TOL * p->snap_tol : p->snap_tol, e, sizeof e);
    if (!bdf) { snprintf(err, errlen, "the carry's integrator: %s", e); return SD_ERROR; }
    double a_down = NAN;
    sd_status rc = SD_OK;
    int close = 0, kj = -1, k = 0; /* (ref: near it; the step it joined at; the reference's first step at or after t) */
    const double join = p->fluid_carry_join;
    T->t_join = NAN;
    if (rec) {
        rec->k_height = rec->k_down = -1;
        sd_swimmer_com(sw, com);
        if (ref_push(rec, t, sd_swimmer_shape(sw), com[2])) { sd_bdf_free(bdf); snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    }
    /* (to the turning point, then to the end: no BDF step across the kink of alpha(t)) */
    const double tg[2] = {0.5 * L.T, L.T};
    for (int g = 0; g < 2 && !rc && kj < 0; g++)
        while (t < tg[g]) {
            double to = tg[g];
            if (ref && close) {
                while (k < ref->n && ref->t[k] <= t) k++;
                if (k < ref->n && ref->t[k] < to) to = ref->t[k];
            }
            rc = sd_bdf_step(bdf, to, &t, &hs, e, sizeof e);
            if (rc) { snprintf(err, errlen, "the carry at t = %.5f T, alpha = %.6f: %s", t / L.T, md->alpha, e); break; }
            if (sd_bdf_steps(bdf) > p->max_steps) { snprintf(err, errlen, "the carry: more than swim.max_steps = %ld BDF steps", p->max_steps); rc = SD_NOT_CONVERGED; break; }
            const double *xs = sd_swimmer_shape(sw);
            const double dz = sd_shape_height(m, xs), a = sweep_alpha(t, &L);
            if (isnan(a_height) && dz > p->fluid_escape_dz) { a_height = a; if (rec) rec->k_height = rec->n; }
            if (g == 1 && isnan(a_down) && dz < p->fluid_escape_dz) { a_down = a; if (rec) rec->k_down = rec->n; }
            if (rec) {
                sd_swimmer_com(sw, com);
                if (ref_push(rec, t, xs, com[2])) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; break; }
            }
            if (ref && t >= ref->t[0]) {
                while (k < ref->n - 1 && ref->t[k] < t) k++;
                if (!(t <= ref->t[k])) continue; /* (past the reference's end) */
                if (!close) close = ref_distance(ref, k, t, xs) < 100 * join;
                else if (t == ref->t[k] && ref_distance(ref, k, t, xs) < join) { kj = k; T->t_join = t / L.T; break; }
            }
        }
    if (!rc) {
        sd_swimmer_com(sw, com);
        T->carried = 1;
        T->net = pre + com[2] - com0[2];
        T->dz_end = sd_shape_height(m, sd_swimmer_shape(sw));
        if (kj >= 0) {
            /* (the rest of the cycle the reference's, its events after the join) */
            T->net += ref->comz[ref->n - 1] - ref->comz[kj];
            if (isnan(a_height) && ref->k_height > kj) a_height = ref->a_height;
            if (isnan(a_down) && ref->k_down > kj) a_down = ref->a_down;
            T->dz_end = ref->dz_end;
        }
        T->a_height = a_height;
        T->a_down = a_down;
        if (rec) { rec->a_height = a_height; rec->a_down = a_down; rec->dz_end = T->dz_end; }
        T->carry_steps = (double)sd_bdf_steps(bdf);
        if (!isfinite(T->net)) { snprintf(err, errlen, "the carry: a non-finite centre of mass"); rc = SD_ERROR; }
    }
    T->carry_wall = omp_get_wtime() - w0;
    sd_bdf_free(bdf);
    return rc;
}

/* One trajectory from the start of S on model md and swimmer sw (their own), beads st, seed seed.
 * ser: the brownian/ rows (NULL: none); pr: the per-step progress (NULL: none). Returns SD_OK, or
 * SD_ERROR with a message. */
static sd_status trajectory(const bd_setup *S, sd_model *md, sd_swimmer *sw, const sd_stokes *st, unsigned long seed, bd_series *ser, sd_progress *pr,
                            bd_traj *T, char *err, size_t errlen)
{
    const sd_params *p = S->p;
    const sd_mesh *m = S->m;
    const int n3 = 3 * m->nv, nm = S->nm;
    const double w0 = omp_get_wtime();
    double *xr = malloc(sizeof(double) * (size_t)n3), s1[NM] = {0}, s2[NM] = {0}, Z[3], Z0[3] = {0, 0, 0}, com0[3];
    sd_bd *bd = NULL;
    sd_status rc = SD_OK;
    char e[512] = "";
    if (!xr) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    sd_model_set_alpha(md, p->fluid_alpha);
    sd_swimmer_set_state(sw, S->x, Z0);
    sd_swimmer_com(sw, com0);
    sd_bd_opts o = {p->fluid_kT, p->fluid_free_draining, p->fluid_refresh, p->fluid_drift, p->fluid_theta, seed, p->fluid_drift_hold, S->div};
    bd = sd_bd_create(sw, st, &o, err, errlen);
    if (!bd) { free(xr); return SD_ERROR; }
    const long nsteps = (long)ceil(p->fluid_duration / p->fluid_dt - 1e-9), every = (long)fmax(1.0, floor(p->fluid_sample_dt / p->fluid_dt + 0.5));
    double t_escape = NAN, a_escape = NAN, z_escape = NAN, dzmax = 0, a_height = NAN;
    long samples = 0, k = 0;
    int shown = 0;
    for (k = 0; k <= nsteps; k++) {
        if (k > 0 && p->fluid_alpha_rate > 0) sd_model_set_alpha(md, p->fluid_alpha + p->fluid_alpha_rate * (k - 1) * p->fluid_dt);
        if (k > 0 && sd_bd_step(bd, p->fluid_dt, e, sizeof e)) { snprintf(err, errlen, "t = %.6g eta R/k_out: %s", k * p->fluid_dt, e); rc = SD_ERROR; goto done; }
        sd_swimmer_get_state(sw, xr, Z);
        const double dz = sd_shape_height(m, xr);
        dzmax = fmax(dzmax, dz);
        const double a_now = p->fluid_alpha + p->fluid_alpha_rate * k * p->fluid_dt;
        if (isnan(a_height) && dz > p->fluid_escape_dz) a_height = a_now;
        if (isnan(t_escape) && S->es) {
            if (escape_passed(S->es, xr)) t_escape = k * p->fluid_dt;
        } else if (isnan(t_escape) && S->sb && a_now < S->sb->acf) {
            if (a_now > S->sb->afold && sweep_passed(S->sb, a_now, xr)) t_escape = k * p->fluid_dt;
        } else if (isnan(t_escape) && dz > p->fluid_escape_dz)
            t_escape = k * p->fluid_dt;
        if (isfinite(t_escape) && isnan(a_escape)) {
            a_escape = a_now;
            z_escape = 0;
            for (int i = 0; i < m->nv; i++) z_escape += xr[3 * i + 2] / m->nv;
        }
        if (k % every == 0 || (p->fluid_stop_at_escape && isfinite(t_escape))) {
            if (ser) {
                if (sd_columns_reserve(ser->col, B_NCOL, ser->n, &ser->ncap, 1024)) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
                double com[3];
                sd_swimmer_com(sw, com);
                const double row[B_NCOL] = {k * p->fluid_dt, com[2] - com0[2], dz, Z[2], sd_model_energy(md, xr, NULL, NULL)};
                for (int c = 0; c < B_NCOL; c++) {
                    if (!isfinite(row[c])) { snprintf(err, errlen, "non-finite %s at t = %.6g", b_name[c], row[0]); rc = SD_ERROR; goto done; }
                    ser->col[c][ser->n] = row[c];
                }
                ser->n++;
            }
            for (int i = 0; i < nm; i++) {
                double a = 0;
                for (int q = 0; q < n3; q++) a += S->vec[(size_t)i * n3 + q] * (xr[q] - S->x[q]);
                s1[i] += a; s2[i] += a * a;
            }
            samples++;
        }
        while (pr && shown < 100 && k * 100 >= (shown + 1) * nsteps) {
            char what[128];
            snprintf(what, sizeof what, "t = %.4g, dz = %.3g R%s", k * p->fluid_dt, dz, isfinite(t_escape) ? ", escaped" : "");
            sd_progress_step(pr, what);
            shown++;
        }
        if (p->fluid_stop_at_escape && isfinite(t_escape)) break;
    }
    double com[3];
    sd_swimmer_com(sw, com);
    T->t_escape = t_escape; T->a_escape = a_escape; T->z_escape = z_escape;
    T->duration = (k > nsteps ? nsteps : k) * p->fluid_dt;
    T->dzmax = dzmax; T->dzcom = com[2] - com0[2];
    for (int i = 0; i < nm; i++) T->var[i] = s2[i] / samples - pow(s1[i] / samples, 2);
    T->refreshes = sd_bd_refreshes(bd); T->drift_max = sd_bd_drift_max(bd);
    T->a_height = a_height;
    T->carried = 0;
    {
        double zs[3];
        sd_bd_swim_displacement(bd, zs);
        T->frame_z = Z[2]; T->frame_z_swim = zs[2];
    }
    if (p->fluid_carry) {
        /* (from the escape, or from the sweep's end where the trajectory did not escape within it) */
        const double a_from = isfinite(t_escape) ? a_escape : p->fluid_alpha + p->fluid_alpha_rate * (double)nsteps * p->fluid_dt;
        double zs[3], ce[3];
        if (!(a_from < p->swim_alpha_max)) {
            snprintf(err, errlen, "fluid.carry: the sweep reached alpha = %.6g, past swim.alpha_max = %g, unescaped: shorten fluid.duration", a_from, p->swim_alpha_max);
            rc = SD_ERROR; goto done;
        }
        sd_bd_swim_displacement(bd, zs);
        sd_swimmer_com(sw, ce);
        sd_swimmer_get_state(sw, xr, Z);
        const double pre = zs[2] + (ce[2] - Z[2]) - (com0[2] - Z0[2]);
        if (S->defer) {
            /* (the carry after the reference's: its start kept) */
            if (!(T->x_carry = malloc(sizeof(double) * ((size_t)n3 + 3)))) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
            memcpy(T->x_carry, xr, sizeof(double) * (size_t)n3);
            memcpy(T->x_carry + n3, Z, sizeof Z);
            T->a_from = a_from; T->a_height_noisy = a_height; T->pre = pre;
        } else {
            rc = carry(S, md, sw, a_from, a_height, pre, NULL, NULL, T, err, errlen);
            if (rc) goto done;
        }
    }
    T->wall = omp_get_wtime() - w0;
done:
    free(xr);
    sd_bd_free(bd);
    return rc;
}

/* the results of a run or a set that depend on the start and the escape alone */
typedef struct { const char *n; double v; const char *u, *d; } bd_result;

static int put_results(sd_h5 *h, const bd_result *R, size_t n)
{
    for (size_t q = 0; q < n; q++)
        if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) return 1;
    return 0;
}

/* the single trajectory's results */
static int write_results(sd_h5 *h, const bd_setup *S, const bd_traj *o, double want0, double w0)
{
    const sd_params *p = S->p;
    const sd_kl_point *k = S->es ? &S->es->pt : NULL;
    const double dE = k ? k->E[1] - k->E[0] : NAN, pf = k ? sd_kl_prefactor(k, 0, p->fluid_free_draining) : NAN, lam0 = S->lam[0];
    const bd_result R[] = {
        {"first_passage_time", o->t_escape, "eta R / k_out", k ? "the first time the state passed the saddle, halfway on to the dome (fluid.escape = \"saddle\"; not written: no escape)"
                                                               : "the first time the shape height exceeded fluid.escape_dz (not written: no escape)"},
        {"barrier_flat", dE, "k_out R^2", "fluid.escape = \"saddle\": the barrier out of the flat state at fluid.alpha"},
        {"barrier_over_kT", dE / p->fluid_kT, "1", "the same in k_BT"},
        {"langer_rate", pf * exp(-dE / p->fluid_kT), "1 / (eta R / k_out)",
         "the Kramers-Langer rate out of the flat state at fluid.alpha, fluid.kT and the run's mobility (kramers.h)"},
        {"langer_prefactor", pf, "1 / (eta R / k_out)", "its prefactor"},
        {"escape_coordinate", S->es ? S->es->thr : NAN, "1", "the escape threshold on s = (x - x_f).(x_u - x_f) / |x_u - x_f|^2 (0 flat, 1 saddle)"},
        {"escaped", isfinite(o->t_escape) ? 1.0 : 0.0, "1", "1: the trajectory escaped from the flat state"},
        {"alpha_escape", o->a_escape, "1", "alpha at the first escape (fluid.alpha_rate > 0: where the sweep snapped; not written: no escape)"},
        {"z_mean_escape", o->z_escape, "R", "the vertices' mean z relative to the frame at the first escape: which side the disk went to"},
        {"duration", o->duration, "eta R / k_out", "the time integrated"},
        {"dz_max", o->dzmax, "R", "the largest shape height"},
        {"z_com_end", o->dzcom, "R", "the centre of mass's z at the end, relative to the start"},
        {"lambda_min_start", lam0, "k_out", "the start's lowest Hessian eigenvalue"},
        {"variance_ratio_mode0", lam0 > 0 ? o->var[0] / want0 : NAN, "1", "the softest mode's sampled variance over k_BT / lambda (1: equipartition; a short run samples a slow mode poorly)"},
        {"matrix_refreshes", (double)o->refreshes, "1", "refreshes of the mobility, Hessian and drift"},
        {"drift_max", o->drift_max, "R / (eta R / k_out)", "the largest drift velocity |k_BT div M_q| at a refresh (the frame constraint's; 0: not computed)"},
        {"wall_dynamics", omp_get_wtime() - w0, "s", "wall time of the trajectory"},
    };
    const bd_result C[] = {
        {"net_per_cycle", o->net, "R", "fluid.carry: z_com at the cycle's end (alpha back to 1) minus z_com at the escape, the rest of the cycle carried on without noise"},
        {"alpha_height", o->a_height, "1", "fluid.carry: alpha where the shape height first exceeded fluid.escape_dz (the height event; the escape may count another)"},
        {"alpha_snap_down", o->a_down, "1", "fluid.carry: alpha where the height fell below fluid.escape_dz after alpha_max (the snap down)"},
        {"dz_end", o->dz_end, "R", "fluid.carry: the shape height at the cycle's end"},
        {"carry_steps", o->carry_steps, "1", "fluid.carry: the BDF steps of the carry"},
    };
    return put_results(h, R, sizeof R / sizeof R[0]) || (o->carried && put_results(h, C, sizeof C / sizeof C[0]));
}

/* The ensemble's N trajectories on the run's threads into T (N rows). Returns SD_OK, or the first
 * failed trajectory's SD_ERROR with its message. */
static sd_status run_ensemble(const sd_swim_env *env, const bd_setup *S, int N, bd_traj *T, char *err, size_t errlen)
{
    const sd_params *p = env->p;
    sd_stokes st1 = *env->st;
    st1.nthreads = 1; /* (a trajectory is one thread's work) */
    int failed = 0, ref_i = -1;
    const sd_mesh *p_m = env->m;
    carry_ref R = {0, 0, -1, -1, 3 * env->m->nv, NULL, NULL, NULL, NAN, NAN, NAN};
    const int nth = env->st->nthreads < N ? env->st->nthreads : N;
#pragma omp parallel num_threads(nth)
    {
        sd_model *md = NULL;
        sd_swimmer *sw = NULL;
        char e[512] = "";
        int bad = sd_swim_model(p, env->m, &st1, &md, &sw, e, sizeof e);
        if (bad) {
#pragma omp critical(sd_bd_ensemble)
            if (!failed) { failed = 1; snprintf(err, errlen, "a trajectory's swimmer: %s", e); }
        }
#pragma omp for schedule(dynamic, 1)
        for (int t = 0; t < N; t++) {
            int stop;
#pragma omp atomic read
            stop = failed;
            if (bad || stop) continue;
            const unsigned long seed = (unsigned long)p->seed + (unsigned long)t + 1;
            if (trajectory(S, md, sw, &st1, seed, NULL, NULL, &T[t], e, sizeof e)) {
#pragma omp critical(sd_bd_ensemble)
                if (!failed) { failed = 1; snprintf(err, errlen, "trajectory %d (seed %lu): %s", t + 1, seed, e); }
                continue;
            }
#pragma omp critical(sd_bd_ensemble)
            {
                char what[128];
                snprintf(what, sizeof what, "trajectory %d: %s", t + 1, isfinite(T[t].t_escape) ? "escaped" : "did not escape");
                sd_progress_step(env->pr, what);
            }
        }
        /* fluid.carry_join: the reference (the earliest escape to +z, else the earliest) carried
         * alone, every step kept; then the others, each joining it where its shape meets the
         * reference's (the implicit barriers order the three loops) */
        if (S->defer) {
#pragma omp single
            {
                int stop;
#pragma omp atomic read
                stop = failed;
                for (int t = 0; t < N && !stop; t++) {
                    if (!T[t].x_carry) continue;
                    const int up = !isfinite(T[t].t_escape) || T[t].z_escape >= 0, rup = ref_i >= 0 && (!isfinite(T[ref_i].t_escape) || T[ref_i].z_escape >= 0);
                    if (ref_i < 0 || (up && !rup) || (up == rup && T[t].a_from < T[ref_i].a_from)) ref_i = t;
                }
                if (!stop && ref_i >= 0 && !bad) {
                    bd_traj *o = &T[ref_i];
                    o->is_ref = 1;
                    sd_swimmer_set_state(sw, o->x_carry, o->x_carry + 3 * p_m->nv);
                    if (carry(S, md, sw, o->a_from, o->a_height_noisy, o->pre, &R, NULL, o, e, sizeof e)) {
#pragma omp critical(sd_bd_ensemble)
                        if (!failed) { failed = 1; snprintf(err, errlen, "trajectory %d (the carry's reference): %s", ref_i + 1, e); }
                    }
                    o->wall += o->carry_wall;
                }
            }
#pragma omp for schedule(dynamic, 1)
            for (int t = 0; t < N; t++) {
                int stop;
#pragma omp atomic read
                stop = failed;
                if (bad || stop || t == ref_i || !T[t].x_carry) continue;
                bd_traj *o = &T[t];
                sd_swimmer_set_state(sw, o->x_carry, o->x_carry + 3 * p_m->nv);
                if (carry(S, md, sw, o->a_from, o->a_height_noisy, o->pre, NULL, R.n > 0 ? &R : NULL, o, e, sizeof e)) {
#pragma omp critical(sd_bd_ensemble)
                    if (!failed) { failed = 1; snprintf(err, errlen, "trajectory %d (its carry): %s", t + 1, e); }
                    continue;
                }
                o->wall += o->carry_wall;
            }
        }
        sd_swimmer_free(sw);
        sd_model_free(md);
    }
    free(R.t); free(R.x); free(R.comz);
    return failed ? SD_ERROR : SD_OK;
}

/* fluid.carry: the ensemble's per-trajectory nets (trajectories/) and their mean with its standard
 * error over the carried trajectories (those that escaped) */
static int write_carry(sd_h5 *h, const sd_params *p, int N, const bd_traj *T)
{
    enum { K_NET, K_AH, K_AD, K_DZE, K_STEPS, K_WALL, K_JOIN, K_N };
    static const char *const kn[K_N] = {"net_per_cycle", "alpha_height", "alpha_snap_down", "dz_end", "carry_steps", "carry_wall_time", "carry_joined_at"};
    static const char *const ku[K_N] = {"R", "1", "1", "R", "1", "s", "1"};
    static const char *const kd[K_N] = {
        "the net per cycle: z_com at the cycle's end (alpha back to 1) less at the start, the noisy phase without the thermal force on the frame, the rest of the cycle (from the escape, or the sweep's end) carried on without noise",
        "alpha where the shape height first exceeded fluid.escape_dz (the height event; 0: never)",
        "alpha where the height fell below fluid.escape_dz after alpha_max (the snap down; 0: never)",
        "the shape height at the cycle's end (0: not carried)",
        "BDF steps of the carry (0: not carried; joined: the steps up to the join)",
        "wall time of the carry (one thread)",
        "fluid.carry_join: t / T where the carry joined the reference's (its rest the reference's; 0: carried alone to the end)"};
    double *c[K_N] = {0};
    int rc = 0;
    for (int q = 0; q < K_N; q++) if (!(c[q] = malloc(sizeof(double) * (size_t)N))) rc = 1;
    double n1 = 0, n2 = 0, l1 = 0, l2 = 0, d1 = 0, dzmax = 0, st = 0, wsum = 0;
    int nc = 0, nl = 0, nd = 0, nminus = 0, nun = 0, nj = 0, iref = 0;
    for (int t = 0; t < N && !rc; t++) {
        const bd_traj *o = &T[t];
        c[K_NET][t] = o->carried ? o->net : 0;
        c[K_AH][t] = o->carried && isfinite(o->a_height) ? o->a_height : 0;
        c[K_AD][t] = o->carried && isfinite(o->a_down) ? o->a_down : 0;
        c[K_DZE][t] = o->carried ? o->dz_end : 0;
        c[K_STEPS][t] = o->carried ? o->carry_steps : 0;
        c[K_WALL][t] = o->carried ? o->carry_wall : 0;
        c[K_JOIN][t] = o->carried && isfinite(o->t_join) ? o->t_join : 0;
        if (!o->carried) continue;
        if (isfinite(o->t_join)) nj++;
        if (o->is_ref) iref = t + 1;
        nc++; n1 += o->net; n2 += o->net * o->net; st += o->carry_steps; wsum += o->carry_wall;
        dzmax = fmax(dzmax, o->dz_end);
        if (!isfinite(o->t_escape)) nun++;
        else if (o->z_escape < 0) nminus++;
        if (isfinite(o->a_height)) { nl++; l1 += o->a_height - o->a_escape; l2 += pow(o->a_height - o->a_escape, 2); }
        if (isfinite(o->a_down)) { nd++; d1 += o->a_down; }
    }
    for (int q = 0; q < K_N && !rc; q++) {
        char path[64];
        snprintf(path, sizeof path, "trajectories/%s", kn[q]);
        if (sd_h5_series(h, path, c[q], (size_t)N, ku[q], kd[q])) rc = 1;
    }
    const double nm = nc ? n1 / nc : NAN, nsd = nc > 1 ? sqrt(fmax(0.0, (n2 - nc * nm * nm) / (nc - 1))) : NAN;
    const double lm = nl ? l1 / nl : NAN, lsd = nl > 1 ? sqrt(fmax(0.0, (l2 - nl * lm * lm) / (nl - 1))) : NAN;
    const bd_result R[] = {
        {"carried", (double)nc, "1", "trajectories carried on through the cycle: every one, from its escape or, unescaped, from the sweep's end"},
        {"carried_unescaped", (double)nun, "1", "of them, those that had not escaped by the sweep's end (fluid.duration)"},
        {"carried_joined", (double)nj, "1", "of them, those whose carry joined the reference's (fluid.carry_join)"},
        {"carry_reference", iref ? (double)iref : NAN, "1", "fluid.carry_join: the reference trajectory's number (1..N; carried alone at swim.snap_tol / 100)"},
        {"net_per_cycle_mean", nm, "R", "the net per cycle, mean over the carried trajectories (each its own snap point, noise and rate together)"},
        {"net_per_cycle_sd", nsd, "R", "its standard deviation over them (normalised by their number less one)"},
        {"net_per_cycle_se", nc > 1 ? nsd / sqrt((double)nc) : NAN, "R", "the mean's standard error: the standard deviation over the square root of their number"},
        {"fraction_minus_z", nc - nun ? (double)nminus / (nc - nun) : NAN, "1", "the fraction of the escaped ones that left the flat state to -z"},
        {"alpha_height_lag_mean", lm, "1", "alpha_height - alpha_escape, mean over them: how far past the counted escape the height passes fluid.escape_dz"},
        {"alpha_height_lag_sd", lsd, "1", "its standard deviation"},
        {"alpha_snap_down_mean", nd ? d1 / nd : NAN, "1", "where the height fell below fluid.escape_dz after alpha_max (the snap down), mean"},
        {"dz_end_max", dzmax, "R", "the largest shape height at a cycle's end (small: each cycle returned to the flat state)"},
        {"carry_steps_mean", nc ? st / nc : NAN, "1", "BDF steps per carry, mean"},
        {"wall_carry_sum", wsum, "s", "the carries' wall times summed (one thread each)"},
        {"cycle_period", 2.0 * (p->swim_alpha_max - 1.0) / p->fluid_alpha_rate, "eta R / k_out", "the carried cycle's period T = 2 (swim.alpha_max - 1) / fluid.alpha_rate"},
    };
    if (!rc) rc = put_results(h, R, sizeof R / sizeof R[0]);
    for (int q = 0; q < K_N; q++) free(c[q]);
    return rc;
}

/* The ensemble's output: trajectories/ and the set's results */
static int write_ensemble(sd_h5 *h, const bd_setup *S, int N, const bd_traj *T, double want0, double wall)
{
    const sd_params *p = S->p;
    const sd_kl_point *k = S->es ? &S->es->pt : NULL;
    const double dE = k ? k->E[1] - k->E[0] : NAN, pf = k ? sd_kl_prefactor(k, 0, p->fluid_free_draining) : NAN, lam0 = S->lam[0];
    const double rate = pf * exp(-dE / p->fluid_kT);
    enum { C_SEED, C_ESC, C_FPT, C_AESC, C_ZESC, C_DUR, C_DZMAX, C_ZCOM, C_FZ, C_FZS, C_VAR0, C_REF, C_DRIFT, C_WALL, C_N };
    static const char *const cn[C_N] = {"seed", "escaped", "first_passage_time", "alpha_escape", "z_mean_escape", "duration", "dz_max", "z_com_end",
                                        "frame_z_end", "frame_z_swim_end", "variance_ratio_mode0", "matrix_refreshes", "drift_max", "wall_time"};
    static const char *const cu[C_N] = {"1", "1", "eta R / k_out", "1", "R", "eta R / k_out", "R", "R", "R", "R", "1", "1", "R / (eta R / k_out)", "s"};
    const char *const cd[C_N] = {
        "the trajectory's seed, relax.seed + its number (1, 2, ...)",
        "1: it escaped from the flat state (0: it ran for fluid.duration)",
        k ? "the first time the state passed the saddle, halfway on to the dome (escaped = 0: the time integrated)"
          : "the first time the shape height exceeded fluid.escape_dz (escaped = 0: the time integrated)",
        "alpha at the first escape (fluid.alpha_rate > 0: where the sweep snapped; escaped = 0: at the end)",
        "the vertices' mean z relative to the frame at the first escape: which side the disk went to (escaped = 0: at the end)",
        "the time integrated",
        "the largest shape height",
        "the centre of mass's z at the end, relative to the start",
        "the frame's displacement along z at the end of the noisy phase (the escape with fluid.stop_at_escape)",
        "its part without the thermal force on the frame (src/fluid/brownian.h, sd_bd_swim_displacement): the same mean, without the frame's free diffusion",
        "the softest mode's sampled variance over k_BT / lambda (a short run samples a slow mode poorly)",
        "refreshes of the mobility, Hessian and drift",
        "the largest drift velocity |k_BT div M_q| at a refresh (0: not computed)",
        "wall time of the trajectory (one thread)"};
    double *c[C_N] = {0};
    int rc = 0;
    for (int q = 0; q < C_N; q++) if (!(c[q] = malloc(sizeof(double) * (size_t)N))) rc = 1;
    /* (the sums in trajectory order: the same whatever thread ran which) */
    double s1 = 0, s2 = 0, a1 = 0, a2 = 0, tw = 0;
    long refr = 0;
    int ne = 0;
    double dmax = 0;
    for (int t = 0; t < N && !rc; t++) {
        const bd_traj *o = &T[t];
        const int esc = isfinite(o->t_escape);
        c[C_SEED][t] = (double)((unsigned long)p->seed + (unsigned long)t + 1);
        c[C_ESC][t] = esc;
        c[C_FPT][t] = esc ? o->t_escape : o->duration;
        c[C_AESC][t] = esc ? o->a_escape : p->fluid_alpha + p->fluid_alpha_rate * o->duration;
        c[C_ZESC][t] = esc ? o->z_escape : NAN;
        c[C_DUR][t] = o->duration; c[C_DZMAX][t] = o->dzmax; c[C_ZCOM][t] = o->dzcom; c[C_FZ][t] = o->frame_z; c[C_FZS][t] = o->frame_z_swim;
        c[C_VAR0][t] = lam0 > 0 ? o->var[0] / want0 : 0;
        c[C_REF][t] = (double)o->refreshes; c[C_DRIFT][t] = o->drift_max; c[C_WALL][t] = o->wall;
        if (esc) { ne++; s1 += o->t_escape; s2 += o->t_escape * o->t_escape; a1 += o->a_escape; a2 += o->a_escape * o->a_escape; }
        refr += o->refreshes; dmax = fmax(dmax, o->drift_max); tw += o->wall;
    }
    /* (z_mean_escape of a trajectory that did not escape: its mean z at the end, which the
     * trajectory does not keep; 0 marks it, with escaped = 0) */
    for (int t = 0; t < N && !rc; t++) if (!isfinite(c[C_ZESC][t])) c[C_ZESC][t] = 0;
    for (int q = 0; q < C_N && !rc; q++) {
        char path[64];
        snprintf(path, sizeof path, "trajectories/%s", cn[q]);
        if (sd_h5_series(h, path, c[q], (size_t)N, cu[q], cd[q])) rc = 1;
    }
    const double m = ne ? s1 / ne : NAN, se = ne ? sqrt(fmax(0.0, s2 / ne - m * m) / ne) : NAN;
    const double am = ne ? a1 / ne : NAN, asd = ne ? sqrt(fmax(0.0, a2 / ne - am * am)) : NAN;
    const bd_result R[] = {
        {"trajectories", (double)N, "1", "the ensemble's trajectories (fluid.trajectories; trajectory k seeded relax.seed + k)"},
        {"escaped", (double)ne, "1", "how many escaped from the flat state"},
        {"not_escaped", (double)(N - ne), "1", "how many ran for fluid.duration without escaping"},
        {"first_passage_time_mean", m, "eta R / k_out", k ? "the mean first passage past the saddle over the escaped trajectories" : "the mean first passage over fluid.escape_dz over the escaped trajectories"},
        {"first_passage_time_se", se, "eta R / k_out", "its standard error: the trajectories' standard deviation (normalised by their number) over the square root of their number"},
        {"mfpt_over_langer", m * rate, "1", "the mean first passage times the Kramers-Langer rate (1: the rate holds)"},
        {"mfpt_over_langer_se", se * rate, "1", "its standard error"},
        {"alpha_escape_mean", am, "1", "alpha at the first escape, mean over the escaped trajectories (fluid.alpha_rate > 0: where the sweeps snapped)"},
        {"alpha_escape_sd", asd, "1", "its standard deviation over them"},
        {"barrier_flat", dE, "k_out R^2", "fluid.escape = \"saddle\": the barrier out of the flat state at fluid.alpha"},
        {"barrier_over_kT", dE / p->fluid_kT, "1", "the same in k_BT"},
        {"langer_rate", rate, "1 / (eta R / k_out)", "the Kramers-Langer rate out of the flat state at fluid.alpha, fluid.kT and the run's mobility (kramers.h)"},
        {"langer_prefactor", pf, "1 / (eta R / k_out)", "its prefactor"},
        {"escape_coordinate", S->es ? S->es->thr : NAN, "1", "the escape threshold on s = (x - x_f).(x_u - x_f) / |x_u - x_f|^2 (0 flat, 1 saddle)"},
        {"lambda_min_start", lam0, "k_out", "the start's lowest Hessian eigenvalue"},
        {"matrix_refreshes", (double)refr, "1", "refreshes of the mobility, Hessian and drift, summed over the trajectories"},
        {"drift_max", dmax, "R / (eta R / k_out)", "the largest drift velocity |k_BT div M_q| at a refresh of any trajectory (0: not computed)"},
        {"wall_dynamics", wall, "s", "wall time of the trajectories (all threads together)"},
        {"wall_trajectories_sum", tw, "s", "the trajectories' wall times summed (one thread each)"},
        {"wall_setup_start", S->wall_start, "s", "the set-up's wall time for the start (the flat state by Newton) and its lowest modes"},
        {"wall_setup_band", S->wall_band, "s", "the set-up's wall time for the band's states (fluid.escape = \"saddle\": the kramers branches and the saddles)"},
        {"wall_setup_divergence", S->wall_div, "s", "the set-up's wall time for the mobility's divergence at the start (fluid.drift_hold)"},
    };
    if (!rc) rc = put_results(h, R, sizeof R / sizeof R[0]);
    if (!rc && p->fluid_carry) rc = write_carry(h, p, N, T);
    for (int q = 0; q < C_N; q++) free(c[q]);
    return rc;
}

sd_status sd_swim_brownian(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen)
{
    const sd_params *p = env->p;
    const sd_mesh *m = env->m;
    sd_model *md = env->md;
    sd_swimmer *sw = env->sw;
    const int n3 = 3 * m->nv, N = p->fluid_trajectories;
    sd_status rc = SD_OK;
    double *x = malloc(sizeof(double) * (size_t)n3), *vec = malloc(sizeof(double) * NM * (size_t)n3);
    double lam[NM];
    sd_branch *b = NULL;
    escape_t es = {0};
    sweep_band sb = {0};
    double *div = NULL;
    bd_series ser = {{0}, 0, 0};
    bd_traj *T = NULL;
    if (!x || !vec) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    const double ws0 = omp_get_wtime();
    double ws1 = ws0, ws2 = ws0;
    sd_model_set_alpha(md, p->fluid_alpha);
    b = sd_branch_create(md, NULL);
    if (!b) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    memcpy(x, m->x0, sizeof(double) * (size_t)n3);
    sd_newton_info ni;
    char e[512] = "";
    if (sd_branch_newton(b, p->fluid_alpha, x, p->newton_tol, 40, &ni, e, sizeof e)) {
        snprintf(err, errlen, "the flat equilibrium at fluid.alpha = %g: Newton did not converge (|g| = %.3g) %s", p->fluid_alpha, ni.gnorm, e); rc = SD_ERROR; goto done;
    }
    const int nm = NM < 3 * sd_swimmer_nfree(sw) ? NM : 3 * sd_swimmer_nfree(sw);
    if (sd_branch_modes(b, p->fluid_alpha, x, nm, lam, vec, e, sizeof e)) { snprintf(err, errlen, "the start's modes: %s", e); rc = SD_ERROR; goto done; }
    if (!(lam[0] > 0))
        fprintf(stderr, "%swarning: brownian: the flat state at alpha = %g is unstable (lambda_min = %.3g): the trajectory starts on a saddle\n", sd_msg_prefix(), p->fluid_alpha, lam[0]);
    ws1 = omp_get_wtime();
    if (p->fluid_escape == 1 && !(p->fluid_alpha_rate > 0)) {
        if (escape_init(&es, env, p->fluid_alpha, err, errlen)) { rc = SD_ERROR; goto done; }
        memcpy(x, es.X, sizeof(double) * (size_t)n3); /* (the flat state, as Newton gave it above) */
    }
    if (p->fluid_escape == 1 && p->fluid_alpha_rate > 0 && sweep_band_init(&sb, env, p->fluid_band_points, err, errlen)) { rc = SD_ERROR; goto done; }
    ws2 = omp_get_wtime();
    /* fluid.drift_hold: the divergence at the start, once for all trajectories */
    if (N > 0 && p->fluid_drift_hold && p->fluid_drift && !p->fluid_free_draining) {
        const double Z0[3] = {0, 0, 0};
        sd_model_set_alpha(md, p->fluid_alpha);
        sd_swimmer_set_state(sw, x, Z0);
        sd_bd_opts o = {p->fluid_kT, 0, p->fluid_refresh, 1, p->fluid_theta, 0, 1, NULL};
        sd_bd *bd = sd_bd_create(sw, env->st, &o, err, errlen);
        if (!bd || !(div = malloc(sizeof(double) * (size_t)sd_bd_dim(bd))) || sd_bd_divergence_exact(bd, div, err, errlen)) {
            if (bd && !div) snprintf(err, errlen, "out of memory");
            sd_bd_free(bd);
            rc = SD_ERROR; goto done;
        }
        sd_bd_free(bd);
    }
    const bd_setup S = {p, m, x, vec, lam, nm, es.kl ? &es : NULL, sb.X ? &sb : NULL, div, ws1 - ws0, ws2 - ws1, omp_get_wtime() - ws2,
                        N > 1 && p->fluid_carry && p->fluid_carry_join > 0};
    double want[NM];
    for (int i = 0; i < nm; i++) want[i] = p->fluid_kT / lam[i];
    const double w0 = omp_get_wtime();
    if (N > 0) {
        char stage[160];
        snprintf(stage, sizeof stage, "brownian n_B=%d (%d beads), k_BT = %.3g, %d trajectories on %d threads", p->n_B, m->nv, p->fluid_kT, N,
                 env->st->nthreads < N ? env->st->nthreads : N);
        sd_progress_stage(env->pr, stage, N);
        T = calloc((size_t)N, sizeof *T);
        if (!T) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
        rc = run_ensemble(env, &S, N, T, err, errlen);
        if (!rc && (write_ensemble(h, &S, N, T, want[0], omp_get_wtime() - w0) ||
                    sd_h5_series(h, "brownian_modes/lambda", lam, (size_t)nm, "k_out", "the lowest Hessian eigenvalues of the start (the frame held)") ||
                    sd_h5_series(h, "brownian_modes/kT_over_lambda", want, (size_t)nm, "R^2", "k_BT / lambda: equipartition's variance"))) {
            snprintf(err, errlen, "%s", sd_h5_error(h));
            rc = SD_ERROR;
        }
        goto done;
    }
    {
        const long nsteps = (long)ceil(p->fluid_duration / p->fluid_dt - 1e-9);
        char stage[128];
        snprintf(stage, sizeof stage, "brownian n_B=%d (%d beads), k_BT = %.3g, %ld steps", p->n_B, m->nv, p->fluid_kT, nsteps);
        sd_progress_stage(env->pr, stage, 100);
    }
    bd_traj o;
    rc = trajectory(&S, md, sw, env->st, (unsigned long)p->seed, &ser, env->pr, &o, err, errlen);
    if (rc) goto done;
    {
        char path[64];
        for (int c = 0; c < B_NCOL && !rc; c++) {
            snprintf(path, sizeof path, "brownian/%s", b_name[c]);
            if (sd_h5_series(h, path, ser.col[c], (size_t)ser.n, b_unit[c], b_desc[c])) rc = SD_ERROR;
        }
        if (!rc && (sd_h5_series(h, "brownian_modes/lambda", lam, (size_t)nm, "k_out", "the lowest Hessian eigenvalues of the start (the frame held)") ||
                    sd_h5_series(h, "brownian_modes/variance", o.var, (size_t)nm, "R^2", "the sampled variance of each mode's amplitude (every row)") ||
                    sd_h5_series(h, "brownian_modes/kT_over_lambda", want, (size_t)nm, "R^2", "k_BT / lambda: equipartition's variance")))
            rc = SD_ERROR;
        if (!rc && write_results(h, &S, &o, want[0], w0)) rc = SD_ERROR;
        if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
    }
done:
    for (int t = 0; T && t < N; t++) free(T[t].x_carry);
    for (int c = 0; c < B_NCOL; c++) free(ser.col[c]);
    free(x); free(vec); free(es.X); free(T); free(sb.alpha); free(sb.X); free(div);
    sd_kl_free(es.kl);
    sd_branch_free(b);
    return rc;
}
