/* buildinfo: see buildinfo.h. */
#include "buildinfo.h"

#include <gsl/gsl_version.h>
#include <hdf5.h>
#include <libconfig.h>
#include <stdio.h>
#include <string.h>

extern char *openblas_get_config(void); /* OpenBLAS (we link -lopenblas) */

/* SD_CFLAGS: the compiler flags of the build, a string literal from src/build.mk */
#ifndef SD_CFLAGS
#define SD_CFLAGS "unknown"
#endif

#if defined(__clang__) || !defined(__GNUC__)
#define SD_COMPILER __VERSION__ /* clang's reads "Debian Clang 14.0.6" */
#else
#define SD_COMPILER "gcc " __VERSION__
#endif

enum { N_ITEMS = 8 };
static sd_build_item items[N_ITEMS];
static char openblas_version[64], openblas_config[256], hdf5_version[64], libconfig_version[32], cpu_model[160];

static void set(char *dst, size_t n, const char *src)
{
    snprintf(dst, n, "%s", src && *src ? src : "unknown");
}

/* The first "model name" of /proc/cpuinfo, blanks trimmed; "unknown" without one. */
static void read_cpu_model(char *dst, size_t n)
{
    set(dst, n, NULL);
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f) return;
    char line[512];
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "model name", 10)) continue;
        char *v = strchr(line, ':');
        if (!v) continue;
        v++;
        while (*v == ' ' || *v == '\t') v++;
        size_t len = strlen(v);
        while (len && (v[len - 1] == '\n' || v[len - 1] == ' ' || v[len - 1] == '\t')) v[--len] = 0;
        set(dst, n, v);
        break;
    }
    fclose(f);
}

int sd_build_info(const sd_build_item **out)
{
    if (!items[0].name) {
        const char *cfg = openblas_get_config();
        set(openblas_config, sizeof openblas_config, cfg);
        /* the configuration reads "OpenBLAS 0.3.21 DYNAMIC_ARCH ...": its second word */
        char ver[64] = "";
        if (cfg && sscanf(cfg, "OpenBLAS %63s", ver) != 1) ver[0] = 0;
        set(openblas_version, sizeof openblas_version, ver);
        unsigned maj = 0, min = 0, rel = 0;
        if (H5get_libversion(&maj, &min, &rel) >= 0)
            snprintf(hdf5_version, sizeof hdf5_version, "%u.%u.%u%s", maj, min, rel,
#ifdef H5_HAVE_PARALLEL
                     " (parallel)"
#else
                     ""
#endif
            );
        else
            set(hdf5_version, sizeof hdf5_version, NULL);
        /* libconfig has no run-time version: the header's */
        snprintf(libconfig_version, sizeof libconfig_version, "%d.%d.%d", LIBCONFIG_VER_MAJOR, LIBCONFIG_VER_MINOR, LIBCONFIG_VER_REVISION);
        read_cpu_model(cpu_model, sizeof cpu_model);
        const sd_build_item all[N_ITEMS] = {
            {"openblas_version", openblas_version},
            {"openblas_config", openblas_config},
            {"gsl_version", gsl_version && *gsl_version ? gsl_version : "unknown"},
            {"hdf5_version", hdf5_version},
            {"libconfig_version", libconfig_version},
            {"compiler", *SD_COMPILER ? SD_COMPILER : "unknown"},
            {"cflags", *SD_CFLAGS ? SD_CFLAGS : "unknown"},
            {"cpu_model", cpu_model},
        };
        memcpy(items, all, sizeof all);
    }
    *out = items;
    return N_ITEMS;
}

int sd_build_write(sd_h5 *h)
{
    const sd_build_item *it;
    int n = sd_build_info(&it);
    for (int i = 0; i < n; i++)
        if (sd_h5_attr_str(h, "/", it[i].name, it[i].value)) return 1;
    return 0;
}

void sd_build_print(FILE *f)
{
    const sd_build_item *it;
    int n = sd_build_info(&it);
    for (int i = 0; i < n; i++) fprintf(f, "  %-18s %s\n", it[i].name, it[i].value);
}
