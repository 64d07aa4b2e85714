/* stokes: Rotne-Prager mobility products, matrix-free and multithreaded. See stokes.h. */
#include "stokes.h"

#include <gsl/gsl_integration.h>
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

struct sd_stokes_ws {
    int n, nth, avx512;
    double *X, *Y, *Z, *FX, *FY, *FZ; /* SoA copies */
    double *acc;                      /* nth x 3 x n accumulation buffers */
};

static int have_avx512(void);
sd_stokes_ws *sd_stokes_ws_create(int n, int nthreads)
{
    sd_stokes_ws *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->n = n;
    w->nth = nthreads > 0 ? nthreads : 1;
    w->avx512 = have_avx512();
    size_t sz = sizeof(double) * (size_t)n;
    w->X = malloc(sz); w->Y = malloc(sz); w->Z = malloc(sz);
    w->FX = malloc(sz); w->FY = malloc(sz); w->FZ = malloc(sz);
    w->acc = malloc(sz * 3 * (size_t)w->nth);
    if (!w->X || !w->Y || !w->Z || !w->FX || !w->FY || !w->FZ || !w->acc) { sd_stokes_ws_free(w); return NULL; }
    return w;
}

void sd_stokes_ws_free(sd_stokes_ws *w)
{
    if (!w) return;
    free(w->X); free(w->Y); free(w->Z); free(w->FX); free(w->FY); free(w->FZ); free(w->acc);
    free(w);
}

void sd_stokes_pair(const sd_stokes *s, const double *r, double *B)
{
    const double mu0 = 1.0 / (6.0 * M_PI * s->eta * s->a), a = s->a;
    memset(B, 0, 9 * sizeof(double));
    if (!r) { B[0] = B[4] = B[8] = mu0; return; }
    double d = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), iso, rr;
    if (d < 2.0 * a && s->kind == SD_MOB_RPY) {
        iso = 1.0 - 9.0 * d / (32.0 * a);
        rr = 3.0 * d / (32.0 * a);
    } else {
        double c = s->kind == SD_MOB_RPY ? 0.5 : 0.25, a3 = c * a * a * a / (d * d * d);
        iso = 0.75 * a / d + a3;
        rr = 0.75 * a / d - 3.0 * a3;
    }
    for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++) B[3 * p + q] = mu0 * ((p == q ? iso : 0.0) + rr * r[p] * r[q] / (d * d));
}

double sd_stokes_min_distance(int n, const double *x)
{
    double dmin = INFINITY;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            double dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
            double d = dx * dx + dy * dy + dz * dz;
            if (d < dmin) dmin = d;
        }
    return sqrt(dmin);
}

/* The symmetric pair sum over i < j for rows i0..i1-1, without the factor 1/(6 pi eta a), added into
 * the accumulators AX, AY, AZ. Four rows are taken at a time, so each column j is loaded and
 * updated once per four pairs; the loop over j vectorises (the column updates are contiguous).
 * Measured on this machine (N = 4000): 1.76e9 pairs/s on two threads, against 1.35e9 for full rows
 * (each pair twice, no scatter) and 0.8e9 for the one-row symmetric loop. The loop is compute
 * bound by sqrt and division, so FMA contraction is allowed here (and only here): the products
 * match the assembled matrix to 1e-15 relative either way. Compiled for AVX-512, AVX2 and plain
 * x86-64, chosen at run time (GCC function multiversioning). */
#define SD_PAIR(r, SX, SY, SZ)                                                                           \
    {                                                                                                    \
        double dx = xr[r] - X[j], dy = yr[r] - Y[j], dz = zr[r] - Z[j];                                  \
        double id = 1.0 / sqrt(dx * dx + dy * dy + dz * dz), id2 = id * id, t3 = c3 * id * id2;          \
        double iso = a34 * id + t3, rr = (a34 * id - 3.0 * t3) * id2;                                    \
        double pj = rr * (dx * fxj + dy * fyj + dz * fzj), pi = rr * (dx * fxr[r] + dy * fyr[r] + dz * fzr[r]); \
        SX += iso * fxj + pj * dx; SY += iso * fyj + pj * dy; SZ += iso * fzj + pj * dz;                 \
        cx += iso * fxr[r] + pi * dx; cy += iso * fyr[r] + pi * dy; cz += iso * fzr[r] + pi * dz;        \
    }

static inline void one_pair(int u, int v, double a34, double c3, const double *X, const double *Y, const double *Z,
                            const double *FX, const double *FY, const double *FZ, double *AX, double *AY, double *AZ)
{
    double dx = X[u] - X[v], dy = Y[u] - Y[v], dz = Z[u] - Z[v];
    double id = 1.0 / sqrt(dx * dx + dy * dy + dz * dz), id2 = id * id, t3 = c3 * id * id2;
    double iso = a34 * id + t3, rr = (a34 * id - 3.0 * t3) * id2;
    double pv = rr * (dx * FX[v] + dy * FY[v] + dz * FZ[v]), pu = rr * (dx * FX[u] + dy * FY[u] + dz * FZ[u]);
    AX[u] += iso * FX[v] + pv * dx; AY[u] += iso * FY[v] + pv * dy; AZ[u] += iso * FZ[v] + pv * dz;
    AX[v] += iso * FX[u] + pu * dx; AY[v] += iso * FY[u] + pu * dy; AZ[v] += iso * FZ[u] + pu * dz;
}

__attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=fast")))
static void rows(int i0, int i1, int n, double a, double c3, const double *restrict X, const double *restrict Y, const double *restrict Z,
                 const double *restrict FX, const double *restrict FY, const double *restrict FZ, double *restrict AX,
                 double *restrict AY, double *restrict AZ)
{
    const double a34 = 0.75 * a;
    int i = i0;
    for (; i + 4 <= i1; i += 4) {
        double xr[4], yr[4], zr[4], fxr[4], fyr[4], fzr[4];
        for (int r = 0; r < 4; r++) { xr[r] = X[i + r]; yr[r] = Y[i + r]; zr[r] = Z[i + r]; fxr[r] = FX[i + r]; fyr[r] = FY[i + r]; fzr[r] = FZ[i + r]; }
        double s0x = 0, s0y = 0, s0z = 0, s1x = 0, s1y = 0, s1z = 0, s2x = 0, s2y = 0, s2z = 0, s3x = 0, s3y = 0, s3z = 0;
#pragma omp simd reduction(+ : s0x, s0y, s0z, s1x, s1y, s1z, s2x, s2y, s2z, s3x, s3y, s3z)
        for (int j = i + 4; j < n; j++) {
            const double fxj = FX[j], fyj = FY[j], fzj = FZ[j];
            double cx = 0, cy = 0, cz = 0;
            SD_PAIR(0, s0x, s0y, s0z) SD_PAIR(1, s1x, s1y, s1z) SD_PAIR(2, s2x, s2y, s2z) SD_PAIR(3, s3x, s3y, s3z)
            AX[j] += cx; AY[j] += cy; AZ[j] += cz;
        }
        AX[i] += s0x; AY[i] += s0y; AZ[i] += s0z; AX[i + 1] += s1x; AY[i + 1] += s1y; AZ[i + 1] += s1z;
        AX[i + 2] += s2x; AY[i + 2] += s2y; AZ[i + 2] += s2z; AX[i + 3] += s3x; AY[i + 3] += s3y; AZ[i + 3] += s3z;
        for (int p = 0; p < 4; p++)
            for (int q = p + 1; q < 4; q++) one_pair(i + p, i + q, a34, c3, X, Y, Z, FX, FY, FZ, AX, AY, AZ);
    }
    for (; i < i1; i++)
        for (int j = i + 1; j < n; j++) one_pair(i, j, a34, c3, X, Y, Z, FX, FY, FZ, AX, AY, AZ);
}
#undef SD_PAIR

/* The smallest squared distance between bead i (i0 <= i < i1) and any bead j > i. A separate pass:
 * folded into the sum above as a min-reduction it halved the sum's speed (measured). */
__attribute__((target_clones("avx512f", "avx2", "default")))
static double min_dist2(int i0, int i1, int n, const double *restrict X, const double *restrict Y, const double *restrict Z)
{
    double m = INFINITY;
    for (int i = i0; i < i1; i++) {
        const double xi = X[i], yi = Y[i], zi = Z[i];
#pragma omp simd reduction(min : m)
        for (int j = i + 1; j < n; j++) {
            double dx = xi - X[j], dy = yi - Y[j], dz = zi - Z[j], d2 = dx * dx + dy * dy + dz * dz;
            m = d2 < m ? d2 : m;
        }
    }
    return m;
}

#if defined(__x86_64__)
#include <immintrin.h>
/* The same sum written with AVX-512 intrinsics: four rows against eight columns per step, the row
 * loop fully unrolled so that the twelve row accumulators stay in registers (the compiler's own
 * vectorisation of the loop above spills them). 1/r from IEEE sqrt and division, exactly as above:
 * an rsqrt14 + two Newton steps variant measured no faster on this machine (the loop is bound by
 * the ~54 flops per pair, not by sqrt). Measured (make bench, N = 4000): 2.1-2.2e9 pairs/s on two
 * threads against 1.6-1.8e9 for the compiler-vectorised loop. */
__attribute__((target("avx512f,fma")))
static double rows_avx512(int i0, int i1, int n, double a, double c3, const double *restrict X, const double *restrict Y,
                          const double *restrict Z, const double *restrict FX, const double *restrict FY,
                          const double *restrict FZ, double *restrict AX, double *restrict AY, double *restrict AZ)
{
    __m512d qmin = _mm512_set1_pd(INFINITY); /* the smallest squared distance, one op per eight pairs */
    const double a34s = 0.75 * a;
    const __m512d A34 = _mm512_set1_pd(a34s), C3 = _mm512_set1_pd(c3), ONE = _mm512_set1_pd(1.0), THREE = _mm512_set1_pd(3.0);
    int i = i0;
    for (; i + 4 <= i1; i += 4) {
        __m512d sx[4], sy[4], sz[4];
        for (int r = 0; r < 4; r++) sx[r] = sy[r] = sz[r] = _mm512_setzero_pd();
        for (int j = i + 4; j < n; j += 8) {
            const __mmask8 m = n - j >= 8 ? 0xff : (__mmask8)((1u << (n - j)) - 1u);
            const __m512d xj = _mm512_maskz_loadu_pd(m, X + j), yj = _mm512_maskz_loadu_pd(m, Y + j), zj = _mm512_maskz_loadu_pd(m, Z + j);
            const __m512d fxj = _mm512_maskz_loadu_pd(m, FX + j), fyj = _mm512_maskz_loadu_pd(m, FY + j), fzj = _mm512_maskz_loadu_pd(m, FZ + j);
            __m512d cx = _mm512_setzero_pd(), cy = cx, cz = cx;
#pragma GCC unroll 4
            for (int r = 0; r < 4; r++) {
                const __m512d fxr = _mm512_set1_pd(FX[i + r]), fyr = _mm512_set1_pd(FY[i + r]), fzr = _mm512_set1_pd(FZ[i + r]);
                const __m512d dx = _mm512_sub_pd(_mm512_set1_pd(X[i + r]), xj), dy = _mm512_sub_pd(_mm512_set1_pd(Y[i + r]), yj),
                              dz = _mm512_sub_pd(_mm512_set1_pd(Z[i + r]), zj);
                /* masked-off lanes get r^2 = 1: finite, and their zero forces contribute nothing */
                const __m512d q0 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
                qmin = _mm512_mask_min_pd(qmin, m, qmin, q0);
                const __m512d q = _mm512_mask_blend_pd(m, ONE, q0);
                const __m512d id = _mm512_div_pd(ONE, _mm512_sqrt_pd(q)), id2 = _mm512_mul_pd(id, id), u = _mm512_mul_pd(C3, id2);
                const __m512d iso = _mm512_mul_pd(id, _mm512_add_pd(A34, u));
                const __m512d rr = _mm512_mul_pd(_mm512_mul_pd(id, id2), _mm512_fnmadd_pd(THREE, u, A34));
                const __m512d pj = _mm512_mul_pd(rr, _mm512_fmadd_pd(dz, fzj, _mm512_fmadd_pd(dy, fyj, _mm512_mul_pd(dx, fxj))));
                const __m512d pi = _mm512_mul_pd(rr, _mm512_fmadd_pd(dz, fzr, _mm512_fmadd_pd(dy, fyr, _mm512_mul_pd(dx, fxr))));
                sx[r] = _mm512_fmadd_pd(pj, dx, _mm512_fmadd_pd(iso, fxj, sx[r]));
                sy[r] = _mm512_fmadd_pd(pj, dy, _mm512_fmadd_pd(iso, fyj, sy[r]));
                sz[r] = _mm512_fmadd_pd(pj, dz, _mm512_fmadd_pd(iso, fzj, sz[r]));
                cx = _mm512_fmadd_pd(pi, dx, _mm512_fmadd_pd(iso, fxr, cx));
                cy = _mm512_fmadd_pd(pi, dy, _mm512_fmadd_pd(iso, fyr, cy));
                cz = _mm512_fmadd_pd(pi, dz, _mm512_fmadd_pd(iso, fzr, cz));
            }
            _mm512_mask_storeu_pd(AX + j, m, _mm512_add_pd(_mm512_maskz_loadu_pd(m, AX + j), cx));
            _mm512_mask_storeu_pd(AY + j, m, _mm512_add_pd(_mm512_maskz_loadu_pd(m, AY + j), cy));
            _mm512_mask_storeu_pd(AZ + j, m, _mm512_add_pd(_mm512_maskz_loadu_pd(m, AZ + j), cz));
        }
        for (int r = 0; r < 4; r++) {
            AX[i + r] += _mm512_reduce_add_pd(sx[r]); AY[i + r] += _mm512_reduce_add_pd(sy[r]); AZ[i + r] += _mm512_reduce_add_pd(sz[r]);
        }
        for (int p = 0; p < 4; p++)
            for (int q = p + 1; q < 4; q++) one_pair(i + p, i + q, a34s, c3, X, Y, Z, FX, FY, FZ, AX, AY, AZ);
    }
    double dmin2 = _mm512_reduce_min_pd(qmin);
    for (int k = i0; k < i; k += 4) /* the pairs inside each block of four rows */
        for (int p = 0; p < 4; p++)
            for (int q = p + 1; q < 4; q++) {
                double dx = X[k + p] - X[k + q], dy = Y[k + p] - Y[k + q], dz = Z[k + p] - Z[k + q], d2 = dx * dx + dy * dy + dz * dz;
                dmin2 = d2 < dmin2 ? d2 : dmin2;
            }
    for (; i < i1; i++)
        for (int j = i + 1; j < n; j++) {
            one_pair(i, j, a34s, c3, X, Y, Z, FX, FY, FZ, AX, AY, AZ);
            double dx = X[i] - X[j], dy = Y[i] - Y[j], dz = Z[i] - Z[j], d2 = dx * dx + dy * dy + dz * dz;
            dmin2 = d2 < dmin2 ? d2 : dmin2;
        }
    return dmin2;
}
#endif

