/* swimcont: the continuation protocol of the swimming disk and its core (branch.c).
 *
 * The branch core: Newton converges, the natural tangent is the derivative of the equilibrium
 * (against central differences of Newton solutions), a pseudo-arclength step lands on the branch,
 * the fold is located with lambda_min ~ 0. The snap: the dense mobility map reproduces the
 * matrix-free velocities, and the BDF snap agrees with small-step explicit Euler. The protocol:
 * reciprocity (no hysteresis, no net motion), the net per cycle converging in the alpha step at its
 * observed order, cycle 2 = cycle 1, the branch ends equal to the static analysis, and the 9-bead
 * prefactor of fig 11 within 15 % of the published 0.022. Every check prints what it measured. */
#include "tests.h"
#include "branch.h"
#include "modes.h"
#include "relax.h"
#include "swim.h"
#include "swim_shared.h"
#include "tasks.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* fig 10's framed disk on the n_B = 24 mesh (its draft quality), dry or with beads */
static sd_params fig10_params(void)
{
    sd_params p;
    memset(&p, 0, sizeof p);
    p.n_B = 24; p.R_in = 0.5; p.k_ratio = 1.0; p.gamma_FvK = 1066.0; p.kappa_from_in = 0;
    p.framed = 1; p.frame_slope = 0; p.attraction = 1; p.lj_epsilon = 3.979e-7; p.lj_sigma = 0.01; p.R_c = 0.2;
    p.lj_weight_star = 0; p.swell_mode = 1; p.a_over_l0 = 0.1; p.mobility = 0;
    return p;
}

START_TEST(test_branch_tangent)
{
    sd_params p = fig10_params();
    sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_stokes st;
    char err[256];
    ck_assert_int_eq(sd_swim_setup(&p, 1, &m, &md, &sw, &st, err, sizeof err), 0);
    sd_branch *b = sd_branch_create(md, NULL);
    const int n3 = 3 * m->nv;
    double *x = malloc(sizeof(double) * n3), *xp = malloc(sizeof(double) * n3), *xm = malloc(sizeof(double) * n3), *t = malloc(sizeof(double) * n3);
    /* a domed equilibrium at alpha = 1.02: bend the disk, Newton */
    const double a = 1.02, d = 1e-5;
    for (int i = 0; i < m->nv; i++) {
        double r2 = m->x0[3 * i] * m->x0[3 * i] + m->x0[3 * i + 1] * m->x0[3 * i + 1];
        x[3 * i] = m->x0[3 * i]; x[3 * i + 1] = m->x0[3 * i + 1]; x[3 * i + 2] = md->fixed[3 * i] ? 0.0 : 0.2 * (1 - r2);
    }
    sd_newton_info ni;
    ck_assert_int_eq(sd_relax(md, x, md->fixed, 1e-6, 20000, &(sd_relax_info){0}) == SD_ERROR, 0);
    ck_assert_int_eq(sd_branch_newton(b, a, x, 1e-11, 30, &ni, err, sizeof err), 0);
    printf("MEASURED: Newton from an L-BFGS state (|g| < 1e-6) to |g| = %.2e in %d iterations, %d Hessians\n", ni.gnorm, ni.iter, ni.hessians);
    ck_assert_int_le(ni.iter, 6);
    ck_assert_int_eq(sd_branch_tangent(b, a, x, t, err, sizeof err), 0);
    memcpy(xp, x, sizeof(double) * n3); memcpy(xm, x, sizeof(double) * n3);
    ck_assert_int_eq(sd_branch_newton(b, a + d, xp, 1e-12, 30, &ni, err, sizeof err), 0);
    ck_assert_int_eq(sd_branch_newton(b, a - d, xm, 1e-12, 30, &ni, err, sizeof err), 0);
    double emax = 0, tmax = 0;
    for (int k = 0; k < n3; k++) { emax = fmax(emax, fabs((xp[k] - xm[k]) / (2 * d) - t[k])); tmax = fmax(tmax, fabs(t[k])); }
    printf("MEASURED: tangent dx*/dalpha against central differences of Newton solutions: max error %.3e of max %.3e\n", emax, tmax);
    ck_assert(emax < 1e-4 * tmax);
    /* a pseudo-arclength step lands on the branch: g = 0 and the arclength condition */
    sd_bpoint P = {a, 0, x, t}, Q = {0, 0, xp, xm};
    sd_branch_hessian(b, a, x, err, sizeof err);
    ck_assert_int_eq(sd_branch_orient(b, &P, NULL, +1, err, sizeof err), 0);
    ck_assert_int_eq(sd_branch_arc_step(b, &P, 2e-3, &Q, 1e-11, &ni, err, sizeof err), 0);
    printf("MEASURED: arclength step 2e-3 from alpha %.4f to %.6f, |g| = %.2e, %d chord iterations\n", a, Q.alpha, ni.gnorm, ni.iter);
    ck_assert(Q.alpha > a && ni.gnorm < 1e-11);
    free(x); free(xp); free(xm); free(t);
    sd_branch_free(b);
    sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
}
END_TEST

