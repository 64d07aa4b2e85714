/* branch: Newton, tangents, pseudo-arclength steps and folds of equilibrium branches. See branch.h.
 *
 * The corrector is a chord method: the Hessian of the last point (one Hessian is ~6 x 70 gradient
 * evaluations, the dominant cost) serves the next point's Newton iterations as long as each
 * iteration reduces |g| tenfold; otherwise it is recomputed at the current iterate. A converged
 * point always gets its own Hessian, for its tangent and its eigenvalues. */
#include "branch.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct sd_branch {
    sd_model *md;
    sd_hess *h;
    int n3;
    int *held;
    double w;
    double *g, *ga, *a, *bv, *xw, *gp;
    int hess_ok;    /* the workspace holds a factored Hessian (of some nearby point) */
    int final_hess; /* Newton ends with the Hessian of its converged point */
};

void sd_branch_free(sd_branch *b)
{
    if (!b) return;
    sd_hess_free(b->h);
    free(b->held); free(b->g); free(b->ga); free(b->a); free(b->bv); free(b->xw); free(b->gp);
    free(b);
}

sd_branch *sd_branch_create(sd_model *md, const int *held)
{
    sd_branch *b = calloc(1, sizeof *b);
    if (!b) return NULL;
    b->md = md;
    b->n3 = 3 * md->mesh->nv;
    b->w = 1.0 / md->mesh->nv;
    b->final_hess = 1;
    b->h = sd_hess_create(md->mesh);
    b->held = calloc((size_t)b->n3, sizeof(int));
    double **v[6] = {&b->g, &b->ga, &b->a, &b->bv, &b->xw, &b->gp};
    int bad = !b->h || !b->held;
    for (int k = 0; k < 6; k++) { *v[k] = malloc(sizeof(double) * (size_t)b->n3); bad |= !*v[k]; }
    if (bad) { sd_branch_free(b); return NULL; }
    sd_branch_hold(b, held);
    return b;
}

void sd_branch_hold(sd_branch *b, const int *held)
{
    const int *src = held ? held : b->md->fixed;
    for (int k = 0; k < b->n3; k++) b->held[k] = src ? src[k] != 0 : 0;
    b->hess_ok = 0;
}

void sd_branch_set_weight(sd_branch *b, double w) { b->w = w; }
void sd_branch_set_final_hessian(sd_branch *b, int on) { b->final_hess = on; }
sd_hess *sd_branch_hess(sd_branch *b) { return b->h; }

double sd_branch_turn_cos(double n) { return cos(fmin(0.25, 10.0 / n)); }

/* gradient over the free coordinates (held ones zeroed) and its 2-norm; +inf if E is not finite */
static double grad_free(sd_branch *b, double alpha, const double *x, double *g)
{
    sd_model_set_alpha(b->md, alpha);
    double E = sd_model_energy(b->md, x, g, NULL);
    if (!isfinite(E)) return INFINITY;
    double s = 0;
    for (int k = 0; k < b->n3; k++) {
        if (b->held[k]) g[k] = 0.0;
        s += g[k] * g[k];
    }
    return sqrt(s);
}

static int hessian_at(sd_branch *b, double alpha, const double *x, char *err, size_t errlen)
{
    sd_model_set_alpha(b->md, alpha);
    b->hess_ok = 0;
    if (sd_hess_compute_held(b->h, b->md, x, 0.0, b->held)) { snprintf(err, errlen, "Hessian: energy not finite near the state (alpha = %.8f)", alpha); return 2; }
    if (sd_hess_factor(b->h, err, errlen)) return 2;
    b->hess_ok = 1;
    return 0;
}

void sd_branch_galpha(sd_branch *b, double alpha, const double *x, double *ga)
{
    const double d = 1e-6;
    grad_free(b, alpha + d, x, ga);
    grad_free(b, alpha - d, x, b->gp);
    for (int k = 0; k < b->n3; k++) ga[k] = (ga[k] - b->gp[k]) / (2.0 * d);
    sd_model_set_alpha(b->md, alpha);
}

static double dotw(const sd_branch *b, const double *u, const double *v)
{
    double s = 0;
    for (int k = 0; k < b->n3; k++) s += u[k] * v[k];
    return b->w * s;
}

