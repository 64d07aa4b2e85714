/* robust: bad input of every kind, end to end.
 *
 * - every scene key, driven from the key table (`snapdisk keys` = sd_scene_print_keys): a value of
 *   the wrong type, one below and one above its range (at the bound itself when the bound is open),
 *   in the file, in a quality group and as --set; each refused naming file, line and key;
 * - the fuzzer's regression inputs (tests/fuzz/regress/) replayed through the parser;
 * - outputs that cannot be written; HDF5 inputs to export, results and render that are truncated,
 *   of another kind, empty, text or a directory; a mesh at the coarsest n_B; overlapping beads.
 * Each failure: a message naming the file, a non-zero exit, no output file, no crash (a signal). */
#include "tests.h"
/* messages and paths are cut to their buffers; that is harmless here */
#pragma GCC diagnostic ignored "-Wformat-truncation"
#include "io.h"
#include "scene.h"

#include <dirent.h>
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

static char tmpdir[256];

static void setup(void) { sd_test_mkdtemp(tmpdir, sizeof tmpdir, "sd_test_robust"); }

static void teardown(void) { sd_test_rmtree(tmpdir); }

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

/* ------------------------------------------------------------ the key table */

typedef struct {
    char key[64], section[32], name[48];
    char type[20];   /* int, double, bool, string, list of double|int|string */
    char def[64];    /* as printed */
    int bounded, lo_incl, hi_incl;
    double lo, hi;
} keyinfo;

/* Parse one line of sd_scene_print_keys; 0 if it is not a key line. */
static int parse_key_line(const char *line, keyinfo *k)
{
    memset(k, 0, sizeof *k);
    if (sscanf(line, "%63s", k->key) != 1 || !strcmp(k->key, "key")) return 0;
    const char *p = line + strlen(k->key);
    while (*p == ' ') p++;
    static const char *const types[] = {"list of double", "list of int", "list of string", "double", "int", "bool", "string"};
    size_t i;
    for (i = 0; i < sizeof types / sizeof *types; i++)
        if (!strncmp(p, types[i], strlen(types[i])) && p[strlen(types[i])] == ' ') break;
    if (i == sizeof types / sizeof *types) return 0;
    snprintf(k->type, sizeof k->type, "%s", types[i]);
    p += strlen(types[i]);
    while (*p == ' ') p++;
    if (sscanf(p, "%63s", k->def) != 1) return 0;
    p += strlen(k->def);
    while (*p == ' ') p++;
    if (*p == '[' || *p == '(') {
        char c1, c2;
        if (sscanf(p, "%c%lf, %lf%c", &c1, &k->lo, &k->hi, &c2) != 4) return 0;
        k->bounded = 1;
        k->lo_incl = c1 == '[';
        k->hi_incl = c2 == ']';
    }
    const char *dot = strchr(k->key, '.');
    if (dot) {
        snprintf(k->section, sizeof k->section, "%.*s", (int)(dot - k->key), k->key);
        snprintf(k->name, sizeof k->name, "%s", dot + 1);
    } else {
        snprintf(k->name, sizeof k->name, "%s", k->key);
    }
    return 1;
}

static int read_keys(keyinfo *keys, int max)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    ck_assert_ptr_nonnull(f);
    sd_scene_print_keys(f);
    fclose(f);
    int n = 0;
    for (char *line = strtok(buf, "\n"); line && n < max; line = strtok(NULL, "\n"))
        if (parse_key_line(line, &keys[n])) n++;
    free(buf);
    return n;
}

/* A bad value for key k, with a phrase its message must contain. */
typedef struct {
    char value[96];
    const char *want;
    const char *what;
} badval;

static void fmt_num(char *buf, size_t n, const keyinfo *k, double v)
{
    if (strstr(k->type, "int"))
        snprintf(buf, n, "%.0f", v);
    else
        snprintf(buf, n, "%.17g", v);
    /* a double written as an integer literal is read as one; keep it a float */
    if (!strstr(k->type, "int") && !strpbrk(buf, ".eE")) strcat(buf, ".0");
}

static int bad_values(const keyinfo *k, badval *b)
{
    int n = 0, list = !strncmp(k->type, "list", 4);
    const char *elem = list ? k->type + 8 : k->type; /* "list of X" -> "X" */
    char v[80];
#define ADD(val, w, wh) do { snprintf(b[n].value, sizeof b[n].value, list ? "[%s]" : "%s", val); b[n].want = (w); b[n].what = (wh); n++; } while (0)
    if (list) {
        snprintf(b[n].value, sizeof b[n].value, "%s", !strcmp(elem, "string") ? "\"k_out\"" : "1.0");
        b[n].want = "expected a list";
        b[n].what = "a scalar for a list";
        n++;
        snprintf(b[n].value, sizeof b[n].value, "[]");
        b[n].want = "empty list";
        b[n].what = "an empty list";
        n++;
    }
    if (!strcmp(elem, "int") || !strcmp(elem, "double")) {
        ADD("\"12\"", "expected a", "a string for a number");
        ADD("true", "expected a", "a boolean for a number");
        if (!strcmp(elem, "int")) ADD("2.5", "expected an integer", "a float for an integer");
        if (k->bounded) {
            double below = k->lo_incl ? k->lo - fmax(1.0, fabs(k->lo)) : k->lo;
            double above = k->hi_incl ? k->hi + fmax(1.0, fabs(k->hi)) : k->hi;
            fmt_num(v, sizeof v, k, below);
            ADD(v, "range", k->lo_incl ? "below the range" : "at the open lower bound");
            fmt_num(v, sizeof v, k, above);
            ADD(v, "range", k->hi_incl ? "above the range" : "at the open upper bound");
            if (!strcmp(elem, "double")) {
                ADD("1e400", "", "an overflowing literal");
            }
        }
    } else if (!strcmp(elem, "bool")) {
        ADD("1", "expected a boolean", "an integer for a boolean");
        ADD("\"true\"", "expected a boolean", "a string for a boolean");
    } else if (!strcmp(elem, "string")) {
        ADD("\"no_such_value\"", "invalid value", "an unknown name");
        ADD("1", "expected a string", "a number for a string");
        ADD("\"\"", "invalid value", "an empty string");
    }
#undef ADD
    return n;
}

/* The printed default as a libconfig value (lists are printed "[x]", enums quoted already). */
static void default_value(const keyinfo *k, char *buf, size_t n)
{
    snprintf(buf, n, "%s", k->def);
    if (!strcmp(k->type, "double") && !strpbrk(buf, ".eE")) strncat(buf, ".0", n - strlen(buf) - 1);
    if (!strcmp(k->type, "list of double") && !strpbrk(buf, ".eE")) {
        size_t l = strlen(buf);
        if (l > 1 && l + 2 < n) memcpy(buf + l - 1, ".0]", 4);
    }
}

