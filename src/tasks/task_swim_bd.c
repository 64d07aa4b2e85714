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

/* what the results need */
typedef struct {
    const sd_params *p;
    const escape_t *es;  /* NULL: escape by height */
    double t_escape, a_escape, z_escape, duration, dzmax, dzcom, lam0, var0, want0, w0;
    const sd_bd *bd;
} bd_out;

static int write_results(sd_h5 *h, const bd_out *o)
{
    const sd_params *p = o->p;
    const sd_kl_point *k = o->es ? &o->es->pt : NULL;
    const double dE = k ? k->E[1] - k->E[0] : NAN, pf = k ? sd_kl_prefactor(k, 0, p->fluid_free_draining) : NAN;
    struct { const char *n; double v; const char *u, *d; } R[] = {
        {"first_passage_time", o->t_escape, "eta R / k_out", k ? "the first time the state passed the saddle, halfway on to the dome (fluid.escape = \"saddle\"; not written: no escape)"
                                                               : "the first time the shape height exceeded fluid.escape_dz (not written: no escape)"},
        {"barrier_flat", dE, "k_out R^2", "fluid.escape = \"saddle\": the barrier out of the flat state at fluid.alpha"},
        {"barrier_over_kT", dE / p->fluid_kT, "1", "the same in k_BT"},
        {"langer_rate", pf * exp(-dE / p->fluid_kT), "1 / (eta R / k_out)",
         "the Kramers-Langer rate out of the flat state at fluid.alpha, fluid.kT and the run's mobility (kramers.h)"},
        {"langer_prefactor", pf, "1 / (eta R / k_out)", "its prefactor"},
        {"escape_coordinate", o->es ? o->es->thr : NAN, "1", "the escape threshold on s = (x - x_f).(x_u - x_f) / |x_u - x_f|^2 (0 flat, 1 saddle)"},
        {"escaped", isfinite(o->t_escape) ? 1.0 : 0.0, "1", "1: the trajectory escaped from the flat state"},
        {"alpha_escape", o->a_escape, "1", "alpha at the first escape (fluid.alpha_rate > 0: where the sweep snapped; not written: no escape)"},
        {"z_mean_escape", o->z_escape, "R", "the vertices' mean z relative to the frame at the first escape: which side the disk went to"},
        {"duration", o->duration, "eta R / k_out", "the time integrated"},
        {"dz_max", o->dzmax, "R", "the largest shape height"},
        {"z_com_end", o->dzcom, "R", "the centre of mass's z at the end, relative to the start"},
        {"lambda_min_start", o->lam0, "k_out", "the start's lowest Hessian eigenvalue"},
        {"variance_ratio_mode0", o->lam0 > 0 ? o->var0 / o->want0 : NAN, "1", "the softest mode's sampled variance over k_BT / lambda (1: equipartition; a short run samples a slow mode poorly)"},
        {"matrix_refreshes", (double)sd_bd_refreshes(o->bd), "1", "refreshes of the mobility, Hessian and drift"},
        {"drift_max", sd_bd_drift_max(o->bd), "R / (eta R / k_out)", "the largest drift velocity |k_BT div M_q| at a refresh (the frame constraint's; 0: not computed)"},
        {"wall_dynamics", omp_get_wtime() - o->w0, "s", "wall time of the trajectory"},
    };
    for (size_t q = 0; q < sizeof R / sizeof R[0]; q++)
        if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) return 1;
    return 0;
}

