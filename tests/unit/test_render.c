/* render: the OSMesa renderer draws what it is given where it should be, deterministically, and
 * `snapdisk render` refuses bad input cleanly. */
#include "tests.h"
#include "render.h"

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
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
    ck_assert_int_eq(sd_render_png(r, sd_test_tmp("/tmp/sd_test_render.png"), err, sizeof err), 0);
    ck_assert(access(sd_test_tmp("/tmp/sd_test_render.png.tmp"), F_OK) != 0);
    FILE *f = fopen(sd_test_tmp("/tmp/sd_test_render.png"), "rb");
    unsigned char sig[8] = {0};
    ck_assert(f && fread(sig, 1, 8, f) == 8);
    fclose(f);
    ck_assert(sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G');
    remove(sd_test_tmp("/tmp/sd_test_render.png"));
    free(a); free(b);
    sd_render_free(r);
}
END_TEST

/* a small fixed scene with every primitive: a lit sphere, a per-vertex and a per-triangle coloured
 * surface, lines, at an oblique camera */
static void draw_reference(sd_render *r)
{
    const double c[3] = {0, 0, 0.1}, sph[3] = {0.35, 0.2, 0.25};
    const double x[12] = {-0.8, -0.6, 0, 0.6, -0.7, 0, 0.5, 0.6, 0.2, -0.6, 0.5, 0.1};
    const int tri[6] = {0, 1, 2, 0, 2, 3}, seg[8] = {0, 1, 1, 2, 2, 3, 3, 0};
    const float bg[3] = {1, 1, 1}, vc[12] = {0.9f, 0.2f, 0.2f, 0.2f, 0.8f, 0.2f, 0.2f, 0.3f, 0.9f, 0.9f, 0.8f, 0.2f},
                tc[6] = {0.5f, 0.5f, 0.5f, 0.1f, 0.6f, 0.8f}, lc[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, sc[3] = {0.85f, 0.55f, 0.1f};
    sd_render_camera(r, 35.0, -50.0, c, 0.9);
    sd_render_clear(r, bg);
    sd_render_triangles(r, 4, x, 1, tri, vc);
    sd_render_triangles_coloured(r, 4, x, 1, tri + 3, tc + 3);
    sd_render_lines(r, x, 4, seg, lc, 1.5f);
    sd_render_spheres(r, 1, sph, 0.2, sc);
}

/* an 8-bit RGB PNG into a w x h buffer; NULL if it cannot be read */
static unsigned char *read_png(const char *path, int *w, int *h)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path)) return NULL;
    im.format = PNG_FORMAT_RGB;
    unsigned char *buf = malloc(PNG_IMAGE_SIZE(im));
    if (!buf || !png_image_finish_read(&im, NULL, buf, 0, NULL)) { free(buf); png_image_free(&im); return NULL; }
    *w = (int)im.width; *h = (int)im.height;
    return buf;
}

START_TEST(test_render_reference)
{
    /* the same scene against the committed tests/unit/ref/render_small.png (made by this test with
     * SD_UPDATE_REF=1): mean |difference| under 2 of 255 per channel and under 1 % of the pixels off by
     * more than 48 in some channel, room for another Mesa version's rounding, none for a changed camera,
     * lighting or colour */
    char err[256];
    const int W = 96, H = 72;
    sd_render *r = sd_render_create(W, H, err, sizeof err);
    ck_assert_msg(r != NULL, "%s", err);
    draw_reference(r);
    const char *ref = "tests/unit/ref/render_small.png";
    if (getenv("SD_UPDATE_REF")) ck_assert_int_eq(sd_render_png(r, ref, err, sizeof err), 0);
    unsigned char *img = malloc(3 * W * H);
    sd_render_read(r, img);
    int w = 0, h = 0;
    unsigned char *want = read_png(ref, &w, &h);
    ck_assert_msg(want != NULL, "cannot read %s", ref);
    ck_assert_int_eq(w, W);
    ck_assert_int_eq(h, H);
    double sum = 0;
    long off = 0, nonwhite = 0;
    for (int k = 0; k < W * H; k++) {
        int worst = 0;
        for (int c = 0; c < 3; c++) {
            int d = abs((int)img[3 * k + c] - (int)want[3 * k + c]);
            sum += d;
            if (d > worst) worst = d;
        }
        off += worst > 48;
        nonwhite += img[3 * k] < 250 || img[3 * k + 1] < 250 || img[3 * k + 2] < 250;
    }
    double mean = sum / (3.0 * W * H), frac = (double)off / (W * H);
    printf("MEASURED: render: %dx%d reference scene against %s: mean |diff| %.3f / 255, %.4f of pixels off by > 48; %.3f of the image drawn\n",
           W, H, ref, mean, frac, (double)nonwhite / (W * H));
    ck_assert(mean < 2.0);
    ck_assert(frac < 0.01);
    ck_assert(nonwhite > 0.15 * W * H); /* the scene is there, not a blank image matching a blank reference */
    free(img); free(want);
    sd_render_free(r);
}
END_TEST