/* the pair sum on the best kernel this CPU runs (SD_NO_AVX512 in the environment forces the
 * portable one, for tests that compare the two) */
static int have_avx512(void)
{
#if defined(__x86_64__)
    return __builtin_cpu_supports("avx512f") && !getenv("SD_NO_AVX512");
#else
    return 0;
#endif
}

static double pair_sum(int avx512, int i0, int i1, int n, double a, double c3, const double *X, const double *Y, const double *Z,
                     const double *FX, const double *FY, const double *FZ, double *AX, double *AY, double *AZ)
{
#if defined(__x86_64__)
    if (avx512) return rows_avx512(i0, i1, n, a, c3, X, Y, Z, FX, FY, FZ, AX, AY, AZ);
#endif
    rows(i0, i1, n, a, c3, X, Y, Z, FX, FY, FZ, AX, AY, AZ);
    return min_dist2(i0, i1, n, X, Y, Z);
}

int sd_stokes_apply(const sd_stokes *s, sd_stokes_ws *w, int n, const double *x, const double *f, double *v)
{
    const double mu0 = 1.0 / (6.0 * M_PI * s->eta * s->a), a = s->a, c3 = (s->kind == SD_MOB_RPY ? 0.5 : 0.25) * a * a * a;
    const double a2 = 4.0 * a * a;
    double *X = w->X, *Y = w->Y, *Z = w->Z, *FX = w->FX, *FY = w->FY, *FZ = w->FZ;
    for (int i = 0; i < n; i++) {
        X[i] = x[3 * i]; Y[i] = x[3 * i + 1]; Z[i] = x[3 * i + 2];
        FX[i] = f[3 * i]; FY[i] = f[3 * i + 1]; FZ[i] = f[3 * i + 2];
    }
    /* below a few hundred beads a parallel region costs more than the sum itself */
    const int nth = n >= 400 ? w->nth : 1;
    double dmin2 = INFINITY;
    memset(w->acc, 0, sizeof(double) * 3 * (size_t)n * (size_t)nth);
#pragma omp parallel for num_threads(nth) schedule(static) if (nth > 1) reduction(min : dmin2)
    for (int b = 0; b < nth; b++) {
        /* rows split so that the threads share the triangle j > i evenly (multiples of 4 rows) */
        int k0 = (int)(n - n * sqrt(1.0 - (double)b / nth)) & ~3, k1 = b == nth - 1 ? n : (int)(n - n * sqrt(1.0 - (double)(b + 1) / nth)) & ~3;
        double *ax = w->acc + (size_t)b * 3 * (size_t)n;
        double d = pair_sum(w->avx512, k0, k1, n, a, c3, X, Y, Z, FX, FY, FZ, ax, ax + n, ax + 2 * n);
        dmin2 = d < dmin2 ? d : dmin2;
    }
    for (int i = 0; i < n; i++) {
        double sx = FX[i], sy = FY[i], sz = FZ[i]; /* self term */
        for (int t = 0; t < nth; t++) {
            const double *b = w->acc + (size_t)t * 3 * (size_t)n;
            sx += b[i]; sy += b[n + i]; sz += b[2 * n + i];
        }
        v[3 * i] = mu0 * sx; v[3 * i + 1] = mu0 * sy; v[3 * i + 2] = mu0 * sz;
    }
    /* overlaps (r < 2a): the printed mobility is not positive definite there; RPY needs the other branch */
    const int overlap = dmin2 < a2;
    if (overlap && s->kind == SD_MOB_PAPER) return 1;
    if (overlap) {
        /* RPY with overlapping pairs: replace those pair terms by the regularised form */
        for (int i = 0; i < n; i++)
            for (int j = i + 1; j < n; j++) {
                double r[3] = {X[i] - X[j], Y[i] - Y[j], Z[i] - Z[j]};
                if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] >= a2) continue;
                double Bo[9], Bn[9];
                double d = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), a3 = c3 / (d * d * d);
                for (int p = 0; p < 3; p++)
                    for (int q = 0; q < 3; q++)
                        Bo[3 * p + q] = mu0 * ((p == q ? 0.75 * a / d + a3 : 0.0) + (0.75 * a / d - 3.0 * a3) * r[p] * r[q] / (d * d));
                sd_stokes_pair(s, r, Bn);
                for (int p = 0; p < 3; p++)
                    for (int q = 0; q < 3; q++) {
                        double dB = Bn[3 * p + q] - Bo[3 * p + q];
                        v[3 * i + p] += dB * f[3 * j + q];
                        v[3 * j + p] += dB * f[3 * i + q];
                    }
            }
    }
    return 0;
}