START_TEST(test_mobility_map)
{
    sd_params p = fig10_params();
    sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_stokes st;
    char err[256];
    ck_assert_int_eq(sd_swim_setup(&p, 1, &m, &md, &sw, &st, err, sizeof err), 0);
    const int n3 = 3 * m->nv, nf = sd_swimmer_nfree(sw), mm = 3 * nf, dim = mm + 3;
    /* a bent state with forces: alpha 1.05, shape z = 0.1 (1 - r^2) */
    sd_model_set_alpha(md, 1.05);
    double *xr = sd_swimmer_shape(sw);
    for (int i = 0; i < m->nv; i++) {
        double r2 = m->x0[3 * i] * m->x0[3 * i] + m->x0[3 * i + 1] * m->x0[3 * i + 1];
        if (!md->fixed[3 * i]) xr[3 * i + 2] = 0.1 * (1 - r2);
    }
    double *P = malloc(sizeof(double) * (size_t)dim * mm), *v = malloc(sizeof(double) * n3), *f = malloc(sizeof(double) * n3), *g = malloc(sizeof(double) * n3), U[3];
    ck_assert_int_eq(sd_swimmer_mobility_map(sw, P, err, sizeof err), 0);
    ck_assert_int_eq(sd_swimmer_velocity(sw, v, U, f, NULL), 0);
    sd_model_energy(md, xr, g, NULL);
    /* P applied to the free forces -g_F */
    double emax = 0, vmax = 0;
    int j = 0;
    double *ff = malloc(sizeof(double) * mm);
    for (int i = 0; i < m->nv; i++) if (!md->fixed[3 * i]) for (int c = 0; c < 3; c++) ff[j++] = -g[3 * i + c];
    int r = 0;
    for (int i = 0; i < m->nv; i++) {
        if (md->fixed[3 * i]) continue;
        for (int c = 0; c < 3; c++, r++) {
            double s = 0;
            for (int q = 0; q < mm; q++) s += P[r + (size_t)q * dim] * ff[q];
            emax = fmax(emax, fabs(s - v[3 * i + c])); vmax = fmax(vmax, fabs(v[3 * i + c]));
        }
    }
    for (int c = 0; c < 3; c++) {
        double s = 0;
        for (int q = 0; q < mm; q++) s += P[mm + c + (size_t)q * dim] * ff[q];
        emax = fmax(emax, fabs(s - U[c]));
    }
    printf("MEASURED: dense mobility map against the matrix-free velocities: max difference %.3e of max %.3e\n", emax, vmax);
    ck_assert(emax < 1e-10 * vmax);
    free(P); free(v); free(f); free(g); free(ff);
    sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
}
END_TEST

/* the BDF snap from a seeded flat state against explicit Euler with a small step (then Newton and
 * the same kinematic bridge), on the n_B = 24 disk at alpha = 1.02 (well past alpha_c,f: a fast snap) */
