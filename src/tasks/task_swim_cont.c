/* The swim task with swim.integrator = "continuation": the swelling cycle as a sequence of
 * equilibrium branches joined by snaps (model choice 16, docs/model-choices.md).
 *
 * Between snaps the disk sits on a stable branch x*(alpha). It is followed exactly: the flat branch
 * by Newton at each alpha step with the tangent predictor x + dalpha t, t = dx^* / dalpha (in-plane, z held:
 * z = 0 is an exact solution by mirror symmetry), the dome branch by pseudo-arclength steps that
 * pass its fold. The swimmer's displacement along a branch is the line integral of the force-free
 * rigid translation produced by the shape change, integrated on the polygon of the branch points
 * with the mobility at each chord's midpoint: a rule of second order in the step, whatever the
 * parametrisation, and reversible (a path walked back through the same points returns to the
 * tolerance of the rigid translation's iteration, sd_stokes_rigid_translation_warm of stokes.h:
 * conjugate gradients preconditioned by an earlier chord's factor, residual 1e-13).
 *
 * The branch ends are computed: going up, the flat branch loses stability where the lowest Hessian
 * eigenvalue lambda_min crosses zero (alpha_c,f, Brent's method on lambda_min(alpha) to 1e-10);
 * going down, the dome branch ends at its fold alpha_c3,f (dalpha/ds = 0, bisection on the step).
 * Where the flat state is released is a scene choice (swim.release): at alpha_c,f, at a prescribed
 * alpha, or at alpha_max. A snap starts from the released state plus swim.seed_amp of its unstable
 * mode (of several unstable modes the most axisymmetric, signed so that the dome points to +z, as
 * the paper assumes) and is integrated by BDF until it arrives at the Newton-converged new state
 * (sd_swimmer_snap). On the way down the fold state is seeded along its critical mode towards the
 * flat side.
 *
 * A long run checkpoints (tag "cont", checkpoint.h) at branch points, when one is due: the cycle's
 * stages (flat branch up, dome branch, flat branch down) are entered through cont_pos, so that
 * `snapdisk run --resume` enters the stage of the checkpoint at the point it was taken and goes on
 * with the same state, Hessians included, to the uninterrupted run's dataset.
 */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branch.h"
#include "checkpoint.h"
#include "flatinst.h"
#include "mesh.h"
#include "modes.h"
#include "swim.h"
#include "swim_cont.h"
#include "kramers.h"
#include "progress.h"

enum { C_T, C_ALPHA, C_ZCOM, C_DZ, C_TAU, C_STEPS, C_FSUM, C_LAM, C_BRANCH, C_NCOL };
static const char *const c_name[C_NCOL] = {"t_over_Tsw", "alpha", "z_com", "dz", "tau_h_step", "steps", "force_sum", "lambda_min", "branch"};
static const char *const c_unit[C_NCOL] = {"T_sw", "1", "R", "R", "eta R / k_out", "1", "k_out R", "k_out", "1"};
static const char *const c_desc[C_NCOL] = {
    "swelling time of this point (the clock runs linearly in alpha; a snap takes no swelling time)",
    "swelling factor",
    "z of the centre of mass (mean bead position), relative to the start",
    "shape height max z - min z",
    "hydrodynamic time of the snap that ends at this point (0 on a branch)",
    "Newton iterations (branch point) or BDF steps (snap) spent on this point",
    "|grad E|_2 over the free beads at this point (the equilibrium's residual)",
    "lowest eigenvalue of the Hessian at this point (free coordinates)",
    "0: flat branch, 1: dome branch, 2: the state right after a snap"};

/* Where a cycle is at a branch point (the top of a branch's loop, its last point written as a row):
 * the stage and what the loops carry from one point to the next. With the fields of cont_t, the
 * swimmer and the branch workspaces' Hessians, it is the state a checkpoint saves. */
enum { ST_FLAT_UP, ST_DOME, ST_FLAT_DOWN };
typedef struct {
    int stage;          /* ST_FLAT_UP, ST_DOME or ST_FLAT_DOWN */
    int k;              /* flat branches: the alpha grid index of the next point */
    int retry;          /* flat up: the seed decayed at alpha_c,f, release at the next unstable point */
    int released;       /* flat up: 0 (not yet), 1 (snapped up) or 2 (switched onto a branch born at alpha_c,f) */
    int dir, at_fold;   /* dome: +1 up to alpha_max, -1 down to the fold; the fold located */
    double a, lam;      /* flat branches: the alpha of the last point and its lowest eigenvalue */
    double a_rel;       /* flat up: the release alpha (NAN: not known yet) */
    double h;           /* dome: the arclength step */
} cont_pos;

/* What a checkpoint holds besides cont_t's own fields: the swimmer's shape and frame position, its
 * mobility products, the model's alpha, the points whose Hessians the flat (0) and dome (1)
 * workspaces hold and, once a release over the saddle has made the band, its flat (2) and full (3)
 * ones (recomputed there on resume: a Hessian is a function of its point), the dome workspace's
 * metric weight, whether the band exists (made again on resume: it is a function of the scene), the
 * snap recorder's overflow flag and the rigid translation's iterative state (stokes.h: the shape
 * its preconditioner was factored at, factored again on resume, and its last solutions) with its
 * counts so far (rt_n: solves, iterations, factorisations). */
enum { CK_NB = 4 };
typedef struct {
    double *xr, *hx[CK_NB], Z[3], alpha, ha[CK_NB], w;
    double *rt_xf, *rt_w;
    long products, rt_n[3];
    int hok[CK_NB], kl, rec_full, rt_flags[2];
} cont_ck;

typedef struct {
    const sd_params *p;
    const sd_mesh *m;
    sd_model *md;
    sd_swimmer *sw;
    sd_branch *bf, *bd;      /* flat's workspaces: the flat branch (frame and z held), the dome branch (frame held) */
    int n3, nev, cycle, up_phase; /* up_phase: alpha is rising (the swelling clock's first half) */
    double dalpha, amax, com0[3];
    /* rows */
    int n, cap;
    double *col[C_NCOL];
    /* the first cycle's shapes: lab positions and per-vertex fields */
    int ns, scap;
    double *pos, *fld;
    sd_swim_snaprec *rec;
    sd_progress *pr;
    /* work */
    double *x, *t, *lam, *vec, *xs;
    /* found */
    double alpha_cf, alpha_c3f, alpha_rel, w_dome, dz_snap, axi, seed_gap, lam_fold, snap_up_t, snap_dn_t;
    int n_unstable, seed_mult;
    int down_flip;           /* the snap down seeds the fold's critical mode away from the flat side */
    sd_rings rings;          /* the axisymmetric part of modes, the seed's tie-break field */
    long newton_it, hessians, bdf_steps, jacobians, snaps, secondary, stalls;
    sd_flatinst *flat;       /* the flat branch (bf for Newton, bd for its tangent and the eigenvalue) */
    const sd_swim_env *env;  /* (for the band's states of a release below alpha_c,f) */
    sd_kl *kl;               /* the band, made at the first release over the saddle */
    double climb_dz, barrier_rel; /* that release: the climb's displacement [R], the barrier [k_out R^2] */
    double wall_snap; /* wall time spent in the snaps [s] */
    long rt0[3];      /* the rigid translation's solves, CG iterations and factorisations before the run (sd_stokes_rt_stats) */
    double *vdome;    /* the last dome point's lowest mode (n3), the next point's start (vdome_ok) */
    int vdome_ok;
    /* where the cycle is; the branch points P (the current one) and Q (work), 4 n3 in xd; xprev (n3) */
    cont_pos at;
    sd_bpoint P, Q;
    double *xd, *xprev;
    int row0;                /* the first row of the cycle being integrated */
    /* checkpoints (tag "cont"): the driver's state (sd_swim_cycles), the extra state, the last one's
     * wall time; resume: the run goes on from a checkpoint's point (cleared when it is reached) */
    sd_cycles_info *ci;
    double *cyc, *tauc;
    cont_ck ck;
    double last_ck;
    int resume;
    char err[512];
} cont_t;

