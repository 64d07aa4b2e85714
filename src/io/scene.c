/* scene: parse and validate libconfig scene files against one parameter table.
 *
 * The table `params` below is the single source of truth for every key: its
 * section, name, type, storage in sd_params, range, default, unit and meaning.
 * Parsing, validation, sd_scene_print_keys and sd_scene_write_h5 all walk it.
 */
#include "scene.h"
#include "io.h"

#include <errno.h>
#include <libconfig.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---------------------------------------------------------------- the table */

typedef enum {
    PT_INT,    /* int field */
    PT_LONG,   /* long field */
    PT_DOUBLE, /* double field */
    PT_BOOL,   /* int field, 0/1 */
    PT_ENUM,   /* int field (or sd_task), index into enums[] */
    PT_DLIST,  /* double array + int count */
    PT_ILIST,  /* int array + int count */
    PT_ELIST   /* int array of enum indices + int count */
} ptype;

typedef struct {
    const char *section; /* "" for top level */
    const char *name;
    ptype type;
    const char *const *enums; /* NULL-terminated allowed strings for PT_ENUM / PT_ELIST */
    size_t off;               /* offsetof the value (or the array) in sd_params */
    size_t count_off;         /* offsetof the count, lists only */
    int has_min, min_incl;
    double min;
    int has_max, max_incl;
    double max;
    int required; /* no default: must be given */
    double def;   /* default (lists: a single-element list holding def; enums: index) */
    const char *unit;
    const char *doc;
} pdef;

static const char *const task_names[] = {"sweep", "critical", "swim", "beads9", "flow", NULL};
static const char *const mobility_names[] = {"rpy", "paper", NULL};
static const char *const integrator_names[] = {"euler", "rkf45", "quasistatic", "continuation", "dynamic", "brownian", "kramers", "curve", NULL};
static const char *const curve_param_names[] = {"epsilon", "gamma_FvK", NULL};
static const char *const spacing_names[] = {"linear", "log", NULL};
static const char *const profile_names[] = {"ramp", "sine", NULL};
static const char *const imperfection_names[] = {"bias", "seed", NULL};
static const char *const fluid_mobility_names[] = {"hydrodynamic", "free_draining", NULL};
static const char *const fluid_escape_names[] = {"height", "saddle", NULL};
static const char *const seed_mode_names[] = {"axisymmetric", "lowest", "nonaxisymmetric", NULL};
static const char *const release_names[] = {"instability", "alpha", "max", "paper", "fraction", NULL};
static const char *const kappa_names[] = {"k_out", "k_in", NULL};
static const char *const swell_names[] = {"inner_outer", "homogeneous", NULL};
static const char *const state3_names[] = {"snap_back", "alpha_max", NULL};
static const char *const weight_names[] = {"vertex_area", "star_area", NULL};
static const char *const hold_names[] = {"pinned", "clamped", NULL};
static const char *const snap_names[] = {"tolerance", "arrive", NULL};
static const char *const method_names[] = {"kicks", "continuation", NULL};

#define OFF(f) offsetof(sd_params, f)
#define INCL(lo, hi) 1, 1, (lo), 1, 1, (hi)
#define EXCL(lo, hi) 1, 0, (lo), 1, 0, (hi)
#define EXCL_INCL(lo, hi) 1, 0, (lo), 1, 1, (hi)
#define NORANGE 0, 0, 0.0, 0, 0, 0.0