START_TEST(test_snap_bdf_euler)
{
    sd_params p = fig10_params();
    sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_stokes st;
    char err[512];
    ck_assert_int_eq(sd_swim_setup(&p, 1, &m, &md, &sw, &st, err, sizeof err), 0);
    const int n3 = 3 * m->nv;
    const double a = 1.02;
    sd_branch *b = sd_branch_create(md, NULL);
    int *held = malloc(sizeof(int) * n3);
    for (int k = 0; k < n3; k++) held[k] = md->fixed[k] || k % 3 == 2;
    sd_branch *bf = sd_branch_create(md, held);
    double *x = malloc(sizeof(double) * n3), *xs = malloc(sizeof(double) * n3), *x1 = malloc(sizeof(double) * n3), lam[8], *vec = malloc(sizeof(double) * 8 * n3);
    memcpy(x, m->x0, sizeof(double) * n3);
    sd_newton_info ni;
    ck_assert_int_eq(sd_branch_newton(bf, a, x, 1e-12, 40, &ni, err, sizeof err), 0);
    /* the seed of the swim task: the most axisymmetric unstable mode (the dome's). The lowest mode
     * here is a degenerate pair with angular dependence; a snap seeded along it passes close to
     * non-axisymmetric saddles, and where it leaves them is set by rounding (test_snap_stall). */
    ck_assert_int_eq(sd_branch_modes(b, a, x, 8, lam, vec, err, sizeof err), 0);
    ck_assert(lam[0] < 0);
    sd_rings rings;
    ck_assert_int_eq(sd_rings_init(&rings, m, 6), 0);
    sd_seed_info sel;
    ck_assert_msg(sd_seed_select(&rings, n3, 8, 7, lam, vec, SD_SEED_AXISYMMETRIC, 1, vec, &sel, err, sizeof err) == 0, "%s", err);
    printf("MEASURED: seed at alpha %.3f: mode %d of %d unstable, lambda %.10e, %d-fold, relative gap %.2e, axisymmetry %.4f\n", a, sel.first,
           sel.unstable, sel.lambda, sel.size, sel.gap, sel.axisymmetry);
    ck_assert(sel.axisymmetry > 0.99 && sel.size == 1);
    sd_rings_free(&rings);
    double vmax = 0;
    for (int k = 0; k < n3; k++) vmax = fmax(vmax, fabs(vec[k]));
    for (int k = 0; k < n3; k++) x1[k] = x[k] + 1e-3 * vec[k] / vmax;
    double Zr[3], com0[3], com1[3], com2[3];
    double *xr0 = malloc(sizeof(double) * n3);
    /* the common start: the seeded shape reached by kinematics from the flat state */
    memcpy(sd_swimmer_shape(sw), x, sizeof(double) * n3);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, x1, 1, err, sizeof err), 0);
    sd_swimmer_get_state(sw, xr0, Zr);
    sd_swimmer_com(sw, com0);
    sd_snap_info si;
    sd_status r = sd_swimmer_snap(sw, b, 1e-10, x, 1e-10, 1e-7, 1000000, xs, &si, NULL, NULL, err, sizeof err);
    ck_assert_msg(r == SD_OK, "%s", err);
    sd_swimmer_com(sw, com1);
    /* Euler from the same start until the forces are small, then Newton and the same bridge */
    sd_swimmer_set_state(sw, xr0, Zr);
    sd_relax_dyn_info di;
    r = sd_swimmer_relax(sw, SD_INT_EULER, 0.02, 1e-7, 1e-9, 100000000, &di, err, sizeof err);
    ck_assert_msg(r == SD_OK, "%s", err);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, xs, 1, err, sizeof err), 0);
    sd_swimmer_com(sw, com2);
    const double dz_bdf = com1[2] - com0[2], dz_eul = com2[2] - com0[2];
    printf("MEASURED: snap at alpha %.3f (n_B 24): z_CoM moves %.8e R by BDF (%ld steps, %ld Jacobians, t = %.4g), %.8e R by Euler dt 0.02 "
           "(%ld steps), relative difference %.2e\n", a, dz_bdf, si.steps, si.jacobians, si.t, dz_eul, di.steps, fabs(dz_bdf - dz_eul) / fabs(dz_eul));
    ck_assert(fabs(dz_bdf - dz_eul) < 1e-3 * fabs(dz_eul));
    ck_assert_int_eq(si.stalls, 0);
    free(x); free(xs); free(x1); free(vec); free(held); free(xr0);
    sd_branch_free(b); sd_branch_free(bf);
    sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
}
END_TEST

/* The fixture of the seed tests: the flat state at alpha = 1.02 of fig 10's n_B = 24 disk, its 8
 * lowest modes (+1 to close the last cluster) and the rings of the axisymmetric part. */
