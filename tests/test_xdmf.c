/* xdmf: `snapdisk xdmf` describes a swim output so that an XDMF reader finds every dataset it
 * names, with the declared dimensions, and every hyperslab inside its dataset (tests/xdmf-check.sh:
 * xmllint against tests/xdmf/xdmf-subset.dtd, then h5ls); a broken descriptor fails that check;
 * inputs that are not snapdisk outputs are refused with a message and no file. */
#include "tests.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

START_TEST(test_xdmf_swim)
{
    char log[8192];
    ck_assert_msg(sd_test_run("run tests/scenes/swim_small.cfg -o /tmp/sd_test_x.h5 --quiet --set swim.cycles=1 --set swim.snap_frame_dt=1", log, sizeof log) == 0, "%s", log);
    remove("/tmp/sd_test_x.xmf");
    ck_assert_msg(sd_test_run("xdmf /tmp/sd_test_x.h5", log, sizeof log) == 0, "%s", log);
    ck_assert_msg(access("/tmp/sd_test_x.xmf", F_OK) == 0, "no /tmp/sd_test_x.xmf beside the HDF5 file");
    ck_assert_msg(strstr(log, "(3 grids)") != NULL, "mesh, shapes_cycle1, snaps_cycle1 expected: %s", log);
    ck_assert_msg(sd_test_sh("bash tests/xdmf-check.sh /tmp/sd_test_x.xmf", log, sizeof log) == 0, "%s", log);
    printf("MEASURED: xdmf: %s", log);
    /* every field of the movie and of ParaView is described */
    ck_assert_int_eq(sd_test_sh("grep -c 'Attribute Name=\"strain\"' /tmp/sd_test_x.xmf", log, sizeof log), 0);
    ck_assert(atoi(log) == 61); /* one per alpha step of the cycle: 2 x 30 steps + the start */
    ck_assert_int_eq(sd_test_sh("grep -q 'Attribute Name=\"displacement\" AttributeType=\"Vector\"' /tmp/sd_test_x.xmf", log, sizeof log), 0);
    ck_assert_int_eq(sd_test_sh("grep -q 'Attribute Name=\"attraction_energy\"' /tmp/sd_test_x.xmf", log, sizeof log), 0);
    /* the check can fail: a dataset path that is not in the file */
    ck_assert_int_eq(sd_test_sh("sed 's|:/mesh/x0|:/mesh/x9|' /tmp/sd_test_x.xmf > /tmp/sd_test_xbad.xmf && bash tests/xdmf-check.sh /tmp/sd_test_xbad.xmf", log, sizeof log), 1);
    ck_assert_msg(strstr(log, "no such dataset") != NULL, "%s", log);
    /* and a hyperslab past the end of its dataset */
    ck_assert_int_eq(sd_test_sh("sed '0,/Format=\"XML\">0 0 1 3 1/s//Format=\"XML\">99999 0 1 3 1/' /tmp/sd_test_x.xmf > /tmp/sd_test_xbad.xmf && bash tests/xdmf-check.sh /tmp/sd_test_xbad.xmf", log, sizeof log), 1);
    ck_assert_msg(strstr(log, "outside") != NULL, "%s", log);
    /* not a snapdisk mesh output: the 9-bead file has no mesh; plain text is not HDF5 */
    ck_assert_msg(sd_test_run("run figures/fig-13/scene.cfg -o /tmp/sd_test_xb9.h5 --quiet --quality draft", log, sizeof log) == 0, "%s", log);
    ck_assert_int_eq(sd_test_run("xdmf /tmp/sd_test_xb9.h5 -o /tmp/sd_test_xb9.xmf", log, sizeof log), 1);
    ck_assert_msg(strstr(log, "nothing to describe") != NULL, "%s", log);
    ck_assert(access("/tmp/sd_test_xb9.xmf", F_OK) != 0 && access("/tmp/sd_test_xb9.xmf.tmp", F_OK) != 0);
    ck_assert_int_eq(sd_test_run("xdmf tests/scenes/good.cfg -o /tmp/sd_test_xb9.xmf", log, sizeof log), 1);
    ck_assert_msg(strstr(log, "not a readable HDF5 file") != NULL, "%s", log);
    ck_assert_int_eq(sd_test_run("xdmf /tmp/sd_test_x.h5 --bogus", log, sizeof log), 2);
    remove("/tmp/sd_test_x.h5"); remove("/tmp/sd_test_x.xmf"); remove("/tmp/sd_test_xbad.xmf"); remove("/tmp/sd_test_xb9.h5");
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
