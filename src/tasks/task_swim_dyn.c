/* The swim task with swim.integrator = "dynamic": the whole swelling cycle as dynamics.
 *
 * The swelling factor is a prescribed function of time, alpha(t) over the period T = swim.T_sw
 * (swim.profile: a linear ramp up and down, or a sine), and every free bead moves by the overdamped
 * constrained Rotne-Prager dynamics of the force-free swimmer (swim.h) for the whole cycle,
 * integrated by the variable-order BDF method of the snap (sd_bdf_step, absolute tolerance
 * swim.snap_tol). Nothing is released: the flat state, stable below alpha_c,f, turns unstable there
 * and its critical mode grows at a rate that itself grows with alpha - alpha_c,f, so at a finite
 * swelling rate the disk snaps later than alpha_c,f (a dynamic bifurcation delay); the dome's snap
 * back at its fold is delayed likewise.
 *
 * A perfectly flat, perfectly symmetric disk never leaves the invariant plane z = 0, so the scene
 * states its imperfection (swim.imperfection, swim.bias b):
 *   "bias": a static force field f = b H v, v the flat state's critical mode at alpha_c,f
 *           (largest free coordinate 1, mean z > 0: the dome towards +z as the paper assumes; or
 *           the spread over the lowest modes, swim.bias_modes) and H the Hessian of the flat state
 *           at alpha = 1, so that f bends the disk at alpha = 1 by b v (linear response). It is the energy term
 *           -f.x (energy.h), internal to the swimmer (the frame takes its reaction). The cycle
 *           starts from the biased equilibrium at alpha = 1. The bias also moves the static end of
 *           the flat branch: the biased branch (no longer flat) is followed by Newton in alpha
 *           from the tangent predictor to its fold, or to where it loses stability without one,
 *           located by bisection (alpha_end_bias).
 *   "seed": no force; the shape change b v applied once at t = 0, from the flat state.
 *
 * Output as the other protocols: swim/ (a row at every accepted BDF step and at the grid
 * t = k T / (2 swim.steps)), cycles/, shapes_cycle1/ (at the grid points of cycle 1),
 * snaps_cycle1/ (frames of cycle 1 whenever some bead has moved swim.snap_jump since the last frame,
 * which resolves the snaps whatever their duration), and results. Cycles are integrated until one
 * returns to its own start (max |x_end - x_start| < 1e-7 R): that cycle is the periodic stroke, its
 * net is the net per cycle, and with swim.periodic the remaining cycles repeat it.
 *
 * Where the disk snaps in the periodic cycle: where the shape height dz rises fastest
 * (alpha_snap_up) and, after that, falls fastest (alpha_snap_down; searched cyclically, so a snap
 * back delayed past the cycle's end is found at the start of the next). A snap is fast against the
 * swelling, so at all but the shortest periods this is a point inside it.
 */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branch.h"
#include "flatinst.h"
#include "growth.h"
#include "mesh.h"
#include "modes.h"
#include "swim.h"
#include "swim_cont.h"
#include "progress.h"

/* the rest's grid points per cycle (swim.rest > 0) */
#define SD_DYN_REST_POINTS 20

enum { D_T, D_TIME, D_ALPHA, D_ZCOM, D_DZ, D_H, D_GRAD, D_NCOL };
static const char *const d_name[D_NCOL] = {"t_over_Tsw", "t", "alpha", "z_com", "dz", "h_step", "grad_norm"};
static const char *const d_unit[D_NCOL] = {"T_sw", "eta R / k_out", "1", "R", "R", "eta R / k_out", "k_out R"};
static const char *const d_desc[D_NCOL] = {
    "time in periods (swim.T_sw)",
    "hydrodynamic time since the start",
    "swelling factor alpha(t)",
    "z of the centre of mass (mean bead position), relative to the start",
    "shape height max z - min z",
    "the BDF step that ended at this row",
    "|grad E|_2 over the free beads (the elastic, attraction and bias forces; 0 at an equilibrium)"};

typedef struct { double T, amax, rest; int profile; } alpha_law;

/* alpha(t): 1 -> alpha_max -> 1 in each period, then (swim.rest) alpha = 1 for the rest */
static double alpha_of_t(double t, const void *ctx)
{
    const alpha_law *L = ctx;
    double u;
    if (L->rest > 0) {
        const double tc = L->T + L->rest, tau = t - floor(t / tc) * tc;
        if (tau >= L->T) return 1.0;
        u = tau / L->T;
    } else {
        u = t / L->T;
        u -= floor(u);
    }
    const double f = L->profile == SD_PROFILE_SINE ? 0.5 * (1.0 - cos(2.0 * M_PI * u)) : (u <= 0.5 ? 2.0 * u : 2.0 - 2.0 * u);
    return 1.0 + (L->amax - 1.0) * f;
}

typedef struct {
    const sd_params *p;
    const sd_mesh *m;
    sd_model *md;
    sd_swimmer *sw;
    sd_progress *pr;
    sd_swim_snaprec *rec;
    int n3;
    double com0[3];
    int n, cap;
    double *col[D_NCOL];
    double *xs;            /* 3 nv scratch */
    double *xlast;         /* the last frame's shape (snap frames) */
    int modes_used;        /* modes the imperfection spans */
    double axi_amax;       /* the axisymmetry of the first cycle's shape at alpha_max */
    double zc_swell1;      /* z_com at the end of the first cycle's swelling (t = T_sw) */
    char err[512];
} dyn_t;