static const pdef params[] = {
    {"", "task", PT_ENUM, task_names, OFF(task), 0, NORANGE, 1, 0, "",
     "What to compute: \"sweep\" = quasi-static alpha sweeps (fig 5), \"critical\" = alpha_c,e of the flat state by root finding (fig 6)."},

    {"mesh", "n_B", PT_INT, NULL, OFF(n_B), 0, INCL(6, 2000), 0, 120, "",
     "Number of boundary vertices of the disk mesh."},
    {"mesh", "R_in", PT_DOUBLE, NULL, OFF(R_in), 0, EXCL(0.05, 0.95), 0, 0.5, "R_out",
     "Radius of the inner disk."},

    {"material", "k_in_over_k_out", PT_DOUBLE, NULL, OFF(k_ratio), 0, INCL(1e-3, 1e3), 0, 1, "",
     "Spring-constant ratio k_in / k_out of inner to outer disk."},
    {"material", "gamma_FvK", PT_DOUBLE, NULL, OFF(gamma_FvK), 0, INCL(1, 1e8), 0, 600, "",
     "Foppl-von Karman number Y_2D R^2 / kappa_B."},
    {"material", "kappa_from", PT_ENUM, kappa_names, OFF(kappa_from_in), 0, NORANGE, 0, 0, "",
     "Which disk's Y_2D sets kappa_B through gamma_FvK: \"k_out\" or \"k_in\"."},

    {"swelling", "mode", PT_ENUM, swell_names, OFF(swell_mode), 0, NORANGE, 0, 0, "",
     "\"inner_outer\": rest lengths x alpha on the inner disk, x 1/alpha on the annulus; \"homogeneous\": x alpha everywhere (framed disk)."},

    {"frame", "enabled", PT_BOOL, NULL, OFF(framed), 0, NORANGE, 0, 0, "",
     "A framed disk: its rim held in a rigid, undeformable frame (how: frame.hold)."},
    {"frame", "hold", PT_ENUM, hold_names, OFF(frame_slope), 0, NORANGE, 0, 0, "",
     "What the frame holds: \"pinned\" = the rim vertices' positions (the slope at the rim is free), \"clamped\" = also the next ring of vertices (zero slope)."},
    {"frame", "attraction", PT_BOOL, NULL, OFF(attraction), 0, NORANGE, 0, 0, "",
     "Attract the vertices of the central region r < R_c to the frame plane with the shifted Lennard-Jones potential v_pot(z)."},
    {"frame", "epsilon", PT_DOUBLE, NULL, OFF(lj_epsilon), 0, INCL(0, 1), 0, 7.3e-7, "k_out R_out^2 / R_out^2",
     "Depth of v_pot, an energy per unit area: E_pot = sum_i w_i v_pot(z_i)."},
    {"frame", "sigma", PT_DOUBLE, NULL, OFF(lj_sigma), 0, EXCL_INCL(0, 1), 0, 0.01, "R_out",
     "Range of v_pot; v_pot diverges at z = -2^(1/6) sigma."},
    {"frame", "R_c", PT_DOUBLE, NULL, OFF(R_c), 0, EXCL_INCL(0, 1), 0, 0.2, "R_out",
     "Radius of the attractive central region A_c (reference positions)."},
    {"frame", "weight", PT_ENUM, weight_names, OFF(lj_weight_star), 0, NORANGE, 0, 0, "",
     "Vertex weight w_i in E_pot: \"vertex_area\" = A_i/3 (the area a vertex represents), \"star_area\" = A_i (as printed)."},

    {"relax", "delta_max", PT_DOUBLE, NULL, OFF(delta_max), 0, INCL(0, 0.1), 0, 5e-4, "R_out",
     "Amplitude bound |delta_i| <= delta_max of the random kick before relaxation."},
    {"relax", "grad_tol", PT_DOUBLE, NULL, OFF(grad_tol), 0, INCL(1e-14, 1), 0, 1e-8, "k_out R_out",
     "The minimiser stops when |grad E|_2 < grad_tol."},
    {"relax", "max_iter", PT_INT, NULL, OFF(max_iter), 0, INCL(1, 10000000), 0, 200000, "",
     "Maximum minimiser iterations per point."},
    {"relax", "seed", PT_LONG, NULL, OFF(seed), 0, INCL(0, 2147483647), 0, 1, "",
     "Seed of the random number generator."},

    {"sweep", "d_alpha", PT_DOUBLE, NULL, OFF(d_alpha), 0, INCL(1e-6, 0.1), 0, 1e-3, "",
     "Step in alpha between successive sweep points."},
    {"sweep", "alpha_max", PT_DOUBLE, NULL, OFF(alpha_max), 0, INCL(1, 2), 0, 1.05, "",
     "Upper end of the alpha > 1 sweep (1 skips that direction)."},
    {"sweep", "alpha_min", PT_DOUBLE, NULL, OFF(alpha_min), 0, INCL(0.5, 1), 0, 0.95, "",
     "Lower end of the alpha < 1 sweep (1 skips that direction)."},
    {"sweep", "hessian", PT_BOOL, NULL, OFF(hessian), 0, NORANGE, 0, 1, "",
     "Compute the lowest Hessian eigenvalue lambda_min at every sweep point."},
    {"sweep", "save_shapes", PT_BOOL, NULL, OFF(save_shapes), 0, NORANGE, 0, 1, "",
     "Write the vertex positions of every sweep point (datasets <leg>/positions, one row per point)."},
    {"sweep", "dz_flat", PT_DOUBLE, NULL, OFF(dz_flat), 0, EXCL_INCL(0, 1), 0, 1e-3, "R_out",
     "A shape whose height range dz is below this counts as flat."},
    {"sweep", "lambda_tol", PT_DOUBLE, NULL, OFF(lambda_tol), 0, EXCL_INCL(0, 1), 0, 1e-7, "k_out",
     "lambda_min below -lambda_tol counts as unstable."},
    {"sweep", "method", PT_ENUM, method_names, OFF(sweep_method), 0, NORANGE, 0, 0, "",
     "\"kicks\": at each alpha a random kick and a minimisation from the previous state (the paper's protocol: the stable states a sweep finds); \"continuation\": every equilibrium branch, stable and unstable, followed by Newton and pseudo-arclength continuation: the flat branch on the alpha grid, its bifurcation points (lowest Hessian eigenvalue = 0) by Brent's method, the branches born there (branch switching along the critical mode), their folds, the energy barriers (group continuation, barrier)."},

    {"continuation", "newton_tol", PT_DOUBLE, NULL, OFF(newton_tol), 0, INCL(1e-14, 1e-4), 0, 1e-12, "k_out R_out",
     "Newton iterations (every continuation: the sweep's and the swim's branches, the snaps' new states, the dynamic and kramers protocols' equilibria) stop when |grad E|_2 over the free coordinates is below this."},

    {"stokes", "a_over_l0", PT_DOUBLE, NULL, OFF(a_over_l0), 0, EXCL_INCL(0, 1), 0, 0.1, "l0",
     "Bead radius a in units of the mesh spacing l0 = 2 pi R_out / n_B (the paper: a = 2 pi R_out/(10 n_B), i.e. 0.1)."},
    {"stokes", "mobility", PT_ENUM, mobility_names, OFF(mobility), 0, NORANGE, 0, 0, "",
     "\"rpy\": standard Rotne-Prager-Yamakawa pair term a^3/(2r^3) (regularised for overlaps); \"paper\": a^3/(4r^3) as printed (overlaps refused)."},

    {"swim", "cycles", PT_INT, NULL, OFF(cycles), 0, INCL(1, 1000), 0, 10, "",
     "Number of swelling cycles alpha: 1 -> alpha_max -> 1."},
    {"swim", "steps", PT_INT, NULL, OFF(swim_steps), 0, INCL(2, 100000), 0, 200, "",
     "Alpha steps each way per cycle."},
    {"swim", "alpha_max", PT_DOUBLE, NULL, OFF(swim_alpha_max), 0, EXCL_INCL(1, 2), 0, 1.1, "",
     "Largest swelling factor of the cycle."},
    {"swim", "integrator", PT_ENUM, integrator_names, OFF(integrator), 0, NORANGE, 0, 0, "",
     "\"euler\": explicit overdamped dynamics with fixed dt (as in the paper); \"rkf45\": adaptive Runge-Kutta-Fehlberg with error control (GSL); \"quasistatic\": the limit force_tol -> 0 of either: equilibrium shapes by minimisation, the swimmer moved by force-free kinematics, and only the snap integrated (rkf45); \"continuation\": the equilibrium branches followed by Newton continuation (pseudo-arclength through the fold), the swimmer moved by force-free kinematics along them, the snaps released where swim.release says, seeded along the unstable mode and integrated by an implicit BDF method until they arrive; \"dynamic\": alpha a prescribed function of time over the period swim.T_sw (swim.profile) and the whole cycle integrated as overdamped constrained Rotne-Prager dynamics by the implicit BDF method with error control (swim.snap_tol); nothing is released, the disk snaps when its dynamics make it, from the imperfection swim.bias (swim.imperfection); \"brownian\": one Brownian trajectory at fixed alpha (fluid.*); \"kramers\": the Kramers-Langer rates across the band, no trajectory; \"curve\": the band's two ends alpha_c,f and alpha_c3,f continued in a second parameter (curve.*), no trajectory."},
    {"swim", "release", PT_ENUM, release_names, OFF(release), 0, NORANGE, 0, 0, "",
     "continuation: where the flat state is released on the way up. \"instability\": at alpha_c,f, where it loses stability (a noiseless disk); \"alpha\": at swim.release_alpha (a snap delayed by a finite rate or by a numerical protocol; below alpha_c,f, inside the band where the flat state is still stable, a thermal snap: the disk crosses the saddle, the climb the relaxation saddle -> flat reversed); \"max\": at alpha_max; \"fraction\": at alpha_c,f + swim.release_fraction (alpha_max - alpha_c,f); \"paper\": the paper's protocol (kicks and minimisations, as swim.integrator = \"quasistatic\")."},
    {"swim", "release_fraction", PT_DOUBLE, NULL, OFF(release_fraction), 0, INCL(0, 1), 0, 0.5, "",
     "continuation, release = \"fraction\": where between alpha_c,f (0) and alpha_max (1) the flat state is released."},
    {"swim", "release_alpha", PT_DOUBLE, NULL, OFF(release_alpha), 0, EXCL_INCL(1, 2), 0, 1.05, "",
     "continuation, release = \"alpha\": the swelling factor at which the flat state is released."},
    {"swim", "seed_amp", PT_DOUBLE, NULL, OFF(seed_amp), 0, EXCL_INCL(0, 0.1), 0, 1e-3, "R_out",
     "continuation: a snap starts from the state that lost stability plus this much (largest bead displacement) of its unstable mode, signed so that the dome points to +z."},
    {"swim", "seed_break", PT_DOUBLE, NULL, OFF(seed_break), 0, INCL(0, 1), 0, 0, "",
     "continuation: the part of a field without any symmetry of the lattice added to the seed of a snap up, relative to its unstable mode (the field's component orthogonal to the mode, scaled to this fraction of the mode's size). 0: the mode alone; a mode that keeps a symmetry of the lattice then starts a path that stays in that symmetry and can run into a saddle, which it leaves as rounding decides (the run counts it: snap_stalls). A small value (1e-3) makes that symmetry breaking part of the scene, the same on every machine."},
    {"swim", "seed_mode", PT_ENUM, seed_mode_names, OFF(seed_mode), 0, NORANGE, 0, 0, "",
     "continuation: which unstable mode seeds a snap when several are unstable: \"axisymmetric\" (the one with the largest axisymmetric part: the dome), \"lowest\" (the most unstable, whatever its shape) or \"nonaxisymmetric\" (the one with the smallest axisymmetric part, to see what the others give). Modes of equal eigenvalue (pairs, on the symmetric lattice) count as one, represented by the projection of a field without symmetry (src/solvers/modes.h), so the seed is the same on every machine."},
    {"swim", "snap_tol", PT_DOUBLE, NULL, OFF(snap_tol), 0, INCL(1e-14, 1e-2), 0, 1e-10, "R_out",
     "continuation: absolute error tolerance of the BDF integration of a snap, on every bead coordinate and the frame's position; dynamic: of the whole cycle's."},
    {"swim", "bdf_hold", PT_DOUBLE, NULL, OFF(bdf_hold), 0, INCL(1, 5), 0, 3, "",
     "continuation, dynamic: the BDF integration's step grows only when its error estimate allows a step at least this factor longer, else the step is kept, and with it the factored iteration matrix (GSL's msbdf factors I - gamma J again whenever the step has changed by 20 %). 1: GSL's standard control, which lets the step grow whenever it may. It moves the results as much as the error tolerance swim.snap_tol lets them move (docs/accuracy.md)."},
    {"swim", "arrive_tol", PT_DOUBLE, NULL, OFF(arrive_tol), 0, EXCL_INCL(0, 0.1), 0, 1e-6, "R_out",
     "continuation: a snap has arrived when no bead is farther than this from the Newton-converged new state; the rest is bridged by force-free kinematics."},
    {"swim", "periodic", PT_BOOL, NULL, OFF(periodic), 0, NORANGE, 0, 1, "",
     "continuation: the protocol is deterministic and the shape dynamics does not depend on where the swimmer is, so once cycle 1 has returned to its starting shape (checked: cycle_return_error, to 1e-7 R) cycles 2..N repeat it exactly, translated; true writes them as cycle 1's rows shifted by its net displacement (only cycle 1 is integrated), false integrates every cycle. dynamic: cycles are integrated until one returns to its own start (to 1e-7 R; at short periods the shape may still be relaxing when the next cycle begins), and that cycle, the periodic stroke, is repeated for the rest (true) or every cycle is integrated (false)."},
    {"swim", "permeability", PT_BOOL, NULL, OFF(permeability), 0, NORANGE, 0, 0, "",
     "also compute the permeability |j_S/j_P| of the flat bead disk translating broadside (eq. jS) at n_B = 40, 60, 80, 100, 120 with this scene's a/l0 and mobility (results permeability_nB*, series permeability/*): five dense solves of up to 4143 unknowns, a few seconds, the same for every run of a scene; fig 10's own run computes it for the report."},
    {"swim", "T_sw", PT_DOUBLE, NULL, OFF(T_sw), 0, INCL(0, 1e13), 0, 0, "eta R_out / k_out",
     "The swelling period. euler, rkf45, quasistatic: 0 = quasi-static alpha steps (the paper's protocol); > 0: continuously driven mode, one cycle lasts T_sw and alpha changes during the dynamics (RKF45), kicks at the same alpha steps. dynamic: the period of alpha(t) (required, > 0)."},
    {"swim", "rest", PT_DOUBLE, NULL, OFF(rest), 0, INCL(0, 1e13), 0, 0, "eta R_out / k_out",
     "dynamic: a rest at alpha = 1 of this length after each swelling period T_sw, so that a cycle lasts T_sw + rest: long enough, each cycle starts from the rest state (the stroke from rest; the run checks that the first cycle returned to its start to 1e-7 R: rest_return_error, cycles_to_periodic = 1). 0: the cycles back to back (the periodic stroke, reached after a few cycles at short periods)."},
    {"swim", "profile", PT_ENUM, profile_names, OFF(profile), 0, NORANGE, 0, 0, "",
     "dynamic: the swelling's time dependence over one period T: \"ramp\": alpha rises linearly from 1 to alpha_max in T/2 and falls back in T/2 (a constant rate 2 (alpha_max - 1)/T); \"sine\": alpha = 1 + (alpha_max - 1)(1 - cos 2 pi t/T)/2."},
    {"swim", "imperfection", PT_ENUM, imperfection_names, OFF(imperfection), 0, NORANGE, 0, 0, "",
     "dynamic: what takes a perfectly symmetric flat disk off the invariant plane z = 0. \"bias\": a static force field along the flat state's critical mode at alpha_c,f (a disk that is never perfectly flat; it acts between disk and frame, so the swimmer stays force-free), of the size that bends the disk at alpha = 1 by swim.bias along that mode (the force b H v: its linear response, largest bead); \"seed\": no force, the same shape change swim.bias applied once at t = 0 (a check of the integrator: the slow passage then remembers the seed)."},
    {"swim", "bias_modes", PT_INT, NULL, OFF(bias_modes), 0, INCL(1, 8), 0, 1, "",
     "dynamic: how many of the flat state's lowest modes at alpha_c,f the imperfection is spread over, at equal shares (a degenerate pair as the projection of a field without symmetry, src/solvers/modes.h; a pair is never cut). 1: the critical mode alone; past alpha_c,f more modes turn unstable, and this lets them compete."},
    {"swim", "bias", PT_DOUBLE, NULL, OFF(bias), 0, INCL(0, 0.1), 0, 1e-6, "R_out",
     "dynamic: the imperfection's size, as the largest bead's deflection it produces at alpha = 1 (swim.imperfection). 0: none (the flat state then never leaves z = 0)."},
    {"swim", "snap_jump", PT_DOUBLE, NULL, OFF(snap_jump), 0, EXCL_INCL(0, 1), 0, 0.01, "R_out",
     "quasistatic: an alpha step whose minimised shape moves some bead by more than this is a snap and is integrated dynamically."},
    {"swim", "dt", PT_DOUBLE, NULL, OFF(dt), 0, EXCL_INCL(0, 1e3), 0, 0.02, "eta R_out / k_out",
     "Euler time step (RKF45: the first trial step)."},
    {"swim", "rk_tol", PT_DOUBLE, NULL, OFF(rk_tol), 0, INCL(1e-14, 1e-2), 0, 1e-7, "R_out",
     "RKF45 absolute error tolerance per step."},
    {"swim", "force_tol", PT_DOUBLE, NULL, OFF(force_tol), 0, EXCL_INCL(0, 1), 0, 1e-4, "k_out R_out",
     "After each alpha step the dynamics runs until sum_i |f_i| < force_tol."},
    {"swim", "max_steps", PT_LONG, NULL, OFF(max_steps), 0, INCL(1, 1e10), 0, 1e8, "",
     "Integrator steps allowed per alpha step before the run stops with an error."},
    {"swim", "snap", PT_ENUM, snap_names, OFF(snap_arrive), 0, NORANGE, 0, 1, "",
     "quasistatic: how a snap is integrated. \"arrive\": the dynamics runs until the disk arrives at the new state (the force threshold is lowered while it still sits at the unstable state it leaves, and a minimiser's leap over a barrier the dynamics does not cross is refused); \"tolerance\": until sum |f| < force_tol only, the rest bridged by the minimised shape and force-free kinematics (cheaper; the path of a snap that starts slowly is then a straight line)."},
    {"swim", "snap_frame_dt", PT_DOUBLE, NULL, OFF(snap_frame_dt), 0, INCL(0, 1e6), 0, 0, "eta R_out / k_out",
     "quasistatic: save the bead positions within the first cycle's integrated snaps every this much hydrodynamic time (group snaps_cycle1, for movies and fig 1); 0: not saved."},
    {"swim", "snap_frames_max", PT_INT, NULL, OFF(snap_frames_max), 0, INCL(1, 1000000), 0, 2000, "",
     "At most this many snap frames are saved (and at most ~64 MB of them); later frames are dropped and the output says so."},
    {"swim", "kick_every_step", PT_BOOL, NULL, OFF(kick_every), 0, NORANGE, 0, 1, "",
     "Kick the free beads (zero-mean, size relax.delta_max) before every alpha step; false: only before the first."},

    {"beads9", "a", PT_DOUBLE, NULL, OFF(b9_a), 0, EXCL(0, 0.25), 0, 0.1, "R_out",
     "Bead radius of the 9-bead swimmer."},
    {"beads9", "dz", PT_DOUBLE, NULL, OFF(b9_dz), 0, EXCL_INCL(0, 2), 0, 0.5, "R_out",
     "Height step: state 2 raises the five inner beads by dz, state 3 the centre by another dz."},
    {"beads9", "steps", PT_INT, NULL, OFF(b9_steps), 0, INCL(1, 1000000), 0, 200, "",
     "Integration steps per phase (midpoint rule, second order)."},

    {"fluid", "kT", PT_DOUBLE, NULL, OFF(fluid_kT), 0, INCL(0, 1), 0, 0, "k_out R_out^2",
     "swim.integrator = \"brownian\": the thermal energy k_BT of the fluid (required, > 0); \"kramers\": the rates are also given at this k_BT when it is > 0."},
    {"fluid", "mobility", PT_ENUM, fluid_mobility_names, OFF(fluid_free_draining), 0, NORANGE, 0, 0, "",
     "brownian: \"hydrodynamic\" (the Rotne-Prager mobility of stokes.mobility, with the frame constraint) or \"free_draining\" (1/(6 pi eta a) per bead, no hydrodynamic interaction: the same equilibrium, other rates)."},
    {"fluid", "alpha", PT_DOUBLE, NULL, OFF(fluid_alpha), 0, INCL(0.5, 2), 0, 1.0, "",
     "brownian: the swelling factor, held fixed; the run starts from the flat state there."},
    {"fluid", "dt", PT_DOUBLE, NULL, OFF(fluid_dt), 0, EXCL_INCL(0, 1e6), 0, 1.0, "eta R_out / k_out",
     "brownian: the time step of the linearly implicit step (src/fluid/brownian.h)."},
    {"fluid", "duration", PT_DOUBLE, NULL, OFF(fluid_duration), 0, EXCL_INCL(0, 1e13), 0, 1e4, "eta R_out / k_out",
     "brownian: how long the trajectory runs (unless it escapes first, fluid.stop_at_escape)."},
    {"fluid", "sample_dt", PT_DOUBLE, NULL, OFF(fluid_sample_dt), 0, EXCL_INCL(0, 1e12), 0, 10.0, "eta R_out / k_out",
     "brownian: the interval of the rows of the brownian/ series."},
    {"fluid", "theta", PT_DOUBLE, NULL, OFF(fluid_theta), 0, INCL(0.5, 1), 0, 0.5, "",
     "brownian: the step's implicitness: 0.5 the trapezoidal rule (the stationary distribution of a quadratic energy exact at any dt), 1 implicit Euler (damps the stiff modes)."},
    {"fluid", "refresh", PT_DOUBLE, NULL, OFF(fluid_refresh), 0, EXCL_INCL(0, 1), 0, 1e-2, "R_out",
     "brownian: the mobility, the Hessian and the drift are recomputed when some bead has moved this far since they were."},
    {"fluid", "drift", PT_BOOL, NULL, OFF(fluid_drift), 0, NORANGE, 0, 1, "",
     "brownian: include the drift k_BT div M_q that the frame constraint adds (computed in closed form at each refresh: the Rotne-Prager tensor's derivative, one factorisation of the mobility)."},
    {"fluid", "drift_hold", PT_BOOL, NULL, OFF(fluid_drift_hold), 0, NORANGE, 0, 0, "",
     "brownian: compute the drift's divergence div M_q once, at the start (an ensemble's set-up), and hold it, instead of at every refresh."},
    {"fluid", "carry", PT_BOOL, NULL, OFF(fluid_carry), 0, NORANGE, 0, 0, "",
     "brownian sweeps (fluid.alpha_rate > 0, fluid.stop_at_escape): after the escape (or, unescaped, at the sweep's end), carry the state on without noise (the dynamic protocol's BDF, swim.snap_tol) through the rest of the linear swelling cycle of period T = 2 (swim.alpha_max - 1) / fluid.alpha_rate, to alpha = 1 at t = T; each trajectory then has its own net per cycle (results net_per_cycle_mean, _se)."},
    {"fluid", "carry_join", PT_DOUBLE, NULL, OFF(fluid_carry_join), 0, INCL(0, 1), 0, 0, "R_out",
     "brownian ensembles with fluid.carry: 0 every trajectory carried alone; d > 0: one reference trajectory (the earliest escape to +z) is carried alone and every other one joins it where its shape (relative to the frame) comes within d of the reference's at the same time (the same deterministic dynamics from there on: the rest of its cycle, its net and its later events, the reference's, the frame translated). The error it makes in a net is of order d; trajectories/carry_joined_at says where each joined."},
    {"fluid", "escape_dz", PT_DOUBLE, NULL, OFF(fluid_escape_dz), 0, EXCL_INCL(0, 1), 0, 0.05, "R_out",
     "brownian: the shape height that counts as escaped from the flat state (result first_passage_time)."},
    {"fluid", "stop_at_escape", PT_BOOL, NULL, OFF(fluid_stop_at_escape), 0, NORANGE, 0, 0, "",
     "brownian: end the trajectory at the first escape (a first-passage run)."},
    {"fluid", "escape", PT_ENUM, fluid_escape_names, OFF(fluid_escape), 0, NORANGE, 0, 0, "",
     "brownian: what counts as escaped: \"height\" (the shape height above fluid.escape_dz) or \"saddle\" (past the saddle between the flat state and the dome at fluid.alpha, halfway on to the dome along the line through them; the run also gives the Kramers-Langer rate there; in a sweep, fluid.alpha_rate > 0, the band's states at the current alpha, interpolated between fluid.band_points alphas, halfway from the saddle on to the dome along the line from the flat state to the dome, and past alpha_c,f the height)."},
    {"fluid", "alpha_rate", PT_DOUBLE, NULL, OFF(fluid_alpha_rate), 0, INCL(0, 1), 0, 0.0, "1 / (eta R_out / k_out)",
     "brownian: alpha rises from fluid.alpha at this rate (a swelling sweep under noise; with fluid.escape = \"height\" the result alpha_escape is where the disk snapped); 0: alpha fixed."},
    {"fluid", "trajectories", PT_INT, NULL, OFF(fluid_trajectories), 0, INCL(0, 100000), 0, 0, "",
     "brownian: 0 one trajectory (seed relax.seed, the brownian/ series); N > 0 an ensemble of N independent trajectories from one set-up, trajectory k with seed relax.seed + k, run on the run's threads (trajectories/: one row each, the results their mean first passage)."},
    {"fluid", "band_points", PT_INT, NULL, OFF(fluid_band_points), 0, INCL(4, 400), 0, 24, "",
     "kramers: the alphas spread evenly over the band (alpha_c3,f, alpha_c,f), besides four near each end for the barriers' exponents."},
    {"curve", "parameter", PT_ENUM, curve_param_names, OFF(curve_param), 0, NORANGE, 0, 0, "",
     "swim.integrator = \"curve\": the second parameter p along which alpha_c,f and alpha_c3,f are continued: \"epsilon\" (frame.epsilon, the attraction's depth) or \"gamma_FvK\" (material.gamma_FvK, the thickness); the scene's own value of that key is replaced by each point's."},
    {"curve", "start", PT_DOUBLE, NULL, OFF(curve_start), 0, INCL(0, 1e8), 0, 3.979e-7, "(the parameter's)",
     "curve: the first value of p (the one-parameter band is found there, the rest follows by continuation)."},
    {"curve", "end", PT_DOUBLE, NULL, OFF(curve_end), 0, INCL(0, 1e8), 0, 3.979e-8, "(the parameter's)",
     "curve: the last value of p (below start: the curve runs downwards)."},
    {"curve", "steps", PT_INT, NULL, OFF(curve_steps), 0, INCL(1, 1000), 0, 10, "",
     "curve: steps from start to end (steps + 1 points)."},
    {"curve", "spacing", PT_ENUM, spacing_names, OFF(curve_log), 0, NORANGE, 0, 0, "",
     "curve: \"linear\" (equal steps in p) or \"log\" (equal steps in ln p; start and end > 0)."},
    {"curve", "alpha_tol", PT_DOUBLE, NULL, OFF(curve_alpha_tol), 0, INCL(1e-14, 1e-6), 0, 1e-10, "",
     "curve: each point's Newton iteration (in alpha for alpha_c,f, in (x, alpha) for the fold) stops when its step in alpha is below alpha_tol."},
    {"curve", "compare", PT_BOOL, NULL, OFF(curve_compare), 0, NORANGE, 0, 0, "",
     "curve: also find the band by the one-parameter kramers protocol's walk and follow at every point (columns kramers_alpha_c_f, kramers_alpha_c3_f; results max_diff_*, cost_two_param_over_one_param)."},
    {"flow", "half_width", PT_DOUBLE, NULL, OFF(flow_half_width), 0, EXCL_INCL(0, 100), 0, 1.5, "R_out",
     "The flow-field grid spans the centre of mass +- half_width in x and z (plane y = 0)."},
    {"flow", "grid", PT_INT, NULL, OFF(flow_grid), 0, INCL(5, 2001), 0, 121, "",
     "Grid points per side of the flow-field grid."},
    {"flow", "snap_start", PT_DOUBLE, NULL, OFF(flow_snap_start), 0, EXCL(0, 1), 0, 0.05, "",
     "Disk: the start of a snapping phase is the instant its shape height has covered this fraction of the snap's change."},
    {"flow", "snap_mid", PT_DOUBLE, NULL, OFF(flow_snap_mid), 0, EXCL(0, 1), 0, 0.5, "",
     "Disk: state 2 (start of phase 2->3) is the instant the snap-up has covered this fraction of its height change."},
    {"flow", "state3", PT_ENUM, state3_names, OFF(flow_state3), 0, NORANGE, 0, 0, "",
     "the disk's state 3, \"the beginning of phase 3->1\": \"snap_back\", the dome at the first instant of its snap back to the flat state; \"alpha_max\", the dome at alpha_max as the deswelling begins (the relaxation velocities of the first alpha step down, the instant the paper's protocol has there)."},
    {"flow", "r_far", PT_DLIST, NULL, OFF(flow_r_far), OFF(n_r_far), INCL(1, 1e6), 0, 80, "R_out",
     "Radii of the spheres (about the centre of mass) on which the radial flow is expanded in Legendre polynomials, ascending; the largest gives p2."},

    {"critical", "gamma_FvK", PT_DLIST, NULL, OFF(crit_gamma), OFF(n_gamma), INCL(1, 1e8), 0, 600, "",
     "Foppl-von Karman numbers to scan, each in range."},
    {"critical", "k_in_over_k_out", PT_DLIST, NULL, OFF(crit_kratio), OFF(n_kratio), INCL(1e-3, 1e3), 0, 0.24, "",
     "Spring-constant ratios k_in / k_out to scan, each in range."},
    {"critical", "kappa_from", PT_ELIST, kappa_names, OFF(crit_kappa_in), OFF(n_kappa), NORANGE, 0, 0, "",
     "Conventions for kappa_B to scan, each \"k_out\" or \"k_in\"."},
    {"critical", "n_B", PT_ILIST, NULL, OFF(crit_nB), OFF(n_nB), INCL(6, 2000), 0, 60, "",
     "Boundary-vertex counts to scan, each in range."},
    {"critical", "epsilon", PT_DLIST, NULL, OFF(crit_eps), OFF(n_eps), INCL(0, 1), 0, 7.3e-7, "k_out R_out^2 / R_out^2",
     "Attraction depths to scan (framed scenes with frame.attraction = true), each in range."},
    {"critical", "alpha_hi", PT_DOUBLE, NULL, OFF(crit_alpha_hi), 0, EXCL_INCL(1, 2), 0, 1.5, "",
     "Upper end of the root bracket for alpha_c,e."},
    {"critical", "tol", PT_DOUBLE, NULL, OFF(crit_tol), 0, INCL(1e-12, 1e-2), 0, 1e-7, "",
     "Absolute tolerance on alpha_c,e."},
};

