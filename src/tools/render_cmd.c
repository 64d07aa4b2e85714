/* snapdisk render: draw the mesh of any snapdisk HDF5 output, flat or at a saved sweep point,
 * off-screen to PNG (render.h). Springs are coloured by their swelling (red: rest length scaled
 * up, blue: scaled down, grey: unchanged), the surface by nothing but light, so the curvature is
 * read from the shading. Further views for the paper's illustrations, all from the data:
 *   --beads A        the Stokesian beads (radius a = A * 2 pi R / n_B) on the vertices, and the
 *                    area fraction they cover printed as a results line (fig 9);
 *   --fill regions   the surface coloured by the swelling of its region (fig 2);
 *   --rest-pieces    the inner disk and the annulus each at its own rest shape, x alpha and x 1/alpha,
 *                    drawn flat and apart: the incompatibility that makes the disk buckle (fig 2);
 *   --frame          the rigid frame at the rim and the attractive centre r < R_c (fig 7);
 *   --one-ring X,Y   the star of the interior vertex nearest (X, Y), its area A_i and the angles
 *                    theta_j, with label positions printed for the plot (fig 3);
 *   --nine-bead K    state K (1, 2, 3) of a 9-bead output (fig 12). */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "readguard.h"
#include "render.h"

int sd_cmd_render(int argc, char **argv);

static const char *const render_usage =
    "usage: snapdisk render FILE.h5 -o OUT.png [options]\n"
    "  --group G        a group with saved shapes (sweep_e_up, shapes_cycle1, snaps_cycle1, ...); default: the flat mesh\n"
    "  --point K        row of G/positions to draw (negative: from the end; default -1)\n"
    "  --alpha A        the swelling factor the colours refer to (default: G/alpha of that row, else 1)\n"
    "  --beads A        draw beads of radius A * l0 (l0 = 2 pi R / n_B) and print their area fraction\n"
    "  --fill regions   colour the surface by the swelling of its region (red swells, blue shrinks)\n"
    "  --rest-pieces    draw the inner disk (x alpha) and the annulus (x 1/alpha) at their rest shapes\n"
    "  --frame          draw the rigid frame and the attractive centre (radius frame.R_c)\n"
    "  --no-mesh        with --frame: the frame alone\n"
    "  --no-springs     the surface without its springs\n"
    "  --one-ring X,Y   the one-ring of the interior vertex nearest (X, Y); prints label pixel positions\n"
    "  --nine-bead K    FILE is a 9-bead output: draw its state K (1, 2 or 3), or with 0 the row --point of its trajectory\n"
    "  --strain S       colour the surface by the local spring strain, blue -S .. white .. red +S\n"
    "  --elev DEG       camera elevation above the disk plane (default 30)\n"
    "  --azim DEG       camera azimuth about z (default -60)\n"
    "  --size WxH       image size in pixels (default 800x600)\n"
    "  --half-height H  half height of the view in R (default 0.75)\n"
    "  --centre X,Y,Z   the point the camera looks at (default: the shape's centre)\n";

typedef struct { const char *file; hid_t f; char err[512]; } h5r;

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

/* row `row` of a 2-D dataset (or all of it when row < 0) as doubles or ints */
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

/* a root attribute as a double; missing: *v keeps its default unless required */
static int rd_attr(h5r *h, const char *name, double *v, int required)
{
    if (H5Aexists(h->f, name) <= 0) {
        if (!required) return 0;
        snprintf(h->err, sizeof h->err, "%s: no root attribute '%s'", h->file, name);
        return 1;
    }
    hid_t a = H5Aopen(h->f, name, H5P_DEFAULT), ty = H5Aget_type(a);
    herr_t st = H5Tget_class(ty) == H5T_STRING ? -1 : H5Aread(a, H5T_NATIVE_DOUBLE, v);
    H5Tclose(ty); H5Aclose(a);
    if (st < 0) { snprintf(h->err, sizeof h->err, "%s: cannot read attribute '%s' as a number", h->file, name); return 1; }
    return 0;
}

/* a root string attribute equals val */
static int attr_is(h5r *h, const char *name, const char *val)
{
    int eq = 0;
    if (H5Aexists(h->f, name) <= 0) return 0;
    hid_t a = H5Aopen(h->f, name, H5P_DEFAULT), ty = H5Aget_type(a);
    if (H5Tget_class(ty) == H5T_STRING) {
        hid_t mt = H5Tcopy(ty);
        if (H5Tis_variable_str(ty) > 0) {
            char *s = NULL;
            if (H5Aread(a, mt, &s) >= 0 && s) { eq = !strcmp(s, val); H5free_memory(s); }
        } else {
            size_t n = H5Tget_size(ty);
            char *buf = calloc(n + 1, 1);
            if (buf && H5Aread(a, mt, buf) >= 0) eq = !strcmp(buf, val);
            free(buf);
        }
        H5Tclose(mt);
    }
    H5Tclose(ty); H5Aclose(a);
    return eq;
}

