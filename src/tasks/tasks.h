/* tasks: what a scene's `task` key runs. Each task reads its parameters from the scene, writes its
 * series and derived numbers (the /results group) into an open HDF5 file, and reports progress.
 * Returns SD_OK, or how the run ended short of its output with a message in err: SD_MESH_FOLDED
 * (the swim task: a triangle collapsed during a snap or the driven dynamics; nothing of the task is
 * written, the caller records the outcome, sd_run_outcome) or another failure's code (SD_ERROR for
 * the sweep, critical, beads9 and flow tasks; nothing is committed then).
 *
 *  sweep    quasi-static alpha sweeps of the free or framed disk (figs 5, 8; tasks.c): from the flat
 *           disk at alpha = 1 up to alpha_max and back down to 1 (legs e_up, e_down), and from 1 down
 *           to alpha_min and back up (legs h_down, h_up); a kick and a minimisation at each point,
 *           energies, height and lowest Hessian eigenvalues recorded. The two directions run in
 *           parallel (two OpenMP threads, one RNG stream each, so results do not depend on the
 *           thread count). With sweep.method = "continuation", every branch instead
 *           (task_sweep_cont.c).
 *  critical the flat state's threshold alpha_c,e (or alpha_c,f of the framed disk) over a table of
 *           materials and meshes (fig 6; tasks.c, the root finder in flat.c).
 *  swim     swelling cycles of the framed disk in a viscous fluid (figs 1, 10, 11; task_swim.c, the
 *           continuation protocol in task_swim_cont.c).
 *  beads9   the 9-bead swimmer's prescribed stroke (fig 13; task_beads.c).
 *  flow     the flow around both swimmers at the start of each phase (fig 14, table 1; task_flow.c).
 */
#ifndef SD_TASKS_H
#define SD_TASKS_H

#include <stddef.h>
#include "io.h"
#include "progress.h"
#include "scene.h"
#include "status.h"

sd_status sd_task_sweep(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
/* The sweep with sweep.method = "continuation" (task_sweep_cont.c): every equilibrium branch,
 * stable and unstable (group continuation), the bifurcation points and folds, the energy barriers
 * (group barrier). Called by sd_task_sweep. */
sd_status sd_task_sweep_cont(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
sd_status sd_task_swim(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
sd_status sd_task_beads9(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
sd_status sd_task_flow(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
sd_status sd_task_critical(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);

/* Whether a run that ends with outcome o writes its output: SD_OK, and SD_MESH_FOLDED (a reading of
 * the scene that has no value on its mesh: the output holds the scene and the outcome, not the
 * task's series). Every other outcome is a failure that writes nothing. */
int sd_outcome_recorded(sd_status o);
/* The run's outcome as results: outcome (sd_status_name(o)) and, unless o is SD_OK, outcome_message
 * (the message that says why). Returns 0, or non-zero (sd_h5_error). */
int sd_run_outcome(sd_h5 *h, sd_status o, const char *message);

#endif
