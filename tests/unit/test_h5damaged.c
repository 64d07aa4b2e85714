/* h5damaged: HDF5 files that crash libhdf5 itself (tests/fuzz/h5-findings/, found by make fuzz-h5).
 *
 * Every file there goes through every read-only command (results, export, xdmf, render): none may
 * die by a signal, and a refusal names the file and leaves no output (OUT.xmf, OUT.png or their
 * .tmp). For the commands listed in tests/fuzz/h5-findings/crashes.tsv, where the library does
 * crash, the command must say so: exit 1 and "FILE: the HDF5 library crashed reading this file
 * (signal N): the file is damaged" (src/io/readguard.c). Under the sanitizer build (make test SAN=1)
 * AddressSanitizer may report the library's overflow first; that report, with exit 1, counts too.
 *
 * tests/fuzz/regress-h5/ holds the inputs on which make fuzz-h5 found faults of ours (fixed): they
 * are replayed in-process through the export of every group the fuzz target tries, results and
 * xdmf. tests/fuzz/corpus-h5.tar.xz is the fuzzer's corpus (merged: a smallest set of inputs with
 * the coverage of the whole run; make fuzz-h5-keep writes it): each input is replayed in a child
 * process as the fuzz target read it. Each reader returns, and a refusal names the file and does
 * not call damage a shortage of memory. */
#include "tests.h"
#pragma GCC diagnostic ignored "-Wformat-truncation"
#include "io.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define FINDINGS "tests/fuzz/h5-findings"

static char tmpdir[256];

static void setup(void) { sd_test_mkdtemp(tmpdir, sizeof tmpdir, "sd_test_h5damaged"); }

static void teardown(void) { sd_test_rmtree(tmpdir); }

/* args with FILE and OUT substituted */
static void expand(const char *tmpl, const char *file, const char *out, char *dst, size_t n)
{
    size_t k = 0;
    for (const char *p = tmpl; *p && k + 1 < n;) {
        const char *sub = !strncmp(p, "FILE", 4) ? file : !strncmp(p, "OUT", 3) ? out : NULL;
        if (sub) {
            k += (size_t)snprintf(dst + k, n - k, "'%s'", sub);
            p += !strncmp(p, "FILE", 4) ? 4 : 3;
        } else {
            dst[k++] = *p++;
        }
        if (k >= n) k = n - 1;
    }
    dst[k] = 0;
}

/* none of OUT.xmf, OUT.png and their .tmp exists */
static int no_output(const char *out, char *which, size_t n)
{
    const char *ext[] = {".xmf", ".xmf.tmp", ".png", ".png.tmp"};
    for (int i = 0; i < 4; i++) {
        char p[600];
        snprintf(p, sizeof p, "%s%s", out, ext[i]);
        if (sd_test_exists(p)) { snprintf(which, n, "%s", p); return 0; }
    }
    return 1;
}

static int sanitized(void) { return strstr(sd_test_bin(), "/san/") != NULL; }

START_TEST(test_listed_crashes)
{
    FILE *f = fopen(FINDINGS "/crashes.tsv", "r");
    ck_assert_ptr_nonnull(f);
    char line[1024], out[400], args[2400], log[8192], left[600];
    snprintf(out, sizeof out, "%s/OUT", tmpdir);
    int n = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n') continue;
        line[strcspn(line, "\n")] = 0;
        char *tab = strchr(line, '\t');
        ck_assert_msg(tab, "crashes.tsv: no tab in '%s'", line);
        *tab = 0;
        char file[600];
        snprintf(file, sizeof file, FINDINGS "/%s", line);
        ck_assert_msg(sd_test_exists(file), "crashes.tsv names %s, which is not there", file);
        expand(tab + 1, file, out, args, sizeof args);
        int rc = sd_test_run(args, log, sizeof log);
        char want[800];
        snprintf(want, sizeof want, "snapdisk: %s: the HDF5 library crashed reading this file (signal ", file);
        int said = strstr(log, want) && strstr(log, "): the file is damaged\n");
        int asan = sanitized() && strstr(log, "ERROR: AddressSanitizer");
        ck_assert_msg(rc == 1, "%s: exit %d, want 1 (a signal death is > 2): %s", args, rc, log);
        ck_assert_msg(said || asan, "%s: no crash message naming the file: %s", args, log);
        ck_assert_msg(no_output(out, left, sizeof left), "%s: %s left behind", args, left);
        printf("MEASURED: %s: exit %d, %.*s", args, rc, (int)strcspn(log, "\n") + 1, strstr(log, "snapdisk:") ? strstr(log, "snapdisk:") : log);
        n++;
    }
    fclose(f);
    ck_assert_int_ge(n, 5);
}
END_TEST

