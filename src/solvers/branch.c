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
    double *yq, *yd; /* 3 nv + 1: the corrector's iterate and step in (x, alpha) */
    int hess_ok;    /* the workspace holds a factored Hessian (of some nearby point) */
    double h_alpha, *h_x; /* the point (alpha, x) of that Hessian */
    int final_hess; /* Newton ends with the Hessian of its converged point */
};

void sd_branch_free(sd_branch *b)
{
    if (!b) return;
    sd_hess_free(b->h);
    free(b->held); free(b->g); free(b->ga); free(b->a); free(b->bv); free(b->xw); free(b->gp); free(b->yq); free(b->yd); free(b->h_x);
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
    double **v[9] = {&b->g, &b->ga, &b->a, &b->bv, &b->xw, &b->gp, &b->yq, &b->yd, &b->h_x};
    int bad = !b->h || !b->held;
    for (int k = 0; k < 9; k++) { *v[k] = malloc(sizeof(double) * ((size_t)b->n3 + 1)); bad |= !*v[k]; }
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
double sd_branch_weight(const sd_branch *b) { return b->w; }

int sd_branch_hessian_point(const sd_branch *b, double *alpha, double *x)
{
    if (!b->hess_ok) return 0;
    *alpha = b->h_alpha;
    memcpy(x, b->h_x, sizeof(double) * (size_t)b->n3);
    return 1;
}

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

sd_model *sd_branch_model(const sd_branch *b) { return b->md; }
const int *sd_branch_held(const sd_branch *b) { return b->held; }
double sd_branch_grad(sd_branch *b, double alpha, const double *x, double *g) { return grad_free(b, alpha, x, g); }

static sd_status hessian_at(sd_branch *b, double alpha, const double *x, char *err, size_t errlen)
{
    sd_model_set_alpha(b->md, alpha);
    b->hess_ok = 0;
    if (sd_hess_compute_held(b->h, b->md, x, 0.0, b->held)) { snprintf(err, errlen, "Hessian: energy not finite near the state (alpha = %.8f)", alpha); return SD_ERROR; }
    if (sd_hess_factor(b->h, err, errlen)) return SD_ERROR;
    b->hess_ok = 1;
    b->h_alpha = alpha;
    memcpy(b->h_x, x, sizeof(double) * (size_t)b->n3);
    return SD_OK;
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

/* The step x + t d along the Newton direction d at which the merit |F| falls (F(b, x, ctx, accept)
 * the residual's norm, f0 = |F(x)|): the full step first, halved down to 2^-10 while
 * |F(x + t d)| > (1 - 1e-4 t) f0 (Armijo on |F|^2 / 2: the Newton direction of any residual
 * descends it, whatever the Hessian's inertia). Returns 0 with x moved to x + t d and *f1 its
 * residual, or 1 (no descent; x unchanged). */
typedef double (*merit_fn)(sd_branch *b, double *xt, void *ctx, int accept);

static int line_search(sd_branch *b, double *x, const double *d, int n, double f0, merit_fn F, void *ctx, double *f1)
{
    double t = 1.0;
    for (int k = 0; k <= 10; k++, t *= 0.5) {
        for (int q = 0; q < n; q++) b->xw[q] = x[q] + t * d[q];
        double ft = F(b, b->xw, ctx, 0);
        if (isfinite(ft) && ft <= (1.0 - 1e-4 * t) * f0) {
            memcpy(x, b->xw, sizeof(double) * (size_t)n);
            *f1 = F(b, x, ctx, 1);
            return 0;
        }
    }
    return 1;
}

typedef struct { double alpha; } newton_ctx;

/* |g(xt)| at the Newton workspace's alpha; accept = 1 leaves g in b->g */
static double newton_merit(sd_branch *b, double *xt, void *vp, int accept)
{
    const newton_ctx *c = vp;
    return grad_free(b, c->alpha, xt, accept ? b->g : b->gp);
}

sd_status sd_branch_newton(sd_branch *b, double alpha, double *x, double tol, int maxit, sd_newton_info *info, char *err, size_t errlen)
{
    sd_newton_info in = {0, 0, INFINITY};
    newton_ctx nc = {alpha};
    sd_status rc = SD_NOT_CONVERGED;
    int fresh = 0;  /* fresh: the workspace's Hessian is that of x */
    int refresh = !b->hess_ok; /* the chord Hessian is to be recomputed before the next step */
    double gn = grad_free(b, alpha, x, b->g);
    if (!isfinite(gn)) { snprintf(err, errlen, "Newton: energy not finite at alpha = %.8f", alpha); rc = SD_ERROR; goto out; }
    for (;;) {
        in.gnorm = gn;
        if (gn < tol) { rc = SD_OK; break; }
        if (in.iter >= maxit) break;
        if (refresh) {
            sd_status r = hessian_at(b, alpha, x, err, errlen);
            if (r) { rc = r; break; }
            in.hessians++;
            fresh = 1; refresh = 0;
        }
        memcpy(b->bv, b->g, sizeof(double) * (size_t)b->n3);
        if (sd_hess_solve(b->h, b->bv, err, errlen)) { rc = SD_ERROR; break; }
        for (int q = 0; q < b->n3; q++) b->bv[q] = -b->bv[q];
        double g1;
        if (line_search(b, x, b->bv, b->n3, gn, newton_merit, &nc, &g1)) {
            if (fresh) break; /* no descent even with x's own Hessian: the best iterate is x */
            refresh = 1;       /* a chord Hessian of another point: recompute it at x and retry */
            continue;
        }
        in.iter++;
        fresh = 0;
        refresh = g1 > 0.1 * gn; /* the chord Hessian serves while each step gains tenfold */
        gn = g1;
    }
out:
    if (rc == SD_OK && !fresh && b->final_hess) {
        sd_status r = hessian_at(b, alpha, x, err, errlen);
        if (r) rc = r; else in.hessians++;
    }
    if (info) *info = in;
    return rc;
}

sd_status sd_branch_tangent(sd_branch *b, double alpha, const double *x, double *t, char *err, size_t errlen)
{
    sd_branch_galpha(b, alpha, x, t);
    if (sd_hess_solve(b->h, t, err, errlen)) return SD_ERROR;
    for (int k = 0; k < b->n3; k++) t[k] = -t[k];
    return SD_OK;
}

sd_status sd_branch_orient(sd_branch *b, sd_bpoint *p, const sd_bpoint *prev, int dir, char *err, size_t errlen)
{
    /* H a = g_alpha; the tangent is (-ta a, ta), unit in the metric */
    sd_branch_galpha(b, p->alpha, p->x, b->a);
    if (sd_hess_solve(b->h, b->a, err, errlen)) return SD_ERROR;
    double ta = 1.0 / sqrt(1.0 + dotw(b, b->a, b->a));
    double s = dir > 0 ? 1.0 : dir < 0 ? -1.0 : (prev->ta - dotw(b, b->a, prev->tx) >= 0 ? 1.0 : -1.0);
    p->ta = s * ta;
    for (int k = 0; k < b->n3; k++) p->tx[k] = -p->ta * b->a[k];
    return SD_OK;
}

typedef struct { const sd_bpoint *p; double ds, alpha, N; int n3; } arc_ctx;

/* The corrector's residual (g, N) at (xt, alpha + xt[n3]): |g| and the arclength condition N */
static double arc_merit(sd_branch *b, double *xt, void *vp, int accept)
{
    arc_ctx *c = vp;
    const double a = c->alpha + xt[c->n3];
    double gn = grad_free(b, a, xt, accept ? b->g : b->gp);
    double s = 0;
    for (int k = 0; k < c->n3; k++) s += c->p->tx[k] * (xt[k] - c->p->x[k]);
    double N = b->w * s + c->p->ta * (a - c->p->alpha) - c->ds;
    if (accept) { c->alpha = a; xt[c->n3] = 0.0; c->N = N; }
    return sqrt(gn * gn + N * N);
}

sd_status sd_branch_arc_step(sd_branch *b, const sd_bpoint *p, double ds, sd_bpoint *q, double tol, sd_newton_info *info,
                       char *err, size_t errlen)
{
    /* Newton on (g, N) over y = (x, alpha - alpha_q), the last slot of the workspace's y-vectors
     * carrying the alpha increment, globalised by the line search on |(g, N)| */
    const int n3 = b->n3, maxit = 25;
    sd_newton_info in = {0, 0, INFINITY};
    for (int k = 0; k < n3; k++) q->x[k] = p->x[k] + ds * p->tx[k];
    q->alpha = p->alpha + ds * p->ta;
    arc_ctx ac = {p, ds, q->alpha, 0.0, n3};
    double *y = b->yq, *d = b->yd;
    memcpy(y, q->x, sizeof(double) * (size_t)n3);
    y[n3] = 0.0;
    sd_status rc = SD_NOT_CONVERGED;
    int fresh = 0, refresh = !b->hess_ok;
    double f = arc_merit(b, y, &ac, 1);
    if (!isfinite(f)) { snprintf(err, errlen, "arclength step: energy not finite at alpha = %.8f", ac.alpha); rc = SD_ERROR; goto out; }
    for (;;) {
        in.gnorm = sqrt(fmax(0.0, f * f - ac.N * ac.N));
        if (in.gnorm < tol && fabs(ac.N) < tol) { rc = SD_OK; break; }
        if (in.iter >= maxit) break;
        if (refresh) {
            sd_status r = hessian_at(b, ac.alpha, y, err, errlen);
            if (r) { rc = r; break; }
            in.hessians++;
            fresh = 1; refresh = 0;
        }
        sd_branch_galpha(b, ac.alpha, y, b->a);
        memcpy(b->bv, b->g, sizeof(double) * (size_t)n3);
        if (sd_hess_solve(b->h, b->a, err, errlen) || sd_hess_solve(b->h, b->bv, err, errlen)) { rc = SD_ERROR; break; }
        double den = p->ta - dotw(b, p->tx, b->a);
        if (!(fabs(den) > 0)) { snprintf(err, errlen, "arclength step: singular bordered system"); rc = SD_ERROR; break; }
        double da = (dotw(b, p->tx, b->bv) - ac.N) / den;
        for (int k = 0; k < n3; k++) d[k] = -b->bv[k] - da * b->a[k];
        d[n3] = da;
        double f1;
        if (line_search(b, y, d, n3 + 1, f, arc_merit, &ac, &f1)) {
            if (fresh) break;
            refresh = 1;
            continue;
        }
        in.iter++;
        fresh = 0;
        refresh = f1 > 0.1 * f;
        f = f1;
    }
out:
    memcpy(q->x, y, sizeof(double) * (size_t)n3);
    q->alpha = ac.alpha;
    if (rc == SD_OK) {
        if (!fresh) {
            sd_status r = hessian_at(b, q->alpha, q->x, err, errlen);
            if (r) rc = r; else in.hessians++;
        }
        if (rc == SD_OK && sd_branch_orient(b, q, p, 0, err, errlen)) rc = SD_ERROR;
    }
    if (info) *info = in;
    return rc;
}

sd_status sd_branch_modes_current(sd_branch *b, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen)
{
    return sd_hess_lowest_modes(b->h, x, nev, lambda, vec, err, errlen);
}

sd_status sd_branch_modes_current_from(sd_branch *b, const double *x, int nev, double *lambda, double *vec, const double *start, char *err, size_t errlen)
{
    return sd_hess_lowest_modes_from(b->h, x, nev, lambda, vec, start, err, errlen);
}

sd_status sd_branch_modes(sd_branch *b, double alpha, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen)
{
    if (hessian_at(b, alpha, x, err, errlen)) return SD_ERROR;
    return sd_hess_lowest_modes(b->h, x, nev, lambda, vec, err, errlen);
}

sd_status sd_branch_fold(sd_branch *b, const sd_bpoint *p, double ds_hi, sd_bpoint *q, double tol, double alpha_tol,
                   char *err, size_t errlen)
{
    /* ta(s) changes sign between s = 0 (p) and ds_hi; near a fold alpha(s) = alpha_f + a2 (s - s_f)^2 / 2,
     * so ta is linear in s there: bisect, then place s_f by linear interpolation of ta */
    double lo = 0.0, hi = ds_hi, ta_lo = p->ta, ta_hi = NAN, a_lo = p->alpha, a_hi = NAN;
    const double sgn = p->ta > 0 ? 1.0 : -1.0;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi);
        sd_status r = sd_branch_arc_step(b, p, mid, q, tol, NULL, err, errlen);
        if (r) { if (!err[0]) snprintf(err, errlen, "fold: corrector did not converge"); return r; }
        if (q->ta * sgn > 0) { lo = mid; ta_lo = q->ta; a_lo = q->alpha; }
        else { hi = mid; ta_hi = q->ta; a_hi = q->alpha; }
        if (isfinite(a_hi) && fabs(a_hi - a_lo) < alpha_tol && hi - lo < 1e-3 * ds_hi) break;
    }
    double sf = isfinite(ta_hi) && ta_hi != ta_lo ? lo + (hi - lo) * ta_lo / (ta_lo - ta_hi) : 0.5 * (lo + hi);
    sd_status r = sd_branch_arc_step(b, p, sf, q, tol, NULL, err, errlen);
    if (r) { if (!err[0]) snprintf(err, errlen, "fold: corrector did not converge at the fold"); return r; }
    return SD_OK;
}

