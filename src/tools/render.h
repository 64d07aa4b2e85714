/* render: off-screen 3D drawing with OSMesa (no display, no X server), to PNG.
 *
 * The only code in snapdisk that touches GL. A renderer draws into an RGBA buffer twice the
 * requested size and box-filters it down on output (2x2 supersampling: anti-aliasing that does
 * not depend on the driver's multisampling, so the same input gives the same image). The camera is
 * orthographic: elevation above the xy plane and azimuth about z, in degrees, looking at `centre`,
 * `half_height` the half height of the view in model units. Lighting: one white directional light
 * from the viewer's upper left plus ambient, two-sided, so curvature reads from shading.
 * Colours are linear RGB in [0, 1].
 */
#ifndef SD_RENDER_H
#define SD_RENDER_H

#include <stddef.h>

typedef struct sd_render sd_render;

/* A w x h image (pixels of the PNG). NULL with a message in err if OSMesa fails. */
sd_render *sd_render_create(int w, int h, char *err, size_t errlen);
void sd_render_free(sd_render *r);

void sd_render_camera(sd_render *r, double elev_deg, double azim_deg, const double centre[3], double half_height);
/* Clear to a background colour (also clears the depth buffer). */
void sd_render_clear(sd_render *r, const float rgb[3]);
/* Lit triangles (nt x 3 vertex indices into x, 3 doubles per vertex), one colour per vertex
 * (rgb: 3 floats per vertex); smooth normals averaged over the triangles at each vertex. */
void sd_render_triangles(sd_render *r, int nv, const double *x, int nt, const int *tri, const float *rgb);
/* The same with one colour per triangle (rgb: 3 floats per triangle), still smoothly shaded, so a
 * region boundary along mesh edges stays sharp. */
void sd_render_triangles_coloured(sd_render *r, int nv, const double *x, int nt, const int *tri, const float *rgb);
/* Unlit line segments (nl x 2 vertex indices), one colour per segment, width in output pixels,
 * drawn slightly towards the viewer so they sit on top of the surface they belong to. */
void sd_render_lines(sd_render *r, const double *x, int nl, const int *seg, const float *rgb, float width);
/* Lit spheres of radius rad at n centres, one colour each. */
void sd_render_spheres(sd_render *r, int n, const double *c, double rad, const float *rgb);
/* Where the model point p lands in the output image, in pixels from the top-left corner (after
 * sd_render_camera), so that labels can be placed on a render by another program. */
void sd_render_project(const sd_render *r, const double p[3], double *px, double *py);
/* Read the image back (w x h RGB bytes, top row first, after the 2x2 box filter). */
void sd_render_read(sd_render *r, unsigned char *rgb);
/* Write the image as PNG to path (path.tmp, then renamed). 0 on success. */
int sd_render_png(sd_render *r, const char *path, char *err, size_t errlen);

#endif
