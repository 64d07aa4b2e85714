/* snapdisk xdmf: an XDMF descriptor for a snapdisk HDF5 output, so that ParaView (or any XDMF
 * reader) opens its meshes and time series without conversion. The heavy data stay in the HDF5
 * file; the descriptor only points into it:
 *   - the grid "mesh": the flat reference mesh (mesh/x0, mesh/triangles). Beside a time series it
 *     is its own block, a temporal collection "reference" holding the mesh at one time only: the
 *     first time of the series whose first shape is nearest to it (alpha = 1 or t = 0, where a
 *     series starts from it), so that ParaView does not draw it over every other frame;
 *   - for every group holding a `positions` dataset (rows x 3 nv: sweep_*, shapes_cycle1,
 *     snaps_cycle1): a temporal collection, one triangle grid per row, its coordinates (XYZ) the
 *     hyperslab of that row, its time the group's t_over_Tsw, t or alpha (the first of them that
 *     is monotonic along the rows, else the row number); every other rows x nv
 *     dataset of the group a scalar field on the vertices, every rows x 3 nv one a vector field
 *     (displacement), also a hyperslab of the row;
 *   - for every group holding x, z and a velocity (the flow planes of fig 14): the plane as a
 *     point cloud with the velocity vectors.
 * ParaView's XDMF reader caches a grid's geometry under the text of the Geometry's first DataItem
 * (an HDF path); a hyperslab has no text of its own, so each one opens with a comment naming its
 * dataset and row, which is the key the reader then uses (and without which it reports "Cannot
 * find DataItem element in geometry xml, no caching possible" at every time step).
 * The descriptor is written next to the HDF5 file (FILE.xmf) or to -o, via a temporary file. */
#include <hdf5.h>
#include <libgen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "readguard.h"

int sd_cmd_xdmf(int argc, char **argv);

static const char *const xdmf_usage =
    "usage: snapdisk xdmf FILE.h5 [-o OUT.xmf]\n"
    "  writes an XDMF descriptor of FILE.h5 (default: FILE.xmf beside it) that ParaView opens:\n"
    "  the reference mesh, and every group of saved shapes as a time series with its vertex fields.\n";

typedef struct {
    hid_t f;
    FILE *o;
    const char *h5name; /* the HDF5 file as the descriptor names it (relative to the descriptor) */
    int nv, nt, ngrids;
    double *x0;  /* the reference positions (3 nv) */
    double t0;   /* when the reference mesh is shown: the first time of the series that starts */
    double d0;   /* nearest to it, d0 the largest coordinate difference of that first shape */
    int have_t0;
} xctx;

/* dimensions of a dataset (rank <= 3); 0 if it is not a dataset */
static int dims_of(hid_t f, const char *path, hsize_t *d)
{
    if (H5Lexists(f, path, H5P_DEFAULT) <= 0) return 0;
    hid_t ds = H5Dopen2(f, path, H5P_DEFAULT); /* fails (quietly) on a group */
    if (ds < 0) return 0;
    hid_t sp = H5Dget_space(ds);
    int r = H5Sget_simple_extent_ndims(sp);
    if (r < 1 || r > 3) r = 0;
    else H5Sget_simple_extent_dims(sp, d, NULL);
    H5Sclose(sp); H5Dclose(ds);
    return r;
}

static void read_1d(hid_t f, const char *path, double *v)
{
    hid_t ds = H5Dopen2(f, path, H5P_DEFAULT);
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(ds);
}

static void heavy(xctx *c, const char *ind, const char *path, const char *dims, int is_int)
{
    fprintf(c->o, "%s<DataItem Dimensions=\"%s\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">%s:%s</DataItem>\n", ind, dims,
            is_int ? "Int" : "Float", is_int ? 4 : 8, c->h5name, path);
}

/* one row of a rows x cols dataset, as `shape` (e.g. "61 3": nv points of 3 components); the
 * comment first is the key of ParaView's cache (see the top of the file) */
