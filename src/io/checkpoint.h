/* checkpoint: the resumable state of a long run (`snapdisk run --resume`).
 *
 * A task that can be resumed saves its state, a list of buffers, to OUT.h5.ckpt<tag> now and then
 * (sd_ckpt_due says when) and, when resuming, restores it before its loop. A checkpoint is
 * written to a .tmp and renamed, so a kill while writing keeps the previous one. It is tied by a
 * key to the scene text, quality level, overrides and program version, and by its header to the
 * tag, the count of its parts and the size of each: a checkpoint of another run, or of the same
 * run with another mesh size, is refused with a message and the run starts from the beginning.
 * Whatever the task's loop depends on from one step to the next must be in the parts (shape, RNG
 * state, the series so far, counters), so that a resumed run gives the uninterrupted run's output.
 *
 * The tags in use: "0", "1" (the sweep's two directions), "crit" (critical), "flow" (flow), "swim" (the swim
 * task's alpha-step protocols: euler, rkf45, quasistatic and release = "paper"), "cont" (the swim task's
 * continuation protocol, at a branch point).
 * sd_ckpt_clear removes them all (every OUT.h5.ckpt*) once the output is committed.
 *
 * Usage (one step of a loop; `done` counts the steps finished):
 *     sd_ckpt_part parts[] = {{x, sizeof(double) * n3}, {&best, sizeof best}, {rng_state, rng_size}};
 *     long done = sd_ckpt_resuming() ? sd_ckpt_load("flow", parts, 3) : 0;
 *     double last = sd_wall_time();
 *     for (k = done; k < n; k++) { ...step k...; if (sd_ckpt_due(&last)) sd_ckpt_save("flow", k + 1, parts, 3); }
 * The functions are safe to call from several OpenMP threads with different tags. */
#ifndef SD_CHECKPOINT_H
#define SD_CHECKPOINT_H

#include <stddef.h>
#include "scene.h"

/* One buffer of a checkpoint: n bytes at p (read into p on load). */
typedef struct {
    void *p;
    size_t n;
} sd_ckpt_part;

/* Set once per run, before the task: OUT.h5 (checkpoints are OUT.h5.ckpt<tag>; NULL or "": none),
 * whether to resume, and the seconds between checkpoints (0: at every sd_ckpt_due). */
void sd_ckpt_setup(const sd_scene *s, const char *out, int resume, double every_s);
/* --resume was given and checkpoints have a place. */
int sd_ckpt_resuming(void);
/* Checkpoints have a place (an output was named). */
int sd_ckpt_enabled(void);
/* Time for the next checkpoint (every_s of wall time since *last); if so, *last becomes now. */
int sd_ckpt_due(double *last);
/* Save the parts under tag with `done` (> 0) steps finished. 0 on success; on failure a warning
 * is printed and the run goes on. */
int sd_ckpt_save(const char *tag, long done, const sd_ckpt_part *parts, int nparts);
/* Restore the parts from a matching checkpoint: returns its `done`, or 0 (no checkpoint, or a
 * refused one, said on stderr; the parts are then untouched). */
long sd_ckpt_load(const char *tag, sd_ckpt_part *parts, int nparts);
/* The first nhead of the nparts parts of a matching checkpoint, for a state whose later parts have
 * sizes the first ones say (rows so far): returns its `done` with those parts read, or 0 (no
 * checkpoint, or a refused one, said on stderr; the parts are then untouched). sd_ckpt_load with
 * all the parts, sized from them, then reads the whole and checks its length. */
long sd_ckpt_load_head(const char *tag, sd_ckpt_part *parts, int nhead, int nparts);
/* Remove every checkpoint of the output, OUT.h5.ckpt* (after the output is committed). */
void sd_ckpt_clear(void);

#endif