START_TEST(test_every_key)
{
    keyinfo keys[200];
    int nk = read_keys(keys, 200);
    ck_assert_int_ge(nk, 40);
    char path[400], text[1200], err[1024], want_key[120], set[200];
    snprintf(path, sizeof path, "%s/k.cfg", tmpdir);
    int ntried = 0, nkeys_bounded = 0, ngood = 0;
    for (int i = 0; i < nk; i++) {
        const keyinfo *k = &keys[i];
        int top = !k->section[0];
        nkeys_bounded += k->bounded;
        /* positive control: the key at its printed default loads */
        if (!top && strcmp(k->def, "(required)")) {
            char dv[96];
            default_value(k, dv, sizeof dv);
            snprintf(text, sizeof text, "task = \"sweep\";\n%s = { %s = %s; };\n", k->section, k->name, dv);
            write_file(path, text);
            sd_scene *s = NULL;
            int rc = sd_scene_load(&s, path, "paper", err, sizeof err);
            ck_assert_msg(rc == 0, "%s at its default %s does not load: %s", k->key, dv, err);
            sd_scene_free(s);
            ngood++;
        }
        badval b[12];
        int nb = bad_values(k, b);
        for (int j = 0; j < nb; j++) {
            /* in the file (line 2, or line 1 for the top-level task), in a quality group (line 3) */
            for (int where = 0; where < (top ? 1 : 2); where++) {
                if (top)
                    snprintf(text, sizeof text, where ? "task = \"sweep\";\n\ndraft = { %s = %s; };\n" : "%s = %s;\n", k->name, b[j].value);
                else if (where)
                    snprintf(text, sizeof text, "task = \"sweep\";\n\ndraft = { %s = { %s = %s; }; };\n", k->section, k->name, b[j].value);
                else
                    snprintf(text, sizeof text, "task = \"sweep\";\n%s = { %s = %s; };\n", k->section, k->name, b[j].value);
                write_file(path, text);
                sd_scene *s = (sd_scene *)1;
                int rc = sd_scene_load(&s, path, "paper", err, sizeof err);
                ck_assert_msg(rc != 0, "%s = %s (%s) accepted: %s", k->key, b[j].value, b[j].what, text);
                ck_assert_ptr_null(s);
                char line[16];
                snprintf(line, sizeof line, ":%d:", where ? 3 : top ? 1 : 2);
                snprintf(want_key, sizeof want_key, "%s%s", where ? "draft." : "", k->key);
                ck_assert_msg(!strncmp(err, path, strlen(path)) && strstr(err, line), "%s = %s: no file:line in: %s", k->key, b[j].value, err);
                ck_assert_msg(strstr(err, want_key) || !strcmp(b[j].value, "1e400"), "%s = %s: key not named: %s", k->key, b[j].value, err);
                ck_assert_msg(strstr(err, b[j].want), "%s = %s (%s): message lacks \"%s\": %s", k->key, b[j].value, b[j].what, b[j].want, err);
                ck_assert_msg(!strchr(err, '\n'), "message is not one line: %s", err);
                ntried++;
            }
            /* as --set (not for the task, which no override may change) */
            if (!top && strcmp(b[j].value, "1e400")) {
                snprintf(set, sizeof set, "%s=%s", k->key, b[j].value);
                const char *sets[1] = {set};
                sd_scene *s = (sd_scene *)1;
                int rc = sd_scene_load_set(&s, "tests/scenes/sweep_small.cfg", "paper", sets, 1, err, sizeof err);
                ck_assert_msg(rc != 0, "--set %s (%s) accepted", set, b[j].what);
                ck_assert_ptr_null(s);
                ck_assert_msg(strstr(err, "--set"), "--set %s: message does not say --set: %s", set, err);
                ntried++;
            }
        }
    }
    printf("MEASURED: key table: %d keys (%d with a numeric range), %d load at their default, %d bad values rejected naming file:line and key\n",
           nk, nkeys_bounded, ngood, ntried);
    ck_assert_int_ge(ntried, 5 * nk);
}
END_TEST

/* An in-range integer beyond 32 bits without libconfig's L suffix is refused with the remedy. */
START_TEST(test_long_literal)
{
    char path[400], err[1024];
    snprintf(path, sizeof path, "%s/l.cfg", tmpdir);
    write_file(path, "task = \"sweep\";\nswim = { max_steps = 5000000000; };\n");
    sd_scene *s = NULL;
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_msg(strstr(err, ":2:") && strstr(err, "swim.max_steps") && strstr(err, "L suffix"), "%s", err);
    write_file(path, "task = \"sweep\";\nswim = { max_steps = 5000000000L; };\n");
    ck_assert_msg(sd_scene_load(&s, path, "paper", err, sizeof err) == 0, "%s", err);
    ck_assert(s->p.max_steps == 5000000000L);
    sd_scene_free(s);
}
END_TEST

/* Through the command: a bad value of every key given as --set: exit 2, no output. */
START_TEST(test_every_key_cli)
{
    keyinfo keys[200];
    int nk = read_keys(keys, 200);
    char out[400], args[1400], log[4096];
    snprintf(out, sizeof out, "%s/o.h5", tmpdir);
    int n = 0;
    for (int i = 0; i < nk; i++) {
        if (!keys[i].section[0]) continue;
        badval b[12];
        int nb = bad_values(&keys[i], b);
        ck_assert_int_ge(nb, 1);
        /* a value above the range where there is one, else the first (a type error) */
        int j = 0;
        for (int m = 0; m < nb; m++)
            if (strstr(b[m].what, "upper") || strstr(b[m].what, "above")) j = m;
        snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --set '%s=%s'", out, keys[i].key, b[j].value);
        int rc = sd_test_run(args, log, sizeof log);
        ck_assert_msg(rc == 2, "--set %s=%s: exit %d: %s", keys[i].key, b[j].value, rc, log);
        ck_assert_msg(strstr(log, keys[i].key), "--set %s=%s: key not named: %s", keys[i].key, b[j].value, log);
        ck_assert_msg(!sd_test_exists(out), "output left after a bad --set");
        n++;
    }
    printf("MEASURED: %d bad --set values refused by snapdisk run with exit 2 and no output\n", n);
}
END_TEST

/* ------------------------------------------------- fuzzer regression inputs */

START_TEST(test_fuzz_regressions)
{
    const char *dirs[] = {"tests/fuzz/regress", "tests/scenes/bad"};
    int n = 0, ok = 0;
    for (int d = 0; d < 2; d++) {
        DIR *dp = opendir(dirs[d]);
        if (!dp) continue;
        struct dirent *e;
        while ((e = readdir(dp))) {
            if (e->d_name[0] == '.') continue;
            char path[600], err[1024];
            snprintf(path, sizeof path, "%s/%s", dirs[d], e->d_name);
            const char *quals[] = {"paper", "draft", "fine"};
            for (int q = 0; q < 3; q++) {
                sd_scene *s = (sd_scene *)1;
                err[0] = 0;
                int rc = sd_scene_load(&s, path, quals[q], err, sizeof err);
                if (rc == 0) {
                    ck_assert_ptr_nonnull(s);
                    sd_scene_free(s);
                    ok++;
                } else {
                    ck_assert_ptr_null(s);
                    ck_assert_msg(!strncmp(err, path, strlen(path)), "%s: message does not name the file: %s", path, err);
                    ck_assert_msg(!strchr(err, '\n'), "%s: message is not one line: %s", path, err);
                }
                n++;
            }
        }
        closedir(dp);
    }
    printf("MEASURED: %d parser replays of the fuzz regression inputs and bad fixtures, no crash (%d loaded)\n", n, ok);
    ck_assert_int_ge(n, 30);
}
END_TEST