static void slab(xctx *c, const char *ind, const char *path, long row, long rows, long cols, const char *shape)
{
    char dims[64];
    fprintf(c->o, "%s<DataItem ItemType=\"HyperSlab\" Dimensions=\"%s\" Type=\"HyperSlab\"><!-- %s:%s row %ld -->\n", ind, shape,
            c->h5name, path, row);
    fprintf(c->o, "%s  <DataItem Dimensions=\"3 2\" Format=\"XML\">%ld 0 1 1 1 %ld</DataItem>\n", ind, row, cols);
    snprintf(dims, sizeof dims, "%ld %ld", rows, cols);
    char in2[64];
    snprintf(in2, sizeof in2, "%s  ", ind);
    heavy(c, in2, path, dims, 0);
    fprintf(c->o, "%s</DataItem>\n", ind);
}

static void topology(xctx *c, const char *ind)
{
    char dims[64];
    snprintf(dims, sizeof dims, "%d 3", c->nt);
    fprintf(c->o, "%s<Topology TopologyType=\"Triangle\" NumberOfElements=\"%d\">\n", ind, c->nt);
    char in2[64];
    snprintf(in2, sizeof in2, "%s  ", ind);
    heavy(c, in2, "/mesh/triangles", dims, 1);
    fprintf(c->o, "%s</Topology>\n", ind);
}

typedef struct { char name[64]; int vector; } field;

/* The times of a group's rows (rows values into t): its t_over_Tsw, t or alpha, the first of them
 * that is monotonic along the rows; a time that repeats (snaps_cycle1's t restarts at every snap)
 * would make several rows one time step, so then the rows are numbered instead. */
static void group_times(const xctx *c, const char *g, long rows, double *t)
{
    const char *tnames[] = {"t_over_Tsw", "t", "alpha"};
    char path[4096];
    hsize_t d[3];
    for (int k = 0; k < 3; k++) {
        snprintf(path, sizeof path, "/%s/%s", g, tnames[k]);
        if (dims_of(c->f, path, d) != 1 || (long)d[0] != rows) continue;
        read_1d(c->f, path, t);
        int up = 1, down = 1;
        for (long q = 1; q < rows; q++) { up &= t[q] > t[q - 1]; down &= t[q] < t[q - 1]; }
        if (up || down) return;
    }
    for (long k = 0; k < rows; k++) t[k] = (double)k;
}

/* a group of saved shapes as a temporal collection, its grids in increasing time (ParaView lists
 * a file's time steps in the order they first appear in it) */
static int shapes_group(xctx *c, const char *g, long rows)
{
    char path[4096];
    hsize_t d[3];
    double *t = malloc(sizeof(double) * rows);
    if (!t) return 1;
    group_times(c, g, rows, t);
    const int rev = rows > 1 && t[1] < t[0];
    /* the vertex fields: every other rows x nv or rows x 3 nv dataset of the group */
    field fl[32];
    int nf = 0;
    hid_t gid = H5Gopen2(c->f, g, H5P_DEFAULT);
    H5G_info_t gi;
    H5Gget_info(gid, &gi);
    for (hsize_t k = 0; k < gi.nlinks && nf < 32; k++) {
        char nm[64];
        if (H5Lget_name_by_idx(gid, ".", H5_INDEX_NAME, H5_ITER_INC, k, nm, sizeof nm, H5P_DEFAULT) < 0 || !strcmp(nm, "positions")) continue;
        snprintf(path, sizeof path, "/%.127s/%s", g, nm);
        if (dims_of(c->f, path, d) != 2 || (long)d[0] != rows) continue;
        if ((long)d[1] == c->nv || (long)d[1] == 3L * c->nv) {
            snprintf(fl[nf].name, sizeof fl[nf].name, "%s", nm);
            fl[nf++].vector = (long)d[1] != c->nv;
        }
    }
    H5Gclose(gid);
    fprintf(c->o, "    <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", g);
    snprintf(path, sizeof path, "/%.127s/positions", g);
    const long n3 = 3L * c->nv;
    char vec[32], sca[32];
    snprintf(vec, sizeof vec, "%d 3", c->nv);
    snprintf(sca, sizeof sca, "%d", c->nv);
    /* the first shape against the reference mesh */
    double *r0 = malloc(sizeof(double) * n3);
    if (r0 && c->x0) {
        hid_t ds = H5Dopen2(c->f, path, H5P_DEFAULT), sp = H5Dget_space(ds);
        hsize_t start[2] = {0, 0}, cnt[2] = {1, (hsize_t)n3};
        hid_t ms = H5Screate_simple(2, cnt, NULL);
        H5Sselect_hyperslab(sp, H5S_SELECT_SET, start, NULL, cnt, NULL);
        if (H5Dread(ds, H5T_NATIVE_DOUBLE, ms, sp, H5P_DEFAULT, r0) >= 0) {
            double dmax = 0.0;
            for (long q = 0; q < n3; q++) dmax = fmax(dmax, fabs(r0[q] - c->x0[q]));
            if (!c->have_t0 || dmax < c->d0) { c->t0 = t[0]; c->d0 = dmax; c->have_t0 = 1; }
        }
        H5Sclose(ms); H5Sclose(sp); H5Dclose(ds);
    }
    free(r0);
    for (long kk = 0; kk < rows; kk++) {
        const long k = rev ? rows - 1 - kk : kk;
        fprintf(c->o, "      <Grid Name=\"%s_%ld\" GridType=\"Uniform\">\n", g, k);
        fprintf(c->o, "        <Time Value=\"%.10g\"/>\n", t[k]);
        topology(c, "        ");
        fprintf(c->o, "        <Geometry GeometryType=\"XYZ\">\n");
        slab(c, "          ", path, k, rows, n3, vec);
        fprintf(c->o, "        </Geometry>\n");
        for (int q = 0; q < nf; q++) {
            char fp[4096];
            snprintf(fp, sizeof fp, "/%.127s/%s", g, fl[q].name);
            fprintf(c->o, "        <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", fl[q].name, fl[q].vector ? "Vector" : "Scalar");
            slab(c, "          ", fp, k, rows, fl[q].vector ? n3 : c->nv, fl[q].vector ? vec : sca);
            fprintf(c->o, "        </Attribute>\n");
        }
        fprintf(c->o, "      </Grid>\n");
    }
    fprintf(c->o, "    </Grid>\n");
    c->ngrids++;
    free(t);
    return 0;
}