/* record the swimmer's current state as a row (and, in the first cycle, its shape) */
static int add_row(cont_t *c, int up, double tau, double steps, double lam, int branch)
{
    if (sd_columns_reserve(c->col, C_NCOL, c->n, &c->cap, 512)) { snprintf(c->err, sizeof c->err, "out of memory"); return 1; }
    const double a = c->md->alpha, ph = (a - 1.0) / (2.0 * (c->amax - 1.0));
    double com[3];
    sd_swimmer_com(c->sw, com);
    const double *xr = sd_swimmer_shape(c->sw);
    double g2 = 0;
    double *g = c->xs;
    sd_model_energy(c->md, xr, g, NULL);
    for (int k = 0; k < c->n3; k++) if (!c->md->fixed[k]) g2 += g[k] * g[k];
    double row[C_NCOL] = {c->cycle + (up ? ph : 1.0 - ph), a, com[2] - c->com0[2], sd_shape_height(c->m, xr), tau, steps, sqrt(g2), lam, branch};
    for (int k = 0; k < C_NCOL; k++) {
        if (!isfinite(row[k])) { snprintf(c->err, sizeof c->err, "non-finite %s at alpha = %.8f (cycle %d)", c_name[k], a, c->cycle + 1); return 1; }
        c->col[k][c->n] = row[k];
    }
    c->n++;
    if (c->cycle == 0) {
        if (c->ns == c->scap) {
            int nc = c->scap ? 2 * c->scap : 256;
            double *q = realloc(c->pos, sizeof(double) * (size_t)nc * c->n3), *f;
            if (!q) { snprintf(c->err, sizeof c->err, "out of memory"); return 1; }
            c->pos = q;
            f = realloc(c->fld, sizeof(double) * (size_t)nc * c->n3);
            if (!f) { snprintf(c->err, sizeof c->err, "out of memory"); return 1; }
            c->fld = f;
            c->scap = nc;
        }
        sd_swimmer_positions(c->sw, c->pos + (size_t)c->ns * c->n3);
        const size_t nv = (size_t)c->m->nv, base = (size_t)c->ns * c->n3;
        sd_swim_vertex_fields(c->md, xr, c->xs, c->fld + base, c->fld + base + nv, c->fld + base + 2 * nv);
        c->ns++;
    }
    char what[160];
    snprintf(what, sizeof what, "cycle %d %s alpha=%.5f z_com=%.4e dz=%.4f lambda=%.3e", c->cycle + 1,
             branch == 2 ? "snap" : branch ? "dome" : "flat", a, row[C_ZCOM], row[C_DZ], lam);
    sd_progress_step(c->pr, what);
    if (getenv("SD_SWIM_TRACE")) fprintf(stderr, "%s steps=%g |g|=%.3g t=%.4g\n", what, steps, row[C_FSUM], row[C_T]);
    return 0;
}

/* move the swimmer's shape to x by force-free kinematics (the chord, mobility at its midpoint) */
static int move_to(cont_t *c, const double *x)
{
    char e[256];
    if (sd_swimmer_shape_step(c->sw, x, 1, e, sizeof e)) { snprintf(c->err, sizeof c->err, "kinematics: %s", e); return 1; }
    return 0;
}

/* ---- checkpoints (snapdisk run --resume, checkpoint.h; tag "cont") ----
 * Taken at a branch point, the top of a branch's loop (ckpt_point), when one is due: the rows, the
 * first cycle's shapes and snap frames, the found values and counters, where the cycle is (cont_pos,
 * the branch point P, the flat state c->x), the swimmer, the Hessians, and the driver's state (its
 * cycle, its start and the cycles done). The head says the sizes of the rest. */
typedef struct { long n, ns, rec_n; } ck_head;
enum { CK_MAXPARTS = 96 };
#define CKP(v) ((sd_ckpt_part){&(v), sizeof(v)})

/* the parts of the checkpoint, hd its sizes; returns their count (the same whatever the sizes) */
static int ck_parts(cont_t *c, ck_head *hd, sd_ckpt_part *pt)
{
    const size_t n3 = (size_t)c->n3, nc = (size_t)c->p->cycles, rn = (size_t)hd->rec_n, nr = (size_t)hd->n, ns = (size_t)hd->ns;
    sd_cycles_info *I = c->ci;
    sd_swim_snaprec *r = c->rec;
    cont_ck *k = &c->ck;
    int n = 0;
    pt[n++] = CKP(*hd);
    pt[n++] = CKP(c->at);
    pt[n++] = CKP(c->cycle); pt[n++] = CKP(c->up_phase); pt[n++] = CKP(c->row0); pt[n++] = CKP(c->n_unstable); pt[n++] = CKP(c->seed_mult);
    double *dv[] = {&c->alpha_cf, &c->alpha_c3f, &c->alpha_rel, &c->w_dome, &c->dz_snap, &c->axi, &c->seed_gap, &c->lam_fold, &c->snap_up_t,
                    &c->snap_dn_t, &c->climb_dz, &c->barrier_rel, &c->wall_snap, &c->P.alpha, &c->P.ta};
    for (size_t q = 0; q < sizeof dv / sizeof dv[0]; q++) pt[n++] = (sd_ckpt_part){dv[q], sizeof(double)};
    long *lv[] = {&c->newton_it, &c->hessians, &c->bdf_steps, &c->jacobians, &c->snaps, &c->secondary, &c->stalls, &c->flat->fb.newton_it, &c->flat->fb.hessians};
    for (size_t q = 0; q < sizeof lv / sizeof lv[0]; q++) pt[n++] = (sd_ckpt_part){lv[q], sizeof(long)};
    pt[n++] = (sd_ckpt_part){c->P.x, sizeof(double) * n3};
    pt[n++] = (sd_ckpt_part){c->P.tx, sizeof(double) * n3};
    pt[n++] = (sd_ckpt_part){c->x, sizeof(double) * n3};
    pt[n++] = (sd_ckpt_part){k->xr, sizeof(double) * n3};
    pt[n++] = CKP(k->Z); pt[n++] = CKP(k->alpha); pt[n++] = CKP(k->products); pt[n++] = CKP(k->hok); pt[n++] = CKP(k->ha); pt[n++] = CKP(k->w);
    pt[n++] = CKP(k->kl); pt[n++] = CKP(k->rec_full); pt[n++] = CKP(k->rt_flags); pt[n++] = CKP(k->rt_n);
    pt[n++] = (sd_ckpt_part){k->rt_xf, sizeof(double) * n3};
    pt[n++] = (sd_ckpt_part){k->rt_w, sizeof(double) * 3 * n3};
    pt[n++] = CKP(c->vdome_ok);
    pt[n++] = (sd_ckpt_part){c->vdome, sizeof(double) * n3};
    for (int q = 0; q < CK_NB; q++) pt[n++] = (sd_ckpt_part){k->hx[q], sizeof(double) * n3};
    pt[n++] = CKP(I->integrated); pt[n++] = CKP(I->periodic); pt[n++] = CKP(I->ret_first); pt[n++] = CKP(I->ret_periodic); pt[n++] = CKP(I->ret_last);
    pt[n++] = CKP(I->cycle); pt[n++] = CKP(I->z0);
    pt[n++] = (sd_ckpt_part){I->cstart, sizeof(int) * (nc + 1)};
    pt[n++] = (sd_ckpt_part){I->xstart, sizeof(double) * n3};
    pt[n++] = (sd_ckpt_part){c->cyc, sizeof(double) * nc};
    pt[n++] = (sd_ckpt_part){c->tauc, sizeof(double) * nc};
    for (int q = 0; q < C_NCOL; q++) pt[n++] = (sd_ckpt_part){c->col[q], sizeof(double) * nr};
    pt[n++] = (sd_ckpt_part){c->pos, sizeof(double) * ns * n3};
    pt[n++] = (sd_ckpt_part){c->fld, sizeof(double) * ns * n3};
    pt[n++] = (sd_ckpt_part){r ? r->x : NULL, sizeof(double) * rn * n3};
    double *rf[5] = {r ? r->t : NULL, r ? r->al : NULL, r ? r->st : NULL, r ? r->dz : NULL, r ? r->zc : NULL};
    for (int q = 0; q < 5; q++) pt[n++] = (sd_ckpt_part){rf[q], sizeof(double) * rn};
    return n;
}