double sd_branch_tangent_cos(const sd_branch *b, const sd_bpoint *p, const sd_bpoint *q)
{
    return dotw(b, p->tx, q->tx) + p->ta * q->ta;
}

sd_status sd_branch_hessian(sd_branch *b, double alpha, const double *x, char *err, size_t errlen)
{
    return hessian_at(b, alpha, x, err, errlen);
}

/* One flat step from (a0, x) to a1: the tangent predictor (the tangent workspace's Hessian is that of
 * x at a0) and Newton with z held. Returns SD_OK, or Newton's SD_NOT_CONVERGED or SD_ERROR (a failed
 * tangent: SD_ERROR) with the message in f->err. */
static sd_status flat_try(sd_flat_branch *f, double a0, double a1, double *x)
{
    const int nv = f->held->md->mesh->nv, n3 = 3 * nv;
    char e[256] = "";
    if (a1 != a0) {
        if (sd_branch_tangent(f->tangent, a0, x, f->t, e, sizeof e)) { snprintf(f->err, sizeof f->err, "flat tangent: %s", e); return SD_ERROR; }
        for (int k = 0; k < n3; k++) x[k] += (a1 - a0) * f->t[k];
    }
    for (int i = 0; i < nv; i++) x[3 * i + 2] = 0.0;
    sd_newton_info ni;
    sd_status r = sd_branch_newton(f->held, a1, x, f->newton_tol, 40, &ni, e, sizeof e);
    f->newton_it += ni.iter; f->hessians += ni.hessians;
    if (r)
        snprintf(f->err, sizeof f->err, "Newton at alpha = %.8f %s (|g| = %.3g against continuation.newton_tol = %.3g)%s%s", a1,
                 r == SD_NOT_CONVERGED ? "did not converge" : "failed", ni.gnorm, f->newton_tol, e[0] ? ": " : "", e);
    return r;
}

