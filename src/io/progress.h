/* progress: one status line on stderr for long runs.
 * On a terminal the line is redrawn in place (step, what, elapsed, estimated time left);
 * otherwise one line is printed per stage (sd_progress_stage) and at most every 30 s, each
 * starting with the run's label (sd_progress_label: the output file's name, so that the lines of
 * runs sharing one stderr under make -j say whose they are), or "snapdisk" without one. */
#ifndef SD_PROGRESS_H
#define SD_PROGRESS_H

typedef struct {
    int tty, quiet;
    double t0, last;
    long total, done;
    char stage[64];
    char label[128];
} sd_progress;

void sd_progress_init(sd_progress *p, int quiet);
/* The label of the lines printed outside a terminal: the base name of `path` (the run's -o file). */
void sd_progress_label(sd_progress *p, const char *path);
/* The prefix of the run's own messages on stderr (warnings, notes): "snapdisk: " and, once a run's
 * label is set by sd_progress_label, "snapdisk: LABEL: ", so that a warning of one of several runs
 * sharing a log says whose it is. Set once per process, before any thread starts. */
const char *sd_msg_prefix(void);
/* A new stage with `total` steps. */
void sd_progress_stage(sd_progress *p, const char *stage, long total);
/* One more step done; `what` says where we are (e.g. "alpha=1.0234 E=1.2e-3"). */
void sd_progress_step(sd_progress *p, const char *what);
/* The same line within a long step, without counting a step (NULL p: nothing). */
void sd_progress_note(sd_progress *p, const char *what);
void sd_progress_end(sd_progress *p);
/* Wall-clock seconds since an arbitrary origin. */
double sd_wall_time(void);

#endif
