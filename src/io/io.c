/* io: HDF5 output with provenance, and text export for gnuplot. See io.h. */
#include "io.h"

#include <errno.h>
#include <hdf5.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SD_ERRLEN 1024

struct sd_h5 {
    hid_t file;
    hid_t lcpl; /* link creation: intermediate groups, UTF-8 names */
    hid_t gcpl; /* group creation: tracked + indexed link creation order */
    char *path; /* final path */
    char *tmp;  /* "<path>.tmp" */
    char err[SD_ERRLEN];
};

/* ---------- small helpers ---------- */

static void seterr(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

#define HERR(h, ...) seterr((h)->err, sizeof (h)->err, __VA_ARGS__)

static void quiet_hdf5(void) { H5Eset_auto2(H5E_DEFAULT, NULL, NULL); }

/* The most specific message on the current HDF5 error stack (call right after the failure). */
struct h5msg { char buf[256]; int got; };

static herr_t h5msg_cb(unsigned n, const H5E_error2_t *e, void *data)
{
    struct h5msg *m = data;
    if (!m->got && e && e->desc && e->desc[0]) {
        snprintf(m->buf, sizeof m->buf, "%s", e->desc);
        m->got = 1;
    }
    return 0;
}

static const char *h5_reason(struct h5msg *m)
{
    m->buf[0] = 0;
    m->got = 0;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, h5msg_cb, m);
    if (!m->got) snprintf(m->buf, sizeof m->buf, "HDF5 error");
    return m->buf;
}

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

/* Path relative to the root with leading slashes stripped; "" for the root. */
static const char *rel(const char *p)
{
    if (!p) return "";
    while (*p == '/') p++;
    return p;
}

/* Make sure every group on `path` exists (all components if whole, else all but the last).
 * Groups are created with creation-order tracking. */
static int ensure_groups(sd_h5 *h, const char *path, int whole)
{
    path = rel(path);
    size_t len = strlen(path);
    char *buf = malloc(len + 1);
    if (!buf) { HERR(h, "out of memory"); return -1; }
    int rc = 0;
    size_t i = 0;
    while (i < len) {
        while (i < len && path[i] == '/') i++;
        size_t j = i;
        while (j < len && path[j] != '/') j++;
        if (j == i) break;
        if (!whole && j >= len) break; /* last component is the object itself */
        memcpy(buf, path, j);
        buf[j] = 0;
        htri_t ex = H5Lexists(h->file, buf, H5P_DEFAULT);
        if (ex < 0) {
            HERR(h, "cannot use '%s' as a group (a parent is not a group)", buf);
            rc = -1;
            break;
        }
        if (ex == 0) {
            hid_t g = H5Gcreate2(h->file, buf, h->lcpl, h->gcpl, H5P_DEFAULT);
            if (g < 0) {
                struct h5msg m;
                HERR(h, "cannot create group '%s' in '%s': %s", buf, h->tmp, h5_reason(&m));
                rc = -1;
                break;
            }
            H5Gclose(g);
        } else {
            hid_t o = H5Oopen(h->file, buf, H5P_DEFAULT);
            H5I_type_t t = o >= 0 ? H5Iget_type(o) : H5I_BADID;
            if (o >= 0) H5Oclose(o);
            if (t != H5I_GROUP) {
                HERR(h, "'%s' exists and is not a group", buf);
                rc = -1;
                break;
            }
        }
        i = j;
    }
    free(buf);
    return rc;
}

static int check_handle(sd_h5 *h, const char *name)
{
    if (!h) return -1;
    if (h->file < 0) { HERR(h, "file is not open"); return -1; }
    name = rel(name);
    if (!*name) { HERR(h, "empty dataset name"); return -1; }
    return 0;
}

/* Write a fixed-length, null-terminated UTF-8 string attribute, replacing an existing one. */
static int put_attr_str(sd_h5 *h, hid_t obj, const char *objname, const char *name, const char *val)
{
    if (!val) val = "";
    int rc = -1;
    hid_t t = -1, s = -1, a = -1;
    if (H5Aexists(obj, name) > 0 && H5Adelete(obj, name) < 0) {
        HERR(h, "cannot replace attribute '%s' of '%s'", name, objname);
        return -1;
    }
    t = H5Tcopy(H5T_C_S1);
    if (t < 0 || H5Tset_size(t, strlen(val) + 1) < 0 || H5Tset_strpad(t, H5T_STR_NULLTERM) < 0 ||
        H5Tset_cset(t, H5T_CSET_UTF8) < 0)
        goto fail;
    s = H5Screate(H5S_SCALAR);
    if (s < 0) goto fail;
    a = H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0 || H5Awrite(a, t, val) < 0) goto fail;
    rc = 0;
    goto done;