static double grad_free(dyn_t *c, const double *xr)
{
    double g2 = 0;
    sd_model_energy(c->md, xr, c->xs, NULL);
    for (int k = 0; k < c->n3; k++) if (!c->md->fixed[k]) g2 += c->xs[k] * c->xs[k];
    return sqrt(g2);
}

static int add_row(dyn_t *c, double t, double h)
{
    if (sd_columns_reserve(c->col, D_NCOL, c->n, &c->cap, 1024)) { snprintf(c->err, sizeof c->err, "out of memory"); return 1; }
    double com[3];
    sd_swimmer_com(c->sw, com);
    const double *xr = sd_swimmer_shape(c->sw);
    double row[D_NCOL] = {t / (c->p->T_sw + c->p->rest), t, c->md->alpha, com[2] - c->com0[2], sd_shape_height(c->m, xr), h, grad_free(c, xr)};
    for (int k = 0; k < D_NCOL; k++) {
        if (!isfinite(row[k])) { snprintf(c->err, sizeof c->err, "non-finite %s at t = %.6g eta R/k_out", d_name[k], t); return 1; }
        c->col[k][c->n] = row[k];
    }
    c->n++;
    return 0;
}

/* a snap frame of cycle 1 when some bead has moved swim.snap_jump since the last one (or at force = 1) */
static void frame(dyn_t *c, double t, int force)
{
    sd_swim_snaprec *r = c->rec;
    if (!r) return;
    const double *xr = sd_swimmer_shape(c->sw);
    double d = 0;
    for (int k = 0; k < c->n3; k++) d = fmax(d, fabs(xr[k] - c->xlast[k]));
    if (!force && d < c->p->snap_jump) return;
    memcpy(c->xlast, xr, sizeof(double) * (size_t)c->n3);
    if (r->n >= r->cap) { r->full = 1; return; }
    double com[3];
    sd_swimmer_com(c->sw, com);
    sd_swimmer_positions(c->sw, r->x + (size_t)r->n * c->n3);
    r->t[r->n] = t;
    r->st[r->n] = c->n - 1;
    r->al[r->n] = c->md->alpha;
    r->dz[r->n] = sd_shape_height(c->m, xr);
    r->zc[r->n] = com[2] - c->com0[2];
    r->n++;
}

/* H v at the state x (central differences of the analytic gradient along v; held coordinates 0) */
static int hess_times(dyn_t *c, const double *x, const double *v, double *hv)
{
    const int n3 = c->n3;
    const double eps = 1e-6;
    double *xp = calloc((size_t)n3 * 2, sizeof(double)), *gm = xp ? xp + n3 : NULL;
    if (!xp) return 1;
    for (int k = 0; k < n3; k++) xp[k] = x[k] + eps * v[k];
    sd_model_energy(c->md, xp, hv, NULL);
    for (int k = 0; k < n3; k++) xp[k] = x[k] - eps * v[k];
    sd_model_energy(c->md, xp, gm, NULL);
    for (int k = 0; k < n3; k++) hv[k] = c->md->fixed[k] ? 0.0 : (hv[k] - gm[k]) / (2 * eps);
    free(xp);
    return 0;
}

/* The linear entry-exit point of a one-time seed: the flat branch walked from alpha = 1 to alpha_max in
 * steps da (x1: its state at alpha = 1), the critical mode's stiffness lambda_v(alpha) = v.H v / v.v
 * along it, and the alpha > alpha_c,f where its integral from 1 returns to zero: a seed that decayed as
 * exp(-int mu dt) grows back to its size there (mu = -lambda_v times the mode's mobility, taken constant
 * along the flat branch; a ramp's dt = d alpha / r). NAN if it does not return below alpha_max. */
static double entry_exit(dyn_t *c, sd_flat_branch *f, const double *x1, const double *v, double da)
{
    const int n3 = c->n3;
    const double amax = c->p->swim_alpha_max;
    double *x = malloc(sizeof(double) * (size_t)n3), a = 1.0, I = 0, out = NAN;
    if (!x) return NAN;
    memcpy(x, x1, sizeof(double) * (size_t)n3);
    sd_model_set_alpha(c->md, 1.0);
    double l0 = sd_mode_stiffness(c->md, x, v);
    while (a < amax) {
        const double an = fmin(amax, a + da);
        if (sd_flat_branch_at(f, a, an, x, NULL)) break;
        sd_model_set_alpha(c->md, an);
        const double ln = sd_mode_stiffness(c->md, x, v), In = I + 0.5 * (l0 + ln) * (an - a);
        if (I > 0 && In <= 0) {
            /* the integral's zero in (a, an): lambda_v linear over the step */
            const double A = 0.5 * (ln - l0) / (an - a), B = l0;
            double u = an - a;
            if (fabs(A) > 0) {
                const double disc = B * B - 4 * A * I;
                if (disc >= 0) { const double u1 = (-B - sqrt(disc)) / (2 * A), u2 = (-B + sqrt(disc)) / (2 * A); u = (u1 >= 0 && u1 <= an - a) ? u1 : u2; }
            }
            out = a + u;
            break;
        }
        I = In; l0 = ln; a = an;
    }
    free(x);
    return out;
}