/* Rows of the mobility product, sum_j B_ij f_j with B_ii = mu0 I, in units of mu0, on SoA copies
 * of the positions and forces: the pair tensor written out (as in the pair sums above) in a loop
 * the compiler vectorises, instead of assembled by sd_stokes_pair pair by pair, which made these
 * rows ten times slower per pair than the symmetric sum. The workspace holds the copies (n <= its
 * size). RPY pairs closer than 2a take the regularised form; the printed tensor (SD_MOB_PAPER)
 * keeps its far-field form there, as sd_stokes_pair does. Both forms are computed and one is
 * selected, so the loop has no branch. */
__attribute__((target_clones("avx512f", "avx2", "default")))
static void row_product(double a, double c3, double a2, int n, const double *restrict X, const double *restrict Y,
                        const double *restrict Z, const double *restrict FX, const double *restrict FY, const double *restrict FZ,
                        int i, double *acc)
{
    const double a34 = 0.75 * a, xi = X[i], yi = Y[i], zi = Z[i];
    double ax = 0, ay = 0, az = 0;
#pragma omp simd reduction(+ : ax, ay, az)
    for (int j = 0; j < n; j++) {
        const double dx = xi - X[j], dy = yi - Y[j], dz = zi - Z[j];
        const double q = j == i ? 1.0 : dx * dx + dy * dy + dz * dz; /* the self term is added below */
        const double d = sqrt(q), id = 1.0 / d, id2 = id * id, u = c3 * id2;
        const int near = q < a2;
        double iso = near ? 1.0 - 9.0 * d / (32.0 * a) : id * (a34 + u);
        double rr = near ? 3.0 / (32.0 * a) * id : id * id2 * (a34 - 3.0 * u);
        iso = j == i ? 0.0 : iso;
        rr = j == i ? 0.0 : rr;
        const double p = rr * (dx * FX[j] + dy * FY[j] + dz * FZ[j]);
        ax += iso * FX[j] + p * dx; ay += iso * FY[j] + p * dy; az += iso * FZ[j] + p * dz;
    }
    acc[0] = ax + FX[i]; acc[1] = ay + FY[i]; acc[2] = az + FZ[i];
}

void sd_stokes_apply_rows(const sd_stokes *s, sd_stokes_ws *w, int n, const double *x, const double *f, int nr, const int *rows, double *v)
{
    const double mu0 = 1.0 / (6.0 * M_PI * s->eta * s->a), a = s->a;
    const double c3 = (s->kind == SD_MOB_RPY ? 0.5 : 0.25) * a * a * a, a2 = s->kind == SD_MOB_RPY ? 4.0 * a * a : 0.0;
    double *X = w->X, *Y = w->Y, *Z = w->Z, *FX = w->FX, *FY = w->FY, *FZ = w->FZ;
    for (int j = 0; j < n; j++) {
        X[j] = x[3 * j]; Y[j] = x[3 * j + 1]; Z[j] = x[3 * j + 2];
        FX[j] = f[3 * j]; FY[j] = f[3 * j + 1]; FZ[j] = f[3 * j + 2];
    }
    for (int k = 0; k < nr; k++) {
        double acc[3];
        row_product(a, c3, a2, n, X, Y, Z, FX, FY, FZ, rows[k], acc);
        v[3 * k] = mu0 * acc[0]; v[3 * k + 1] = mu0 * acc[1]; v[3 * k + 2] = mu0 * acc[2];
    }
}

void sd_stokes_matrix(const sd_stokes *s, int n, const double *x, double *M)
{
    const int N = 3 * n;
    const double mu0 = 1.0 / (6.0 * M_PI * s->eta * s->a), a = s->a, a34 = 0.75 * a;
    const double c3 = (s->kind == SD_MOB_RPY ? 0.5 : 0.25) * a * a * a, a2 = s->kind == SD_MOB_RPY ? 4.0 * a * a : 0.0;
    /* the upper triangle of blocks, mirrored (M is symmetric); rows split over the threads. The
     * pair tensor mu0 [iso I + rr r r^T] written out, as in row_product (sd_stokes_pair per pair,
     * with its zeroing and 9-term loop, was half of a small swimmer's run). */
#pragma omp parallel for num_threads(s->nthreads > 0 ? s->nthreads : 1) schedule(dynamic, 8) if (n > 64)
    for (int i = 0; i < n; i++) {
        double *Mi = M + (size_t)3 * i * N;
        for (int p = 0; p < 3; p++)
            for (int q = 0; q < 3; q++) Mi[(size_t)p * N + 3 * i + q] = p == q ? mu0 : 0.0;
        for (int j = i + 1; j < n; j++) {
            const double r[3] = {x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1], x[3 * i + 2] - x[3 * j + 2]};
            const double q2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2], d = sqrt(q2);
            double iso, rr;
            if (q2 < a2) { iso = 1.0 - 9.0 * d / (32.0 * a); rr = 3.0 / (32.0 * a * d); }
            else {
                const double id = 1.0 / d, id2 = id * id, u = c3 * id2;
                iso = id * (a34 + u);
                rr = id * id2 * (a34 - 3.0 * u);
            }
            for (int p = 0; p < 3; p++)
                for (int q = 0; q < 3; q++) {
                    const double B = mu0 * ((p == q ? iso : 0.0) + rr * r[p] * r[q]);
                    Mi[(size_t)p * N + 3 * j + q] = B;
                    M[(size_t)(3 * j + q) * N + 3 * i + p] = B;
                }
        }
    }
}

