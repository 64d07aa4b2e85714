/* flatinst: the flat branch's workspace, its walk to alpha_c,f, the critical mode and the biased
 * branch's end (flatinst.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatinst.h"

sd_flatinst *sd_flatinst_create(sd_model *md, sd_flat_tangent tangent, int nev, double newton_tol)
{
    sd_flatinst *fi = calloc(1, sizeof *fi);
    if (!fi) return NULL;
    const int n3 = fi->n3 = 3 * md->mesh->nv;
    fi->md = md;
    int *held = malloc(sizeof(int) * (size_t)n3);
    fi->fb.t = malloc(sizeof(double) * (size_t)n3);
    if (!held || !fi->fb.t) goto fail;
    for (int k = 0; k < n3; k++) held[k] = (md->fixed && md->fixed[k]) || k % 3 == 2;
    fi->fb.held = sd_branch_create(md, held);
    fi->fb.full = sd_branch_create(md, NULL);
    if (!fi->fb.held || !fi->fb.full) goto fail;
    free(held);
    fi->fb.tangent = tangent == SD_FLAT_TANGENT_FULL ? fi->fb.full : fi->fb.held;
    /* (the held workspace's own Hessian then only steers its Newton: the chord) */
    if (tangent == SD_FLAT_TANGENT_FULL) sd_branch_set_final_hessian(fi->fb.held, 0);
    fi->fb.nev = nev;
    fi->fb.newton_tol = newton_tol;
    return fi;
fail:
    free(held);
    sd_flatinst_free(fi);
    return NULL;
}

void sd_flatinst_free(sd_flatinst *fi)
{
    if (!fi) return;
    sd_branch_free(fi->fb.held);
    sd_branch_free(fi->fb.full);
    free(fi->fb.t);
    free(fi);
}

sd_status sd_flatinst_crossing(sd_flatinst *fi, double a, double lam_a, double b, double lam_b, double tol, const double *xa,
                               const char *what, double *ac, double *x_root)
{
    if (!sd_flat_lost_stability(lam_a, lam_b, tol)) return SD_RANGE_END;
    return sd_flat_branch_root(&fi->fb, a, b, xa, what, ac, x_root) ? SD_ERROR : SD_OK;
}

void sd_flat_path_free(sd_flat_path *w)
{
    free(w->alpha);
    free(w->x);
    memset(w, 0, sizeof *w);
}

static int path_keep(sd_flat_path *w, double alpha, const double *x, int n3)
{
    if (w->n == w->cap) {
        const int nc = w->cap ? 2 * w->cap : 64;
        double *a = realloc(w->alpha, sizeof(double) * (size_t)nc);
        if (!a) return 1;
        w->alpha = a;
        double *q = realloc(w->x, sizeof(double) * (size_t)nc * (size_t)n3);
        if (!q) return 1;
        w->x = q;
        w->cap = nc;
    }
    w->alpha[w->n] = alpha;
    memcpy(w->x + (size_t)w->n * n3, x, sizeof(double) * (size_t)n3);
    w->n++;
    return 0;
}

sd_status sd_flatinst_walk(sd_flatinst *fi, const double *x0, double da, double alpha_max, double *x1, double *xc, double *acf,
                           sd_flat_path *path)
{
    const int n3 = fi->n3;
    double *x = malloc(sizeof(double) * (size_t)n3 * 2), *xprev = x ? x + n3 : NULL;
    sd_status rc = SD_RANGE_END;
    *acf = NAN;
    if (!x) { snprintf(fi->fb.err, sizeof fi->fb.err, "out of memory"); return SD_ERROR; }
    memcpy(x, x0, sizeof(double) * (size_t)n3);
    double l0, a = 1.0;
    if (sd_flat_branch_at(&fi->fb, 1.0, 1.0, x, &l0)) { rc = SD_ERROR; goto done; }
    if (x1) memcpy(x1, x, sizeof(double) * (size_t)n3);
    while (a < alpha_max) {
        const double an = fmin(alpha_max, a + da);
        double ln;
        if (path && path_keep(path, a, x, n3)) { snprintf(fi->fb.err, sizeof fi->fb.err, "out of memory"); rc = SD_ERROR; goto done; }
        memcpy(xprev, x, sizeof(double) * (size_t)n3);
        if (sd_flat_branch_at(&fi->fb, a, an, x, &ln)) { rc = SD_ERROR; goto done; }
        const sd_status st = sd_flatinst_crossing(fi, a, l0, an, ln, 0.0, xprev, "alpha_c,f", acf, xc);
        if (st != SD_RANGE_END) { rc = st; break; }
        a = an;
        l0 = ln;
    }
done:
    free(x);
    return rc;
}