/* The snaps of one cycle (rows [r0, r1], r1 its last): the fastest rise of the shape height dz, and
 * after it (cyclically: a snap back delayed past the cycle's end is found at the start of the
 * next, the cycle being periodic) its fastest fall, each between two rows (the rate taken at the
 * midpoint in time); *tu, *td their times (in T, from the start), *au, *ad alpha there; NAN if the
 * height changes by less than dz_flat in the cycle. */
static void snap_points(const dyn_t *c, int cy, int r0, int r1, double dz_flat, const alpha_law *L, double *tu, double *au, double *td, double *ad)
{
    const double *dz = c->col[D_DZ], *tt = c->col[D_TIME];
    double lo = INFINITY, hi = -INFINITY, best = 0;
    *tu = *au = *td = *ad = NAN;
    for (int r = r0; r <= r1; r++) { lo = fmin(lo, dz[r]); hi = fmax(hi, dz[r]); }
    if (!(hi - lo > dz_flat)) return;
    int up = -1;
    for (int r = r0 + 1; r <= r1; r++) {
        const double rate = (dz[r] - dz[r - 1]) / (tt[r] - tt[r - 1]);
        if (rate > best) { best = rate; up = r; }
    }
    if (up < 0) return;
    double tq = 0.5 * (tt[up] + tt[up - 1]);
    *tu = (tq - cy * L->rest) / L->T;
    *au = alpha_of_t(tq, L);
    const int n = r1 - r0; /* intervals */
    int dn = -1;
    double worst = 0, tdn = 0;
    for (int q = 1; q < n; q++) {
        /* the interval ending at row up + q, wrapping from the cycle's end to its start */
        const int k = (up - r0 - 1 + q) % n, ra = r0 + k, rb = ra + 1;
        const double rate = (dz[rb] - dz[ra]) / (tt[rb] - tt[ra]);
        if (rate < worst) { worst = rate; dn = rb; tdn = 0.5 * (tt[ra] + tt[rb]) + (rb <= up ? L->T + L->rest : 0.0); }
    }
    if (dn < 0) return;
    /* a snap back flattens the dome: after the fall the height drops below a tenth of the cycle's
     * largest (else the disk stays curved, and the fastest fall is only the swelling's turn) */
    double after = INFINITY;
    for (int q = 0; q < n; q++) {
        const int r = r0 + (dn - r0 + q) % n;
        after = fmin(after, dz[r]);
        if (r == up - 1) break;
    }
    if (!(after < 0.1 * hi)) return;
    *td = (tdn - cy * L->rest) / L->T;
    *ad = alpha_of_t(tdn, L);
}

/* what the results need besides the run's state */
typedef struct {
    const double *cyc;
    int pc, periodic_cycle, integrated, end_fold;
    double ret_err, ret_last, ret_first, acf, a_end, lam_end, axi, slope, a_exit, fmax_b, lam1;
    double au, ad, tu, td, au1, tu1, ad1, dzmax, zmax1, w_setup, w_cycles, bead_radius;
    double pdz_lo, pdz_hi, pdz_top, pdz_end, spread_lo, spread_hi; /* the periodic cycle's heights; the nets' range (no periodic cycle) */
    long newton_it, flat_newton_it, bdf_steps, jacobians, step_changes;
} dyn_out;