void sd_stokes_flow(const sd_stokes *s, int n, const double *x, const double *f, int np, const double *p, double *u)
{
    const double mu0 = 1.0 / (6.0 * M_PI * s->eta * s->a), a = s->a;
    sd_stokes sf = *s;
    sf.kind = SD_MOB_PAPER;
    /* a single point (the zero finder's Newton steps) costs less than starting the threads */
#pragma omp parallel for num_threads(s->nthreads > 0 ? s->nthreads : 1) schedule(static) if (np > 64)
    for (int k = 0; k < np; k++) {
        double acc[3] = {0, 0, 0}, B[9];
        for (int j = 0; j < n; j++) {
            double r[3] = {p[3 * k] - x[3 * j], p[3 * k + 1] - x[3 * j + 1], p[3 * k + 2] - x[3 * j + 2]};
            double d = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
            if (d < a) { /* inside bead j: the bead's own velocity */
                for (int q = 0; q < 3; q++) acc[q] += mu0 * f[3 * j + q];
                continue;
            }
            sd_stokes_pair(&sf, r, B);
            for (int q = 0; q < 3; q++) acc[q] += B[3 * q] * f[3 * j] + B[3 * q + 1] * f[3 * j + 1] + B[3 * q + 2] * f[3 * j + 2];
        }
        u[3 * k] = acc[0]; u[3 * k + 1] = acc[1]; u[3 * k + 2] = acc[2];
    }
}

extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda, double *b, const int *ldb, int *info);
extern void spotrf_(const char *uplo, const int *n, float *a, const int *lda, int *info);
extern void spotrs_(const char *uplo, const int *n, const int *nrhs, const float *a, const int *lda, float *b, const int *ldb, int *info);

void sd_inv3(const double *A, double *Ai)
{
    double d = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) + A[2] * (A[3] * A[7] - A[4] * A[6]);
    Ai[0] = (A[4] * A[8] - A[5] * A[7]) / d; Ai[1] = (A[2] * A[7] - A[1] * A[8]) / d; Ai[2] = (A[1] * A[5] - A[2] * A[4]) / d;
    Ai[3] = (A[5] * A[6] - A[3] * A[8]) / d; Ai[4] = (A[0] * A[8] - A[2] * A[6]) / d; Ai[5] = (A[2] * A[3] - A[0] * A[5]) / d;
    Ai[6] = (A[3] * A[7] - A[4] * A[6]) / d; Ai[7] = (A[1] * A[6] - A[0] * A[7]) / d; Ai[8] = (A[0] * A[4] - A[1] * A[3]) / d;
}

extern void openblas_set_num_threads(int); /* OpenBLAS (we link -lopenblas) */
extern int openblas_get_num_threads(void);

/* The dense mobility of the rigid translation and its Cholesky factor: kept per thread between calls
 * (a swimming disk calls once per chord; at n_B = 120 the matrix is 137 MB, whose pages a fresh
 * allocation faults in every time). */
static _Thread_local double *rt_M;
static _Thread_local size_t rt_cap;

/* The iteration: converged at a residual of RT_TOL of the right-hand side's norm; the factor is
 * renewed after a solve that needed more than RT_RENEW iterations, and at once when one does not
 * converge within RT_MAXIT. */
#define RT_TOL 1e-13
enum { RT_RENEW = 8, RT_MAXIT = 16 };
/* this thread's iterative state: the factor's size (0: none) and whether it is to be renewed, the
 * last solutions (the next call's start), the products' workspace, iterations and factorisations */
static _Thread_local int rt_fac_n, rt_fac_stale;
static _Thread_local double *rt_w, *rt_work, *rt_xf; /* (rt_xf: the shape of the factor, 3n) */
static _Thread_local sd_stokes_ws *rt_ws;
static _Thread_local int rt_ws_n, rt_ws_nth, rt_w_n;
static _Thread_local long rt_iters, rt_solves, rt_factors;

void sd_stokes_rt_stats(long *solves, long *iterations, long *factorisations)
{
    if (solves) *solves = rt_solves;
    if (iterations) *iterations = rt_iters;
    if (factorisations) *factorisations = rt_factors;
}

static int rt_factor(const sd_stokes *s, int n, const double *x, int threaded);
static int rt_factor_single(const sd_stokes *s, int n, const double *x);
static _Thread_local int rt_fac_single; /* the factor of rt_fac_n: rt_M (0) or the single precision rt_Mf (1) */
static _Thread_local float *rt_Mf;
static _Thread_local size_t rt_fcap;

/* the iterative state's buffers for N unknowns (kept while N stays); returns 0, or 1 (out of memory) */
static int rt_alloc(int N)
{
    if (rt_w_n == N) return 0;
    free(rt_w); free(rt_work); free(rt_xf);
    rt_w = calloc((size_t)N * 3, sizeof(double));
    rt_work = malloc(sizeof(double) * 12 * (size_t)N);
    rt_xf = malloc(sizeof(double) * (size_t)N);
    rt_w_n = rt_w && rt_work && rt_xf ? N : 0;
    rt_fac_n = 0;
    return !rt_w_n;
}

void sd_stokes_rt_get(int n, double *xf, double *w, int flags[2])
{
    const int N = 3 * n, have = rt_fac_n == N && rt_w_n == N;
    flags[0] = have ? 1 + rt_fac_single : 0;
    flags[1] = have && rt_fac_stale;
    if (have) {
        memcpy(xf, rt_xf, sizeof(double) * (size_t)N);
        memcpy(w, rt_w, sizeof(double) * 3 * (size_t)N);
    }
}

int sd_stokes_rt_set(const sd_stokes *s, int n, const double *xf, const double *w, const int flags[2], char *err, size_t errlen)
{
    const int N = 3 * n;
    if (!flags[0]) { rt_fac_n = 0; return 0; }
    if ((size_t)N * N > rt_cap) {
        free(rt_M);
        rt_cap = (size_t)N * N;
        rt_M = malloc(sizeof(double) * rt_cap);
        if (!rt_M) rt_cap = 0;
    }
    if (flags[0] == 2 && (size_t)N * N > rt_fcap) {
        free(rt_Mf);
        rt_fcap = (size_t)N * N;
        rt_Mf = malloc(sizeof(float) * rt_fcap);
        if (!rt_Mf) rt_fcap = 0;
    }
    if (!rt_M || (flags[0] == 2 && !rt_Mf) || rt_alloc(N)) { snprintf(err, errlen, "out of memory"); return 1; }
    const int info = flags[0] == 2 ? rt_factor_single(s, n, xf) : rt_factor(s, n, xf, s->nthreads > 1);
    if (info) { snprintf(err, errlen, "mobility matrix not positive definite (LAPACK info %d)", info); return 1; }
    rt_fac_stale = flags[1];
    memcpy(rt_w, w, sizeof(double) * 3 * (size_t)N);
    return 0;
}