fail:;
    struct h5msg m;
    HERR(h, "cannot write attribute '%s' of '%s': %s", name, objname, h5_reason(&m));
done:
    if (a >= 0) H5Aclose(a);
    if (s >= 0) H5Sclose(s);
    if (t >= 0) H5Tclose(t);
    return rc;
}

static int put_attr_num(sd_h5 *h, hid_t obj, const char *objname, const char *name, hid_t ftype,
                        hid_t mtype, const void *val)
{
    int rc = -1;
    hid_t s = -1, a = -1;
    if (H5Aexists(obj, name) > 0 && H5Adelete(obj, name) < 0) {
        HERR(h, "cannot replace attribute '%s' of '%s'", name, objname);
        return -1;
    }
    s = H5Screate(H5S_SCALAR);
    if (s < 0) goto fail;
    a = H5Acreate2(obj, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0 || H5Awrite(a, mtype, val) < 0) goto fail;
    rc = 0;
    goto done;
fail:;
    struct h5msg m;
    HERR(h, "cannot write attribute '%s' of '%s': %s", name, objname, h5_reason(&m));
done:
    if (a >= 0) H5Aclose(a);
    if (s >= 0) H5Sclose(s);
    return rc;
}

/* Create and write a dataset of `rank` dims; attach units (if non-NULL) and description. */
static int put_dataset(sd_h5 *h, const char *dset, int rank, const hsize_t *dims, hid_t ftype,
                       hid_t mtype, const void *v, const char *units, const char *desc)
{
    const char *name = rel(dset);
    hsize_t total = 1;
    for (int i = 0; i < rank; i++) total *= dims[i];
    if (total > 0 && !v) { HERR(h, "NULL data for '%s'", name); return -1; }
    if (ensure_groups(h, name, 0) != 0) return -1;
    htri_t ex = H5Lexists(h->file, name, H5P_DEFAULT);
    if (ex > 0) { HERR(h, "'%s' already exists", name); return -1; }
    if (ex < 0) { HERR(h, "cannot use '%s' as a dataset path", name); return -1; }

    int rc = -1;
    hid_t s = -1, d = -1;
    struct h5msg m;
    s = H5Screate_simple(rank, dims, NULL);
    if (s < 0) goto fail;
    d = H5Dcreate2(h->file, name, ftype, s, h->lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0) goto fail;
    if (total > 0 && H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0) goto fail;
    if (units && put_attr_str(h, d, name, "units", units) != 0) goto done;
    if (put_attr_str(h, d, name, "description", desc) != 0) goto done;
    rc = 0;
    goto done;
fail:
    HERR(h, "cannot write dataset '%s' to '%s': %s", name, h->tmp, h5_reason(&m));
done:
    if (d >= 0) H5Dclose(d);
    if (s >= 0) H5Sclose(s);
    return rc;
}

static int check_finite(sd_h5 *h, const char *dset, const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i])) {
            HERR(h, "refusing to write NaN/inf to '%s' at index %zu", rel(dset), i);
            return -1;
        }
    return 0;
}

/* ---------- writing ---------- */