typedef struct {
    sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_branch *b;
    double *x, *vec, lam[9];
    sd_rings rings;
    int n3;
} flat_fix;

static void flat_open(flat_fix *f)
{
    sd_params p = fig10_params();
    sd_stokes st;
    char err[512];
    ck_assert_int_eq(sd_swim_setup(&p, 1, &f->m, &f->md, &f->sw, &st, err, sizeof err), 0);
    const int n3 = f->n3 = 3 * f->m->nv;
    int *held = malloc(sizeof(int) * n3);
    for (int k = 0; k < n3; k++) held[k] = f->md->fixed[k] || k % 3 == 2;
    sd_branch *bf = sd_branch_create(f->md, held);
    f->b = sd_branch_create(f->md, NULL);
    f->x = malloc(sizeof(double) * n3);
    f->vec = malloc(sizeof(double) * 9 * n3);
    memcpy(f->x, f->m->x0, sizeof(double) * n3);
    sd_newton_info ni;
    ck_assert_int_eq(sd_branch_newton(bf, 1.02, f->x, 1e-12, 40, &ni, err, sizeof err), 0);
    ck_assert_msg(sd_branch_modes(f->b, 1.02, f->x, 9, f->lam, f->vec, err, sizeof err) == 0, "%s", err);
    ck_assert_int_eq(sd_rings_init(&f->rings, f->m, 6), 0);
    sd_branch_free(bf);
    free(held);
}

static void flat_close(flat_fix *f)
{
    free(f->x); free(f->vec);
    sd_rings_free(&f->rings);
    sd_branch_free(f->b);
    sd_swimmer_free(f->sw); sd_model_free(f->md); sd_mesh_free(f->m);
}

/* The seed is a function of the eigenspaces, not of the basis the eigensolver returns: every pair of
 * equal eigenvalues rotated by an angle and its signs flipped (as another BLAS kernel may return it)
 * gives the same seed under each rule, and the same spread over the lowest modes. */
