#include "progress.h"

#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

double sd_wall_time(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void sd_progress_init(sd_progress *p, int quiet)
{
    memset(p, 0, sizeof *p);
    p->tty = isatty(2);
    p->quiet = quiet;
    p->t0 = p->last = sd_wall_time();
    snprintf(p->label, sizeof p->label, "snapdisk");
}

static char msg_prefix[160] = "snapdisk: ";

const char *sd_msg_prefix(void) { return msg_prefix; }

void sd_progress_label(sd_progress *p, const char *path)
{
    const char *base = path ? strrchr(path, '/') : NULL;
    base = base ? base + 1 : path;
    if (base && *base) {
        snprintf(p->label, sizeof p->label, "%s", base);
        snprintf(msg_prefix, sizeof msg_prefix, "snapdisk: %s: ", p->label);
    }
}

void sd_progress_stage(sd_progress *p, const char *stage, long total)
{
    if (p->tty && !p->quiet && p->stage[0]) fputc('\n', stderr);
    snprintf(p->stage, sizeof p->stage, "%s", stage);
    p->total = total;
    p->done = 0;
    if (!p->quiet && !p->tty) fprintf(stderr, "%s: %s (%ld steps, %.1f s elapsed)\n", p->label, stage, total, sd_wall_time() - p->t0);
}

void sd_progress_step(sd_progress *p, const char *what)
{
    p->done++;
    if (p->quiet) return;
    double now = sd_wall_time(), el = now - p->t0;
    if (p->tty) {
        if (now - p->last < 0.2 && p->done < p->total) return;
        p->last = now;
        double left = p->done > 0 ? (now - p->t0) / p->done * (p->total - p->done) : 0;
        fprintf(stderr, "\r\033[K%s %ld/%ld  %s  elapsed %.0fs  left ~%.0fs", p->stage, p->done, p->total, what, el, left);
    } else if (now - p->last > 30.0) {
        p->last = now;
        fprintf(stderr, "%s: %s %ld/%ld %s (%.0f s elapsed)\n", p->label, p->stage, p->done, p->total, what, el);
    }
}

void sd_progress_note(sd_progress *p, const char *what)
{
    if (!p || p->quiet) return;
    p->done--;
    sd_progress_step(p, what);
}

void sd_progress_end(sd_progress *p)
{
    if (!p->quiet && p->tty && p->stage[0]) fputc('\n', stderr);
    if (!p->quiet) fprintf(stderr, "%s: done in %.1f s\n", p->tty ? "snapdisk" : p->label, sd_wall_time() - p->t0);
}