sd_h5 *sd_h5_create(const char *path, char *err, size_t errlen)
{
    quiet_hdf5();
    if (!path || !*path) { seterr(err, errlen, "empty output path"); return NULL; }
    sd_h5 *h = calloc(1, sizeof *h);
    if (!h) { seterr(err, errlen, "out of memory"); return NULL; }
    h->file = h->lcpl = h->gcpl = -1;
    h->path = xstrdup(path);
    h->tmp = malloc(strlen(path) + 5);
    if (!h->path || !h->tmp) { seterr(err, errlen, "out of memory"); goto fail; }
    sprintf(h->tmp, "%s.tmp", path);

    /* Check the directory first so the message says what is wrong. */
    {
        char *dir = xstrdup(path);
        if (!dir) { seterr(err, errlen, "out of memory"); goto fail; }
        char *slash = strrchr(dir, '/');
        const char *d = ".";
        if (slash == dir) d = "/";
        else if (slash) { *slash = 0; d = dir; }
        struct stat st;
        int bad = 0;
        if (stat(d, &st) != 0) {
            seterr(err, errlen, "cannot create '%s': directory '%s': %s", h->tmp, d, strerror(errno));
            bad = 1;
        } else if (!S_ISDIR(st.st_mode)) {
            seterr(err, errlen, "cannot create '%s': '%s' is not a directory", h->tmp, d);
            bad = 1;
        } else if (access(d, W_OK | X_OK) != 0) {
            seterr(err, errlen, "cannot create '%s': directory '%s' is not writable", h->tmp, d);
            bad = 1;
        }
        free(dir);
        if (bad) goto fail;
    }
    /* An output that is a directory is refused now, not by the rename after a long run. */
    {
        struct stat st;
        if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
            seterr(err, errlen, "cannot write '%s': it is a directory", path);
            goto fail;
        }
    }

    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    h->gcpl = H5Pcreate(H5P_GROUP_CREATE);
    h->lcpl = H5Pcreate(H5P_LINK_CREATE);
    unsigned co = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;
    int pok = fcpl >= 0 && fapl >= 0 && h->gcpl >= 0 && h->lcpl >= 0 &&
              H5Pset_link_creation_order(fcpl, co) >= 0 && H5Pset_link_creation_order(h->gcpl, co) >= 0 &&
              H5Pset_create_intermediate_group(h->lcpl, 1) >= 0 &&
              H5Pset_char_encoding(h->lcpl, H5T_CSET_UTF8) >= 0 &&
              H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG) >= 0;
    if (pok) {
        errno = 0;
        h->file = H5Fcreate(h->tmp, H5F_ACC_TRUNC, fcpl, fapl);
        if (h->file < 0) {
            int e = errno;
            struct h5msg m;
            h5_reason(&m);
            seterr(err, errlen, "cannot create '%s': %s (%s)", h->tmp, e ? strerror(e) : "HDF5 error", m.buf);
        }
    } else {
        seterr(err, errlen, "cannot create '%s': HDF5 property lists failed", h->tmp);
    }
    if (fcpl >= 0) H5Pclose(fcpl);
    if (fapl >= 0) H5Pclose(fapl);
    if (h->file < 0) goto fail;
    return h;

fail:
    if (h->gcpl >= 0) H5Pclose(h->gcpl);
    if (h->lcpl >= 0) H5Pclose(h->lcpl);
    free(h->path);
    free(h->tmp);
    free(h);
    return NULL;
}

int sd_h5_series(sd_h5 *h, const char *dset, const double *v, size_t n, const char *units, const char *desc)
{
    if (check_handle(h, dset)) return -1;
    if (v && check_finite(h, dset, v, n)) return -1;
    hsize_t dims[1] = {n};
    return put_dataset(h, dset, 1, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, units, desc);
}

int sd_h5_array2(sd_h5 *h, const char *dset, const double *v, size_t rows, size_t cols, const char *units,
                 const char *desc)
{
    if (check_handle(h, dset)) return -1;
    if (v && check_finite(h, dset, v, rows * cols)) return -1;
    hsize_t dims[2] = {rows, cols};
    return put_dataset(h, dset, 2, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, units, desc);
}

int sd_h5_iarray2(sd_h5 *h, const char *dset, const int *v, size_t rows, size_t cols, const char *desc)
{
    if (check_handle(h, dset)) return -1;
    hsize_t dims[2] = {rows, cols};
    return put_dataset(h, dset, 2, dims, H5T_STD_I32LE, H5T_NATIVE_INT, v, NULL, desc);
}

/* Open the object at `obj` for attributes, creating a group if it does not exist. */
static hid_t open_attr_obj(sd_h5 *h, const char *obj)
{
    const char *p = rel(obj);
    if (!*p) return H5Oopen(h->file, "/", H5P_DEFAULT);
    if (ensure_groups(h, p, 0) != 0) return -1;
    htri_t ex = H5Lexists(h->file, p, H5P_DEFAULT);
    if (ex < 0) { HERR(h, "cannot use '%s' as an object path", p); return -1; }
    if (ex == 0 && ensure_groups(h, p, 1) != 0) return -1;
    hid_t o = H5Oopen(h->file, p, H5P_DEFAULT);
    if (o < 0) HERR(h, "cannot open '%s' for attributes", p);
    return o;
}

static int attr_common(sd_h5 *h, const char *obj, const char *name)
{
    if (!h) return -1;
    if (h->file < 0) { HERR(h, "file is not open"); return -1; }
    if (!name || !*name) { HERR(h, "empty attribute name"); return -1; }
    return 0;
}

