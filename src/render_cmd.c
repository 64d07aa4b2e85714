/* snapdisk render: draw the mesh of any snapdisk HDF5 output, flat or at a saved sweep point,
 * off-screen to PNG (render.h). Springs are coloured by their swelling (red: rest length scaled
 * up, blue: scaled down, grey: unchanged), the surface by nothing but light, so the curvature is
 * read from the shading. Optionally the Stokesian beads (radius a = a_over_l0 * 2 pi R / n_B) on
 * the vertices; their area fraction is then printed as a results line. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render.h"

int sd_cmd_render(int argc, char **argv);

static const char *const render_usage =
    "usage: snapdisk render FILE.h5 -o OUT.png [options]\n"
    "  --group G        a sweep group with saved shapes (e.g. sweep_e_up); default: the flat mesh\n"
    "  --point K        row of G/positions to draw (negative: from the end; default -1)\n"
    "  --beads A        draw beads of radius A * l0 (l0 = 2 pi R / n_B) and print their area fraction\n"
    "  --elev DEG       camera elevation above the disk plane (default 30)\n"
    "  --azim DEG       camera azimuth about z (default -60)\n"
    "  --size WxH       image size in pixels (default 800x600)\n"
    "  --half-height H  half height of the view in R (default 0.75)\n";

typedef struct { char *file; hid_t f; char err[512]; } h5r;

static int rd_dims(h5r *h, const char *path, hsize_t *dims, int *nd)
{
    if (H5Lexists(h->f, path, H5P_DEFAULT) <= 0) { snprintf(h->err, sizeof h->err, "%s: no dataset '%s'", h->file, path); return 1; }
    hid_t d = H5Dopen2(h->f, path, H5P_DEFAULT), s = d >= 0 ? H5Dget_space(d) : -1;
    if (s < 0) { if (d >= 0) H5Dclose(d); snprintf(h->err, sizeof h->err, "%s: cannot open '%s'", h->file, path); return 1; }
    *nd = H5Sget_simple_extent_ndims(s);
    if (*nd < 1 || *nd > 2) { H5Sclose(s); H5Dclose(d); snprintf(h->err, sizeof h->err, "%s: '%s' is not a 1-D or 2-D dataset", h->file, path); return 1; }
    H5Sget_simple_extent_dims(s, dims, NULL);
    if (*nd == 1) dims[1] = 1;
    H5Sclose(s); H5Dclose(d);
    return 0;
}

/* rows [row, row+nrow) of a 2-D dataset (or all of a 1-D one when row < 0) as doubles or ints */
static int rd(h5r *h, const char *path, hid_t type, long row, void *out)
{
    hsize_t dims[2]; int nd;
    if (rd_dims(h, path, dims, &nd)) return 1;
    hid_t d = H5Dopen2(h->f, path, H5P_DEFAULT), fs = H5Dget_space(d), ms = H5S_ALL;
    herr_t st;
    if (row >= 0) {
        hsize_t off[2] = {(hsize_t)row, 0}, cnt[2] = {1, dims[1]};
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, off, NULL, cnt, NULL);
        ms = H5Screate_simple(1, &cnt[1], NULL);
        st = H5Dread(d, type, ms, fs, H5P_DEFAULT, out);
        H5Sclose(ms);
    } else {
        st = H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out);
    }
    H5Sclose(fs); H5Dclose(d);
    if (st < 0) { snprintf(h->err, sizeof h->err, "%s: cannot read '%s'", h->file, path); return 1; }
    return 0;
}

static int rd_attr(h5r *h, const char *name, double *v)
{
    if (H5Aexists(h->f, name) <= 0) { snprintf(h->err, sizeof h->err, "%s: no root attribute '%s'", h->file, name); return 1; }
    hid_t a = H5Aopen(h->f, name, H5P_DEFAULT);
    herr_t st = H5Aread(a, H5T_NATIVE_DOUBLE, v);
    H5Aclose(a);
    if (st < 0) { snprintf(h->err, sizeof h->err, "%s: cannot read attribute '%s'", h->file, name); return 1; }
    return 0;
}

static int cmp_edge(const void *a, const void *b)
{
    const int *p = a, *q = b;
    return p[0] != q[0] ? (p[0] > q[0]) - (p[0] < q[0]) : (p[1] > q[1]) - (p[1] < q[1]);
}

