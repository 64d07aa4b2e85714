/* render: OSMesa off-screen drawing. See render.h. */
#include "render.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SS 2 /* supersampling factor per axis */

struct sd_render {
    int w, h;             /* output size */
    OSMesaContext ctx;
    unsigned char *buf;   /* SS w x SS h RGBA */
    double pix;           /* model units per output pixel (for line offsets) */
};

sd_render *sd_render_create(int w, int h, char *err, size_t errlen)
{
    if (w < 1 || h < 1 || w > 8192 || h > 8192) { snprintf(err, errlen, "image size %dx%d out of range [1, 8192]", w, h); return NULL; }
    sd_render *r = calloc(1, sizeof *r);
    if (!r) { snprintf(err, errlen, "out of memory"); return NULL; }
    r->w = w; r->h = h;
    r->buf = malloc((size_t)SS * w * SS * h * 4);
    r->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!r->buf || !r->ctx || !OSMesaMakeCurrent(r->ctx, r->buf, GL_UNSIGNED_BYTE, SS * w, SS * h)) {
        snprintf(err, errlen, "OSMesa could not create a %dx%d off-screen context", SS * w, SS * h);
        sd_render_free(r);
        return NULL;
    }
    glViewport(0, 0, SS * w, SS * h);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat amb[4] = {0.35f, 0.35f, 0.35f, 1}, dif[4] = {0.75f, 0.75f, 0.75f, 1}, spec[4] = {0.25f, 0.25f, 0.25f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    const GLfloat ms[4] = {0.3f, 0.3f, 0.3f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    return r;
}

void sd_render_free(sd_render *r)
{
    if (!r) return;
    if (r->ctx) OSMesaDestroyContext(r->ctx);
    free(r->buf);
    free(r);
}

void sd_render_camera(sd_render *r, double elev_deg, double azim_deg, const double centre[3], double half_height)
{
    const double asp = (double)r->w / r->h;
    r->pix = 2 * half_height / r->h;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-half_height * asp, half_height * asp, -half_height, half_height, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* the light is fixed to the viewer: upper left, in front */
    const GLfloat lp[4] = {-0.4f, 0.6f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glRotated(-(90.0 - elev_deg), 1, 0, 0);
    glRotated(-azim_deg, 0, 0, 1);
    glTranslated(-centre[0], -centre[1], -centre[2]);
}

void sd_render_clear(sd_render *r, const float rgb[3])
{
    glClearColor(rgb[0], rgb[1], rgb[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* smooth normals: the sum of the (area-weighted) triangle normals at each vertex */
static double *vertex_normals(int nv, const double *x, int nt, const int *tri)
{
    double *nrm = calloc((size_t)3 * nv, sizeof(double));
    if (!nrm) return NULL;
    for (int t = 0; t < nt; t++) {
        const double *a = x + 3 * tri[3 * t], *b = x + 3 * tri[3 * t + 1], *c = x + 3 * tri[3 * t + 2];
        double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        if (n[2] < 0) { n[0] = -n[0]; n[1] = -n[1]; n[2] = -n[2]; } /* consistent orientation for a disk-like sheet */
        for (int k = 0; k < 3; k++) for (int d = 0; d < 3; d++) nrm[3 * tri[3 * t + k] + d] += n[d];
    }
    return nrm;
}

/* per_triangle: rgb holds one colour per triangle, else one per vertex */
static void draw_triangles(int nv, const double *x, int nt, const int *tri, const float *rgb, int per_triangle)
{
    double *nrm = vertex_normals(nv, x, nt, tri);
    if (!nrm) return;
    glEnable(GL_LIGHTING);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            int i = tri[3 * t + k], c = per_triangle ? t : i;
            glColor3f(rgb[3 * c], rgb[3 * c + 1], rgb[3 * c + 2]);
            glNormal3d(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
            glVertex3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
        }
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    free(nrm);
}

void sd_render_triangles(sd_render *r, int nv, const double *x, int nt, const int *tri, const float *rgb)
{
    draw_triangles(nv, x, nt, tri, rgb, 0);
}

void sd_render_triangles_coloured(sd_render *r, int nv, const double *x, int nt, const int *tri, const float *rgb)
{
    draw_triangles(nv, x, nt, tri, rgb, 1);
}

void sd_render_lines(sd_render *r, const double *x, int nl, const int *seg, const float *rgb, float width)
{
    glDisable(GL_LIGHTING);
    glLineWidth(width * SS);
    glBegin(GL_LINES);
    for (int l = 0; l < nl; l++) {
        glColor3f(rgb[3 * l], rgb[3 * l + 1], rgb[3 * l + 2]);
        for (int k = 0; k < 2; k++) { const double *p = x + 3 * seg[2 * l + k]; glVertex3d(p[0], p[1], p[2]); }
    }
    glEnd();
}

void sd_render_spheres(sd_render *r, int n, const double *c, double rad, const float *rgb)
{
    enum { NLAT = 12, NLON = 24 };
    glEnable(GL_LIGHTING);
    for (int s = 0; s < n; s++) {
        glColor3f(rgb[3 * s], rgb[3 * s + 1], rgb[3 * s + 2]);
        for (int i = 0; i < NLAT; i++) {
            double t0 = M_PI * i / NLAT, t1 = M_PI * (i + 1) / NLAT;
            glBegin(GL_TRIANGLE_STRIP);
            for (int j = 0; j <= NLON; j++) {
                double p = 2 * M_PI * j / NLON;
                for (int q = 0; q < 2; q++) {
                    double t = q ? t1 : t0, nx = sin(t) * cos(p), ny = sin(t) * sin(p), nz = cos(t);
                    glNormal3d(nx, ny, nz);
                    glVertex3d(c[3 * s] + rad * nx, c[3 * s + 1] + rad * ny, c[3 * s + 2] + rad * nz);
                }
            }
            glEnd();
        }
    }
}

void sd_render_project(const sd_render *r, const double p[3], double *px, double *py)
{
    GLdouble mv[16], pr[16], e[4], c[4];
    glGetDoublev(GL_MODELVIEW_MATRIX, mv);
    glGetDoublev(GL_PROJECTION_MATRIX, pr);
    for (int i = 0; i < 4; i++) e[i] = mv[i] * p[0] + mv[4 + i] * p[1] + mv[8 + i] * p[2] + mv[12 + i]; /* column-major */
    for (int i = 0; i < 4; i++) c[i] = pr[i] * e[0] + pr[4 + i] * e[1] + pr[8 + i] * e[2] + pr[12 + i] * e[3];
    *px = 0.5 * (c[0] / c[3] + 1) * r->w;
    *py = 0.5 * (1 - c[1] / c[3]) * r->h;
}

void sd_render_read(sd_render *r, unsigned char *rgb)
{
    glFinish();
    const int W = SS * r->w;
    for (int y = 0; y < r->h; y++)
        for (int x = 0; x < r->w; x++)
            for (int c = 0; c < 3; c++) {
                int s = 0;
                for (int dy = 0; dy < SS; dy++)
                    for (int dx = 0; dx < SS; dx++) s += r->buf[4 * ((size_t)(SS * y + dy) * W + SS * x + dx) + c];
                /* GL's first row is the bottom one */
                rgb[3 * ((size_t)(r->h - 1 - y) * r->w + x) + c] = (unsigned char)((s + SS * SS / 2) / (SS * SS));
            }
}

int sd_render_png(sd_render *r, const char *path, char *err, size_t errlen)
{
    unsigned char *img = malloc((size_t)3 * r->w * r->h);
    if (!img) { snprintf(err, errlen, "out of memory"); return 1; }
    sd_render_read(r, img);
    char tmp[4096];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "wb");
    if (!f) { snprintf(err, errlen, "%s: cannot write (%s)", tmp, strerror(errno)); free(img); return 1; }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        snprintf(err, errlen, "%s: PNG encoding failed", path);
        png_destroy_write_struct(&png, &info);
        fclose(f); remove(tmp); free(img);
        return 1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, r->w, r->h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < r->h; y++) png_write_row(png, img + (size_t)3 * r->w * y);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    free(img);
    if (fclose(f) || rename(tmp, path)) { snprintf(err, errlen, "%s: cannot write (%s)", path, strerror(errno)); remove(tmp); return 1; }
    return 0;
}