#define NPARAMS ((int)(sizeof params / sizeof params[0]))

static const char *const sections[] = {"mesh", "material", "swelling", "frame", "relax", "sweep", "continuation", "stokes", "swim", "beads9", "flow", "fluid", "critical", "curve", NULL};
static const char *const qualities[] = {"draft", "fine", "test", NULL}; /* override groups */

/* ------------------------------------------------------------------ helpers */

typedef struct {
    const char *path;
    char *err;
    size_t errlen;
} ctx;

/* "PATH:LINE: key 'KEY': MSG" (LINE omitted when <= 0, key omitted when NULL). */
static int fail(const ctx *c, int line, const char *key, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    /* the message is one line even when it quotes a value with a newline in it (found by make fuzz) */
    for (char *q = msg; *q; q++)
        if ((unsigned char)*q < 0x20 || *q == 0x7f) *q = '?';
    char where[64] = "";
    if (line > 0) snprintf(where, sizeof where, ":%d", line);
    if (!c->err || c->errlen == 0) return -1;
    if (key)
        snprintf(c->err, c->errlen, "%s%s: key '%s': %s", c->path, where, key, msg);
    else
        snprintf(c->err, c->errlen, "%s%s: %s", c->path, where, msg);
    return -1;
}

static const char *type_word(const config_setting_t *s)
{
    switch (config_setting_type(s)) {
    case CONFIG_TYPE_GROUP: return "a group";
    case CONFIG_TYPE_INT:
    case CONFIG_TYPE_INT64: return "an integer";
    case CONFIG_TYPE_FLOAT: return "a float";
    case CONFIG_TYPE_STRING: return "a string";
    case CONFIG_TYPE_BOOL: return "a boolean";
    case CONFIG_TYPE_ARRAY: return "an array";
    case CONFIG_TYPE_LIST: return "a list";
    default: return "nothing";
    }
}