/* A branch point, the top of a branch's loop: where a resumed run takes up its checkpoint (and the
 * resumption ends), and where a checkpoint is written when one is due. */
static void ckpt_point(cont_t *c)
{
    if (c->resume) { c->resume = 0; return; }
    if (!sd_ckpt_enabled() || !sd_ckpt_due(&c->last_ck)) return;
    cont_ck *k = &c->ck;
    sd_swimmer_get_state(c->sw, k->xr, k->Z);
    k->products = sd_swimmer_products(c->sw);
    k->alpha = c->md->alpha;
    sd_branch *b[CK_NB] = {c->bf, c->bd, NULL, NULL};
    if (c->kl) sd_kl_branches(c->kl, &b[2], &b[3]);
    k->kl = c->kl != NULL;
    for (int q = 0; q < CK_NB; q++) k->hok[q] = b[q] && sd_branch_hessian_point(b[q], &k->ha[q], k->hx[q]);
    k->w = sd_branch_weight(c->bd);
    k->rec_full = c->rec ? c->rec->full : 0;
    sd_stokes_rt_get(c->m->nv, k->rt_xf, k->rt_w, k->rt_flags);
    long rt[3];
    sd_stokes_rt_stats(&rt[0], &rt[1], &rt[2]);
    for (int q = 0; q < 3; q++) k->rt_n[q] = rt[q] - c->rt0[q];
    ck_head hd = {c->n, c->ns, c->rec ? c->rec->n : 0};
    sd_ckpt_part pt[CK_MAXPARTS];
    const int np = ck_parts(c, &hd, pt);
    sd_ckpt_save("cont", c->n, pt, np);
}

/* Restore a checkpoint of this run, if there is one that fits: returns 1 (c and the driver's state
 * restored, c->resume set), 0 (none: the run starts afresh) or -1 (c->err: a Hessian failed again). */
static int ckpt_resume(cont_t *c)
{
    ck_head hd = {0, 0, 0};
    sd_ckpt_part pt[CK_MAXPARTS];
    int np = ck_parts(c, &hd, pt);
    if (!sd_ckpt_load_head("cont", pt, 1, np)) return 0;
    const long rcap = c->rec ? c->rec->cap : 0;
    if (hd.n < 1 || hd.n > 100000000 || hd.ns < 0 || hd.ns > hd.n || hd.rec_n < 0 || hd.rec_n > rcap) {
        fprintf(stderr, "%sthe checkpoint of the continuation (%ld rows, %ld shapes, %ld snap frames) does not fit this run: not used\n", sd_msg_prefix(), hd.n, hd.ns,
                hd.rec_n);
        return 0;
    }
    /* room for the rows and shapes it holds */
    while (c->cap <= hd.n)
        if (sd_columns_reserve(c->col, C_NCOL, c->cap, &c->cap, 512)) { fprintf(stderr, "%sout of memory for the checkpoint: not used\n", sd_msg_prefix()); return 0; }
    if (hd.ns > c->scap) {
        double *q = realloc(c->pos, sizeof(double) * (size_t)hd.ns * c->n3), *f = q ? realloc(c->fld, sizeof(double) * (size_t)hd.ns * c->n3) : NULL;
        if (q) c->pos = q;
        if (f) c->fld = f;
        if (!q || !f) { fprintf(stderr, "%sout of memory for the checkpoint: not used\n", sd_msg_prefix()); return 0; }
        c->scap = (int)hd.ns;
    }
    np = ck_parts(c, &hd, pt);
    if (!sd_ckpt_load("cont", pt, np)) return 0;
    c->n = (int)hd.n;
    c->ns = (int)hd.ns;
    if (c->rec) { c->rec->n = (int)hd.rec_n; c->rec->full = c->ck.rec_full; }
    cont_ck *k = &c->ck;
    char e[512] = "";
    sd_branch *b[CK_NB] = {c->bf, c->bd, NULL, NULL};
    if (k->kl) {
        /* the band of the release over the saddle, as the release made it */
        const sd_kl_input in = sd_swim_kl_input(c->env);
        c->kl = sd_kl_create(&in, e, sizeof e);
        if (!c->kl) { snprintf(c->err, sizeof c->err, "resuming from the checkpoint: the band of the release over the saddle: %s", e); return -1; }
        sd_kl_branches(c->kl, &b[2], &b[3]);
    }
    static const char *const wsname[CK_NB] = {"flat branch's", "dome branch's", "band's flat", "band's full"};
    for (int q = 0; q < CK_NB; q++)
        if (k->hok[q] && (!b[q] || sd_branch_hessian(b[q], k->ha[q], k->hx[q], e, sizeof e))) {
            snprintf(c->err, sizeof c->err, "resuming from the checkpoint: the %s Hessian at alpha = %.8f: %s", wsname[q], k->ha[q], b[q] ? e : "no workspace");
            return -1;
        }
    if (sd_stokes_rt_set(sd_swimmer_stokes(c->sw), c->m->nv, k->rt_xf, k->rt_w, k->rt_flags, e, sizeof e)) {
        snprintf(c->err, sizeof c->err, "resuming from the checkpoint: the rigid translation's preconditioner: %s", e);
        return -1;
    }
    sd_swimmer_set_state(c->sw, k->xr, k->Z);
    sd_swimmer_set_products(c->sw, k->products);
    long rt[3];
    sd_stokes_rt_stats(&rt[0], &rt[1], &rt[2]);
    for (int q = 0; q < 3; q++) c->rt0[q] = rt[q] - k->rt_n[q];
    sd_branch_set_weight(c->bd, k->w);
    sd_model_set_alpha(c->md, k->alpha);
    c->resume = 1;
    c->ci->resume = 1;
    static const char *const where[3] = {"on the flat branch up", "on the dome branch", "on the flat branch down"};
    for (int r = 0; r < c->n; r++) {
        char what[96];
        const int br = (int)c->col[C_BRANCH][r];
        snprintf(what, sizeof what, "%s alpha=%.5f (checkpoint)", br == 2 ? "snap" : br ? "dome" : "flat", c->col[C_ALPHA][r]);
        sd_progress_step(c->pr, what);
    }
    fprintf(stderr, "%sswim: resumed from its checkpoint after %d rows, in cycle %d of %d (%s)\n", sd_msg_prefix(), c->n, c->cycle + 1, c->p->cycles,
            where[c->at.stage >= 0 && c->at.stage < 3 ? c->at.stage : 0]);
    return 1;
}

/* Newton on the flat branch at alpha from c->x (the flat state at alpha_prev, whose Hessian bf
 * holds): tangent predictor, z held at 0. Then the lowest eigenvalue of the full Hessian. */
/* the flat state at alpha from the one at alpha_prev (branch.h's flat branch), *lam_out its lowest eigenvalue */
static sd_status flat_at(cont_t *c, double alpha_prev, double alpha, double *x, double *lam_out)
{
    sd_status r = sd_flat_branch_at(&c->flat->fb, alpha_prev, alpha, x, lam_out);
    if (r) snprintf(c->err, sizeof c->err, "%s", c->flat->fb.err);
    return r;
}

/* Seed the state x (alpha, Hessian of bd at x) along its unstable mode and integrate the snap.
 * up: the flat state released (dome to +z); else the fold state (towards the flat side). Returns
 * SD_OK, SD_SNAP_DECAYED (the swimmer is back in its state before the seed), or the failure's code
 * (sd_swimmer_snap's, e.g. SD_MESH_FOLDED; SD_ERROR) with c->err. */