START_TEST(test_seed_basis_invariance)
{
    flat_fix F;
    flat_open(&F);
    const int n3 = F.n3;
    const double *lam = F.lam, *vec = F.vec;
    const sd_rings *rings = &F.rings;
    double *w = malloc(sizeof(double) * 9 * n3), *v0 = malloc(sizeof(double) * n3), *v1 = malloc(sizeof(double) * n3);
    char err[256];
    int pairs = 0;
    for (int k = 0; k + 1 < 9; k++) if (fabs(lam[k + 1] - lam[k]) < 1e-9 * fabs(lam[k])) pairs++;
    for (int rule = 0; rule < 3; rule++) {
        sd_seed_info i0, i1;
        ck_assert_msg(sd_seed_select(rings, n3, 9, 8, lam, vec, (sd_seed_rule)rule, rule != SD_SEED_LOWEST, v0, &i0, err, sizeof err) == 0, "%s", err);
        double worst = 0;
        for (int trial = 0; trial < 4; trial++) {
            memcpy(w, vec, sizeof(double) * 9 * n3);
            for (int k = 0; k + 1 < 9; k++) {
                if (!(fabs(lam[k + 1] - lam[k]) < 1e-9 * fabs(lam[k]))) continue;
                const double th = 0.4 + 1.3 * trial + 0.7 * k, c = cos(th), sn = sin(th), sg = trial % 2 ? -1.0 : 1.0;
                for (int q = 0; q < n3; q++) {
                    const double a = vec[(size_t)k * n3 + q], bb = vec[(size_t)(k + 1) * n3 + q];
                    w[(size_t)k * n3 + q] = sg * (c * a - sn * bb);
                    w[(size_t)(k + 1) * n3 + q] = c * bb + sn * a;
                }
                k++;
            }
            for (int k = 0; k < 9; k++) if (trial == 3 && k % 2) for (int q = 0; q < n3; q++) w[(size_t)k * n3 + q] = -w[(size_t)k * n3 + q];
            ck_assert_msg(sd_seed_select(rings, n3, 9, 8, lam, w, (sd_seed_rule)rule, rule != SD_SEED_LOWEST, v1, &i1, err, sizeof err) == 0, "%s", err);
            ck_assert_int_eq(i1.first, i0.first);
            for (int q = 0; q < n3; q++) worst = fmax(worst, fabs(v1[q] - v0[q]));
        }
        printf("MEASURED: seed rule %d: mode %d (%d-fold, axisymmetry %.4f); over 4 rotated and sign-flipped bases of the %d equal pairs "
               "the seed moves by at most %.2e\n", rule, i0.first, i0.size, i0.axisymmetry, pairs, worst);
        ck_assert(worst < 1e-10);
    }
    ck_assert_int_ge(pairs, 2);
    /* the spread over the eight lowest modes (swim.bias_modes) likewise */
    int used0, used1;
    ck_assert_msg(sd_modes_spread(rings, n3, 9, 8, lam, vec, v0, &used0, err, sizeof err) == 0, "%s", err);
    double worst = 0;
    for (int trial = 0; trial < 3; trial++) {
        memcpy(w, vec, sizeof(double) * 9 * n3);
        for (int k = 0; k + 1 < 9; k++) {
            if (!(fabs(lam[k + 1] - lam[k]) < 1e-9 * fabs(lam[k]))) continue;
            const double th = 0.9 + 1.1 * trial + 0.3 * k, c = cos(th), sn = sin(th);
            for (int q = 0; q < n3; q++) {
                const double a = vec[(size_t)k * n3 + q], bb = vec[(size_t)(k + 1) * n3 + q];
                w[(size_t)k * n3 + q] = -(c * a - sn * bb);
                w[(size_t)(k + 1) * n3 + q] = c * bb + sn * a;
            }
            k++;
        }
        for (int k = 0; k < 9; k++) if (trial == 2 && k % 2) for (int q = 0; q < n3; q++) w[(size_t)k * n3 + q] = -w[(size_t)k * n3 + q];
        ck_assert_msg(sd_modes_spread(rings, n3, 9, 8, lam, w, v1, &used1, err, sizeof err) == 0, "%s", err);
        ck_assert_int_eq(used1, used0);
        for (int q = 0; q < n3; q++) worst = fmax(worst, fabs(v1[q] - v0[q]));
    }
    printf("MEASURED: the spread over the %d lowest modes (axisymmetry %.4f): over 3 rotated and sign-flipped bases it moves by at most %.2e\n",
           used0, sd_mode_axisymmetry(rings, v0), worst);
    ck_assert_int_ge(used0, 8);
    ck_assert(worst < 1e-10);
    free(w); free(v0); free(v1);
    flat_close(&F);
}
END_TEST

/* one snap from the flat state x along v (max-norm 1e-3 R); returns the net z_CoM motion */
static double snap_from(sd_swimmer *sw, sd_branch *b, const double *x, const double *v, int n3, sd_snap_info *si)
{
    char err[512];
    double *x1 = malloc(sizeof(double) * n3), *xs = malloc(sizeof(double) * n3), vmax = 0, c0[3], c1[3];
    for (int k = 0; k < n3; k++) vmax = fmax(vmax, fabs(v[k]));
    for (int k = 0; k < n3; k++) x1[k] = x[k] + 1e-3 * v[k] / vmax;
    memcpy(sd_swimmer_shape(sw), x, sizeof(double) * n3);
    sd_swimmer_com(sw, c0);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, x1, 1, err, sizeof err), 0);
    sd_status r = sd_swimmer_snap(sw, b, 1e-10, x, 1e-10, 1e-7, 1000000, xs, si, NULL, NULL, err, sizeof err);
    ck_assert_msg(r == SD_OK, "%s", err);
    sd_swimmer_com(sw, c1);
    free(x1); free(xs);
    return c1[2] - c0[2];
}

/* The lowest mode here is a pair with angular dependence, and every combination of it keeps a
 * symmetry of the lattice that the dome lacks (z_CoM stays 0 to rounding): the snap it starts stays
 * in the subspace of that symmetry until it runs into a non-axisymmetric saddle, where the forces
 * all but vanish and rounding decides where the disk goes next. The snap must count that as a stall,
 * both from the pair's most axisymmetric combination and from the seed modes.h picks (the
 * projection of a field without symmetry, which cannot break a symmetry the whole pair keeps:
 * swim.seed_break can). */