static int is_list_type(ptype t) { return t == PT_DLIST || t == PT_ILIST || t == PT_ELIST; }

static void full_key(const pdef *d, char *buf, size_t n)
{
    if (d->section[0])
        snprintf(buf, n, "%s.%s", d->section, d->name);
    else
        snprintf(buf, n, "%s", d->name);
}

static int levenshtein(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63) return 99;
    int row[64];
    for (size_t j = 0; j <= lb; j++) row[j] = (int)j;
    for (size_t i = 1; i <= la; i++) {
        int diag = row[0];
        row[0] = (int)i;
        for (size_t j = 1; j <= lb; j++) {
            int up = row[j];
            int cost = a[i - 1] != b[j - 1];
            int v = diag + cost;
            if (row[j] + 1 < v) v = row[j] + 1;
            if (row[j - 1] + 1 < v) v = row[j - 1] + 1;
            row[j] = v;
            diag = up;
        }
    }
    return row[lb];
}

static const pdef *find_param(const char *section, const char *name)
{
    for (int i = 0; i < NPARAMS; i++)
        if (!strcmp(params[i].section, section) && !strcmp(params[i].name, name)) return &params[i];
    return NULL;
}

static int in_list(const char *const *list, const char *s)
{
    for (int i = 0; list[i]; i++)
        if (!strcmp(list[i], s)) return i;
    return -1;
}

