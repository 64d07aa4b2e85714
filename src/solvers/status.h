/* status: the one outcome type of the solvers and the protocols built on them.
 *
 * Every function that runs an iteration, follows a branch or integrates a trajectory returns one of
 * these, with the message (where there is one) in the caller's err buffer. SD_OK is 0, so `if (rc)`
 * still reads "did not succeed". sd_status_name gives the name a run records as its outcome
 * (results/outcome, read by the pipeline with `snapdisk results`), never the message text.
 */
#ifndef SD_STATUS_H
#define SD_STATUS_H

typedef enum {
    SD_OK = 0,            /* converged, or the run completed */
    SD_NOT_CONVERGED = 1, /* the iteration stopped short of its tolerance (iteration limit, no progress) */
    SD_FOLD = 2,          /* a fold of the followed branch was reached: no equilibrium beyond it nearby */
    SD_RANGE_END = 3,     /* the parameter's range ended before the sought point (e.g. stable up to alpha_max) */
    SD_MESH_FOLDED = 4,   /* a triangle of the mesh collapsed: the discrete model has no state beyond */
    SD_ERROR = 5,         /* a failure: out of memory, a library error, bad input (the message says which) */
    SD_SNAP_DECAYED = 6   /* the seed of a snap decayed: the state is stable to it, nothing snapped */
} sd_status;

/* the outcome's name as recorded: "ok", "not_converged", "fold", "range_end", "mesh_folded", "error",
 * "snap_decayed" */
static inline const char *sd_status_name(sd_status s)
{
    switch (s) {
    case SD_OK: return "ok";
    case SD_NOT_CONVERGED: return "not_converged";
    case SD_FOLD: return "fold";
    case SD_RANGE_END: return "range_end";
    case SD_MESH_FOLDED: return "mesh_folded";
    case SD_ERROR: return "error";
    case SD_SNAP_DECAYED: return "snap_decayed";
    }
    return "error";
}

#endif