int sd_h5_attr_str(sd_h5 *h, const char *obj, const char *name, const char *val)
{
    if (attr_common(h, obj, name)) return -1;
    hid_t o = open_attr_obj(h, obj);
    if (o < 0) return -1;
    int rc = put_attr_str(h, o, *rel(obj) ? rel(obj) : "/", name, val);
    H5Oclose(o);
    return rc;
}

int sd_h5_attr_double(sd_h5 *h, const char *obj, const char *name, double val)
{
    if (attr_common(h, obj, name)) return -1;
    if (!isfinite(val)) {
        HERR(h, "refusing to write NaN/inf to attribute '%s' of '%s'", name, *rel(obj) ? rel(obj) : "/");
        return -1;
    }
    hid_t o = open_attr_obj(h, obj);
    if (o < 0) return -1;
    int rc = put_attr_num(h, o, *rel(obj) ? rel(obj) : "/", name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &val);
    H5Oclose(o);
    return rc;
}

int sd_h5_attr_int(sd_h5 *h, const char *obj, const char *name, long val)
{
    if (attr_common(h, obj, name)) return -1;
    hid_t o = open_attr_obj(h, obj);
    if (o < 0) return -1;
    int rc = put_attr_num(h, o, *rel(obj) ? rel(obj) : "/", name, H5T_STD_I64LE, H5T_NATIVE_LONG, &val);
    H5Oclose(o);
    return rc;
}

int sd_h5_result(sd_h5 *h, const char *name, double value, const char *units, const char *desc)
{
    if (!h) return -1;
    if (h->file < 0) { HERR(h, "file is not open"); return -1; }
    if (!name || !*name || strchr(name, '/')) {
        HERR(h, "bad result name '%s'", name ? name : "(null)");
        return -1;
    }
    if (!isfinite(value)) {
        HERR(h, "refusing to write NaN/inf to 'results/%s'", name);
        return -1;
    }
    char *path = malloc(strlen(name) + 9);
    if (!path) { HERR(h, "out of memory"); return -1; }
    sprintf(path, "results/%s", name);
    int rc = -1;
    hid_t s = -1, d = -1;
    struct h5msg m;
    if (ensure_groups(h, path, 0) != 0) goto done;
    if (H5Lexists(h->file, path, H5P_DEFAULT) != 0) { HERR(h, "result '%s' already exists", name); goto done; }
    s = H5Screate(H5S_SCALAR);
    if (s < 0) goto fail;
    d = H5Dcreate2(h->file, path, H5T_IEEE_F64LE, s, h->lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0 || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0) goto fail;
    if (put_attr_str(h, d, path, "units", units) != 0) goto done;
    if (put_attr_str(h, d, path, "description", desc) != 0) goto done;
    rc = 0;
    goto done;
fail:
    HERR(h, "cannot write '%s' to '%s': %s", path, h->tmp, h5_reason(&m));
done:
    if (d >= 0) H5Dclose(d);
    if (s >= 0) H5Sclose(s);
    free(path);
    return rc;
}

int sd_h5_result_str(sd_h5 *h, const char *name, const char *value, const char *desc)
{
    if (!h) return -1;
    if (h->file < 0) { HERR(h, "file is not open"); return -1; }
    if (!name || !*name || strchr(name, '/')) {
        HERR(h, "bad result name '%s'", name ? name : "(null)");
        return -1;
    }
    if (!value) value = "";
    char *path = malloc(strlen(name) + 9);
    if (!path) { HERR(h, "out of memory"); return -1; }
    sprintf(path, "results/%s", name);
    int rc = -1;
    hid_t t = -1, s = -1, d = -1;
    struct h5msg m;
    if (ensure_groups(h, path, 0) != 0) goto done;
    if (H5Lexists(h->file, path, H5P_DEFAULT) != 0) { HERR(h, "result '%s' already exists", name); goto done; }
    t = H5Tcopy(H5T_C_S1);
    if (t < 0 || H5Tset_size(t, strlen(value) + 1) < 0 || H5Tset_strpad(t, H5T_STR_NULLTERM) < 0 || H5Tset_cset(t, H5T_CSET_UTF8) < 0) goto fail;
    s = H5Screate(H5S_SCALAR);
    if (s < 0) goto fail;
    d = H5Dcreate2(h->file, path, t, s, h->lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0 || H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, value) < 0) goto fail;
    if (put_attr_str(h, d, path, "units", "") != 0) goto done;
    if (put_attr_str(h, d, path, "description", desc) != 0) goto done;
    rc = 0;
    goto done;