static sd_status snap(cont_t *c, const double *x, int up, double *xnew, double *lam_new)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    char e[512] = "";
    /* up: the nev lowest modes and one more (to tell whether the last cluster of equal eigenvalues
     * is complete), the seed chosen by swim.seed_mode among the unstable clusters (modes.h); down:
     * the fold's critical mode, a simple eigenvalue */
    const int nev = up ? c->nev + 1 : 1;
    if (sd_branch_modes(c->bd, c->md->alpha, x, nev, c->lam, c->vec, e, sizeof e)) { snprintf(c->err, sizeof c->err, "snap: modes: %s", e); return SD_ERROR; }
    c->hessians++;
    double *v = c->vec, vs = 0, vmax = 0;
    if (up) {
        sd_seed_info si;
        if (sd_seed_select(&c->rings, n3, nev, c->nev, c->lam, c->vec, (sd_seed_rule)p->seed_mode, 1, c->xs, &si, e, sizeof e)) {
            snprintf(c->err, sizeof c->err, "snap at alpha = %.8f: %s", c->md->alpha, e);
            return SD_ERROR;
        }
        v = c->xs;
        c->n_unstable = si.unstable; c->axi = si.axisymmetry; c->seed_mult = si.size; c->seed_gap = si.gap;
    } else {
        for (int i = 0; i < c->m->nv; i++) vs += v[3 * i + 2] * x[3 * i + 2];
        if ((vs > 0) != c->down_flip) for (int k = 0; k < n3; k++) v[k] = -v[k]; /* towards the flat side (down_flip: the other) */
        c->lam_fold = c->lam[0];
    }
    if (up && p->seed_break > 0) {
        /* the symmetry-free field's part orthogonal to the mode (and to the frame), at seed_break of the mode's norm */
        double *g = c->t, gv = 0, gg = 0;
        for (int k = 0; k < n3; k++) { g[k] = c->md->fixed[k] ? 0.0 : c->rings.ref[k]; gv += g[k] * v[k]; }
        for (int k = 0; k < n3; k++) { g[k] -= gv * v[k]; gg += g[k] * g[k]; }
        if (gg > 0) for (int k = 0; k < n3; k++) v[k] += p->seed_break * g[k] / sqrt(gg);
    }
    for (int k = 0; k < n3; k++) vmax = fmax(vmax, fabs(v[k]));
    /* the seed is a shape change like any other: applied by force-free kinematics, so the path
     * from the released state is continuous and only its first (straight) piece is approximate */
    for (int k = 0; k < n3; k++) c->t[k] = x[k] + p->seed_amp * v[k] / vmax;
    /* (the state before the seed, to undo a seed that decays: there the seed was only a probe of
     * the bifurcation, and a noiseless disk does not move) */
    double *xr0 = malloc(sizeof(double) * (size_t)n3), Z0[3];
    if (!xr0) { snprintf(c->err, sizeof c->err, "out of memory"); return SD_ERROR; }
    sd_swimmer_get_state(c->sw, xr0, Z0);
    if (move_to(c, c->t)) { free(xr0); return SD_ERROR; }
    if (c->rec && c->cycle == 0) { c->rec->next = 0; c->rec->step = c->n; c->rec->alpha = c->md->alpha; c->rec->z0 = c->com0[2]; }
    sd_snap_info si;
    const double w0 = omp_get_wtime();
    sd_status r = sd_swimmer_snap(c->sw, c->bd, p->snap_tol, x, p->newton_tol, p->arrive_tol, p->max_steps < 2000000 ? p->max_steps : 2000000,
                            xnew, &si, c->rec && c->cycle == 0 ? sd_swim_snap_obs : NULL, c->rec, e, sizeof e);
    c->bdf_steps += si.steps; c->jacobians += si.jacobians;
    if (si.stalls) {
        if (!c->stalls)
            fprintf(stderr, "%s%s the snap %s at alpha = %.8f passed close to an unstable equilibrium (lambda_min = %.3g; "
                    "|grad E| = %.2g at t = %.4g eta R/k_out)%s\n", sd_msg_prefix(), up && p->seed_break > 0 ? "note:" : "warning:", up ? "up" : "down", c->md->alpha,
                    si.stall_lambda, si.stall_force, si.stall_t,
                    up && p->seed_break > 0 ? "; it leaves it along the seed's symmetry-free part (swim.seed_break)"
                                            : ": where it leaves it may be set by rounding rather than by the seed, and differ between machines "
                                              "(snap_stalls; swim.seed_break makes the symmetry breaking part of the scene)");
        c->stalls += si.stalls;
    }
    c->wall_snap += omp_get_wtime() - w0;
    if (r == SD_SNAP_DECAYED) sd_swimmer_set_state(c->sw, xr0, Z0); /* the seed decayed: nothing snapped */
    free(xr0);
    if (r == SD_SNAP_DECAYED) return SD_SNAP_DECAYED;
    c->snaps++;
    if (r) { snprintf(c->err, sizeof c->err, "snap %s at alpha = %.8f: %s", up ? "up" : "down", c->md->alpha, e); return r; }
    if (up) c->snap_up_t = si.t; else c->snap_dn_t = si.t;
    *lam_new = si.lambda_new;
    return add_row(c, c->up_phase, si.t, (double)si.steps, si.lambda_new, 2) ? SD_ERROR : SD_OK;
}

/* A release below alpha_c,f, where the flat state x is still stable (inside the band): the disk
 * crosses the saddle, as thermal noise makes it. The most probable escape path of an overdamped
 * gradient system (mobility symmetric, any shape dependence) is the time reverse of the relaxation
 * from the saddle into the well, and a force-free swimmer's displacement depends only on the path
 * in shape space, so the climb moves the disk by minus the displacement of the relaxation saddle ->
 * flat. That relaxation is integrated (seeded along the saddle's unstable mode towards the flat
 * side), its displacement reversed, and the snap saddle -> dome integrated from the other side of
 * the seed. Returns SD_OK, or the failure's code (a snap's, as sd_swimmer_snap; SD_ERROR) with c->err. */
