/* energy: stretching springs and discrete bending (mean-curvature part from area gradients,
 * Gaussian part from angle deficits), each with its analytic gradient. Equations in energy.h.
 *
 * Mean-curvature term, gradient. For a triangle (a,b,c) with N = (b-a) x (c-a), area |N|/2,
 * the area gradient at a is u = N x e / (2|N|), e = c - b. With the fixed vector w = grad_i A_i,
 * phi = u.w = N.(e x w) / (2|N|) and, since dN = delta x p_m for a move delta of vertex m with
 * p_a = b - c, p_b = c - a, p_c = a - b,
 *     grad_m phi = p_m x [ (e x w)/(2|N|) - phi N/|N|^2 ] + s_m (w x N)/(2|N|),
 * s_a = 0, s_b = -1, s_c = +1 (the dependence of e on b and c), and grad_m A_t = p_m x N/(2|N|).
 * Then dE_i = (3 kappa / A_i) w.dw - (3/2) kappa |w|^2 / A_i^2 dA_i.
 *
 * Gaussian term, gradient. The angle at a between u = b - a and v = c - a, C = |u x v|,
 * D = u.v: grad_b theta = -(v - D u/|u|^2)/C, grad_c theta = -(u - D v/|v|^2)/C,
 * grad_a theta = -(grad_b + grad_c).
 */
#include "energy.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *const sd_term_name[SD_NTERMS] = {"stretch", "bend_H", "bend_K", "attract"};

enum { SD_BEND_H = 1, SD_BEND_K = 2 }; /* which bending gradients star_bend adds */

static inline void sub3(double *r, const double *a, const double *b) { r[0] = a[0] - b[0]; r[1] = a[1] - b[1]; r[2] = a[2] - b[2]; }
static inline double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static inline void cross3(double *r, const double *a, const double *b)
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

double sd_kappa_from_gamma(double k, double gamma_FvK) { return 2.0 * k / sqrt(3.0) / gamma_FvK; }

sd_model *sd_model_create(const sd_mesh *m, double k_ratio, double gamma_FvK, int kappa_from_in)
{
    sd_model *md = calloc(1, sizeof *md);
    if (!md) return NULL;
    md->mesh = m;
    md->len0 = malloc(sizeof(double) * (size_t)m->ne);
    md->rest = malloc(sizeof(double) * (size_t)m->ne);
    md->k = malloc(sizeof(double) * (size_t)m->ne);
    md->inner = malloc(sizeof(int) * (size_t)m->ne);
    if (!md->len0 || !md->rest || !md->k || !md->inner) { sd_model_free(md); return NULL; }
    /* Rings sit exactly on r = R_in; a chord of that ring has its midpoint just inside. */
    const double tol = 1e-12;
    for (int e = 0; e < m->ne; e++) {
        const double *a = m->x0 + 3 * m->edge[2 * e], *b = m->x0 + 3 * m->edge[2 * e + 1];
        double d[3];
        sub3(d, b, a);
        md->len0[e] = md->rest[e] = sqrt(dot3(d, d));
        double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]);
        md->inner[e] = hypot(mx, my) <= m->R_in + tol;
        md->k[e] = md->inner[e] ? k_ratio : 1.0;
    }
    md->kappa = sd_kappa_from_gamma(kappa_from_in ? k_ratio : 1.0, gamma_FvK);
    md->alpha = 1.0;
    md->swell = SD_SWELL_INNER_OUTER;
    md->active[SD_TERM_STRETCH] = md->active[SD_TERM_BEND_H] = md->active[SD_TERM_BEND_K] = 1;
    return md;
}

void sd_model_free(sd_model *md)
{
    if (!md) return;
    free(md->len0); free(md->rest); free(md->k); free(md->inner); free(md->fixed); free(md->w_att);
    free(md);
}

void sd_model_swell(sd_model *md, double alpha, sd_swell_mode mode)
{
    for (int e = 0; e < md->mesh->ne; e++) {
        double A = (mode == SD_SWELL_HOMOGENEOUS || md->inner[e]) ? alpha : 1.0 / alpha;
        md->rest[e] = md->len0[e] * A;
    }
    md->alpha = alpha;
}

void sd_model_set_alpha(sd_model *md, double alpha) { sd_model_swell(md, alpha, md->swell); }