/* The flat step a0 -> a1, refined where Newton does not converge from the predictor: the interval is
 * halved, each half stepped in turn (the tangent's Hessian recomputed at the midpoint), down to
 * 2^-depth of it. x0 (3 nv per level, depth + 1 levels) keeps each level's starting state. Returns
 * SD_OK (x the flat state at a1), or the last try's code (x the flat state at *a_ok), SD_ERROR where
 * a Hessian fails. */
static sd_status flat_refine(sd_flat_branch *f, double a0, double a1, double *x, double *x0, int depth, double *a_ok)
{
    const int n3 = 3 * f->held->md->mesh->nv;
    memcpy(x0, x, sizeof(double) * (size_t)n3);
    sd_status r = flat_try(f, a0, a1, x);
    if (r == SD_OK) return SD_OK;
    memcpy(x, x0, sizeof(double) * (size_t)n3);
    *a_ok = a0;
    if (depth == 0 || a1 == a0) return r;
    char e[256] = "";
    if (sd_branch_hessian(f->tangent, a0, x, e, sizeof e)) { snprintf(f->err, sizeof f->err, "flat branch Hessian at alpha = %.8f: %s", a0, e); return SD_ERROR; }
    f->hessians++;
    const double mid = 0.5 * (a0 + a1);
    if ((r = flat_refine(f, a0, mid, x, x0 + n3, depth - 1, a_ok))) return r;
    if (f->tangent != f->held) {
        if (sd_branch_hessian(f->tangent, mid, x, e, sizeof e)) { snprintf(f->err, sizeof f->err, "flat branch Hessian at alpha = %.8f: %s", mid, e); return SD_ERROR; }
        f->hessians++;
    }
    return flat_refine(f, mid, a1, x, x0 + n3, depth - 1, a_ok);
}