/* rt_M = M(x) factored (L L^T, dpotrf); returns LAPACK's info (0: positive definite) */
static int rt_factor(const sd_stokes *s, int n, const double *x, int threaded)
{
    const int N = 3 * n;
    int info;
    memcpy(rt_xf, x, sizeof(double) * (size_t)N);
    sd_stokes_matrix(s, n, x, rt_M);
    const int blas0 = openblas_get_num_threads();
    if (threaded) openblas_set_num_threads(s->nthreads);
    dpotrf_("L", &N, rt_M, &N, &info);
    if (threaded) openblas_set_num_threads(blas0);
    rt_factors++;
    rt_fac_n = info == 0 ? N : 0;
    rt_fac_stale = 0;
    rt_fac_single = 0;
    return info;
}

/* rt_Mf = M(x) factored in single precision (spotrf; rt_M, N x N, holds M(x) in double on the way);
 * returns LAPACK's info (0: positive definite) */
static int rt_factor_single(const sd_stokes *s, int n, const double *x)
{
    const int N = 3 * n;
    int info;
    memcpy(rt_xf, x, sizeof(double) * (size_t)N);
    sd_stokes_matrix(s, n, x, rt_M);
    for (size_t j = 0; j < (size_t)N; j++)
        for (size_t i = j; i < (size_t)N; i++) rt_Mf[j * N + i] = (float)rt_M[j * N + i];
    spotrf_("L", &N, rt_Mf, &N, &info);
    rt_factors++;
    rt_fac_n = info == 0 ? N : 0;
    rt_fac_stale = 0;
    rt_fac_single = 1;
    return info;
}

/* The three solutions w_c = M^-1 e_c (e_c: the unit vector c on every bead; W is 3 x N) by
 * conjugate gradients, matrix-free products of sd_stokes_apply, preconditioned by rt_M, the Cholesky
 * factor of M at an earlier shape of this thread's last factorisation, and started from this
 * thread's last solutions. Along a branch consecutive chords change the shape by little, and such a
 * factor stays a preconditioner whose CG converges in a handful of iterations (each three O(n^2)
 * products and a triangular solve, where a factorisation is O(n^3)). Returns 0 (converged), 1 (not
 * within RT_MAXIT, or a breakdown: the caller factors M itself), -1 (out of memory). */
static int rt_iterative(const sd_stokes *s, int n, const double *x, double *W)
{
    const int N = 3 * n, three = 3;
    if (!rt_ws || rt_ws_n != n || rt_ws_nth != s->nthreads) {
        sd_stokes_ws_free(rt_ws);
        rt_ws = sd_stokes_ws_create(n, s->nthreads);
        rt_ws_n = n; rt_ws_nth = s->nthreads;
        if (!rt_ws) { rt_ws_n = 0; return -1; }
    }
    double *R = rt_work, *Z = R + 3 * (size_t)N, *P = Z + 3 * (size_t)N, *Q = P + 3 * (size_t)N;
    double rz[3], bn = sqrt((double)n);
    int info;
    for (int c = 0; c < 3; c++) {
        double *w = W + (size_t)c * N, *r = R + (size_t)c * N;
        sd_stokes_apply(s, rt_ws, n, x, w, r);
        for (int k = 0; k < N; k++) r[k] = (k % 3 == c) - r[k];
    }
    for (int it = 0;; it++) {
        double worst = 0;
        for (int c = 0; c < 3; c++) {
            double rr = 0;
            const double *r = R + (size_t)c * N;
            for (int k = 0; k < N; k++) rr += r[k] * r[k];
            worst = fmax(worst, sqrt(rr) / bn);
        }
        if (!isfinite(worst)) return 1;
        if (worst < RT_TOL) {
            rt_iters += it;
            if (it > RT_RENEW) rt_fac_stale = 1;
            return 0;
        }
        if (it == RT_MAXIT) { rt_iters += it; return 1; }
        memcpy(Z, R, sizeof(double) * 3 * (size_t)N);
        dpotrs_("L", &N, &three, rt_M, &N, Z, &N, &info);
        for (int c = 0; c < 3; c++) {
            double *p = P + (size_t)c * N;
            const double *z = Z + (size_t)c * N, *r = R + (size_t)c * N;
            double r2 = 0;
            for (int k = 0; k < N; k++) r2 += r[k] * z[k];
            if (it == 0) memcpy(p, z, sizeof(double) * (size_t)N);
            else for (int k = 0; k < N; k++) p[k] = z[k] + r2 / rz[c] * p[k];
            rz[c] = r2;
        }
        for (int c = 0; c < 3; c++) {
            double *p = P + (size_t)c * N, *q = Q + (size_t)c * N, *w = W + (size_t)c * N, *r = R + (size_t)c * N;
            sd_stokes_apply(s, rt_ws, n, x, p, q);
            double pq = 0;
            for (int k = 0; k < N; k++) pq += p[k] * q[k];
            if (!(pq > 0) || !(rz[c] > 0)) return 1; /* (not positive definite, or rounding: factored instead) */
            const double a = rz[c] / pq;
            for (int k = 0; k < N; k++) { w[k] += a * p[k]; r[k] -= a * q[k]; }
        }
    }
}

