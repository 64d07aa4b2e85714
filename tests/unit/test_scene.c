/* Unit tests for src/io/scene.c: the good fixture, defaults, quality overrides, and one
 * bad fixture per kind of error in tests/scenes/bad/ (run from the repository root). */
#include "tests.h"
#include "scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define GOOD "tests/scenes/good.cfg"
#define BAD "tests/scenes/bad/"

/* Write `text` to a fresh temporary file; the path goes to buf. */
static void tmp_scene(char *buf, size_t n, const char *text)
{
    snprintf(buf, n, "/tmp/sd_test_scene_XXXXXX");
    int fd = mkstemp(buf);
    ck_assert_int_ge(fd, 0);
    FILE *f = fdopen(fd, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

START_TEST(test_good_paper)
{
    char err[512];
    sd_scene *s = NULL;
    int rc = sd_scene_load(&s, GOOD, "paper", err, sizeof err);
    ck_assert_msg(rc == 0, "load failed: %s", err);
    ck_assert_ptr_nonnull(s);
    const sd_params *p = &s->p;
    ck_assert_int_eq(p->task, SD_TASK_CRITICAL);
    ck_assert_int_eq(p->n_B, 200);
    ck_assert_double_eq(p->R_in, 0.4);
    ck_assert_double_eq(p->k_ratio, 2.0);
    ck_assert_double_eq(p->gamma_FvK, 1e4);
    ck_assert_int_eq(p->kappa_from_in, 1);
    ck_assert_double_eq(p->delta_max, 1e-3);
    ck_assert_double_eq(p->grad_tol, 1e-10);
    ck_assert_int_eq(p->max_iter, 50000);
    ck_assert_int_eq(p->seed, 42);
    ck_assert_double_eq(p->d_alpha, 2e-3);
    ck_assert_double_eq(p->alpha_max, 1.1);
    ck_assert_double_eq(p->alpha_min, 0.9);
    ck_assert_int_eq(p->hessian, 0);
    ck_assert_double_eq(p->dz_flat, 2e-3);
    ck_assert_double_eq(p->lambda_tol, 1e-6);
    ck_assert_int_eq(p->n_gamma, 3);
    ck_assert_double_eq(p->crit_gamma[0], 100);
    ck_assert_double_eq(p->crit_gamma[1], 600);
    ck_assert_double_eq(p->crit_gamma[2], 1e4);
    ck_assert_int_eq(p->n_kratio, 3);
    ck_assert_double_eq(p->crit_kratio[0], 0.24);
    ck_assert_double_eq(p->crit_kratio[1], 1);
    ck_assert_double_eq(p->crit_kratio[2], 4);
    ck_assert_int_eq(p->n_kappa, 2);
    ck_assert_int_eq(p->crit_kappa_in[0], 0);
    ck_assert_int_eq(p->crit_kappa_in[1], 1);
    ck_assert_int_eq(p->n_nB, 3);
    ck_assert_int_eq(p->crit_nB[0], 40);
    ck_assert_int_eq(p->crit_nB[2], 80);
    ck_assert_double_eq(p->crit_alpha_hi, 1.3);
    ck_assert_double_eq(p->crit_tol, 1e-8);
    ck_assert_str_eq(s->path, GOOD);
    ck_assert_str_eq(s->quality, "paper");
    ck_assert_ptr_nonnull(s->text);
    ck_assert_ptr_nonnull(strstr(s->text, "task = \"critical\";"));
    ck_assert_ptr_nonnull(strstr(s->text, "fine = {"));
    sd_scene_free(s);
}
END_TEST

START_TEST(test_good_draft)
{
    char err[512];
    sd_scene *s = NULL;
    int rc = sd_scene_load(&s, GOOD, "draft", err, sizeof err);
    ck_assert_msg(rc == 0, "load failed: %s", err);
    const sd_params *p = &s->p;
    ck_assert_int_eq(p->n_B, 40);         /* overridden */
    ck_assert_double_eq(p->d_alpha, 4e-3); /* overridden */
    ck_assert_int_eq(p->n_nB, 1);         /* list replaced, not merged */
    ck_assert_int_eq(p->crit_nB[0], 30);
    ck_assert_int_eq(p->n_gamma, 1);
    ck_assert_double_eq(p->crit_gamma[0], 600);
    ck_assert_double_eq(p->R_in, 0.4);    /* base values kept */
    ck_assert_int_eq(p->n_kratio, 3);
    ck_assert_int_eq(p->max_iter, 50000);
    ck_assert_int_eq(p->task, SD_TASK_CRITICAL);
    ck_assert_str_eq(s->quality, "draft");
    sd_scene_free(s);

    rc = sd_scene_load(&s, GOOD, "fine", err, sizeof err);
    ck_assert_msg(rc == 0, "load failed: %s", err);
    ck_assert_int_eq(s->p.n_B, 400);
    ck_assert_double_eq(s->p.d_alpha, 2e-3);
    sd_scene_free(s);

    /* test level: no group in the file, so the base values */
    rc = sd_scene_load(&s, GOOD, "test", err, sizeof err);
    ck_assert_msg(rc == 0, "load failed: %s", err);
    ck_assert_int_eq(s->p.n_B, 200);
    sd_scene_free(s);
}
END_TEST

START_TEST(test_bad_quality)
{
    char err[512];
    sd_scene *s = (sd_scene *)1;
    ck_assert_int_ne(sd_scene_load(&s, GOOD, "ultra", err, sizeof err), 0);
    ck_assert_ptr_null(s);
    ck_assert_ptr_nonnull(strstr(err, "ultra"));
}
END_TEST

static void check_defaults(const sd_params *p)
{
    ck_assert_int_eq(p->n_B, 120);
    ck_assert_double_eq(p->R_in, 0.5);
    ck_assert_double_eq(p->k_ratio, 1);
    ck_assert_double_eq(p->gamma_FvK, 600);
    ck_assert_int_eq(p->kappa_from_in, 0);
    ck_assert_double_eq(p->delta_max, 5e-4);
    ck_assert_double_eq(p->grad_tol, 1e-8);
    ck_assert_int_eq(p->max_iter, 200000);
    ck_assert_int_eq(p->seed, 1);
    ck_assert_double_eq(p->d_alpha, 1e-3);
    ck_assert_double_eq(p->alpha_max, 1.05);
    ck_assert_double_eq(p->alpha_min, 0.95);
    ck_assert_int_eq(p->hessian, 1);
    ck_assert_double_eq(p->dz_flat, 1e-3);
    ck_assert_double_eq(p->lambda_tol, 1e-7);
    ck_assert_int_eq(p->n_gamma, 1);
    ck_assert_double_eq(p->crit_gamma[0], 600);
    ck_assert_int_eq(p->n_kratio, 1);
    ck_assert_double_eq(p->crit_kratio[0], 0.24);
    ck_assert_int_eq(p->n_kappa, 1);
    ck_assert_int_eq(p->crit_kappa_in[0], 0);
    ck_assert_int_eq(p->n_nB, 1);
    ck_assert_int_eq(p->crit_nB[0], 60);
    ck_assert_double_eq(p->crit_alpha_hi, 1.5);
    ck_assert_double_eq(p->crit_tol, 1e-7);
}

START_TEST(test_defaults)
{
    sd_params p;
    sd_params_defaults(&p);
    check_defaults(&p);

    char path[64], err[512];
    tmp_scene(path, sizeof path, "task = \"sweep\";\nmesh = { };\n");
    sd_scene *s = NULL;
    int rc = sd_scene_load(&s, path, "draft", err, sizeof err);
    unlink(path);
    ck_assert_msg(rc == 0, "load failed: %s", err);
    ck_assert_int_eq(s->p.task, SD_TASK_SWEEP);
    check_defaults(&s->p);
    sd_scene_free(s);
}
END_TEST

START_TEST(test_print_keys)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    ck_assert_ptr_nonnull(f);
    sd_scene_print_keys(f);
    fclose(f);
    const char *keys[] = {"task", "mesh.n_B", "mesh.R_in", "material.k_in_over_k_out", "material.gamma_FvK",
                          "material.kappa_from", "relax.delta_max", "relax.grad_tol", "relax.max_iter",
                          "relax.seed", "sweep.d_alpha", "sweep.alpha_max", "sweep.alpha_min", "sweep.hessian",
                          "sweep.dz_flat", "sweep.lambda_tol", "critical.gamma_FvK", "critical.k_in_over_k_out",
                          "critical.kappa_from", "critical.n_B", "critical.alpha_hi", "critical.tol",
                          "(0.05, 0.95)", "[0.001, 1000]", "R_out"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        ck_assert_msg(strstr(buf, keys[i]), "'%s' missing from key table", keys[i]);
    free(buf);
}
END_TEST

/* A bad fixture, and strings its error message must contain. */
typedef struct {
    const char *file;
    const char *want[4];
} bad_case;

static const bad_case bad_cases[] = {
    {"unknown_key.cfg", {":4:", "mesh.colour", "unknown key"}},
    {"unknown_section.cfg", {":3:", "'solver'", "unknown section"}},
    {"misspelt_key.cfg", {":4:", "relax.dleta_max", "unknown key", "did you mean 'relax.delta_max'"}},
    {"renamed_key.cfg", {":3:", "frame.clamped", "unknown key", "renamed: 'frame.enabled'"}},
    {"wrong_type_string.cfg", {":3:", "mesh.R_in", "expected a number, got a string"}},
    {"float_for_int.cfg", {":3:", "mesh.n_B", "expected an integer, got a float"}},
    {"out_of_range.cfg", {":4:", "mesh.R_in", "0.95", "(0.05, 0.95)"}},
    {"negative_delta.cfg", {":3:", "relax.delta_max", "-0.0001", "[0, 0.1]"}},
    {"nan_literal.cfg", {":3:", "NaN"}},
    {"inf_literal.cfg", {":3:", "material.gamma_FvK", "not finite"}},
    {"duplicate_key.cfg", {":4:", "duplicate"}},
    {"missing_task.cfg", {"'task'", "required key missing"}},
    {"empty.cfg", {"empty scene file"}},
    {"comments_only.cfg", {"empty scene file"}},
    {"binary_garbage.cfg", {":2:", "binary"}},
    {"binary_garbage2.cfg", {":1:", "syntax error"}},
    {"syntax_error.cfg", {":3:", "syntax error"}},
    {"bad_list_element.cfg", {":3:", "critical.n_B", "element 3", "[6, 2000]"}},
    {"bad_override.cfg", {":6:", "draft.mesh.n_B", "value 2 out of range"}},
    {"bad_enum.cfg", {":3:", "material.kappa_from", "k_middle", "\"k_out\" | \"k_in\""}},
    {"bad_task.cfg", {":1:", "'task'", "swept"}},
    {"d_alpha_too_big.cfg", {":4:", "sweep.d_alpha", "alpha_max - 1"}},
    {"group_for_scalar.cfg", {":3:", "mesh.n_B", "got a group"}},
    {"huge_int.cfg", {":3:", "relax.seed", "too large"}},
    {"empty_list.cfg", {":3:", "critical.gamma_FvK", "empty list"}},
    {"flow_radii_descending.cfg", {":3:", "flow.r_far", "ascending"}},
    {"bad_snap.cfg", {":3:", "swim.snap", "eventually", "\"tolerance\" | \"arrive\""}},
};
#define N_BAD ((int)(sizeof bad_cases / sizeof bad_cases[0]))

START_TEST(test_bad_fixture)
{
    const bad_case *bc = &bad_cases[_i];
    char path[256], err[512] = "";
    snprintf(path, sizeof path, BAD "%s", bc->file);
    const char *quals[] = {"paper", "draft"};
    for (int q = 0; q < 2; q++) {
        sd_scene *s = (sd_scene *)1;
        int rc = sd_scene_load(&s, path, quals[q], err, sizeof err);
        ck_assert_msg(rc != 0, "%s loaded at %s but should fail", path, quals[q]);
        ck_assert_ptr_null(s);
        ck_assert_msg(strncmp(err, path, strlen(path)) == 0, "error does not start with the file name: %s", err);
        ck_assert_msg(!strchr(err, '\n'), "error is not one line: %s", err);
        for (int k = 0; k < 4 && bc->want[k]; k++)
            ck_assert_msg(strstr(err, bc->want[k]), "%s: error lacks \"%s\": %s", bc->file, bc->want[k], err);
    }
}
END_TEST

START_TEST(test_missing_file)
{
    char err[512];
    sd_scene *s = (sd_scene *)1;
    const char *path = BAD "no_such_file.cfg";
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_ptr_null(s);
    ck_assert_msg(strstr(err, path) && strstr(err, "cannot read") && strstr(err, "No such file"), "%s", err);
    /* a directory is not readable as a scene */
    ck_assert_int_ne(sd_scene_load(&s, "tests/scenes", "paper", err, sizeof err), 0);
    ck_assert_ptr_null(s);
    ck_assert_msg(strstr(err, "tests/scenes"), "%s", err);
}
END_TEST

/* Quality groups are validated even when not selected; lists accept ( ... ); a
 * misspelt section gets a suggestion; alpha_max = 1 skips the upward check. */
START_TEST(test_misc)
{
    char path[64], err[512];
    sd_scene *s = NULL;

    tmp_scene(path, sizeof path, "task = \"sweep\";\nfine = {\n  relax = { bogus = 1; };\n};\n");
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_msg(strstr(err, ":3:") && strstr(err, "fine.relax.bogus") && strstr(err, "unknown key"), "%s", err);
    unlink(path);

    tmp_scene(path, sizeof path, "task = \"sweep\";\nmesch = { n_B = 60; };\n");
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_msg(strstr(err, ":2:") && strstr(err, "did you mean 'mesh'"), "%s", err);
    unlink(path);

    tmp_scene(path, sizeof path, "task = \"sweep\";\nsweep = { alpha_max = 1; d_alpha = 0.1; alpha_min = 0.5; };\n");
    ck_assert_msg(sd_scene_load(&s, path, "paper", err, sizeof err) == 0, "%s", err);
    ck_assert_double_eq(s->p.alpha_max, 1.0);
    ck_assert_double_eq(s->p.d_alpha, 0.1);
    sd_scene_free(s);
    unlink(path);

    tmp_scene(path, sizeof path, "task = \"critical\";\ncritical = { n_B = (40, 60); kappa_from = (\"k_in\"); };\n");
    ck_assert_msg(sd_scene_load(&s, path, "paper", err, sizeof err) == 0, "%s", err);
    ck_assert_int_eq(s->p.n_nB, 2);
    ck_assert_int_eq(s->p.crit_nB[1], 60);
    ck_assert_int_eq(s->p.n_kappa, 1);
    ck_assert_int_eq(s->p.crit_kappa_in[0], 1);
    sd_scene_free(s);
    unlink(path);

    /* too many list elements */
    char big[1024] = "task = \"critical\";\ncritical = { n_B = [";
    for (int i = 0; i < SD_MAX_LIST + 1; i++) strcat(big, i ? ", 60" : "60");
    strcat(big, "]; };\n");
    tmp_scene(path, sizeof path, big);
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_msg(strstr(err, ":2:") && strstr(err, "critical.n_B") && strstr(err, "too many"), "%s", err);
    unlink(path);

    /* a section given as a scalar, a scalar where a list is expected, the task in an override */
    tmp_scene(path, sizeof path, "task = \"sweep\";\nmesh = 5;\n");
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_msg(strstr(err, ":2:") && strstr(err, "'mesh'") && strstr(err, "expected a group"), "%s", err);
    unlink(path);
    tmp_scene(path, sizeof path, "task = \"critical\";\ncritical = { n_B = 60; };\n");
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_msg(strstr(err, ":2:") && strstr(err, "critical.n_B") && strstr(err, "expected a list"), "%s", err);
    unlink(path);
    tmp_scene(path, sizeof path, "task = \"critical\";\ndraft = { task = \"sweep\"; };\n");
    ck_assert_int_ne(sd_scene_load(&s, path, "paper", err, sizeof err), 0);
    ck_assert_msg(strstr(err, ":2:") && strstr(err, "draft.task"), "%s", err);
    unlink(path);
}
END_TEST

Suite *suite_scene(void)
{
    Suite *s = suite_create("scene");
    TCase *tc = tcase_create("scene");
    tcase_add_test(tc, test_good_paper);
    tcase_add_test(tc, test_good_draft);
    tcase_add_test(tc, test_bad_quality);
    tcase_add_test(tc, test_defaults);
    tcase_add_test(tc, test_print_keys);
    tcase_add_loop_test(tc, test_bad_fixture, 0, N_BAD);
    tcase_add_test(tc, test_missing_file);
    tcase_add_test(tc, test_misc);
    suite_add_tcase(s, tc);
    return s;
}
