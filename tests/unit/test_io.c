/* Unit tests for src/io/io.c: HDF5 writing, atomic commit, and text export. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io.h"
#include "tests.h"

static char tdir[64];

static void setup(void)
{
    snprintf(tdir, sizeof tdir, "/tmp/sd_test_io_XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(tdir));
}

static void rm_rf(const char *dir)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "cannot remove %s\n", dir);
}

static void teardown(void) { rm_rf(tdir); }

static void tpath(char *buf, size_t n, const char *name) { snprintf(buf, n, "%s/%s", tdir, name); }

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

/* Export into a string (caller frees); rc in *rc. */
static char *export_group(const char *file, const char *group, int *rc, char *err, size_t errlen)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&buf, &len);
    ck_assert_ptr_nonnull(m);
    *rc = sd_h5_export_group(file, group, m, err, errlen);
    fclose(m);
    return buf;
}

static char *export_results(const char *file, int *rc, char *err, size_t errlen)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&buf, &len);
    ck_assert_ptr_nonnull(m);
    *rc = sd_h5_export_results(file, m, err, errlen);
    fclose(m);
    return buf;
}

/* A complete file: two groups, a 2-D array, an int array, attrs, results. */
static void write_sample(const char *path)
{
    char err[512] = "";
    sd_h5 *h = sd_h5_create(path, err, sizeof err);
    ck_assert_msg(h != NULL, "create: %s", err);
    double s[4] = {0, 0.5, 1, 1.5}, e[4] = {1, 0.25, -3e-7, 1.0 / 3.0};
    double a[2] = {10, 20}, b[2] = {30, 40}, c[2] = {50, 60};
    double m2[6] = {1, 2, 3, 4, 5, 6};
    int tri[6] = {0, 1, 2, 1, 2, 3};
    ck_assert_int_eq(sd_h5_attr_str(h, "/", "version", "abc123"), 0);
    ck_assert_int_eq(sd_h5_attr_str(h, "", "scene_path", "figures/fig-5/scene.cfg"), 0);
    /* Written in non-alphabetical order: the export must keep it. */
    ck_assert_int_eq(sd_h5_series(h, "sweep_up/s", s, 4, "mm", "arc length"), 0);
    ck_assert_int_eq(sd_h5_series(h, "sweep_up/E", e, 4, "J", "energy"), 0);
    ck_assert_int_eq(sd_h5_array2(h, "sweep_up/shape", m2, 2, 3, "mm", "2-D, skipped by export"), 0);
    ck_assert_int_eq(sd_h5_series(h, "sweep_up/alpha", s, 4, "1", "load"), 0);
    ck_assert_int_eq(sd_h5_series(h, "deep/er/group/z", a, 2, "m", "nested"), 0);
    ck_assert_int_eq(sd_h5_series(h, "deep/er/group/b", b, 2, "m", "nested"), 0);
    ck_assert_int_eq(sd_h5_series(h, "deep/er/group/a", c, 2, "m", "nested"), 0);
    ck_assert_int_eq(sd_h5_iarray2(h, "mesh/tri", tri, 2, 3, "triangles"), 0);
    ck_assert_int_eq(sd_h5_attr_double(h, "sweep_up", "h", 0.1), 0);
    ck_assert_int_eq(sd_h5_attr_int(h, "sweep_up/E", "n", 42), 0);
    ck_assert_int_eq(sd_h5_attr_str(h, "new/group", "note", "created by attr"), 0);
    ck_assert_int_eq(sd_h5_attr_str(h, "sweep_up", "note", "first"), 0);
    ck_assert_int_eq(sd_h5_attr_str(h, "sweep_up", "note", "overwritten"), 0);
    ck_assert_int_eq(sd_h5_result(h, "snap_load", 1.2345678901234, "N", "load at snap-through"), 0);
    ck_assert_int_eq(sd_h5_result(h, "a_ratio", 0.5, "1", "ratio"), 0);
    /* Errors that leave the handle usable. */
    ck_assert_int_ne(sd_h5_series(h, "sweep_up/E", e, 4, "J", "again"), 0);
    ck_assert_ptr_nonnull(strstr(sd_h5_error(h), "sweep_up/E"));
    ck_assert_int_ne(sd_h5_result(h, "bad", NAN, "1", ""), 0);
    ck_assert_ptr_nonnull(strstr(sd_h5_error(h), "results/bad"));
    ck_assert_int_ne(sd_h5_series(h, "sweep_up/E/x", e, 4, "J", "under a dataset"), 0);

    char tmp[300];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    ck_assert(exists(tmp));
    ck_assert(!exists(path));
    ck_assert_msg(sd_h5_commit(h, err, sizeof err) == 0, "commit: %s", err);
    ck_assert(!exists(tmp));
    ck_assert(exists(path));
}