int sd_branch_newton(sd_branch *b, double alpha, double *x, double tol, int maxit, sd_newton_info *info, char *err, size_t errlen)
{
    sd_newton_info in = {0, 0, INFINITY};
    double gprev = INFINITY;
    int moved = 1, rc = 1; /* moved: x changed since the last Hessian */
    for (;;) {
        double gn = grad_free(b, alpha, x, b->g);
        if (!isfinite(gn)) { snprintf(err, errlen, "Newton: energy not finite at alpha = %.8f", alpha); rc = 2; break; }
        if (gn > 10.0 * gprev && in.iter > 0) {
            /* the step made things worse: halve it back (damped Newton) */
            int k;
            for (k = 0; k < 6 && gn > gprev; k++) {
                for (int q = 0; q < b->n3; q++) x[q] -= 0.5 * b->bv[q], b->bv[q] *= 0.5;
                gn = grad_free(b, alpha, x, b->g);
            }
        }
        in.gnorm = gn;
        if (gn < tol) { rc = 0; break; }
        if (in.iter >= maxit) break;
        if (!b->hess_ok || (in.iter > 0 && gn > 0.1 * gprev) || (in.iter == 0 && !moved)) {
            int r = hessian_at(b, alpha, x, err, errlen);
            if (r) { rc = r; break; }
            in.hessians++;
            moved = 0;
        }
        memcpy(b->bv, b->g, sizeof(double) * (size_t)b->n3);
        if (sd_hess_solve(b->h, b->bv, err, errlen)) { rc = 2; break; }
        for (int q = 0; q < b->n3; q++) { b->bv[q] = -b->bv[q]; x[q] += b->bv[q]; }
        moved = 1;
        gprev = gn;
        in.iter++;
    }
    if (rc == 0 && moved && b->final_hess) {
        int r = hessian_at(b, alpha, x, err, errlen);
        if (r) rc = r; else in.hessians++;
    }
    if (info) *info = in;
    return rc;
}

int sd_branch_tangent(sd_branch *b, double alpha, const double *x, double *t, char *err, size_t errlen)
{
    sd_branch_galpha(b, alpha, x, t);
    if (sd_hess_solve(b->h, t, err, errlen)) return 1;
    for (int k = 0; k < b->n3; k++) t[k] = -t[k];
    return 0;
}

int sd_branch_orient(sd_branch *b, sd_bpoint *p, const sd_bpoint *prev, int dir, char *err, size_t errlen)
{
    /* H a = g_alpha; the tangent is (-ta a, ta), unit in the metric */
    sd_branch_galpha(b, p->alpha, p->x, b->a);
    if (sd_hess_solve(b->h, b->a, err, errlen)) return 1;
    double ta = 1.0 / sqrt(1.0 + dotw(b, b->a, b->a));
    double s = dir > 0 ? 1.0 : dir < 0 ? -1.0 : (prev->ta - dotw(b, b->a, prev->tx) >= 0 ? 1.0 : -1.0);
    p->ta = s * ta;
    for (int k = 0; k < b->n3; k++) p->tx[k] = -p->ta * b->a[k];
    return 0;
}

int sd_branch_arc_step(sd_branch *b, const sd_bpoint *p, double ds, sd_bpoint *q, double tol, sd_newton_info *info,
                       char *err, size_t errlen)
{
    const int n3 = b->n3, maxit = 25;
    sd_newton_info in = {0, 0, INFINITY};
    for (int k = 0; k < n3; k++) q->x[k] = p->x[k] + ds * p->tx[k];
    q->alpha = p->alpha + ds * p->ta;
    double rprev = INFINITY;
    int rc = 1, moved = 1;
    for (;;) {
        double gn = grad_free(b, q->alpha, q->x, b->g);
        if (!isfinite(gn)) { snprintf(err, errlen, "arclength step: energy not finite at alpha = %.8f", q->alpha); rc = 2; break; }
        for (int k = 0; k < n3; k++) b->xw[k] = q->x[k] - p->x[k];
        double N = dotw(b, p->tx, b->xw) + p->ta * (q->alpha - p->alpha) - ds;
        double res = fmax(gn, fabs(N));
        in.gnorm = gn;
        if (gn < tol && fabs(N) < tol) { rc = 0; break; }
        if (in.iter >= maxit || res > 1e3 * rprev) break;
        if (!b->hess_ok || (in.iter > 0 && res > 0.1 * rprev)) {
            int r = hessian_at(b, q->alpha, q->x, err, errlen);
            if (r) { rc = r; break; }
            in.hessians++;
            moved = 0;
        }
        sd_branch_galpha(b, q->alpha, q->x, b->a);
        memcpy(b->bv, b->g, sizeof(double) * (size_t)n3);
        if (sd_hess_solve(b->h, b->a, err, errlen) || sd_hess_solve(b->h, b->bv, err, errlen)) { rc = 2; break; }
        double den = p->ta - dotw(b, p->tx, b->a);
        if (!(fabs(den) > 0)) { snprintf(err, errlen, "arclength step: singular bordered system"); rc = 2; break; }
        double da = (dotw(b, p->tx, b->bv) - N) / den;
        for (int k = 0; k < n3; k++) q->x[k] += -b->bv[k] - da * b->a[k];
        q->alpha += da;
        moved = 1;
        rprev = res;
        in.iter++;
    }
    if (rc == 0) {
        if (moved) {
            int r = hessian_at(b, q->alpha, q->x, err, errlen);
            if (r) rc = r; else in.hessians++;
        }
        if (rc == 0 && sd_branch_orient(b, q, p, 0, err, errlen)) rc = 2;
    }
    if (info) *info = in;
    return rc;
}

