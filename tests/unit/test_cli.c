/* cli: the snapdisk command end to end: bad scene files, bad options, unwritable output, and a
 * small sweep (pitchfork consistency, shape types, determinism). Needs bin/snapdisk. */
#include "tests.h"
#include "blaskernel.h"
#include "buildinfo.h"
#include "io.h"
#include "progress.h"
#include "status.h"
#include "tasks.h"

#include <fcntl.h>
#include <hdf5.h>

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char tmpdir[256];

static void setup(void) { sd_test_mkdtemp(tmpdir, sizeof tmpdir, "sd_test_cli"); }

static void teardown(void) { sd_test_rmtree(tmpdir); }

START_TEST(test_bad_scenes)
{
    DIR *d = opendir("tests/scenes/bad");
    ck_assert_ptr_nonnull(d);
    struct dirent *e;
    int count = 0;
    char out[400], tmp[410], args[1200], log[4096];
    snprintf(out, sizeof out, "%s/out.h5", tmpdir);
    snprintf(tmp, sizeof tmp, "%s.tmp", out);
    while ((e = readdir(d))) {
        if (!strstr(e->d_name, ".cfg")) continue;
        char scene[600];
        snprintf(scene, sizeof scene, "tests/scenes/bad/%s", e->d_name);
        snprintf(args, sizeof args, "run '%s' -o '%s' --quiet", scene, out);
        int rc = sd_test_run(args, log, sizeof log);
        ck_assert_msg(rc == 2, "%s: exit %d (want 2): %s", scene, rc, log);
        ck_assert_msg(strstr(log, scene) != NULL, "%s: message does not name the file: %s", scene, log);
        ck_assert_msg(!sd_test_exists(out) && !sd_test_exists(tmp), "%s: output left behind", scene);
        count++;
    }
    closedir(d);
    printf("MEASURED: %d bad scene files rejected with exit 2, a message naming the file, and no output\n", count);
    ck_assert_int_ge(count, 10);
}
END_TEST

START_TEST(test_bad_usage)
{
    char log[4096], args[600];
    ck_assert_int_eq(sd_test_run("--help", log, sizeof log), 0);
    ck_assert(strstr(log, "usage") != NULL);
    ck_assert_int_eq(sd_test_run("--version", log, sizeof log), 0);
    ck_assert(strncmp(log, "snapdisk ", 9) == 0);
    ck_assert_int_eq(sd_test_run("frobnicate", log, sizeof log), 2);
    ck_assert_int_eq(sd_test_run("run tests/scenes/sweep_small.cfg", log, sizeof log), 2); /* no -o */
    ck_assert(strstr(log, "-o") != NULL);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("run tests/scenes/sweep_small.cfg -o /tmp/x.h5 --threads 0"), log, sizeof log), 2);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("run tests/scenes/sweep_small.cfg -o /tmp/x.h5 --quality ultra"), log, sizeof log), 2);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("run /nonexistent/scene.cfg -o /tmp/x.h5"), log, sizeof log), 2);
    ck_assert(strstr(log, "/nonexistent/scene.cfg") != NULL);
    /* output directory that does not exist: error naming the path, nothing written */
    ck_assert_int_eq(sd_test_run("run tests/scenes/sweep_small.cfg -o /nonexistent/dir/out.h5 --quiet", log, sizeof log), 1);
    ck_assert_msg(strstr(log, "/nonexistent/dir/out.h5") != NULL, "message: %s", log);
    snprintf(args, sizeof args, "export '%s/none.h5' sweep_e_up", tmpdir);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 1);
    ck_assert(strstr(log, "none.h5") != NULL);
}
END_TEST


/* last value of a column of an exported group */
static double last_value(const char *file, const char *group, int col)
{
    char cmd[800], line[4096];
    snprintf(cmd, sizeof cmd, "%s export '%s' %s", sd_test_bin(), file, group);
    FILE *f = popen(cmd, "r");
    double v = NAN;
    while (f && fgets(line, sizeof line, f)) {
        if (line[0] == '#') continue;
        char *p = line;
        for (int c = 0; c < col; c++) { strtod(p, &p); }
        v = strtod(p, NULL);
    }
    if (f) pclose(f);
    return v;
}