/* the last read: the file is closed and the crash guard disarmed before anything is drawn or
 * written, so a crash after this point is not blamed on the file, and no PNG exists while the
 * library reads (readguard.h) */
static void done_reading(h5r *h)
{
    if (h->f >= 0) H5Fclose(h->f);
    h->f = -1;
    sd_readguard_end();
}

static int cmp_edge(const void *a, const void *b)
{
    const int *p = a, *q = b;
    return p[0] != q[0] ? (p[0] > q[0]) - (p[0] < q[0]) : (p[1] > q[1]) - (p[1] < q[1]);
}

/* the unique edges of a triangle list, sorted; returns their number (edges: 6 nt ints) */
static int mesh_edges(int nt, const int *tri, int *edges)
{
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
    return nu;
}

/* the rest-length factor of the region a reference point (px, py) lies in: alpha on the inner disk
 * r <= R_in (and everywhere under homogeneous swelling), 1/alpha on the annulus */
static double region_scale(int homog, double R_in, double alpha, double px, double py)
{
    return homog || hypot(px, py) <= R_in * 1.0001 ? alpha : 1.0 / alpha;
}

static void set3(float *c, const float v[3]) { c[0] = v[0]; c[1] = v[1]; c[2] = v[2]; }

static const float C_SURF[3] = {0.86f, 0.86f, 0.84f}, C_RED[3] = {0.80f, 0.10f, 0.10f}, C_BLUE[3] = {0.10f, 0.25f, 0.80f},
                   C_GREY[3] = {0.35f, 0.35f, 0.35f}, C_FILL_SWELL[3] = {0.95f, 0.55f, 0.52f}, C_FILL_SHRINK[3] = {0.55f, 0.68f, 0.95f},
                   C_FRAME[3] = {0.30f, 0.30f, 0.34f}, C_ATTR[3] = {0.90f, 0.18f, 0.15f}, C_ATTR_SURF[3] = {0.97f, 0.70f, 0.66f},
                   C_CYAN[3] = {0.45f, 0.88f, 0.95f}, C_DARK[3] = {0.10f, 0.10f, 0.10f}, C_ARC[3] = {0.75f, 0.05f, 0.35f},
                   C_GREEN[3] = {0.15f, 0.65f, 0.25f}, C_ORANGE[3] = {0.85f, 0.55f, 0.10f};

/* the frame: a flat ring R .. 1.1 R at the height z0 of the disk's rim and the attractive centre
 * r < R_c, red, just below it (the swimming frame moves with the disk) */
static void draw_frame(sd_render *r, double R_c, int attraction, double z0)
{
    enum { NS = 96 };
    double x[3 * 2 * NS + 3 * (NS + 1)];
    int tri[3 * 2 * NS + 3 * NS];
    float c[3 * 2 * NS + 3 * (NS + 1)];
    for (int k = 0; k < NS; k++) {
        double p = 2 * M_PI * k / NS;
        for (int q = 0; q < 2; q++) {
            double rr = q ? 1.1 : 1.0;
            double *v = x + 3 * (2 * k + q);
            v[0] = rr * cos(p); v[1] = rr * sin(p); v[2] = z0;
            set3(c + 3 * (2 * k + q), C_FRAME);
        }
        int a = 2 * k, b = 2 * k + 1, a2 = 2 * ((k + 1) % NS), b2 = a2 + 1;
        int *t = tri + 6 * k;
        t[0] = a; t[1] = b; t[2] = b2; t[3] = a; t[4] = b2; t[5] = a2;
    }
    sd_render_triangles(r, 2 * NS, x, 2 * NS, tri, c);
    if (!attraction) return;
    double *y = x;
    float *cy = c;
    y[0] = y[1] = 0; y[2] = z0 - 0.004;
    set3(cy, C_ATTR);
    for (int k = 0; k < NS; k++) {
        double p = 2 * M_PI * k / NS;
        y[3 * (k + 1)] = R_c * cos(p); y[3 * (k + 1) + 1] = R_c * sin(p); y[3 * (k + 1) + 2] = z0 - 0.004;
        set3(cy + 3 * (k + 1), C_ATTR);
        tri[3 * k] = 0; tri[3 * k + 1] = k + 1; tri[3 * k + 2] = (k + 1) % NS + 1;
    }
    sd_render_triangles(r, NS + 1, y, NS, tri, cy);
}

/* fig 12: a state of the 9-bead swimmer, beads coloured as in the paper (centre red, inner ring
 * blue, frame green) with the connection lines of its structure */