START_TEST(test_every_command)
{
    const char *cmds[] = {"results FILE", "export FILE results", "export FILE sweep_e_up", "export FILE mesh", "xdmf FILE -o OUT.xmf",
                          "render FILE -o OUT.png --size 60x40"};
    const int nc = (int)(sizeof cmds / sizeof *cmds);
    DIR *d = opendir(FINDINGS);
    ck_assert_ptr_nonnull(d);
    struct dirent *e;
    char out[400], args[2400], log[8192], left[600];
    snprintf(out, sizeof out, "%s/OUT", tmpdir);
    int files = 0, crashed = 0, refused = 0, ok = 0;
    while ((e = readdir(d))) {
        size_t L = strlen(e->d_name);
        if (L < 4 || strcmp(e->d_name + L - 3, ".h5")) continue;
        char file[600];
        snprintf(file, sizeof file, FINDINGS "/%s", e->d_name);
        for (int c = 0; c < nc; c++) {
            expand(cmds[c], file, out, args, sizeof args);
            int rc = sd_test_run(args, log, sizeof log);
            ck_assert_msg(rc >= 0 && rc <= 1, "%s: exit %d (want 0 or 1; a signal death is > 2): %s", args, rc, log);
            if (rc) {
                ck_assert_msg(strstr(log, file), "%s: message does not name the file: %s", args, log);
                ck_assert_msg(no_output(out, left, sizeof left), "%s: %s left behind", args, left);
                if (strstr(log, "the HDF5 library crashed")) crashed++;
                else refused++;
            } else {
                ok++;
            }
            /* what a success wrote does not count against the next command */
            char p[600];
            snprintf(p, sizeof p, "%s.xmf", out); remove(p);
            snprintf(p, sizeof p, "%s.png", out); remove(p);
        }
        files++;
    }
    closedir(d);
    printf("MEASURED: %d damaged files x %d read commands: %d library crashes reported, %d refusals, %d successes, no signal death\n",
           files, nc, crashed, refused, ok);
    ck_assert_int_ge(files, 4);
    ck_assert_int_ge(crashed, 5);
}
END_TEST

int sd_cmd_xdmf(int argc, char **argv);

/* Every input of dir through the readers; returns how many, counts refusals in *refused. With
 * isolate (the corpus), each file is read in a child process of its own and exactly as the fuzz
 * target read it (one group, chosen by the input's length, then results and xdmf): the library
 * keeps state between calls (free lists, caches), and reading a corpus input through all 13 groups
 * in one process crashed libhdf5 (SIGSEGV in the plain build) where each command alone reads it
 * cleanly. */