int sd_branch_modes_current(sd_branch *b, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen)
{
    return sd_hess_lowest_modes(b->h, x, nev, lambda, vec, err, errlen);
}

int sd_branch_modes(sd_branch *b, double alpha, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen)
{
    if (hessian_at(b, alpha, x, err, errlen)) return 1;
    return sd_hess_lowest_modes(b->h, x, nev, lambda, vec, err, errlen);
}

int sd_branch_fold(sd_branch *b, const sd_bpoint *p, double ds_hi, sd_bpoint *q, double tol, double alpha_tol,
                   char *err, size_t errlen)
{
    /* ta(s) changes sign between s = 0 (p) and ds_hi; near a fold alpha(s) = alpha_f + a2 (s - s_f)^2 / 2,
     * so ta is linear in s there: bisect, then place s_f by linear interpolation of ta */
    double lo = 0.0, hi = ds_hi, ta_lo = p->ta, ta_hi = NAN, a_lo = p->alpha, a_hi = NAN;
    const double sgn = p->ta > 0 ? 1.0 : -1.0;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi);
        int r = sd_branch_arc_step(b, p, mid, q, tol, NULL, err, errlen);
        if (r) { if (!err[0]) snprintf(err, errlen, "fold: corrector did not converge"); return 1; }
        if (q->ta * sgn > 0) { lo = mid; ta_lo = q->ta; a_lo = q->alpha; }
        else { hi = mid; ta_hi = q->ta; a_hi = q->alpha; }
        if (isfinite(a_hi) && fabs(a_hi - a_lo) < alpha_tol && hi - lo < 1e-3 * ds_hi) break;
    }
    double sf = isfinite(ta_hi) && ta_hi != ta_lo ? lo + (hi - lo) * ta_lo / (ta_lo - ta_hi) : 0.5 * (lo + hi);
    int r = sd_branch_arc_step(b, p, sf, q, tol, NULL, err, errlen);
    if (r) { if (!err[0]) snprintf(err, errlen, "fold: corrector did not converge at the fold"); return 1; }
    return 0;
}

double sd_branch_tangent_cos(const sd_branch *b, const sd_bpoint *p, const sd_bpoint *q)
{
    return dotw(b, p->tx, q->tx) + p->ta * q->ta;
}

int sd_branch_hessian(sd_branch *b, double alpha, const double *x, char *err, size_t errlen)
{
    return hessian_at(b, alpha, x, err, errlen);
}

