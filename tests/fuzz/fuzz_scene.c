/* libFuzzer target for the scene parser (make fuzz; clang -fsanitize=fuzzer,address,undefined).
 *
 * Each input is written to a scene file and loaded at three quality levels, and its first line is
 * also tried as a --set override on a good scene. The parser must return (no crash, no hang, no
 * leak: the sanitizers see to that) and, when it refuses, give one line that starts with the file
 * name (or "--set"); a violated contract aborts, which libFuzzer reports as a crash. Inputs that
 * once failed are kept in tests/fuzz/regress/ and replayed by `make test` (tests/unit/test_robust.c). */
#include "../../src/io/scene.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char path[64];

static void cleanup(void) { unlink(path); }

static void check(int rc, sd_scene *s, const char *err, const char *prefix)
{
    if (rc == 0) {
        if (!s) abort();
        sd_scene_free(s);
        return;
    }
    if (s) abort();                                   /* no scene on failure */
    if (strncmp(err, prefix, strlen(prefix))) abort(); /* the message names the file */
    if (strchr(err, '\n')) abort();                   /* and is one line */
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!path[0]) {
        snprintf(path, sizeof path, "/tmp/sd_fuzz_%d.cfg", (int)getpid());
        atexit(cleanup);
    }
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    static const char *const quals[] = {"paper", "draft", "fine"};
    char err[1024];
    for (int q = 0; q < 3; q++) {
        sd_scene *s = (sd_scene *)1;
        err[0] = 0;
        int rc = sd_scene_load(&s, path, quals[q], err, sizeof err);
        check(rc, s, err, path);
    }
    /* the first line as an override of a good scene */
    char set[256];
    size_t n = 0;
    while (n < size && n < sizeof set - 1 && data[n] != '\n' && data[n]) n++;
    memcpy(set, data, n);
    set[n] = 0;
    const char *sets[1] = {set};
    sd_scene *s = (sd_scene *)1;
    err[0] = 0;
    int rc = sd_scene_load_set(&s, "tests/scenes/sweep_small.cfg", "paper", sets, 1, err, sizeof err);
    check(rc, s, err, "--set");
    return 0;
}