START_TEST(test_snap_stall)
{
    flat_fix F;
    flat_open(&F);
    const int n3 = F.n3;
    const double *lam = F.lam, *vec = F.vec, *x = F.x;
    const sd_rings *rings = &F.rings;
    char err[512];
    double *v = malloc(sizeof(double) * n3), *vs = malloc(sizeof(double) * n3);
    sd_seed_info sel;
    ck_assert_msg(sd_seed_select(rings, n3, 9, 1, lam, vec, SD_SEED_LOWEST, 1, v, &sel, err, sizeof err) == 0, "%s", err);
    ck_assert_int_eq(sel.size, 2);
    /* the most axisymmetric combination of the pair (pure z, orthonormal: a quadratic form in the angle) */
    const double *v0 = vec, *v1 = vec + n3;
    for (int k = 0; k < n3; k++) vs[k] = (v0[k] + v1[k]) / sqrt(2.0);
    const double qa = sd_mode_axisymmetry(rings, v0), qb = sd_mode_axisymmetry(rings, v1), qc = sd_mode_axisymmetry(rings, vs) - 0.5 * (qa + qb);
    const double th = 0.5 * atan2(2 * qc, qa - qb);
    for (int k = 0; k < n3; k++) vs[k] = cos(th) * v0[k] + sin(th) * v1[k];
    sd_snap_info s1, s2;
    const double dz_sym = snap_from(F.sw, F.b, x, vs, n3, &s1);
    printf("MEASURED: snap seeded along the pair's most axisymmetric combination (axisymmetry %.4f): %d stall(s), the closest at t = %.4g "
           "with |grad E| = %.2e, lambda %.3e; arrived at t = %.4g after %ld BDF steps, z_CoM %.6e R\n", sd_mode_axisymmetry(rings, vs), s1.stalls,
           s1.stall_t, s1.stall_force, s1.stall_lambda, s1.t, s1.steps, dz_sym);
    ck_assert_int_ge(s1.stalls, 1);
    ck_assert(s1.stall_lambda < 0);
    const double dz_gen = snap_from(F.sw, F.b, x, v, n3, &s2);
    printf("MEASURED: snap seeded along the selected representative (axisymmetry %.4f): %d stall(s) (lambda %.3e, |grad E| %.2e at t = %.4g), "
           "arrived at t = %.4g after %ld BDF steps, z_CoM %.8e R\n", sel.axisymmetry, s2.stalls, s2.stall_lambda, s2.stall_force, s2.stall_t, s2.t, s2.steps, dz_gen);
    ck_assert_int_ge(s2.stalls, 1);
    free(v); free(vs);
    flat_close(&F);
}
END_TEST

/* one swim run of fig 10's scene at draft quality with overrides; returns the named result */
static double swim_run(const char *dir, const char *tag, const char *sets, const char *name)
{
    char args[1024], log[8192], out[512];
    snprintf(out, sizeof out, "%s/%s.h5", dir, tag);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=continuation %s", out, sets);
    int rc = sd_test_run(args, log, sizeof log);
    ck_assert_msg(rc == 0, "snapdisk %s failed: %s", args, log);
    return sd_test_result(out, name);
}