int sd_model_frame(sd_model *md, int hold_slope, int attract, double eps, double sigma, double R_c, int weight_star)
{
    const sd_mesh *m = md->mesh;
    md->fixed = calloc(3 * (size_t)m->nv, sizeof(int));
    if (!md->fixed) return 1;
    for (int i = 0; i < m->nv; i++) {
        int hold = m->boundary[i];
        for (int s = m->vv_off[i]; hold_slope && !hold && s < m->vv_off[i + 1]; s++) hold = m->boundary[m->vv[s]];
        if (hold) md->fixed[3 * i] = md->fixed[3 * i + 1] = md->fixed[3 * i + 2] = 1;
    }
    if (!attract) return 0;
    md->w_att = calloc((size_t)m->nv, sizeof(double));
    if (!md->w_att) return 1;
    /* star areas of the flat reference mesh */
    for (int t = 0; t < m->nt; t++) {
        const int *v = m->tri + 3 * t;
        const double *a = m->x0 + 3 * v[0], *b = m->x0 + 3 * v[1], *c = m->x0 + 3 * v[2];
        double A = 0.5 * fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
        for (int k = 0; k < 3; k++) md->w_att[v[k]] += A;
    }
    for (int i = 0; i < m->nv; i++) {
        double r = hypot(m->x0[3 * i], m->x0[3 * i + 1]);
        md->w_att[i] = r < R_c ? (weight_star ? md->w_att[i] : md->w_att[i] / 3.0) : 0.0;
    }
    md->lj_eps = eps;
    md->lj_sigma = sigma;
    md->active[SD_TERM_ATTRACT] = 1;
    return 0;
}

double sd_lj(double z, double eps, double sigma, double *dv, double *d2v)
{
    const double s = (z + 1.122462048309373 * sigma) / sigma; /* 2^(1/6) */
    if (!(s > 0.5)) {
        if (dv) *dv = -INFINITY;
        if (d2v) *d2v = INFINITY;
        return INFINITY;
    }
    double s2 = 1.0 / (s * s), s6 = s2 * s2 * s2, s12 = s6 * s6;
    if (dv) *dv = 4.0 * eps / sigma * (-12.0 * s12 + 6.0 * s6) / s;
    if (d2v) *d2v = 4.0 * eps / (sigma * sigma) * (156.0 * s12 - 42.0 * s6) * s2;
    return 4.0 * eps * (s12 - s6);
}

static double e_attract(const sd_model *md, const double *x, double *g)
{
    const sd_mesh *m = md->mesh;
    double E = 0.0;
    if (md->lj_eps == 0.0) return 0.0; /* no attraction at all: v_pot = 0 and no wall below the frame either */
    for (int i = 0; i < m->nv; i++) {
        if (md->w_att[i] == 0.0) continue;
        double dv, v = sd_lj(x[3 * i + 2], md->lj_eps, md->lj_sigma, &dv, NULL);
        if (!isfinite(v)) return INFINITY;
        E += md->w_att[i] * v;
        if (g) g[3 * i + 2] += md->w_att[i] * dv;
    }
    return E;
}

static double e_stretch(const sd_model *md, const double *x, double *g)
{
    const sd_mesh *m = md->mesh;
    double E = 0.0;
    for (int e = 0; e < m->ne; e++) {
        int a = m->edge[2 * e], b = m->edge[2 * e + 1];
        double d[3];
        sub3(d, x + 3 * b, x + 3 * a);
        double L = sqrt(dot3(d, d)), s = L - md->rest[e];
        E += 0.5 * md->k[e] * s * s;
        if (g) {
            if (L == 0.0) return INFINITY;
            double f = md->k[e] * s / L;
            for (int c = 0; c < 3; c++) { g[3 * b + c] += f * d[c]; g[3 * a + c] -= f * d[c]; }
        }
    }
    return E;
}

/* Sums over the star of vertex i: its area A_i, the area gradient w = grad_i A_i and (if theta
 * is not NULL) the sum of the angles at i. Returns 0, or 1 if a triangle has zero area. */