/* The dynamic protocol's results. Returns 0, or non-zero. */
static int write_results(sd_h5 *h, const dyn_t *c, const dyn_out *o)
{
    const sd_params *p = c->p;
    const double rate = p->profile == SD_PROFILE_SINE ? M_PI * (p->swim_alpha_max - 1.0) / p->T_sw : 2.0 * (p->swim_alpha_max - 1.0) / p->T_sw;
    struct { const char *n; double v; const char *u, *d; } R[] = {
        {"dz_com_per_cycle", o->cyc[o->pc], "R", "net displacement per cycle: that of the periodic stroke (the first cycle that returned to its start; else the last cycle), negative = towards -z"},
        {"dz_com_cycle1", o->cyc[0], "R", "net displacement in the first cycle"},
        {"dz_com_all_cycles", c->col[D_ZCOM][c->n - 1], "R", "net displacement after all swim.cycles cycles"},
        {"cycles_to_periodic", o->periodic_cycle >= 0 ? (double)(o->periodic_cycle + 1) : NAN, "1", "the cycle whose shape first returned to its own start to 1e-7 R (1: the first cycle is already the periodic stroke)"},
        {"periodic_reached", o->periodic_cycle >= 0 ? 1.0 : 0.0, "1", "1: a cycle returned to its start to 1e-7 R; 0: none within swim.cycles (the results are the last cycle's)"},
        {"cycle_return_error", o->periodic_cycle >= 0 ? o->ret_err : o->ret_last, "R", "largest distance of a bead's shape position after the periodic cycle (else the last) from where it started"},
        {"cycles_integrated", (double)o->integrated, "1", "cycles integrated (swim.periodic: the others repeat the periodic stroke)"},
        {"period", p->T_sw, "eta R / k_out", "the swelling period swim.T_sw"},
        {"rest", p->rest > 0 ? p->rest : NAN, "eta R / k_out", "swim.rest: the rest at alpha = 1 after each swelling period (a cycle lasts period + rest)"},
        {"rest_return_error", p->rest > 0 ? o->ret_first : NAN, "R", "swim.rest: the largest distance of a bead's shape position at the end of the first cycle's rest from where the cycle started (below 1e-7 R: every cycle starts from the rest state)"},
        {"dz_com_swell_cycle1", p->rest > 0 ? c->zc_swell1 : NAN, "R", "swim.rest: the displacement of the first cycle's swelling period alone (the rest moves the disk by dz_com_cycle1 minus this)"},
        {"swelling_rate", rate, "1 / (eta R / k_out)", "d alpha / dt at alpha_c,f's side of the cycle: 2 (alpha_max - 1)/T for the ramp, its largest value pi (alpha_max - 1)/T for the sine"},
        {"alpha_c_f", o->acf, "1", "where the flat branch (no imperfection) loses stability, from this run's continuation (Brent on lambda_min)"},
        {"alpha_end_bias", o->a_end, "1", "where the biased branch ends (its fold, or where it loses stability), by natural continuation and bisection in this run"},
        {"end_bias_fold", isfinite(o->a_end) ? (double)o->end_fold : NAN, "1", "1: beyond alpha_end_bias Newton finds no equilibrium (a fold); 0: it finds an unstable one (the biased branch loses stability to another mode)"},
        {"lambda_end_bias", o->lam_end, "k_out", "lowest Hessian eigenvalue at the last stable point of the biased branch (0 at an exact fold)"},
        {"critical_mode_axisymmetry", o->axi, "1", "fraction of the imperfection's mode's z norm in its ring averages (the critical mode's, or the spread's)"},
        {"imperfection_modes", (double)c->modes_used, "1", "modes of the flat state at alpha_c,f the imperfection spans (swim.bias_modes, a cluster never cut)"},
        {"shape_axisymmetry_alpha_max", c->axi_amax, "1", "fraction of the z norm of the first cycle's shape at alpha_max in its ring averages (1: an axisymmetric dome)"},
        {"growth_slope", o->slope, "1 / (eta R / k_out)", "d mu / d alpha at alpha_c,f, mu the critical mode's growth rate under the constrained dynamics (-lambda_v' |v|^2 / v.P^-1 v): the s of the slow-passage estimate"},
        {"alpha_exit_seed", o->a_exit, "1", "imperfection = seed: the linear entry-exit point, where the integral of the critical mode's stiffness along the flat branch from alpha = 1 returns to zero"},
        {"bias", p->bias, "R", "the imperfection swim.bias (the largest bead deflection it gives at alpha = 1)"},
        {"bias_force_max", c->md->bias ? o->fmax_b : NAN, "k_out R", "the largest component of the bias force b H v"},
        {"bias_stiffness", o->lam1, "k_out", "the imperfection shape's stiffness v.H v / v.v in the flat state at alpha = 1 (the bias force is bias * H v)"},
        {"alpha_snap_up", o->au, "1", "alpha where the shape height rises fastest in the periodic cycle (the snap up)"},
        {"alpha_snap_down", o->ad, "1", "alpha where it falls fastest after that (the snap down; possibly in the next cycle's rise)"},
        {"phase_snap_up", isfinite(o->tu) ? o->tu - o->pc : NAN, "T_sw", "time of the snap up within the periodic cycle"},
        {"phase_snap_down", isfinite(o->td) ? o->td - o->pc : NAN, "T_sw", "time of the snap down within the periodic cycle (> 1: after its end)"},
        {"alpha_snap", o->au, "1", "alpha of the snap up (= alpha_snap_up)"},
        {"alpha_snap_up_cycle1", o->au1, "1", "alpha_snap_up of the first cycle (with imperfection = seed: the seed's own passage)"},
        {"phase_snap_up_cycle1", o->tu1, "T_sw", "its time in the first cycle"},
        {"alpha_snap_down_cycle1", o->ad1, "1", "alpha_snap_down of the first cycle"},
        {"delay_up", o->au - o->acf, "1", "alpha_snap_up - alpha_c,f"},
        {"delay_up_bias", o->au - o->a_end, "1", "alpha_snap_up - alpha_end_bias (the delay past the biased branch's end)"},
        {"dz_max", o->dzmax, "R", "largest shape height in the first cycle"},
        {"dz_min_periodic", o->pdz_lo, "R", "smallest shape height in the periodic cycle (else the last): above a tenth of dz_max_periodic the dome never flattens"},
        {"dz_max_periodic", o->pdz_hi, "R", "largest shape height in the periodic cycle (else the last)"},
        {"dz_top_periodic", o->pdz_top, "R", "shape height at the periodic cycle's top, alpha = alpha_max (t = T_sw / 2 into it)"},
        {"dz_end_periodic", o->pdz_end, "R", "shape height at the periodic cycle's end (its start: alpha = 1)"},
        {"dz_com_cycles_min", o->spread_lo, "R", "no periodic cycle within swim.cycles: the smallest net of the second half of the integrated cycles"},
        {"dz_com_cycles_max", o->spread_hi, "R", "the largest net of the same cycles (their spread)"},
        {"z_com_max_cycle1", o->zmax1, "R", "largest z_com in the first cycle"},
        {"bead_radius", o->bead_radius, "R", "bead radius a"},
        {"bdf_steps", (double)o->bdf_steps, "1", "BDF steps of all integrated cycles"},
        {"jacobians", (double)o->jacobians, "1", "Jacobians (Hessian and dense mobility map each) of all integrated cycles"},
        {"bdf_step_changes", (double)o->step_changes, "1", "BDF steps after which the step size changed (lengthened, or retried shorter): each moves the iteration matrix, which GSL's msbdf then factors again (swim.bdf_hold)"},
        {"newton_iterations", (double)(o->newton_it + o->flat_newton_it), "1", "Newton iterations of the set-up (the flat branch to alpha_c,f, the biased branch)"},
        {"mobility_products", (double)sd_swimmer_products(c->sw), "1", "mobility products in the whole run"},
        {"wall_setup", o->w_setup, "s", "wall time of the set-up: the continuation to alpha_c,f, the critical mode, the biased branch"},
        {"wall_cycle", o->integrated ? o->w_cycles / o->integrated : NAN, "s", "wall time per integrated cycle (the BDF integration)"},
        {"snap_frames_truncated", c->rec ? (double)c->rec->full : NAN, "1", "1: the snap frames' cap was reached and later frames were dropped"},
    };
    for (size_t q = 0; q < sizeof R / sizeof R[0]; q++)
        if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) return 1;
    return 0;
}