/* -------------------------------------------------------------- outputs */

START_TEST(test_unwritable_outputs)
{
    char plain[400], out[600], args[1400], log[4096];
    snprintf(plain, sizeof plain, "%s/plain", tmpdir);
    write_file(plain, "x\n");
    /* the output's directory is a regular file; the output is an existing directory; /proc */
    const char *outs[3];
    char o1[600], o2[600];
    snprintf(o1, sizeof o1, "%s/out.h5", plain);
    snprintf(o2, sizeof o2, "%s/isdir.h5", tmpdir);
    ck_assert_int_eq(mkdir(o2, 0700), 0);
    snprintf(out, sizeof out, "%s/x", o2);
    write_file(out, "x\n");
    outs[0] = o1; outs[1] = o2; outs[2] = "/proc/sd_no_such/out.h5";
    for (int i = 0; i < 3; i++) {
        snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --set sweep.hessian=false", outs[i]);
        int rc = sd_test_run(args, log, sizeof log);
        ck_assert_msg(rc == 1, "-o %s: exit %d: %s", outs[i], rc, log);
        ck_assert_msg(strstr(log, outs[i]), "-o %s: message does not name it: %s", outs[i], log);
        char tmp[700];
        snprintf(tmp, sizeof tmp, "%s.tmp", outs[i]);
        ck_assert_msg(!sd_test_exists(tmp), "%s left behind", tmp);
        printf("MEASURED: unwritable output -> %s", log);
    }
    /* render to a PNG path that cannot be written */
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s/good.h5' --quiet --set sweep.hessian=false", tmpdir);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 0);
    snprintf(args, sizeof args, "render '%s/good.h5' -o '%s/img.png' --size 60x40", tmpdir, plain);
    int rc = sd_test_run(args, log, sizeof log);
    ck_assert_msg(rc == 1, "render to an unwritable path: exit %d: %s", rc, log);
    ck_assert_msg(strstr(log, "img.png"), "render: message does not name the output: %s", log);
    printf("MEASURED: unwritable PNG -> %s", log);
}
END_TEST

/* ---------------------------------------------------------------- HDF5 inputs */