static int star_sums(const sd_mesh *m, const double *x, int i, double *Ai, double w[3], double *theta)
{
    const double *a = x + 3 * i;
    *Ai = 0.0;
    w[0] = w[1] = w[2] = 0.0;
    if (theta) *theta = 0.0;
    for (int s = m->vt_off[i]; s < m->vt_off[i + 1]; s++) {
        const int b = m->vt_bc[2 * s], c = m->vt_bc[2 * s + 1];
        double u[3], v[3], N[3], e[3], ge[3];
        sub3(u, x + 3 * b, a); sub3(v, x + 3 * c, a); cross3(N, u, v);
        double nN = sqrt(dot3(N, N));
        if (nN == 0.0) return 1;
        sub3(e, x + 3 * c, x + 3 * b);
        cross3(ge, N, e);
        *Ai += 0.5 * nN;
        for (int k = 0; k < 3; k++) w[k] += ge[k] / (2.0 * nN);
        if (theta) *theta += atan2(nN, dot3(u, v));
    }
    return 0;
}

/* The bending energies of the star of interior vertex i, E_H,i = (3/2) kappa |w|^2 / A_i and
 * E_K,i = -(2/3) kappa (2 pi - sum theta), in two passes over its triangles: the first sums A_i and
 * w and does the whole Gaussian term, which needs no star sum; the second does the mean-curvature
 * gradient from the cached triangles. Both energies are returned; the gradients of the terms in
 * `terms` (SD_BEND_H, SD_BEND_K) are added into g (global numbering) if g is not NULL. Returns 0,
 * or 1 if a triangle has zero area. */
static int star_bend(const sd_model *md, const double *x, int i, double *g, int terms, double *EH, double *EK)
{
    const sd_mesh *m = md->mesh;
    const int s0 = m->vt_off[i], nt = m->vt_off[i + 1] - s0;
    const double kap = md->kappa, pref = (2.0 / 3.0) * kap;
    const double *a = x + 3 * i;
    struct { int b, c; double u[3], v[3], N[3], e[3], h; } T[nt > 0 ? nt : 1]; /* h = 1 / (2 |N|) */
    double Ai = 0.0, w[3] = {0.0, 0.0, 0.0};
    /* The angle sum: the argument of the product of the corners' D + iC (C = |N|), with a turn of
     * 2 pi counted whenever the product crosses the negative real axis (each angle is in (0, pi),
     * so the partial sums only turn forward): one atan2 per star instead of one per corner. */
    double zr = 1.0, zi = 0.0, gi[3] = {0.0, 0.0, 0.0}; /* gi: the gradient at i, added once */
    int turns = 0;
    for (int t = 0; t < nt; t++) {
        const int b = m->vt_bc[2 * (s0 + t)], c = m->vt_bc[2 * (s0 + t) + 1];
        double *u = T[t].u, *v = T[t].v, *N = T[t].N, *e = T[t].e, ge[3];
        T[t].b = b; T[t].c = c;
        sub3(u, x + 3 * b, a); sub3(v, x + 3 * c, a); cross3(N, u, v);
        const double nN = sqrt(dot3(N, N)), D = dot3(u, v);
        if (nN == 0.0) return 1;
        const double h = 0.5 / nN;
        T[t].h = h;
        sub3(e, x + 3 * c, x + 3 * b);
        cross3(ge, N, e);
        Ai += 0.5 * nN;
        for (int k = 0; k < 3; k++) w[k] += ge[k] * h;
        const double nr = zr * D - zi * nN, ni = zr * nN + zi * D;
        turns += zi >= 0.0 && ni < 0.0;
        zr = nr; zi = ni;
        /* |z| is the product of the corners' |u||v|: scaled by powers of two (exact, the argument
         * unchanged) before a very fine or very coarse star under- or overflows it */
        const double za = fabs(zr) + fabs(zi);
        if (za < 0x1p-600 || za > 0x1p600) { const double sc = za < 1.0 ? 0x1p600 : 0x1p-600; zr *= sc; zi *= sc; }
        if (!g || !(terms & SD_BEND_K)) continue;
        /* grad_b theta = -(v - (D/|u|^2) u) / C, grad_c theta = -(u - (D/|v|^2) v) / C, grad_i theta = -(both) */
        const double Du = D / dot3(u, u), Dv = D / dot3(v, v), pC = pref * 2.0 * h;
        for (int k = 0; k < 3; k++) {
            const double gb = (Du * u[k] - v[k]) * pC, gc = (Dv * v[k] - u[k]) * pC;
            g[3 * b + k] += gb;
            g[3 * c + k] += gc;
            gi[k] -= gb + gc;
        }
    }
    const double sum = 2.0 * M_PI * turns + atan2(zi, zr);
    const double w2 = dot3(w, w);
    *EH = 1.5 * kap * w2 / Ai;
    *EK = -pref * (2.0 * M_PI - sum);
    if (!g) return 0;
    if (!(terms & SD_BEND_H)) { for (int k = 0; k < 3; k++) g[3 * i + k] += gi[k]; return 0; }
    const double c1 = 3.0 * kap / Ai, c2 = 1.5 * kap * w2 / (Ai * Ai);
    for (int t = 0; t < nt; t++) {
        const double *u = T[t].u, *v = T[t].v, *N = T[t].N, *e = T[t].e, h = T[t].h;
        double exw[3], wxN[3], r[3], ga[3], gb[3], gc[3];
        cross3(exw, e, w);
        cross3(wxN, w, N);
        const double phi = dot3(N, exw) * h, ph = 4.0 * phi * h * h; /* phi / |N|^2 */
        /* The gradient at corner m of this triangle is c1 (p_m x q + s_m h (w x N)) - c2 h (p_m x N)
         * with q = h (e x w) - (phi / |N|^2) N, p_a = b - c = -e, p_b = c - a = v, p_c = a - b = -u and
         * s = (0, -1, 1): that is p_m x r + s_m c1 h (w x N), r = c1 q - c2 h N. */
        const double c2h = c2 * h, c1h = c1 * h;
        for (int k = 0; k < 3; k++) r[k] = c1 * (exw[k] * h - ph * N[k]) - c2h * N[k];
        cross3(ga, r, e); /* (-e) x r */
        cross3(gb, v, r);
        cross3(gc, r, u); /* (-u) x r */
        const int b = T[t].b, c = T[t].c;
        for (int k = 0; k < 3; k++) {
            gi[k] += ga[k];
            g[3 * b + k] += gb[k] - c1h * wxN[k];
            g[3 * c + k] += gc[k] + c1h * wxN[k];
        }
    }
    for (int k = 0; k < 3; k++) g[3 * i + k] += gi[k];
    return 0;
}