static sd_status cross_saddle(cont_t *c, const double *x, double *xnew, double *lam_new)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    const double a = c->md->alpha;
    char e[512] = "";
    double *X = malloc(sizeof(double) * 4 * (size_t)n3), *xr0 = X ? X + 3 * (size_t)n3 : NULL, Z0[3], Z1[3], lam;
    if (!X) { snprintf(c->err, sizeof c->err, "out of memory"); return SD_ERROR; }
    sd_status rc = SD_OK;
    sd_swimmer_get_state(c->sw, xr0, Z0);
    if (!c->kl) {
        const sd_kl_input in = sd_swim_kl_input(c->env);
        c->kl = sd_kl_create(&in, e, sizeof e);
        if (!c->kl) { snprintf(c->err, sizeof c->err, "the band for a release at alpha = %.8f below alpha_c,f: %s", a, e); rc = SD_ERROR; goto done; }
    }
    sd_kl_point pt;
    if (sd_kl_at(c->kl, a, &pt, X, e, sizeof e)) {
        snprintf(c->err, sizeof c->err, "swim.release_alpha = %.8f: the flat state is stable there and %s", a, e); rc = SD_ERROR; goto done;
    }
    sd_model_set_alpha(c->md, a);
    sd_swimmer_set_state(c->sw, xr0, Z0);
    c->barrier_rel = pt.E[1] - pt.E[0];
    if (!isfinite(c->alpha_cf)) c->alpha_cf = sd_kl_alpha_cf(c->kl);
    const double *xu = X + n3, *xd = X + 2 * n3;
    double *v = c->vec, vd = 0, vmax = 0;
    if (sd_branch_modes(c->bd, a, xu, 1, c->lam, v, e, sizeof e)) { snprintf(c->err, sizeof c->err, "the saddle's unstable mode: %s", e); rc = SD_ERROR; goto done; }
    c->hessians++;
    for (int k = 0; k < n3; k++) { vd += v[k] * (xd[k] - xu[k]); vmax = fmax(vmax, fabs(v[k])); }
    const double sg = vd > 0 ? 1.0 : -1.0;
    /* the seed: swim.seed_amp, or a hundredth of the saddle's distance from either well if that is
     * smaller (near alpha_c,f the saddle is close to the flat state) */
    double duf = 0, dud = 0;
    for (int k = 0; k < n3; k++) { duf = fmax(duf, fabs(xu[k] - X[k])); dud = fmax(dud, fabs(xd[k] - xu[k])); }
    const double sa = fmin(p->seed_amp, 0.01 * fmin(duf, dud));
    sd_snap_info si;
    const long maxst = p->max_steps < 2000000 ? p->max_steps : 2000000;
    /* the relaxation saddle -> flat, from the seed on the flat side */
    for (int k = 0; k < n3; k++) c->t[k] = xu[k] - sg * sa * v[k] / vmax;
    sd_swimmer_set_state(c->sw, c->t, Z0);
    sd_status r = sd_swimmer_snap(c->sw, c->bd, p->snap_tol, xu, p->newton_tol, p->arrive_tol, maxst, c->xs, &si, NULL, NULL, e, sizeof e);
    c->bdf_steps += si.steps; c->jacobians += si.jacobians;
    if (r) { snprintf(c->err, sizeof c->err, "the relaxation from the saddle at alpha = %.8f to the flat state: %s", a, e); rc = r; goto done; }
    double back = 0;
    for (int k = 0; k < n3; k++) back = fmax(back, fabs(c->xs[k] - x[k]));
    if (back > 1e3 * p->arrive_tol) {
        snprintf(c->err, sizeof c->err, "the relaxation from the saddle at alpha = %.8f came to rest %.3g R from the flat state, not in it", a, back); rc = SD_ERROR; goto done;
    }
    sd_swimmer_get_state(c->sw, c->xs, Z1);
    /* the climb: the relaxation reversed, from the flat state (at Z0) to the seed's flat side */
    double Zc[3];
    for (int q = 0; q < 3; q++) Zc[q] = Z0[q] - (Z1[q] - Z0[q]);
    c->climb_dz = Zc[2] - Z0[2];
    sd_swimmer_set_state(c->sw, c->t, Zc);
    /* through the saddle to the seed's dome side (force-free kinematics), then the snap */
    for (int k = 0; k < n3; k++) c->t[k] = xu[k] + sg * sa * v[k] / vmax;
    if (move_to(c, c->t)) { rc = SD_ERROR; goto done; }
    if (c->rec && c->cycle == 0) { c->rec->next = 0; c->rec->step = c->n; c->rec->alpha = a; c->rec->z0 = c->com0[2]; }
    const double w0 = omp_get_wtime();
    r = sd_swimmer_snap(c->sw, c->bd, p->snap_tol, xu, p->newton_tol, p->arrive_tol, maxst, xnew, &si, c->rec && c->cycle == 0 ? sd_swim_snap_obs : NULL, c->rec, e, sizeof e);
    c->wall_snap += omp_get_wtime() - w0;
    c->bdf_steps += si.steps; c->jacobians += si.jacobians;
    if (r) { snprintf(c->err, sizeof c->err, "the snap from the saddle at alpha = %.8f to the dome: %s", a, e); rc = r; goto done; }
    c->snaps++;
    c->snap_up_t = si.t;
    c->n_unstable = 0; c->axi = NAN; c->seed_mult = 1; c->seed_gap = NAN;
    lam = si.lambda_new;
    *lam_new = lam;
    rc = add_row(c, c->up_phase, si.t, (double)si.steps, lam, 2) ? SD_ERROR : SD_OK;
done:
    free(X);
    return rc;
}

static void swap_pt(sd_bpoint *a, sd_bpoint *b) { sd_bpoint t = *a; *a = *b; *b = t; }

/* Branch switching at a pitchfork: P gets the flat state x at alpha a with the tangent along the
 * seed direction (c->t - x) and alpha fixed; Q the point one arclength step away (the step of the
 * dome branch, sqrt 2 dalpha in its metric, so the new branch is resolved near the bifurcation as
 * finely as everywhere else), with its lowest eigenvalue in c->lam[0]. Returns 0, or non-zero. */
static int switch_branch(cont_t *c, const double *x, double a, sd_bpoint *P, sd_bpoint *Q)
{
    const int n3 = c->n3;
    char e[256] = "";
    double w = pow((c->amax - 1.0) / 0.1, 2) / c->m->nv, n2 = 0;
    sd_branch_set_weight(c->bd, w);
    for (int k = 0; k < n3; k++) { double d = c->t[k] - x[k]; n2 += d * d; }
    n2 = sqrt(n2);
    memcpy(P->x, x, sizeof(double) * (size_t)n3);
    P->alpha = a;
    P->ta = 0;
    for (int k = 0; k < n3; k++) P->tx[k] = (c->t[k] - x[k]) / (n2 * sqrt(w));
    const double h = sqrt(2.0) * c->dalpha;
    sd_newton_info ni;
    if (sd_branch_hessian(c->bd, a, x, e, sizeof e) || sd_branch_arc_step(c->bd, P, h, Q, c->p->newton_tol, &ni, e, sizeof e) ||
        sd_branch_modes_current(c->bd, Q->x, 1, c->lam, NULL, e, sizeof e)) {
        snprintf(c->err, sizeof c->err, "branch switching at alpha_c,f = %.8f: %s", a, e[0] ? e : "the corrector did not converge");
        return 1;
    }
    c->newton_it += ni.iter; c->hessians += ni.hessians + 1;
    return 0;
}

/* The dome branch from c->P (the state just snapped to) up to alpha_max and back down to its fold,
 * followed by pseudo-arclength steps of at most ds (c->Q the work point), the swimmer moved along
 * it; a secondary loss of stability snaps again from there. On return c->P is the fold state (or
 * the flat state where the branch came back to it). Returns SD_OK, or the failure's code (a step's,
 * a secondary snap's) with c->err. */
static sd_status dome_legs(cont_t *c, double ds)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    cont_pos *s = &c->at;
    sd_bpoint *P = &c->P, *Q = &c->Q;
    char e[512] = "";
    double lam_d;
    if (!c->resume) { s->h = ds; s->at_fold = 0; s->dir = 1; c->vdome_ok = 0; }
    for (; s->dir >= -1; s->dir -= 2) {
        if (!c->resume) {
            if (s->dir > 0 && P->alpha >= c->amax) continue;
            c->up_phase = s->dir > 0;
            if (sd_branch_orient(c->bd, P, NULL, s->dir, e, sizeof e)) { snprintf(c->err, sizeof c->err, "dome tangent: %s", e); return SD_ERROR; }
        }
        const int dir = s->dir;
        for (;;) {
            ckpt_point(c);
            sd_newton_info ni;
            /* step control: a step is refused (and halved) if its corrector fails or the tangent
             * turns by more than the turn limit of branch.h (swim.steps grid steps); a refused
             * step's length recovers by 1.5 per accepted step */
            const double cmin = sd_branch_turn_cos(p->swim_steps);
            /* (going down, the fold's own turn of the tangent is accepted: sd_branch_fold locates it) */
            sd_status r = sd_branch_follow_step(c->bd, P, &s->h, ds, cmin, dir < 0 ? SD_FOLD_TURN_TO_POSITIVE : SD_FOLD_TURN_REFUSE, Q, p->newton_tol, &ni,
                                          &c->newton_it, &c->hessians, e, sizeof e);
            if (r) { snprintf(c->err, sizeof c->err, "dome branch at alpha = %.8f: arclength step %s%s%s", P->alpha, r == SD_NOT_CONVERGED ? "did not converge" : "failed", e[0] ? ": " : "", e); return r; }
            if (dir > 0 && Q->alpha >= c->amax) {
                /* land on alpha_max: Newton at alpha_max from the tangent predictor */
                for (int k = 0; k < n3; k++) Q->x[k] = P->x[k] + (c->amax - P->alpha) / P->ta * P->tx[k];
                r = sd_branch_newton(c->bd, c->amax, Q->x, p->newton_tol, 40, &ni, e, sizeof e);
                c->newton_it += ni.iter; c->hessians += ni.hessians;
                if (r) { snprintf(c->err, sizeof c->err, "dome branch: Newton at alpha_max failed (|g| = %.3g) %s", ni.gnorm, e); return r; }
                Q->alpha = c->amax;
                Q->ta = 0;
            } else if (dir < 0 && Q->ta > 0) {
                /* passed the fold: locate it */
                if ((r = sd_branch_fold(c->bd, P, s->h, Q, p->newton_tol, 1e-10, e, sizeof e))) { snprintf(c->err, sizeof c->err, "fold: %s", e); return r; }
                c->alpha_c3f = Q->alpha;
                s->at_fold = 1;
            } else if (dir < 0 && Q->alpha <= 1.0) {
                snprintf(c->err, sizeof c->err, "the dome branch reaches alpha = 1 without a fold: the disk does not flatten again in this cycle");
                return SD_ERROR;
            }
            sd_model_set_alpha(c->md, Q->alpha);
            if (move_to(c, Q->x)) return SD_ERROR;
            /* (the lowest eigenvalue from the last dome point's lowest mode) */
            if (sd_branch_modes_current_from(c->bd, Q->x, 1, &lam_d, c->vdome, c->vdome_ok ? c->vdome : NULL, e, sizeof e)) {
                snprintf(c->err, sizeof c->err, "dome stability: %s", e);
                return SD_ERROR;
            }
            c->vdome_ok = 1;
            if (add_row(c, dir > 0, 0, ni.iter, lam_d, 1)) return SD_ERROR;
            int end = (dir > 0 && Q->alpha >= c->amax) || (dir < 0 && s->at_fold);
            if (!end && lam_d < -1e-8) {
                /* the followed branch lost stability without a fold (a secondary bifurcation, e.g. to a
                 * non-axisymmetric mode): the disk snaps again, from here */
                c->secondary++;
                if ((r = snap(c, Q->x, 1, P->x, &lam_d))) return r;
                P->alpha = Q->alpha;
                if (sd_branch_orient(c->bd, P, NULL, dir, e, sizeof e)) { snprintf(c->err, sizeof c->err, "tangent after a secondary snap: %s", e); return SD_ERROR; }
                s->h = ds;
                continue;
            }
            swap_pt(P, Q);
            s->h = fmin(ds, 1.5 * s->h);
            if (end) break;
        }
    }
    return SD_OK;
}