fail:
    HERR(h, "cannot write '%s' to '%s': %s", path, h->tmp, h5_reason(&m));
done:
    if (d >= 0) H5Dclose(d);
    if (s >= 0) H5Sclose(s);
    if (t >= 0) H5Tclose(t);
    free(path);
    return rc;
}

static void free_handle(sd_h5 *h)
{
    if (h->gcpl >= 0) H5Pclose(h->gcpl);
    if (h->lcpl >= 0) H5Pclose(h->lcpl);
    free(h->path);
    free(h->tmp);
    free(h);
}

int sd_h5_commit(sd_h5 *h, char *err, size_t errlen)
{
    if (!h) { seterr(err, errlen, "commit of a NULL handle"); return -1; }
    int rc = 0;
    if (h->file < 0) {
        seterr(err, errlen, "'%s' is not open", h->tmp);
        rc = -1;
    } else {
        H5Fflush(h->file, H5F_SCOPE_GLOBAL);
        if (H5Fclose(h->file) < 0) {
            struct h5msg m;
            seterr(err, errlen, "cannot close '%s': %s", h->tmp, h5_reason(&m));
            unlink(h->tmp);
            rc = -1;
        } else if (rename(h->tmp, h->path) != 0) {
            seterr(err, errlen, "cannot rename '%s' to '%s': %s", h->tmp, h->path, strerror(errno));
            unlink(h->tmp);
            rc = -1;
        }
        h->file = -1;
    }
    free_handle(h);
    return rc;
}

void sd_h5_abort(sd_h5 *h)
{
    if (!h) return;
    if (h->file >= 0) H5Fclose(h->file);
    h->file = -1;
    unlink(h->tmp);
    free_handle(h);
}

const char *sd_h5_error(const sd_h5 *h) { return h ? h->err : "no HDF5 handle"; }

/* ---------- reading / export ---------- */

/* Open `file` read-only with a message that says what is wrong. */
static hid_t open_ro(const char *file, char *err, size_t errlen)
{
    quiet_hdf5();
    if (!file || !*file) { seterr(err, errlen, "empty file name"); return -1; }
    struct stat st;
    if (stat(file, &st) != 0) {
        seterr(err, errlen, "cannot open '%s': %s", file, strerror(errno));
        return -1;
    }
    if (S_ISDIR(st.st_mode)) {
        seterr(err, errlen, "cannot open '%s': is a directory", file);
        return -1;
    }
    htri_t is = H5Fis_hdf5(file);
    if (is <= 0) {
        seterr(err, errlen, "cannot open '%s': not an HDF5 file", file);
        return -1;
    }
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl >= 0) H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, fapl >= 0 ? fapl : H5P_DEFAULT);
    if (f < 0) {
        struct h5msg m;
        seterr(err, errlen, "cannot open '%s': corrupt or truncated HDF5 file (%s)", file, h5_reason(&m));
    }
    if (fapl >= 0) H5Pclose(fapl);
    return f;
}

/* A string attribute as a malloc'd string; NULL if absent or not a string. */
static char *get_attr_str(hid_t obj, const char *name)
{
    if (H5Aexists(obj, name) <= 0) return NULL;
    hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    if (a < 0) return NULL;
    char *out = NULL;
    hid_t t = H5Aget_type(a);
    hid_t s = H5Aget_space(a);
    hid_t mt = -1;
    if (t < 0 || s < 0 || H5Tget_class(t) != H5T_STRING || H5Sget_simple_extent_npoints(s) != 1) goto done;
    htri_t vl = H5Tis_variable_str(t);
    if (vl > 0) {
        mt = H5Tcopy(t); /* same character set: HDF5 does not convert between ASCII and UTF-8 */
        if (mt < 0) goto done;
        char *p = NULL;
        if (H5Aread(a, mt, &p) >= 0 && p) {
            out = xstrdup(p);
            H5free_memory(p);
        }
    } else if (vl == 0) {
        size_t sz = H5Tget_size(t);
        mt = H5Tcopy(t);
        if (mt < 0 || H5Tset_size(mt, sz + 1) < 0 || H5Tset_strpad(mt, H5T_STR_NULLTERM) < 0) goto done;
        out = calloc(sz + 2, 1);
        if (out && H5Aread(a, mt, out) < 0) { free(out); out = NULL; }
    }
done:
    if (mt >= 0) H5Tclose(mt);
    if (s >= 0) H5Sclose(s);
    if (t >= 0) H5Tclose(t);
    H5Aclose(a);
    return out;
}