/* Former key names, each refused with the key that takes its place */
static const char *const renamed[][2] = {
    {"frame.clamped", "frame.enabled"},
    {"sweep.newton_tol", "continuation.newton_tol"},
    {"swim.newton_tol", "continuation.newton_tol"},
};

/* " (renamed: 'X')" for a key of the table above, else " (did you mean 'X'?)" for the nearest full
 * key within edit distance 2, else "". */
static void suggest_key(const char *section, const char *name, char *buf, size_t n)
{
    char want[160], cand[160], best[160] = "";
    int bestd = 3;
    snprintf(want, sizeof want, "%s%s%s", section, section[0] ? "." : "", name);
    for (size_t i = 0; i < sizeof renamed / sizeof renamed[0]; i++)
        if (!strcmp(want, renamed[i][0])) { snprintf(buf, n, " (renamed: '%s')", renamed[i][1]); return; }
    for (int i = 0; i < NPARAMS; i++) {
        full_key(&params[i], cand, sizeof cand);
        int d = levenshtein(want, cand);
        /* also compare the bare name within the same section */
        if (!strcmp(params[i].section, section)) {
            int d2 = levenshtein(name, params[i].name);
            if (d2 < d) d = d2;
        }
        if (d < bestd) {
            bestd = d;
            snprintf(best, sizeof best, "%s", cand);
        }
    }
    if (best[0])
        snprintf(buf, n, " (did you mean '%s'?)", best);
    else
        buf[0] = 0;
}

static void suggest_section(const char *name, int allow_quality, char *buf, size_t n)
{
    const char *best = NULL;
    int bestd = 3;
    for (int i = 0; sections[i]; i++) {
        int d = levenshtein(name, sections[i]);
        if (d < bestd) bestd = d, best = sections[i];
    }
    if (allow_quality)
        for (int i = 0; qualities[i]; i++) {
            int d = levenshtein(name, qualities[i]);
            if (d < bestd) bestd = d, best = qualities[i];
        }
    int d = levenshtein(name, "task");
    if (d < bestd) bestd = d, best = "task";
    if (best)
        snprintf(buf, n, " (did you mean '%s'?)", best);
    else
        buf[0] = 0;
}

static void fmt_range(const pdef *d, char *buf, size_t n)
{
    if (d->type == PT_ENUM || d->type == PT_ELIST) {
        size_t k = 0;
        buf[0] = 0;
        for (int i = 0; d->enums[i] && k < n; i++)
            k += (size_t)snprintf(buf + k, n - k, "%s\"%s\"", i ? " | " : "", d->enums[i]);
        return;
    }
    if (d->type == PT_BOOL) {
        snprintf(buf, n, "true | false");
        return;
    }
    if (!d->has_min && !d->has_max) {
        snprintf(buf, n, "-");
        return;
    }
    snprintf(buf, n, "%c%.10g, %.10g%c", d->min_incl ? '[' : '(', d->min, d->max, d->max_incl ? ']' : ')');
}

static int in_range(const pdef *d, double v)
{
    if (d->has_min && (d->min_incl ? v < d->min : v <= d->min)) return 0;
    if (d->has_max && (d->max_incl ? v > d->max : v >= d->max)) return 0;
    return 1;
}

/* libconfig 1.5 silently wraps integer literals beyond 32 bits. Find the literal
 * "name = VALUE" on `line` of the text and check that it is what libconfig read. */
static int int_literal_ok(const char *text, int line, const char *name, long long got)
{
    if (!text || line <= 0) return 1;
    const char *p = text;
    for (int l = 1; l < line && p; l++) {
        p = strchr(p, '\n');
        if (p) p++;
    }
    if (!p) return 1;
    const char *end = strchr(p, '\n');
    if (!end) end = p + strlen(p);
    size_t nl = strlen(name);
    for (const char *q = p; q + nl <= end; q++) {
        if (strncmp(q, name, nl)) continue;
        if (q > p && (q[-1] == '_' || q[-1] == '-' || q[-1] == '*' || (q[-1] >= '0' && q[-1] <= '9') ||
                      (q[-1] >= 'a' && q[-1] <= 'z') || (q[-1] >= 'A' && q[-1] <= 'Z')))
            continue;
        const char *r = q + nl;
        while (r < end && (*r == ' ' || *r == '\t')) r++;
        if (r >= end || (*r != '=' && *r != ':')) continue;
        r++;
        while (r < end && (*r == ' ' || *r == '\t')) r++;
        errno = 0;
        char *e;
        long long v = strtoll(r, &e, 0);
        if (e == r) return 1;
        return errno != ERANGE && v == got;
    }
    return 1;
}

/* ------------------------------------------------------------ value parsing */

/* One scalar (or list element) value: returns 0 and sets *num (numbers, bools,
 * enum indices), or reports an error about `key` (element index elem >= 0). */
static int read_scalar(const ctx *c, const pdef *d, const config_setting_t *s, const char *key, int elem,
                       const char *text, double *num)
{
    char pre[48] = "";
    if (elem >= 0) snprintf(pre, sizeof pre, "element %d: ", elem + 1);
    int line = config_setting_source_line(s);
    int t = config_setting_type(s);
    ptype base = d->type == PT_DLIST ? PT_DOUBLE : d->type == PT_ILIST ? PT_INT : d->type == PT_ELIST ? PT_ENUM : d->type;
    char range[128];
    fmt_range(d, range, sizeof range);

    switch (base) {
    case PT_INT:
    case PT_LONG: {
        if (t == CONFIG_TYPE_FLOAT)
            return fail(c, line, key, "%sexpected an integer, got a float (%g)", pre, config_setting_get_float(s));
        if (t != CONFIG_TYPE_INT && t != CONFIG_TYPE_INT64)
            return fail(c, line, key, "%sexpected an integer, got %s", pre, type_word(s));
        long long v = config_setting_get_int64(s);
        if (elem < 0 && t == CONFIG_TYPE_INT && !int_literal_ok(text, line, config_setting_name(s), v))
            return fail(c, line, key, "%sinteger literal too large, allowed range %s%s", pre, range,
                        base == PT_LONG && d->max > 2147483647.0 ? " (libconfig needs an L suffix beyond 2^31 - 1, e.g. 5000000000L)" : "");
        if (!in_range(d, (double)v))
            return fail(c, line, key, "%svalue %lld out of range, allowed %s", pre, v, range);
        *num = (double)v;
        return 0;
    }
    case PT_DOUBLE: {
        double v;
        if (t == CONFIG_TYPE_FLOAT)
            v = config_setting_get_float(s);
        else if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64)
            v = (double)config_setting_get_int64(s);
        else
            return fail(c, line, key, "%sexpected a number, got %s", pre, type_word(s));
        if (!isfinite(v)) return fail(c, line, key, "%svalue is not finite (NaN and infinity are not allowed)", pre);
        if (!in_range(d, v)) return fail(c, line, key, "%svalue %.10g out of range, allowed %s", pre, v, range);
        *num = v;
        return 0;
    }
    case PT_BOOL:
        if (t != CONFIG_TYPE_BOOL)
            return fail(c, line, key, "%sexpected a boolean (true or false), got %s", pre, type_word(s));
        *num = config_setting_get_bool(s) ? 1 : 0;
        return 0;
    case PT_ENUM: {
        if (t != CONFIG_TYPE_STRING)
            return fail(c, line, key, "%sexpected a string (%s), got %s", pre, range, type_word(s));
        const char *v = config_setting_get_string(s);
        int i = in_list(d->enums, v);
        if (i < 0) return fail(c, line, key, "%sinvalid value \"%s\", allowed %s", pre, v, range);
        *num = i;
        return 0;
    }
    default: return fail(c, line, key, "internal error: bad parameter type");
    }
}

static void store_scalar(sd_params *p, const pdef *d, double v)
{
    char *base = (char *)p;
    switch (d->type) {
    case PT_INT:
    case PT_BOOL: *(int *)(base + d->off) = (int)v; break;
    case PT_LONG: *(long *)(base + d->off) = (long)v; break;
    case PT_DOUBLE: *(double *)(base + d->off) = v; break;
    case PT_ENUM:
        if (d->off == offsetof(sd_params, task))
            p->task = (sd_task)(int)v;
        else
            *(int *)(base + d->off) = (int)v;
        break;
    default: break;
    }
}