START_TEST(test_reciprocity_and_order)
{
    char dir[256];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimcont");
    /* the hysteretic cycle at three alpha steps (two cycles each, both integrated: the second is the reading) */
    const int steps[3] = {25, 50, 100};
    double net[3], c21[3];
    for (int k = 0; k < 3; k++) {
        char sets[128], tag[32];
        snprintf(sets, sizeof sets, "--set swim.cycles=2 --set swim.periodic=false --set swim.steps=%d", steps[k]);
        snprintf(tag, sizeof tag, "s%d", steps[k]);
        net[k] = swim_run(dir, tag, sets, "dz_com_per_cycle");
        char f[300];
        snprintf(f, sizeof f, "%s/%s.h5", dir, tag);
        c21[k] = sd_test_result(f, "dz_com_cycle2_minus_cycle1");
    }
    const double p = log2(fabs(net[0] - net[1]) / fabs(net[1] - net[2]));
    const double rich = net[2] + (net[2] - net[1]) / (pow(2.0, p) - 1.0);
    printf("MEASURED: net per cycle at 25, 50, 100 alpha steps: %.6e %.6e %.6e R; observed order %.2f, Richardson %.6e R; "
           "cycle 2 - cycle 1: %.1e %.1e %.1e R\n", net[0], net[1], net[2], p, rich, c21[0], c21[1], c21[2]);
    ck_assert(p > 1.5 && p < 3.0);
    ck_assert(fabs(net[2] - rich) < 0.02 * fabs(rich));
    /* deterministic: the cycles differ only by what the Newton and BDF tolerances leave (1e-10) */
    for (int k = 0; k < 3; k++) ck_assert(fabs(c21[k]) < 1e-3 * fabs(net[k]));
    /* no hysteresis: no attraction (a supercritical bifurcation), or a cycle that never leaves the flat branch */
    const double e0 = swim_run(dir, "eps0", "--set swim.cycles=1 --set swim.steps=100 --set frame.epsilon=0", "dz_com_per_cycle");
    const double low = swim_run(dir, "low", "--set swim.cycles=1 --set swim.steps=100 --set swim.alpha_max=1.003", "dz_com_per_cycle");
    printf("MEASURED: net per cycle without hysteresis at 100 steps: eps = 0: %.3e R (%.2e of the hysteretic net), alpha_max = 1.003 < alpha_c,f: %.3e R\n",
           e0, fabs(e0 / net[2]), low);
    ck_assert(fabs(e0) < 1e-3 * fabs(net[2]));
    ck_assert(fabs(low) < 1e-12);
    sd_test_rmtree(dir);
}
END_TEST

/* the branch ends of the swim task against the static analysis of the dry disk at the same
 * parameters: the critical task's alpha_c,f and a kick sweep (fig 8's method) with a fine step */
