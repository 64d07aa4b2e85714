/* mesh: the Delaunay-triangulated disk and its topology.
 *
 * Geometry (units of R_out = 1): n_B vertices on the rim r = 1, a ring of vertices on
 * r = R_in (so the interface between inner disk and annulus is resolved by mesh edges,
 * model choice 5, docs/model-choices.md), concentric rings in between at a radial spacing close to
 * (sqrt(3)/2) l0 and about 2 pi r / l0 vertices each, l0 = 2 pi R / n_B, and one vertex
 * at the centre. Successive rings are rotated by half a spacing so that no four points are
 * cocircular and the triangles come out near-equilateral. The triangulation itself is
 * qhull's Delaunay triangulation of these points ("qhull d Qt Qbb Qc Qz").
 *
 * Ownership: sd_mesh_disk allocates; sd_mesh_free frees everything.
 */
#ifndef SD_MESH_H
#define SD_MESH_H

#include <stddef.h>

typedef struct {
    int nv, ne, nt;   /* vertices, edges, triangles */
    int n_B;          /* boundary vertices requested (= boundary vertices found) */
    double R_in;      /* inner radius [R_out] */
    double l0;        /* nominal spacing 2 pi / n_B [R_out] */
    double *x0;       /* 3*nv reference (flat) positions, z = 0 */
    int *tri;         /* 3*nt vertex indices, counter-clockwise seen from +z */
    int *edge;        /* 2*ne vertex indices, edge[2e] < edge[2e+1] */
    int *boundary;    /* nv flags: 1 on the rim */
    int *vt_off, *vt; /* vertex -> incident triangles, CSR (vt_off has nv+1 entries) */
    int *vt_bc;       /* 2 per vt entry: the triangle's other two vertices in its cyclic order after the vertex */
    int *vv_off, *vv; /* vertex -> neighbour vertices, CSR */
    int *edge_tri;    /* 2*ne: the triangles on each side of an edge, -1 on the rim */
} sd_mesh;

/* Triangulate the disk. Returns 0, or non-zero with a message in err (too coarse, qhull failure). */
int sd_mesh_disk(sd_mesh **out, int n_B, double R_in, char *err, size_t errlen);
void sd_mesh_free(sd_mesh *m);

/* Smallest interior angle of all triangles [rad], in the reference configuration. */
double sd_mesh_min_angle(const sd_mesh *m);
/* Euler characteristic V - E + F. */
int sd_mesh_euler(const sd_mesh *m);

#endif