/* The scene's imperfection: the flat state's critical mode v at alpha_c,f (o->acf, by the flat
 * branch's walk from the swimmer's shape in steps da; xstart receives the flat state there), the
 * growth slope and entry-exit point where they hold, and the start x1 of the cycle at alpha = 1: the
 * biased equilibrium (swim.imperfection = "bias", bias the force b H v) or the flat state plus the
 * one-time seed b v. Fills the imperfection's fields of o. Returns 0, or non-zero (message in err). */
static int imperfection(dyn_t *c, sd_flatinst *fi, const sd_rings *rings, double da, double *x1, double *v, double *xstart,
                        double *bias, dyn_out *o, char *err, size_t errlen)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    sd_branch *bd = fi->fb.full;
    const sd_status st = sd_flatinst_walk(fi, sd_swimmer_shape(c->sw), da, p->swim_alpha_max, x1, xstart, &o->acf, NULL);
    if (st == SD_ERROR || (st == SD_OK && sd_flatinst_critical_mode(fi, xstart, rings, p->bias_modes, v, &c->modes_used))) {
        snprintf(err, errlen, "%s", fi->fb.err); return 1;
    }
    /* (the growth slope and the entry-exit point are the critical mode's: not for a spread) */
    if (isfinite(o->acf) && p->bias_modes == 1) o->slope = sd_flat_growth_slope(fi, c->sw, o->acf, xstart, v);
    /* (the entry-exit point in alpha holds for a constant rate: the ramp) */
    if (isfinite(o->acf) && p->bias_modes == 1 && p->imperfection == SD_IMPERFECTION_SEED && p->profile == SD_PROFILE_RAMP)
        o->a_exit = entry_exit(c, &fi->fb, x1, v, da);
    if (!isfinite(o->acf) && p->bias > 0) {
        snprintf(err, errlen, "the flat state stays stable up to alpha_max = %g: it has no critical mode to put the imperfection along "
                 "(swim.bias > 0); raise swim.alpha_max or set swim.bias = 0", p->swim_alpha_max);
        return 1;
    }
    o->axi = isfinite(o->acf) ? sd_mode_axisymmetry(rings, v) : NAN;
    sd_model_set_alpha(c->md, 1.0);
    if (p->bias > 0) {
        o->lam1 = sd_mode_stiffness(c->md, x1, v);
        if (!(o->lam1 > 0)) { snprintf(err, errlen, "the critical mode's stiffness at alpha = 1 is %.3g: the flat state at alpha = 1 is not stable", o->lam1); return 1; }
    }
    if (p->imperfection == SD_IMPERFECTION_BIAS && p->bias > 0) {
        /* f = b H v at the flat state at alpha = 1: its linear response there is the deflection b v */
        if (hess_times(c, x1, v, bias)) { snprintf(err, errlen, "out of memory"); return 1; }
        for (int k = 0; k < n3; k++) { bias[k] *= p->bias; o->fmax_b = fmax(o->fmax_b, fabs(bias[k])); }
        c->md->bias = bias;
        /* the cycle starts from the biased equilibrium at alpha = 1 */
        sd_newton_info ni = {0};
        char e[256] = "";
        /* (from the Hessian of the flat state at alpha = 1: the workspace's last one, at alpha_c,f, is singular) */
        if (sd_branch_hessian(bd, 1.0, x1, e, sizeof e) || sd_branch_newton(bd, 1.0, x1, p->newton_tol, 40, &ni, e, sizeof e)) {
            snprintf(err, errlen, "the biased equilibrium at alpha = 1: Newton did not converge (|g| = %.3g) %s", ni.gnorm, e); return 1;
        }
        o->newton_it += ni.iter;
        if (o->fmax_b > 10 * p->newton_tol) {
            if (sd_flatinst_biased_end(fi, x1, da, p->swim_alpha_max, &o->a_end, &o->lam_end, &o->end_fold, &o->newton_it) == SD_ERROR)
                fprintf(stderr, "%swarning: dynamic: the biased branch's end is not computed: %s\n", sd_msg_prefix(), fi->fb.err);
        } else
            fprintf(stderr, "%snote: dynamic: the bias force (%.2g) is below ten times continuation.newton_tol (%.2g): the biased branch's end is "
                    "not resolved and not computed; delays are measured from alpha_c,f\n", sd_msg_prefix(), o->fmax_b, p->newton_tol);
        sd_model_set_alpha(c->md, 1.0);
    } else if (p->bias > 0) {
        for (int k = 0; k < n3; k++) x1[k] += p->bias * v[k];
    }
    return 0;
}


