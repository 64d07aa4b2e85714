/* scene: what a scene file asks the simulator to do, parsed and validated.
 *
 * Scene files are libconfig documents (https://hyperrealm.github.io/libconfig/).
 * Every key is declared once, in the parameter table in scene.c, with its type,
 * range, default, unit and a sentence of meaning; the same table drives parsing,
 * validation, `snapdisk keys` and the HDF5 provenance attributes.
 *
 * Quality levels: a top-level group named after a quality level (`draft`, `fine`,
 * ...) holds overrides with the same section/key structure, e.g.
 *     draft = { mesh = { n_B = 40; }; sweep = { d_alpha = 0.004; }; };
 * `paper` is the base level: the keys outside any quality group.
 *
 * Units: lengths in R_out, energies in k_out R_out^2, spring constants in k_out.
 */
#ifndef SD_SCENE_H
#define SD_SCENE_H

#include <stddef.h>
#include <stdio.h>

#define SD_MAX_LIST 32

typedef enum { SD_TASK_SWEEP = 0, SD_TASK_CRITICAL = 1, SD_TASK_SWIM = 2, SD_TASK_BEADS9 = 3, SD_TASK_FLOW = 4 } sd_task;
/* The values of the other choice keys, in the order of their names in the key table (the fields
 * below hold them as int; energy.h, stokes.h and modes.h name swelling.mode, stokes.mobility and
 * swim.seed_mode). */
typedef enum { SD_SWEEP_KICKS = 0, SD_SWEEP_CONTINUATION = 1 } sd_sweep_method;
/* flow.state3 (the order of its names in scene.c) */
typedef enum { SD_STATE3_SNAP_BACK = 0, SD_STATE3_ALPHA_MAX = 1 } sd_flow_state3;
/* the second parameter of swim.integrator = "curve" */
typedef enum { SD_CURVE_EPSILON = 0, SD_CURVE_GAMMA_FVK = 1 } sd_curve_param;
typedef enum { SD_SWIM_EULER = 0, SD_SWIM_RKF45 = 1, SD_SWIM_QUASISTATIC = 2, SD_SWIM_CONTINUATION = 3, SD_SWIM_DYNAMIC = 4, SD_SWIM_BROWNIAN = 5, SD_SWIM_KRAMERS = 6, SD_SWIM_CURVE = 7 } sd_swim_integrator;
typedef enum { SD_PROFILE_RAMP = 0, SD_PROFILE_SINE = 1 } sd_swell_profile;
typedef enum { SD_IMPERFECTION_BIAS = 0, SD_IMPERFECTION_SEED = 1 } sd_imperfection;
typedef enum { SD_RELEASE_INSTABILITY = 0, SD_RELEASE_ALPHA = 1, SD_RELEASE_MAX = 2, SD_RELEASE_PAPER = 3, SD_RELEASE_FRACTION = 4 } sd_release;