static void store_elem(sd_params *p, const pdef *d, int i, double v)
{
    char *base = (char *)p;
    if (d->type == PT_DLIST)
        ((double *)(base + d->off))[i] = v;
    else
        ((int *)(base + d->off))[i] = (int)v;
}

static void set_count(sd_params *p, const pdef *d, int n) { *(int *)((char *)p + d->count_off) = n; }

/* Parse setting s as the value of parameter d and store it in *p. */
static int apply_value(const ctx *c, const pdef *d, const config_setting_t *s, const char *key, const char *text,
                       sd_params *p)
{
    int line = config_setting_source_line(s);
    if (is_list_type(d->type)) {
        int t = config_setting_type(s);
        if (t != CONFIG_TYPE_ARRAY && t != CONFIG_TYPE_LIST)
            return fail(c, line, key, "expected a list [a, b, ...], got %s", type_word(s));
        int n = config_setting_length(s);
        if (n < 1) return fail(c, line, key, "empty list (need 1 to %d elements)", SD_MAX_LIST);
        if (n > SD_MAX_LIST) return fail(c, line, key, "too many elements (%d, at most %d)", n, SD_MAX_LIST);
        double vals[SD_MAX_LIST];
        for (int i = 0; i < n; i++) {
            const config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
            if (read_scalar(c, d, e, key, i, text, &vals[i])) return -1;
        }
        for (int i = 0; i < n; i++) store_elem(p, d, i, vals[i]);
        set_count(p, d, n);
        return 0;
    }
    double v;
    if (read_scalar(c, d, s, key, -1, text, &v)) return -1;
    store_scalar(p, d, v);
    return 0;
}

/* ----------------------------------------------------------------- loading */

typedef struct {
    sd_params p;
    int line[NPARAMS]; /* source line that set each parameter, 0 = default */
    int set[NPARAMS];
} level;

static int param_index(const pdef *d) { return (int)(d - params); }

/* Apply the settings of one group: the root (prefix "", quality groups skipped)
 * or a quality override group (prefix "draft." etc.). */
static int apply_group(const ctx *c, const config_setting_t *g, const char *prefix, const char *text, level *L)
{
    int is_root = prefix[0] == 0;
    int n = config_setting_length(g);
    for (int i = 0; i < n; i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        const char *name = config_setting_name(s);
        int line = config_setting_source_line(s);
        char key[200];
        snprintf(key, sizeof key, "%s%s", prefix, name ? name : "?");
        if (!name) return fail(c, line, NULL, "unnamed setting");
        if (in_list(qualities, name) >= 0) {
            if (is_root) continue; /* handled by the caller */
            return fail(c, line, key, "quality groups cannot be nested");
        }
        const pdef *top = find_param("", name);
        if (top) {
            if (!is_root) return fail(c, line, key, "'%s' cannot be changed by a quality level", name);
            if (apply_value(c, top, s, key, text, &L->p)) return -1;
            L->line[param_index(top)] = line;
            L->set[param_index(top)] = 1;
            continue;
        }
        if (in_list(sections, name) < 0) {
            char sug[96];
            suggest_section(name, is_root, sug, sizeof sug);
            /* maybe a known key written at top level, e.g. "n_B = 60;" */
            if (!sug[0]) {
                for (int k = 0; k < NPARAMS; k++)
                    if (!strcmp(params[k].name, name) && params[k].section[0]) {
                        snprintf(sug, sizeof sug, " (did you mean '%s.%s'?)", params[k].section, name);
                        break;
                    }
            }
            return fail(c, line, key, "unknown section%s", sug);
        }
        if (config_setting_type(s) != CONFIG_TYPE_GROUP)
            return fail(c, line, key, "expected a group { ... } of settings, got %s", type_word(s));
        int m = config_setting_length(s);
        for (int j = 0; j < m; j++) {
            const config_setting_t *e = config_setting_get_elem(s, (unsigned)j);
            const char *en = config_setting_name(e);
            int el = config_setting_source_line(e);
            char ekey[260];
            snprintf(ekey, sizeof ekey, "%s.%s", key, en ? en : "?");
            const pdef *d = en ? find_param(name, en) : NULL;
            if (!d) {
                char sug[200];
                suggest_key(name, en ? en : "", sug, sizeof sug);
                return fail(c, el, ekey, "unknown key%s", sug);
            }
            if (apply_value(c, d, e, ekey, text, &L->p)) return -1;
            L->line[param_index(d)] = el;
            L->set[param_index(d)] = 1;
        }
    }
    return 0;
}

/* Checks across keys of one effective level. */
static int cross_check(const ctx *c, const level *L, const char *qual)
{
    const sd_params *p = &L->p;
    const pdef *da = find_param("sweep", "d_alpha");
    const pdef *amax = find_param("sweep", "alpha_max");
    const pdef *amin = find_param("sweep", "alpha_min");
    char at[64] = "";
    if (strcmp(qual, "paper")) snprintf(at, sizeof at, " (at quality '%s')", qual);
    int line = L->line[param_index(da)];
    if (p->alpha_max > 1 && !(p->d_alpha < p->alpha_max - 1)) {
        if (!line) line = L->line[param_index(amax)];
        return fail(c, line, "sweep.d_alpha", "d_alpha = %g must be smaller than alpha_max - 1 = %g%s", p->d_alpha,
                    p->alpha_max - 1, at);
    }
    if (p->alpha_min < 1 && !(p->d_alpha < 1 - p->alpha_min)) {
        if (!line) line = L->line[param_index(amin)];
        return fail(c, line, "sweep.d_alpha", "d_alpha = %g must be smaller than 1 - alpha_min = %g%s", p->d_alpha,
                    1 - p->alpha_min, at);
    }
    if ((p->task == SD_TASK_SWIM || p->task == SD_TASK_FLOW) && !p->framed) {
        const pdef *d = find_param("", "task");
        return fail(c, L->line[param_index(d)], "frame.enabled", "task \"%s\" simulates the framed disk: it needs frame.enabled = true%s",
                    p->task == SD_TASK_SWIM ? "swim" : "flow", at);
    }
    if (p->task == SD_TASK_SWIM && p->integrator == SD_SWIM_CURVE) {
        int ln = L->line[param_index(find_param("curve", "start"))], le = L->line[param_index(find_param("curve", "end"))];
        if (!ln) ln = L->line[param_index(find_param("swim", "integrator"))];
        if (!le) le = ln;
        if (p->curve_start == p->curve_end)
            return fail(c, ln, "curve.start", "swim.integrator = \"curve\": curve.start = curve.end = %g: a curve needs two different ends%s", p->curve_start, at);
        if (p->curve_log && !(p->curve_start > 0 && p->curve_end > 0))
            return fail(c, p->curve_start > 0 ? le : ln, p->curve_start > 0 ? "curve.end" : "curve.start",
                        "curve.spacing = \"log\" needs curve.start > 0 and curve.end > 0 (they are %g and %g)%s", p->curve_start, p->curve_end, at);
        if (p->curve_param == SD_CURVE_EPSILON && !p->attraction)
            return fail(c, L->line[param_index(find_param("curve", "parameter"))] ? L->line[param_index(find_param("curve", "parameter"))] : ln, "frame.attraction",
                        "curve.parameter = \"epsilon\" varies the attraction's depth: it needs frame.attraction = true%s", at);
        if (p->curve_param == SD_CURVE_EPSILON && (p->curve_start > 1 || p->curve_end > 1))
            return fail(c, p->curve_start > 1 ? ln : le, p->curve_start > 1 ? "curve.start" : "curve.end",
                        "curve.parameter = \"epsilon\": frame.epsilon lies in [0, 1]; curve.start = %g, curve.end = %g%s", p->curve_start, p->curve_end, at);
        if (p->curve_param == SD_CURVE_GAMMA_FVK && (p->curve_start < 1 || p->curve_end < 1))
            return fail(c, p->curve_start < 1 ? ln : le, p->curve_start < 1 ? "curve.start" : "curve.end",
                        "curve.parameter = \"gamma_FvK\": material.gamma_FvK lies in [1, 1e8]; curve.start = %g, curve.end = %g%s", p->curve_start, p->curve_end, at);
    }
    if (p->task == SD_TASK_SWIM && p->integrator == SD_SWIM_BROWNIAN && !(p->fluid_kT > 0)) {
        int ln = L->line[param_index(find_param("fluid", "kT"))];
        if (!ln) ln = L->line[param_index(find_param("swim", "integrator"))];
        return fail(c, ln, "fluid.kT", "swim.integrator = \"brownian\" is Brownian dynamics at the temperature fluid.kT: it needs kT > 0%s", at);
    }
    if (p->task == SD_TASK_SWIM && p->integrator == SD_SWIM_BROWNIAN && p->fluid_carry && !(p->fluid_alpha_rate > 0 && p->fluid_stop_at_escape)) {
        int ln = L->line[param_index(find_param("fluid", "carry"))];
        return fail(c, ln, "fluid.carry", "fluid.carry carries a sweep's escaped state on through its cycle: it needs fluid.alpha_rate > 0 and fluid.stop_at_escape = true%s", at);
    }
    if (p->task == SD_TASK_SWIM && p->integrator == SD_SWIM_BROWNIAN && p->fluid_carry && !(p->fluid_alpha < p->swim_alpha_max)) {
        int ln = L->line[param_index(find_param("fluid", "alpha"))];
        return fail(c, ln, "fluid.alpha", "fluid.carry: the sweep starts on the swelling stroke, below swim.alpha_max = %g: fluid.alpha = %g%s", p->swim_alpha_max, p->fluid_alpha, at);
    }
    if (p->task == SD_TASK_SWIM && p->integrator == SD_SWIM_DYNAMIC && !(p->T_sw > 0)) {
        int ln = L->line[param_index(find_param("swim", "T_sw"))];
        if (!ln) ln = L->line[param_index(find_param("swim", "integrator"))];
        return fail(c, ln, "swim.T_sw", "swim.integrator = \"dynamic\" prescribes alpha(t) over the period swim.T_sw: it needs T_sw > 0%s", at);
    }
    if (p->rest > 0 && !(p->task == SD_TASK_SWIM && p->integrator == SD_SWIM_DYNAMIC)) {
        int ln = L->line[param_index(find_param("swim", "rest"))];
        return fail(c, ln, "swim.rest", "swim.rest = %g is the dynamic protocol's rest at alpha = 1 between swelling periods: it needs task = \"swim\" and swim.integrator = \"dynamic\"%s", p->rest, at);
    }
    for (int k = 1; k < p->n_r_far; k++)
        if (!(p->flow_r_far[k] > p->flow_r_far[k - 1])) {
            const pdef *d = find_param("flow", "r_far");
            return fail(c, L->line[param_index(d)], "flow.r_far", "radii must be strictly ascending (%g after %g)%s", p->flow_r_far[k],
                        p->flow_r_far[k - 1], at);
        }
    if (p->attraction && !p->framed) {
        const pdef *d = find_param("frame", "attraction");
        return fail(c, L->line[param_index(d)], "frame.attraction", "the attraction acts between disk and frame: it needs frame.enabled = true%s", at);
    }
    /* a kick must not throw a vertex into the wall of v_pot, which diverges at z = -2^(1/6) sigma */
    if (p->attraction && !(p->delta_max < 0.5 * p->lj_sigma)) {
        const pdef *d = find_param("relax", "delta_max");
        int ln = L->line[param_index(d)];
        if (!ln) ln = L->line[param_index(find_param("frame", "sigma"))];
        return fail(c, ln, "relax.delta_max", "delta_max = %g must be below sigma/2 = %g with the attraction on (the potential is singular at z = -1.12 sigma)%s",
                    p->delta_max, 0.5 * p->lj_sigma, at);
    }
    return 0;
}