/* The dynamic protocol's output: the swim/ columns, cycles/, the first cycle's shapes, the
 * imperfection and the results (o completed with the first cycle's largest heights). Returns 0, or
 * non-zero (sd_h5_error). */
static int write_output(sd_h5 *h, dyn_t *c, dyn_out *o, const int *cstart, const double *tauc, const double *v, const double *bias,
                        double *pos, const double *fld, int ns, const double *sal, const double *stt)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    /* with a rest a cycle is the period and the rest */
    const char *desc[D_NCOL];
    for (int k = 0; k < D_NCOL; k++) desc[k] = d_desc[k];
    if (p->rest > 0) desc[D_T] = "time in cycles (swim.T_sw plus swim.rest)";
    int rc = sd_swim_write_series(h, D_NCOL, d_name, d_unit, desc, c->col, (size_t)c->n, p->cycles, o->cyc, "bdf_steps", tauc, "1",
                                  "BDF steps of this cycle (a repeated periodic stroke: its own)");
    if (!rc && sd_swim_write_shapes(h, c->m, pos, fld, ns, sal, stt)) rc = 1;
    if (!rc && isfinite(o->acf) &&
        (sd_h5_series(h, "imperfection/mode", v, (size_t)n3, "1",
                      "the imperfection's shape: the flat state's critical mode at alpha_c,f, or the spread over its lowest modes (largest free coordinate 1)") ||
                (c->md->bias && sd_h5_series(h, "imperfection/force", bias, (size_t)n3, "k_out R", "the static bias force on each coordinate"))))
        rc = 1;
    double dzmax = 0, zmax1 = -INFINITY;
    for (int r = 0; r <= cstart[1]; r++) { dzmax = fmax(dzmax, c->col[D_DZ][r]); zmax1 = fmax(zmax1, c->col[D_ZCOM][r]); }
    o->dzmax = dzmax; o->zmax1 = zmax1;
    if (!rc && write_results(h, c, o)) rc = 1;
    return rc;
}

/* The first cycle's shape at grid point g of per: bead positions, the vertex fields (strain,
 * force, attraction energy), alpha and t / T. */
static void save_shape(dyn_t *c, int g, int per, double *pos, double *fld, double *sal, double *stt)
{
    const size_t nv = (size_t)c->m->nv, r0 = (size_t)g * c->n3;
    sd_swimmer_positions(c->sw, pos + r0);
    sd_swim_vertex_fields(c->md, sd_swimmer_shape(c->sw), c->xs, fld + r0, fld + r0 + nv, fld + r0 + 2 * nv);
    sal[g] = c->md->alpha;
    stt[g] = (double)g / per;
}

/* what one cycle of the dynamic protocol needs besides its state */
typedef struct {
    dyn_t *c;
    sd_bdf *bdf;
    const sd_rings *rings;
    double *pos, *fld, *sal, *stt; /* the first cycle's shapes on the output grid */
    int ns, per;                   /* shapes saved; grid points per cycle */
    double dgrid, w_cycles;        /* the grid step in time; the wall time of the integrated cycles */
} dyn_cycle_t;

/* Cycle cy of the dynamic protocol (sd_cycler's integrate): BDF steps to every grid point of the
 * cycle, a row per accepted step; the first cycle's shapes and snap frames recorded. *xc: its BDF
 * steps. Returns SD_OK, or the failure's code (a BDF step's, e.g. SD_MESH_FOLDED; SD_NOT_CONVERGED:
 * more than swim.max_steps; SD_ERROR) with err. */
