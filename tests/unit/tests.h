/* The test suites, one per room; tests/unit/test_main.c runs them all with Check. */
#ifndef SD_TESTS_H
#define SD_TESTS_H
#include <check.h>
#include <stddef.h>
Suite *suite_mesh(void);
Suite *suite_energy(void);
Suite *suite_stability(void);
Suite *suite_scene(void);
Suite *suite_io(void);
Suite *suite_physics(void);
Suite *suite_cli(void);
Suite *suite_frame(void);
Suite *suite_stokes(void);
Suite *suite_beads(void);
Suite *suite_stream(void);
Suite *suite_render(void);
Suite *suite_xdmf(void);
Suite *suite_robust(void);
Suite *suite_extremes(void);
Suite *suite_swimcont(void);
Suite *suite_swimdyn(void);
Suite *suite_brownian(void);
Suite *suite_branch(void);
Suite *suite_h5damaged(void);
Suite *suite_curve(void);
/* Path of the built command, for tests that run it ("bin/snapdisk" unless SD_BIN is set). */
const char *sd_test_bin(void);
/* Run a shell command; its stdout+stderr go to log. Returns the exit status. */
int sd_test_sh(const char *cmd, char *log, size_t logn);
/* Run the built command with `args`, as sd_test_sh. */
int sd_test_run(const char *args, char *log, size_t logn);
/* A path exists (file or directory). */
int sd_test_exists(const char *path);
/* A fresh directory /tmp/PREFIX_XXXXXX in dir (n bytes), for a test case's fixture; and its removal. */
void sd_test_mkdtemp(char *dir, size_t n, const char *prefix);
void sd_test_rmtree(const char *dir);
/* s with every "/tmp/" replaced by this test process's own mkdtemp directory (made on first use,
 * removed at exit, with the strings): fixed file names in tests never collide between two runs. */
const char *sd_test_tmp(const char *s);
/* A derived number from `snapdisk results FILE` (NAN if absent). */
double sd_test_result(const char *file, const char *name);
/* A string result (the value column) from `snapdisk results FILE` into buf (n bytes; "" if absent). */
void sd_test_result_str(const char *file, const char *name, char *buf, size_t n);
#endif
