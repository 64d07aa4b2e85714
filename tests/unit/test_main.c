/* The test runner: every suite, with Check. The last line is "N passed, N failed".
 * Tests that measure something print a line "MEASURED: ..." so the numbers are in the log. */
#include "tests.h"
#include "blaskernel.h"

#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

const char *sd_test_bin(void)
{
    const char *b = getenv("SD_BIN");
    return b && *b ? b : "bin/snapdisk";
}

double sd_test_result(const char *file, const char *name)
{
    char cmd[800], line[512];
    snprintf(cmd, sizeof cmd, "%s results '%s'", sd_test_bin(), file);
    FILE *f = popen(cmd, "r");
    double v = NAN;
    size_t nl = strlen(name);
    while (f && fgets(line, sizeof line, f))
        if (!strncmp(line, name, nl) && line[nl] == '\t') v = strtod(line + nl + 1, NULL);
    if (f) pclose(f);
    return v;
}

void sd_test_result_str(const char *file, const char *name, char *buf, size_t n)
{
    char cmd[800], line[4096];
    snprintf(cmd, sizeof cmd, "%s results '%s'", sd_test_bin(), file);
    FILE *f = popen(cmd, "r");
    size_t nl = strlen(name);
    buf[0] = 0;
    while (f && fgets(line, sizeof line, f))
        if (!strncmp(line, name, nl) && line[nl] == '\t') {
            const char *v = line + nl + 1;
            snprintf(buf, n, "%.*s", (int)strcspn(v, "\t\n"), v);
        }
    if (f) pclose(f);
}

int sd_test_sh(const char *cmd, char *log, size_t logn)
{
    char path[] = "/tmp/sd_test_log_XXXXXX", full[4096];
    int fd = mkstemp(path);
    if (fd < 0) return -1;
    close(fd);
    snprintf(full, sizeof full, "%s > '%s' 2>&1", cmd, path);
    int st = system(full);
    FILE *f = fopen(path, "r");
    size_t n = f ? fread(log, 1, logn - 1, f) : 0;
    log[n] = 0;
    if (f) fclose(f);
    remove(path);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int sd_test_run(const char *args, char *log, size_t logn)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s", sd_test_bin(), args);
    return sd_test_sh(cmd, log, logn);
}

int sd_test_exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0;
}

void sd_test_mkdtemp(char *dir, size_t n, const char *prefix)
{
    snprintf(dir, n, "/tmp/%s_XXXXXX", prefix);
    ck_assert_ptr_nonnull(mkdtemp(dir));
}

/* The directory of this process's fixed-name test files: /tmp/sd_test_XXXXXX from mkdtemp, made
 * on first use and removed at exit by the process that made it (Check forks every test, so each
 * test has its own), so that two `make test` at once never share a file. */
static char tmp_dir[64];
static pid_t tmp_owner;
static char **tmp_strs; /* the paths handed out, freed at exit */
static size_t tmp_n;

static void tmp_remove(void)
{
    if (!tmp_dir[0] || getpid() != tmp_owner) return;
    sd_test_rmtree(tmp_dir);
    for (size_t k = 0; k < tmp_n; k++) free(tmp_strs[k]);
    free(tmp_strs);
    tmp_strs = NULL;
    tmp_n = 0;
}

const char *sd_test_tmp(const char *s)
{
    if (!tmp_dir[0] || tmp_owner != getpid()) {
        snprintf(tmp_dir, sizeof tmp_dir, "/tmp/sd_test_XXXXXX");
        if (!mkdtemp(tmp_dir)) { perror("mkdtemp"); exit(1); }
        if (!tmp_owner) atexit(tmp_remove);
        tmp_owner = getpid();
    }
    size_t n = strlen(s) + 1, k = 0;
    for (const char *q = s; (q = strstr(q, "/tmp/")); q += 5) k++;
    char *o = malloc(n + k * strlen(tmp_dir));
    if (!o) exit(1);
    char *w = o;
    for (const char *q = s; *q;) {
        if (!strncmp(q, "/tmp/", 5)) { w += sprintf(w, "%s/", tmp_dir); q += 5; }
        else *w++ = *q++;
    }
    *w = 0;
    char **t = realloc(tmp_strs, sizeof *t * (tmp_n + 1));
    if (!t) exit(1);
    tmp_strs = t;
    tmp_strs[tmp_n++] = o;
    return o; /* lives until the test process ends */
}

void sd_test_rmtree(const char *dir)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd)) {}
}

int main(int argc, char **argv)
{
    (void)argc;
    sd_blas_choose(argv); /* the kernels snapdisk itself would run (blaskernel.h) */
    gsl_set_error_handler_off();
    Suite *(*suites[])(void) = {suite_mesh, suite_energy, suite_stability, suite_scene, suite_io, suite_cli, suite_physics, suite_frame, suite_stokes, suite_beads, suite_render, suite_xdmf, suite_robust, suite_extremes, suite_swimcont, suite_swimdyn, suite_brownian, suite_stream, suite_branch, suite_h5damaged, suite_curve};
    setvbuf(stdout, NULL, _IOLBF, 0); /* MEASURED lines survive a failing (forked) test */
    SRunner *sr = srunner_create(NULL);
    for (size_t k = 0; k < sizeof suites / sizeof *suites; k++) srunner_add_suite(sr, suites[k]());
    srunner_run_all(sr, CK_NORMAL);
    int run = srunner_ntests_run(sr), failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    printf("tests: %d passed, %d failed\n", run - failed, failed);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