START_TEST(test_small_sweep)
{
    char log[8192], args[1200], a[400], b[400], c[400];
    snprintf(a, sizeof a, "%s/a.h5", tmpdir);
    snprintf(b, sizeof b, "%s/b.h5", tmpdir);
    snprintf(c, sizeof c, "%s/c.h5", tmpdir);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --threads 2", a);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "sweep failed: %s", log);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --threads 2", b);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 0);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --threads 1", c);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 0);
    double ce = sd_test_result(a, "alpha_c_e"), c2e = sd_test_result(a, "alpha_c2_e"), cef = sd_test_result(a, "alpha_c_e_flatten");
    double ch = sd_test_result(a, "alpha_c_h"), c2h = sd_test_result(a, "alpha_c2_h"), chf = sd_test_result(a, "alpha_c_h_flatten");
    const double da = 0.003;
    printf("MEASURED: n_B=30 sweep: alpha_c_e %.5f (flattening %.5f), alpha_c2_e %.4f; alpha_c_h %.5f (flattening %.5f), alpha_c2_h %.4f\n",
           ce, cef, c2e, ch, chf, c2h);
    /* supercritical pitchfork: the dome flattens where the flat state loses stability */
    ck_assert_msg(fabs(cef - ce) < da, "alpha_c_e %.6f vs flattening %.6f", ce, cef);
    ck_assert_msg(fabs(chf - ch) < da, "alpha_c_h %.6f vs flattening %.6f", ch, chf);
    /* pseudo-hysteresis: the snap comes at or after the instability */
    ck_assert(c2e >= ce - 1e-12 && c2h <= ch + 1e-12);
    /* elliptic dome for alpha > 1 (Gaussian part E_K < 0: positive K), saddle for alpha < 1 (E_K > 0) */
    double EK_dome = last_value(a, "sweep_e_up", 4), EK_saddle = last_value(a, "sweep_h_down", 4);
    ck_assert_msg(EK_dome < 0 && EK_saddle > 0, "E_K dome %.3e saddle %.3e", EK_dome, EK_saddle);
    /* the same scene and seed give the same numbers, with 1 or 2 threads */
    char cmd[3000];
    snprintf(cmd, sizeof cmd, "for f in '%s' '%s' '%s'; do %s export $f sweep_e_up | tail -n +2 | md5sum; done | uniq | wc -l > '%s/n'",
             a, b, c, sd_test_bin(), tmpdir);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s/n", tmpdir);
    FILE *f = fopen(cmd, "r");
    int nuniq = 0;
    ck_assert_int_eq(fscanf(f, "%d", &nuniq), 1);
    fclose(f);
    ck_assert_msg(nuniq == 1, "runs with the same seed differ");
    /* the free disk's results are those of the code before the framed disk existed (tests/ref,
     * written by commit 877db55), to the accuracy of their minimisations (below) */
    snprintf(cmd, sizeof cmd, "%s export '%s' sweep_e_up | tail -n +3 | awk '{printf \"%%.6g %%.6g %%.6g %%.6g %%.6g\\n\", $1,$2,$3,$6,$7}' > '%s/now'",
             sd_test_bin(), a, tmpdir);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s/now", tmpdir);
    FILE *fn = fopen(cmd, "r"), *fr = fopen("tests/unit/ref/sweep_small_e_up.ref", "r");
    ck_assert_ptr_nonnull(fr);
    /* Columns alpha, E, E_s, E_B, dz. Each point is a minimisation stopped at |grad E| < grad_tol =
     * 1e-8: the total energy is stationary there (its error is second order in the stopping error),
     * but a position, and an energy part alone, move to first order, by up to grad_tol /
     * lambda_nonrigid = 1e-8 / 1.9e-4 = 5e-5 in this sweep. A change in the gradient's rounding
     * (the one-pass bending energy, 2e-16) stops each descent elsewhere within that: measured 4e-6 R
     * in dz and 2e-9 in E_B. So dz is compared to 1e-5 R and E_B to 1e-8 absolute, the rest to 6
     * digits or 1e-12 as before. */
    const double abs_tol[5] = {1e-12, 1e-12, 1e-12, 1e-8, 1e-5};
    double x, y;
    int nv = 0, bad = 0;
    while (fscanf(fr, "%lf", &x) == 1) {
        ck_assert_int_eq(fscanf(fn, "%lf", &y), 1);
        if (fabs(x - y) > 1e-5 * fabs(x) + abs_tol[nv % 5]) bad++;
        nv++;
    }
    fclose(fn); fclose(fr);
    printf("MEASURED: small free-disk sweep vs reference: %d of %d values differ beyond 1e-5 relative\n", bad, nv);
    ck_assert_int_eq(bad, 0);
}
END_TEST

/* The kernel choice: only OpenBLAS's Prescott fallback is overridden, by the CPU's own flags; the
 * choice and the kernels that ran are on --version and in every output's root attributes. */
