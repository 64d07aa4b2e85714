/* The "beads9" task (fig 13): one cycle of the 9-bead swimmer, z_CoM(t), the displacement of each
 * phase and per cycle, for the scene's mobility and the other one, and the convergence of the
 * integration (the same cycle with half and a quarter of the steps). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "beads.h"
#include "tasks.h"

/* the three states (relative positions, 9 beads x 3) for renders: rows 1, 2, 3; and the lab-frame
 * positions at every step of the cycle (the shape plus the swimmer's translation along z, which
 * follows from the centre of mass z[k]), for movies */
static int write_states(sd_h5 *h, double dz, int K, const double *z)
{
    double x[3 * 27];
    for (int k = 0; k < 3; k++) sd_bead9_shape(dz, (double)k, x + 27 * k);
    if (sd_h5_array2(h, "beads9/states", x, 3, 27, "R",
                     "relative bead positions of states 1 (flat), 2 (five inner beads raised by dz) and 3 (the centre raised by a further dz); "
                     "bead 0 the centre, 1-4 at R/2, 5-8 the frame at R"))
        return 1;
    const int n = 3 * K + 1;
    double *pos = malloc(sizeof(double) * 27 * n);
    if (!pos) return 1;
    for (int k = 0; k < n; k++) {
        double *q = pos + 27 * k, mz = 0;
        sd_bead9_shape(dz, (double)k / K, q);
        for (int i = 0; i < 9; i++) mz += q[3 * i + 2] / 9;
        for (int i = 0; i < 9; i++) q[3 * i + 2] += z[k] - mz;
    }
    int rc = sd_h5_array2(h, "beads9/positions", pos, (size_t)n, 27, "R", "lab-frame bead positions at every step of the cycle");
    free(pos);
    return rc;
}

sd_status sd_task_beads9(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen)
{
    const sd_params *p = &s->p;
    const int K = p->b9_steps, n = 3 * K + 1;
    sd_stokes st = {p->b9_a, 1.0, p->mobility ? SD_MOB_PAPER : SD_MOB_RPY, 1};
    double *z = malloc(sizeof(double) * n), *t = malloc(sizeof(double) * n), dph[3], net;
    int rc = 0;
    if (!z || !t) { free(z); free(t); snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    sd_progress_stage(pr, "9-bead swimmer", 4);
    if (sd_bead9_cycle(&st, p->b9_dz, K, z, dph, &net, err, errlen)) { rc = 1; goto done; }
    sd_progress_step(pr, "cycle");
    for (int k = 0; k < n; k++) t[k] = (double)k / (3 * K);
    /* convergence: the same cycle with K/2 and K/4 steps (midpoint rule: second order) */
    double n2 = NAN, n4 = NAN, order = NAN;
    if (K >= 4) {
        if (sd_bead9_cycle(&st, p->b9_dz, K / 2, NULL, NULL, &n2, err, errlen) || sd_bead9_cycle(&st, p->b9_dz, K / 4, NULL, NULL, &n4, err, errlen)) {
            rc = 1;
            goto done;
        }
        order = log(fabs((n4 - n2) / (n2 - net))) / log(2.0);
    }
    sd_progress_step(pr, "convergence");
    /* the other mobility, for model choice 13 (docs/model-choices.md) */
    sd_stokes so = st;
    so.kind = st.kind == SD_MOB_RPY ? SD_MOB_PAPER : SD_MOB_RPY;
    double net_other;
    if (sd_bead9_cycle(&so, p->b9_dz, K, NULL, NULL, &net_other, err, errlen)) { rc = 1; goto done; }
    sd_progress_step(pr, "other mobility");
    if (sd_h5_series(h, "beads9/t_over_Tsw", t, n, "T_sw", "time in the cycle") ||
        sd_h5_series(h, "beads9/z_com", z, n, "R", "z of the centre of mass (mean bead position), relative to the start") ||
        write_states(h, p->b9_dz, K, z)) {
        snprintf(err, errlen, "%s", sd_h5_error(h));
        rc = 1;
        goto done;
    }
    {
        const char *oname = so.kind == SD_MOB_RPY ? "dz_com_per_cycle_rpy" : "dz_com_per_cycle_paper";
        struct { const char *n; double v; const char *u, *d; } R[] = {
            {"dz_com_per_cycle", net, "R", "net displacement per cycle with the scene's mobility (negative = towards -z)"},
            {"dz_com_phase_12", dph[0], "R", "displacement in phase 1->2 (five inner beads rise)"},
            {"dz_com_phase_23", dph[1], "R", "displacement in phase 2->3 (the centre rises further)"},
            {"dz_com_phase_31", dph[2], "R", "displacement in phase 3->1 (back to flat)"},
            {oname, net_other, "R", "net displacement per cycle with the other mobility"},
            {"dz_com_half_steps", n2, "R", "the same with half the steps"},
            {"convergence_order", order, "1", "observed order of the integration from steps/4, steps/2, steps"},
        };
        for (size_t q = 0; q < sizeof R / sizeof R[0] && !rc; q++)
            if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) rc = 1;
        if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
    }
    sd_progress_step(pr, "written");
done:
    free(z); free(t);
    return rc ? SD_ERROR : SD_OK;
}