/* The smallest in-plane area of a triangle of x over its reference area, and where it is */
static double flat_min_area(const sd_mesh *m, const double *x, double *r_at)
{
    double amin = INFINITY;
    for (int t = 0; t < m->nt; t++) {
        const int *v = m->tri + 3 * t;
        const double *a = x + 3 * v[0], *b = x + 3 * v[1], *c = x + 3 * v[2];
        const double *A = m->x0 + 3 * v[0], *B = m->x0 + 3 * v[1], *C = m->x0 + 3 * v[2];
        double ar = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        double a0 = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
        if (ar / a0 < amin) { amin = ar / a0; *r_at = hypot((A[0] + B[0] + C[0]) / 3, (A[1] + B[1] + C[1]) / 3); }
    }
    return amin;
}

/* Where Newton at fixed alpha does not reach a1 from the flat state (a0, x), the flat branch is
 * followed by pseudo-arclength steps with z held (they pass where the in-plane state bends sharply
 * in alpha): either they reach a1 (SD_OK: x is the flat state there), or they turn at a fold of the
 * in-plane problem, which is located (SD_FOLD: f->err says where, and how degenerate the mesh is
 * there). Else SD_NOT_CONVERGED (a corrector, or 400 steps short of a1) or SD_ERROR, with f->err. */