START_TEST(test_blas_kernel)
{
    const char *why;
    ck_assert_str_eq(sd_blas_pick("Prescott", 1, 1, &why), "SkylakeX");
    ck_assert_str_eq(why, "snapdisk: AVX-512F");
    ck_assert_str_eq(sd_blas_pick("Prescott", 1, 0, &why), "Haswell");
    ck_assert_ptr_null(sd_blas_pick("Prescott", 0, 0, &why));  /* an old CPU: Prescott is its kernel */
    ck_assert_ptr_null(sd_blas_pick("Haswell", 1, 1, &why));   /* OpenBLAS knew the CPU */
    ck_assert_ptr_null(sd_blas_pick("Zen", 1, 0, &why));
    char log[4096], args[1200], a[400], cmd[1200];
    ck_assert_int_eq(sd_test_run("--version", log, sizeof log), 0);
    ck_assert_msg(strstr(log, "OpenBLAS kernels: ") != NULL, "%s", log);
    snprintf(a, sizeof a, "%s/k.h5", tmpdir);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --threads 1", a);
    setenv("OPENBLAS_CORETYPE", "Prescott", 1);
    int rc = sd_test_run(args, log, sizeof log);
    unsetenv("OPENBLAS_CORETYPE");
    ck_assert_msg(rc == 0, "%s", log);
    snprintf(cmd, sizeof cmd, "h5dump -a /blas_core -a /blas_core_source '%s' | grep -c -e '\"Prescott\"' -e '\"OPENBLAS_CORETYPE\"' > '%s/n'", a, tmpdir);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s/n", tmpdir);
    FILE *f = fopen(cmd, "r");
    int n = 0;
    ck_assert_int_eq(fscanf(f, "%d", &n), 1);
    fclose(f);
    printf("MEASURED: this machine's OpenBLAS kernels: %s (chosen by %s); a run with OPENBLAS_CORETYPE=Prescott records both attributes: %d of 2\n",
           sd_blas_core(), sd_blas_core_source(), n);
    ck_assert_int_eq(n, 2);
}
END_TEST

/* A root string attribute of file (malloc'ed; NULL if absent or not a string). */
static char *root_attr_str(const char *file, const char *name)
{
    char *v = NULL;
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return NULL;
    if (H5Aexists(f, name) > 0) {
        hid_t a = H5Aopen(f, name, H5P_DEFAULT), t = H5Aget_type(a);
        if (H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
            size_t n = H5Tget_size(t);
            v = calloc(n + 1, 1);
            if (H5Aread(a, t, v) < 0) { free(v); v = NULL; }
        }
        H5Tclose(t);
        H5Aclose(a);
    }
    H5Fclose(f);
    return v;
}

/* The build and the machine behind an output (buildinfo.h): every entry is a root attribute of a
 * run's output, non-empty, and `snapdisk --version` prints the same value on a line of its own. */
START_TEST(test_provenance)
{
    const sd_build_item *it;
    int n = sd_build_info(&it);
    const char *want[] = {"openblas_version", "openblas_config", "gsl_version", "hdf5_version", "libconfig_version", "compiler", "cflags", "cpu_model"};
    ck_assert_int_eq(n, (int)(sizeof want / sizeof *want));
    for (int i = 0; i < n; i++) {
        ck_assert_str_eq(it[i].name, want[i]);
        ck_assert_msg(it[i].value && it[i].value[0], "%s is empty", it[i].name);
    }
    ck_assert_msg(strstr(it[6].value, "-std=c17") != NULL, "cflags: %s", it[6].value);
    char ver[8192], log[4096], args[1200], a[400];
    ck_assert_int_eq(sd_test_run("--version", ver, sizeof ver), 0);
    snprintf(a, sizeof a, "%s/prov.h5", tmpdir);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --threads 1", a);
    int rc = sd_test_run(args, log, sizeof log);
    ck_assert_msg(rc == 0, "%s", log);
    for (int i = 0; i < n; i++) {
        char *v = root_attr_str(a, it[i].name);
        ck_assert_msg(v && v[0], "the output has no root attribute %s", it[i].name);
        char line[1200];
        snprintf(line, sizeof line, "\n  %-18s %s\n", it[i].name, v);
        ck_assert_msg(strstr(ver, line) != NULL, "--version does not print %s = '%s':\n%s", it[i].name, v, ver);
        if (i != 1 && i != 6) printf("MEASURED: provenance %s = %s\n", it[i].name, v);
        free(v);
    }
}
END_TEST

/* Outside a terminal every progress line starts with the run's label, and the run's own messages name it (sd_msg_prefix): in process (stderr to a
 * file; the 30 s line forced by moving the last print back), and bin/snapdisk with stderr to a pipe,
 * whose lines all name its output file. */
