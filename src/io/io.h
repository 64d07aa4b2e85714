/* io: HDF5 output with provenance, and text export for gnuplot.
 *
 * A file is written to "<path>.tmp" and renamed to <path> only by sd_h5_commit, so an
 * interrupted or failed run never leaves a file that Make would take for done.
 * Every series is a dataset with the attributes "units" and "description".
 * Paths are HDF5 paths relative to the root ("sweep_up/alpha"); missing parent
 * groups are created. All functions return 0 on success, non-zero on failure
 * with a message in the handle's error buffer (sd_h5_error).
 */
#ifndef SD_IO_H
#define SD_IO_H

#include <stddef.h>
#include <stdio.h>

typedef struct sd_h5 sd_h5;

/* Create <path>.tmp for writing. NULL on failure with a message in err. */
sd_h5 *sd_h5_create(const char *path, char *err, size_t errlen);
/* 1-D double series of n values. */
int sd_h5_series(sd_h5 *h, const char *dset, const double *v, size_t n, const char *units, const char *desc);
/* 2-D double array, row-major rows x cols. */
int sd_h5_array2(sd_h5 *h, const char *dset, const double *v, size_t rows, size_t cols, const char *units, const char *desc);
/* 2-D int array, row-major rows x cols (mesh topology). */
int sd_h5_iarray2(sd_h5 *h, const char *dset, const int *v, size_t rows, size_t cols, const char *desc);
/* Attributes on an object (group or dataset path; "/" or "" for the root). Creates a missing group. */
int sd_h5_attr_str(sd_h5 *h, const char *obj, const char *name, const char *val);
int sd_h5_attr_double(sd_h5 *h, const char *obj, const char *name, double val);
int sd_h5_attr_int(sd_h5 *h, const char *obj, const char *name, long val);
/* A derived number: stored as scalar dataset /results/<name> with attributes units, description;
 * the results group keeps creation order, so the TSV export lists them as written. */
int sd_h5_result(sd_h5 *h, const char *name, double value, const char *units, const char *desc);
/* A derived word or message: a scalar string dataset /results/<name> (units "", description desc),
 * e.g. the run's outcome. */
int sd_h5_result_str(sd_h5 *h, const char *name, const char *value, const char *desc);
/* Close and rename <path>.tmp -> <path>. Frees h whatever the outcome. */
int sd_h5_commit(sd_h5 *h, char *err, size_t errlen);
/* Close and delete <path>.tmp. Frees h. */
void sd_h5_abort(sd_h5 *h);
const char *sd_h5_error(const sd_h5 *h);

/* Text export: every 1-D dataset of `group` in `file` as whitespace-separated columns
 * (all 1-D series of the group must have equal length, else an error), preceded by a header "# col1[units] col2[units] ..." and a line with the file's
 * version and scene path. Returns 0 on success, message in err otherwise. */
int sd_h5_export_group(const char *file, const char *group, FILE *out, char *err, size_t errlen);
/* The /results group as TSV: name<TAB>value<TAB>unit<TAB>description, one per line, in
 * creation order, %.10g for a number's value, a string's as it is (tabs and newlines as spaces). */
int sd_h5_export_results(const char *file, FILE *out, char *err, size_t errlen);

/* Room for row n in ncol growable columns of doubles (col[k], capacity *cap rows; doubled, starting
 * at first rows): the series a task writes when it does not know their length in advance. Returns 0,
 * or 1 on allocation failure (the columns stay valid). */
int sd_columns_reserve(double **col, int ncol, int n, int *cap, int first);

#endif
