/* swim_cont: the swim task's continuation protocol (task_swim_cont.c) and what it shares with the
 * quasi-static protocol of task_swim.c: the recorder of snap frames, the per-vertex fields of a
 * shape, and the writer of the first cycle's shapes. */
#ifndef SD_SWIM_CONT_H
#define SD_SWIM_CONT_H

#include "io.h"
#include "progress.h"
#include "scene.h"
#include "swim.h"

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

/* shapes_cycle1/: positions (ns x 3 nv, lab frame), the fields (ns x 3 nv: strain, force, attraction
 * energy, nv each per row), alpha and t of each row, and the displacement from mesh/x0. pos is
 * modified (the displacement is computed in place). Returns 0 or non-zero. */
int sd_swim_write_shapes(sd_h5 *h, const sd_mesh *m, double *pos, const double *fld, int ns, const double *alpha, const double *t);

typedef struct {
    const sd_params *p;
    const sd_mesh *m;
    sd_model *md;
    sd_swimmer *sw;
    sd_progress *pr;
    sd_swim_snaprec *rec;   /* NULL: no snap frames */
} sd_swim_env;

/* The cycles of the continuation protocol (swim.integrator = "continuation"): writes swim/, cycles/,
 * shapes_cycle1/ and the results. Returns 0, or non-zero with a message. */
int sd_swim_continuation(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen);

#endif