/* An HDF5 file that is not ours: groups named like ours holding the wrong things. */
static void write_foreign_h5(const char *path)
{
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ck_assert_int_ge(f, 0);
    hsize_t d2[2] = {3, 4};
    int data[12] = {0};
    hid_t sp = H5Screate_simple(2, d2, NULL);
    hid_t g = H5Gcreate2(f, "sweep_e_up", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    hid_t ds = H5Dcreate2(g, "alpha", H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(ds);
    /* positions of the wrong shape, a string where a series should be */
    ds = H5Dcreate2(g, "positions", H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(ds);
    hid_t st = H5Tcopy(H5T_C_S1);
    H5Tset_size(st, 8);
    hid_t s1 = H5Screate(H5S_SCALAR);
    ds = H5Dcreate2(g, "E_s", st, s1, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, st, H5S_ALL, H5S_ALL, H5P_DEFAULT, "abcdefg");
    H5Dclose(ds);
    H5Gclose(g);
    /* /results a dataset, not a group; a mesh group with nonsense */
    ds = H5Dcreate2(f, "results", H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(ds);
    g = H5Gcreate2(f, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ds = H5Dcreate2(g, "triangles", st, s1, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, st, H5S_ALL, H5S_ALL, H5P_DEFAULT, "abcdefg");
    H5Dclose(ds);
    ds = H5Dcreate2(g, "positions", H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(ds);
    H5Gclose(g);
    H5Tclose(st);
    H5Sclose(s1);
    H5Sclose(sp);
    H5Fclose(f);
}

START_TEST(test_bad_h5_inputs)
{
    char good[400], args[1600], log[4096], cmd[1400];
    snprintf(good, sizeof good, "%s/good.h5", tmpdir);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --set sweep.hessian=false", good);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 0);
    struct stat sb;
    ck_assert_int_eq(stat(good, &sb), 0);
    /* the inputs: truncated to half, to 4 kB and to the 8-byte signature; another program's HDF5;
     * an empty file; text; a directory */
    const char *names[] = {"trunc_half.h5", "trunc_4k.h5", "trunc_sig.h5", "foreign.h5", "empty.h5", "text.h5", "dir.h5"};
    const int nin = sizeof names / sizeof *names;
    char in[8][500];
    for (int i = 0; i < nin; i++) snprintf(in[i], sizeof in[i], "%s/%s", tmpdir, names[i]);
    long cut[3] = {(long)sb.st_size / 2, 4096, 8};
    for (int i = 0; i < 3; i++) {
        snprintf(cmd, sizeof cmd, "head -c %ld '%s' > '%s'", cut[i], good, in[i]);
        ck_assert_int_eq(system(cmd), 0);
    }
    write_foreign_h5(in[3]);
    write_file(in[4], "");
    write_file(in[5], "# alpha E_s\n1 2\n");
    ck_assert_int_eq(mkdir(in[6], 0700), 0);
    const char *cmds[] = {"export %s sweep_e_up", "export %s mesh", "results %s", "render %s -o %s --size 60x40",
                          "render %s -o %s --size 60x40 --group sweep_e_up --point 0"};
    char png[500];
    snprintf(png, sizeof png, "%s/out.png", tmpdir);
    int n = 0;
    for (int i = 0; i < nin; i++)
        for (size_t c = 0; c < sizeof cmds / sizeof *cmds; c++) {
            char quoted[520];
            snprintf(quoted, sizeof quoted, "'%s'", in[i]);
            snprintf(args, sizeof args, cmds[c], quoted, png);
            int rc = sd_test_run(args, log, sizeof log);
            ck_assert_msg(rc >= 1 && rc <= 2, "%s: exit %d (want 1 or 2; a crash is > 2): %s", args, rc, log);
            ck_assert_msg(strstr(log, in[i]), "%s: message does not name the file: %s", args, log);
            ck_assert_msg(!sd_test_exists(png), "%s: PNG left behind", args);
            if (c == 0 || c == 2 || c == 3) printf("MEASURED: %s %s -> %s", names[i], cmds[c][0] == 'e' ? "export" : cmds[c][0] == 'r' && cmds[c][1] == 'e' && cmds[c][2] == 's' ? "results" : "render", log);
            n++;
        }
    /* the good file works (control) */
    snprintf(args, sizeof args, "results '%s'", good);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 0);
    snprintf(args, sizeof args, "render '%s' -o '%s' --size 60x40", good, png);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    ck_assert(sd_test_exists(png));
    printf("MEASURED: %d bad HDF5 inputs to export/results/render refused (exit 1 or 2, file named, no PNG)\n", n);
}
END_TEST

/* ------------------------------------------------------------ physical limits */

START_TEST(test_coarse_mesh)
{
    /* the coarsest mesh the table allows, with the inner radius at either end: it either runs or
     * says why not; never a crash; and n_B below the minimum is refused by the table */
    char out[400], args[1400], log[4096];
    snprintf(out, sizeof out, "%s/c.h5", tmpdir);
    const char *rin[] = {"0.06", "0.5", "0.94"};
    for (int i = 0; i < 3; i++) {
        snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --set mesh.n_B=6 --set mesh.R_in=%s --set sweep.hessian=false", out, rin[i]);
        int rc = sd_test_run(args, log, sizeof log);
        ck_assert_msg(rc == 0 || rc == 1, "n_B = 6, R_in = %s: exit %d: %s", rin[i], rc, log);
        if (rc) {
            ck_assert_msg(strstr(log, "sweep_small.cfg"), "n_B = 6: message does not name the scene: %s", log);
            ck_assert(!sd_test_exists(out));
        }
        printf("MEASURED: n_B = 6, R_in = %s: exit %d %s", rin[i], rc, rc ? log : "(runs)\n");
        remove(out);
    }
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --set mesh.n_B=5", out);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 2);
    ck_assert(strstr(log, "mesh.n_B") && strstr(log, "[6, 2000]"));
    ck_assert(!sd_test_exists(out));
}
END_TEST

START_TEST(test_overlapping_beads)
{
    /* beads of radius 0.9 l0 on a ring of spacing ~l0 overlap: the printed Rotne-Prager tensor is
     * refused with a message; the regularised RPY form runs */
    char out[400], args[1400], log[4096];
    snprintf(out, sizeof out, "%s/w.h5", tmpdir);
    snprintf(args, sizeof args, "run tests/scenes/swim_small.cfg -o '%s' --quiet --set stokes.a_over_l0=0.9 --set stokes.mobility=paper --set swim.cycles=1", out);
    int rc = sd_test_run(args, log, sizeof log);
    ck_assert_msg(rc == 1, "overlapping beads, printed mobility: exit %d: %s", rc, log);
    ck_assert_msg(strstr(log, "overlap") && strstr(log, "swim_small.cfg"), "%s", log);
    ck_assert(!sd_test_exists(out));
    printf("MEASURED: overlapping beads -> %s", log);
}
END_TEST

/* The scene's names are written into the output as names: every task and integrator, not only the
 * first two of each list (they were written as "?" before). */
START_TEST(test_provenance_names)
{
    char path[400], out[400], err[1024], cmd[1200];
    snprintf(path, sizeof path, "%s/p.cfg", tmpdir);
    snprintf(out, sizeof out, "%s/p.h5", tmpdir);
    write_file(path, "task = \"flow\";\nframe = { enabled = true; };\nswim = { integrator = \"quasistatic\"; };\n"
                     "critical = { kappa_from = [\"k_in\", \"k_out\"]; };\n");
    sd_scene *s = NULL;
    ck_assert_msg(sd_scene_load(&s, path, "paper", err, sizeof err) == 0, "%s", err);
    sd_h5 *h = sd_h5_create(out, err, sizeof err);
    ck_assert_ptr_nonnull(h);
    ck_assert_int_eq(sd_scene_write_h5(s, h, "/"), 0);
    ck_assert_int_eq(sd_h5_commit(h, err, sizeof err), 0);
    sd_scene_free(s);
    const char *want[][2] = {{"task", "\"flow\""}, {"swim.integrator", "\"quasistatic\""}, {"critical.kappa_from", "\"k_in, k_out\""}};
    for (int i = 0; i < 3; i++) {
        snprintf(cmd, sizeof cmd, "h5dump -a '/%s' '%s' | grep -q '(0): %s'", want[i][0], out, want[i][1]);
        ck_assert_msg(system(cmd) == 0, "attribute %s is not %s in the output", want[i][0], want[i][1]);
    }
}
END_TEST

/* ---------------------------------------------------------------- determinism */

/* Copy src to dst and delete the root attributes that legitimately differ between runs. */
static void strip_copy(const char *src, const char *dst, int with_threads)
{
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", src, dst);
    ck_assert_int_eq(system(cmd), 0);
    hid_t f = H5Fopen(dst, H5F_ACC_RDWR, H5P_DEFAULT);
    ck_assert_int_ge(f, 0);
    const char *names[] = {"wall_time_s", "created", "threads"};
    for (int i = 0; i < (with_threads ? 3 : 2); i++)
        if (H5Aexists(f, names[i]) > 0) ck_assert_int_ge(H5Adelete(f, names[i]), 0);
    H5Fclose(f);
}

/* Move the largest entry of /mesh/x0 by one ulp: the control that h5diff sees a difference. */
static void nudge(const char *path)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    ck_assert_int_ge(f, 0);
    hid_t d = H5Dopen2(f, "mesh/x0", H5P_DEFAULT);
    ck_assert_int_ge(d, 0);
    hid_t sp = H5Dget_space(d);
    hssize_t n = H5Sget_simple_extent_npoints(sp);
    double *v = malloc((size_t)n * sizeof *v);
    ck_assert_int_ge(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v), 0);
    hssize_t k = 0;
    for (hssize_t i = 1; i < n; i++)
        if (fabs(v[i]) > fabs(v[k])) k = i;
    v[k] = nextafter(v[k], INFINITY);
    ck_assert_int_ge(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v), 0);
    free(v);
    H5Sclose(sp);
    H5Dclose(d);
    H5Fclose(f);
}

static int h5diff(const char *opts, const char *a, const char *b)
{
    char cmd[1400];
    snprintf(cmd, sizeof cmd, "h5diff %s '%s' '%s' > /dev/null 2>&1", opts, a, b);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The same scene, seed and thread count give bit-identical datasets and attributes (all but
 * wall_time_s and created); 1 and 2 threads agree to a relative 1e-10 (h5diff -p), and we say
 * whether they are bit-identical too. A small free-disk sweep with Hessians and a tiny swimmer. */
START_TEST(test_determinism)
{
    const char *scenes[] = {"tests/scenes/sweep_small.cfg", "tests/scenes/swim_small.cfg"};
    char f[3][500], g[3][500], args[1400], log[4096];
    for (int sc = 0; sc < 2; sc++) {
        const int threads[3] = {2, 2, 1};
        for (int r = 0; r < 3; r++) {
            snprintf(f[r], sizeof f[r], "%s/run%d.h5", tmpdir, r);
            snprintf(g[r], sizeof g[r], "%s/cmp%d.h5", tmpdir, r);
            snprintf(args, sizeof args, "run %s -o '%s' --quiet --threads %d", scenes[sc], f[r], threads[r]);
            ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s: %s", args, log);
        }
        /* the raw files differ (wall time): h5diff compares attributes */
        int raw = h5diff("", f[0], f[1]);
        strip_copy(f[0], g[0], 0);
        strip_copy(f[1], g[1], 0);
        int same = h5diff("", g[0], g[1]);
        strip_copy(f[0], g[0], 1);
        strip_copy(f[2], g[2], 1);
        int exact12 = h5diff("", g[0], g[2]);
        int tol12 = h5diff("-p 1e-10", g[0], g[2]);
        nudge(g[1]);
        strip_copy(f[0], g[0], 0);
        int control = h5diff("", g[0], g[1]);
        printf("MEASURED: determinism %s: 2 threads twice: h5diff exit %d (0 = identical; raw files with wall_time_s: %d); "
               "1 vs 2 threads: exact %s, within relative 1e-10: %s; one-ulp change detected: %s\n",
               scenes[sc], same, raw, exact12 == 0 ? "identical" : "differ", tol12 == 0 ? "yes" : "no", control == 1 ? "yes" : "no");
        ck_assert_int_eq(raw, 1);
        ck_assert_int_eq(control, 1);
        ck_assert_msg(same == 0, "%s: two runs with the same seed and threads differ", scenes[sc]);
        ck_assert_msg(tol12 == 0, "%s: 1 and 2 threads differ beyond a relative 1e-10", scenes[sc]);
    }
}
END_TEST

/* ---------------------------------------------------------------- interrupted runs */

/* Start `sh -c cmd` in its own process group (as a shell job); returns its pid. */
static pid_t start_job(const char *cmd)
{
    pid_t pid = fork();
    ck_assert_int_ge(pid, 0);
    if (pid == 0) {
        setpgid(0, 0);
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
    setpgid(pid, pid);
    return pid;
}

/* Wait up to `secs` for a file to appear. */
static int wait_for(const char *path, double secs)
{
    for (int i = 0; i < (int)(secs * 20); i++) {
        if (sd_test_exists(path)) return 1;
        usleep(50000);
    }
    return 0;
}

/* Kill `snapdisk run` mid-run with SIGINT, SIGTERM and SIGKILL: no output file ever appears; the
 * first two also remove their .tmp, after SIGKILL the stale .tmp is simply overwritten next time. */
START_TEST(test_kill_run)
{
    char out[400], tmp[420], cmd[1400], args[1400], log[4096];
    snprintf(out, sizeof out, "%s/k.h5", tmpdir);
    snprintf(tmp, sizeof tmp, "%s.tmp", out);
    const int sigs[] = {SIGINT, SIGTERM, SIGKILL};
    const char *names[] = {"SIGINT", "SIGTERM", "SIGKILL"};
    for (int i = 0; i < 3; i++) {
        snprintf(cmd, sizeof cmd, "exec %s run tests/scenes/sweep_small.cfg -o '%s' --quiet --threads 1", sd_test_bin(), out);
        pid_t pid = start_job(cmd);
        ck_assert_msg(wait_for(tmp, 60), "no %s appeared", tmp);
        usleep(300000);
        kill(-pid, sigs[i]);
        int st;
        ck_assert_int_eq(waitpid(pid, &st, 0), pid);
        int killed = WIFSIGNALED(st) && WTERMSIG(st) == sigs[i];
        printf("MEASURED: snapdisk run killed by %s mid-run: %s, output %s, .tmp %s\n", names[i], killed ? "died of it" : "exited",
               sd_test_exists(out) ? "PRESENT" : "absent", sd_test_exists(tmp) ? "left" : "removed");
        ck_assert_msg(killed, "%s: the run was over before the signal", names[i]);
        ck_assert_msg(!sd_test_exists(out), "%s: output appeared", names[i]);
        if (sigs[i] != SIGKILL) ck_assert_msg(!sd_test_exists(tmp), "%s: .tmp left behind", names[i]);
    }
    /* after SIGKILL: the next run overwrites the stale .tmp and succeeds */
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg -o '%s' --quiet --set sweep.hessian=false", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    ck_assert(sd_test_exists(out) && !sd_test_exists(tmp));
}
END_TEST

/* Interrupt `make fig-5` (draft) mid-run, as Ctrl-C and as SIGKILL to the whole job, in a copy of
 * the pipeline: nothing Make would take as up to date remains, the next make finishes, and after a
 * lost export only that export and the plot are rebuilt. */
START_TEST(test_kill_make)
{
    char sb[300], cmd[2400], h5[400], h5tmp[420], log[8192];
    snprintf(sb, sizeof sb, "%s/mk", tmpdir);
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s/bin' && tar -cf - --exclude='figures/*/draft' --exclude='figures/*/paper' Makefile src/build.mk paper/paper.mk tests/tests.mk figures | tar -xf - -C '%s' && "
             "cp '%s' '%s/bin/snapdisk'", sb, sb, sd_test_bin(), sb);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(h5, sizeof h5, "%s/data/draft/fig-5.h5", sb);
    snprintf(h5tmp, sizeof h5tmp, "%s.tmp", h5);
    const char *make = "make -s -o bin/snapdisk QUALITY=draft";
    const int sigs[] = {SIGINT, SIGKILL};
    for (int i = 0; i < 2; i++) {
        snprintf(cmd, sizeof cmd, "cd '%s' && exec %s fig-5 > /dev/null 2>&1", sb, make);
        pid_t pid = start_job(cmd);
        ck_assert_msg(wait_for(h5tmp, 60), "make did not start the run");
        usleep(500000);
        kill(-pid, sigs[i]);
        int st;
        ck_assert_int_eq(waitpid(pid, &st, 0), pid);
        snprintf(cmd, sizeof cmd, "cd '%s' && %s -q fig-5", sb, make);
        int q = system(cmd);
        printf("MEASURED: make fig-5 (draft) killed by %s during the run: fig-5.h5 %s, .tmp %s, make -q says %s\n", i ? "SIGKILL" : "SIGINT",
               sd_test_exists(h5) ? "PRESENT" : "absent", sd_test_exists(h5tmp) ? "left" : "removed", q == 0 ? "UP TO DATE" : "out of date");
        ck_assert_msg(!sd_test_exists(h5), "an interrupted run left fig-5.h5");
        ck_assert_msg(q != 0, "make takes the interrupted figure for up to date");
    }
    snprintf(cmd, sizeof cmd, "cd '%s' && %s fig-5 > make.log 2>&1 && %s -q fig-5", sb, make, make);
    ck_assert_msg(system(cmd) == 0, "make fig-5 after the interruptions did not finish or is not up to date");
    ck_assert(!sd_test_exists(h5tmp));
    /* lose one export: only it and the plot are redone */
    snprintf(cmd, sizeof cmd, "cd '%s' && rm data/draft/fig-5-sweep_h_up.dat && make -n -o bin/snapdisk QUALITY=draft fig-5 > plan.txt", sb);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s/plan.txt", sb);
    FILE *f = fopen(cmd, "r");
    ck_assert_ptr_nonnull(f);
    size_t n = fread(log, 1, sizeof log - 1, f);
    log[n] = 0;
    fclose(f);
    int runs = strstr(log, "snapdisk run") != NULL, exp_h_up = strstr(log, "export data/draft/fig-5.h5 sweep_h_up") != NULL;
    int exp_other = strstr(log, "sweep_e_up >") || strstr(log, "sweep_e_down >") || strstr(log, "sweep_h_down >") || strstr(log, "snapdisk results");
    int plot = strstr(log, "gnuplot") != NULL;
    printf("MEASURED: after losing one export, make -n plans: run %d, that export %d, other exports/results %d, plot %d\n", runs, exp_h_up,
           exp_other, plot);
    ck_assert_msg(!runs && exp_h_up && !exp_other && plot, "plan: %s", log);
}
END_TEST

/* (the resumed sweep at a finer alpha step than the scene's: ~5 s, so that a kill 0.1 s after the
 * first checkpoints lands mid-run on a fast machine too; the scene's own takes 0.4 s there) */
#define FINE "--set sweep.d_alpha=0.0005"

/* A sweep killed mid-run (SIGKILL, checkpoints after every point) and continued with --resume gives
 * the dataset of an uninterrupted run (h5diff, all but wall_time_s and created); a checkpoint of
 * another scene (another seed) is not used; no checkpoint remains after success. */
START_TEST(test_resume)
{
    char ref[400], out[400], ck0[420], ck1[420], cmd[1400], args[1400], log[4096], g0[400], g1[400];
    snprintf(ref, sizeof ref, "%s/ref.h5", tmpdir);
    snprintf(out, sizeof out, "%s/res.h5", tmpdir);
    snprintf(ck0, sizeof ck0, "%s.ckpt0", out);
    snprintf(ck1, sizeof ck1, "%s.ckpt1", out);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg " FINE " -o '%s' --quiet --threads 2", ref);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const char *extra[2] = {"--set relax.seed=8", ""};
    for (int pass = 0; pass < 2; pass++) {
        /* (the checkpoints waited for must be this pass's: a slow build, SAN=1, may not have
         * overwritten the previous pass's within the wait) */
        remove(ck0);
        remove(ck1);
        snprintf(cmd, sizeof cmd, "exec %s run tests/scenes/sweep_small.cfg " FINE " -o '%s' --quiet --threads 2 --checkpoint-every 0 %s", sd_test_bin(), out,
                 extra[pass]);
        pid_t pid = start_job(cmd);
        ck_assert_msg(wait_for(ck0, 60) && wait_for(ck1, 60), "no checkpoints appeared");
        usleep(100000);
        kill(-pid, SIGKILL);
        int st;
        ck_assert_int_eq(waitpid(pid, &st, 0), pid);
        ck_assert_msg(WIFSIGNALED(st), "the run was over before the kill");
        ck_assert(!sd_test_exists(out));
    }
    /* the seed-8 checkpoints were overwritten by the second (original-scene) run: resume that */
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg " FINE " -o '%s' --quiet --threads 2 --resume", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    int resumed = 0, at[2] = {0, 0};
    for (const char *q = log; (q = strstr(q, "resumed from its checkpoint after ")); q++) {
        if (resumed < 2) at[resumed] = atoi(q + strlen("resumed from its checkpoint after "));
        resumed++;
    }
    ck_assert_msg(!sd_test_exists(ck0) && !sd_test_exists(ck1), "checkpoints left after success");
    snprintf(g0, sizeof g0, "%s/g0.h5", tmpdir);
    snprintf(g1, sizeof g1, "%s/g1.h5", tmpdir);
    strip_copy(ref, g0, 0);
    strip_copy(out, g1, 0);
    int same = h5diff("", g0, g1);
    /* a checkpoint of another scene: made by a killed seed-8 run, refused by the original scene */
    snprintf(cmd, sizeof cmd, "exec %s run tests/scenes/sweep_small.cfg " FINE " -o '%s' --quiet --threads 2 --checkpoint-every 0 --set relax.seed=8", sd_test_bin(), out);
    remove(out);
    pid_t pid = start_job(cmd);
    ck_assert_msg(wait_for(ck0, 60), "no checkpoint appeared");
    usleep(100000);
    kill(-pid, SIGKILL);
    int st;
    waitpid(pid, &st, 0);
    snprintf(args, sizeof args, "run tests/scenes/sweep_small.cfg " FINE " -o '%s' --quiet --threads 2 --resume", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    int refused = strstr(log, "not a checkpoint of this scene") != NULL && !strstr(log, "resumed from");
    strip_copy(out, g1, 0);
    int same2 = h5diff("", g0, g1);
    printf("MEASURED: resume: killed sweep continued after %d and %d points (%d directions), h5diff against the uninterrupted run: %s; "
           "another scene's checkpoint refused: %s, result then %s\n", at[0], at[1], resumed, same == 0 ? "identical" : "DIFFERENT",
           refused ? "yes" : "no", same2 == 0 ? "identical" : "DIFFERENT");
    ck_assert_msg(resumed >= 1 && at[0] > 0, "nothing was resumed: %s", log);
    ck_assert_int_eq(same, 0);
    ck_assert(refused);
    ck_assert_int_eq(same2, 0);
}
END_TEST

/* The critical, flow and swim tasks killed mid-run (SIGKILL once their checkpoint exists, checkpoints
 * after every step) and continued with --resume: the log says from where, the dataset is the
 * uninterrupted run's (h5diff, all but wall_time_s and created), no checkpoint remains. A small
 * critical scene (six thresholds, two threads), the tiny flow scene (60 alpha steps) and the tiny
 * quasi-static swim scene (twelve cycles of 60 alpha steps, kicks from the RNG at every step). */
START_TEST(test_resume_tasks)
{
    const char *scenes[3] = {"tests/scenes/critical_small.cfg", "tests/scenes/flow_small.cfg", "tests/scenes/swim_small.cfg"};
    const char *tags[3] = {"crit", "flow", "swim"}, *unit[3] = {"points", "alpha steps", "alpha steps"};
    /* (n_B = 64 for the critical scene: with the term-by-term Hessian its own n_B = 24 is over in 0.4 s,
     * before a kill could land; twelve cycles for the swim scene, ~3.6 s: its two took 7 s while every
     * swim run computed the permeability, 0.6 s since swim.permeability) */
    const char *sets[3] = {"--set 'critical.n_B=[64]'", "", "--set swim.cycles=12"};
    for (int sc = 0; sc < 3; sc++) {
        char ref[400], out[400], ck[420], cmd[1400], args[1400], log[4096], g0[400], g1[400], key[64];
        snprintf(ref, sizeof ref, "%s/%s-ref.h5", tmpdir, tags[sc]);
        snprintf(out, sizeof out, "%s/%s-res.h5", tmpdir, tags[sc]);
        snprintf(ck, sizeof ck, "%s.ckpt%s", out, tags[sc]);
        snprintf(args, sizeof args, "run %s -o '%s' --quiet --threads 2 %s", scenes[sc], ref, sets[sc]);
        ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
        snprintf(cmd, sizeof cmd, "exec %s run %s -o '%s' --quiet --threads 2 --checkpoint-every 0 %s", sd_test_bin(), scenes[sc], out, sets[sc]);
        pid_t pid = start_job(cmd);
        ck_assert_msg(wait_for(ck, 60), "no checkpoint %s appeared", ck);
        usleep(sc == 2 ? 1500000 : 150000); /* the swim run (~3.6 s): past its first snap, so the snap frames are restored too */
        kill(-pid, SIGKILL);
        int st;
        ck_assert_int_eq(waitpid(pid, &st, 0), pid);
        ck_assert_msg(WIFSIGNALED(st), "%s: the run was over before the kill", scenes[sc]);
        ck_assert(!sd_test_exists(out) && sd_test_exists(ck));
        snprintf(args, sizeof args, "run %s -o '%s' --quiet --threads 2 --resume %s", scenes[sc], out, sets[sc]);
        ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
        snprintf(key, sizeof key, "resumed from its checkpoint after ");
        const char *q = strstr(log, key);
        int at = q ? atoi(q + strlen(key)) : 0;
        snprintf(g0, sizeof g0, "%s/%s-g0.h5", tmpdir, tags[sc]);
        snprintf(g1, sizeof g1, "%s/%s-g1.h5", tmpdir, tags[sc]);
        strip_copy(ref, g0, 0);
        strip_copy(out, g1, 0);
        int same = h5diff("", g0, g1);
        printf("MEASURED: resume: %s killed by SIGKILL, continued after %d %s, h5diff against the uninterrupted run: %s, checkpoint %s\n",
               scenes[sc], at, unit[sc], same == 0 ? "identical" : "DIFFERENT", sd_test_exists(ck) ? "LEFT" : "removed");
        ck_assert_msg(at > 0, "nothing was resumed: %s", log);
        ck_assert_int_eq(same, 0);
        ck_assert(!sd_test_exists(ck));
    }
}
END_TEST

/* Wait up to `secs` for `n` lines of the file that contain `what`. */
static int wait_lines(const char *path, const char *what, int n, double secs)
{
    char line[512];
    for (int i = 0; i < (int)(secs * 50); i++) {
        int c = 0;
        FILE *f = fopen(path, "r");
        if (f) {
            while (fgets(line, sizeof line, f)) c += strstr(line, what) != NULL;
            fclose(f);
        }
        if (c >= n) return 1;
        usleep(20000);
    }
    return 0;
}

/* Delete one result (a dataset of /results) from a file. */
static void drop_result(const char *path, const char *name)
{
    char obj[200];
    snprintf(obj, sizeof obj, "results/%s", name);
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    ck_assert_int_ge(f, 0);
    if (H5Lexists(f, obj, H5P_DEFAULT) > 0) ck_assert_int_ge(H5Ldelete(f, obj, H5P_DEFAULT), 0);
    H5Fclose(f);
}

/* The continuation protocol (fig 10's scene, swim.integrator = "continuation") killed mid-cycle
 * (SIGKILL; checkpoints at every branch point) and continued with --resume: the log says from
 * where, the dataset is the uninterrupted run's, no checkpoint remains. A small mesh (n_B = 20),
 * 50 alpha steps, two cycles both integrated (swim.periodic = false: with it, cycle 2 would be cycle
 * 1 repeated); ~350 rows, under a second on an idle machine. Three kills: on cycle 1's dome branch,
 * after the snap up (its snap frames and found values, the dome workspace's Hessian, the flat
 * branch's chord Hessian and the cycle's start are restored); on cycle 2's flat branch up (cycle
 * 1's net and return error, the driver in its second cycle); and, released below alpha_c,f =
 * 1.00389 (the fold is at 1.00270: swim.release_alpha = 1.0034 crosses the saddle), on cycle 2's
 * flat branch up again (the band made again). The kill waits for the rows the run traces
 * (SD_SWIM_TRACE), so it lands there whatever the machine's speed. The comparison is h5diff of the
 * whole files but for wall_time_s and created (strip_copy) and the result wall_snaps: the wall time
 * of the snaps, which differs from run to run. */
START_TEST(test_resume_continuation)
{
    const char *scene = "figures/fig-10/scene.cfg";
    const char *base = "--set mesh.n_B=20 --set swim.steps=50 --set swim.cycles=2 --set swim.periodic=false --set swim.permeability=false";
    char ref[400], out[400], ck[420], trace[400], cmd[2400], args[1800], log[4096], g0[400], g1[400];
    snprintf(ref, sizeof ref, "%s/cont-ref.h5", tmpdir);
    snprintf(out, sizeof out, "%s/cont-res.h5", tmpdir);
    snprintf(ck, sizeof ck, "%s.ckptcont", out);
    snprintf(trace, sizeof trace, "%s/cont-trace.txt", tmpdir);
    snprintf(g0, sizeof g0, "%s/cont-g0.h5", tmpdir);
    snprintf(g1, sizeof g1, "%s/cont-g1.h5", tmpdir);
    /* per kill: the release, the rows to wait for (SD_SWIM_TRACE prints "cycle C flat|snap|dome
     * alpha=..." per row), and where the resumed run must then say it continues */
    const char *rel[3] = {"", "", "--set swim.release=alpha --set swim.release_alpha=1.0034"};
    const char *row[3] = {"cycle 1 dome", "cycle 2 flat", "cycle 2 flat"};
    const char *where[3] = {"in cycle 1 of 2 (on the dome branch)", "in cycle 2 of 2", "in cycle 2 of 2"};
    const int nrows[3] = {40, 1, 1};
    for (int k = 0; k < 3; k++) {
        char sets[600];
        snprintf(sets, sizeof sets, "%s %s", base, rel[k]);
        if (k == 0 || strcmp(rel[k], rel[k - 1])) {
            snprintf(args, sizeof args, "run %s -o '%s' --quiet --threads 2 %s", scene, ref, sets);
            ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
            strip_copy(ref, g0, 0);
            drop_result(g0, "wall_snaps");
            if (rel[k][0]) ck_assert_msg(sd_test_result(ref, "release_over_saddle") == 1.0, "%s: not released over the saddle", rel[k]);
        }
        remove(out);
        remove(ck);
        remove(trace);
        snprintf(cmd, sizeof cmd, "exec env SD_SWIM_TRACE=1 %s run %s -o '%s' --quiet --threads 2 --checkpoint-every 0 %s 2> '%s'", sd_test_bin(), scene,
                 out, sets, trace);
        pid_t pid = start_job(cmd);
        int seen = wait_lines(trace, row[k], nrows[k], 300);
        kill(-pid, SIGKILL);
        int st;
        ck_assert_int_eq(waitpid(pid, &st, 0), pid);
        ck_assert_msg(seen, "the run traced no %d rows \"%s\"", nrows[k], row[k]);
        ck_assert_msg(WIFSIGNALED(st), "the continuation run was over before the kill");
        ck_assert(!sd_test_exists(out) && sd_test_exists(ck));
        snprintf(args, sizeof args, "run %s -o '%s' --quiet --threads 2 --resume %s", scene, out, sets);
        ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
        const char *key = "resumed from its checkpoint after ", *q = strstr(log, key);
        int at = q ? atoi(q + strlen(key)) : 0;
        char said[160] = "";
        if (q) snprintf(said, sizeof said, "%.*s", (int)strcspn(q, "\n"), q);
        strip_copy(out, g1, 0);
        drop_result(g1, "wall_snaps");
        int same = h5diff("", g0, g1);
        printf("MEASURED: resume: the continuation (%s, n_B = 20, 2 cycles%s) killed by SIGKILL after %d rows \"%s\": %s; h5diff against the "
               "uninterrupted run (wall_snaps left out): %s, checkpoint %s\n", scene, rel[k][0] ? ", released over the saddle" : "", nrows[k], row[k],
               q ? said : "NOT RESUMED", same == 0 ? "identical" : "DIFFERENT", sd_test_exists(ck) ? "LEFT" : "removed");
        ck_assert_msg(at > 0, "nothing was resumed: %s", log);
        ck_assert_msg(strstr(log, where[k]), "resumed elsewhere than %s: %s", where[k], log);
        ck_assert_int_eq(same, 0);
        ck_assert(!sd_test_exists(ck));
    }
}
END_TEST

/* `make QUALITY=draft` of fig 6's run (the critical task) and of fig 10's paper-protocol reading (the
 * swim task) killed with SIGKILL once the run has a checkpoint (RESUME adds --checkpoint-every 0 to the
 * Makefile's --resume), in a copy of the pipeline: the next make continues the run, says from where,
 * and leaves no checkpoint. */
START_TEST(test_kill_make_resume)
{
    char sb[300], cmd[2400], ck[400], log[8192];
    snprintf(sb, sizeof sb, "%s/mkr", tmpdir);
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s/bin' && tar -cf - --exclude='figures/*/draft' --exclude='figures/*/paper' Makefile src/build.mk paper/paper.mk tests/tests.mk figures | tar -xf - -C '%s' && "
             "cp '%s' '%s/bin/snapdisk'", sb, sb, sd_test_bin(), sb);
    ck_assert_int_eq(system(cmd), 0);
    /* fig 6's critical run, and fig 10's longest reading (the paper protocol: the swim task's alpha steps) */
    const char *target[2] = {"fig-6.h5", "fig-10-paper.h5"}, *tag[2] = {"crit", "swim"}, *unit[2] = {"thresholds", "alpha steps"};
    const useconds_t wait_us[2] = {200000, 2000000};
    for (int k = 0; k < 2; k++) {
        snprintf(ck, sizeof ck, "%s/data/draft/%s.ckpt%s", sb, target[k], tag[k]);
        const char *make = "make -s -o bin/snapdisk QUALITY=draft RESUME='--resume --checkpoint-every 0'";
        snprintf(cmd, sizeof cmd, "cd '%s' && OMP_NUM_THREADS=1 exec %s data/draft/%s > /dev/null 2>&1", sb, make, target[k]);
        pid_t pid = start_job(cmd);
        ck_assert_msg(wait_for(ck, 120), "make %s wrote no checkpoint", target[k]);
        usleep(wait_us[k]);
        kill(-pid, SIGKILL);
        int st;
        ck_assert_int_eq(waitpid(pid, &st, 0), pid);
        snprintf(cmd, sizeof cmd, "cd '%s' && OMP_NUM_THREADS=1 %s data/draft/%s 2>&1", sb, make, target[k]);
        ck_assert_msg(sd_test_sh(cmd, log, sizeof log) == 0, "%s", log);
        const char *q = strstr(log, "resumed from its checkpoint after ");
        int at = q ? atoi(q + strlen("resumed from its checkpoint after ")) : 0;
        snprintf(cmd, sizeof cmd, "%s/data/draft/%s", sb, target[k]);
        printf("MEASURED: make %s (draft) killed by SIGKILL mid-run, make again: resumed after %d %s, %s %s, checkpoint %s\n", target[k],
               at, unit[k], target[k], sd_test_exists(cmd) ? "written" : "MISSING", sd_test_exists(ck) ? "LEFT" : "removed");
        ck_assert_msg(at > 0, "the second make did not resume: %s", log);
        ck_assert(sd_test_exists(cmd) && !sd_test_exists(ck));
    }
}
END_TEST

/* valgrind (memcheck) on a short sweep with Hessians (mesh, minimiser, ARPACK, root finding, HDF5)
 * and on export and results of its output: no invalid access, no use of uninitialised memory, no
 * definite or indirect leak. ~1 min. The sanitizer build (SAN=1) cannot run under valgrind and
 * has its own checks, so there the test says so and does nothing else. */
START_TEST(test_valgrind)
{
    if (strstr(sd_test_bin(), "san/")) {
        printf("MEASURED: valgrind check not run on the sanitizer build %s\n", sd_test_bin());
        return;
    }
    char out[400], cmd[2000], vlog[400], line[512];
    snprintf(out, sizeof out, "%s/vg.h5", tmpdir);
    snprintf(vlog, sizeof vlog, "%s/vg.log", tmpdir);
    const char *vg = "valgrind --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite,indirect";
    const char *what[3] = {"run", "export", "results"};
    for (int i = 0; i < 3; i++) {
        if (i == 0)
            snprintf(cmd, sizeof cmd, "%s --log-file='%s' %s run tests/scenes/sweep_small.cfg -o '%s' --threads 1 --quiet "
                     "--set sweep.alpha_max=1.012 --set sweep.alpha_min=0.988 --set sweep.d_alpha=0.004 > /dev/null 2>&1", vg, vlog, sd_test_bin(), out);
        else
            snprintf(cmd, sizeof cmd, "%s --log-file='%s' %s %s '%s'%s > /dev/null 2>&1", vg, vlog, sd_test_bin(), what[i], out,
                     i == 1 ? " sweep_e_up" : "");
        int st = system(cmd);
        int rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        char errs[200] = "?", lost[200] = "no leaks possible";
        FILE *f = fopen(vlog, "r");
        ck_assert_ptr_nonnull(f);
        while (fgets(line, sizeof line, f)) {
            char *q = strstr(line, "ERROR SUMMARY:");
            if (q) snprintf(errs, sizeof errs, "%.*s", (int)strcspn(q, "(\n"), q);
            q = strstr(line, "definitely lost:");
            if (q) snprintf(lost, sizeof lost, "%.*s", (int)strcspn(q, "\n"), q);
        }
        fclose(f);
        printf("MEASURED: valgrind snapdisk %s: exit %d, %s, %s\n", what[i], rc, errs, lost);
        ck_assert_msg(rc == 0, "valgrind found errors in snapdisk %s (exit %d): see %s", what[i], rc, errs);
    }
}
END_TEST

Suite *suite_robust(void)
{
    Suite *s = suite_create("robust");
    TCase *tc = tcase_create("robust");
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 900);
    tcase_add_test(tc, test_every_key);
    tcase_add_test(tc, test_every_key_cli);
    tcase_add_test(tc, test_long_literal);
    tcase_add_test(tc, test_fuzz_regressions);
    tcase_add_test(tc, test_unwritable_outputs);
    tcase_add_test(tc, test_bad_h5_inputs);
    tcase_add_test(tc, test_coarse_mesh);
    tcase_add_test(tc, test_overlapping_beads);
    tcase_add_test(tc, test_provenance_names);
    tcase_add_test(tc, test_determinism);
    tcase_add_test(tc, test_kill_run);
    tcase_add_test(tc, test_kill_make);
    tcase_add_test(tc, test_resume);
    tcase_add_test(tc, test_resume_tasks);
    tcase_add_test(tc, test_resume_continuation);
    tcase_add_test(tc, test_kill_make_resume);
    tcase_add_test(tc, test_valgrind);
    suite_add_tcase(s, tc);
    return s;
}