/* Print s with tabs and newlines replaced by spaces (keeps lines and TSV columns intact). */
/* The scalar string dataset d of type t (fixed-length or variable), malloc'd; NULL on failure */
static char *get_dset_str(hid_t d, hid_t t)
{
    char *out = NULL;
    hid_t mt = H5Tcopy(t); /* same character set: HDF5 does not convert between ASCII and UTF-8 */
    if (mt < 0) return NULL;
    htri_t vl = H5Tis_variable_str(t);
    if (vl > 0) {
        char *p = NULL;
        if (H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) >= 0 && p) {
            out = xstrdup(p);
            H5free_memory(p);
        }
    } else if (vl == 0) {
        size_t sz = H5Tget_size(t);
        if (H5Tset_size(mt, sz + 1) >= 0 && H5Tset_strpad(mt, H5T_STR_NULLTERM) >= 0) {
            out = calloc(sz + 2, 1);
            if (out && H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) { free(out); out = NULL; }
        }
    }
    H5Tclose(mt);
    return out;
}

static void put_clean(FILE *out, const char *s, const char *dflt)
{
    if (!s || !*s) s = dflt;
    for (; *s; s++) fputc((*s == '\t' || *s == '\n' || *s == '\r') ? ' ' : *s, out);
}

struct names { char **v; size_t n, cap; int oom; };

static herr_t names_cb(hid_t g, const char *name, const H5L_info_t *info, void *data)
{
    struct names *nm = data;
    if (info->type != H5L_TYPE_HARD) return 0;
    if (nm->n == nm->cap) {
        size_t cap = nm->cap ? 2 * nm->cap : 16;
        char **v = realloc(nm->v, cap * sizeof *v);
        if (!v) { nm->oom = 1; return 1; }
        nm->v = v;
        nm->cap = cap;
    }
    nm->v[nm->n] = xstrdup(name);
    if (!nm->v[nm->n]) { nm->oom = 1; return 1; }
    nm->n++;
    return 0;
}

static void names_free(struct names *nm)
{
    for (size_t i = 0; i < nm->n; i++) free(nm->v[i]);
    free(nm->v);
    nm->v = NULL;
    nm->n = nm->cap = 0;
}

/* Link names of group g in creation order if the group has an index for it, else name order. */
static int list_links(hid_t g, struct names *nm)
{
    H5_index_t idx = H5_INDEX_NAME;
    hid_t cp = H5Gget_create_plist(g);
    unsigned flags = 0;
    if (cp >= 0) {
        if (H5Pget_link_creation_order(cp, &flags) >= 0 && (flags & H5P_CRT_ORDER_INDEXED))
            idx = H5_INDEX_CRT_ORDER;
        H5Pclose(cp);
    }
    hsize_t pos = 0;
    herr_t r = H5Literate(g, idx, H5_ITER_INC, &pos, names_cb, nm);
    if (r < 0 && idx == H5_INDEX_CRT_ORDER && !nm->oom) {
        names_free(nm);
        pos = 0;
        r = H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, &pos, names_cb, nm);
    }
    return (r < 0 || nm->oom) ? -1 : 0;
}

/* Open group `group` of f; message naming file and group on failure. */
static hid_t open_group(hid_t f, const char *file, const char *group, char *err, size_t errlen)
{
    const char *g = rel(group);
    const char *gname = *g ? g : "/";
    htri_t ex = *g ? H5Lexists(f, g, H5P_DEFAULT) : 1;
    if (ex <= 0) {
        /* H5Lexists fails when an intermediate group is missing: same answer. */
        seterr(err, errlen, "'%s': no group '%s'", file, gname);
        return -1;
    }
    hid_t o = H5Oopen(f, *g ? g : "/", H5P_DEFAULT);
    if (o < 0) {
        struct h5msg m;
        seterr(err, errlen, "'%s': cannot open '%s': %s", file, gname, h5_reason(&m));
        return -1;
    }
    if (H5Iget_type(o) != H5I_GROUP) {
        seterr(err, errlen, "'%s': '%s' is not a group", file, gname);
        H5Oclose(o);
        return -1;
    }
    return o;
}

struct col { char *name; char *units; double *v; hsize_t n; };

/* A series of n values that cannot be in the file is damage, not a request for memory (found by
 * make fuzz-h5: a flipped bit in a dataspace asked for 2^51 values, and past 2^61 the byte count
 * wraps to a small buffer that H5Dread would overrun). A contiguous or compact dataset keeps its
 * values in the file, so n values of their size cannot exceed the file's size; no layout may
 * exceed what one allocation can address. */
