/* mesh: disk triangulation with qhull, and the topology the energy terms need.
 * See mesh.h for the point layout. */
#include "mesh.h"

#include <libqhull_r/qhull_ra.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int cmp_int2(const void *a, const void *b)
{
    const int *x = a, *y = b;
    if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
    return (x[1] > y[1]) - (x[1] < y[1]);
}

/* The point set: centre, inner rings, the R_in ring, annulus rings, the rim. */
static double *disk_points(int n_B, double R_in, int *np_out)
{
    const double l0 = 2.0 * M_PI / n_B;
    const double h = l0 * sqrt(3.0) / 2.0;
    int m_in = (int)lround(R_in / h), m_out = (int)lround((1.0 - R_in) / h);
    if (m_in < 1) m_in = 1;
    if (m_out < 1) m_out = 1;
    /* ring radii from the centre outwards, excluding r = 0 */
    int nr = m_in + m_out;
    double *rad = malloc(sizeof *rad * (size_t)nr);
    int *cnt = malloc(sizeof *cnt * (size_t)nr);
    if (!rad || !cnt) { free(rad); free(cnt); return NULL; }
    int np = 1;
    for (int k = 0; k < nr; k++) {
        rad[k] = k < m_in ? R_in * (k + 1) / m_in : R_in + (1.0 - R_in) * (k + 1 - m_in) / m_out;
        cnt[k] = k == nr - 1 ? n_B : (int)lround(2.0 * M_PI * rad[k] / l0);
        if (cnt[k] < 3) cnt[k] = 3;
        np += cnt[k];
    }
    double *p = malloc(sizeof *p * 2 * (size_t)np);
    if (!p) { free(rad); free(cnt); return NULL; }
    p[0] = p[1] = 0.0;
    int q = 1;
    for (int k = 0; k < nr; k++) {
        /* the rim starts at angle 0; inner rings alternate a half-step offset */
        double off = ((nr - 1 - k) % 2) ? 0.5 : 0.0;
        for (int j = 0; j < cnt[k]; j++, q++) {
            double phi = 2.0 * M_PI * (j + off) / cnt[k];
            p[2 * q] = rad[k] * cos(phi);
            p[2 * q + 1] = rad[k] * sin(phi);
        }
    }
    free(rad);
    free(cnt);
    *np_out = np;
    return p;
}