/* a flow plane (fig 14): points (x, 0, z) with the velocity (u_x, 0, u_z) */
static void flow_group(xctx *c, const char *g, long n)
{
    char dims[32], px[320], pz[320], pu[320], pw[320];
    snprintf(dims, sizeof dims, "%ld", n);
    snprintf(px, sizeof px, "/%s/x", g); snprintf(pz, sizeof pz, "/%s/z", g);
    snprintf(pu, sizeof pu, "/%s/u_x", g); snprintf(pw, sizeof pw, "/%s/u_z", g);
    fprintf(c->o, "    <Grid Name=\"%s\" GridType=\"Uniform\">\n", g);
    fprintf(c->o, "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%ld\"/>\n", n);
    fprintf(c->o, "      <Geometry GeometryType=\"X_Y_Z\">\n");
    heavy(c, "        ", px, dims, 0);
    fprintf(c->o, "        <DataItem ItemType=\"Function\" Function=\"0 * $0\" Dimensions=\"%ld\">\n", n);
    heavy(c, "          ", px, dims, 0);
    fprintf(c->o, "        </DataItem>\n");
    heavy(c, "        ", pz, dims, 0);
    fprintf(c->o, "      </Geometry>\n");
    fprintf(c->o, "      <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n");
    /* (a zero written into JOIN, "JOIN($0, 0 * $0, $1)", reads as zeros in its last component in
     * ParaView's reader: the zero is a function item of its own) */
    fprintf(c->o, "        <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, $2)\" Dimensions=\"%ld 3\">\n", n);
    heavy(c, "          ", pu, dims, 0);
    fprintf(c->o, "          <DataItem ItemType=\"Function\" Function=\"0 * $0\" Dimensions=\"%ld\">\n", n);
    heavy(c, "            ", pu, dims, 0);
    fprintf(c->o, "          </DataItem>\n");
    heavy(c, "          ", pw, dims, 0);
    fprintf(c->o, "        </DataItem>\n");
    fprintf(c->o, "      </Attribute>\n");
    char ps[320];
    snprintf(ps, sizeof ps, "/%s/speed", g);
    hsize_t d[3];
    if (dims_of(c->f, ps, d) == 1 && (long)d[0] == n) {
        fprintf(c->o, "      <Attribute Name=\"speed\" AttributeType=\"Scalar\" Center=\"Node\">\n");
        heavy(c, "        ", ps, dims, 0);
        fprintf(c->o, "      </Attribute>\n");
    }
    fprintf(c->o, "    </Grid>\n");
    c->ngrids++;
}