static int render_nine_bead(h5r *h, int state, long point, sd_render *r, double elev, double azim, double hh, const double *centre)
{
    double x[27], a = 0.1;
    hsize_t d[2]; int nd;
    const char *ds = state ? "beads9/states" : "beads9/positions";
    if (rd_dims(h, ds, d, &nd)) return 1;
    long rows = (long)d[0], row = state ? state - 1 : (point < 0 ? rows + point : point);
    if (d[1] != 27 || (state && rows != 3)) { snprintf(h->err, sizeof h->err, "%s: %s is not %s x 27", h->file, ds, state ? "3" : "N"); return 1; }
    if (row < 0 || row >= rows) { snprintf(h->err, sizeof h->err, "%s: --point %ld out of range (%ld rows in %s)", h->file, point, rows, ds); return 1; }
    if (rd(h, ds, H5T_NATIVE_DOUBLE, row, x) || rd_attr(h, "beads9.a", &a, 0)) return 1;
    done_reading(h);
    double ctr[3] = {0, 0, 0};
    for (int i = 0; i < 9; i++) for (int c = 0; c < 3; c++) ctr[c] += x[3 * i + c] / 9;
    if (centre) memcpy(ctr, centre, sizeof ctr);
    sd_render_camera(r, elev, azim, ctr, hh);
    const float bg[3] = {1, 1, 1};
    sd_render_clear(r, bg);
    int seg[2 * 16], ns = 0;
    for (int k = 0; k < 4; k++) {
        seg[2 * ns] = 0; seg[2 * ns + 1] = 1 + k; ns++;                      /* centre - inner ring */
        seg[2 * ns] = 1 + k; seg[2 * ns + 1] = 5 + k; ns++;                  /* inner ring - frame */
        seg[2 * ns] = 1 + k; seg[2 * ns + 1] = 1 + (k + 1) % 4; ns++;        /* inner ring */
        seg[2 * ns] = 5 + k; seg[2 * ns + 1] = 5 + (k + 1) % 4; ns++;        /* frame */
    }
    float lc[3 * 16], bc[27];
    for (int l = 0; l < ns; l++) set3(lc + 3 * l, C_GREY);
    for (int i = 0; i < 9; i++) set3(bc + 3 * i, i == 0 ? C_RED : (i < 5 ? C_BLUE : C_GREEN));
    sd_render_lines(r, x, ns, seg, lc, 2.5f);
    sd_render_spheres(r, 9, x, a, bc);
    return 0;
}

/* a mesh and one of its shapes, as read from a file */
typedef struct {
    int nv, nt;
    double *x, *x0;
    int *tri;
    double R_in, nB, R_c, attr_on, alpha;
    long point;
} shape_t;

/* The mesh of the file (mesh/x0, mesh/triangles, the scene's radii and frame) and, with group, the
 * shape of its row point (negative: from the end) and that row's alpha into S (the caller frees
 * x, x0, tri). Returns 0, or 1 with the message in h->err. */
static int read_shape(h5r *h, const char *group, long point, shape_t *S)
{
    hsize_t d[2]; int nd;
    if (rd_dims(h, "mesh/x0", d, &nd) || d[1] != 3) { if (!h->err[0]) snprintf(h->err, sizeof h->err, "%s: mesh/x0 is not N x 3", h->file); return 1; }
    S->nv = (int)d[0];
    if (rd_dims(h, "mesh/triangles", d, &nd) || d[1] != 3) { if (!h->err[0]) snprintf(h->err, sizeof h->err, "%s: mesh/triangles is not M x 3", h->file); return 1; }
    S->nt = (int)d[0];
    const int nv = S->nv, nt = S->nt;
    double *x = S->x = malloc(sizeof(double) * 3 * nv), *x0 = S->x0 = malloc(sizeof(double) * 3 * nv);
    int *tri = S->tri = malloc(sizeof(int) * 3 * nt);
    if (!x || !x0 || !tri) { snprintf(h->err, sizeof h->err, "out of memory"); return 1; }
    if (rd(h, "mesh/x0", H5T_NATIVE_DOUBLE, -1, x0) || rd(h, "mesh/triangles", H5T_NATIVE_INT, -1, tri)) return 1;
    memcpy(x, x0, sizeof(double) * 3 * nv);
    for (int k = 0; k < 3 * nt; k++) if (tri[k] < 0 || tri[k] >= nv) { snprintf(h->err, sizeof h->err, "%s: triangle index %d out of range", h->file, tri[k]); return 1; }
    if (rd_attr(h, "mesh.R_in", &S->R_in, 1) || rd_attr(h, "mesh.n_B", &S->nB, 1) || rd_attr(h, "frame.R_c", &S->R_c, 0) ||
        rd_attr(h, "frame.attraction", &S->attr_on, 0))
        return 1;
    if (group) {
        char path[256];
        snprintf(path, sizeof path, "%s/positions", group);
        if (rd_dims(h, path, d, &nd)) return 1;
        if (d[1] != (hsize_t)3 * nv) { snprintf(h->err, sizeof h->err, "%s: %s has %llu columns, the mesh %d vertices", h->file, path, (unsigned long long)d[1], nv); return 1; }
        long n = (long)d[0], k = point < 0 ? n + point : point;
        if (k < 0 || k >= n) { snprintf(h->err, sizeof h->err, "%s: --point %ld out of range (%ld shapes in %s)", h->file, point, n, group); return 1; }
        if (rd(h, path, H5T_NATIVE_DOUBLE, k, x)) return 1;
        snprintf(path, sizeof path, "%s/alpha", group);
        if (H5Lexists(h->f, path, H5P_DEFAULT) > 0) {
            double *al = malloc(sizeof(double) * n);
            if (!al || rd(h, path, H5T_NATIVE_DOUBLE, -1, al)) { free(al); return 1; }
            S->alpha = al[k];
            free(al);
        }
        S->point = k;
        for (int i = 0; i < 3 * nv; i++)
            if (!isfinite(x[i])) { snprintf(h->err, sizeof h->err, "%s: %s row %ld holds a non-finite coordinate", h->file, path, k); return 1; }
    }
    return 0;
}