sd_status sd_flatinst_lowest_mode(sd_flatinst *fi, const double *xc, double *v)
{
    double lam;
    char e[256] = "";
    if (sd_branch_modes_current(fi->fb.full, xc, 1, &lam, v, e, sizeof e)) {
        snprintf(fi->fb.err, sizeof fi->fb.err, "the critical mode at alpha_c,f: %s", e);
        return SD_ERROR;
    }
    if (fi->md->fixed) for (int q = 0; q < fi->n3; q++) if (fi->md->fixed[q]) v[q] = 0;
    return SD_OK;
}

sd_status sd_flatinst_critical_mode(sd_flatinst *fi, const double *xc, const sd_rings *rings, int nmodes, double *v, int *used)
{
    const int n3 = fi->n3;
    enum { NEV = 12 }; /* up to 8 modes and enough to close the last cluster */
    double lam[NEV], *vec = malloc(sizeof(double) * NEV * (size_t)n3);
    char e[256] = "";
    sd_status rc = SD_ERROR;
    if (!vec) { snprintf(fi->fb.err, sizeof fi->fb.err, "out of memory"); return SD_ERROR; }
    if (sd_branch_modes_current(fi->fb.full, xc, NEV, lam, vec, e, sizeof e)) {
        snprintf(fi->fb.err, sizeof fi->fb.err, "the critical mode at alpha_c,f: %s", e); goto done;
    }
    sd_seed_info si;
    if (nmodes > 1) {
        if (sd_modes_spread(rings, n3, NEV, nmodes, lam, vec, v, used, e, sizeof e)) {
            snprintf(fi->fb.err, sizeof fi->fb.err, "the lowest modes at alpha_c,f: %s", e); goto done;
        }
    } else if (sd_seed_select(rings, n3, NEV, 8, lam, vec, SD_SEED_LOWEST, 0, v, &si, e, sizeof e)) {
        snprintf(fi->fb.err, sizeof fi->fb.err, "the critical mode at alpha_c,f: %s", e); goto done;
    } else
        *used = si.size;
    const int *fixed = fi->md->fixed;
    double vmax = 0;
    for (int k = 0; k < n3; k++) { if (fixed && fixed[k]) v[k] = 0; vmax = fmax(vmax, fabs(v[k])); }
    for (int k = 0; k < n3; k++) v[k] /= vmax;
    rc = SD_OK;
done:
    free(vec);
    return rc;
}

double sd_mode_stiffness(const sd_model *md, const double *x, const double *v)
{
    const int n3 = 3 * md->mesh->nv;
    const double eps = 1e-6;
    double *xp = calloc((size_t)n3 * 3, sizeof(double)), *gp = xp + n3, *gm = gp + n3, num = 0, den = 0;
    if (!xp) return NAN;
    for (int k = 0; k < n3; k++) xp[k] = x[k] + eps * v[k];
    sd_model_energy(md, xp, gp, NULL);
    for (int k = 0; k < n3; k++) xp[k] = x[k] - eps * v[k];
    sd_model_energy(md, xp, gm, NULL);
    for (int k = 0; k < n3; k++) if (!md->fixed || !md->fixed[k]) { num += v[k] * (gp[k] - gm[k]) / (2 * eps); den += v[k] * v[k]; }
    free(xp);
    return num / den;
}

/* What stable_at finds at alpha: a stable equilibrium; none near the predictor (Newton did not
 * converge, or converged far from it: beyond a fold); an equilibrium with lambda_min <= 0 (or no
 * eigenvalue) */
