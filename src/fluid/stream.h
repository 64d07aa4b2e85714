/* stream: evenly spaced streamlines of a planar velocity field sampled on a uniform grid (fig 14).
 *
 * The field (u_x, u_z) is given at the nodes of an n x n grid over [x0, x0 + (n-1) h] x
 * [z0, z0 + (n-1) h], row-major with z the slow index, and interpolated bilinearly. Streamlines
 * are integrated along the unit direction field u/|u| (arc length s) by RK4 with step doubling
 * (local error below tol), and placed by the Jobard-Lefer rule: a new line starts from a seed at
 * the distance d_sep from an accepted line (or from a coarse lattice of seeds) when no point of
 * another line lies within d_sep of it, and it stops when it comes within d_test of another
 * line, leaves the grid, reaches a stagnation point (|u| below a millionth of the largest), enters
 * the excluded region, closes on itself or reaches its length limit.
 *
 * Ownership: sd_stream_lines fills an sd_lines whose arrays the caller frees with sd_lines_free. */
#ifndef SD_STREAM_H
#define SD_STREAM_H

typedef struct {
    int n;            /* grid points per side (>= 2) */
    double x0, z0, h; /* the first node and the spacing */
    const double *ux, *uz;
    /* optional: nonzero where the field must not be entered (beads), NULL for none */
    int (*excluded)(void *ctx, double x, double z);
    void *ctx;
} sd_stream_field;

typedef struct {
    int nlines, npts;
    double *x, *z;    /* the points of all lines, line after line */
    int *start, *len; /* line k: points start[k] .. start[k] + len[k] - 1 */
} sd_lines;

/* streamlines separated by d_sep (d_test = d_sep / 2 when d_test <= 0); 0 on success, 1 when out of memory */
int sd_stream_lines(const sd_stream_field *f, double d_sep, double d_test, sd_lines *out);
void sd_lines_free(sd_lines *L);
/* the interpolated field at (x, z): 0 inside the grid, 1 outside */
int sd_stream_sample(const sd_stream_field *f, double x, double z, double *ux, double *uz);

#endif