typedef struct {
    /* task: what to compute. "sweep" = quasi-static alpha sweeps (fig 5);
     * "critical" = alpha_c,e of the flat state by root finding (fig 6);
     * "swim" = swelling cycles of the framed disk in a viscous fluid (fig 10). */
    sd_task task;

    /* mesh */
    int n_B;          /* boundary vertices, [6, 2000], default 120 */
    double R_in;      /* inner-disk radius [R_out], (0.05, 0.95), default 0.5 */

    /* material */
    double k_ratio;   /* k_in / k_out, [1e-3, 1e3], default 1 */
    double gamma_FvK; /* Foppl-von Karman number Y_2D R^2 / kappa_B, [1, 1e8], default 600 */
    int kappa_from_in;/* 0: kappa_B from Y_2D of k_out ("k_out"), 1: of k_in ("k_in"); default "k_out" */

    /* swelling */
    int swell_mode;   /* 0 "inner_outer": alpha on r <= R_in, 1/alpha outside; 1 "homogeneous": alpha everywhere */

    /* frame (the framed disk of the paper's section "Re-establishing hysteresis") */
    int framed;         /* frame.enabled: the rim held by a rigid frame (how: frame.hold), default false */
    int frame_slope;    /* 0 "pinned": the frame holds the rim vertices' positions (slope free);
                         * 1 "clamped": also the ring next to the rim (slope held flat); default "pinned" */
    int attraction;     /* bool: Lennard-Jones-type attraction of the central region to the frame, default false */
    double lj_epsilon;  /* depth of v_pot, an energy per unit area [k_out R_out^2 / R_out^2] (the report's open choice 1), [0, 1], default 7.3e-7 */
    double lj_sigma;    /* range sigma [R_out], (0, 1], default 0.01 */
    double R_c;         /* radius of the attractive region A_c [R_out], (0, 1], default 0.2 */
    int lj_weight_star; /* 0 "vertex_area": w_i = A_i/3 (as the bending energy); 1 "star_area": w_i = A_i (eq. as printed) */

    /* relax */
    double delta_max; /* kick amplitude |delta_i| <= delta_max [R_out], [0, 0.1], default 5e-4 */
    double grad_tol;  /* stop when |grad E|_2 < grad_tol [k_out R_out], [1e-14, 1], default 1e-8 */
    int max_iter;     /* minimiser iterations per point, [1, 10000000], default 200000 */
    long seed;        /* RNG seed, [0, 2147483647], default 1 */

    /* sweep */
    double d_alpha;   /* alpha step, [1e-6, 0.1], default 1e-3 */
    double alpha_max; /* upper end of the alpha>1 sweep, [1, 2], default 1.05 */
    double alpha_min; /* lower end of the alpha<1 sweep, [0.5, 1], default 0.95 */
    int hessian;      /* bool: compute lambda_min at every point, default true */
    int save_shapes;  /* bool: write the vertex positions of every sweep point, default true */
    double dz_flat;   /* a shape with dz below this counts as flat [R_out], (0, 1], default 1e-3 */
    double lambda_tol;/* lambda_min below -lambda_tol counts as unstable [k_out], (0, 1], default 1e-7 */
    int sweep_method; /* 0 "kicks": a kick and a minimisation per point (the paper's protocol, default);
                       * 1 "continuation": every equilibrium branch, stable and unstable, by Newton and
                       *   pseudo-arclength continuation (task_sweep_cont.c) */

    /* stokes (beads in a viscous fluid) */
    double a_over_l0; /* bead radius a in units of l0 = 2 pi R / n_B, (0, 1], default 0.1 */
    int mobility;     /* 0 "rpy": standard Rotne-Prager-Yamakawa (a^3/2r^3); 1 "paper": a^3/4r^3 as printed */

    /* swim (quasi-static swelling cycles with Stokesian dynamics) */
    int cycles;         /* swelling cycles, [1, 1000], default 10 */
    int swim_steps;     /* alpha steps each way per cycle, [2, 100000], default 200 */
    double swim_alpha_max; /* alpha at the turning point, (1, 2], default 1.1 */
    int integrator;     /* 0 "euler" (as in the paper), 1 "rkf45" (adaptive, error-controlled),
                         * 2 "quasistatic" (equilibria + force-free kinematics; the snap by rkf45 dynamics),
                         * 3 "continuation" (branches followed by continuation, snaps released where
                         *   swim.release says and integrated by BDF), 4 "dynamic" (alpha(t) over the period
                         *   T_sw, the whole cycle integrated by BDF), 5 "brownian" (Brownian dynamics at the
                         *   fixed fluid.alpha and temperature fluid.kT, src/fluid/brownian.h), 6 "kramers" (the
                         *   Kramers-Langer rates of thermal snapping across the band, src/fluid/kramers.h) */
    int profile;        /* dynamic: alpha(t): 0 "ramp" (linear up and down), 1 "sine" */
    int imperfection;   /* dynamic: 0 "bias" (a static force along the critical mode), 1 "seed" (a shape change at t = 0) */
    int bias_modes;     /* dynamic: the lowest modes at alpha_c,f the imperfection is spread over, [1, 8], default 1 */
    double bias;        /* dynamic: the imperfection's size, the largest bead deflection it gives at alpha = 1 [R], [0, 0.1], default 1e-6 */
    int release;        /* continuation: where the flat state is released on the way up: 0 "instability"
                         * (alpha_c,f), 1 "alpha" (swim.release_alpha), 2 "max" (alpha_max), 3 "paper"
                         * (the quasistatic protocol: kicks and minimisations), 4 "fraction" (swim.release_fraction) */
    double release_fraction; /* continuation, release = "fraction": alpha_c,f + f (alpha_max - alpha_c,f), [0, 1], default 0.5 */
    double release_alpha; /* continuation, release = "alpha": the release point, (1, 2], default 1.05 */
    double seed_amp;    /* continuation: the seed along the unstable mode, its largest bead displacement [R], default 1e-3 */
    double seed_break;  /* continuation: the symmetry-free field's part in the seed, relative to the mode, [0, 1], default 0 */
    int seed_mode;      /* continuation: 0 "axisymmetric" (the unstable mode with the largest axisymmetric part), 1 "lowest",
                         * 2 "nonaxisymmetric" (the smallest axisymmetric part) */
    double snap_tol;    /* continuation, dynamic: BDF absolute error tolerance [R], default 1e-10 */
    double bdf_hold;    /* continuation, dynamic: the BDF step grows only by at least this factor */
    double arrive_tol;  /* continuation: the snap has arrived when max |x - x*| < arrive_tol [R], default 1e-6 */
    int periodic;       /* continuation: cycles 2..N as cycle 1 translated once it returned to its start (1, default) or integrated (0) */
    int permeability;   /* also compute the bead disk's permeability against n_B (1) or not (0, default) */
    double newton_tol;  /* continuation: Newton until |grad E|_2 < newton_tol [k_out R], default 1e-12 (at 1e-10 the dome points kept
                         * residuals of 4e-11, whose drift, ~1e-10 R per cycle at eps = 0, was the reciprocity floor) */
    double snap_jump;   /* quasistatic: a step whose minimised shape moves a bead by more than this is a snap,
                         * integrated dynamically [R], (0, 1], default 0.01 */
    double dt;          /* Euler step / RKF45 first step [eta R / k_out], (0, 1e3], default 0.02 */
    double rk_tol;      /* RKF45 absolute error tolerance per step [R], [1e-14, 1e-2], default 1e-7 */
    double force_tol;   /* relax each step until sum_i |f_i| < force_tol [k_out R], (0, 1], default 1e-4 */
    long max_steps;     /* integrator steps per alpha step, [1, 1e10], default 100000000 */
    int snap_arrive;    /* quasistatic snaps: 1 "arrive" (integrate until the disk arrives), 0 "tolerance" (until sum |f| < force_tol) */
    double snap_frame_dt; /* quasistatic: save the first cycle's snaps every this much hydrodynamic time
                           * [eta R / k_out] (group snaps_cycle1), [0, 1e6], default 0 = not saved */
    int snap_frames_max;  /* at most this many snap frames (and ~64 MB), [1, 1000000], default 2000 */
    int kick_every;     /* bool: zero-mean kick of size relax.delta_max before every alpha step, default true */
    double T_sw;        /* the swelling period [eta R / k_out], [0, 1e13], default 0. euler, rkf45, quasistatic: 0 quasi-static
                         * steps (the paper's protocol), > 0 continuously driven (alpha ramps during the dynamics); dynamic: > 0 */
    double rest;        /* dynamic: a rest at alpha = 1 after each swelling period [eta R / k_out], [0, 1e13], default 0 (cycles back to back) */

    /* beads9 (the 9-bead swimmer, fig 13) */
    double b9_a;        /* bead radius [R_out], (0, 0.25), default 0.1 */
    double b9_dz;       /* prescribed height step dz [R_out], (0, 2], default 0.5 */
    int b9_steps;       /* integration steps per phase, [1, 1000000], default 200 */

    /* fluid (swim.integrator = "brownian": Brownian dynamics at fixed alpha) */
    double fluid_kT;        /* k_BT [k_out R^2], [0, 1], default 0 (required > 0) */
    int fluid_free_draining; /* 0 "hydrodynamic", 1 "free_draining" */
    double fluid_alpha;     /* the fixed swelling factor, [0.5, 2], default 1 */
    double fluid_dt;        /* the step [eta R / k_out], default 1 */
    double fluid_duration;  /* the trajectory's length [eta R / k_out], default 1e4 */
    double fluid_sample_dt; /* the rows' interval [eta R / k_out], default 10 */
    double fluid_theta;     /* the implicitness, [0.5, 1], default 0.5 */
    double fluid_refresh;   /* matrix refresh distance [R], default 1e-2 */
    int fluid_drift;        /* bool: the drift k_BT div M_q, default true */
    int fluid_drift_hold;   /* bool: div M_q computed once at the start and held, default false */
    int fluid_carry;        /* bool: a sweep's escaped state carried on deterministically through the cycle, default false */
    double fluid_carry_join; /* an ensemble's carries join a reference carry where their shapes meet it this closely [R], 0: each alone (default) */
    double fluid_escape_dz; /* the height that counts as escaped [R], default 0.05 */
    int fluid_stop_at_escape; /* bool: end at the first escape, default false */
    int fluid_escape;       /* what counts as escaped: 0 "height" (fluid.escape_dz), 1 "saddle" (past the saddle, halfway to the dome) */
    double fluid_alpha_rate; /* brownian: d alpha / dt from fluid.alpha on (a sweep under noise) [1 / (eta R / k_out)], default 0 */
    int fluid_band_points;  /* kramers: alphas spread over the band, [4, 400], default 24 */
    int fluid_trajectories; /* brownian: 0 one trajectory (seed relax.seed), N an ensemble of N (seeds relax.seed + 1..N), [0, 100000], default 0 */

    /* flow (fig 14, table 1) */
    double flow_half_width; /* grid half width about the CoM [R_out], default 1.5 */
    int flow_grid;          /* grid points per side, [5, 2001], default 121 */
    double flow_snap_start; /* fraction of a snap's height change that marks its start, default 0.05 */
    double flow_snap_mid;   /* fraction that marks state 2 in the snap-up, default 0.5 */
    int flow_state3;        /* sd_flow_state3: the disk's state 3 */
    int n_r_far; double flow_r_far[SD_MAX_LIST]; /* far-field radii, ascending [R_out] */

    /* critical */
    int n_gamma;  double crit_gamma[SD_MAX_LIST];   /* gamma_FvK list, each [1, 1e8] */
    int n_kratio; double crit_kratio[SD_MAX_LIST];  /* k_in/k_out list, each [1e-3, 1e3] */
    int n_kappa;  int crit_kappa_in[SD_MAX_LIST];   /* list of "k_out"/"k_in" */
    int n_nB;     int crit_nB[SD_MAX_LIST];         /* n_B list, each [6, 2000] */
    int n_eps;    double crit_eps[SD_MAX_LIST];     /* frame.epsilon list (framed scenes with attraction) */
    double crit_alpha_hi; /* upper end of the root bracket, (1, 2], default 1.5 */
    double crit_tol;      /* absolute tolerance on alpha_c, [1e-12, 1e-2], default 1e-7 */

    /* curve (swim.integrator = "curve"): alpha_c,f and alpha_c3,f continued in a second parameter */
    int curve_param;        /* sd_curve_param: which key the curve varies */
    double curve_start, curve_end; /* its range (the scene's own value is overridden) */
    int curve_steps;        /* steps: curve_steps + 1 points, [1, 1000], default 10 */
    int curve_log;          /* spacing: 0 "linear", 1 "log" (start, end > 0) */
    double curve_alpha_tol; /* each point's Newton stops at |dalpha| < alpha_tol, [1e-14, 1e-6], default 1e-10 */
    int curve_compare;      /* bool: also the one-parameter band at every point (agreement and cost), default false */
} sd_params;

