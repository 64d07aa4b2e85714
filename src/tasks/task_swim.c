/* The "swim" task (fig 10): swelling cycles of the framed disk in a viscous fluid, by the protocol
 * swim.integrator names (the table at the end: the stepped protocols of this file, and the
 * continuation, dynamic, brownian and kramers protocols of swim_cont.h). The driver makes the
 * swimmer and the snap-frame recorder and writes what every protocol shares.
 *
 * The stepped protocols step alpha from 1 to alpha_max and back in swim.steps steps each way. The
 * swelling clock advances T_sw/(2 steps) per step; within a step the disk relaxes by Stokesian
 * dynamics until sum_i |f_i| < force_tol, and the hydrodynamic time this takes is recorded apart
 * (tau_h = its sum over a cycle), since the paper assumes tau_h << T_sw (model choice 12 of
 * docs/model-choices.md). Their snap protocol is explicit (choice 16): a zero-mean random kick of
 * size relax.delta_max before every alpha step (or only the first), so where the snap happens
 * depends on the kick size and on force_tol, and both are recorded.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
#include "mesh.h"
#include "relax.h"
#include "swim.h"
#include "swim_cont.h"
#include "swim_shared.h"
#include "tasks.h"
#include "progress.h"

enum { S_T, S_ALPHA, S_ZCOM, S_DZ, S_TAU, S_STEPS, S_FSUM, S_NCOL };
static const char *const s_name[S_NCOL] = {"t_over_Tsw", "alpha", "z_com", "dz", "tau_h_step", "steps", "force_sum"};
static const char *const s_unit[S_NCOL] = {"T_sw", "1", "R", "R", "eta R / k_out", "1", "k_out R"};
static const char *const s_desc[S_NCOL] = {
    "swelling time at the end of the alpha step (quasi-static clock)",
    "swelling factor",
    "z of the centre of mass (mean bead position), relative to the start",
    "shape height max z - min z",
    "hydrodynamic relaxation time of this alpha step",
    "integrator steps of this alpha step",
    "sum_i |f_i| over the free beads at the end of the step"};

/* What both protocols write: the first cycle's snap frames, the mesh, and (swim.permeability) the
 * permeability of the bead surface against mesh refinement. Returns 0 or non-zero (the HDF5 error
 * in sd_h5_error). */
static int write_common(sd_h5 *h, const sd_params *p, const sd_mesh *m, const sd_stokes *st, const sd_swim_snaprec *rec, int nthreads)
{
    int rc = 0;
    const int n3 = 3 * m->nv;
    if (!rc && rec->x && rec->n > 0) {
        if (sd_h5_array2(h, "snaps_cycle1/positions", rec->x, (size_t)rec->n, (size_t)n3, "R",
                         "lab-frame bead positions within the first cycle's integrated snaps, every swim.snap_frame_dt") ||
            sd_h5_series(h, "snaps_cycle1/t", rec->t, (size_t)rec->n, "eta R / k_out", "hydrodynamic time since the start of this snap") ||
            sd_h5_series(h, "snaps_cycle1/step", rec->st, (size_t)rec->n, "1", "the alpha step (row of swim/ and shapes_cycle1/) this snap belongs to") ||
            sd_h5_series(h, "snaps_cycle1/alpha", rec->al, (size_t)rec->n, "1", "swelling factor during this snap") ||
            sd_h5_series(h, "snaps_cycle1/dz", rec->dz, (size_t)rec->n, "R", "shape height max z - min z") ||
            sd_h5_series(h, "snaps_cycle1/z_com", rec->zc, (size_t)rec->n, "R", "z of the centre of mass relative to the start") ||
            sd_h5_attr_int(h, "snaps_cycle1", "truncated", rec->full))
            rc = 1;
    }
    if (!rc) sd_h5_array2(h, "mesh/x0", m->x0, (size_t)m->nv, 3, "R", "flat reference positions");
    if (!rc) sd_h5_iarray2(h, "mesh/triangles", m->tri, (size_t)m->nt, 3, "vertex indices");
    /* swim.permeability: the permeability of the bead surface (eq. jS) against mesh refinement, this
     * scene's a/l0 (the same for every run of a scene, so only fig 10's own run asks for it) */
    if (!p->permeability) return rc;
    const int pnb[5] = {40, 60, 80, 100, 120};
    double pv[5], pn[5];
    for (int q = 0; q < 5 && !rc; q++) {
        sd_mesh *mq;
        char e3[256];
        pn[q] = pnb[q];
        pv[q] = NAN;
        if (sd_mesh_disk(&mq, pnb[q], p->R_in, e3, sizeof e3)) continue;
        sd_stokes sq = {p->a_over_l0 * mq->l0, 1.0, st->kind, nthreads};
        pv[q] = sd_permeability(mq, &sq);
        sd_mesh_free(mq);
        char nm[64], ds[160];
        snprintf(nm, sizeof nm, "permeability_nB%d", pnb[q]);
        snprintf(ds, sizeof ds, "|j_S/j_P| of the flat bead disk translating broadside, n_B = %d, a = %g l0", pnb[q], p->a_over_l0);
        if (isfinite(pv[q]) && sd_h5_result(h, nm, pv[q], "1", ds)) rc = 1;
    }
    if (!rc && (sd_h5_series(h, "permeability/n_B", pn, 5, "1", "boundary vertices") ||
                sd_h5_series(h, "permeability/ratio", pv, 5, "1", "|j_S/j_P|, broadside translation")))
        rc = 1;
    return rc;
}

