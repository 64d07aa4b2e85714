/* swim_shared: what the swim task's protocols (task_swim.c, task_swim_cont.c) and the flow task
 * (task_flow.c) share: the swimmer of a scene, the quasi-static alpha step, the recorder of snap
 * frames, the per-vertex fields of a shape and the writer of the first cycle's shapes. */
#ifndef SD_SWIM_SHARED_H
#define SD_SWIM_SHARED_H

#include <stddef.h>
#include "energy.h"
#include "io.h"
#include "mesh.h"
#include "scene.h"
#include "stokes.h"
#include "swim.h"

/* The framed disk of the scene as a swimmer: mesh, model (frame, attraction, swelling mode) and
 * beads; on failure everything made so far is left in *m, *md, *sw for the caller to free. */
int sd_swim_setup(const sd_params *p, int nthreads, sd_mesh **m, sd_model **md, sd_swimmer **sw, sd_stokes *st, char *err, size_t errlen);
/* The model and the swimmer of sd_swim_setup on a mesh made already, with beads st (another
 * swimmer of the same disk: an ensemble's trajectories each have their own); on failure what was
 * made is left in *md, *sw for the caller to free. */
int sd_swim_model(const sd_params *p, const sd_mesh *m, const sd_stokes *st, sd_model **md, sd_swimmer **sw, char *err, size_t errlen);
/* The swelling factor at step k of the stepped protocols' cycle (and the flow task's): 1 ->
 * swim.alpha_max in swim.steps equal steps, then back (k counted over all cycles). */
double sd_swim_step_alpha(const sd_params *p, int k);

/* One quasi-static alpha step of the swimming disk: the shape was xprev before the
 * kick; minimise; if some bead moves more than swim.snap_jump it is a snap, integrated by RKF45
 * (obs, if not NULL, sees every integrator step); otherwise force-free kinematics along the
 * straight path. xnew gets the new equilibrium. nsnap counts snaps. Returns SD_OK, or the failure's
 * code with a message in err: SD_ERROR (a minimisation's energy not finite, a failed kinematic
 * step), or the snap's integration's (sd_swimmer_relax). */
sd_status sd_qs_step(sd_swimmer *sw, sd_model *md, const sd_params *p, const double *xprev, double *xnew, sd_relax_dyn_info *inf,
               int *nsnap, sd_relax_observer obs, void *ctx, char *err, size_t errlen);

/* Frames of the first cycle's snaps for movies and fig 1: lab-frame bead positions every
 * swim.snap_frame_dt of hydrodynamic time within each integrated snap (and its first instant). */
typedef struct {
    double dt, next, z0;    /* spacing; next time to record; z_com of the start, to report relative heights */
    int n3, step, n, cap;   /* floats per frame; row (alpha step) of this snap; frames kept; capacity */
    double alpha, *x, *t, *al, *st, *dz, *zc;
    int full;               /* the cap was reached: later frames were dropped */
} sd_swim_snaprec;

/* an sd_relax_observer that records into an sd_swim_snaprec */
void sd_swim_snap_obs(void *ctx, const sd_swimmer *sw, double t, const double *vrel, const double *U);

/* Per-vertex fields of a shape: mean relative spring strain, |dE/dx_i|, attraction energy (nv each);
 * g is 3 nv scratch. */
void sd_swim_vertex_fields(const sd_model *md, const double *xr, double *g, double *strain, double *force, double *eatt);

/* The cycles of a protocol that integrates one cycle at a time (continuation, dynamic), run by
 * sd_swim_cycles: the protocol integrates cycle cy from the swimmer's state, appending rows to its
 * columns, and gives its own per-cycle quantity; the driver measures the net and the return to
 * the cycle's start, and once a cycle has returned to its start to 1e-7 R (the periodic stroke),
 * with swim.periodic the later cycles are that stroke again, its rows translated by its net. */
typedef struct {
    void *s;                     /* the protocol's state, for integrate */
    sd_status (*integrate)(void *s, int cy, double *xc, char *err, size_t errlen); /* SD_OK, or how the cycle failed (err) */
    double **col;                /* its columns (ncol), *n rows, *cap allocated */
    int ncol, *n, *cap;
    int t_col, z_col, time_col;  /* t / T_sw, z_CoM, and the time column (-1: none) */
    double period;               /* the time a cycle takes in time_col */
    int first_row_in_cycle;      /* 1: the run's first row belongs to cycle 1 (a repeat copies it too) */
    int repeat_steps;            /* progress steps a repeated cycle counts */
    int n3;                      /* the swimmer's shape coordinates (3 nv) */
} sd_cycler;

typedef struct {
    int integrated;              /* cycles integrated */
    int periodic;                /* the periodic stroke's cycle (-1: none returned to its start) */
    double ret_first, ret_periodic, ret_last; /* return errors of cycle 1, the periodic cycle, the last integrated [R] */
    int *cstart;                 /* cycles + 1: the row before each cycle's first (cstart[cycles]: the last row) */
    /* the cycle being integrated: its number, z_CoM before it and its starting shape (xstart: 3 nv,
     * the caller's, or NULL: the driver's own), what a protocol's checkpoint saves with the fields
     * above, cyc and xc; resume = 1: the driver starts in cycle `cycle` with all of that restored,
     * and the protocol's integrate continues that cycle from its own checkpoint */
    int cycle, resume;
    double z0, *xstart;
} sd_cycles_info;

/* The p->cycles cycles of C: the nets into cyc, the protocol's quantities into xc (a repeated cycle:
 * the periodic stroke's), I filled (I->cstart: p->cycles + 1 ints, the caller's). Returns SD_OK,
 * or the failed cycle's code (its integrate's; SD_ERROR: out of memory), with err. */
sd_status sd_swim_cycles(const sd_params *p, sd_swimmer *sw, sd_progress *pr, const sd_cycler *C, double *cyc, double *xc, sd_cycles_info *I, char *err,
                   size_t errlen);

/* What every swim protocol writes of its run: the swim/ columns (ncol series of rows rows: name,
 * unit and description each) and cycles/ (cycle, dz_com, and the protocol's own per-cycle series
 * xname: x, xunit, xdesc). Returns 0, or non-zero (sd_h5_error; out of memory too). */
int sd_swim_write_series(sd_h5 *h, int ncol, const char *const *name, const char *const *unit, const char *const *desc, double *const *col,
                         size_t rows, int cycles, const double *dz, const char *xname, const double *x, const char *xunit, const char *xdesc);

/* shapes_cycle1/: positions (ns x 3 nv, lab frame), the fields (ns x 3 nv: strain, force, attraction
 * energy, nv each per row), alpha and t of each row, and the displacement from mesh/x0. pos is
 * modified (the displacement is computed in place). Returns 0 or non-zero. */
int sd_swim_write_shapes(sd_h5 *h, const sd_mesh *m, double *pos, const double *fld, int ns, const double *alpha, const double *t);

#endif