START_TEST(test_render_views)
{
    /* the illustration views from real outputs: a swim run that saves its snaps, the one-ring with
     * its label anchors inside the image, the 9-bead states, the rest pieces; and their bad options */
    char log[8192];
    remove(sd_test_tmp("/tmp/sd_test_v.png"));
    ck_assert_msg(sd_test_run(sd_test_tmp("run tests/scenes/swim_small.cfg -o /tmp/sd_test_vswim.h5 --quiet --set swim.cycles=1 --set swim.snap_frame_dt=1"), log, sizeof log) == 0, "%s", log);
    ck_assert_msg(sd_test_run(sd_test_tmp("render /tmp/sd_test_vswim.h5 -o /tmp/sd_test_v.png --group snaps_cycle1 --point 0 --frame --size 80x60"), log, sizeof log) == 0, "%s", log);
    ck_assert_msg(strstr(log, "snaps_cycle1 point 0") != NULL, "%s", log);
    ck_assert_msg(sd_test_run(sd_test_tmp("render /tmp/sd_test_vswim.h5 -o /tmp/sd_test_v.png --group shapes_cycle1 --point 30 --size 80x60"), log, sizeof log) == 0, "%s", log);
    ck_assert_msg(strstr(log, "alpha = 1.1") != NULL, "shapes_cycle1 row 30 is alpha_max: %s", log);
    ck_assert_msg(sd_test_run(sd_test_tmp("run tests/scenes/sweep_small.cfg -o /tmp/sd_test_vsweep.h5 --quiet"), log, sizeof log) == 0, "%s", log);
    ck_assert_msg(sd_test_run(sd_test_tmp("render /tmp/sd_test_vsweep.h5 -o /tmp/sd_test_v.png --one-ring 0.3,0.2 --elev 90 --azim 0 --half-height 0.4 --size 200x200"), log, sizeof log) == 0, "%s", log);
    const char *names[5] = {"r_i\t", "r_j\t", "r_j1\t", "theta_j\t", "A_i\t"};
    for (int k = 0; k < 5; k++) {
        const char *p = strstr(log, names[k]);
        ck_assert_msg(p != NULL, "no label %s in %s", names[k], log);
        double px = -1, py = -1;
        ck_assert(sscanf(p + strlen(names[k]), "%lf %lf", &px, &py) == 2);
        ck_assert_msg(px > 0 && px < 200 && py > 0 && py < 200, "label %s at %g %g outside the image", names[k], px, py);
    }
    ck_assert_msg(sd_test_run(sd_test_tmp("render /tmp/sd_test_vsweep.h5 -o /tmp/sd_test_v.png --rest-pieces --alpha 1.1 --fill regions --size 80x60"), log, sizeof log) == 0, "%s", log);
    ck_assert_msg(sd_test_run(sd_test_tmp("run figures/fig-13/scene.cfg -o /tmp/sd_test_vb9.h5 --quiet --quality draft"), log, sizeof log) == 0, "%s", log);
    for (int k = 1; k <= 3; k++) {
        char a[160];
        snprintf(a, sizeof a, sd_test_tmp("render /tmp/sd_test_vb9.h5 -o /tmp/sd_test_v.png --nine-bead %d --size 80x60"), k);
        ck_assert_msg(sd_test_run(a, log, sizeof log) == 0, "%s", log);
    }
    remove(sd_test_tmp("/tmp/sd_test_v.png"));
    /* bad options: usage errors (2), nothing written */
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_vb9.h5 -o /tmp/sd_test_v.png --nine-bead 4"), log, sizeof log), 2);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_vsweep.h5 -o /tmp/sd_test_v.png --no-mesh"), log, sizeof log), 2);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_vsweep.h5 -o /tmp/sd_test_v.png --fill stripes"), log, sizeof log), 2);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_vsweep.h5 -o /tmp/sd_test_v.png --one-ring 0.3"), log, sizeof log), 2);
    /* a 9-bead state of a file that has none: a message naming the file and dataset, exit 1 */
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_vsweep.h5 -o /tmp/sd_test_v.png --nine-bead 1"), log, sizeof log), 1);
    ck_assert_msg(strstr(log, "beads9/states") != NULL, "%s", log);
    ck_assert(access(sd_test_tmp("/tmp/sd_test_v.png"), F_OK) != 0);
    remove(sd_test_tmp("/tmp/sd_test_vswim.h5")); remove(sd_test_tmp("/tmp/sd_test_vsweep.h5")); remove(sd_test_tmp("/tmp/sd_test_vb9.h5"));
}
END_TEST

