/* swim_shared: what the swim protocols and the flow task share. See swim_shared.h. */
#include "swim_shared.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"
#include "relax.h"

int sd_swim_setup(const sd_params *p, int nthreads, sd_mesh **m, sd_model **md, sd_swimmer **sw, sd_stokes *st, char *err, size_t errlen)
{
    *m = NULL; *md = NULL; *sw = NULL;
    if (sd_mesh_disk(m, p->n_B, p->R_in, err, errlen)) return 1;
    sd_stokes s = {p->a_over_l0 * (*m)->l0, 1.0, p->mobility ? SD_MOB_PAPER : SD_MOB_RPY, nthreads};
    *st = s;
    return sd_swim_model(p, *m, st, md, sw, err, errlen);
}

int sd_swim_model(const sd_params *p, const sd_mesh *m, const sd_stokes *st, sd_model **md, sd_swimmer **sw, char *err, size_t errlen)
{
    *md = NULL; *sw = NULL;
    *md = sd_model_create(m, p->k_ratio, p->gamma_FvK, p->kappa_from_in);
    if (!*md || sd_model_frame(*md, p->frame_slope, p->attraction, p->lj_epsilon, p->lj_sigma, p->R_c, p->lj_weight_star)) {
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    (*md)->swell = p->swell_mode ? SD_SWELL_HOMOGENEOUS : SD_SWELL_INNER_OUTER;
    *sw = sd_swimmer_create(*md, st, err, errlen);
    if (*sw) sd_swimmer_set_bdf_hold(*sw, p->bdf_hold);
    return *sw == NULL;
}

/* an observer that sees the time since the start of the snap, across several relaxations */
typedef struct { sd_relax_observer obs; void *ctx; double t0; } obs_offset;
static void offset_obs(void *ctx, const sd_swimmer *sw, double t, const double *vrel, const double *U)
{
    obs_offset *o = ctx;
    o->obs(o->ctx, sw, o->t0 + t, vrel, U);
}

sd_status sd_qs_step(sd_swimmer *sw, sd_model *md, const sd_params *p, const double *xprev, double *xnew, sd_relax_dyn_info *inf,
               int *nsnap, sd_relax_observer obs, void *ctx, char *err, size_t errlen)
{
    const int n3 = 3 * md->mesh->nv;
    memset(inf, 0, sizeof *inf);
    memcpy(xnew, sd_swimmer_shape(sw), sizeof(double) * n3);
    sd_relax_info ri;
    if (sd_relax(md, xnew, md->fixed, p->grad_tol, p->max_iter, &ri) == SD_ERROR) {
        snprintf(err, errlen, "minimisation failed (energy not finite)");
        return SD_ERROR;
    }
    if (ri.gnorm >= p->grad_tol) { inf->unconverged++; inf->worst_g = fmax(inf->worst_g, ri.gnorm); }
    double jump = 0;
    for (int k = 0; k < n3; k++) jump = fmax(jump, fabs(xnew[k] - xprev[k]));
    if (jump > p->snap_jump) {
        /* a snap: the path matters, integrate it. Near the unstable state it leaves, the forces can
         * be below force_tol before the snap has begun (they grow from the kick); the dynamics is
         * then continued with a tolerance ten times smaller (at most four times, 20000 steps each),
         * as long as the disk is still nearer its start than the minimised shape and still
         * approaching the latter (else it settled in another state), so the snap is integrated and
         * not bridged by a straight line. */
        (*nsnap)++;
        obs_offset oo = {obs, ctx, 0.0};
        double tol = p->force_tol, dprev = INFINITY;
        for (int round = 0; round < (p->snap_arrive ? 5 : 1); round++, tol *= 0.1) {
            sd_relax_dyn_info r1;
            /* the extra rounds get a budget of steps; running out of it ends the refinement, not the run */
            long budget = round == 0 ? p->max_steps : (p->max_steps < 20000 ? p->max_steps : 20000);
            sd_status r = sd_swimmer_relax_observed(sw, SD_INT_RKF45, p->dt, p->rk_tol, tol, budget, &r1, obs ? offset_obs : NULL, &oo, err, errlen);
            inf->t += r1.t; inf->steps += r1.steps; inf->products += r1.products;
            if (r) {
                if (round == 0 || r != SD_NOT_CONVERGED) return r;
                err[0] = 0;
                break;
            }
            inf->force_sum = r1.force_sum;
            oo.t0 += r1.t;
            double dist = 0;
            for (int k = 0; k < n3; k++) dist = fmax(dist, fabs(xnew[k] - sd_swimmer_shape(sw)[k]));
            /* arrived; or settled elsewhere (a stable state the minimiser had jumped over) */
            if (dist < 0.5 * jump || dist > 0.9 * dprev) break;
            dprev = dist;
        }
        memcpy(xnew, sd_swimmer_shape(sw), sizeof(double) * n3);
        if (sd_relax(md, xnew, md->fixed, p->grad_tol, p->max_iter, &ri) == SD_ERROR) {
            snprintf(err, errlen, "minimisation after the snap failed");
            return SD_ERROR;
        }
        if (ri.gnorm >= p->grad_tol) { inf->unconverged++; inf->worst_g = fmax(inf->worst_g, ri.gnorm); }
        double rest = 0;
        for (int k = 0; k < n3; k++) rest = fmax(rest, fabs(xnew[k] - sd_swimmer_shape(sw)[k]));
        /* a minimiser can leap over a small barrier that the dynamics does not cross: then the
         * dynamics is right, and the disk stays where it settled */
        if (p->snap_arrive && rest > p->snap_jump) {
            memcpy(xnew, sd_swimmer_shape(sw), sizeof(double) * n3);
            return SD_OK;
        }
        return sd_swimmer_shape_step(sw, xnew, 1 + (int)(rest / (0.2 * md->mesh->l0)), err, errlen);
    }
    /* the kick is undone along the way: the path runs from the previous equilibrium */
    memcpy(sd_swimmer_shape(sw), xprev, sizeof(double) * n3);
    return sd_swimmer_shape_step(sw, xnew, 1 + (int)(jump / (0.2 * md->mesh->l0)), err, errlen);
}

void sd_swim_snap_obs(void *ctx, const sd_swimmer *sw, double t, const double *vrel, const double *U)
{
    sd_swim_snaprec *r = ctx;
    if (t < r->next) return;
    if (r->n == r->cap) { r->full = 1; return; }
    while (r->next <= t) r->next += r->dt;
    double c[3];
    sd_swimmer_positions(sw, r->x + (size_t)r->n * r->n3);
    sd_swimmer_com(sw, c);
    r->t[r->n] = t; r->al[r->n] = r->alpha; r->st[r->n] = r->step;
    r->dz[r->n] = sd_swimmer_height(sw); r->zc[r->n] = c[2] - r->z0;
    r->n++;
}

/* Per-vertex fields of a shape (for the movies and ParaView): the mean relative strain of the
 * springs at each vertex (|x_a - x_b| / l_e - 1 at the current rest lengths), the magnitude of the
 * elastic-plus-attraction force -dE/dx_i on the co-moving shape (the frame's held coordinates
 * included), and the attraction energy w_i v_pot(z_i) of each vertex. g: 3 nv scratch. */
void sd_swim_vertex_fields(const sd_model *md, const double *xr, double *g, double *strain, double *force, double *eatt)
{
    const sd_mesh *m = md->mesh;
    int *cnt = calloc((size_t)m->nv, sizeof(int));
    for (int i = 0; i < m->nv; i++) strain[i] = 0;
    for (int e = 0; e < m->ne; e++) {
        int a = m->edge[2 * e], b = m->edge[2 * e + 1];
        double d2 = 0;
        for (int c = 0; c < 3; c++) d2 += (xr[3 * a + c] - xr[3 * b + c]) * (xr[3 * a + c] - xr[3 * b + c]);
        double eps = sqrt(d2) / md->rest[e] - 1;
        strain[a] += eps; strain[b] += eps;
        if (cnt) { cnt[a]++; cnt[b]++; }
    }
    for (int i = 0; i < m->nv; i++) strain[i] /= cnt && cnt[i] ? cnt[i] : 1;
    free(cnt);
    sd_model_energy(md, xr, g, NULL);
    for (int i = 0; i < m->nv; i++) {
        force[i] = sqrt(g[3 * i] * g[3 * i] + g[3 * i + 1] * g[3 * i + 1] + g[3 * i + 2] * g[3 * i + 2]);
        eatt[i] = md->w_att && md->w_att[i] > 0 && md->lj_eps != 0.0 ? md->w_att[i] * sd_lj(xr[3 * i + 2], md->lj_eps, md->lj_sigma, NULL, NULL) : 0.0;
    }
}

/* The recorded shapes of the first cycle, their vertex fields and their displacements from the
 * flat mesh. Returns 0 or non-zero (the HDF5 error in sd_h5_error). */
int sd_swim_write_shapes(sd_h5 *h, const sd_mesh *m, double *pos, const double *fld, int ns, const double *alpha, const double *t)
{
    const size_t nv = (size_t)m->nv, n3 = 3 * nv, rows = (size_t)ns;
    double *f = malloc(sizeof(double) * rows * nv);
    if (!f) return 1;
    static const char *const nm[3] = {"shapes_cycle1/strain", "shapes_cycle1/force", "shapes_cycle1/attraction_energy"};
    static const char *const un[3] = {"1", "k_out R", "k_out R^2"};
    static const char *const ds[3] = {
        "mean relative strain |x_a - x_b| / l_e - 1 of the springs at each vertex (l_e: rest length at this alpha)",
        "|dE/dx_i|: the elastic plus attraction force on each vertex (held rim coordinates included)",
        "w_i v_pot(z_i): each vertex's share of the attraction energy"};
    int rc = sd_h5_array2(h, "shapes_cycle1/positions", pos, rows, n3, "R", "lab-frame bead positions at every point of the first cycle") ||
             sd_h5_series(h, "shapes_cycle1/alpha", alpha, rows, "1", "swelling factor of each row of positions") ||
             sd_h5_series(h, "shapes_cycle1/t_over_Tsw", t, rows, "T_sw", "swelling time of each row");
    for (int q = 0; q < 3 && !rc; q++) {
        for (size_t r = 0; r < rows; r++) memcpy(f + r * nv, fld + r * n3 + (size_t)q * nv, sizeof(double) * nv);
        rc = sd_h5_array2(h, nm[q], f, rows, nv, un[q], ds[q]);
    }
    free(f);
    /* the displacement from the flat reference, for ParaView's warp filters */
    for (size_t r = 0; !rc && r < rows; r++)
        for (size_t i = 0; i < n3; i++) pos[r * n3 + i] -= m->x0[i];
    if (!rc) rc = sd_h5_array2(h, "shapes_cycle1/displacement", pos, rows, n3, "R", "positions minus the flat reference mesh/x0 (interleaved x, y, z per vertex)");
    return rc;
}

double sd_swim_step_alpha(const sd_params *p, int k)
{
    const int per = 2 * p->swim_steps, ph = k % per;
    const double frac = (double)(ph <= p->swim_steps ? ph : per - ph) / p->swim_steps;
    return 1.0 + (p->swim_alpha_max - 1.0) * frac;
}

int sd_swim_write_series(sd_h5 *h, int ncol, const char *const *name, const char *const *unit, const char *const *desc, double *const *col,
                         size_t rows, int cycles, const double *dz, const char *xname, const double *x, const char *xunit, const char *xdesc)
{
    char path[96];
    for (int k = 0; k < ncol; k++) {
        snprintf(path, sizeof path, "swim/%s", name[k]);
        if (sd_h5_series(h, path, col[k], rows, unit[k], desc[k])) return 1;
    }
    double *ci = malloc(sizeof(double) * (size_t)cycles);
    if (!ci) return 1;
    for (int k = 0; k < cycles; k++) ci[k] = k + 1;
    snprintf(path, sizeof path, "cycles/%s", xname);
    int rc = sd_h5_series(h, "cycles/cycle", ci, (size_t)cycles, "1", "cycle number") ||
             sd_h5_series(h, "cycles/dz_com", dz, (size_t)cycles, "R", "net displacement of the centre of mass in this cycle") ||
             sd_h5_series(h, path, x, (size_t)cycles, xunit, xdesc);
    free(ci);
    return rc;
}

sd_status sd_swim_cycles(const sd_params *p, sd_swimmer *sw, sd_progress *pr, const sd_cycler *C, double *cyc, double *xc, sd_cycles_info *I, char *err,
                   size_t errlen)
{
    const int n3 = C->n3;
    double *xstart = I->xstart ? I->xstart : malloc(sizeof(double) * (size_t)n3);
    if (!xstart) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    const int cy0 = I->resume ? I->cycle : 0;
    if (!I->resume) {
        I->integrated = 0;
        I->periodic = -1;
        I->ret_first = I->ret_periodic = I->ret_last = NAN;
    }
    sd_status rc = SD_OK;
    for (int cy = cy0; cy < p->cycles && !rc; cy++) {
        /* (a resumed cycle: its start is restored, and the protocol goes on where it was) */
        const int resumed = I->resume && cy == cy0;
        I->resume = 0;
        I->cycle = cy;
        if (!resumed) {
            const int n0 = *C->n;
            I->cstart[cy] = cy == 0 && C->first_row_in_cycle ? -1 : n0 - 1;
            I->z0 = n0 > 0 ? C->col[C->z_col][n0 - 1] : 0.0;
            if (I->periodic >= 0 && p->periodic) {
                /* the periodic stroke again: its rows, shifted by whole cycles and translated by its net */
                const int pc = I->periodic, r0 = I->cstart[pc] + 1, r1 = I->cstart[pc + 1];
                if (sd_columns_reserve(C->col, C->ncol, n0 + (r1 - r0 + 1), C->cap, 1024)) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; break; }
                for (int r = r0; r <= r1; r++) {
                    const int q = *C->n + (r - r0);
                    for (int k = 0; k < C->ncol; k++) C->col[k][q] = C->col[k][r];
                    C->col[C->t_col][q] += cy - pc;
                    if (C->time_col >= 0) C->col[C->time_col][q] += (cy - pc) * C->period;
                    C->col[C->z_col][q] += (cy - pc) * cyc[pc];
                }
                *C->n += r1 - r0 + 1;
                const double dZ[3] = {0.0, 0.0, cyc[pc]};
                sd_swimmer_translate(sw, dZ);
                cyc[cy] = cyc[pc];
                xc[cy] = xc[pc];
                for (int g = 0; g < C->repeat_steps; g++) sd_progress_step(pr, "periodic: the stroke repeated");
                continue;
            }
            memcpy(xstart, sd_swimmer_shape(sw), sizeof(double) * (size_t)n3);
        }
        if ((rc = C->integrate(C->s, cy, &xc[cy], err, errlen))) break;
        I->integrated++;
        cyc[cy] = C->col[C->z_col][*C->n - 1] - I->z0;
        const double *xe = sd_swimmer_shape(sw);
        double re = 0;
        for (int k = 0; k < n3; k++) re = fmax(re, fabs(xe[k] - xstart[k]));
        I->ret_last = re;
        if (cy == 0) I->ret_first = re;
        if (I->periodic < 0 && re < 1e-7) { I->periodic = cy; I->ret_periodic = re; }
    }
    I->cstart[p->cycles] = *C->n - 1;
    if (xstart != I->xstart) free(xstart);
    return rc;
}
