/* render: the OSMesa renderer draws what it is given where it should be, deterministically, and
 * `snapdisk render` refuses bad input cleanly. */
#include "tests.h"
#include "../src/render.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

START_TEST(test_render_triangle)
{
    /* a red triangle (0,0), (0.5,0), (0,0.5) seen from above (elevation 90) in a view of half
     * height 1 on a 200 x 200 image: it covers 1/32 of the image, red-dominant, the rest white */
    char err[256];
    const int W = 200, H = 200;
    sd_render *r = sd_render_create(W, H, err, sizeof err);
    ck_assert_msg(r != NULL, "%s", err);
    const double c[3] = {0, 0, 0}, x[9] = {0, 0, 0, 0.5, 0, 0, 0, 0.5, 0};
    const int tri[3] = {0, 1, 2};
    const float bg[3] = {1, 1, 1}, red[9] = {1, 0, 0, 1, 0, 0, 1, 0, 0};
    unsigned char *a = malloc(3 * W * H), *b = malloc(3 * W * H);
    for (int pass = 0; pass < 2; pass++) {
        sd_render_camera(r, 90.0, 0.0, c, 1.0);
        sd_render_clear(r, bg);
        sd_render_triangles(r, 3, x, 1, tri, red);
        sd_render_read(r, pass ? b : a);
    }
    long red_px = 0, white_px = 0;
    for (int k = 0; k < W * H; k++) {
        const unsigned char *p = a + 3 * k;
        if (p[0] == 255 && p[1] == 255 && p[2] == 255) white_px++;
        else if (p[0] > 2 * p[1] + 20 && p[0] > 2 * p[2] + 20) red_px++;
    }
    double frac = (double)red_px / (W * H);
    /* the triangle's right angle sits at the image centre, legs towards +x (right) and +y (up) */
    const unsigned char *inside = a + 3 * ((H / 2 - 10) * W + W / 2 + 10), *outside = a + 3 * ((H / 2 + 10) * W + W / 2 - 10);
    printf("MEASURED: render: red triangle covers %.4f of the image (geometry: %.4f), white %.4f, repeat identical: %s\n", frac,
           1.0 / 32, (double)white_px / (W * H), memcmp(a, b, 3 * W * H) ? "no" : "yes");
    ck_assert(fabs(frac - 1.0 / 32) < 0.002);
    ck_assert(red_px + white_px > 0.995 * W * H);
    ck_assert(inside[0] > 2 * inside[1] + 20);
    ck_assert(outside[0] == 255 && outside[1] == 255 && outside[2] == 255);
    ck_assert(memcmp(a, b, 3 * W * H) == 0);
    /* and the PNG round trip writes a file, never a half-written one */
    ck_assert_int_eq(sd_render_png(r, "/tmp/sd_test_render.png", err, sizeof err), 0);
    ck_assert(access("/tmp/sd_test_render.png.tmp", F_OK) != 0);
    FILE *f = fopen("/tmp/sd_test_render.png", "rb");
    unsigned char sig[8] = {0};
    ck_assert(f && fread(sig, 1, 8, f) == 8);
    fclose(f);
    ck_assert(sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G');
    remove("/tmp/sd_test_render.png");
    free(a); free(b);
    sd_render_free(r);
}
END_TEST

START_TEST(test_render_cli_errors)
{
    char log[4096];
    /* not an HDF5 file; an HDF5 file without a mesh; a point out of range: message, exit 1, no output */
    FILE *f = fopen("/tmp/sd_test_noth5.h5", "w");
    fputs("plain text\n", f);
    fclose(f);
    remove("/tmp/sd_test_r.png");
    ck_assert_int_eq(sd_test_run("render /tmp/sd_test_noth5.h5 -o /tmp/sd_test_r.png", log, sizeof log), 1);
    ck_assert_msg(strstr(log, "not a readable HDF5 file") != NULL, "%s", log);
    ck_assert(access("/tmp/sd_test_r.png", F_OK) != 0);
    ck_assert_int_eq(sd_test_run("run tests/scenes/sweep_small.cfg -o /tmp/sd_test_rsweep.h5 --quiet", log, sizeof log), 0);
    ck_assert_int_eq(sd_test_run("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --group sweep_e_up --point 100000", log, sizeof log), 1);
    ck_assert_msg(strstr(log, "out of range") != NULL, "%s", log);
    ck_assert(access("/tmp/sd_test_r.png", F_OK) != 0);
    ck_assert_int_eq(sd_test_run("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --size 0x5", log, sizeof log), 1);
    ck_assert_int_eq(sd_test_run("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --elev abc", log, sizeof log), 2);
    /* a good render of the last shape */
    ck_assert_msg(sd_test_run("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --group sweep_e_up --size 120x90", log, sizeof log) == 0, "%s", log);
    ck_assert(access("/tmp/sd_test_r.png", F_OK) == 0);
    remove("/tmp/sd_test_r.png"); remove("/tmp/sd_test_rsweep.h5"); remove("/tmp/sd_test_noth5.h5");
}
END_TEST

Suite *suite_render(void)
{
    Suite *s = suite_create("render");
    TCase *tc = tcase_create("render");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_render_triangle);
    tcase_add_test(tc, test_render_cli_errors);
    suite_add_tcase(s, tc);
    return s;
}