void sd_params_defaults(sd_params *p)
{
    memset(p, 0, sizeof *p);
    for (int i = 0; i < NPARAMS; i++) {
        const pdef *d = &params[i];
        if (is_list_type(d->type)) {
            store_elem(p, d, 0, d->def);
            set_count(p, d, 1);
        } else {
            store_scalar(p, d, d->def);
        }
    }
}

/* Read the whole file; NULL with an error on failure. */
static char *read_text(const ctx *c, size_t *len)
{
    FILE *f = fopen(c->path, "rb");
    if (!f) {
        fail(c, 0, NULL, "cannot read: %s", strerror(errno));
        return NULL;
    }
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    if (!buf) {
        fclose(f);
        fail(c, 0, NULL, "cannot read: out of memory");
        return NULL;
    }
    for (;;) {
        if (n + 1 >= cap) {
            if (cap > ((size_t)64 << 20)) {
                free(buf);
                fclose(f);
                fail(c, 0, NULL, "cannot read: file too large for a scene file");
                return NULL;
            }
            char *nb = realloc(buf, cap * 2);
            if (!nb) {
                free(buf);
                fclose(f);
                fail(c, 0, NULL, "cannot read: out of memory");
                return NULL;
            }
            buf = nb;
            cap *= 2;
        }
        size_t r = fread(buf + n, 1, cap - 1 - n, f);
        n += r;
        if (r == 0) break;
    }
    if (ferror(f)) {
        int e = errno;
        free(buf);
        fclose(f);
        fail(c, 0, NULL, "cannot read: %s", e ? strerror(e) : "read error");
        return NULL;
    }
    fclose(f);
    buf[n] = 0;
    *len = n;
    return buf;
}

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

static int parse_error(const ctx *c, const config_t *cf, const char *text)
{
    const char *f = config_error_file(cf);
    int line = config_error_line(cf);
    const char *msg = config_error_text(cf);
    if (!msg) msg = "parse error";
    const char *hint = "";
    if (strstr(msg, "mismatched element type"))
        hint = " (all elements of an array [ ... ] must have the same type: write 600.0 rather than 600, or use a list ( ... ))";
    else if (strstr(msg, "duplicate"))
        hint = " (each key may appear only once per group)";
    else if (line > 0 && text) {
        /* a NaN or infinity literal is a syntax error for libconfig: say so */
        const char *p = text;
        for (int l = 1; l < line && p; l++) {
            p = strchr(p, '\n');
            if (p) p++;
        }
        if (p) {
            const char *e = strchr(p, '\n');
            size_t n = e ? (size_t)(e - p) : strlen(p);
            char buf[256];
            if (n >= sizeof buf) n = sizeof buf - 1;
            for (size_t i = 0; i < n; i++) buf[i] = (char)(p[i] >= 'A' && p[i] <= 'Z' ? p[i] - 'A' + 'a' : p[i]);
            buf[n] = 0;
            if (strstr(buf, "nan") || strstr(buf, "inf")) hint = " (NaN and infinity are not allowed as values)";
        }
    }
    char where[64] = "";
    if (line > 0) snprintf(where, sizeof where, ":%d", line);
    if (c->err && c->errlen) snprintf(c->err, c->errlen, "%s%s: %s%s", f ? f : c->path, where, msg, hint);
    return -1;
}

int sd_scene_load(sd_scene **out, const char *path, const char *quality, char *err, size_t errlen)
{
    return sd_scene_load_set(out, path, quality, NULL, 0, err, errlen);
}

/* Apply one "section.key=value" override to level L, validated like a scene line (the relations
 * between keys are checked once all overrides are applied). */
static int apply_set(const char *set, level *L, char *err, size_t errlen)
{
    ctx c = {"--set", err, errlen};
    const char *eq = strchr(set, '=');
    const char *dot = strchr(set, '.');
    if (!eq || !dot || dot > eq || dot == set || eq == dot + 1)
        return fail(&c, 0, NULL, "'%s': expected section.key=value (e.g. relax.delta_max=3e-4)", set);
    char text[600];
    /* a bare word (an enum value such as clamped) is taken as a string, so no shell quoting is needed */
    const char *v = eq + 1;
    int bare = (*v >= 'a' && *v <= 'z') || (*v >= 'A' && *v <= 'Z');
    if (!strcmp(v, "true") || !strcmp(v, "false") || !strncasecmp(v, "nan", 3) || !strncasecmp(v, "inf", 3)) bare = 0;
    int n = snprintf(text, sizeof text, bare ? "%.*s = { %.*s = \"%s\"; };\n" : "%.*s = { %.*s = %s; };\n", (int)(dot - set), set,
                     (int)(eq - dot - 1), dot + 1, v);
    if (n < 0 || (size_t)n >= sizeof text) return fail(&c, 0, NULL, "'%s': too long", set);
    config_t cf;
    config_init(&cf);
    int rc = -1;
    if (!config_read_string(&cf, text)) {
        fail(&c, 0, NULL, "'%s': cannot parse the value (%s)", set, config_error_text(&cf));
    } else {
        char key[200];
        snprintf(key, sizeof key, "--set %.*s", (int)(eq - set), set);
        ctx c2 = {key, err, errlen};
        rc = apply_group(&c2, config_root_setting(&cf), "", text, L);
    }
    config_destroy(&cf);
    return rc;
}

/* A scene file's text before libconfig reads it: no NUL byte, not blank. Returns 0, or -1 (the
 * message in c). */
static int check_text(ctx *c, const char *text, size_t len)
{
    int blank = 1, line = 1;
    for (size_t i = 0; i < len; i++) {
        unsigned char ch = (unsigned char)text[i];
        if (ch == 0) return fail(c, line, NULL, "binary data (NUL byte) in scene file");
        if (ch == '\n') line++;
        if (ch != ' ' && ch != '\t' && ch != '\n' && ch != '\r' && ch != '\f' && ch != '\v') blank = 0;
    }
    if (blank) return fail(c, 0, NULL, "empty scene file");
    return 0;
}

/* Every quality group of the scene (draft = { ... }, ...) applied over base into q and checked;
 * the one named quality is left in sel. Returns 0, or -1 (the message in c). */
static int apply_qualities(ctx *c, const config_setting_t *root, const char *text, const level *base, level *q, level *sel, const char *quality)
{
    int n = config_setting_length(root);
    for (int i = 0; i < n; i++) {
        const config_setting_t *g = config_setting_get_elem(root, (unsigned)i);
        const char *name = config_setting_name(g);
        if (!name || in_list(qualities, name) < 0) continue;
        if (config_setting_type(g) != CONFIG_TYPE_GROUP)
            return fail(c, config_setting_source_line(g), name, "expected a group { section = { key = value; }; } of overrides, got %s", type_word(g));
        char prefix[40];
        snprintf(prefix, sizeof prefix, "%s.", name);
        *q = *base;
        if (apply_group(c, g, prefix, text, q)) return -1;
        if (cross_check(c, q, name)) return -1;
        if (!strcmp(name, quality)) *sel = *q;
    }
    return 0;
}