/* The command line of `snapdisk render`. */
typedef struct {
    const char *file, *out, *group, *fill;
    long point;
    double beads, elev, azim, hh, alpha_set, ring_xy[2], centre[3], srange;
    int W, H, rest_pieces, frame, no_mesh, no_springs, nine, have_centre, strain;
} render_opts;

/* Fills o from the command line. Returns -1 to go on, or the exit status (0 after --help, 2 for a
 * usage error, with its message). */
static int parse_args(int argc, char **argv, render_opts *o)
{
    *o = (render_opts){.point = -1, .elev = 30, .azim = -60, .hh = 0.75, .alpha_set = NAN, .ring_xy = {NAN, NAN}, .srange = 0.02,
                       .W = 800, .H = 600, .nine = -1};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end = NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { fputs(render_usage, stdout); return 0; }
        if (a[0] != '-') { if (o->file) { fprintf(stderr, "snapdisk render: more than one input file\n%s", render_usage); return 2; } o->file = a; continue; }
        if (!strcmp(a, "--rest-pieces")) { o->rest_pieces = 1; continue; }
        if (!strcmp(a, "--frame")) { o->frame = 1; continue; }
        if (!strcmp(a, "--no-mesh")) { o->no_mesh = 1; continue; }
        if (!strcmp(a, "--no-springs")) { o->no_springs = 1; continue; }
        if (!v) { fprintf(stderr, "snapdisk render: option %s needs a value\n%s", a, render_usage); return 2; }
        i++;
        if (!strcmp(a, "-o")) o->out = v;
        else if (!strcmp(a, "--group")) o->group = v;
        else if (!strcmp(a, "--point")) o->point = strtol(v, &end, 10);
        else if (!strcmp(a, "--beads")) o->beads = strtod(v, &end);
        else if (!strcmp(a, "--alpha")) o->alpha_set = strtod(v, &end);
        else if (!strcmp(a, "--elev")) o->elev = strtod(v, &end);
        else if (!strcmp(a, "--azim")) o->azim = strtod(v, &end);
        else if (!strcmp(a, "--half-height")) o->hh = strtod(v, &end);
        else if (!strcmp(a, "--nine-bead")) o->nine = (int)strtol(v, &end, 10);
        else if (!strcmp(a, "--strain")) { o->srange = strtod(v, &end); o->strain = 1; if (!(o->srange > 0)) { fprintf(stderr, "snapdisk render: --strain wants a range > 0, got '%s'\n", v); return 2; } }
        else if (!strcmp(a, "--fill")) {
            if (strcmp(v, "regions")) { fprintf(stderr, "snapdisk render: --fill knows only 'regions', not '%s'\n", v); return 2; }
            o->fill = v;
        } else if (!strcmp(a, "--size")) {
            char c;
            if (sscanf(v, "%dx%d%c", &o->W, &o->H, &c) != 2) { fprintf(stderr, "snapdisk render: --size wants WxH, got '%s'\n", v); return 2; }
        } else if (!strcmp(a, "--one-ring")) {
            char c;
            if (sscanf(v, "%lf,%lf%c", &o->ring_xy[0], &o->ring_xy[1], &c) != 2 || !isfinite(o->ring_xy[0]) || !isfinite(o->ring_xy[1])) {
                fprintf(stderr, "snapdisk render: --one-ring wants X,Y, got '%s'\n", v);
                return 2;
            }
        } else if (!strcmp(a, "--centre")) {
            char c;
            if (sscanf(v, "%lf,%lf,%lf%c", &o->centre[0], &o->centre[1], &o->centre[2], &c) != 3) { fprintf(stderr, "snapdisk render: --centre wants X,Y,Z, got '%s'\n", v); return 2; }
            o->have_centre = 1;
        } else { fprintf(stderr, "snapdisk render: unknown option '%s'\n%s", a, render_usage); return 2; }
        if (end && (*end || end == v)) { fprintf(stderr, "snapdisk render: %s wants a number, got '%s'\n", a, v); return 2; }
        if (!isfinite(o->beads) || o->beads < 0 || !isfinite(o->elev) || !isfinite(o->azim) || !(o->hh > 0) || (!isnan(o->alpha_set) && !(o->alpha_set > 0 && isfinite(o->alpha_set)))) {
            fprintf(stderr, "snapdisk render: %s: value '%s' out of range\n", a, v);
            return 2;
        }
        if (!strcmp(a, "--nine-bead") && (o->nine < 0 || o->nine > 3)) { fprintf(stderr, "snapdisk render: --nine-bead wants 1, 2 or 3 (a state) or 0 (the row --point of beads9/positions), got '%s'\n", v); return 2; }
    }
    if (!o->file || !o->out) { fputs(render_usage, stderr); return 2; }
    if (o->no_mesh && !o->frame) { fprintf(stderr, "snapdisk render: --no-mesh goes with --frame\n"); return 2; }
    return -1;
}