START_TEST(test_render_movie_frames)
{
    /* the movie pipeline on a tiny swim run: the frame table has every alpha step of the first
     * cycle plus every saved snap frame, in time order; two frames render and encode to an MP4 of
     * two frames (the whole movie is `make movie-10`, too slow for the tests) */
    char log[8192];
    ck_assert_msg(sd_test_run(sd_test_tmp("run tests/scenes/swim_small.cfg -o /tmp/sd_test_m.h5 --quiet --set swim.cycles=1 --set swim.snap_frame_dt=2"), log, sizeof log) == 0, "%s", log);
    int st = system(sd_test_tmp("rm -rf /tmp/sd_test_movie && SNAPDISK=${SD_BIN:-bin/snapdisk} bash figures/movie/frames.sh disk /tmp/sd_test_m.h5 /tmp/sd_test_movie > /tmp/sd_test_movie.mk"));
    ck_assert_int_eq(WEXITSTATUS(st), 0);
    FILE *f = popen(sd_test_tmp("awk -F'\t' '$2 == \"shapes_cycle1\" {s++} $2 == \"snaps_cycle1\" {n++} $1 != NR - 1 {bad++} "
                                "END {print s + 0, n + 0, bad + 0}' /tmp/sd_test_movie/frames.tsv"), "r");
    int ns = -1, nf = -1, bad = -1;
    ck_assert(f && fscanf(f, "%d %d %d", &ns, &nf, &bad) == 3);
    pclose(f);
    f = popen(sd_test_tmp("h5ls /tmp/sd_test_m.h5/snaps_cycle1 | awk '$1 == \"t\" {gsub(/[{}]/, \"\", $3); print $3}'"), "r");
    int saved = -1;
    ck_assert(f && fscanf(f, "%d", &saved) == 1);
    pclose(f);
    printf("MEASURED: movie frames of a tiny swim cycle: %d alpha steps + %d snap frames (saved: %d)\n", ns, nf, saved);
    ck_assert_int_eq(ns, 61);
    ck_assert_int_eq(nf, saved);
    ck_assert_int_eq(bad, 0);
    st = system(sd_test_tmp("make -s -f /tmp/sd_test_movie.mk /tmp/sd_test_movie/f0000.png /tmp/sd_test_movie/f0001.png && "
                            "ffmpeg -loglevel error -y -framerate 25 -i /tmp/sd_test_movie/f%04d.png -c:v libx264 -pix_fmt yuv420p /tmp/sd_test_movie/m.mp4"));
    ck_assert_int_eq(WEXITSTATUS(st), 0);
    f = popen(sd_test_tmp("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 /tmp/sd_test_movie/m.mp4"), "r");
    int nread = -1;
    ck_assert(f && fscanf(f, "%d", &nread) == 1);
    pclose(f);
    ck_assert_int_eq(nread, 2);
    ck_assert_int_eq(system(sd_test_tmp("rm -rf /tmp/sd_test_movie /tmp/sd_test_movie.mk /tmp/sd_test_m.h5")), 0);
}
END_TEST

START_TEST(test_render_cli_errors)
{
    char log[4096];
    /* not an HDF5 file; an HDF5 file without a mesh; a point out of range: message, exit 1, no output */
    FILE *f = fopen(sd_test_tmp("/tmp/sd_test_noth5.h5"), "w");
    fputs("plain text\n", f);
    fclose(f);
    remove(sd_test_tmp("/tmp/sd_test_r.png"));
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_noth5.h5 -o /tmp/sd_test_r.png"), log, sizeof log), 1);
    ck_assert_msg(strstr(log, "not a readable HDF5 file") != NULL, "%s", log);
    ck_assert(access(sd_test_tmp("/tmp/sd_test_r.png"), F_OK) != 0);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("run tests/scenes/sweep_small.cfg -o /tmp/sd_test_rsweep.h5 --quiet"), log, sizeof log), 0);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --group sweep_e_up --point 100000"), log, sizeof log), 1);
    ck_assert_msg(strstr(log, "out of range") != NULL, "%s", log);
    ck_assert(access(sd_test_tmp("/tmp/sd_test_r.png"), F_OK) != 0);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --size 0x5"), log, sizeof log), 1);
    ck_assert_int_eq(sd_test_run(sd_test_tmp("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --elev abc"), log, sizeof log), 2);
    /* a good render of the last shape */
    ck_assert_msg(sd_test_run(sd_test_tmp("render /tmp/sd_test_rsweep.h5 -o /tmp/sd_test_r.png --group sweep_e_up --size 120x90"), log, sizeof log) == 0, "%s", log);
    ck_assert(access(sd_test_tmp("/tmp/sd_test_r.png"), F_OK) == 0);
    remove(sd_test_tmp("/tmp/sd_test_r.png")); remove(sd_test_tmp("/tmp/sd_test_rsweep.h5")); remove(sd_test_tmp("/tmp/sd_test_noth5.h5"));
}
END_TEST

Suite *suite_render(void)
{
    Suite *s = suite_create("render");
    TCase *tc = tcase_create("render");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_render_triangle);
    tcase_add_test(tc, test_render_cli_errors);
    tcase_add_test(tc, test_render_reference);
    tcase_add_test(tc, test_render_views);
    tcase_add_test(tc, test_render_movie_frames);
    suite_add_tcase(s, tc);
    return s;
}