static sd_status flat_arc(sd_flat_branch *f, double a0, double a1, double *x)
{
    const int n3 = 3 * f->held->md->mesh->nv;
    double *buf = malloc(sizeof(double) * (size_t)n3 * 4);
    char e[256] = "";
    sd_status rc = SD_NOT_CONVERGED, r = SD_OK;
    if (!buf) { snprintf(f->err, sizeof f->err, "out of memory"); return SD_ERROR; }
    sd_bpoint P = {a0, 0, buf, buf + n3}, Q = {a0, 0, buf + 2 * n3, buf + 3 * n3};
    memcpy(P.x, x, sizeof(double) * (size_t)n3);
    const double dir = a1 > a0 ? 1.0 : -1.0, ds = fabs(a1 - a0) / 4;
    sd_newton_info ni;
    if ((r = sd_branch_hessian(f->held, a0, P.x, e, sizeof e)) || (r = sd_branch_orient(f->held, &P, NULL, (int)dir, e, sizeof e))) goto fail;
    double h = ds;
    for (int step = 0; step < 400; step++) {
        r = sd_branch_follow_step(f->held, &P, &h, ds, cos(0.2), SD_FOLD_TURN_ANY, &Q, f->newton_tol, &ni, &f->newton_it, &f->hessians, e, sizeof e);
        if (r) goto fail;
        if (P.ta * Q.ta < 0) {
            double rat = 0, amin;
            if ((r = sd_branch_fold(f->held, &P, h, &Q, f->newton_tol, 1e-10, e, sizeof e))) goto fail;
            amin = flat_min_area(f->held->md->mesh, Q.x, &rat);
            snprintf(f->err, sizeof f->err, "the flat (in-plane) state has a fold at alpha = %.8f: no flat state of this mesh lies beyond it "
                     "(there its most compressed triangle, at r = %.3f, has %.2f of its rest area); end the alpha range before it, or use another mesh", Q.alpha, rat, amin);
            rc = SD_FOLD;
            goto done;
        }
        if ((Q.alpha - a1) * dir >= 0) {
            memcpy(x, Q.x, sizeof(double) * (size_t)n3);
            if ((r = sd_branch_newton(f->held, a1, x, f->newton_tol, 40, &ni, e, sizeof e))) goto fail;
            rc = SD_OK;
            goto done;
        }
        sd_bpoint T = P; P = Q; Q = T;
        h = fmin(ds, 1.5 * h);
    }
    snprintf(f->err, sizeof f->err, "arclength steps from alpha = %.8f did not reach alpha = %.8f", a0, a1);
    goto done;
fail:
    snprintf(f->err, sizeof f->err, "arclength steps from alpha = %.8f: %s", a0, e[0] ? e : "the corrector did not converge");
    rc = r;
done:
    free(buf);
    return rc;
}

sd_status sd_flat_branch_at(sd_flat_branch *f, double alpha_prev, double alpha, double *x, double *lam)
{
    enum { DEPTH = 6 };
    const int n3 = 3 * f->held->md->mesh->nv;
    double *x0 = malloc(sizeof(double) * (size_t)n3 * (DEPTH + 1));
    if (!x0) { snprintf(f->err, sizeof f->err, "out of memory"); return SD_ERROR; }
    double a_ok = alpha_prev;
    sd_status r = flat_refine(f, alpha_prev, alpha, x, x0, DEPTH, &a_ok);
    if (r) {
        r = flat_arc(f, a_ok, alpha, x);
        if (r) {
            char why[512];
            snprintf(why, sizeof why, "%s", f->err);
            snprintf(f->err, sizeof f->err, "flat branch: no flat state at alpha = %.8f: %.440s", alpha, why);
        }
    }
    free(x0);
    if (r) return r;
    char e[256] = "";
    if (lam) {
        f->hessians++;
        if (sd_branch_modes(f->full, alpha, x, f->nev, lam, NULL, e, sizeof e)) { snprintf(f->err, sizeof f->err, "flat branch stability at alpha = %.8f: %s", alpha, e); return SD_ERROR; }
    }
    return SD_OK;
}