int sd_stokes_rigid_translation(const sd_stokes *s, int n, const double *x, const double *dx, double *dZ, char *err, size_t errlen)
{
    const int N = 3 * n, iterative = N >= SD_DENSE_LARGE_N;
    if ((size_t)N * N > rt_cap) {
        free(rt_M);
        rt_cap = (size_t)N * N;
        rt_M = malloc(sizeof(double) * rt_cap);
        if (!rt_M) rt_cap = 0;
        rt_fac_n = 0;
    }
    double S[9] = {0}, b[3] = {0}, Si[9];
    int info = 0;
    if (iterative) {
        /* dZ = -S^-1 b with S_cd = e_c . w_d and b_c = w_c . dx (M symmetric) */
        if (!rt_M) { snprintf(err, errlen, "out of memory"); return 1; }
        if (rt_alloc(N)) { snprintf(err, errlen, "out of memory"); return 1; }
        int r = rt_fac_n == N && !rt_fac_stale && !rt_fac_single ? rt_iterative(s, n, x, rt_w) : 1;
        if (r < 0) { snprintf(err, errlen, "out of memory"); return 1; }
        if (r) {
            int three = 3;
            info = rt_factor(s, n, x, s->nthreads > 1);
            if (info == 0) {
                memset(rt_w, 0, sizeof(double) * 3 * (size_t)N);
                for (int k = 0; k < N; k++) rt_w[(size_t)(k % 3) * N + k] = 1.0;
                dpotrs_("L", &N, &three, rt_M, &N, rt_w, &N, &info);
            }
        }
        rt_solves++;
        if (info == 0) {
            for (int c = 0; c < 3; c++) {
                const double *w = rt_w + (size_t)c * N;
                for (int k = 0; k < N; k++) { b[c] += w[k] * dx[k]; S[3 * (k % 3) + c] += w[k]; }
            }
        }
    } else {
        double *M = rt_M, *R = calloc((size_t)N * 4, sizeof(double));
        if (!M || !R) { free(R); snprintf(err, errlen, "out of memory"); return 1; }
        sd_stokes_matrix(s, n, x, M);
        for (int k = 0; k < N; k++) {
            R[k] = dx[k];
            R[(size_t)(1 + k % 3) * N + k] = 1.0;
        }
        int four = 4;
        dpotrf_("L", &N, M, &N, &info);
        if (info == 0) dpotrs_("L", &N, &four, M, &N, R, &N, &info);
        rt_fac_n = 0;
        if (info == 0)
            for (int k = 0; k < N; k++) {
                b[k % 3] += R[k];
                for (int d = 0; d < 3; d++) S[3 * (k % 3) + d] += R[(size_t)(1 + d) * N + k];
            }
        free(R);
    }
    if (info != 0) {
        snprintf(err, errlen, "mobility matrix not positive definite (LAPACK info %d)", info);
        return 1;
    }
    sd_inv3(S, Si);
    for (int c = 0; c < 3; c++) dZ[c] = -(Si[3 * c] * b[0] + Si[3 * c + 1] * b[1] + Si[3 * c + 2] * b[2]);
    return 0;
}

/* ---- sd_stokes_rigid_translation_warm below SD_DENSE_LARGE_N unknowns ----
 * The preconditioner is the Cholesky factor of M at an earlier shape in single precision (rt_Mf):
 * an iteration's cost is its triangular solves, which stream the factor from memory, and single
 * precision halves that; the matrix-free products (sd_stokes_apply), the residuals and the solutions
 * are double, so the result's accuracy is the iteration's tolerance, not the factor's. The
 * iteration is flexible conjugate gradients (the Polak-Ribiere beta, r_k+1 . (z_k+1 - z_k)), which
 * keeps its convergence under a preconditioner applied with rounding. */
/* The factor is renewed after a solve that needed more than RT_WARM_RENEW iterations: a single
 * precision factorisation costs about as much as six iterations, and along fig 10's dome branch
 * (n_B = 60) a renewal after 4 gave the fewest of both (33 factorisations and 3.8 iterations per
 * solve over 689 chords, against 3 and 6.4 after 8). */
enum { RT_WARM_RENEW = 4 };
static _Thread_local float *rt_fz;       /* 3N: the preconditioner's right-hand sides */
static _Thread_local double *rt_wk;      /* 15N: residuals, preconditioned residuals, directions, products, last residuals */
static _Thread_local int rt_wk_n;

/* z = rt_Mf^-1 r for the three columns of R and Z (3 x N) */
static void rt_precond_single(int N, const double *R, double *Z)
{
    const int three = 3;
    int info;
    for (size_t k = 0; k < 3 * (size_t)N; k++) rt_fz[k] = (float)R[k];
    spotrs_("L", &N, &three, rt_Mf, &N, rt_fz, &N, &info);
    for (size_t k = 0; k < 3 * (size_t)N; k++) Z[k] = rt_fz[k];
}

/* W (3 x N) = M^-1 e_c by flexible CG from W, preconditioned by rt_Mf: returns 0 (converged to
 * RT_TOL, as rt_iterative), 1 (not within RT_MAXIT, or a breakdown), -1 (out of memory) */
static int rt_flexible(const sd_stokes *s, int n, const double *x, double *W)
{
    const int N = 3 * n;
    if (!rt_ws || rt_ws_n != n || rt_ws_nth != s->nthreads) {
        sd_stokes_ws_free(rt_ws);
        rt_ws = sd_stokes_ws_create(n, s->nthreads);
        rt_ws_n = n; rt_ws_nth = s->nthreads;
        if (!rt_ws) { rt_ws_n = 0; return -1; }
    }
    const size_t N3 = 3 * (size_t)N;
    double *R = rt_wk, *Z = R + N3, *P = Z + N3, *Q = P + N3, *Zp = Q + N3;
    double rz[3], bn = sqrt((double)n);
    for (int c = 0; c < 3; c++) {
        double *w = W + (size_t)c * N, *r = R + (size_t)c * N;
        sd_stokes_apply(s, rt_ws, n, x, w, r);
        for (int k = 0; k < N; k++) r[k] = (k % 3 == c) - r[k];
    }
    for (int it = 0;; it++) {
        double worst = 0;
        for (int c = 0; c < 3; c++) {
            double rr = 0;
            const double *r = R + (size_t)c * N;
            for (int k = 0; k < N; k++) rr += r[k] * r[k];
            worst = fmax(worst, sqrt(rr) / bn);
        }
        if (!isfinite(worst)) return 1;
        if (worst < RT_TOL) {
            rt_iters += it;
            if (it > RT_WARM_RENEW) rt_fac_stale = 1;
            return 0;
        }
        if (it == RT_MAXIT) { rt_iters += it; return 1; }
        rt_precond_single(N, R, Z);
        for (int c = 0; c < 3; c++) {
            double *p = P + (size_t)c * N, *zp = Zp + (size_t)c * N;
            const double *z = Z + (size_t)c * N, *r = R + (size_t)c * N;
            double r2 = 0, rzp = 0;
            for (int k = 0; k < N; k++) { r2 += r[k] * z[k]; rzp += r[k] * zp[k]; }
            if (it == 0) memcpy(p, z, sizeof(double) * (size_t)N);
            else {
                const double beta = (r2 - rzp) / rz[c];
                for (int k = 0; k < N; k++) p[k] = z[k] + beta * p[k];
            }
            memcpy(zp, z, sizeof(double) * (size_t)N);
            rz[c] = r2;
        }
        for (int c = 0; c < 3; c++) {
            double *p = P + (size_t)c * N, *q = Q + (size_t)c * N, *w = W + (size_t)c * N, *r = R + (size_t)c * N;
            sd_stokes_apply(s, rt_ws, n, x, p, q);
            double pq = 0;
            for (int k = 0; k < N; k++) pq += p[k] * q[k];
            if (!(pq > 0) || !(rz[c] > 0)) return 1;
            const double a = rz[c] / pq;
            for (int k = 0; k < N; k++) { w[k] += a * p[k]; r[k] -= a * q[k]; }
        }
    }
}

