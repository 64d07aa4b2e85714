/* checkpoint: a run's resumable state in OUT.h5.ckpt<tag>. See checkpoint.h.
 *
 * File layout (native byte order; a checkpoint is read back on the machine that wrote it, or on
 * one of the same kind in a cluster):
 *   magic "SDCKPT02" | key (u64) | done (i64) | nparts (i64) | nparts sizes (u64) | the parts
 * The key is FNV-1a over the scene text, quality, overrides and version, as the sweep's first
 * checkpoints had it; the file must have exactly the length the header announces. */
#include "checkpoint.h"

#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "progress.h"

static char ck_prefix[4096];
static int ck_resume;
static double ck_every = 60.0;
static uint64_t ck_key;
static const char ck_magic[8] = {'S', 'D', 'C', 'K', 'P', 'T', '0', '2'};

void sd_ckpt_setup(const sd_scene *s, const char *out, int resume, double every_s)
{
    snprintf(ck_prefix, sizeof ck_prefix, "%s", out ? out : "");
    ck_resume = resume;
    ck_every = every_s;
    uint64_t hsh = 1469598103934665603ull;
    const char *parts[4] = {s && s->text ? s->text : "", s ? s->quality : "", s && s->overrides ? s->overrides : "", SD_VERSION};
    for (int i = 0; i < 4; i++)
        for (const unsigned char *c = (const unsigned char *)parts[i];; c++) {
            hsh = (hsh ^ *c) * 1099511628211ull;
            if (!*c) break;
        }
    ck_key = hsh;
}

int sd_ckpt_enabled(void) { return ck_prefix[0] != 0; }
int sd_ckpt_resuming(void) { return ck_resume && ck_prefix[0]; }

int sd_ckpt_due(double *last)
{
    if (!ck_prefix[0]) return 0;
    double now = sd_wall_time();
    if (now - *last < ck_every) return 0;
    *last = now;
    return 1;
}

static void ck_path(char *path, size_t n, const char *tag) { snprintf(path, n, "%s.ckpt%s", ck_prefix, tag); }

int sd_ckpt_save(const char *tag, long done, const sd_ckpt_part *parts, int nparts)
{
    if (!ck_prefix[0]) return 0;
    char path[4200], tmp[4210];
    ck_path(path, sizeof path, tag);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "wb");
    int bad = !f;
    if (f) {
        int64_t hdr[2] = {done, nparts};
        bad = fwrite(ck_magic, 1, 8, f) != 8 || fwrite(&ck_key, sizeof ck_key, 1, f) != 1 || fwrite(hdr, sizeof hdr[0], 2, f) != 2;
        for (int k = 0; k < nparts && !bad; k++) {
            uint64_t n = parts[k].n;
            bad = fwrite(&n, sizeof n, 1, f) != 1;
        }
        for (int k = 0; k < nparts && !bad; k++) bad = parts[k].n && fwrite(parts[k].p, 1, parts[k].n, f) != parts[k].n;
        bad = fclose(f) != 0 || bad;
    }
    if (bad || rename(tmp, path)) {
        unlink(tmp);
#pragma omp critical(progress)
        fprintf(stderr, "%swarning: cannot write the checkpoint %s\n", sd_msg_prefix(), path);
        return 1;
    }
    return 0;
}

/* Read a checkpoint of nparts parts into the first nread of them. whole: the file must have
 * exactly the length the parts announce (a full load); else only its beginning is read (the head).
 * The whole read comes first: the parts are overwritten only when every check has passed. */
static long ck_read(const char *tag, sd_ckpt_part *parts, int nread, int nparts, int whole)
{
    if (!ck_prefix[0]) return 0;
    char path[4200];
    ck_path(path, sizeof path, tag);
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    const size_t hl = 8 + sizeof(uint64_t) + 2 * sizeof(int64_t) + (size_t)nparts * sizeof(uint64_t);
    size_t want = hl;
    for (int k = 0; k < nread; k++) want += parts[k].n;
    /* (a whole load reads one byte more than it wants: a longer file is refused too) */
    char *buf = nread <= nparts ? malloc(want + 1) : NULL;
    size_t got = buf ? fread(buf, 1, want + (size_t)whole, f) : 0;
    fclose(f);
    long done = 0;
    if (buf && got == want && !memcmp(buf, ck_magic, 8)) {
        uint64_t key;
        int64_t hdr[2];
        memcpy(&key, buf + 8, sizeof key);
        memcpy(hdr, buf + 8 + sizeof key, sizeof hdr);
        int ok = key == ck_key && hdr[0] > 0 && hdr[1] == nparts;
        for (int k = 0; k < nread && ok; k++) {
            uint64_t n;
            memcpy(&n, buf + 8 + sizeof key + sizeof hdr + k * sizeof n, sizeof n);
            ok = n == parts[k].n;
        }
        if (ok) {
            size_t off = hl;
            for (int k = 0; k < nread; k++) {
                if (parts[k].n) memcpy(parts[k].p, buf + off, parts[k].n);
                off += parts[k].n;
            }
            done = (long)hdr[0];
        }
    }
    free(buf);
    if (!done) {
#pragma omp critical(progress)
        fprintf(stderr, "%s%s is not a checkpoint of this scene, quality, overrides and version: not used\n", sd_msg_prefix(), path);
    }
    return done;
}

long sd_ckpt_load(const char *tag, sd_ckpt_part *parts, int nparts) { return ck_read(tag, parts, nparts, nparts, 1); }

long sd_ckpt_load_head(const char *tag, sd_ckpt_part *parts, int nhead, int nparts) { return ck_read(tag, parts, nhead, nparts, 0); }

/* every OUT.h5.ckpt* beside the output (of any tag, and a .tmp a kill left) */
void sd_ckpt_clear(void)
{
    if (!ck_prefix[0]) return;
    char dir[4096], base[4200], path[8400];
    const char *sl = strrchr(ck_prefix, '/');
    snprintf(dir, sizeof dir, "%.*s", sl ? (int)(sl - ck_prefix) + 1 : 1, sl ? ck_prefix : ".");
    snprintf(base, sizeof base, "%s.ckpt", sl ? sl + 1 : ck_prefix);
    DIR *d = opendir(dir);
    if (!d) return;
    const size_t nb = strlen(base);
    for (struct dirent *e; (e = readdir(d));)
        if (!strncmp(e->d_name, base, nb)) {
            snprintf(path, sizeof path, "%s%s%s", dir, sl ? "" : "/", e->d_name);
            unlink(path);
        }
    closedir(d);
}