/* Vertex colours vc from the mean relative strain of the springs at each vertex (rest lengths at
 * the springs' swelling factors es): blue compressed, white, red stretched, saturated at +-srange.
 * Returns 0, or 1 (out of memory). */
static int strain_colours(int nv, int nu, const int *edges, const double *x, const double *x0, const double *es, double srange, float *vc)
{
    double *sv = calloc((size_t)nv, sizeof(double));
    int *cn = calloc((size_t)nv, sizeof(int));
    if (!sv || !cn) { free(sv); free(cn); return 1; }
    for (int e = 0; e < nu; e++) {
        int a = edges[2 * e], b = edges[2 * e + 1];
        double l = 0, l0 = 0;
        for (int c = 0; c < 3; c++) { l += pow(x[3 * a + c] - x[3 * b + c], 2); l0 += pow(x0[3 * a + c] - x0[3 * b + c], 2); }
        double eps = sqrt(l) / (es[e] * sqrt(l0)) - 1;
        sv[a] += eps; sv[b] += eps; cn[a]++; cn[b]++;
    }
    for (int i = 0; i < nv; i++) {
        double u = fmax(-1, fmin(1, (cn[i] ? sv[i] / cn[i] : 0) / srange));
        /* blue (compressed) - white - red (stretched) */
        float c3[3] = {u < 0 ? (float)(1 + 0.8 * u) : 1.0f, (float)(1 - 0.8 * fabs(u)), u > 0 ? (float)(1 - 0.8 * u) : 1.0f};
        set3(vc + 3 * i, c3);
    }
    free(sv); free(cn);
    return 0;
}

/* The rest pieces: every triangle its own three corners (vertex 3t + k) of the reference x0, scaled
 * about the centre by its region's factor ts[t]; the inner disk a little above the annulus so their
 * overlap (alpha > 1) shows. y (9 nt) and ty (3 nt) are the caller's. */
static void rest_pieces_of(int nt, const double *x0, const int *tri, const double *ts, double alpha, int homog, double *y, int *ty)
{
    for (int t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            const double *p = x0 + 3 * tri[3 * t + k];
            y[9 * t + 3 * k] = ts[t] * p[0]; y[9 * t + 3 * k + 1] = ts[t] * p[1];
            y[9 * t + 3 * k + 2] = ts[t] == alpha && !homog ? 0.003 : 0;
            ty[3 * t + k] = 3 * t + k;
        }
}

/* fig 3: the one-ring of the interior vertex nearest to ring_xy in the flat reference x0, drawn at
 * x: the star's triangles cyan, the spokes and its rim dark, the angle theta_j of one neighbour as
 * an arc; the labels' pixel anchors printed for the plot. The camera looks at centre (NULL: the
 * vertex). Returns 0, or 1 with a message in err (empty: out of memory). */