/* The bending terms over all interior stars: both energies (+inf if a triangle has zero area), the
 * gradients of `terms` added into g if not NULL. */
static void e_bend(const sd_model *md, const double *x, double *g, int terms, double *EH, double *EK)
{
    const sd_mesh *m = md->mesh;
    double H = 0.0, K = 0.0;
    for (int i = 0; i < m->nv; i++) {
        if (m->boundary[i]) continue;
        double h, k;
        if (star_bend(md, x, i, g, terms, &h, &k) || !isfinite(h) || !isfinite(k)) { *EH = *EK = INFINITY; return; }
        H += h; K += k;
    }
    *EH = H; *EK = K;
}

int sd_star_vertices(const sd_mesh *m, int i, int *vid, int max)
{
    int n = m->vv_off[i + 1] - m->vv_off[i] + 1;
    if (n > max) return -1;
    vid[0] = i;
    for (int s = m->vv_off[i]; s < m->vv_off[i + 1]; s++) vid[1 + s - m->vv_off[i]] = m->vv[s];
    return n;
}

int sd_bend_star_hessian(const sd_model *md, double *xw, int i, double step, double *g, double *blk)
{
    const sd_mesh *m = md->mesh;
    int vid[SD_STAR_MAX];
    const int ns = sd_star_vertices(m, i, vid, SD_STAR_MAX), nl = 3 * ns;
    if (ns < 0) return 1;
    memset(blk, 0, sizeof(double) * (size_t)nl * (size_t)nl);
    if (m->boundary[i] || (!md->active[SD_TERM_BEND_H] && !md->active[SD_TERM_BEND_K])) return 0;
    double gp[3 * SD_STAR_MAX];
    for (int col = 0; col < nl; col++) {
        double *xk = xw + 3 * vid[col / 3] + col % 3, orig = *xk;
        for (int side = 0; side < 2; side++) {
            *xk = orig + (side ? -step : step);
            const int terms = (md->active[SD_TERM_BEND_H] ? SD_BEND_H : 0) | (md->active[SD_TERM_BEND_K] ? SD_BEND_K : 0);
            double EH, EK, E = INFINITY;
            if (!star_bend(md, xw, i, g, terms, &EH, &EK)) E = (terms & SD_BEND_H ? EH : 0.0) + (terms & SD_BEND_K ? EK : 0.0);
            for (int r = 0; r < nl; r++) {
                double *gr = g + 3 * vid[r / 3] + r % 3;
                if (side) blk[(size_t)col * nl + r] = (gp[r] - *gr) / (2.0 * step);
                else gp[r] = *gr;
                *gr = 0.0;
            }
            if (!isfinite(E)) { *xk = orig; return 1; }
        }
        *xk = orig;
    }
    return 0;
}