static sd_status dyn_cycle(void *s, int cy, double *xc, char *err, size_t errlen)
{
    dyn_cycle_t *d = s;
    dyn_t *c = d->c;
    const sd_params *p = c->p;
    const int per = d->per;
    const double wc = omp_get_wtime();
    const long st0 = sd_bdf_steps(d->bdf);
    if (cy == 0) { save_shape(c, 0, per, d->pos, d->fld, d->sal, d->stt); d->ns = 1; }
    const int nrest = p->rest > 0 ? SD_DYN_REST_POINTS : 0;
    for (int g = 1; g <= per + nrest; g++) {
        /* (the swelling's grid, then the rest's: nrest equal steps from T_sw to T_sw + rest) */
        const double tg = nrest == 0 ? (cy * per + g) * d->dgrid
                          : cy * (p->T_sw + p->rest) + (g <= per ? g * d->dgrid : p->T_sw + p->rest * (g - per) / nrest);
        double t = c->col[D_TIME][c->n - 1], hs;
        while (t < tg) {
            char e[512];
            sd_status r = sd_bdf_step(d->bdf, tg, &t, &hs, e, sizeof e);
            if (r) { snprintf(err, errlen, "cycle %d, t = %.5f T, alpha = %.6f: %s", cy + 1, t / p->T_sw, c->md->alpha, e); return r; }
            if (sd_bdf_steps(d->bdf) - st0 > p->max_steps) {
                snprintf(err, errlen, "cycle %d: more than swim.max_steps = %ld BDF steps", cy + 1, p->max_steps); return SD_NOT_CONVERGED;
            }
            if (add_row(c, t, hs)) { snprintf(err, errlen, "%s", c->err); return SD_ERROR; }
            if (cy == 0) frame(c, t, 0);
        }
        if (cy == 0 && 2 * g == per) c->axi_amax = sd_mode_axisymmetry(d->rings, sd_swimmer_shape(c->sw));
        if (cy == 0 && g == per) c->zc_swell1 = c->col[D_ZCOM][c->n - 1];
        if (g > per) continue; /* (the rest: no shapes, no progress steps) */
        if (cy == 0) { save_shape(c, g, per, d->pos, d->fld, d->sal, d->stt); d->ns = g + 1; }
        char what[160];
        snprintf(what, sizeof what, "cycle %d alpha=%.5f z_com=%.4e dz=%.4f (%ld BDF steps)", cy + 1, c->md->alpha, c->col[D_ZCOM][c->n - 1], c->col[D_DZ][c->n - 1],
                 sd_bdf_steps(d->bdf) - st0);
        sd_progress_step(c->pr, what);
    }
    d->w_cycles += omp_get_wtime() - wc;
    *xc = (double)(sd_bdf_steps(d->bdf) - st0);
    return SD_OK;
}