static int delaunay(const double *pts, int np, int **tri_out, int *nt_out, char *err, size_t errlen)
{
    qhT qh_qh;
    qhT *qh = &qh_qh;
    coordT *coords = malloc(sizeof *coords * 2 * (size_t)np);
    if (!coords) { snprintf(err, errlen, "out of memory"); return 1; }
    memcpy(coords, pts, sizeof *coords * 2 * (size_t)np);
    char cmd[] = "qhull d Qt Qbb Qc Qz";
    FILE *errfile = fopen("/dev/null", "w");
    qh_zero(qh, errfile);
    int rc = qh_new_qhull(qh, 2, np, coords, False, cmd, NULL, errfile);
    int nt = 0, cap = 2 * np + 16, *tri = NULL;
    if (rc == 0) {
        tri = malloc(sizeof *tri * 3 * (size_t)cap);
        facetT *facet;
        vertexT *vertex, **vertexp;
        FORALLfacets {
            if (facet->upperdelaunay || !tri) continue;
            if (nt == cap) {
                cap *= 2;
                int *t2 = realloc(tri, sizeof *tri * 3 * (size_t)cap);
                if (!t2) { free(tri); tri = NULL; break; }
                tri = t2;
            }
            int k = 0;
            FOREACHvertex_(facet->vertices) {
                if (k < 3) tri[3 * nt + k] = qh_pointid(qh, vertex->point);
                k++;
            }
            if (k == 3) nt++;
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (errfile) fclose(errfile);
    free(coords);
    if (rc != 0 || !tri) {
        free(tri);
        snprintf(err, errlen, "qhull Delaunay triangulation failed (code %d)", rc);
        return 1;
    }
    *tri_out = tri;
    *nt_out = nt;
    return 0;
}

void sd_mesh_free(sd_mesh *m)
{
    if (!m) return;
    free(m->x0); free(m->tri); free(m->edge); free(m->boundary);
    free(m->vt_off); free(m->vt); free(m->vt_bc); free(m->vv_off); free(m->vv); free(m->edge_tri);
    free(m);
}

int sd_mesh_disk(sd_mesh **out, int n_B, double R_in, char *err, size_t errlen)
{
    *out = NULL;
    if (n_B < 6) {
        snprintf(err, errlen, "mesh too coarse: n_B = %d, need at least 6 boundary vertices", n_B);
        return 1;
    }
    if (!(R_in > 0.0 && R_in < 1.0)) {
        snprintf(err, errlen, "R_in = %g must lie strictly between 0 and 1", R_in);
        return 1;
    }
    int np;
    double *p = disk_points(n_B, R_in, &np);
    if (!p) { snprintf(err, errlen, "out of memory"); return 1; }
    int *tri, nt;
    if (delaunay(p, np, &tri, &nt, err, errlen)) { free(p); return 1; }

    sd_mesh *m = calloc(1, sizeof *m);
    if (!m) { free(p); free(tri); snprintf(err, errlen, "out of memory"); return 1; }
    m->nv = np; m->nt = nt; m->n_B = n_B; m->R_in = R_in; m->l0 = 2.0 * M_PI / n_B;
    m->tri = tri;
    m->x0 = calloc(3 * (size_t)np, sizeof *m->x0);
    for (int i = 0; i < np && m->x0; i++) { m->x0[3 * i] = p[2 * i]; m->x0[3 * i + 1] = p[2 * i + 1]; }
    free(p);
    /* orient every triangle counter-clockwise seen from +z */
    for (int t = 0; t < nt && m->x0; t++) {
        const double *a = m->x0 + 3 * tri[3 * t], *b = m->x0 + 3 * tri[3 * t + 1], *c = m->x0 + 3 * tri[3 * t + 2];
        double cr = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if (cr < 0) { int s = tri[3 * t + 1]; tri[3 * t + 1] = tri[3 * t + 2]; tri[3 * t + 2] = s; }
    }
    /* edges: all half-edges sorted, duplicates merged */
    int *he = malloc(sizeof *he * 4 * 3 * (size_t)nt); /* (lo, hi, tri, unused) */
    m->vt_off = calloc((size_t)np + 1, sizeof *m->vt_off);
    m->vt = malloc(sizeof *m->vt * 3 * (size_t)nt);
    m->boundary = calloc((size_t)np, sizeof *m->boundary);
    if (!m->x0 || !he || !m->vt_off || !m->vt || !m->boundary) {
        free(he); sd_mesh_free(m); snprintf(err, errlen, "out of memory"); return 1;
    }
    for (int t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = tri[3 * t + k], b = tri[3 * t + (k + 1) % 3];
            int *h = he + 4 * (3 * t + k);
            h[0] = a < b ? a : b; h[1] = a < b ? b : a; h[2] = t; h[3] = 0;
        }
    qsort(he, 3 * (size_t)nt, sizeof(int) * 4, cmp_int2);
    m->edge = malloc(sizeof *m->edge * 2 * 3 * (size_t)nt);
    m->edge_tri = malloc(sizeof *m->edge_tri * 2 * 3 * (size_t)nt);
    if (!m->edge || !m->edge_tri) { free(he); sd_mesh_free(m); snprintf(err, errlen, "out of memory"); return 1; }
    int ne = 0;
    for (int k = 0; k < 3 * nt;) {
        int *h = he + 4 * k;
        m->edge[2 * ne] = h[0]; m->edge[2 * ne + 1] = h[1];
        m->edge_tri[2 * ne] = h[2]; m->edge_tri[2 * ne + 1] = -1;
        if (k + 1 < 3 * nt && he[4 * (k + 1)] == h[0] && he[4 * (k + 1) + 1] == h[1]) {
            m->edge_tri[2 * ne + 1] = he[4 * (k + 1) + 2];
            k += 2;
        } else {
            m->boundary[h[0]] = m->boundary[h[1]] = 1;
            k += 1;
        }
        ne++;
    }
    free(he);
    m->ne = ne;
    /* vertex -> triangles */
    for (int t = 0; t < nt; t++) for (int k = 0; k < 3; k++) m->vt_off[tri[3 * t + k] + 1]++;
    for (int i = 0; i < np; i++) m->vt_off[i + 1] += m->vt_off[i];
    int *fill = calloc((size_t)np, sizeof *fill);
    m->vv_off = calloc((size_t)np + 1, sizeof *m->vv_off);
    m->vv = malloc(sizeof *m->vv * 2 * (size_t)ne);
    if (!fill || !m->vv_off || !m->vv) { free(fill); sd_mesh_free(m); snprintf(err, errlen, "out of memory"); return 1; }
    m->vt_bc = malloc(sizeof *m->vt_bc * 6 * (size_t)nt);
    if (!m->vt_bc) { free(fill); sd_mesh_free(m); snprintf(err, errlen, "out of memory"); return 1; }
    for (int t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            const int v = tri[3 * t + k], s = m->vt_off[v] + fill[v]++;
            m->vt[s] = t;
            m->vt_bc[2 * s] = tri[3 * t + (k + 1) % 3];
            m->vt_bc[2 * s + 1] = tri[3 * t + (k + 2) % 3];
        }
    /* vertex -> neighbours */
    for (int e = 0; e < ne; e++) { m->vv_off[m->edge[2 * e] + 1]++; m->vv_off[m->edge[2 * e + 1] + 1]++; }
    for (int i = 0; i < np; i++) m->vv_off[i + 1] += m->vv_off[i];
    memset(fill, 0, sizeof *fill * (size_t)np);
    for (int e = 0; e < ne; e++) {
        int a = m->edge[2 * e], b = m->edge[2 * e + 1];
        m->vv[m->vv_off[a] + fill[a]++] = b;
        m->vv[m->vv_off[b] + fill[b]++] = a;
    }
    free(fill);
    int nb = 0;
    for (int i = 0; i < np; i++) nb += m->boundary[i];
    if (nb != n_B) {
        snprintf(err, errlen, "triangulation has %d rim vertices, expected n_B = %d", nb, n_B);
        sd_mesh_free(m);
        return 1;
    }
    *out = m;
    return 0;
}

double sd_mesh_min_angle(const sd_mesh *m)
{
    double amin = M_PI;
    for (int t = 0; t < m->nt; t++)
        for (int k = 0; k < 3; k++) {
            const double *a = m->x0 + 3 * m->tri[3 * t + k];
            const double *b = m->x0 + 3 * m->tri[3 * t + (k + 1) % 3];
            const double *c = m->x0 + 3 * m->tri[3 * t + (k + 2) % 3];
            double u[2] = {b[0] - a[0], b[1] - a[1]}, v[2] = {c[0] - a[0], c[1] - a[1]};
            double ang = atan2(fabs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1]);
            if (ang < amin) amin = ang;
        }
    return amin;
}

int sd_mesh_euler(const sd_mesh *m) { return m->nv - m->ne + m->nt; }