typedef struct {
    sd_params p;
    char *path;       /* scene file path as given (owned) */
    char *text;       /* full scene file text, for provenance (owned) */
    char quality[32]; /* quality level applied ("paper" = base) */
    char *overrides;  /* the command-line overrides applied, "a.b=v; c.d=w" ("" if none) (owned) */
} sd_scene;

/* Parse and validate a scene file at a quality level ("paper", "draft", ...).
 * On success returns 0 and *out owns a new scene (free with sd_scene_free).
 * On failure returns non-zero, *out is NULL, and err holds one line of the form
 *   "FILE:LINE: key 'section.key': what is wrong"
 * (LINE and key omitted where there is none, e.g. a missing file). */
int sd_scene_load(sd_scene **out, const char *path, const char *quality, char *err, size_t errlen);
void sd_scene_free(sd_scene *s);
/* The same, then the overrides sets[0..nsets-1] ("section.key=value", e.g. from `run --set`),
 * each validated like a line of the file; errors name "--set section.key". */
int sd_scene_load_set(sd_scene **out, const char *path, const char *quality, const char *const *sets, int nsets,
                      char *err, size_t errlen);

/* Defaults for every key (used by tests that build parameters in code). */
void sd_params_defaults(sd_params *p);

/* Print every key with type, range, default, unit and meaning (for --help). */
void sd_scene_print_keys(FILE *f);

struct sd_h5;
/* Write every parameter as an attribute of group `group` (created if needed), plus
 * the attributes scene_text, scene_path, quality. Returns 0 on success. */
int sd_scene_write_h5(const sd_scene *s, struct sd_h5 *h, const char *group);

#endif