/* The flat branch up from the flat state c->x at alpha = c->at.a (lowest eigenvalue c->at.lam) to the
 * release point of swim.release, alpha_c,f located on the way, then the snap up (over the saddle where
 * the flat state is still stable) into c->P; or, where the seed decays at alpha_c,f (a supercritical
 * bifurcation), the switch onto the stable branch born there. On return c->at.a is the alpha reached
 * and c->at.released 0 (alpha_max reached below alpha_c,f: nothing snapped), 1 (snapped; c->P the
 * new state) or 2 (switched; c->P the branch's point). Returns SD_OK, or the failure's code (the
 * flat branch's, the snap's; SD_SNAP_DECAYED where nothing snaps) with c->err. */
static sd_status flat_up(cont_t *c)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    const double da = c->dalpha;
    cont_pos *s = &c->at;
    sd_bpoint *P = &c->P, *Q = &c->Q;
    double *x = c->x, *xprev = c->xprev, lam_d;
    if (!c->resume) {
        s->a_rel = p->release == SD_RELEASE_ALPHA ? p->release_alpha : p->release == SD_RELEASE_MAX ? c->amax : NAN;
        s->retry = 0;
        s->released = 0;
        s->k = 1;
    }
    for (; !s->released && s->a < c->amax; s->k++) {
        ckpt_point(c);
        const double a = s->a;
        double an = 1.0 + s->k * da;
        if (an > c->amax - 1e-12) an = c->amax;
        if (p->release == SD_RELEASE_FRACTION && isfinite(c->alpha_cf)) s->a_rel = c->alpha_cf + p->release_fraction * (c->amax - c->alpha_cf);
        if (isfinite(s->a_rel) && an > s->a_rel - 1e-12) an = s->a_rel;
        if (isfinite(c->alpha_cf) && p->release == SD_RELEASE_INSTABILITY && !s->retry && an > c->alpha_cf - 1e-12 && a < c->alpha_cf) an = c->alpha_cf;
        memcpy(xprev, x, sizeof(double) * (size_t)n3);
        double lamn;
        sd_status r = flat_at(c, a, an, x, &lamn);
        if (r) return r;
        double acf;
        const sd_status cr = isfinite(c->alpha_cf) ? SD_RANGE_END : sd_flatinst_crossing(c->flat, a, s->lam, an, lamn, 0.0, xprev, "alpha_c,f", &acf, NULL);
        if (cr != SD_OK && cr != SD_RANGE_END) { snprintf(c->err, sizeof c->err, "%s", c->flat->fb.err); return cr; }
        if (cr == SD_OK) {
            /* the flat state lost stability in (a, an): alpha_c,f located */
            c->alpha_cf = acf;
            if (p->release == SD_RELEASE_INSTABILITY) {
                memcpy(x, xprev, sizeof(double) * (size_t)n3);
                if ((r = flat_at(c, a, a, x, NULL)) || (r = flat_at(c, a, acf, x, &lamn))) return r;
                an = acf;
            } else if (p->release == SD_RELEASE_FRACTION) {
                s->a_rel = acf + p->release_fraction * (c->amax - acf);
                if (an > s->a_rel) {
                    /* the release point lies inside this step: solve there instead */
                    memcpy(x, xprev, sizeof(double) * (size_t)n3);
                    if ((r = flat_at(c, a, a, x, NULL)) || (r = flat_at(c, a, s->a_rel, x, &lamn))) return r;
                    an = s->a_rel;
                }
            }
        }
        sd_model_set_alpha(c->md, an);
        if (move_to(c, x)) return SD_ERROR;
        s->a = an;
        s->lam = lamn;
        if (add_row(c, 1, 0, 0, s->lam, 0)) return SD_ERROR;
        int go = (p->release == SD_RELEASE_INSTABILITY && isfinite(c->alpha_cf) && (s->retry ? s->lam < 0 : s->a >= c->alpha_cf)) ||
                 (isfinite(s->a_rel) && s->a >= s->a_rel);
        if (!go) continue;
        /* ---- the snap up (over the saddle where the flat state is still stable) ---- */
        r = p->release == SD_RELEASE_ALPHA && s->lam > 0 ? cross_saddle(c, x, P->x, &lam_d) : snap(c, x, 1, P->x, &lam_d);
        if (r == SD_SNAP_DECAYED && p->release == SD_RELEASE_INSTABILITY && !s->retry) {
            /* the seed decayed at alpha_c,f: the bifurcation is supercritical, a stable branch is
             * born there. Switch onto it along the critical mode (c->t - x is the seed) with one
             * arclength step along the mode, alpha free */
            int sw = switch_branch(c, x, s->a, P, Q);
            if (!sw && Q->alpha > s->a && c->lam[0] > 0) {
                sd_model_set_alpha(c->md, Q->alpha);
                if (move_to(c, Q->x) || add_row(c, 1, 0, 0, c->lam[0], 1)) return SD_ERROR;
                swap_pt(P, Q);
                c->alpha_rel = s->a;
                s->a = P->alpha;
                s->released = 2;
                break;
            }
            /* (no stable branch found that way: the next unstable point is released instead) */
            c->err[0] = 0;
            s->retry = 1;
            continue;
        }
        if (r == SD_SNAP_DECAYED) snprintf(c->err, sizeof c->err, "the flat state at alpha = %.8f is stable to the seed: nothing snaps", s->a);
        if (r) return r;
        s->released = 1;
        c->alpha_rel = s->a;
    }
    return SD_OK;
}

/* One cycle; c->x holds the flat state at alpha = 1 on entry and on return. The stages follow one
 * another through c->at.stage, so that a resumed run (c->resume) enters the stage of its checkpoint
 * and skips what leads into it. Returns SD_OK, or the failure's code (c->err). */