/* Every group of the file: the series of saved shapes (a positions dataset of 3 nv columns) in
 * the order of their earliest times, so that the times ParaView lists (in order of first
 * appearance) increase (h_down before e_up, shapes before snaps); then the flow fields. */
static void write_groups(xctx *c, const char *file, off_t fsize, int has_mesh)
{
    hsize_t d[3];
    H5G_info_t gi;
    H5Gget_info(c->f, &gi);
    enum { MAXS = 64 };
    struct { char g[128]; long rows; double tmin; } ser[MAXS];
    int ns = 0;
    for (hsize_t k = 0; k < gi.nlinks && has_mesh; k++) {
        char g[128], path[200];
        if (H5Lget_name_by_idx(c->f, ".", H5_INDEX_NAME, H5_ITER_INC, k, g, sizeof g, H5P_DEFAULT) < 0 || !strcmp(g, "mesh")) continue;
        snprintf(path, sizeof path, "/%s/positions", g);
        if (dims_of(c->f, path, d) != 2 || (long)d[1] != 3L * c->nv || d[0] == 0 || ns == MAXS) continue;
        /* rows that cannot be in the file are damage (make fuzz-h5: a flipped bit asked for 2^60
         * rows): the series is left out, with a word, rather than sized in memory */
        if (c->nv <= 0 || d[0] > (hsize_t)fsize / (sizeof(double) * 3 * (size_t)c->nv)) {
            fprintf(stderr, "snapdisk xdmf: %s: %s claims %llu rows, more than the file holds (damaged): left out\n", file, path,
                    (unsigned long long)d[0]);
            continue;
        }
        double *t = malloc(sizeof(double) * d[0]);
        if (!t) continue;
        group_times(c, g, (long)d[0], t);
        int j = ns++;
        double tmin = fmin(t[0], t[d[0] - 1]);
        for (; j > 0 && ser[j - 1].tmin > tmin; j--) ser[j] = ser[j - 1];
        snprintf(ser[j].g, sizeof ser[j].g, "%s", g);
        ser[j].rows = (long)d[0];
        ser[j].tmin = tmin;
        free(t);
    }
    for (int j = 0; j < ns; j++) shapes_group(c, ser[j].g, ser[j].rows);
    for (hsize_t k = 0; k < gi.nlinks; k++) {
        char g[128], path[200];
        if (H5Lget_name_by_idx(c->f, ".", H5_INDEX_NAME, H5_ITER_INC, k, g, sizeof g, H5P_DEFAULT) < 0 || !strcmp(g, "mesh")) continue;
        snprintf(path, sizeof path, "/%s/positions", g);
        if (has_mesh && dims_of(c->f, path, d) == 2 && (long)d[1] == 3L * c->nv && d[0] > 0) continue; /* a series: done */
        hsize_t dx[3], dz[3], du[3], dw[3];
        char px[200], pz[200], pu[200], pw[200];
        snprintf(px, sizeof px, "/%s/x", g); snprintf(pz, sizeof pz, "/%s/z", g);
        snprintf(pu, sizeof pu, "/%s/u_x", g); snprintf(pw, sizeof pw, "/%s/u_z", g);
        if (dims_of(c->f, px, dx) == 1 && dims_of(c->f, pz, dz) == 1 && dims_of(c->f, pu, du) == 1 && dims_of(c->f, pw, dw) == 1 &&
            dx[0] == dz[0] && dx[0] == du[0] && dx[0] == dw[0] && dx[0] > 0)
            flow_group(c, g, (long)dx[0]);
    }
}