START_TEST(test_roundtrip)
{
    char path[256], err[512] = "";
    tpath(path, sizeof path, "out.h5");
    write_sample(path);

    int rc;
    char *txt = export_group(path, "sweep_up", &rc, err, sizeof err);
    ck_assert_msg(rc == 0, "export: %s", err);
    char want[1024];
    snprintf(want, sizeof want,
             "# file: %s  version: abc123  scene: figures/fig-5/scene.cfg\n"
             "# s[mm] E[J] alpha[1]\n"
             "0\t1\t0\n"
             "0.5\t0.25\t0.5\n"
             "1\t-3e-07\t1\n"
             "1.5\t0.333333333333\t1.5\n",
             path);
    ck_assert_str_eq(txt, want);
    free(txt);

    txt = export_group(path, "/deep/er/group", &rc, err, sizeof err);
    ck_assert_msg(rc == 0, "export: %s", err);
    ck_assert_ptr_nonnull(strstr(txt, "# z[m] b[m] a[m]\n10\t30\t50\n20\t40\t60\n"));
    free(txt);

    txt = export_results(path, &rc, err, sizeof err);
    ck_assert_msg(rc == 0, "results: %s", err);
    ck_assert_str_eq(txt, "snap_load\t1.23456789\tN\tload at snap-through\n"
                          "a_ratio\t0.5\t1\tratio\n");
    free(txt);

    /* Group missing, not a group, no 1-D series. */
    txt = export_group(path, "nope", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, path));
    ck_assert_ptr_nonnull(strstr(err, "nope"));
    free(txt);
    txt = export_group(path, "no/such/deep", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, "no/such/deep"));
    free(txt);
    txt = export_group(path, "sweep_up/E", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, "not a group"));
    free(txt);
    txt = export_group(path, "mesh", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    free(txt);
}
END_TEST

START_TEST(test_abort_and_nan)
{
    char path[256], tmp[300], err[512] = "";
    tpath(path, sizeof path, "aborted.h5");
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    sd_h5 *h = sd_h5_create(path, err, sizeof err);
    ck_assert_msg(h != NULL, "create: %s", err);
    double v[20];
    for (int i = 0; i < 20; i++) v[i] = i;
    v[12] = NAN;
    ck_assert_int_ne(sd_h5_series(h, "sweep_up/E", v, 20, "J", "energy"), 0);
    ck_assert_str_eq(sd_h5_error(h), "refusing to write NaN/inf to 'sweep_up/E' at index 12");
    v[12] = 0;
    v[3] = -INFINITY;
    ck_assert_int_ne(sd_h5_array2(h, "m", v, 4, 5, "J", "energy"), 0);
    ck_assert_ptr_nonnull(strstr(sd_h5_error(h), "'m' at index 3"));
    ck_assert_int_ne(sd_h5_attr_double(h, "/", "x", INFINITY), 0);
    ck_assert(exists(tmp));
    sd_h5_abort(h);
    ck_assert(!exists(tmp));
    ck_assert(!exists(path));
    sd_h5_abort(NULL);
}
END_TEST

START_TEST(test_unwritable)
{
    char path[256], err[512] = "";
    /* Missing directory. */
    tpath(path, sizeof path, "missing/out.h5");
    ck_assert_ptr_null(sd_h5_create(path, err, sizeof err));
    ck_assert_ptr_nonnull(strstr(err, path));
    ck_assert_ptr_nonnull(strstr(err, ".tmp"));
    /* Parent is a regular file. */
    char file[256];
    tpath(file, sizeof file, "plain");
    FILE *f = fopen(file, "w");
    ck_assert_ptr_nonnull(f);
    fclose(f);
    tpath(path, sizeof path, "plain/out.h5");
    ck_assert_ptr_null(sd_h5_create(path, err, sizeof err));
    ck_assert_ptr_nonnull(strstr(err, path));
    ck_assert_ptr_nonnull(strstr(err, "not a directory"));
    /* Read-only directory (meaningless as root, who may write anywhere). */
    if (geteuid() != 0) {
        char ro[256];
        tpath(ro, sizeof ro, "ro");
        ck_assert_int_eq(mkdir(ro, 0500), 0);
        tpath(path, sizeof path, "ro/out.h5");
        ck_assert_ptr_null(sd_h5_create(path, err, sizeof err));
        ck_assert_ptr_nonnull(strstr(err, path));
        ck_assert_ptr_nonnull(strstr(err, "not writable"));
        chmod(ro, 0700);
    }
}
END_TEST