int sd_flat_branch_at(sd_flat_branch *f, double alpha_prev, double alpha, double *x, double *lam)
{
    const int nv = f->held->md->mesh->nv, n3 = 3 * nv;
    char e[256] = "";
    if (alpha != alpha_prev) {
        if (sd_branch_tangent(f->tangent, alpha_prev, x, f->t, e, sizeof e)) { snprintf(f->err, sizeof f->err, "flat tangent: %s", e); return 1; }
        for (int k = 0; k < n3; k++) x[k] += (alpha - alpha_prev) * f->t[k];
    }
    for (int i = 0; i < nv; i++) x[3 * i + 2] = 0.0;
    sd_newton_info ni;
    int r = sd_branch_newton(f->held, alpha, x, f->newton_tol, 40, &ni, e, sizeof e);
    f->newton_it += ni.iter; f->hessians += ni.hessians;
    if (r) {
        snprintf(f->err, sizeof f->err, "flat branch: Newton at alpha = %.8f %s (|g| = %.3g)%s%s", alpha,
                 r == 1 ? "did not converge" : "failed", ni.gnorm, e[0] ? ": " : "", e);
        return 1;
    }
    if (lam) {
        f->hessians++;
        if (sd_branch_modes(f->full, alpha, x, f->nev, lam, NULL, e, sizeof e)) { snprintf(f->err, sizeof f->err, "flat branch stability at alpha = %.8f: %s", alpha, e); return 1; }
    }
    return 0;
}

typedef struct { sd_flat_branch *f; double a0; const double *x0; double *x; int n3, fail; } flat_root_ctx;

static double flat_lambda_min(double alpha, void *vp)
{
    flat_root_ctx *r = vp;
    double lam[8] = {0};
    memcpy(r->x, r->x0, sizeof(double) * (size_t)r->n3);
    /* the held workspace's Hessian may be of another alpha by now: re-solve at a0 first so that the predictor is its own */
    if (r->fail || sd_flat_branch_at(r->f, r->a0, r->a0, r->x, NULL) || sd_flat_branch_at(r->f, r->a0, alpha, r->x, lam)) { r->fail = 1; return 0; }
    return lam[0];
}

int sd_flat_branch_root(sd_flat_branch *f, double a_lo, double a_hi, const double *x_lo, const char *what, double *ac, double *x_root)
{
    const int n3 = 3 * f->held->md->mesh->nv;
    double *xw = x_root ? x_root : malloc(sizeof(double) * (size_t)n3);
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    int rc = 0;
    if (!xw || !s) { snprintf(f->err, sizeof f->err, "out of memory"); rc = 1; goto done; }
    flat_root_ctx r = {f, a_lo, x_lo, xw, n3, 0};
    gsl_function F = {flat_lambda_min, &r};
    gsl_set_error_handler_off();
    if (gsl_root_fsolver_set(s, &F, fmin(a_lo, a_hi), fmax(a_lo, a_hi)) != GSL_SUCCESS || r.fail) {
        if (!r.fail) snprintf(f->err, sizeof f->err, "%s: no sign change of lambda_min in [%.8f, %.8f]", what, fmin(a_lo, a_hi), fmax(a_lo, a_hi));
        rc = 1;
        goto done;
    }
    int st = GSL_CONTINUE;
    for (int it = 0; it < 100 && st == GSL_CONTINUE && !r.fail; it++) {
        gsl_root_fsolver_iterate(s);
        st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-11, 0.0);
    }
    if (r.fail) { rc = 1; goto done; }
    *ac = gsl_root_fsolver_root(s);
    if (x_root) {
        flat_lambda_min(*ac, &r); /* the flat state at the root itself */
        if (r.fail) rc = 1;
    }
done:
    if (s) gsl_root_fsolver_free(s);
    if (!x_root) free(xw);
    return rc;
}

int sd_branch_follow_step(sd_branch *b, const sd_bpoint *p, double *h, double ds, double cmin, sd_fold_turn fold_turn, sd_bpoint *q,
                          double tol, sd_newton_info *info, long *newton_it, long *hessians, char *err, size_t errlen)
{
    int r;
    for (;;) {
        err[0] = 0;
        r = sd_branch_arc_step(b, p, *h, q, tol, info, err, errlen);
        *newton_it += info->iter; *hessians += info->hessians;
        if (r == 0 && sd_branch_tangent_cos(b, p, q) >= cmin) break;
        if (r == 0 && *h < 1e-3 * ds &&
            ((fold_turn == SD_FOLD_TURN_ANY && p->ta * q->ta < 0) || (fold_turn == SD_FOLD_TURN_TO_POSITIVE && q->ta > 0)))
            break; /* the fold itself turns the tangent */
        if (*h < 1e-6 * ds) { if (!r) r = 1; break; }
        /* refused (or the corrector wandered, e.g. into the attraction's wall): shorter, from p's own Hessian */
        *h *= 0.5;
        if (sd_branch_hessian(b, p->alpha, p->x, err, errlen)) { r = 2; break; }
        (*hessians)++;
    }
    return r;
}
