/* buildinfo: what an output depends on besides the scene and the code: the versions of the
 * libraries that compute and write it, the compiler and its flags, the CPU. Each entry is a root
 * attribute of every output (sd_build_write) and a line of `snapdisk --version`. */
#ifndef SD_BUILDINFO_H
#define SD_BUILDINFO_H

#include "io.h"

typedef struct {
    const char *name;  /* the root attribute's name, e.g. "gsl_version" */
    const char *value; /* never NULL nor empty: "unknown" where the fact cannot be read */
} sd_build_item;

/* The entries, in a fixed order: openblas_version, openblas_config, gsl_version, hdf5_version,
 * libconfig_version, compiler, cflags, cpu_model. Returns their number; *items stays valid for the
 * process (the strings are read once). */
int sd_build_info(const sd_build_item **items);
/* Every entry as a string attribute of the root of h. 0 on success. */
int sd_build_write(sd_h5 *h);
/* Every entry as a line "  NAME  VALUE" on f. */
void sd_build_print(FILE *f);

#endif