sd_status sd_swim_brownian(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen)
{
    enum { NM = 10 };
    const sd_params *p = env->p;
    const sd_mesh *m = env->m;
    sd_model *md = env->md;
    sd_swimmer *sw = env->sw;
    const int n3 = 3 * m->nv;
    sd_status rc = SD_OK;
    int ncap = 0, n = 0;
    double *col[B_NCOL] = {0};
    double *x = malloc(sizeof(double) * (size_t)n3), *xr = malloc(sizeof(double) * (size_t)n3), *vec = malloc(sizeof(double) * NM * (size_t)n3);
    double lam[NM], s1[NM] = {0}, s2[NM] = {0}, Z[3], Z0[3] = {0, 0, 0}, com0[3];
    sd_branch *b = NULL;
    sd_bd *bd = NULL;
    escape_t es = {0};
    double a_escape = NAN, z_escape = NAN;
    if (!x || !xr || !vec) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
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
        fprintf(stderr, "snapdisk: warning: brownian: the flat state at alpha = %g is unstable (lambda_min = %.3g): the trajectory starts on a saddle\n", p->fluid_alpha, lam[0]);
    if (p->fluid_escape == 1) {
        if (escape_init(&es, env, p->fluid_alpha, err, errlen)) { rc = SD_ERROR; goto done; }
        memcpy(x, es.X, sizeof(double) * (size_t)n3); /* (the flat state, as Newton gave it above) */
    }
    sd_swimmer_set_state(sw, x, Z0);
    sd_swimmer_com(sw, com0);
    sd_bd_opts o = {p->fluid_kT, p->fluid_free_draining, p->fluid_refresh, p->fluid_drift, p->fluid_theta, (unsigned long)p->seed};
    bd = sd_bd_create(sw, env->st, &o, err, errlen);
    if (!bd) { rc = SD_ERROR; goto done; }
    const long nsteps = (long)ceil(p->fluid_duration / p->fluid_dt - 1e-9), every = (long)fmax(1.0, floor(p->fluid_sample_dt / p->fluid_dt + 0.5));
    double t_escape = NAN, dzmax = 0, w0 = omp_get_wtime();
    long samples = 0, k = 0;
    char stage[128];
    snprintf(stage, sizeof stage, "brownian n_B=%d (%d beads), k_BT = %.3g, %ld steps", p->n_B, m->nv, p->fluid_kT, nsteps);
    sd_progress_stage(env->pr, stage, 100);
    int shown = 0;
    for (k = 0; k <= nsteps; k++) {
        if (k > 0 && p->fluid_alpha_rate > 0) sd_model_set_alpha(md, p->fluid_alpha + p->fluid_alpha_rate * (k - 1) * p->fluid_dt);
        if (k > 0 && sd_bd_step(bd, p->fluid_dt, e, sizeof e)) { snprintf(err, errlen, "t = %.6g eta R/k_out: %s", k * p->fluid_dt, e); rc = SD_ERROR; goto done; }
        sd_swimmer_get_state(sw, xr, Z);
        const double dz = sd_shape_height(m, xr);
        dzmax = fmax(dzmax, dz);
        const double a_now = p->fluid_alpha + p->fluid_alpha_rate * k * p->fluid_dt;
        if (isnan(t_escape) && es.kl) {
            if (escape_passed(&es, xr)) t_escape = k * p->fluid_dt;
        } else if (isnan(t_escape) && dz > p->fluid_escape_dz)
            t_escape = k * p->fluid_dt;
        if (isfinite(t_escape) && isnan(a_escape)) {
            a_escape = a_now;
            z_escape = 0;
            for (int i = 0; i < m->nv; i++) z_escape += xr[3 * i + 2] / m->nv;
        }
        if (k % every == 0 || (p->fluid_stop_at_escape && isfinite(t_escape))) {
            if (sd_columns_reserve(col, B_NCOL, n, &ncap, 1024)) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
            double com[3];
            sd_swimmer_com(sw, com);
            const double row[B_NCOL] = {k * p->fluid_dt, com[2] - com0[2], dz, Z[2], sd_model_energy(md, xr, NULL, NULL)};
            for (int c = 0; c < B_NCOL; c++) {
                if (!isfinite(row[c])) { snprintf(err, errlen, "non-finite %s at t = %.6g", b_name[c], row[0]); rc = SD_ERROR; goto done; }
                col[c][n] = row[c];
            }
            n++;
            for (int i = 0; i < nm; i++) {
                double a = 0;
                for (int q = 0; q < n3; q++) a += vec[(size_t)i * n3 + q] * (xr[q] - x[q]);
                s1[i] += a; s2[i] += a * a;
            }
            samples++;
        }
        while (shown < 100 && k * 100 >= (shown + 1) * nsteps) {
            char what[128];
            snprintf(what, sizeof what, "t = %.4g, dz = %.3g R%s", k * p->fluid_dt, dz, isfinite(t_escape) ? ", escaped" : "");
            sd_progress_step(env->pr, what);
            shown++;
        }
        if (p->fluid_stop_at_escape && isfinite(t_escape)) break;
    }
    {
        char path[64];
        for (int c = 0; c < B_NCOL && !rc; c++) {
            snprintf(path, sizeof path, "brownian/%s", b_name[c]);
            if (sd_h5_series(h, path, col[c], (size_t)n, b_unit[c], b_desc[c])) rc = SD_ERROR;
        }
        double var[NM], want[NM];
        for (int i = 0; i < nm; i++) { var[i] = s2[i] / samples - pow(s1[i] / samples, 2); want[i] = p->fluid_kT / lam[i]; }
        if (!rc && (sd_h5_series(h, "brownian_modes/lambda", lam, (size_t)nm, "k_out", "the lowest Hessian eigenvalues of the start (the frame held)") ||
                    sd_h5_series(h, "brownian_modes/variance", var, (size_t)nm, "R^2", "the sampled variance of each mode's amplitude (every row)") ||
                    sd_h5_series(h, "brownian_modes/kT_over_lambda", want, (size_t)nm, "R^2", "k_BT / lambda: equipartition's variance")))
            rc = SD_ERROR;
        double com[3];
        sd_swimmer_com(sw, com);
        const bd_out o = {p, es.kl ? &es : NULL, t_escape, a_escape, z_escape, (k > nsteps ? nsteps : k) * p->fluid_dt, dzmax, com[2] - com0[2],
                          lam[0], var[0], want[0], w0, bd};
        if (!rc && write_results(h, &o)) rc = SD_ERROR;
        if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
    }
done:
    for (int c = 0; c < B_NCOL; c++) free(col[c]);
    free(x); free(xr); free(vec); free(es.X);
    sd_kl_free(es.kl);
    sd_bd_free(bd);
    sd_branch_free(b);
    return rc;
}