START_TEST(test_bad_files)
{
    char path[256], err[512] = "";
    int rc;
    char *txt;

    tpath(path, sizeof path, "absent.h5");
    txt = export_group(path, "g", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, path));
    free(txt);
    txt = export_results(path, &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, path));
    free(txt);

    /* Not HDF5. */
    tpath(path, sizeof path, "text.h5");
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    for (int i = 0; i < 100; i++) fprintf(f, "this is not an HDF5 file %d\n", i);
    fclose(f);
    txt = export_group(path, "sweep_up", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, path));
    ck_assert_ptr_nonnull(strstr(err, "not an HDF5 file"));
    free(txt);

    /* Truncated to half its size. */
    tpath(path, sizeof path, "trunc.h5");
    write_sample(path);
    struct stat st;
    ck_assert_int_eq(stat(path, &st), 0);
    ck_assert_int_eq(truncate(path, st.st_size / 2), 0);
    txt = export_group(path, "sweep_up", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, path));
    free(txt);
    txt = export_results(path, &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, path));
    free(txt);

    /* A file without /results. */
    tpath(path, sizeof path, "nores.h5");
    sd_h5 *h = sd_h5_create(path, err, sizeof err);
    ck_assert_ptr_nonnull(h);
    double v[1] = {1};
    ck_assert_int_eq(sd_h5_series(h, "g/x", v, 1, "1", ""), 0);
    ck_assert_int_eq(sd_h5_commit(h, err, sizeof err), 0);
    txt = export_results(path, &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, "results"));
    free(txt);
    /* No version attributes: "-". */
    txt = export_group(path, "g", &rc, err, sizeof err);
    ck_assert_msg(rc == 0, "%s", err);
    ck_assert_ptr_nonnull(strstr(txt, "version: -  scene: -\n# x[1]\n1\n"));
    free(txt);
}
END_TEST

START_TEST(test_unequal)
{
    char path[256], err[512] = "";
    tpath(path, sizeof path, "unequal.h5");
    sd_h5 *h = sd_h5_create(path, err, sizeof err);
    ck_assert_ptr_nonnull(h);
    double a[3] = {1, 2, 3}, b[2] = {4, 5};
    ck_assert_int_eq(sd_h5_series(h, "g/a", a, 3, "1", ""), 0);
    ck_assert_int_eq(sd_h5_series(h, "g/b", b, 2, "1", ""), 0);
    ck_assert_int_eq(sd_h5_commit(h, err, sizeof err), 0);
    int rc;
    char *txt = export_group(path, "g", &rc, err, sizeof err);
    ck_assert_int_ne(rc, 0);
    ck_assert_ptr_nonnull(strstr(err, path));
    ck_assert_ptr_nonnull(strstr(err, "'a' has 3"));
    ck_assert_ptr_nonnull(strstr(err, "'b' has 2"));
    free(txt);
}
END_TEST

START_TEST(test_commit_rename_fails)
{
    char path[256], err[512] = "";
    /* The final path is an existing non-empty directory: refused at once by create; one that
     * appears during the run makes rename() fail. */
    tpath(path, sizeof path, "isdir.h5");
    ck_assert_int_eq(mkdir(path, 0700), 0);
    ck_assert_ptr_null(sd_h5_create(path, err, sizeof err));
    ck_assert_ptr_nonnull(strstr(err, "is a directory"));
    ck_assert_int_eq(rmdir(path), 0);
    sd_h5 *h = sd_h5_create(path, err, sizeof err);
    ck_assert_ptr_nonnull(h);
    ck_assert_int_eq(mkdir(path, 0700), 0);
    char inner[300];
    snprintf(inner, sizeof inner, "%s/x", path);
    FILE *f = fopen(inner, "w");
    ck_assert_ptr_nonnull(f);
    fclose(f);
    ck_assert_int_ne(sd_h5_commit(h, err, sizeof err), 0);
    ck_assert_ptr_nonnull(strstr(err, "rename"));
    char tmp[300];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    ck_assert(!exists(tmp));
}
END_TEST

Suite *suite_io(void)
{
    Suite *s = suite_create("io");
    TCase *tc = tcase_create("io");
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_add_test(tc, test_roundtrip);
    tcase_add_test(tc, test_abort_and_nan);
    tcase_add_test(tc, test_unwritable);
    tcase_add_test(tc, test_bad_files);
    tcase_add_test(tc, test_unequal);
    tcase_add_test(tc, test_commit_rename_fails);
    suite_add_tcase(s, tc);
    return s;
}
