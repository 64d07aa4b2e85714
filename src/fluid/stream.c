/* Evenly spaced streamlines (Jobard & Lefer, "Creating evenly-spaced streamlines of arbitrary
 * density", 1997) of a planar field on a uniform grid; see stream.h.
 *
 * A streamline solves dx/ds = t(x), t = u/|u| (the unit direction field, arc length s), so its
 * shape does not depend on the speed, which spans decades around a swimmer. One RK4 step of
 * length h is compared with two of length h/2; the difference over 15 is the local error, kept
 * below tol = 1e-3 d_sep by halving or doubling h within [1e-4, 0.5] d_sep.
 *
 * The points of accepted lines are kept in a cell list of cell size d_sep, so the test "is any
 * point of another line within d of (x, z)" looks at 3 x 3 cells. */
#include "stream.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void sd_lines_free(sd_lines *L)
{
    free(L->x); free(L->z); free(L->start); free(L->len);
    memset(L, 0, sizeof *L);
}

int sd_stream_sample(const sd_stream_field *f, double x, double z, double *ux, double *uz)
{
    const double gx = (x - f->x0) / f->h, gz = (z - f->z0) / f->h;
    if (!(gx >= 0 && gz >= 0 && gx <= f->n - 1 && gz <= f->n - 1)) return 1;
    int i = (int)gx, j = (int)gz;
    if (i > f->n - 2) i = f->n - 2;
    if (j > f->n - 2) j = f->n - 2;
    const double a = gx - i, b = gz - j;
    const int k = j * f->n + i;
    const double w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
    *ux = w00 * f->ux[k] + w10 * f->ux[k + 1] + w01 * f->ux[k + f->n] + w11 * f->ux[k + f->n + 1];
    *uz = w00 * f->uz[k] + w10 * f->uz[k + 1] + w01 * f->uz[k + f->n] + w11 * f->uz[k + f->n + 1];
    return 0;
}

typedef struct {
    const sd_stream_field *f;
    double umin;
    /* points of accepted lines and the cell list */
    double *x, *z;
    int *line, *next, n, cap;
    int *head, nc;
    double cx0, cz0, cell;
} ctx;

/* the unit direction at (x, z): 0 on success, 1 outside, in an excluded region or at a stagnation point */
static int dir(const ctx *C, double x, double z, double *tx, double *tz)
{
    double ux, uz;
    if (sd_stream_sample(C->f, x, z, &ux, &uz)) return 1;
    if (C->f->excluded && C->f->excluded(C->f->ctx, x, z)) return 1;
    const double s = hypot(ux, uz);
    if (!(s > C->umin)) return 1;
    *tx = ux / s; *tz = uz / s;
    return 0;
}

static int rk4(const ctx *C, double x, double z, double h, double *xo, double *zo)
{
    double k1x, k1z, k2x, k2z, k3x, k3z, k4x, k4z;
    if (dir(C, x, z, &k1x, &k1z) || dir(C, x + 0.5 * h * k1x, z + 0.5 * h * k1z, &k2x, &k2z) ||
        dir(C, x + 0.5 * h * k2x, z + 0.5 * h * k2z, &k3x, &k3z) || dir(C, x + h * k3x, z + h * k3z, &k4x, &k4z))
        return 1;
    *xo = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    *zo = z + h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
    return 0;
}

static int cell_of(const ctx *C, double x, double z)
{
    int i = (int)floor((x - C->cx0) / C->cell), j = (int)floor((z - C->cz0) / C->cell);
    if (i < 0) i = 0;
    if (j < 0) j = 0;
    if (i >= C->nc) i = C->nc - 1;
    if (j >= C->nc) j = C->nc - 1;
    return j * C->nc + i;
}

/* is a point of a line other than `self` within d of (x, z)? */
static int near(const ctx *C, double x, double z, double d, int self)
{
    const int c = cell_of(C, x, z), ci = c % C->nc, cj = c / C->nc;
    for (int dj = -1; dj <= 1; dj++)
        for (int di = -1; di <= 1; di++) {
            const int i = ci + di, j = cj + dj;
            if (i < 0 || j < 0 || i >= C->nc || j >= C->nc) continue;
            for (int p = C->head[j * C->nc + i]; p >= 0; p = C->next[p])
                if (C->line[p] != self && hypot(C->x[p] - x, C->z[p] - z) < d) return 1;
        }
    return 0;
}

static int add_point(ctx *C, double x, double z, int line)
{
    if (C->n == C->cap) {
        int cap = C->cap ? 2 * C->cap : 4096;
        double *a = realloc(C->x, sizeof(double) * cap);
        if (a) C->x = a;
        double *b = a ? realloc(C->z, sizeof(double) * cap) : NULL;
        if (b) C->z = b;
        int *l = b ? realloc(C->line, sizeof(int) * cap) : NULL;
        if (l) C->line = l;
        int *nx = l ? realloc(C->next, sizeof(int) * cap) : NULL;
        if (nx) C->next = nx;
        if (!nx) return 1;
        C->cap = cap;
    }
    const int c = cell_of(C, x, z);
    C->x[C->n] = x; C->z[C->n] = z; C->line[C->n] = line;
    C->next[C->n] = C->head[c]; C->head[c] = C->n;
    C->n++;
    return 0;
}