void sd_stretch_edge_hessian(const sd_model *md, const double *x, int e, double K[9])
{
    const sd_mesh *m = md->mesh;
    int a = m->edge[2 * e], b = m->edge[2 * e + 1];
    double d[3];
    sub3(d, x + 3 * b, x + 3 * a);
    double L2 = dot3(d, d), L = sqrt(L2), r = md->rest[e] / L;
    for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++) K[3 * p + q] = md->k[e] * ((p == q ? 1.0 - r : 0.0) + r * d[p] * d[q] / L2);
}

double sd_attract_hessian_zz(const sd_model *md, const double *x, int i)
{
    if (!md->w_att || md->lj_eps == 0.0 || md->w_att[i] == 0.0) return 0.0;
    double d2v;
    sd_lj(x[3 * i + 2], md->lj_eps, md->lj_sigma, NULL, &d2v);
    return md->w_att[i] * d2v;
}

double sd_term_energy(const sd_model *md, int term, const double *x, double *grad)
{
    switch (term) {
    case SD_TERM_STRETCH: return e_stretch(md, x, grad);
    case SD_TERM_BEND_H: { double h, k; e_bend(md, x, grad, SD_BEND_H, &h, &k); return h; }
    case SD_TERM_BEND_K: { double h, k; e_bend(md, x, grad, SD_BEND_K, &h, &k); return k; }
    case SD_TERM_ATTRACT: return md->w_att ? e_attract(md, x, grad) : 0.0;
    default: return 0.0;
    }
}

double sd_model_energy(const sd_model *md, const double *x, double *grad, double parts[SD_NTERMS])
{
    if (grad) memset(grad, 0, sizeof(double) * 3 * (size_t)md->mesh->nv);
    double E = 0.0;
    const int fused = md->active[SD_TERM_BEND_H] && md->active[SD_TERM_BEND_K];
    for (int t = 0; t < SD_NTERMS; t++) {
        if (fused && t == SD_TERM_BEND_K) continue; /* done with bend_H */
        if (fused && t == SD_TERM_BEND_H) {
            double EH, EK;
            e_bend(md, x, grad, SD_BEND_H | SD_BEND_K, &EH, &EK);
            if (parts) { parts[SD_TERM_BEND_H] = EH; parts[SD_TERM_BEND_K] = EK; }
            E += EH;
            E += EK;
            continue;
        }
        double Et = md->active[t] ? sd_term_energy(md, t, x, grad) : 0.0;
        if (parts) parts[t] = Et;
        E += Et;
    }
    if (md->bias) {
        const int n3 = 3 * md->mesh->nv;
        for (int k = 0; k < n3; k++) E -= md->bias[k] * x[k];
        if (grad) for (int k = 0; k < n3; k++) grad[k] -= md->bias[k];
    }
    return E;
}

void sd_vertex_curvatures(const sd_mesh *m, const double *x, double *H, double *K)
{
    for (int i = 0; i < m->nv; i++) {
        if (m->boundary[i]) { H[i] = K[i] = NAN; continue; }
        double Ai, w[3], sum;
        if (star_sums(m, x, i, &Ai, w, &sum)) { H[i] = K[i] = NAN; continue; }
        H[i] = 1.5 * sqrt(dot3(w, w)) / Ai;
        K[i] = (2.0 * M_PI - sum) / (Ai / 3.0);
    }
}

double sd_shape_height(const sd_mesh *m, const double *x)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < m->nv; i++) {
        double z = x[3 * i + 2];
        if (z < lo) lo = z;
        if (z > hi) hi = z;
    }
    return hi - lo;
}