/* what the stepped protocols' results need */
typedef struct {
    double *const *col;   /* the swim/ columns, N rows */
    const double *cyc, *tauc;
    int N, per, nsnap;
    long products, steps, unconv;
    double worst_g, bead_radius;
} stepped_out;

/* The stepped protocols' results. Returns 0, or non-zero. */
static int write_stepped_results(sd_h5 *h, const sd_params *p, const stepped_out *o)
{
    double later = 0;
    for (int c = 1; c < p->cycles; c++) later += o->cyc[c] / (p->cycles - 1);
    double tau = 0;
    for (int c = 0; c < p->cycles; c++) tau += o->tauc[c] / p->cycles;
    double zmax1 = -INFINITY, dzmax = 0;
    for (int k = 0; k <= o->per; k++) { zmax1 = fmax(zmax1, o->col[S_ZCOM][k]); dzmax = fmax(dzmax, o->col[S_DZ][k]); }
    /* where the first cycle snaps: the first step whose height exceeds 20 times the kicks' (and 1e-3 R) */
    double a_snap = NAN;
    for (int k = 1; k <= p->swim_steps; k++)
        if (o->col[S_DZ][k] > fmax(1e-3, 20 * p->delta_max)) { a_snap = o->col[S_ALPHA][k]; break; }
    struct { const char *n; double v; const char *u, *d; } R[] = {
        {"dz_com_per_cycle", p->cycles > 1 ? later : o->cyc[0], "R", "net displacement per cycle (mean of cycles 2..N; cycle 1 if only one), negative = towards -z"},
        {"dz_com_cycle1", o->cyc[0], "R", "net displacement in the first cycle"},
        {"dz_com_all_cycles", o->col[S_ZCOM][o->N - 1], "R", "net displacement after all swim.cycles cycles"},
        {"tau_h", tau, "eta R / k_out", "hydrodynamic relaxation time per cycle (sum over its alpha steps), mean over cycles"},
        {"z_com_max_cycle1", zmax1, "R", "largest z_com in the first cycle (after the snap)"},
        {"dz_max", dzmax, "R", "largest shape height in the first cycle"},
        {"alpha_snap", a_snap, "1", "alpha of the first cycle's snap (first step with dz > max(1e-3, 20 delta_max))"},
        {"bead_radius", o->bead_radius, "R", "bead radius a"},
        {"snaps_integrated", (double)o->nsnap, "1", "quasistatic: alpha steps integrated dynamically as snaps"},
        {"mobility_products", (double)o->products, "1", "mobility products in the whole run"},
        {"integrator_steps", (double)o->steps, "1", "integrator steps in the whole run"},
        {"minimisations_unconverged", (double)o->unconv, "1", "quasistatic: minimisations that stopped above relax.grad_tol (rounding limit or max_iter)"},
        {"worst_grad_norm", o->worst_g, "k_out R", "quasistatic: the largest residual |grad E| of those (0: all converged)"},
    };
    for (size_t q = 0; q < sizeof R / sizeof R[0]; q++)
        if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) return 1;
    return 0;
}

