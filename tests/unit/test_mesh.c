/* mesh: counts, topology and triangle quality of the disk triangulation. */
#include "tests.h"
#include "mesh.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

START_TEST(test_mesh_topology)
{
    const int nbs[] = {6, 7, 13, 40, 120, 240};
    for (size_t k = 0; k < sizeof nbs / sizeof *nbs; k++) {
        char err[256];
        sd_mesh *m;
        ck_assert_msg(sd_mesh_disk(&m, nbs[k], 0.5, err, sizeof err) == 0, "n_B=%d: %s", nbs[k], err);
        int nb = 0;
        for (int i = 0; i < m->nv; i++) nb += m->boundary[i];
        ck_assert_int_eq(nb, nbs[k]);
        ck_assert_int_eq(sd_mesh_euler(m), 1);
        /* every interior edge has two triangles, every rim edge one, and there are n_B rim edges */
        int rim = 0;
        for (int e = 0; e < m->ne; e++) rim += m->edge_tri[2 * e + 1] < 0;
        ck_assert_int_eq(rim, nbs[k]);
        double amin = sd_mesh_min_angle(m) * 180.0 / M_PI;
        ck_assert_msg(amin > 25.0, "n_B=%d: smallest angle %.2f deg", nbs[k], amin);
        /* rim vertices on the unit circle; a ring on R_in exists */
        int on_rin = 0;
        for (int i = 0; i < m->nv; i++) {
            double r = hypot(m->x0[3 * i], m->x0[3 * i + 1]);
            if (m->boundary[i]) ck_assert_double_eq_tol(r, 1.0, 1e-14);
            on_rin += fabs(r - 0.5) < 1e-14;
        }
        ck_assert_int_gt(on_rin, 2);
        if (nbs[k] == 120) printf("MEASURED: mesh n_B=120: %d vertices, %d edges, %d triangles, min angle %.1f deg\n", m->nv, m->ne, m->nt, amin);
        sd_mesh_free(m);
    }
}
END_TEST

START_TEST(test_mesh_too_coarse)
{
    char err[256] = "";
    sd_mesh *m = (sd_mesh *)1;
    ck_assert_int_ne(sd_mesh_disk(&m, 5, 0.5, err, sizeof err), 0);
    ck_assert_ptr_null(m);
    ck_assert_msg(strstr(err, "too coarse") != NULL, "message: %s", err);
    ck_assert_int_ne(sd_mesh_disk(&m, 40, 1.2, err, sizeof err), 0);
}
END_TEST

Suite *suite_mesh(void)
{
    Suite *s = suite_create("mesh");
    TCase *tc = tcase_create("mesh");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_mesh_topology);
    tcase_add_test(tc, test_mesh_too_coarse);
    suite_add_tcase(s, tc);
    return s;
}