static int draw_one_ring(sd_render *r, const char *file, const double *ring_xy, int nv, int nt, const double *x, const double *x0, const int *tri,
                         const float *vc, float *lc, int nu, const int *edges, double elev, double azim, double hh, const double *centre,
                         char *err, size_t errlen)
{
    int c = -1;
    double best = INFINITY;
    for (int i = 0; i < nv; i++) {
        double r0 = hypot(x0[3 * i], x0[3 * i + 1]), dd = hypot(x0[3 * i] - ring_xy[0], x0[3 * i + 1] - ring_xy[1]);
        if (r0 < 1 - 1e-9 && dd < best) { best = dd; c = i; }
    }
    int *star = malloc(sizeof(int) * 3 * nt), *rest = malloc(sizeof(int) * 3 * nt), ns = 0, nr = 0, nb[64], nn = 0;
    if (!star || !rest || c < 0) { free(star); free(rest); snprintf(err, errlen, c < 0 ? "no interior vertex" : "out of memory"); return 1; }
    for (int t = 0; t < nt; t++) {
        int in = tri[3 * t] == c || tri[3 * t + 1] == c || tri[3 * t + 2] == c;
        memcpy(in ? star + 3 * ns++ : rest + 3 * nr++, tri + 3 * t, 3 * sizeof(int));
        if (in)
            for (int k = 0; k < 3; k++) {
                int j = tri[3 * t + k], seen = j == c;
                for (int q = 0; q < nn; q++) seen |= nb[q] == j;
                if (!seen && nn < 64) nb[nn++] = j;
            }
    }
    /* neighbours in order of their angle about the centre, in the flat reference */
    double ang[64];
    for (int q = 0; q < nn; q++) ang[q] = atan2(x0[3 * nb[q] + 1] - x0[3 * c + 1], x0[3 * nb[q]] - x0[3 * c]);
    for (int q = 1; q < nn; q++)
        for (int p = q; p > 0 && ang[p - 1] > ang[p]; p--) {
            double ta = ang[p]; ang[p] = ang[p - 1]; ang[p - 1] = ta;
            int tb = nb[p]; nb[p] = nb[p - 1]; nb[p - 1] = tb;
        }
    float *cc = malloc(sizeof(float) * 3 * nv);
    if (!cc) { free(star); free(rest); return 1; }
    for (int i = 0; i < nv; i++) set3(cc + 3 * i, C_CYAN);
    const double *pc = x + 3 * c;
    double lmin = INFINITY;
    for (int q = 0; q < nn; q++) lmin = fmin(lmin, sqrt(pow(x[3 * nb[q]] - pc[0], 2) + pow(x[3 * nb[q] + 1] - pc[1], 2) + pow(x[3 * nb[q] + 2] - pc[2], 2)));
    double ctr[3];
    memcpy(ctr, centre ? centre : pc, sizeof ctr);
    const float bg[3] = {1, 1, 1};
    sd_render_camera(r, elev, azim, ctr, hh);
    sd_render_clear(r, bg);
    sd_render_triangles(r, nv, x, nr, rest, vc);
    sd_render_triangles(r, nv, x, ns, star, cc);
    for (int e = 0; e < nu; e++) set3(lc + 3 * e, C_GREY);
    sd_render_lines(r, x, nu, edges, lc, 1.0f);
    /* the spokes and the rim of the star, dark; the angle arcs at the centre */
    enum { NA = 16 };
    double *ax = malloc(sizeof(double) * 3 * (nn * (NA + 1) + 1));
    int *sg = malloc(sizeof(int) * 2 * (nn * (NA + 2) + 2 * nn)), nsg = 0;
    float *sc = malloc(sizeof(float) * 3 * (nn * (NA + 2) + 2 * nn));
    if (!ax || !sg || !sc) { free(ax); free(sg); free(sc); free(cc); free(star); free(rest); return 1; }
    const double rho = 0.3 * lmin;
    int lab = 0; /* the labelled neighbour j: the one whose angle theta_j opens nearest -45 degrees */
    double lbest = INFINITY;
    for (int q = 0; q < nn; q++) {
        double mid = 0.5 * (ang[q] + (q + 1 < nn ? ang[q + 1] : ang[0] + 2 * M_PI)), dd = fabs(remainder(mid + M_PI / 4, 2 * M_PI));
        if (dd < lbest) { lbest = dd; lab = q; }
    }
    for (int q = 0; q < nn; q++) {
        int j = nb[q], j1 = nb[(q + 1) % nn];
        sg[2 * nsg] = c; sg[2 * nsg + 1] = j; set3(sc + 3 * nsg++, C_DARK);
        sg[2 * nsg] = j; sg[2 * nsg + 1] = j1; set3(sc + 3 * nsg++, C_DARK);
    }
    sd_render_lines(r, x, nsg, sg, sc, 2.5f);
    nsg = 0;
    for (int q = lab; q == lab; q++) {
        int j = nb[q], j1 = nb[(q + 1) % nn];
        double u[3], v[3], nu_ = 0, nv_ = 0;
        for (int k = 0; k < 3; k++) { u[k] = x[3 * j + k] - pc[k]; v[k] = x[3 * j1 + k] - pc[k]; nu_ += u[k] * u[k]; nv_ += v[k] * v[k]; }
        nu_ = sqrt(nu_); nv_ = sqrt(nv_);
        double rq = rho;
        for (int s = 0; s <= NA; s++) {
            double w = (double)s / NA, p[3], np = 0;
            for (int k = 0; k < 3; k++) { p[k] = (1 - w) * u[k] / nu_ + w * v[k] / nv_; np += p[k] * p[k]; }
            np = sqrt(np);
            for (int k = 0; k < 3; k++) ax[3 * (q * (NA + 1) + s) + k] = pc[k] + rq * p[k] / np;
            if (s) { sg[2 * nsg] = q * (NA + 1) + s - 1; sg[2 * nsg + 1] = q * (NA + 1) + s; set3(sc + 3 * nsg++, C_ARC); }
        }
    }
    sd_render_lines(r, ax, nsg, sg, sc, 3.0f);
    float sc2[3 * 65];
    double sp[3 * 65];
    memcpy(sp, pc, 3 * sizeof(double));
    set3(sc2, C_RED);
    for (int q = 0; q < nn; q++) { memcpy(sp + 3 * (q + 1), x + 3 * nb[q], 3 * sizeof(double)); set3(sc2 + 3 * (q + 1), C_DARK); }
    sd_render_spheres(r, nn + 1, sp, 0.06 * lmin, sc2);
    /* label positions for the plot: pixel coordinates from the top-left corner */
    double px, py, q3[3], mid[3];
    const int js[2] = {nb[lab], nb[(lab + 1) % nn]};
    for (int k = 0; k < 3; k++) mid[k] = (x[3 * js[0] + k] + x[3 * js[1] + k]) / 2 - pc[k];
    double lm = sqrt(mid[0] * mid[0] + mid[1] * mid[1] + mid[2] * mid[2]);
    printf("label\tpx\tpy\t# label anchors; vertex %d of %s (reference r = %.4f), %d neighbours\n", c, file, hypot(x0[3 * c], x0[3 * c + 1]), nn);
    for (int k = 0; k < 3; k++) q3[k] = pc[k] - 1.1 * rho * mid[k] / lm; /* r_i: on the side away from theta_j */
    sd_render_project(r, q3, &px, &py);
    printf("r_i\t%.2f\t%.2f\n", px, py);
    for (int q = 0; q < 2; q++) {
        for (int k = 0; k < 3; k++) q3[k] = pc[k] + 1.14 * (x[3 * js[q] + k] - pc[k]);
        sd_render_project(r, q3, &px, &py);
        printf("%s\t%.2f\t%.2f\n", q ? "r_j1" : "r_j", px, py);
    }
    for (int k = 0; k < 3; k++) q3[k] = pc[k] + 1.9 * rho * mid[k] / lm;
    sd_render_project(r, q3, &px, &py);
    printf("theta_j\t%.2f\t%.2f\n", px, py);
    int opp = (lab + nn / 2) % nn;
    for (int k = 0; k < 3; k++) q3[k] = (pc[k] + x[3 * nb[opp] + k] + x[3 * nb[(opp + 1) % nn] + k]) / 3;
    sd_render_project(r, q3, &px, &py);
    printf("A_i\t%.2f\t%.2f\n", px, py);
    free(ax); free(sg); free(sc); free(cc); free(star); free(rest);
    return 0;
}