START_TEST(test_branch_ends_static)
{
    char dir[256], args[2048], log[8192], scene[300], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimcont_ends");
    const double acf = swim_run(dir, "sw", "--set swim.cycles=1", "alpha_c_f");
    char f[300];
    snprintf(f, sizeof f, "%s/sw.h5", dir);
    const double ac3 = sd_test_result(f, "alpha_c3_f");
    snprintf(scene, sizeof scene, "%s/sweep.cfg", dir);
    FILE *fp = fopen(scene, "w");
    ck_assert_ptr_nonnull(fp);
    fprintf(fp, "task = \"sweep\";\nmesh = { n_B = 24; };\nmaterial = { k_in_over_k_out = 1.0; gamma_FvK = 1066.0; };\n"
                "swelling = { mode = \"homogeneous\"; };\n"
                "frame = { enabled = true; hold = \"pinned\"; attraction = true; epsilon = 3.979e-7; sigma = 0.01; R_c = 0.2; weight = \"vertex_area\"; };\n"
                "relax = { delta_max = 1e-4; seed = 1; grad_tol = 1e-10; };\n"
                "sweep = { d_alpha = 2e-5; alpha_max = 1.0045; alpha_min = 1.0; hessian = false; save_shapes = false; };\n");
    fclose(fp);
    snprintf(out, sizeof out, "%s/sweep.h5", dir);
    snprintf(args, sizeof args, "run %s -o %s --threads 1 --quiet", scene, out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double s_cf = sd_test_result(out, "alpha_c_f"), s_c3 = sd_test_result(out, "alpha_c3_f");
    printf("MEASURED: alpha_c,f: swim %.8f, static %.8f (diff %.1e); alpha_c3,f: swim fold %.8f, kick sweep (d_alpha 2e-5) %.8f (diff %.1e)\n",
           acf, s_cf, fabs(acf - s_cf), ac3, s_c3, fabs(ac3 - s_c3));
    ck_assert(fabs(acf - s_cf) < 1e-4);
    ck_assert(fabs(ac3 - s_c3) < 1e-4);
    sd_test_rmtree(dir);
}
END_TEST

/* A release below alpha_c,f (swim.release_alpha in the band, the flat state stable) crosses the
 * saddle: the climb's displacement is the relaxation saddle -> flat reversed. Towards alpha_c,f the
 * saddle merges with the flat state, so the climb vanishes linearly (transcritical: the saddle's
 * distance ~ alpha_c,f - alpha) and the net per cycle tends to the release at alpha_c,f itself. */
START_TEST(test_release_over_saddle)
{
    char dir[256], f[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimcont_saddle");
    const double net_inst = swim_run(dir, "inst", "--set swim.cycles=2 --set swim.permeability=false", "dz_com_per_cycle");
    snprintf(f, sizeof f, "%s/inst.h5", dir);
    const double acf = sd_test_result(f, "alpha_c_f"), a3 = sd_test_result(f, "alpha_c3_f"), B = acf - a3;
    const double fr[2] = {0.01, 0.001};
    double net[2], climb[2];
    for (int i = 0; i < 2; i++) {
        char sets[300], tag[16];
        snprintf(tag, sizeof tag, "s%d", i);
        snprintf(sets, sizeof sets, "--set swim.cycles=2 --set swim.permeability=false --set swim.release=alpha --set swim.release_alpha=%.12f", acf - fr[i] * B);
        net[i] = swim_run(dir, tag, sets, "dz_com_per_cycle");
        snprintf(f, sizeof f, "%s/%s.h5", dir, tag);
        climb[i] = sd_test_result(f, "climb_dz");
        ck_assert(sd_test_result(f, "release_over_saddle") == 1);
    }
    printf("MEASURED: release over the saddle at alpha_c,f - (0.01, 0.001) of the band: net per cycle %.5e, %.5e against %.5e released at alpha_c,f "
           "(%.2g, %.2g relative); the climb's displacement %.4e, %.4e R (ratio %.3f)\n", net[0], net[1], net_inst,
           fabs(net[0] / net_inst - 1), fabs(net[1] / net_inst - 1), climb[0], climb[1], climb[0] / climb[1]);
    ck_assert_msg(fabs(net[1] / net_inst - 1) < 0.01, "net %g against %g", net[1], net_inst);
    ck_assert_msg(fabs(climb[0] / climb[1] - 10) < 0.5, "climb ratio %g", climb[0] / climb[1]);
    sd_test_rmtree(dir);
}
END_TEST

/* fig 11's 9-bead prefactor: |dz_CoM| = c dz^3 fitted (least squares) for dz <= 0.2 R */
START_TEST(test_bead9_prefactor)
{
    char dir[256], args[1024], log[4096], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_b9c");
    const double dz[4] = {0.05, 0.1, 0.15, 0.2};
    double sxy = 0, sxx = 0, y[4];
    for (int k = 0; k < 4; k++) {
        snprintf(out, sizeof out, "%s/b%d.h5", dir, k);
        snprintf(args, sizeof args, "run figures/fig-13/scene.cfg -o %s --quiet --set beads9.dz=%g", out, dz[k]);
        ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
        y[k] = fabs(sd_test_result(out, "dz_com_per_cycle"));
        sxy += y[k] * pow(dz[k], 3); sxx += pow(dz[k], 6);
    }
    const double c = sxy / sxx;
    printf("MEASURED: 9-bead |dz_CoM| at dz 0.05..0.2 R: %.3e %.3e %.3e %.3e R; fitted c = %.4f (published 0.022, %.1f %% off; tolerance 15 %%)\n",
           y[0], y[1], y[2], y[3], c, 100 * fabs(c - 0.022) / 0.022);
    ck_assert(fabs(c - 0.022) < 0.15 * 0.022);
    sd_test_rmtree(dir);
}
END_TEST

Suite *suite_swimcont(void)
{
    Suite *s = suite_create("swimcont");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_branch_tangent);
    tcase_add_test(tc, test_mobility_map);
    tcase_add_test(tc, test_snap_bdf_euler);
    tcase_add_test(tc, test_seed_basis_invariance);
    tcase_add_test(tc, test_snap_stall);
    suite_add_tcase(s, tc);
    TCase *tp = tcase_create("protocol");
    tcase_set_timeout(tp, 1800);
    tcase_add_test(tp, test_reciprocity_and_order);
    tcase_add_test(tp, test_branch_ends_static);
    tcase_add_test(tp, test_release_over_saddle);
    tcase_add_test(tp, test_bead9_prefactor);
    suite_add_tcase(s, tp);
    return s;
}