/* Alpha step k of a stepped protocol, to alpha from aprev: the kick (every step with
 * swim.kick_every, else the first), then the quasi-static step (quasistatic, and the paper's), the
 * relaxation by Euler or RKF45, or (swim.T_sw > 0) the swelling driven over T_sw / (2 steps).
 * xprev, xnew: scratch shapes; the snap frames of the first cycle go to env->rec. Returns SD_OK, or
 * the step's failure (sd_qs_step's, sd_swimmer_relax's, sd_swimmer_drive's; message in e2). */
static sd_status stepped_step(const sd_swim_env *env, int k, double alpha, double aprev, gsl_rng *rng, double *xprev, double *xnew, int *nsnap,
                        const double *com0, sd_relax_dyn_info *inf, char *e2, size_t e2len)
{
    const sd_params *p = env->p;
    sd_model *md = env->md;
    sd_swimmer *sw = env->sw;
    sd_swim_snaprec *rec = env->rec;
    const int per = 2 * p->swim_steps, n3 = 3 * env->m->nv;
    const int qs = p->integrator == SD_SWIM_QUASISTATIC || p->integrator == SD_SWIM_CONTINUATION;
    if (p->T_sw <= 0) sd_model_set_alpha(md, alpha);
    if (qs && p->T_sw <= 0) memcpy(xprev, sd_swimmer_shape(sw), sizeof(double) * n3);
    if (p->kick_every || k == 0) sd_swimmer_kick(sw, p->delta_max, rng);
    sd_status r2;
    if (p->T_sw > 0) {
        /* driven: alpha ramps from the previous step's value to this one during T_sw / (2 steps) */
        r2 = k == 0 ? SD_OK : sd_swimmer_drive(sw, p->T_sw / per, aprev, alpha, p->dt, p->rk_tol, p->max_steps, inf, e2, e2len);
        if (k == 0) memset(inf, 0, sizeof *inf);
    } else {
        int record = rec && k <= per;
        if (record) { rec->next = 0; rec->step = k; rec->alpha = alpha; rec->z0 = com0[2]; }
        r2 = qs ? sd_qs_step(sw, md, p, xprev, xnew, inf, nsnap, record ? sd_swim_snap_obs : NULL, rec, e2, e2len)
                : sd_swimmer_relax(sw, p->integrator == SD_SWIM_RKF45 ? SD_INT_RKF45 : SD_INT_EULER, p->dt, p->rk_tol, p->force_tol, p->max_steps, inf,
                                   e2, e2len);
    }
    return r2;
}

/* The stepped protocols' output: the swim/ columns, cycles/, the first cycle's shapes (pos, fld)
 * and the results. Returns 0, or non-zero (sd_h5_error). */
static int write_stepped_output(sd_h5 *h, const sd_swim_env *env, const stepped_out *o, double *pos, const double *fld)
{
    const sd_params *p = env->p;
    int rc = sd_swim_write_series(h, S_NCOL, s_name, s_unit, s_desc, o->col, (size_t)o->N, p->cycles, o->cyc, "tau_h", o->tauc, "eta R / k_out",
                                  "hydrodynamic relaxation time of this cycle");
    if (!rc && sd_swim_write_shapes(h, env->m, pos, fld, o->per + 1, o->col[S_ALPHA], o->col[S_T])) rc = 1;
    if (!rc && write_stepped_results(h, p, o)) rc = 1;
    return rc;
}

/* The protocols that step alpha (euler, rkf45, quasistatic, and the paper's: quasistatic with the
 * continuation scene's keys): every alpha step of every cycle, the disk relaxed or its snap
 * integrated at that step; swim/, cycles/, shapes_cycle1/ and their results. Returns SD_OK, or the
 * failure's code (a step's; SD_ERROR) with a message. */