START_TEST(test_progress_label)
{
    char path[400], buf[4096];
    snprintf(path, sizeof path, "%s/progress.txt", tmpdir);
    fflush(stderr);
    int saved = dup(2), fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ck_assert_int_ge(fd, 0);
    dup2(fd, 2);
    close(fd);
    sd_progress p;
    sd_progress_init(&p, 0);
    sd_progress_label(&p, "data/draft/fig-10.h5");
    ck_assert_str_eq(sd_msg_prefix(), "snapdisk: fig-10.h5: "); /* the run's warnings and notes carry it too */
    sd_progress_stage(&p, "sweep", 3);
    p.last -= 31;
    sd_progress_step(&p, "alpha=1.1");
    p.last -= 31;
    sd_progress_note(&p, "within a step");
    sd_progress_end(&p);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    FILE *f = fopen(path, "r");
    ck_assert_ptr_nonnull(f);
    int lines = 0;
    while (fgets(buf, sizeof buf, f)) {
        ck_assert_msg(!strncmp(buf, "fig-10.h5: ", 11), "line without the label: %s", buf);
        lines++;
    }
    fclose(f);
    ck_assert_int_eq(lines, 4); /* the stage, the step, the note, done */
    char log[8192], args[1200];
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s/small-run.h5' --threads 1 2>&1 | cat", tmpdir);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 0);
    snprintf(path, sizeof path, "%s/small-run.h5", tmpdir);
    ck_assert_msg(sd_test_exists(path), "the run failed: %s", log);
    lines = 0;
    for (char *l = strtok(log, "\n"); l; l = strtok(NULL, "\n")) {
        ck_assert_msg(!strncmp(l, "small-run.h5: ", 14), "a line of the run without its output's name: %s", l);
        lines++;
    }
    printf("MEASURED: progress outside a terminal: 4 of 4 lines in process and %d of %d lines of a run start with the output's name\n", lines, lines);
    ck_assert_int_ge(lines, 2);
}
END_TEST

/* Every output records how its run ended: an ordinary run results/outcome = ok (exit 0, no
 * outcome_message); the outcome writer, forced to mesh_folded, the name and the message as string
 * results that `snapdisk results` prints in its value column. */
START_TEST(test_outcome)
{
    char out[400], args[1200], log[8192], s[1024];
    snprintf(out, sizeof out, "%s/ok.h5", tmpdir);
    snprintf(args, sizeof args, "run tests/scenes/swim_small.cfg -o '%s' --threads 1 --quiet", out);
    int rc = sd_test_run(args, log, sizeof log);
    ck_assert_msg(rc == 0, "exit %d: %s", rc, log);
    sd_test_result_str(out, "outcome", s, sizeof s);
    ck_assert_str_eq(s, "ok");
    sd_test_result_str(out, "outcome_message", s, sizeof s);
    ck_assert_str_eq(s, "");
    ck_assert(isfinite(sd_test_result(out, "dz_com_per_cycle")));

    char err[512] = "";
    snprintf(out, sizeof out, "%s/forced.h5", tmpdir);
    sd_h5 *h = sd_h5_create(out, err, sizeof err);
    ck_assert_ptr_nonnull(h);
    ck_assert(sd_outcome_recorded(SD_OK) && sd_outcome_recorded(SD_MESH_FOLDED) && !sd_outcome_recorded(SD_ERROR) && !sd_outcome_recorded(SD_NOT_CONVERGED));
    ck_assert_int_eq(sd_run_outcome(h, SD_MESH_FOLDED, "snap up at alpha = 1.2: the mesh folds over\tthere"), 0);
    ck_assert_int_ne(sd_h5_result_str(h, "outcome", "ok", ""), 0); /* (a result is written once) */
    ck_assert_int_eq(sd_h5_commit(h, err, sizeof err), 0);
    sd_test_result_str(out, "outcome", s, sizeof s);
    ck_assert_str_eq(s, "mesh_folded");
    sd_test_result_str(out, "outcome_message", s, sizeof s);
    ck_assert_str_eq(s, "snap up at alpha = 1.2: the mesh folds over there");
    for (int o = SD_OK; o <= SD_SNAP_DECAYED; o++) ck_assert(strchr(sd_status_name((sd_status)o), ' ') == NULL);
}
END_TEST

Suite *suite_cli(void)
{
    Suite *s = suite_create("cli");
    TCase *tc = tcase_create("cli");
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_bad_scenes);
    tcase_add_test(tc, test_bad_usage);
    tcase_add_test(tc, test_small_sweep);
    tcase_add_test(tc, test_blas_kernel);
    tcase_add_test(tc, test_provenance);
    tcase_add_test(tc, test_progress_label);
    tcase_add_test(tc, test_outcome);
    suite_add_tcase(s, tc);
    return s;
}