sd_status sd_swim_dynamic(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen)
{
    const sd_params *p = env->p;
    dyn_t c = {.p = p, .m = env->m, .md = env->md, .sw = env->sw, .pr = env->pr, .rec = env->rec, .axi_amax = NAN, .zc_swell1 = NAN};
    const int n3 = c.n3 = 3 * c.m->nv;
    const double da = (p->swim_alpha_max - 1.0) / p->swim_steps;
    alpha_law L = {p->T_sw, p->swim_alpha_max, p->rest, p->profile};
    sd_status rc = SD_OK;
    sd_flatinst *fi = NULL;
    sd_bdf *bdf = NULL;
    sd_rings rings = {0};
    double *x1 = malloc(sizeof(double) * (size_t)n3), *v = malloc(sizeof(double) * (size_t)n3), *bias = calloc((size_t)n3, sizeof(double));
    double *xstart = malloc(sizeof(double) * (size_t)n3);
    const int per = 2 * p->swim_steps;
    double *pos = malloc(sizeof(double) * (size_t)(per + 1) * n3), *fld = malloc(sizeof(double) * (size_t)(per + 1) * n3);
    double *sal = malloc(sizeof(double) * (size_t)(per + 1)), *stt = malloc(sizeof(double) * (size_t)(per + 1));
    double *cyc = calloc((size_t)p->cycles, sizeof(double)), *tauc = calloc((size_t)p->cycles, sizeof(double));
    int *cstart = malloc(sizeof(int) * (size_t)(p->cycles + 1));
    c.xs = malloc(sizeof(double) * (size_t)n3);
    c.xlast = malloc(sizeof(double) * (size_t)n3);
    if (!x1 || !v || !bias || !xstart || !pos || !fld || !sal || !stt || !cyc || !tauc || !cstart || !c.xs || !c.xlast ||
        sd_rings_init(&rings, c.m, p->n_B / 4 > 4 ? p->n_B / 4 : 4)) {
        snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done;
    }
    /* the flat branch: its tangent from the full Hessian, one eigenvalue per point */
    fi = sd_flatinst_create(c.md, SD_FLAT_TANGENT_FULL, 1, p->newton_tol);
    if (!fi) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    const double w0 = omp_get_wtime();

    /* ---- the imperfection ---- */
    dyn_out o = {.acf = NAN, .lam1 = NAN, .a_end = NAN, .lam_end = NAN, .slope = NAN, .a_exit = NAN, .end_fold = -1};
    if (imperfection(&c, fi, &rings, da, x1, v, xstart, bias, &o, err, errlen)) { rc = SD_ERROR; goto done; }
    const double w_setup = omp_get_wtime() - w0;
    {
        const double Z0[3] = {0, 0, 0};
        sd_swimmer_set_state(c.sw, x1, Z0);
    }
    sd_swimmer_com(c.sw, c.com0);
    sd_swimmer_set_progress(c.sw, NULL);

    /* ---- the cycles ---- */
    bdf = sd_bdf_create(c.sw, alpha_of_t, &L, 0.0, p->snap_tol, err, errlen);
    if (!bdf) { rc = SD_ERROR; goto done; }
    if (add_row(&c, 0.0, 0.0)) { snprintf(err, errlen, "%s", c.err); rc = SD_ERROR; goto done; }
    memcpy(c.xlast, sd_swimmer_shape(c.sw), sizeof(double) * (size_t)n3);
    if (c.rec) frame(&c, 0.0, 1);
    dyn_cycle_t dc = {&c, bdf, &rings, pos, fld, sal, stt, 0, per, p->T_sw / per, 0.0};
    const sd_cycler C = {&dc, dyn_cycle, c.col, D_NCOL, &c.n, &c.cap, D_T, D_ZCOM, D_TIME, p->T_sw + p->rest, 0, per, n3};
    sd_cycles_info ci = {.cstart = cstart};
    if ((rc = sd_swim_cycles(p, c.sw, c.pr, &C, cyc, tauc, &ci, err, errlen))) goto done;
    const int ns = dc.ns, periodic_cycle = ci.periodic, integrated = ci.integrated;
    const double ret_err = ci.ret_periodic, ret_last = ci.ret_last, w_cycles = dc.w_cycles;
    o.ret_first = ci.ret_first;
    if (p->rest > 0 && !(ci.ret_first < 1e-7))
        fprintf(stderr, "%swarning: dynamic: after the rest swim.rest = %g the shape is %.3g R from the cycle's start (more than 1e-7 R): "
                "the cycles do not start from the rest state (raise swim.rest)\n", sd_msg_prefix(), p->rest, ci.ret_first);
    if (periodic_cycle < 0)
        fprintf(stderr, "%swarning: dynamic: no cycle of %d returned to its start to 1e-7 R (the last by %.3g R): the stroke is not yet periodic; "
                "the results are the last cycle's (raise swim.cycles)\n", sd_msg_prefix(), p->cycles, ret_last);
    const int pc = periodic_cycle >= 0 ? periodic_cycle : integrated - 1;
    double tu, au, td, ad, tu1, au1, td1, ad1;
    snap_points(&c, pc, cstart[pc], cstart[pc + 1], p->dz_flat, &L, &tu, &au, &td, &ad);
    snap_points(&c, 0, cstart[0], cstart[1], p->dz_flat, &L, &tu1, &au1, &td1, &ad1);
    {
        o.cyc = cyc; o.pc = pc; o.periodic_cycle = periodic_cycle; o.integrated = integrated; o.ret_err = ret_err; o.ret_last = ret_last;
        o.au = au; o.ad = ad; o.tu = tu; o.td = td; o.au1 = au1; o.tu1 = tu1; o.ad1 = ad1;
        o.w_setup = w_setup; o.w_cycles = w_cycles; o.bead_radius = env->st->a;
        /* the periodic cycle's heights: its range, at its top and at its end */
        const double *dz = c.col[D_DZ], *tt = c.col[D_TIME];
        const double ttop = tt[cstart[pc]] + 0.5 * p->T_sw;
        o.pdz_lo = INFINITY; o.pdz_hi = -INFINITY; o.pdz_top = NAN; o.pdz_end = dz[cstart[pc + 1]];
        for (int r = cstart[pc] + 1; r <= cstart[pc + 1]; r++) {
            o.pdz_lo = fmin(o.pdz_lo, dz[r]); o.pdz_hi = fmax(o.pdz_hi, dz[r]);
            if (isnan(o.pdz_top) && tt[r] >= ttop - 1e-9 * p->T_sw) o.pdz_top = dz[r];
        }
        o.spread_lo = o.spread_hi = NAN;
        if (periodic_cycle < 0)
            for (int k = integrated / 2; k < integrated; k++) {
                o.spread_lo = isnan(o.spread_lo) ? cyc[k] : fmin(o.spread_lo, cyc[k]);
                o.spread_hi = isnan(o.spread_hi) ? cyc[k] : fmax(o.spread_hi, cyc[k]);
            }
        o.flat_newton_it = fi->fb.newton_it; o.bdf_steps = sd_bdf_steps(bdf); o.jacobians = sd_bdf_jacobians(bdf); o.step_changes = sd_bdf_step_changes(bdf);
        if (write_output(h, &c, &o, cstart, tauc, v, bias, pos, fld, ns, sal, stt)) { snprintf(err, errlen, "%s", sd_h5_error(h)); rc = SD_ERROR; }
    }
done:
    c.md->bias = NULL;
    sd_bdf_free(bdf);
    sd_flatinst_free(fi);
    sd_rings_free(&rings);
    for (int k = 0; k < D_NCOL; k++) free(c.col[k]);
    free(x1); free(v); free(bias); free(xstart); free(pos); free(fld); free(sal); free(stt); free(cyc); free(tauc); free(cstart);
    free(c.xs); free(c.xlast);
    return rc;
}