static sd_status run_stepped(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen)
{
    const sd_params *p = env->p;
    const sd_mesh *m = env->m;
    sd_model *md = env->md;
    sd_swimmer *sw = env->sw;
    sd_progress *pr = env->pr;
    sd_swim_snaprec *rec = env->rec;
    gsl_rng *rng = NULL;
    double *col[S_NCOL] = {0}, *pos = NULL, *cyc = NULL, *tauc = NULL, *fld = NULL, *gsc = NULL;
    sd_status rc = SD_OK;
    rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, (unsigned long)p->seed);
    const int per = 2 * p->swim_steps, N = p->cycles * per + 1, n3 = 3 * m->nv;
    for (int c = 0; c < S_NCOL; c++) col[c] = calloc((size_t)N, sizeof(double));
    pos = malloc(sizeof(double) * (size_t)(per + 1) * n3); /* the first cycle's shapes */
    fld = malloc(sizeof(double) * (size_t)(per + 1) * n3);  /* and their strain, force, attraction energy: nv each per row */
    gsc = malloc(sizeof(double) * n3);
    cyc = calloc((size_t)p->cycles, sizeof(double));
    tauc = calloc((size_t)p->cycles, sizeof(double));
    for (int c = 0; c < S_NCOL; c++) if (!col[c]) rc = SD_ERROR;
    if (rc || !pos || !fld || !gsc || !cyc || !tauc || !rng) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    double com0[3];
    sd_swimmer_com(sw, com0);
    double *xprev = malloc(sizeof(double) * n3), *xnew = malloc(sizeof(double) * n3);
    int nsnap = 0;
    if (!xprev || !xnew) { free(xprev); free(xnew); snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    long total_products = 0, total_steps = 0, n_unconv = 0;
    double worst_g = 0;
    /* checkpoints (tag "swim", after an alpha step when one is due): everything the next step and the
     * output depend on, so that a resumed run writes the uninterrupted run's dataset */
    double Zc[3];
    struct swim_ck { long k, products, steps, unconv, nsnap, rec_n, rec_full; double worst_g; } ckc = {0};
    /* (and the rigid translation's iterative state, stokes.h: from 2048 unknowns on) */
    int rt_flags[2] = {0, 0};
    double *rt_xf = calloc((size_t)n3 * 4, sizeof(double)), *rt_w = rt_xf ? rt_xf + n3 : NULL;
    if (!rt_xf) { free(xprev); free(xnew); snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    enum { NCK = S_NCOL + 16 };
    sd_ckpt_part ck[NCK];
    int nck = 0;
    ck[nck++] = (sd_ckpt_part){xprev, sizeof(double) * n3}; /* the shape (xprev is free between steps) */
    ck[nck++] = (sd_ckpt_part){Zc, sizeof Zc};
    ck[nck++] = (sd_ckpt_part){gsl_rng_state(rng), gsl_rng_size(rng)};
    ck[nck++] = (sd_ckpt_part){&ckc, sizeof ckc};
    for (int c = 0; c < S_NCOL; c++) ck[nck++] = (sd_ckpt_part){col[c], sizeof(double) * (size_t)N};
    ck[nck++] = (sd_ckpt_part){pos, sizeof(double) * (size_t)(per + 1) * n3};
    ck[nck++] = (sd_ckpt_part){fld, sizeof(double) * (size_t)(per + 1) * n3};
    ck[nck++] = (sd_ckpt_part){tauc, sizeof(double) * (size_t)p->cycles};
    ck[nck++] = (sd_ckpt_part){rt_flags, sizeof rt_flags};
    ck[nck++] = (sd_ckpt_part){rt_xf, sizeof(double) * n3};
    ck[nck++] = (sd_ckpt_part){rt_w, sizeof(double) * 3 * n3};
    if (rec) {
        ck[nck++] = (sd_ckpt_part){rec->x, sizeof(double) * (size_t)rec->cap * n3};
        double *rf[5] = {rec->t, rec->al, rec->st, rec->dz, rec->zc};
        for (int q = 0; q < 5; q++) ck[nck++] = (sd_ckpt_part){rf[q], sizeof(double) * (size_t)rec->cap};
    }
    int k0 = 0;
    if (sd_ckpt_resuming() && sd_ckpt_load("swim", ck, nck) > 0) {
        sd_swimmer_set_state(sw, xprev, Zc);
        k0 = (int)ckc.k;
        total_products = ckc.products; total_steps = ckc.steps; n_unconv = ckc.unconv; nsnap = (int)ckc.nsnap; worst_g = ckc.worst_g;
        if (rec) { rec->n = (int)ckc.rec_n; rec->full = (int)ckc.rec_full; }
        char e2[256];
        if (sd_stokes_rt_set(sd_swimmer_stokes(sw), m->nv, rt_xf, rt_w, rt_flags, e2, sizeof e2)) {
            snprintf(err, errlen, "resuming from the checkpoint: the rigid translation's preconditioner: %s", e2);
            free(xprev); free(xnew); free(rt_xf);
            rc = SD_ERROR;
            goto done;
        }
        for (int k = 0; k < k0; k++) sd_progress_step(pr, "resumed");
        fprintf(stderr, "%sswim: resumed from its checkpoint after %d of %d alpha steps (in cycle %d)\n", sd_msg_prefix(), k0, N, k0 / per + 1);
    }
    double last_ck = sd_wall_time();
    for (int k = k0; k < N && !rc; k++) {
        double alpha = sd_swim_step_alpha(p, k);
        sd_relax_dyn_info inf;
        char e2[256] = "";
        sd_status r2 = stepped_step(env, k, alpha, k == 0 ? 1.0 : col[S_ALPHA][k - 1], rng, xprev, xnew, &nsnap, com0, &inf, e2, sizeof e2);
        if (r2) {
            snprintf(err, errlen, "cycle %d, alpha = %.5f: %s", k / per + 1, alpha, e2);
            rc = r2;
            break;
        }
        double com[3];
        sd_swimmer_com(sw, com);
        double row[S_NCOL] = {(double)k / per, alpha, com[2] - com0[2], sd_swimmer_height(sw), inf.t, (double)inf.steps,
                              inf.force_sum};
        if (k <= per) {
            const size_t nv = (size_t)m->nv, r0 = (size_t)k * n3;
            sd_swimmer_positions(sw, pos + (size_t)k * n3);
            sd_swim_vertex_fields(md, sd_swimmer_shape(sw), gsc, fld + r0, fld + r0 + nv, fld + r0 + 2 * nv);
        }
        for (int c = 0; c < S_NCOL; c++) {
            if (!isfinite(row[c])) { snprintf(err, errlen, "non-finite %s at step %d", s_name[c], k); rc = SD_ERROR; }
            col[c][k] = row[c];
        }
        if (k > 0) tauc[(k - 1) / per] += inf.t;
        total_products += inf.products;
        total_steps += inf.steps;
        n_unconv += inf.unconverged;
        worst_g = fmax(worst_g, inf.worst_g);
        char what[128];
        snprintf(what, sizeof what, "cycle %d alpha=%.4f z_com=%.3e dz=%.3f", k / per + 1, alpha, row[S_ZCOM], row[S_DZ]);
        sd_progress_step(pr, what);
        if (!rc && k + 1 < N && sd_ckpt_due(&last_ck)) {
            sd_swimmer_get_state(sw, xprev, Zc);
            sd_stokes_rt_get(m->nv, rt_xf, rt_w, rt_flags);
            ckc = (struct swim_ck){k + 1, total_products, total_steps, n_unconv, nsnap, rec ? rec->n : 0, rec ? rec->full : 0, worst_g};
            sd_ckpt_save("swim", k + 1, ck, nck);
        }
    }
    free(xprev);
    free(xnew);
    free(rt_xf);
    if (rc) goto done;
    /* a minimisation that did not converge says so, with its residual */
    if (n_unconv > 0)
        fprintf(stderr, "%swarning: %ld quasi-static minimisations not converged to relax.grad_tol = %.3g; largest residual |grad E| = %.3g\n", sd_msg_prefix(),
                n_unconv, p->grad_tol, worst_g);
    for (int c = 0; c < p->cycles; c++) cyc[c] = col[S_ZCOM][(c + 1) * per] - col[S_ZCOM][c * per];
    const stepped_out o = {col, cyc, tauc, N, per, nsnap, total_products, total_steps, n_unconv, worst_g, env->st->a};
    if (write_stepped_output(h, env, &o, pos, fld)) { snprintf(err, errlen, "%s", sd_h5_error(h)); rc = SD_ERROR; }
done:
    for (int c = 0; c < S_NCOL; c++) free(col[c]);
    free(pos); free(fld); free(gsc); free(cyc); free(tauc);
    if (rng) gsl_rng_free(rng);
    return rc;
}

/* The table of protocols, by swim.integrator (and swim.release = "paper"). A protocol runs the
 * scene's cycles on the swimmer the driver made and writes swim/, cycles/, shapes_cycle1/ and its
 * own results; the driver writes what all share (write_common). */
typedef struct {
    const char *name;
    sd_status (*run)(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen);
    int frames;    /* records the first cycle's integrated snaps (snaps_cycle1) when swim.snap_frame_dt > 0 */
    int driven;    /* can follow a prescribed swelling (swim.T_sw > 0) */
} swim_protocol;

static const swim_protocol protocols[] = {
    [SD_SWIM_EULER] = {"euler", run_stepped, 0, 1},
    [SD_SWIM_RKF45] = {"rkf45", run_stepped, 0, 1},
    [SD_SWIM_QUASISTATIC] = {"quasistatic", run_stepped, 1, 1},
    [SD_SWIM_CONTINUATION] = {"continuation", sd_swim_continuation, 1, 0},
    [SD_SWIM_DYNAMIC] = {"dynamic", sd_swim_dynamic, 1, 1},
    [SD_SWIM_BROWNIAN] = {"brownian", sd_swim_brownian, 0, 0},
    [SD_SWIM_KRAMERS] = {"kramers", sd_swim_kramers, 0, 0},
    [SD_SWIM_CURVE] = {"curve", sd_swim_curve, 0, 0},
};
/* swim.integrator = "continuation" with swim.release = "paper": the quasi-static protocol */
static const swim_protocol paper_protocol = {"paper", run_stepped, 1, 0};

sd_status sd_task_swim(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen)
{
    const sd_params *p = &s->p;
    const swim_protocol *P = p->integrator == SD_SWIM_CONTINUATION && p->release == SD_RELEASE_PAPER ? &paper_protocol : &protocols[p->integrator];
    sd_mesh *m = NULL;
    sd_model *md = NULL;
    sd_swimmer *sw = NULL;
    sd_swim_snaprec rec = {0};
    sd_stokes st;
    sd_status rc = SD_OK;
    if (sd_swim_setup(p, nthreads, &m, &md, &sw, &st, err, errlen)) { rc = SD_ERROR; goto done; }
    const int n3 = 3 * m->nv;
    if (!P->driven && p->T_sw > 0) { snprintf(err, errlen, "swim.T_sw > 0 (a swelling in time) needs swim.integrator = \"euler\", \"rkf45\", \"quasistatic\" or \"dynamic\""); rc = SD_ERROR; goto done; }
    if (p->snap_frame_dt > 0 && P->frames && (p->T_sw <= 0 || p->integrator == SD_SWIM_DYNAMIC)) {
        /* at most ~64 MB of frames */
        rec.dt = p->snap_frame_dt; rec.n3 = n3;
        rec.cap = (int)fmin(p->snap_frames_max, 64e6 / (8.0 * (n3 + 5)));
        rec.x = malloc(sizeof(double) * (size_t)rec.cap * n3);
        double **f[5] = {&rec.t, &rec.al, &rec.st, &rec.dz, &rec.zc};
        for (int q = 0; q < 5; q++) *f[q] = malloc(sizeof(double) * (size_t)rec.cap);
        for (int q = 0; q < 5; q++) if (!*f[q]) rc = SD_ERROR;
        if (rc || !rec.x) { snprintf(err, errlen, "out of memory for %d snap frames", rec.cap); rc = SD_ERROR; goto done; }
    }
    char stage[96];
    snprintf(stage, sizeof stage, "swim n_B=%d (%d beads), %d cycles", p->n_B, m->nv, p->cycles);
    sd_progress_stage(pr, stage, p->cycles * 2 * p->swim_steps + 1);
    sd_swim_env env = {p, m, md, sw, pr, rec.x ? &rec : NULL, &st};
    rc = P->run(&env, h, err, errlen);
    if (!rc && write_common(h, p, m, &st, &rec, nthreads)) { snprintf(err, errlen, "%s", sd_h5_error(h)); rc = SD_ERROR; }
done:
    free(rec.x); free(rec.t); free(rec.al); free(rec.st); free(rec.dz); free(rec.zc);
    sd_swimmer_free(sw);
    sd_model_free(md);
    sd_mesh_free(m);
    return rc;
}