int sd_cmd_render(int argc, char **argv)
{
    const char *file = NULL, *out = NULL, *group = NULL;
    long point = -1;
    double beads = 0, elev = 30, azim = -60, hh = 0.75;
    int W = 800, H = 600;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end = NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { fputs(render_usage, stdout); return 0; }
        if (a[0] != '-') { if (file) { fprintf(stderr, "snapdisk render: more than one input file\n%s", render_usage); return 2; } file = a; continue; }
        if (!v) { fprintf(stderr, "snapdisk render: option %s needs a value\n%s", a, render_usage); return 2; }
        i++;
        if (!strcmp(a, "-o")) out = v;
        else if (!strcmp(a, "--group")) group = v;
        else if (!strcmp(a, "--point")) point = strtol(v, &end, 10);
        else if (!strcmp(a, "--beads")) beads = strtod(v, &end);
        else if (!strcmp(a, "--elev")) elev = strtod(v, &end);
        else if (!strcmp(a, "--azim")) azim = strtod(v, &end);
        else if (!strcmp(a, "--half-height")) hh = strtod(v, &end);
        else if (!strcmp(a, "--size")) { if (sscanf(v, "%dx%d", &W, &H) != 2) { fprintf(stderr, "snapdisk render: --size wants WxH, got '%s'\n", v); return 2; } }
        else { fprintf(stderr, "snapdisk render: unknown option '%s'\n%s", a, render_usage); return 2; }
        if (end && (*end || end == v)) { fprintf(stderr, "snapdisk render: %s wants a number, got '%s'\n", a, v); return 2; }
        if (!isfinite(beads) || beads < 0 || !isfinite(elev) || !isfinite(azim) || !(hh > 0)) { fprintf(stderr, "snapdisk render: %s: value '%s' out of range\n", a, v); return 2; }
    }
    if (!file || !out) { fputs(render_usage, stderr); return 2; }
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    h5r h = {(char *)file, -1, ""};
    h.f = H5Fis_hdf5(file) > 0 ? H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
    if (h.f < 0) { fprintf(stderr, "snapdisk render: %s: not a readable HDF5 file\n", file); return 1; }
    int rc = 1, nv = 0, nt = 0;
    double *x = NULL, R_in = 0.5, nB = 0, alpha = 1.0;
    int *tri = NULL;
    float *vc = NULL, *lc = NULL, *bc = NULL;
    int *edges = NULL;
    sd_render *r = NULL;
    hsize_t d[2]; int nd;
    if (rd_dims(&h, "mesh/x0", d, &nd) || d[1] != 3) { if (!h.err[0]) snprintf(h.err, sizeof h.err, "%s: mesh/x0 is not N x 3", file); goto out; }
    nv = (int)d[0];
    if (rd_dims(&h, "mesh/triangles", d, &nd) || d[1] != 3) { if (!h.err[0]) snprintf(h.err, sizeof h.err, "%s: mesh/triangles is not M x 3", file); goto out; }
    nt = (int)d[0];
    x = malloc(sizeof(double) * 3 * nv); tri = malloc(sizeof(int) * 3 * nt);
    if (!x || !tri) { snprintf(h.err, sizeof h.err, "out of memory"); goto out; }
    if (rd(&h, "mesh/x0", H5T_NATIVE_DOUBLE, -1, x) || rd(&h, "mesh/triangles", H5T_NATIVE_INT, -1, tri)) goto out;
    for (int k = 0; k < 3 * nt; k++) if (tri[k] < 0 || tri[k] >= nv) { snprintf(h.err, sizeof h.err, "%s: triangle index %d out of range", file, tri[k]); goto out; }
    if (rd_attr(&h, "mesh.R_in", &R_in) || rd_attr(&h, "mesh.n_B", &nB)) goto out;
    if (group) {
        char path[256];
        snprintf(path, sizeof path, "%s/positions", group);
        if (rd_dims(&h, path, d, &nd)) goto out;
        if (d[1] != (hsize_t)3 * nv) { snprintf(h.err, sizeof h.err, "%s: %s has %llu columns, the mesh %d vertices", file, path, (unsigned long long)d[1], nv); goto out; }
        long n = (long)d[0], k = point < 0 ? n + point : point;
        if (k < 0 || k >= n) { snprintf(h.err, sizeof h.err, "%s: --point %ld out of range (%ld shapes in %s)", file, point, n, group); goto out; }
        if (rd(&h, path, H5T_NATIVE_DOUBLE, k, x)) goto out;
        snprintf(path, sizeof path, "%s/alpha", group);
        double *al = malloc(sizeof(double) * n);
        if (!al || rd(&h, path, H5T_NATIVE_DOUBLE, -1, al)) { free(al); goto out; }
        alpha = al[k];
        free(al);
        point = k;
    }
    /* springs = unique triangle edges; coloured by swelling: inner (midpoint r <= R_in) x alpha, outer x 1/alpha */
    edges = malloc(sizeof(int) * 6 * nt);
    if (!edges) goto out;
    int ne = 0;
    for (int t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = tri[3 * t + k], b = tri[3 * t + (k + 1) % 3];
            edges[2 * ne] = a < b ? a : b; edges[2 * ne + 1] = a < b ? b : a; ne++;
        }
    qsort(edges, ne, 2 * sizeof(int), cmp_edge);
    int nu = 0;
    for (int e = 0; e < ne; e++)
        if (!nu || edges[2 * e] != edges[2 * (nu - 1)] || edges[2 * e + 1] != edges[2 * (nu - 1) + 1]) {
            edges[2 * nu] = edges[2 * e]; edges[2 * nu + 1] = edges[2 * e + 1]; nu++;
        }
    /* the swelling mode: homogeneous frame scenes scale every spring by alpha */
    double homog = 0;
    if (H5Aexists(h.f, "swelling.mode") > 0) { /* stored as an enum index or string; treat a string "homogeneous" */
        hid_t aa = H5Aopen(h.f, "swelling.mode", H5P_DEFAULT), ty = H5Aget_type(aa);
        if (H5Tget_class(ty) == H5T_STRING) {
            char buf[64] = "";
            hid_t mt = H5Tcopy(ty);
            if (H5Tis_variable_str(ty) > 0) { char *s = NULL; H5Aread(aa, mt, &s); if (s) { homog = !strcmp(s, "homogeneous"); H5free_memory(s); } }
            else { H5Aread(aa, mt, buf); homog = !strncmp(buf, "homogeneous", 11); }
            H5Tclose(mt);
        } else {
            H5Aread(aa, H5T_NATIVE_DOUBLE, &homog);
        }
        H5Tclose(ty); H5Aclose(aa);
    }
    vc = malloc(sizeof(float) * 3 * nv); lc = malloc(sizeof(float) * 3 * nu);
    if (!vc || !lc) goto out;
    for (int i = 0; i < nv; i++) { vc[3 * i] = 0.86f; vc[3 * i + 1] = 0.86f; vc[3 * i + 2] = 0.84f; }
    for (int e = 0; e < nu; e++) {
        int a = edges[2 * e], b = edges[2 * e + 1];
        double mx = 0.5 * (x[3 * a] + x[3 * b]), my = 0.5 * (x[3 * a + 1] + x[3 * b + 1]);
        int inner = homog || sqrt(mx * mx + my * my) <= R_in * 1.0001;
        double s = inner ? alpha : 1.0 / alpha;
        const float red[3] = {0.80f, 0.10f, 0.10f}, blue[3] = {0.10f, 0.25f, 0.80f}, grey[3] = {0.35f, 0.35f, 0.35f};
        const float *c = fabs(s - 1) < 1e-12 ? grey : (s > 1 ? red : blue);
        memcpy(lc + 3 * e, c, 3 * sizeof(float));
    }
    r = sd_render_create(W, H, h.err, sizeof h.err);
    if (!r) goto out;
    const float bg[3] = {1, 1, 1};
    double ctr[3] = {0, 0, 0};
    for (int i = 0; i < nv; i++) ctr[2] += x[3 * i + 2] / nv;
    sd_render_camera(r, elev, azim, ctr, hh);
    sd_render_clear(r, bg);
    if (beads > 0) {
        double a = beads * 2 * M_PI / nB;
        bc = malloc(sizeof(float) * 3 * nv);
        if (!bc) goto out;
        for (int i = 0; i < nv; i++) { bc[3 * i] = 0.85f; bc[3 * i + 1] = 0.55f; bc[3 * i + 2] = 0.10f; }
        sd_render_triangles(r, nv, x, nt, tri, vc);
        sd_render_lines(r, x, nu, edges, lc, 1.0f);
        sd_render_spheres(r, nv, x, a, bc);
        printf("bead_area_fraction\t%.10g\t1\tN pi a^2 / (pi R^2): the area the %d beads of radius a = %g R cover (published: under 5 %%)\n",
               nv * a * a, nv, a);
        printf("bead_radius\t%.10g\tR\ta = %g * 2 pi R / n_B\n", a, beads);
    } else {
        sd_render_triangles(r, nv, x, nt, tri, vc);
        sd_render_lines(r, x, nu, edges, lc, 1.2f);
    }
    if (sd_render_png(r, out, h.err, sizeof h.err)) goto out;
    if (group) fprintf(stderr, "snapdisk render: %s point %ld (alpha = %.6g) -> %s\n", group, point, alpha, out);
    rc = 0;
out:
    if (rc) fprintf(stderr, "snapdisk render: %s\n", h.err[0] ? h.err : "failed");
    sd_render_free(r);
    free(x); free(tri); free(vc); free(lc); free(bc); free(edges);
    H5Fclose(h.f);
    return rc;
}