/* The flat reference mesh: its own block; beside series only at their first time. */
static void write_reference(xctx *c)
{
    char dims[64];
    const char *in = c->have_t0 ? "        " : "      ";
    if (c->have_t0) fprintf(c->o, "    <Grid Name=\"reference\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
    fprintf(c->o, "%.*s<Grid Name=\"mesh\" GridType=\"Uniform\">\n", (int)strlen(in) - 2, in);
    if (c->have_t0) fprintf(c->o, "%s<Time Value=\"%.10g\"/>\n", in, c->t0);
    topology(c, in);
    fprintf(c->o, "%s<Geometry GeometryType=\"XYZ\">\n", in);
    snprintf(dims, sizeof dims, "%d 3", c->nv);
    char in2[16];
    snprintf(in2, sizeof in2, "%s  ", in);
    heavy(c, in2, "/mesh/x0", dims, 0);
    fprintf(c->o, "%s</Geometry>\n%.*s</Grid>\n", in, (int)strlen(in) - 2, in);
    if (c->have_t0) fprintf(c->o, "    </Grid>\n");
    c->ngrids++;
}

int sd_cmd_xdmf(int argc, char **argv)
{
    const char *file = NULL, *out = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) { fputs(xdmf_usage, stdout); return 0; }
        if (!strcmp(argv[i], "-o")) {
            if (i + 1 >= argc) { fprintf(stderr, "snapdisk xdmf: -o needs a value\n%s", xdmf_usage); return 2; }
            out = argv[++i];
        } else if (argv[i][0] == '-') { fprintf(stderr, "snapdisk xdmf: unknown option '%s'\n%s", argv[i], xdmf_usage); return 2; }
        else if (file) { fprintf(stderr, "snapdisk xdmf: more than one input file\n%s", xdmf_usage); return 2; }
        else file = argv[i];
    }
    if (!file) { fputs(xdmf_usage, stderr); return 2; }
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    sd_readguard_begin(file);
    hid_t f = H5Fis_hdf5(file) > 0 ? H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
    if (f < 0) { sd_readguard_end(); fprintf(stderr, "snapdisk xdmf: %s: not a readable HDF5 file\n", file); return 1; }
    hsize_t d[3];
    struct stat st;
    const off_t fsize = stat(file, &st) == 0 ? st.st_size : 0;
    xctx c = {f, NULL, NULL, 0, 0, 0, NULL, 0.0, 0.0, 0};
    int has_mesh = dims_of(f, "/mesh/x0", d) == 2 && d[1] == 3;
    if (has_mesh) {
        c.nv = (int)d[0];
        has_mesh = dims_of(f, "/mesh/triangles", d) == 2 && d[1] == 3;
        c.nt = (int)d[0];
        c.x0 = has_mesh ? malloc(sizeof(double) * 3 * (size_t)c.nv) : NULL;
        if (c.x0) read_1d(f, "/mesh/x0", c.x0);
    }
    char *dflt = NULL, *dup = strdup(file), *tmp = NULL, *abs = NULL;
    if (!out) {
        size_t n = strlen(file);
        dflt = malloc(n + 8);
        snprintf(dflt, n + 8, "%.*s.xmf", (int)(n > 3 && !strcmp(file + n - 3, ".h5") ? n - 3 : n), file);
        out = dflt;
    }
    /* the HDF5 file named relative to the descriptor: its base name when both share a directory */
    char *dout = strdup(out), *dfile = strdup(file);
    int same = !strcmp(dirname(dout), dirname(dfile));
    abs = same ? NULL : realpath(file, NULL);
    c.h5name = same ? basename(dup) : abs ? abs : file;
    size_t tl = strlen(out) + 5;
    tmp = malloc(tl);
    snprintf(tmp, tl, "%s.tmp", out);
    sd_readguard_output(tmp);
    c.o = fopen(tmp, "w");
    int rc = 1;
    if (!c.o) { fprintf(stderr, "snapdisk xdmf: %s: cannot write\n", tmp); goto done; }
    fprintf(c.o, "<?xml version=\"1.0\" ?>\n");
    fprintf(c.o, "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <Domain Name=\"%s\">\n", c.h5name);
    write_groups(&c, file, fsize, has_mesh);
    if (has_mesh) write_reference(&c);
    fprintf(c.o, "  </Domain>\n</Xdmf>\n");
    /* the reading is over before the descriptor takes its name */
    H5Fclose(f);
    f = -1;
    sd_readguard_end();
    if (!c.ngrids) {
        fprintf(stderr, "snapdisk xdmf: %s: nothing to describe (no mesh, no saved shapes, no flow plane): not a snapdisk output?\n", file);
        fclose(c.o);
        remove(tmp);
        goto done;
    }
    if (ferror(c.o) | fclose(c.o) || rename(tmp, out)) { fprintf(stderr, "snapdisk xdmf: %s: cannot write\n", out); remove(tmp); goto done; }
    fprintf(stderr, "snapdisk xdmf: %s -> %s (%d grids)\n", file, out, c.ngrids);
    rc = 0;
done:
    if (f >= 0) H5Fclose(f);
    sd_readguard_end();
    free(dflt); free(dup); free(dout); free(dfile); free(tmp); free(abs); free(c.x0);
    return rc;
}