static sd_status cycle(cont_t *c)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    const double da = c->dalpha;
    cont_pos *s = &c->at;
    double *x = c->x, lam_d;
    sd_status r;
    if (!c->resume) {
        /* ---- the flat branch up ---- */
        c->up_phase = 1;
        s->stage = ST_FLAT_UP;
        s->a = 1.0;
        if ((r = flat_at(c, 1.0, 1.0, x, &s->lam))) return r;
        if (move_to(c, x)) return SD_ERROR;
        if (c->n == 0 && add_row(c, 1, 0, 0, s->lam, 0)) return SD_ERROR; /* (a later cycle starts where the last one ended) */
    }
    if (s->stage == ST_FLAT_UP) {
        if ((r = flat_up(c))) return r;
        /* never released (alpha_max below alpha_c,f): the flat branch back down, nothing snaps */
        s->stage = s->released ? ST_DOME : ST_FLAT_DOWN;
        if (s->released) {
            c->P.alpha = s->a;
            if (s->released == 1) c->dz_snap = sd_shape_height(c->m, c->P.x);
            /* the metric of the arclength: the x part weighted by ((alpha_max - 1) / 0.1)^2 / nv, so that
             * alpha across the cycle and an rms bead displacement of 0.1 R count alike, whatever the mesh
             * size and the swelling range (fig 11 scales alpha_max - 1 with h^2) */
            c->w_dome = pow((c->amax - 1.0) / 0.1, 2) / c->m->nv;
            sd_branch_set_weight(c->bd, c->w_dome);
        }
    }
    if (s->stage == ST_DOME) {
        /* ---- the dome branch: up to alpha_max, then down to its fold ---- */
        if ((r = dome_legs(c, sqrt(2.0) * da))) return r;
        s->a = c->P.alpha;
        if (sd_shape_height(c->m, c->P.x) < p->dz_flat) {
            /* the branch came back to the flat state itself (a supercritical bifurcation): nothing snaps */
            memcpy(x, c->P.x, sizeof(double) * (size_t)n3);
        } else {
            /* ---- the snap down, from the fold ---- */
            c->up_phase = 0;
            r = snap(c, c->P.x, 0, x, &lam_d);
            if (r == SD_SNAP_DECAYED) {
                /* which side of a fold is the flat one is clear for a dome, not for a shape whose mean z
                 * vanishes: the other side of the critical mode, once */
                c->down_flip = 1;
                r = snap(c, c->P.x, 0, x, &lam_d);
                c->down_flip = 0;
            }
            if (r == SD_SNAP_DECAYED) snprintf(c->err, sizeof c->err, "the fold state at alpha = %.8f is stable to the seed, on both sides of its critical mode", s->a);
            if (r) return r;
        }
        s->stage = ST_FLAT_DOWN;
    }
    /* ---- the flat branch down to alpha = 1 ---- */
    if (!c->resume) {
        c->up_phase = 0;
        if ((r = flat_at(c, s->a, s->a, x, NULL))) return r;
        s->k = (int)ceil((s->a - 1.0) / da - 1e-9) - 1;
    }
    for (; s->k >= 0; s->k--) {
        ckpt_point(c);
        const double an = 1.0 + s->k * da;
        if ((r = flat_at(c, s->a, an, x, &s->lam))) return r;
        sd_model_set_alpha(c->md, an);
        if (move_to(c, x)) return SD_ERROR;
        if (add_row(c, 0, 0, 0, s->lam, 0)) return SD_ERROR;
        s->a = an;
    }
    return SD_OK;
}

/* The continuation protocol's output: the swim/ columns, cycles/ (cyc, tauc), the first cycle's
 * shapes and the results (row0: the first cycle's rows). Returns 0, or non-zero (sd_h5_error). */
static int write_output(sd_h5 *h, const cont_t *c, const double *cyc, const double *tauc, int row0, int integrated, double ret_err)
{
    const sd_params *p = c->p;
    int rc = sd_swim_write_series(h, C_NCOL, c_name, c_unit, c_desc, c->col, (size_t)c->n, p->cycles, cyc, "tau_h", tauc, "eta R / k_out",
                                  "hydrodynamic time of this cycle's snaps");
    if (!rc && sd_swim_write_shapes(h, c->m, c->pos, c->fld, c->ns, c->col[C_ALPHA], c->col[C_T])) rc = 1;
    double later = 0;
    for (int k = 1; k < p->cycles; k++) later += cyc[k] / (p->cycles - 1);
    double dzmax = 0, tau = 0, zmax1 = -INFINITY;
    for (int r = 0; r < row0; r++) { dzmax = fmax(dzmax, c->col[C_DZ][r]); zmax1 = fmax(zmax1, c->col[C_ZCOM][r]); }
    for (int k = 0; k < p->cycles; k++) tau += tauc[k] / p->cycles;
    long rt[3];
    sd_stokes_rt_stats(&rt[0], &rt[1], &rt[2]);
    struct { const char *n; double v; const char *u, *d; } R[] = {
        {"dz_com_per_cycle", p->cycles > 1 ? later : cyc[0], "R", "net displacement per cycle (mean of cycles 2..N; cycle 1 if only one), negative = towards -z"},
        {"dz_com_cycle1", cyc[0], "R", "net displacement in the first cycle"},
        {"dz_com_cycle2_minus_cycle1", p->cycles > 1 && integrated > 1 ? cyc[1] - cyc[0] : NAN, "R", "cycle 2's net displacement minus cycle 1's, both integrated (0 for a deterministic protocol; not written when cycle 2 is cycle 1 repeated)"},
        {"cycle_return_error", ret_err, "R", "largest distance of a bead's shape position after cycle 1 from where cycle 1 started"},
        {"cycles_integrated", (double)integrated, "1", "cycles integrated (swim.periodic: the others are cycle 1 translated)"},
        {"dz_com_all_cycles", c->col[C_ZCOM][c->n - 1], "R", "net displacement after all swim.cycles cycles"},
        {"tau_h", tau, "eta R / k_out", "hydrodynamic time of the snaps per cycle, mean over cycles"},
        {"dz_max", dzmax, "R", "largest shape height in the first cycle"},
        {"z_com_max_cycle1", zmax1, "R", "largest z_com in the first cycle"},
        {"bead_radius", p->a_over_l0 * c->m->l0, "R", "bead radius a"},
        {"alpha_c_f", c->alpha_cf, "1", "where the flat branch loses stability (lambda_min = 0), from this run"},
        {"alpha_c3_f", c->alpha_c3f, "1", "the dome branch's fold (dalpha/ds = 0), from this run"},
        {"alpha_release", c->alpha_rel, "1", "where the flat state was released (swim.release)"},
        {"alpha_snap", c->alpha_rel, "1", "alpha of the snap up (= alpha_release)"},
        {"release_over_saddle", c->kl ? 1.0 : 0.0, "1", "1: released below alpha_c,f, where the flat state is stable: the disk crossed the saddle (the climb the relaxation reversed)"},
        {"climb_dz", c->climb_dz, "R", "release over the saddle: the frame's z displacement of the climb flat -> saddle (minus that of the relaxation saddle -> flat)"},
        {"barrier_at_release", c->barrier_rel, "k_out R^2", "release over the saddle: the barrier E_saddle - E_flat there"},
        {"dz_snap", c->dz_snap, "R", "shape height right after the snap up (the new state at the release alpha)"},
        {"lambda_fold", c->lam_fold, "k_out", "lowest Hessian eigenvalue at the located fold (0 at an exact fold)"},
        {"seed_axisymmetry", c->axi, "1", "fraction of the seeded mode's z norm in its ring averages (1: axisymmetric)"},
        {"seed_multiplicity", (double)c->seed_mult, "1", "modes in the seed's cluster of equal eigenvalues (2: a degenerate pair, resolved by the rule of modes.h)"},
        {"seed_gap", c->seed_gap, "1", "distance of the seed's eigenvalue to the nearest other computed eigenvalue, relative to its own"},
        {"unstable_modes_at_release", (double)c->n_unstable, "1", "negative Hessian eigenvalues of the released flat state (of the modes_computed lowest)"},
        {"modes_computed", (double)c->nev, "1", "the released flat state's lowest Hessian modes computed (the seed is chosen among them)"},
        {"snap_up_time", c->snap_up_t, "eta R / k_out", "hydrodynamic duration of the snap up (from the seed to arrival)"},
        {"snap_down_time", c->snap_dn_t, "eta R / k_out", "hydrodynamic duration of the snap down"},
        {"points", (double)c->n, "1", "rows written (branch points and snaps, all cycles)"},
        {"newton_iterations", (double)(c->newton_it + c->flat->fb.newton_it), "1", "Newton iterations in the whole run"},
        {"hessians", (double)(c->hessians + c->flat->fb.hessians), "1", "Hessians computed (the term-by-term Hessian of stability.h)"},
        {"bdf_steps", (double)c->bdf_steps, "1", "BDF steps of all snaps"},
        {"snap_stalls", (double)c->stalls, "1", "unstable equilibria the snaps passed within Newton's reach of (0: every snap went straight to a stable state)"},
        {"jacobians", (double)c->jacobians, "1", "Jacobians of all snaps (Hessian and dense mobility map each)"},
        {"wall_snaps", c->wall_snap, "s", "wall time of all snaps (BDF integration; the rest of the run is the branches)"},
        {"snaps_integrated", (double)c->snaps, "1", "snaps integrated"},
        {"secondary_snaps", (double)c->secondary, "1", "snaps from a followed branch that lost stability without a fold (all cycles)"},
        {"mobility_products", (double)sd_swimmer_products(c->sw), "1", "matrix-free mobility products (right-hand sides of the snaps)"},
        {"rigid_solves", (double)(rt[0] - c->rt0[0]), "1", "rigid translations of shape steps (chords, seeds, a snap's last stretch)"},
        {"rigid_cg_iterations", (double)(rt[1] - c->rt0[1]), "1", "conjugate gradient iterations of those rigid translations"},
        {"rigid_factorisations", (double)(rt[2] - c->rt0[2]), "1", "Cholesky factorisations of the mobility of those rigid translations (their preconditioner or direct solve)"},
    };
    for (size_t q = 0; q < sizeof R / sizeof R[0] && !rc; q++)
        if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) rc = 1;
    return rc;
}