static int series_fits(hid_t d, hid_t t, hsize_t n, const char *file)
{
    if (n > (hsize_t)(SIZE_MAX / sizeof(double))) return 0;
    struct stat st;
    size_t es = H5Tget_size(t);
    hid_t p = H5Dget_create_plist(d);
    H5D_layout_t lay = p >= 0 ? H5Pget_layout(p) : H5D_LAYOUT_ERROR;
    if (p >= 0) H5Pclose(p);
    if ((lay == H5D_CONTIGUOUS || lay == H5D_COMPACT) && es > 0 && stat(file, &st) == 0 && n > (hsize_t)st.st_size / es) return 0;
    return 1;
}

int sd_h5_export_group(const char *file, const char *group, FILE *out, char *err, size_t errlen)
{
    if (!out) { seterr(err, errlen, "no output stream"); return -1; }
    hid_t f = open_ro(file, err, errlen);
    if (f < 0) return -1;
    const char *gname = *rel(group) ? rel(group) : "/";
    int rc = -1;
    struct names nm = {0};
    struct col *cols = NULL;
    size_t nc = 0;
    char *version = NULL, *scene = NULL;
    hid_t g = open_group(f, file, group, err, errlen);
    if (g < 0) goto done;
    if (list_links(g, &nm) != 0) {
        seterr(err, errlen, "'%s': cannot list group '%s'", file, gname);
        goto done;
    }
    cols = calloc(nm.n ? nm.n : 1, sizeof *cols);
    if (!cols) { seterr(err, errlen, "out of memory"); goto done; }
    for (size_t i = 0; i < nm.n; i++) {
        hid_t d = H5Oopen(g, nm.v[i], H5P_DEFAULT);
        if (d < 0) {
            struct h5msg m;
            seterr(err, errlen, "'%s': cannot open '%s/%s': %s", file, gname, nm.v[i], h5_reason(&m));
            goto done;
        }
        if (H5Iget_type(d) != H5I_DATASET) { H5Oclose(d); continue; }
        hid_t s = H5Dget_space(d), t = H5Dget_type(d);
        int ok = s >= 0 && t >= 0 && H5Sget_simple_extent_ndims(s) == 1 &&
                 (H5Tget_class(t) == H5T_FLOAT || H5Tget_class(t) == H5T_INTEGER);
        hsize_t n = 0;
        if (ok) H5Sget_simple_extent_dims(s, &n, NULL);
        int fits = !ok || series_fits(d, t, n, file);
        if (s >= 0) H5Sclose(s);
        if (t >= 0) H5Tclose(t);
        if (!ok) { H5Dclose(d); continue; } /* 2-D arrays, scalars, strings: not columns */
        if (!fits) {
            seterr(err, errlen, "'%s': '%s/%s' claims %llu values, more than the file holds: the file is damaged", file, gname,
                   nm.v[i], (unsigned long long)n);
            H5Dclose(d);
            goto done;
        }
        struct col *c = &cols[nc++];
        c->n = n;
        c->name = xstrdup(nm.v[i]);
        c->units = get_attr_str(d, "units");
        c->v = malloc((n ? n : 1) * sizeof *c->v);
        if (!c->name || !c->v) { H5Dclose(d); seterr(err, errlen, "out of memory"); goto done; }
        if (n && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c->v) < 0) {
            struct h5msg m;
            seterr(err, errlen, "'%s': cannot read '%s/%s': %s", file, gname, c->name, h5_reason(&m));
            H5Dclose(d);
            goto done;
        }
        H5Dclose(d);
        if (cols[0].n != c->n) {
            seterr(err, errlen, "'%s': series in group '%s' differ in length: '%s' has %llu, '%s' has %llu", file,
                   gname, cols[0].name, (unsigned long long)cols[0].n, c->name, (unsigned long long)c->n);
            goto done;
        }
    }
    if (nc == 0) {
        seterr(err, errlen, "'%s': group '%s' has no 1-D series", file, gname);
        goto done;
    }
    hid_t root = H5Oopen(f, "/", H5P_DEFAULT);
    if (root >= 0) {
        version = get_attr_str(root, "version");
        scene = get_attr_str(root, "scene_path");
        H5Oclose(root);
    }
    fprintf(out, "# file: %s  version: ", file);
    put_clean(out, version, "-");
    fputs("  scene: ", out);
    put_clean(out, scene, "-");
    fputs("\n#", out);
    for (size_t j = 0; j < nc; j++) {
        fprintf(out, " %s[", cols[j].name);
        for (const char *u = cols[j].units ? cols[j].units : ""; *u; u++)
            fputc((*u == ' ' || *u == '\t' || *u == '\n') ? '_' : *u, out);
        fputc(']', out);
    }
    fputc('\n', out);
    for (hsize_t i = 0; i < cols[0].n; i++) {
        for (size_t j = 0; j < nc; j++) fprintf(out, j ? "\t%.12g" : "%.12g", cols[j].v[i]);
        fputc('\n', out);
    }
    if (fflush(out) != 0 || ferror(out)) {
        seterr(err, errlen, "write error exporting '%s' group '%s': %s", file, gname, strerror(errno));
        goto done;
    }
    rc = 0;