int sd_stokes_rigid_translation_warm(const sd_stokes *s, int n, const double *x, const double *dx, double *dZ, char *err, size_t errlen)
{
    const int N = 3 * n, three = 3;
    if (N >= SD_DENSE_LARGE_N) return sd_stokes_rigid_translation(s, n, x, dx, dZ, err, errlen);
    if ((size_t)N * N > rt_cap) {
        free(rt_M);
        rt_cap = (size_t)N * N;
        rt_M = malloc(sizeof(double) * rt_cap);
        if (!rt_M) rt_cap = 0;
        rt_fac_n = 0;
    }
    if ((size_t)N * N > rt_fcap) {
        free(rt_Mf);
        rt_fcap = (size_t)N * N;
        rt_Mf = malloc(sizeof(float) * rt_fcap);
        if (!rt_Mf) rt_fcap = 0;
        rt_fac_n = 0;
    }
    if (rt_wk_n != N) {
        free(rt_wk); free(rt_fz);
        rt_wk = calloc(15 * (size_t)N, sizeof(double));
        rt_fz = malloc(sizeof(float) * 3 * (size_t)N);
        rt_wk_n = rt_wk && rt_fz ? N : 0;
    }
    if (!rt_M || !rt_Mf || !rt_wk_n || rt_alloc(N)) { snprintf(err, errlen, "out of memory"); return 1; }
    /* (rt_w holds the last solutions for N unknowns while a factor for N is kept) */
    const int warm = rt_fac_n == N;
    int info = 0, r = warm && rt_fac_single && !rt_fac_stale ? rt_flexible(s, n, x, rt_w) : 1;
    if (r < 0) { snprintf(err, errlen, "out of memory"); return 1; }
    if (r) {
        /* a new single precision factor at x, the iteration from the last solutions (or from the
         * factor's own solutions) */
        info = rt_factor_single(s, n, x);
        if (info == 0) {
            if (!warm) {
                memset(rt_wk, 0, sizeof(double) * 3 * (size_t)N);
                for (int k = 0; k < N; k++) rt_wk[(size_t)(k % 3) * N + k] = 1.0;
                rt_precond_single(N, rt_wk, rt_w);
            }
            r = rt_flexible(s, n, x, rt_w);
            if (r < 0) { snprintf(err, errlen, "out of memory"); return 1; }
        }
        if (info || r) {
            /* (the iteration failed with a fresh factor: the direct solve in double precision) */
            info = rt_factor(s, n, x, 0);
            if (info == 0) {
                memset(rt_w, 0, sizeof(double) * 3 * (size_t)N);
                for (int k = 0; k < N; k++) rt_w[(size_t)(k % 3) * N + k] = 1.0;
                dpotrs_("L", &N, &three, rt_M, &N, rt_w, &N, &info);
            }
        }
    }
    rt_solves++;
    if (info != 0) {
        rt_fac_n = 0;
        snprintf(err, errlen, "mobility matrix not positive definite (LAPACK info %d)", info);
        return 1;
    }
    /* dZ = -S^-1 b with S_cd = e_c . w_d and b_c = w_c . dx (M symmetric) */
    double S[9] = {0}, b[3] = {0}, Si[9];
    for (int c = 0; c < 3; c++) {
        const double *w = rt_w + (size_t)c * N;
        for (int k = 0; k < N; k++) { b[c] += w[k] * dx[k]; S[3 * (k % 3) + c] += w[k]; }
    }
    sd_inv3(S, Si);
    for (int c = 0; c < 3; c++) dZ[c] = -(Si[3 * c] * b[0] + Si[3 * c + 1] * b[1] + Si[3 * c + 2] * b[2]);
    return 0;
}

void sd_stokes_legendre(const sd_stokes *s, int n, const double *x, const double *f, const double *c0, double r, double c[3])
{
    enum { NMU = 24, NPHI = 32 };
    gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(NMU);
    double *pts = malloc(sizeof(double) * 3 * NMU * NPHI), *u = malloc(sizeof(double) * 3 * NMU * NPHI);
    double w[NMU * NPHI], mu[NMU * NPHI];
    c[0] = c[1] = c[2] = NAN;
    if (!gl || !pts || !u) goto out;
    int k = 0;
    for (int a = 0; a < NMU; a++) {
        double xm, wm;
        gsl_integration_glfixed_point(-1, 1, a, &xm, &wm, gl);
        for (int b = 0; b < NPHI; b++, k++) {
            double ph = 2 * M_PI * (b + 0.5) / NPHI, sn = sqrt(1 - xm * xm);
            pts[3 * k] = c0[0] + r * sn * cos(ph); pts[3 * k + 1] = c0[1] + r * sn * sin(ph); pts[3 * k + 2] = c0[2] + r * xm;
            w[k] = wm * 2 * M_PI / NPHI;
            mu[k] = xm;
        }
    }
    sd_stokes_flow(s, n, x, f, k, pts, u);
    c[0] = c[1] = c[2] = 0;
    for (int q = 0; q < k; q++) {
        double ur = 0;
        for (int d = 0; d < 3; d++) ur += u[3 * q + d] * (pts[3 * q + d] - c0[d]) / r;
        const double P[3] = {1.0, mu[q], 0.5 * (3 * mu[q] * mu[q] - 1)};
        for (int l = 0; l < 3; l++) c[l] += (2 * l + 1) / (4 * M_PI) * w[q] * ur * P[l];
    }
out:
    if (gl) gsl_integration_glfixed_table_free(gl);
    free(pts); free(u);
}
