/* xdmf: `snapdisk xdmf` describes a swim output so that an XDMF reader finds every dataset it
 * names, with the declared dimensions, and every hyperslab inside its dataset (tests/clients/xdmf-check.sh:
 * xmllint against tests/clients/xdmf/xdmf-subset.dtd, then h5ls); a broken descriptor fails that check;
 * inputs that are not snapdisk outputs are refused with a message and no file. */
#include "tests.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

START_TEST(test_xdmf_swim)
{
    char dir[300], h5[400], xmf[400], bad[400], b9[400], b9x[400], cmd[1600], log[8192];
    sd_test_mkdtemp(dir, sizeof dir, "sd_test_xdmf");
    snprintf(h5, sizeof h5, "%s/x.h5", dir);
    snprintf(xmf, sizeof xmf, "%s/x.xmf", dir);
    snprintf(bad, sizeof bad, "%s/xbad.xmf", dir);
    snprintf(b9, sizeof b9, "%s/xb9.h5", dir);
    snprintf(b9x, sizeof b9x, "%s/xb9.xmf", dir);
    snprintf(cmd, sizeof cmd, "run tests/scenes/swim_small.cfg -o '%s' --quiet --set swim.cycles=1 --set swim.snap_frame_dt=1", h5);
    ck_assert_msg(sd_test_run(cmd, log, sizeof log) == 0, "%s", log);
    snprintf(cmd, sizeof cmd, "xdmf '%s'", h5);
    ck_assert_msg(sd_test_run(cmd, log, sizeof log) == 0, "%s", log);
    ck_assert_msg(access(xmf, F_OK) == 0, "no %s beside the HDF5 file", xmf);
    ck_assert_msg(strstr(log, "(3 grids)") != NULL, "mesh, shapes_cycle1, snaps_cycle1 expected: %s", log);
    snprintf(cmd, sizeof cmd, "bash tests/clients/xdmf-check.sh '%s'", xmf);
    ck_assert_msg(sd_test_sh(cmd, log, sizeof log) == 0, "%s", log);
    printf("MEASURED: xdmf: %s", log);
    /* every field of the movie and of ParaView is described */
    snprintf(cmd, sizeof cmd, "grep -c 'Attribute Name=\"strain\"' '%s'", xmf);
    ck_assert_int_eq(sd_test_sh(cmd, log, sizeof log), 0);
    ck_assert(atoi(log) == 61); /* one per alpha step of the cycle: 2 x 30 steps + the start */
    snprintf(cmd, sizeof cmd, "grep -q 'Attribute Name=\"displacement\" AttributeType=\"Vector\"' '%s'", xmf);
    ck_assert_int_eq(sd_test_sh(cmd, log, sizeof log), 0);
    snprintf(cmd, sizeof cmd, "grep -q 'Attribute Name=\"attraction_energy\"' '%s'", xmf);
    ck_assert_int_eq(sd_test_sh(cmd, log, sizeof log), 0);
    /* ParaView's cache key: every geometry hyperslab opens with a comment naming dataset and row;
     * the reference mesh is its own temporal block, shown once */
    snprintf(cmd, sizeof cmd, "grep -A1 '<Geometry GeometryType=\"XYZ\">' '%s' | grep -c 'HyperSlab.*<!-- x.h5:/[a-z_0-9]*/positions row [0-9]* -->'", xmf);
    ck_assert_int_eq(sd_test_sh(cmd, log, sizeof log), 0);
    int keyed = atoi(log);
    snprintf(cmd, sizeof cmd, "grep -c '<Grid Name=\"reference\" GridType=\"Collection\" CollectionType=\"Temporal\">' '%s'", xmf);
    ck_assert_int_eq(sd_test_sh(cmd, log, sizeof log), 0);
    ck_assert_int_eq(atoi(log), 1);
    printf("MEASURED: xdmf: %d geometry hyperslabs keyed for ParaView's cache, the reference mesh one temporal block\n", keyed);
    ck_assert_int_ge(keyed, 61);
    /* the check can fail: a dataset path that is not in the file */
    snprintf(cmd, sizeof cmd, "sed 's|:/mesh/x0|:/mesh/x9|' '%s' > '%s' && bash tests/clients/xdmf-check.sh '%s'", xmf, bad, bad);
    ck_assert_int_eq(sd_test_sh(cmd, log, sizeof log), 1);
    ck_assert_msg(strstr(log, "no such dataset") != NULL, "%s", log);
    /* and a hyperslab past the end of its dataset */
    snprintf(cmd, sizeof cmd, "sed '0,/Format=\"XML\">0 0 1 1 1/s//Format=\"XML\">99999 0 1 1 1/' '%s' > '%s' && bash tests/clients/xdmf-check.sh '%s'",
             xmf, bad, bad);
    ck_assert_int_eq(sd_test_sh(cmd, log, sizeof log), 1);
    ck_assert_msg(strstr(log, "outside") != NULL, "%s", log);
    /* not a snapdisk mesh output: the 9-bead file has no mesh; plain text is not HDF5 */
    snprintf(cmd, sizeof cmd, "run figures/fig-13/scene.cfg -o '%s' --quiet --quality draft", b9);
    ck_assert_msg(sd_test_run(cmd, log, sizeof log) == 0, "%s", log);
    snprintf(cmd, sizeof cmd, "xdmf '%s' -o '%s'", b9, b9x);
    ck_assert_int_eq(sd_test_run(cmd, log, sizeof log), 1);
    ck_assert_msg(strstr(log, "nothing to describe") != NULL, "%s", log);
    snprintf(cmd, sizeof cmd, "%s.tmp", b9x);
    ck_assert(access(b9x, F_OK) != 0 && access(cmd, F_OK) != 0);
    snprintf(cmd, sizeof cmd, "xdmf tests/scenes/good.cfg -o '%s'", b9x);
    ck_assert_int_eq(sd_test_run(cmd, log, sizeof log), 1);
    ck_assert_msg(strstr(log, "not a readable HDF5 file") != NULL, "%s", log);
    snprintf(cmd, sizeof cmd, "xdmf '%s' --bogus", h5);
    ck_assert_int_eq(sd_test_run(cmd, log, sizeof log), 2);
    sd_test_rmtree(dir);
}
END_TEST

Suite *suite_xdmf(void)
{
    Suite *s = suite_create("xdmf");
    TCase *tc = tcase_create("xdmf");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_xdmf_swim);
    suite_add_tcase(s, tc);
    return s;
}