/* Cycle cy of the continuation protocol (sd_cycler's integrate); *xc: the hydrodynamic time of its
 * snaps. Returns SD_OK, or the cycle's failure (err). */
static sd_status cont_cycle(void *s, int cy, double *xc, char *err, size_t errlen)
{
    cont_t *c = s;
    if (!c->resume) c->row0 = c->n;
    c->cycle = cy;
    sd_status r = cycle(c);
    if (r) { snprintf(err, errlen, "cycle %d: %s", cy + 1, c->err); return r; }
    double tau = 0;
    for (int r = c->row0; r < c->n; r++) tau += c->col[C_TAU][r];
    *xc = tau;
    return SD_OK;
}

sd_status sd_swim_continuation(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen)
{
    const sd_params *p = env->p;
    cont_t c = {.p = p, .m = env->m, .md = env->md, .sw = env->sw, .pr = env->pr, .rec = env->rec, .env = env, .climb_dz = NAN, .barrier_rel = NAN};
    c.n3 = 3 * c.m->nv;
    c.nev = 8;
    c.amax = p->swim_alpha_max;
    c.dalpha = (p->swim_alpha_max - 1.0) / p->swim_steps;
    c.alpha_cf = c.alpha_c3f = c.alpha_rel = c.dz_snap = c.axi = c.seed_gap = c.lam_fold = c.snap_up_t = c.snap_dn_t = NAN;
    sd_status rc = SD_OK;
    c.x = malloc(sizeof(double) * (size_t)c.n3);
    c.t = malloc(sizeof(double) * (size_t)c.n3);
    c.xs = malloc(sizeof(double) * (size_t)c.n3);
    c.lam = malloc(sizeof(double) * (size_t)(c.nev + 1));
    c.vec = malloc(sizeof(double) * (size_t)(c.nev + 1) * c.n3);
    int rings_bad = sd_rings_init(&c.rings, c.m, p->n_B / 4 > 4 ? p->n_B / 4 : 4);
    double *cyc = calloc((size_t)p->cycles, sizeof(double)), *tauc = calloc((size_t)p->cycles, sizeof(double));
    c.xprev = malloc(sizeof(double) * (size_t)c.n3);
    /* (zeroed: a checkpoint writes them whole, before they are all set) */
    c.xd = calloc((size_t)c.n3 * 4, sizeof(double));
    c.vdome = calloc((size_t)c.n3, sizeof(double));
    /* the swimmer's shape, the Hessians' points, the cycle's start, the rigid translation's shape and solutions */
    c.ck.xr = calloc((size_t)c.n3 * (CK_NB + 6), sizeof(double));
    int *cstart = calloc((size_t)(p->cycles + 1), sizeof(int));
    if (!c.x || !c.t || !c.xs || !c.lam || !c.vec || !cyc || !tauc || rings_bad || !c.xprev || !c.xd || !c.vdome || !c.ck.xr || !cstart) {
        snprintf(err, errlen, "out of memory");
        rc = SD_ERROR;
        goto done;
    }
    c.P = (sd_bpoint){0, 0, c.xd, c.xd + c.n3};
    c.Q = (sd_bpoint){0, 0, c.xd + 2 * c.n3, c.xd + 3 * c.n3};
    for (int q = 0; q < CK_NB; q++) c.ck.hx[q] = c.ck.xr + (size_t)(q + 1) * c.n3;
    c.ck.rt_xf = c.ck.xr + (size_t)(CK_NB + 2) * c.n3;
    c.ck.rt_w = c.ck.rt_xf + c.n3;
    /* the flat branch's tangent from the full Hessian of the last flat point (bd's: at a flat state it is
     * block-diagonal, and g_alpha has no z part, so the tangent stays in the plane); its own Hessian only
     * steers its Newton (chord); one eigenvalue per point. bd also follows the dome branch. */
    c.flat = sd_flatinst_create(c.md, SD_FLAT_TANGENT_FULL, 1, p->newton_tol);
    if (!c.flat) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    c.bf = c.flat->fb.held;
    c.bd = c.flat->fb.full;
    sd_swimmer_set_progress(c.sw, c.pr);
    /* the chords' rigid translations by conjugate gradients preconditioned by an earlier chord's factor
     * (stokes.h: sd_stokes_rigid_translation_warm): consecutive chords are nearby shapes */
    sd_swimmer_set_rigid_warm(c.sw, 1);
    sd_stokes_rt_stats(&c.rt0[0], &c.rt0[1], &c.rt0[2]);
    sd_swimmer_com(c.sw, c.com0);
    memcpy(c.x, sd_swimmer_shape(c.sw), sizeof(double) * (size_t)c.n3);
    const sd_cycler C = {&c, cont_cycle, c.col, C_NCOL, &c.n, &c.cap, C_T, C_ZCOM, -1, 1.0, 1, 0, c.n3};
    sd_cycles_info ci = {.cstart = cstart, .xstart = c.ck.xr + (size_t)(CK_NB + 1) * c.n3}; /* (the driver's cycle start: in the checkpoint) */
    c.ci = &ci; c.cyc = cyc; c.tauc = tauc;
    if (sd_ckpt_resuming() && ckpt_resume(&c) < 0) { snprintf(err, errlen, "%s", c.err); rc = SD_ERROR; goto done; }
    c.last_ck = sd_wall_time();
    if ((rc = sd_swim_cycles(p, c.sw, c.pr, &C, cyc, tauc, &ci, err, errlen))) goto done;
    const int row0 = cstart[1] + 1, integrated = ci.integrated;
    const double ret_err = ci.ret_first;
    if (write_output(h, &c, cyc, tauc, row0, integrated, ret_err)) { snprintf(err, errlen, "%s", sd_h5_error(h)); rc = SD_ERROR; }
done:
    sd_flatinst_free(c.flat);
    sd_kl_free(c.kl);
    for (int k = 0; k < C_NCOL; k++) free(c.col[k]);
    free(c.pos); free(c.fld); free(c.x); free(c.t); free(c.xs); free(c.lam); free(c.vec); free(cyc); free(tauc);
    free(c.xprev); free(c.xd); free(c.vdome); free(c.ck.xr); free(cstart);
    sd_rings_free(&c.rings);
    return rc;
}