/* (fail: the first failure's code, SD_OK while there is none) */
typedef struct { sd_flat_branch *f; double a0; const double *x0; double *x; int n3; sd_status fail; } flat_root_ctx;

static double flat_lambda_min(double alpha, void *vp)
{
    flat_root_ctx *r = vp;
    double lam[8] = {0};
    memcpy(r->x, r->x0, sizeof(double) * (size_t)r->n3);
    /* the held workspace's Hessian may be of another alpha by now: re-solve at a0 first so that the predictor is its own */
    if (r->fail) return 0;
    if ((r->fail = sd_flat_branch_at(r->f, r->a0, r->a0, r->x, NULL)) || (r->fail = sd_flat_branch_at(r->f, r->a0, alpha, r->x, lam))) return 0;
    return lam[0];
}

sd_status sd_flat_branch_root(sd_flat_branch *f, double a_lo, double a_hi, const double *x_lo, const char *what, double *ac, double *x_root)
{
    const int n3 = 3 * f->held->md->mesh->nv;
    double *xw = x_root ? x_root : malloc(sizeof(double) * (size_t)n3);
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    sd_status rc = SD_OK;
    if (!xw || !s) { snprintf(f->err, sizeof f->err, "out of memory"); rc = SD_ERROR; goto done; }
    flat_root_ctx r = {f, a_lo, x_lo, xw, n3, SD_OK};
    gsl_function F = {flat_lambda_min, &r};
    gsl_set_error_handler_off();
    if (gsl_root_fsolver_set(s, &F, fmin(a_lo, a_hi), fmax(a_lo, a_hi)) != GSL_SUCCESS || r.fail) {
        if (!r.fail) snprintf(f->err, sizeof f->err, "%s: no sign change of lambda_min in [%.8f, %.8f]", what, fmin(a_lo, a_hi), fmax(a_lo, a_hi));
        rc = r.fail ? r.fail : SD_ERROR;
        goto done;
    }
    int st = GSL_CONTINUE;
    for (int it = 0; it < 100 && st == GSL_CONTINUE && !r.fail; it++) {
        gsl_root_fsolver_iterate(s);
        st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-11, 0.0);
    }
    if (r.fail) { rc = r.fail; goto done; }
    *ac = gsl_root_fsolver_root(s);
    if (x_root) {
        flat_lambda_min(*ac, &r); /* the flat state at the root itself */
        rc = r.fail;
    }
done:
    if (s) gsl_root_fsolver_free(s);
    if (!x_root) free(xw);
    return rc;
}

sd_status sd_branch_follow_step(sd_branch *b, const sd_bpoint *p, double *h, double ds, double cmin, sd_fold_turn fold_turn, sd_bpoint *q,
                                double tol, sd_newton_info *info, long *newton_it, long *hessians, char *err, size_t errlen)
{
    sd_status r;
    for (;;) {
        err[0] = 0;
        r = sd_branch_arc_step(b, p, *h, q, tol, info, err, errlen);
        *newton_it += info->iter; *hessians += info->hessians;
        if (r == SD_OK && sd_branch_tangent_cos(b, p, q) >= cmin) break;
        if (r == SD_OK && *h < 1e-3 * ds &&
            ((fold_turn == SD_FOLD_TURN_ANY && p->ta * q->ta < 0) || (fold_turn == SD_FOLD_TURN_TO_POSITIVE && q->ta > 0)))
            break; /* the fold itself turns the tangent */
        if (*h < 1e-6 * ds) { if (!r) r = SD_NOT_CONVERGED; break; }
        /* refused (or the corrector wandered, e.g. into the attraction's wall): shorter, from p's own Hessian */
        *h *= 0.5;
        if (sd_branch_hessian(b, p->alpha, p->x, err, errlen)) { r = SD_ERROR; break; }
        (*hessians)++;
    }
    return r;
}