int sd_scene_load_set(sd_scene **out, const char *path, const char *quality, const char *const *sets, int nsets,
                      char *err, size_t errlen)
{
    ctx c = {path ? path : "(null)", err, errlen};
    if (err && errlen) err[0] = 0;
    if (!out) return fail(&c, 0, NULL, "internal error: no output pointer");
    *out = NULL;
    if (!path) return fail(&c, 0, NULL, "cannot read: no path given");
    if (!quality) quality = "paper";
    if (strcmp(quality, "paper") && in_list(qualities, quality) < 0)
        return fail(&c, 0, NULL, "unknown quality level '%s' (expected paper, draft, fine or test)", quality);

    size_t len = 0;
    char *text = read_text(&c, &len);
    if (!text) return -1;

    /* empty / binary checks before libconfig sees the text */
    if (check_text(&c, text, len)) { free(text); return -1; }

    config_t cf;
    config_init(&cf);
    /* @include paths are relative to the scene file's directory */
    char *dir = dup_str(path);
    if (!dir) {
        config_destroy(&cf);
        free(text);
        return fail(&c, 0, NULL, "out of memory");
    }
    char *slash = strrchr(dir, '/');
    if (slash) {
        slash[1] = 0;
        config_set_include_dir(&cf, dir);
    }
    free(dir);

    int rc = -1;
    level *base = NULL, *q = NULL, *sel = NULL;
    sd_scene *s = NULL;

    if (!config_read_string(&cf, text)) {
        parse_error(&c, &cf, text);
        goto done;
    }
    const config_setting_t *root = config_root_setting(&cf);
    if (config_setting_length(root) == 0) {
        fail(&c, 0, NULL, "empty scene file (no settings)");
        goto done;
    }

    base = malloc(sizeof *base);
    q = malloc(sizeof *q);
    sel = malloc(sizeof *sel);
    s = calloc(1, sizeof *s);
    if (!base || !q || !sel || !s) {
        fail(&c, 0, NULL, "out of memory");
        goto done;
    }
    memset(base, 0, sizeof *base);
    sd_params_defaults(&base->p);

    if (apply_group(&c, root, "", text, base)) goto done;
    const pdef *task = find_param("", "task");
    if (!base->set[param_index(task)]) {
        fail(&c, 0, "task", "required key missing (task = \"sweep\"; or task = \"critical\";)");
        goto done;
    }
    if (cross_check(&c, base, "paper")) goto done;
    *sel = *base;

    /* every quality group is validated; the selected one is applied */
    if (apply_qualities(&c, root, text, base, q, sel, quality)) goto done;
    /* command-line overrides, last and strongest */
    for (int k = 0; k < nsets; k++)
        if (apply_set(sets[k], sel, err, errlen)) goto done;
    if (nsets > 0) {
        /* the keys' relations, once all overrides are in (so their order does not matter) */
        ctx c3 = {"--set", err, errlen};
        if (cross_check(&c3, sel, quality)) goto done;
    }
    s->p = sel->p;
    {
        size_t tot = 1;
        for (int k = 0; k < nsets; k++) tot += strlen(sets[k]) + 2;
        s->overrides = malloc(tot);
        if (!s->overrides) { fail(&c, 0, NULL, "out of memory"); goto done; }
        s->overrides[0] = 0;
        for (int k = 0; k < nsets; k++) { if (k) strcat(s->overrides, "; "); strcat(s->overrides, sets[k]); }
    }

    s->path = dup_str(path);
    if (!s->path) {
        fail(&c, 0, NULL, "out of memory");
        goto done;
    }
    s->text = text;
    text = NULL;
    snprintf(s->quality, sizeof s->quality, "%s", quality);
    *out = s;
    s = NULL;
    rc = 0;

done:
    config_destroy(&cf);
    free(base);
    free(q);
    free(sel);
    sd_scene_free(s);
    free(text);
    return rc;
}

void sd_scene_free(sd_scene *s)
{
    if (!s) return;
    free(s->path);
    free(s->text);
    free(s->overrides);
    free(s);
}

/* ------------------------------------------------------- printing / output */

/* How many names an enum key has (its enums[] is NULL-terminated). */
static int n_enums(const pdef *d)
{
    int k = 0;
    while (d->enums && d->enums[k]) k++;
    return k;
}

static const char *type_name(const pdef *d)
{
    switch (d->type) {
    case PT_INT:
    case PT_LONG: return "int";
    case PT_DOUBLE: return "double";
    case PT_BOOL: return "bool";
    case PT_ENUM: return "string";
    case PT_DLIST: return "list of double";
    case PT_ILIST: return "list of int";
    case PT_ELIST: return "list of string";
    }
    return "?";
}

/* The value of parameter d in p as text (lists comma-separated). */
static void value_text(const sd_params *p, const pdef *d, char *buf, size_t n)
{
    const char *base = (const char *)p;
    buf[0] = 0;
    switch (d->type) {
    case PT_INT: snprintf(buf, n, "%d", *(const int *)(base + d->off)); break;
    case PT_LONG: snprintf(buf, n, "%ld", *(const long *)(base + d->off)); break;
    case PT_DOUBLE: snprintf(buf, n, "%.17g", *(const double *)(base + d->off)); break;
    case PT_BOOL: snprintf(buf, n, "%s", *(const int *)(base + d->off) ? "true" : "false"); break;
    case PT_ENUM: {
        int v = d->off == offsetof(sd_params, task) ? (int)p->task : *(const int *)(base + d->off);
        snprintf(buf, n, "%s", v >= 0 && v < n_enums(d) ? d->enums[v] : "?");
        break;
    }
    default: {
        int cnt = *(const int *)(base + d->count_off);
        size_t k = 0;
        for (int i = 0; i < cnt && i < SD_MAX_LIST && k < n; i++) {
            const char *sep = i ? ", " : "";
            if (d->type == PT_DLIST)
                k += (size_t)snprintf(buf + k, n - k, "%s%.17g", sep, ((const double *)(base + d->off))[i]);
            else if (d->type == PT_ILIST)
                k += (size_t)snprintf(buf + k, n - k, "%s%d", sep, ((const int *)(base + d->off))[i]);
            else {
                int v = ((const int *)(base + d->off))[i];
                k += (size_t)snprintf(buf + k, n - k, "%s%s", sep, v >= 0 && v < n_enums(d) ? d->enums[v] : "?");
            }
        }
    }
    }
}

void sd_scene_print_keys(FILE *f)
{
    sd_params def;
    sd_params_defaults(&def);
    fprintf(f, "%-26s %-14s %-12s %-22s %-12s %s\n", "key", "type", "default", "range", "unit", "meaning");
    for (int i = 0; i < NPARAMS; i++) {
        const pdef *d = &params[i];
        char key[64], dv[64], range[128];
        full_key(d, key, sizeof key);
        if (d->required)
            snprintf(dv, sizeof dv, "(required)");
        else if (d->type == PT_DOUBLE)
            snprintf(dv, sizeof dv, "%g", d->def);
        else if (d->type == PT_DLIST)
            snprintf(dv, sizeof dv, "[%g]", d->def);
        else if (d->type == PT_ILIST)
            snprintf(dv, sizeof dv, "[%d]", (int)d->def);
        else if (d->type == PT_ELIST)
            snprintf(dv, sizeof dv, "[\"%s\"]", d->enums[(int)d->def]);
        else if (d->type == PT_ENUM)
            snprintf(dv, sizeof dv, "\"%s\"", d->enums[(int)d->def]);
        else
            value_text(&def, d, dv, sizeof dv);
        fmt_range(d, range, sizeof range);
        fprintf(f, "%-26s %-14s %-12s %-22s %-12s %s\n", key, type_name(d), dv, range, d->unit[0] ? d->unit : "-",
                d->doc);
    }
    fprintf(f, "\nQuality overrides: top-level groups draft, fine, test hold the same section/key structure,\n"
               "e.g.  draft = { mesh = { n_B = 40; }; };  \"paper\" uses the keys outside those groups.\n");
}

int sd_scene_write_h5(const sd_scene *s, struct sd_h5 *h, const char *group)
{
    if (!s || !h) return -1;
    const char *g = group ? group : "/";
    for (int i = 0; i < NPARAMS; i++) {
        const pdef *d = &params[i];
        const char *base = (const char *)&s->p;
        char key[64];
        full_key(d, key, sizeof key);
        int rc;
        switch (d->type) {
        case PT_INT:
        case PT_BOOL: rc = sd_h5_attr_int(h, g, key, *(const int *)(base + d->off)); break;
        case PT_LONG: rc = sd_h5_attr_int(h, g, key, *(const long *)(base + d->off)); break;
        case PT_DOUBLE: rc = sd_h5_attr_double(h, g, key, *(const double *)(base + d->off)); break;
        default: {
            char buf[SD_MAX_LIST * 28];
            value_text(&s->p, d, buf, sizeof buf);
            rc = sd_h5_attr_str(h, g, key, buf);
        }
        }
        if (rc) return rc;
    }
    if (sd_h5_attr_str(h, g, "scene_text", s->text ? s->text : "")) return -1;
    if (sd_h5_attr_str(h, g, "scene_path", s->path ? s->path : "")) return -1;
    if (sd_h5_attr_str(h, g, "quality", s->quality)) return -1;
    if (sd_h5_attr_str(h, g, "overrides", s->overrides ? s->overrides : "")) return -1;
    return 0;
}