done:
    if (cols)
        for (size_t j = 0; j < nc; j++) {
            free(cols[j].name);
            free(cols[j].units);
            free(cols[j].v);
        }
    free(cols);
    free(version);
    free(scene);
    names_free(&nm);
    if (g >= 0) H5Oclose(g);
    H5Fclose(f);
    return rc;
}

int sd_h5_export_results(const char *file, FILE *out, char *err, size_t errlen)
{
    if (!out) { seterr(err, errlen, "no output stream"); return -1; }
    hid_t f = open_ro(file, err, errlen);
    if (f < 0) return -1;
    int rc = -1;
    struct names nm = {0};
    hid_t g = open_group(f, file, "results", err, errlen);
    if (g < 0) goto done;
    if (list_links(g, &nm) != 0) {
        seterr(err, errlen, "'%s': cannot list group 'results'", file);
        goto done;
    }
    for (size_t i = 0; i < nm.n; i++) {
        hid_t d = H5Oopen(g, nm.v[i], H5P_DEFAULT);
        if (d < 0) {
            struct h5msg m;
            seterr(err, errlen, "'%s': cannot open 'results/%s': %s", file, nm.v[i], h5_reason(&m));
            goto done;
        }
        if (H5Iget_type(d) != H5I_DATASET) { H5Oclose(d); continue; }
        hid_t s = H5Dget_space(d), t = H5Dget_type(d);
        const int one = s >= 0 && t >= 0 && H5Sget_simple_extent_npoints(s) == 1;
        const int num = one && (H5Tget_class(t) == H5T_FLOAT || H5Tget_class(t) == H5T_INTEGER);
        const int str = one && H5Tget_class(t) == H5T_STRING;
        if (s >= 0) H5Sclose(s);
        double v = 0;
        char *sv = NULL;
        if (str) sv = get_dset_str(d, t);
        if (t >= 0) H5Tclose(t);
        if (str && !sv) {
            seterr(err, errlen, "'%s': cannot read 'results/%s' as a string", file, nm.v[i]);
            H5Dclose(d);
            goto done;
        }
        if (!num && !str) { H5Dclose(d); continue; }
        if (num && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) < 0) {
            struct h5msg m;
            seterr(err, errlen, "'%s': cannot read 'results/%s': %s", file, nm.v[i], h5_reason(&m));
            H5Dclose(d);
            goto done;
        }
        char *units = get_attr_str(d, "units");
        char *desc = get_attr_str(d, "description");
        H5Dclose(d);
        put_clean(out, nm.v[i], "");
        if (sv) {
            fputc('\t', out);
            put_clean(out, sv, "");
            fputc('\t', out);
            free(sv);
        } else {
            fprintf(out, "\t%.10g\t", v);
        }
        put_clean(out, units, "");
        fputc('\t', out);
        put_clean(out, desc, "");
        fputc('\n', out);
        free(units);
        free(desc);
    }
    if (fflush(out) != 0 || ferror(out)) {
        seterr(err, errlen, "write error exporting results of '%s': %s", file, strerror(errno));
        goto done;
    }
    rc = 0;
done:
    names_free(&nm);
    if (g >= 0) H5Oclose(g);
    H5Fclose(f);
    return rc;
}

int sd_columns_reserve(double **col, int ncol, int n, int *cap, int first)
{
    if (n < *cap) return 0;
    int nc = *cap ? 2 * *cap : first;
    for (int k = 0; k < ncol; k++) {
        double *q = realloc(col[k], sizeof(double) * (size_t)nc);
        if (!q) return 1;
        col[k] = q;
    }
    *cap = nc;
    return 0;
}