static int replay_dir(const char *dir, FILE *sink, const char *xmf, int *refused, int isolate)
{
    static const char *const groups[] = {"sweep_e_up", "sweep_h_down", "critical", "swim", "cycles", "beads9", "flow_disk_12",
                                         "farfield_bead9_23", "zeros_disk_31", "snaps_cycle1", "mesh", "results", "no_such_group"};
    const size_t ng = sizeof groups / sizeof *groups;
    DIR *d = opendir(dir);
    ck_assert_msg(d != NULL, "cannot open %s", dir);
    struct dirent *e;
    int files = 0;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.' || !strcmp(e->d_name, "README.md")) continue;
        char file[600], err[1024];
        snprintf(file, sizeof file, "%s/%s", dir, e->d_name);
        if (isolate) {
            fflush(NULL);
            pid_t pid = fork();
            ck_assert_int_ge(pid, 0);
            if (pid == 0) {
                /* the child reads the file as the fuzz target did (the group that the input's length
                 * picks, then results and xdmf) and exits with 10 + its refusals, or 3 if a refusal
                 * did not name the file or called damage a shortage of memory */
                int bad = 0, n = 0;
                struct stat sb;
                const size_t pick = stat(file, &sb) == 0 ? (size_t)sb.st_size % ng : 0;
                for (size_t g = 0; g <= ng; g++) {
                    if (g < ng && g != pick) continue;
                    err[0] = 0;
                    int rc = g < ng ? sd_h5_export_group(file, groups[g], sink, err, sizeof err) : sd_h5_export_results(file, sink, err, sizeof err);
                    if (rc) { n++; if (!strstr(err, file) || strstr(err, "out of memory")) { fprintf(stderr, "%s: %s\n", file, err); bad = 1; } }
                }
                char *argv[] = {"xdmf", file, "-o", (char *)xmf, NULL};
                if (sd_cmd_xdmf(4, argv) && sd_test_exists(xmf)) bad = 1;
                remove(xmf);
                _exit(bad ? 3 : (n > 100 ? 100 : n) + 10);
            }
            int st;
            ck_assert_int_eq(waitpid(pid, &st, 0), pid);
            ck_assert_msg(WIFEXITED(st), "%s: a reader died by signal %d", file, WIFSIGNALED(st) ? WTERMSIG(st) : 0);
            ck_assert_msg(WEXITSTATUS(st) != 3, "%s: a refusal did not name the file, or called damage a shortage of memory", file);
            *refused += WEXITSTATUS(st) - 10;
            files++;
            continue;
        }
        for (size_t g = 0; g <= ng; g++) {
            err[0] = 0;
            int rc = g < ng ? sd_h5_export_group(file, groups[g], sink, err, sizeof err) : sd_h5_export_results(file, sink, err, sizeof err);
            if (!rc) continue;
            (*refused)++;
            ck_assert_msg(strstr(err, file), "%s %s: message does not name the file: %s", file, g < ng ? groups[g] : "results", err);
            ck_assert_msg(!strstr(err, "out of memory"), "%s %s: damage reported as a shortage of memory: %s", file,
                          g < ng ? groups[g] : "results", err);
        }
        char *argv[] = {"xdmf", file, "-o", (char *)xmf, NULL};
        if (sd_cmd_xdmf(4, argv)) ck_assert_msg(!sd_test_exists(xmf), "%s: xdmf failed and left %s", file, xmf);
        remove(xmf);
        files++;
    }
    closedir(d);
    return files;
}

START_TEST(test_regressions)
{
    FILE *sink = fopen("/dev/null", "w");
    ck_assert_ptr_nonnull(sink);
    char xmf[400];
    snprintf(xmf, sizeof xmf, "%s/OUT.xmf", tmpdir);
    int refused = 0;
    const int nreg = replay_dir("tests/fuzz/regress-h5", sink, xmf, &refused, 0);
    /* the corpus is kept as one xz archive (the inputs are near-copies of each other: 5 MB, 85 kB packed) */
    char cmd[800], cdir[600];
    snprintf(cmd, sizeof cmd, "tar -xJf tests/fuzz/corpus-h5.tar.xz -C '%s'", tmpdir);
    ck_assert_msg(system(cmd) == 0, "%s failed", cmd);
    snprintf(cdir, sizeof cdir, "%s/corpus-h5", tmpdir);
    const int ncorp = replay_dir(cdir, sink, xmf, &refused, 1);
    fclose(sink);
    printf("MEASURED: %d fuzz regression inputs (export of 13 groups, results, xdmf) and %d corpus inputs (each as the fuzz target "
           "read it, in a child of its own) replayed: %d refusals, each naming the file\n", nreg, ncorp, refused);
    ck_assert_int_ge(nreg, 1);
    ck_assert_int_ge(ncorp, 1);
}
END_TEST

Suite *suite_h5damaged(void)
{
    Suite *s = suite_create("h5damaged");
    TCase *tc = tcase_create("h5damaged");
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_listed_crashes);
    tcase_add_test(tc, test_every_command);
    tcase_add_test(tc, test_regressions);
    suite_add_tcase(s, tc);
    return s;
}