typedef enum { BR_STABLE = 0, BR_NONE = 1, BR_UNSTABLE = 2 } branch_find;

/* Newton (only the frame held) at alpha into x, from the predictor xp + (alpha - ap) t */
static branch_find stable_at(sd_branch *bd, double tol, double ap, const double *xp, const double *t, double alpha, double *x, int n3, long *newton_it)
{
    sd_newton_info ni;
    char e[256];
    double lam;
    double step = 0, moved = 0;
    for (int k = 0; k < n3; k++) { x[k] = xp[k] + (alpha - ap) * t[k]; step = fmax(step, fabs((alpha - ap) * t[k])); }
    const sd_status r = sd_branch_newton(bd, alpha, x, tol, 40, &ni, e, sizeof e);
    *newton_it += ni.iter;
    if (r != SD_OK) return BR_NONE;
    /* (a state far from the predictor is another branch, e.g. the dome: no equilibrium nearby) */
    for (int k = 0; k < n3; k++) moved = fmax(moved, fabs(x[k] - xp[k] - (alpha - ap) * t[k]));
    if (moved > 10 * step + 1e-6) return BR_NONE;
    if (sd_branch_modes_current(bd, x, 1, &lam, NULL, e, sizeof e) || !(lam > 0)) return BR_UNSTABLE;
    return BR_STABLE;
}

sd_status sd_flatinst_biased_end(sd_flatinst *fi, const double *x1, double da, double alpha_max, double *a_end, double *lam_end, int *fold,
                                 long *newton_it)
{
    sd_branch *bd = fi->fb.full;
    const int n3 = fi->n3;
    const double tol = fi->fb.newton_tol;
    double *x = malloc(sizeof(double) * (size_t)n3 * 3), *t = x ? x + n3 : NULL, *xt = x ? t + n3 : NULL, a = 1.0;
    char e[256] = "";
    sd_status rc = SD_RANGE_END;
    *a_end = NAN;
    *lam_end = NAN;
    *fold = -1;
    if (!x) { snprintf(fi->fb.err, sizeof fi->fb.err, "out of memory"); return SD_ERROR; }
    memcpy(x, x1, sizeof(double) * (size_t)n3);
    if (sd_branch_hessian(bd, a, x, e, sizeof e) || sd_branch_tangent(bd, a, x, t, e, sizeof e)) goto fail;
    while (a < alpha_max) {
        const double an = fmin(alpha_max, a + da);
        branch_find r = stable_at(bd, tol, a, x, t, an, xt, n3, newton_it);
        if (r == BR_STABLE) {
            memcpy(x, xt, sizeof(double) * (size_t)n3);
            a = an;
            if (sd_branch_tangent(bd, a, x, t, e, sizeof e)) goto fail;
            continue;
        }
        double lo = a, hi = an;
        *fold = r == BR_NONE;
        if (sd_branch_hessian(bd, lo, x, e, sizeof e)) goto fail;
        while (hi - lo > 1e-9) {
            const double mid = 0.5 * (lo + hi);
            r = stable_at(bd, tol, lo, x, t, mid, xt, n3, newton_it);
            if (r == BR_STABLE) {
                memcpy(x, xt, sizeof(double) * (size_t)n3);
                lo = mid;
                if (sd_branch_tangent(bd, lo, x, t, e, sizeof e)) goto fail;
            } else {
                hi = mid;
                *fold = r == BR_NONE;
                if (sd_branch_hessian(bd, lo, x, e, sizeof e)) goto fail;
            }
        }
        *a_end = 0.5 * (lo + hi);
        if (sd_branch_modes(bd, lo, x, 1, lam_end, NULL, e, sizeof e)) *lam_end = NAN;
        rc = SD_OK;
        break;
    }
    free(x);
    return rc;
fail:
    snprintf(fi->fb.err, sizeof fi->fb.err, "the biased branch at alpha = %.8f: %s", a, e[0] ? e : "singular Hessian");
    free(x);
    return SD_ERROR;
}