/* one half of a line from (x, z) in direction sgn: its points into px, pz (at most max) */
static int half_line(const ctx *C, double x, double z, double sgn, double dsep, double dtest, int self, double *px, double *pz, int max)
{
    const double tol = 1e-3 * dsep, hmin = 1e-4 * dsep, hmax = 0.5 * dsep;
    double h = 0.25 * dsep, s = 0;
    int n = 0;
    while (n < max) {
        double x1, z1, xa, za, x2, z2;
        if (rk4(C, x, z, sgn * h, &x1, &z1) || rk4(C, x, z, 0.5 * sgn * h, &xa, &za) || rk4(C, xa, za, 0.5 * sgn * h, &x2, &z2)) {
            if (h > 2 * hmin) { h *= 0.5; continue; }
            break;
        }
        const double err = hypot(x2 - x1, z2 - z1) / 15;
        if (err > tol && h > 2 * hmin) { h *= 0.5; continue; }
        x = x2 + (x2 - x1) / 15; z = z2 + (z2 - z1) / 15; /* Richardson: fifth order */
        s += h;
        if (near(C, x, z, dtest, self)) break;
        /* closed on itself: back within d_test of its own start after going round */
        if (s > 4 * dsep && n > 0 && hypot(x - px[0], z - pz[0]) < 0.5 * dtest) break;
        px[n] = x; pz[n] = z; n++;
        if (err < 0.1 * tol && h < hmax) h = fmin(2 * h, hmax);
    }
    return n;
}

int sd_stream_lines(const sd_stream_field *f, double dsep, double dtest, sd_lines *out)
{
    memset(out, 0, sizeof *out);
    if (dtest <= 0) dtest = 0.5 * dsep;
    ctx C;
    memset(&C, 0, sizeof C);
    C.f = f;
    const double Lx = (f->n - 1) * f->h;
    C.cx0 = f->x0; C.cz0 = f->z0; C.cell = dsep;
    C.nc = (int)ceil(Lx / dsep) + 1;
    double umax = 0;
    for (int k = 0; k < f->n * f->n; k++) umax = fmax(umax, hypot(f->ux[k], f->uz[k]));
    C.umin = 1e-6 * umax;
    const int maxh = (int)(40 * Lx / dsep) + 16; /* points per half line */
    C.head = malloc(sizeof(int) * C.nc * C.nc);
    double *bx = malloc(sizeof(double) * maxh), *bz = malloc(sizeof(double) * maxh);
    double *fx = malloc(sizeof(double) * maxh), *fz = malloc(sizeof(double) * maxh);
    int cap_l = 64, rc = 0;
    out->start = malloc(sizeof(int) * cap_l); out->len = malloc(sizeof(int) * cap_l);
    if (!C.head || !bx || !bz || !fx || !fz || !out->start || !out->len) { rc = 1; goto done; }
    for (int k = 0; k < C.nc * C.nc; k++) C.head[k] = -1;
    /* seeds: those next to accepted lines first (a queue over the accepted points), then a lattice */
    const int nlat = (int)(Lx / (2 * dsep)) + 1;
    int lat = 0, qpos = 0;
    for (;;) {
        double sx, sz;
        int found = 0;
        while (!found && qpos < 2 * C.n) {
            /* the point at d_sep to one side of accepted point p, normal to its line */
            const int p = qpos / 2, sg = (qpos % 2) ? 1 : -1;
            qpos++;
            double tx, tz, ax, az;
            if (dir(&C, C.x[p], C.z[p], &tx, &tz)) continue;
            sx = C.x[p] - sg * dsep * tz; sz = C.z[p] + sg * dsep * tx;
            if (!dir(&C, sx, sz, &ax, &az) && !near(&C, sx, sz, 0.99 * dsep, -1)) found = 1;
        }
        while (!found && lat < nlat * nlat) {
            sx = f->x0 + (lat % nlat + 0.5) * 2 * dsep; sz = f->z0 + (lat / nlat + 0.5) * 2 * dsep;
            lat++;
            double ax, az;
            if (!dir(&C, sx, sz, &ax, &az) && !near(&C, sx, sz, 0.99 * dsep, -1)) found = 1;
        }
        if (!found) break;
        const int id = out->nlines;
        int nb = half_line(&C, sx, sz, -1, dsep, dtest, id, bx, bz, maxh);
        int nf = half_line(&C, sx, sz, +1, dsep, dtest, id, fx, fz, maxh);
        if (nb + nf + 1 < 3) continue; /* too short to draw (a seed at a stagnation point) */
        if (id == cap_l) {
            cap_l *= 2;
            int *a = realloc(out->start, sizeof(int) * cap_l);
            if (a) out->start = a;
            int *b = a ? realloc(out->len, sizeof(int) * cap_l) : NULL;
            if (!b) { rc = 1; goto done; }
            out->len = b;
        }
        out->start[id] = C.n; out->len[id] = nb + nf + 1;
        for (int k = nb - 1; k >= 0 && !rc; k--) rc = add_point(&C, bx[k], bz[k], id);
        if (!rc) rc = add_point(&C, sx, sz, id);
        for (int k = 0; k < nf && !rc; k++) rc = add_point(&C, fx[k], fz[k], id);
        if (rc) goto done;
        out->nlines++;
    }
    out->npts = C.n;
    out->x = C.x; out->z = C.z; C.x = C.z = NULL;
done:
    free(C.x); free(C.z); free(C.line); free(C.next); free(C.head);
    free(bx); free(bz); free(fx); free(fz);
    if (rc) sd_lines_free(out);
    return rc;
}