int sd_cmd_render(int argc, char **argv)
{
    render_opts opt;
    const int st = parse_args(argc, argv, &opt);
    if (st >= 0) return st;
    const char *file = opt.file, *out = opt.out, *group = opt.group, *fill = opt.fill;
    long point = opt.point;
    const double beads = opt.beads, elev = opt.elev, azim = opt.azim, hh = opt.hh, alpha_set = opt.alpha_set, *ring_xy = opt.ring_xy, *centre = opt.centre, srange = opt.srange;
    const int W = opt.W, H = opt.H, rest_pieces = opt.rest_pieces, frame = opt.frame, no_mesh = opt.no_mesh, no_springs = opt.no_springs, nine = opt.nine,
              have_centre = opt.have_centre, strain = opt.strain;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    h5r h = {file, -1, ""};
    sd_readguard_begin(file);
    h.f = H5Fis_hdf5(file) > 0 ? H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
    if (h.f < 0) { sd_readguard_end(); fprintf(stderr, "snapdisk render: %s: not a readable HDF5 file\n", file); return 1; }
    int rc = 1, nv = 0, nt = 0, nu = 0;
    double *x = NULL, *x0 = NULL, R_in = 0.5, nB = 0, alpha = 1.0, R_c = 0.2, attr_on = 0;
    int *tri = NULL, *edges = NULL;
    float *vc = NULL, *lc = NULL, *bc = NULL, *tc = NULL;
    double *ts = NULL, *es = NULL; /* swelling factor of each triangle's and spring's region */
    sd_readguard_end(); /* (a crash in OSMesa is not the file's) */
    sd_render *r = sd_render_create(W, H, h.err, sizeof h.err);
    sd_readguard_begin(file);
    if (!r) goto out;
    if (nine >= 0) {
        if (render_nine_bead(&h, nine, point, r, elev, azim, hh, have_centre ? centre : NULL)) goto out;
        goto write;
    }
    shape_t S = {.R_in = 0.5, .alpha = 1.0, .R_c = 0.2, .point = point};
    const int bad = read_shape(&h, group, point, &S);
    nv = S.nv; nt = S.nt; x = S.x; x0 = S.x0; tri = S.tri;
    R_in = S.R_in; nB = S.nB; R_c = S.R_c; attr_on = S.attr_on; alpha = S.alpha; point = S.point;
    if (bad) goto out;
    if (!isnan(alpha_set)) alpha = alpha_set;
    const int homog = attr_is(&h, "swelling.mode", "homogeneous");
    done_reading(&h);
    /* the swelling factor of each triangle's region, from its reference centroid */
    ts = malloc(sizeof(double) * nt);
    if (!ts) { snprintf(h.err, sizeof h.err, "out of memory"); goto out; }
    for (int t = 0; t < nt; t++) {
        double m[2] = {0, 0};
        for (int k = 0; k < 3; k++) for (int d = 0; d < 2; d++) m[d] += x0[3 * tri[3 * t + k] + d] / 3;
        ts[t] = region_scale(homog, R_in, alpha, m[0], m[1]);
    }
    if (rest_pieces) {
        double *y = malloc(sizeof(double) * 9 * nt);
        int *ty = malloc(sizeof(int) * 3 * nt);
        if (!y || !ty) { free(y); free(ty); snprintf(h.err, sizeof h.err, "out of memory"); goto out; }
        rest_pieces_of(nt, x0, tri, ts, alpha, homog, y, ty);
        free(x); free(x0); free(tri);
        x = y; x0 = NULL; tri = ty; nv = 3 * nt;
    }
    edges = malloc(sizeof(int) * 6 * nt);
    vc = malloc(sizeof(float) * 3 * nv); lc = malloc(sizeof(float) * 9 * nt); /* 3 per edge, at most 3 nt edges */
    es = malloc(sizeof(double) * 3 * nt);
    if (!edges || !vc || !lc || !es) { snprintf(h.err, sizeof h.err, "out of memory"); goto out; }
    nu = mesh_edges(nt, tri, edges);
    /* the swelling factor of each spring: its midpoint's region (rest pieces: its triangle's) */
    for (int e = 0; e < nu; e++) {
        int a = edges[2 * e], b = edges[2 * e + 1];
        es[e] = x0 ? region_scale(homog, R_in, alpha, 0.5 * (x0[3 * a] + x0[3 * b]), 0.5 * (x0[3 * a + 1] + x0[3 * b + 1])) : ts[a / 3];
        set3(lc + 3 * e, fabs(es[e] - 1) < 1e-12 ? C_GREY : (es[e] > 1 ? C_RED : C_BLUE));
    }
    const double *ref = x0 ? x0 : x; /* reference positions (the rest pieces are their own) */
    for (int i = 0; i < nv; i++) set3(vc + 3 * i, frame && attr_on != 0 && hypot(ref[3 * i], ref[3 * i + 1]) < R_c ? C_ATTR_SURF : C_SURF);
    /* the mean relative strain of the springs at each vertex, rest lengths at this alpha */
    if (strain && x0 && strain_colours(nv, nu, edges, x, x0, es, srange, vc)) { snprintf(h.err, sizeof h.err, "out of memory"); goto out; }
    if (fill) { /* one colour per triangle, its region's */
        tc = malloc(sizeof(float) * 3 * nt);
        if (!tc) { snprintf(h.err, sizeof h.err, "out of memory"); goto out; }
        for (int t = 0; t < nt; t++) set3(tc + 3 * t, fabs(ts[t] - 1) < 1e-12 ? C_SURF : (ts[t] > 1 ? C_FILL_SWELL : C_FILL_SHRINK));
    }
    double ctr[3] = {0, 0, 0};
    for (int i = 0; i < nv; i++) ctr[2] += x[3 * i + 2] / nv;
    if (have_centre) memcpy(ctr, centre, sizeof ctr);
    const float bg[3] = {1, 1, 1};
    if (!isnan(ring_xy[0])) {
        /* fig 3: the one-ring of an interior vertex */
        if (rest_pieces) { snprintf(h.err, sizeof h.err, "--one-ring and --rest-pieces do not combine"); goto out; }
        if (draw_one_ring(r, file, ring_xy, nv, nt, x, x0, tri, vc, lc, nu, edges, elev, azim, hh, have_centre ? centre : NULL, h.err, sizeof h.err)) goto out;
        goto write;
    }
    sd_render_camera(r, elev, azim, ctr, hh);
    sd_render_clear(r, bg);
    if (frame) {
        double zr = 0;
        int nr = 0;
        for (int i = 0; x0 && i < nv; i++)
            if (hypot(x0[3 * i], x0[3 * i + 1]) > 1 - 1e-6) { zr += x[3 * i + 2]; nr++; }
        draw_frame(r, R_c, attr_on != 0, nr ? zr / nr : 0);
    }
    if (!no_mesh) {
        if (tc) sd_render_triangles_coloured(r, nv, x, nt, tri, tc);
        else sd_render_triangles(r, nv, x, nt, tri, vc);
        if (!no_springs) sd_render_lines(r, x, nu, edges, lc, beads > 0 ? 1.0f : 1.2f);
    }
    if (beads > 0) {
        double a = beads * 2 * M_PI / nB;
        bc = malloc(sizeof(float) * 3 * nv);
        if (!bc) goto out;
        for (int i = 0; i < nv; i++) set3(bc + 3 * i, C_ORANGE);
        sd_render_spheres(r, nv, x, a, bc);
        printf("bead_area_fraction\t%.10g\t1\tN pi a^2 / (pi R^2): the area the %d beads of radius a = %g R cover (published: under 5 %%)\n",
               nv * a * a, nv, a);
        printf("bead_radius\t%.10g\tR\ta = %g * 2 pi R / n_B\n", a, beads);
    }
write:
    if (sd_render_png(r, out, h.err, sizeof h.err)) goto out;
    if (group) fprintf(stderr, "snapdisk render: %s point %ld (alpha = %.6g) -> %s\n", group, point, alpha, out);
    rc = 0;
out:
    if (rc) fprintf(stderr, "snapdisk render: %s\n", h.err[0] ? h.err : "failed");
    sd_render_free(r);
    free(x); free(x0); free(tri); free(vc); free(lc); free(bc); free(tc); free(ts); free(es); free(edges);
    done_reading(&h);
    return rc;
}
