/* libFuzzer target for the readers of snapdisk's HDF5 outputs (make fuzz-h5; clang
 * -fsanitize=fuzzer,address,undefined): what a physicist runs on a file someone sent them.
 *
 * Each input is written to a file and given to `snapdisk export` (one of the groups the tasks
 * write, or one that is not there), `snapdisk results` and `snapdisk xdmf`, in-process. A reader must
 * return (no crash, no hang, no leak: the sanitizers see to that) and, when it refuses, say why:
 * a refusal with an empty message aborts, which libFuzzer reports as a crash. The seeds are small
 * outputs of every task kind (make fuzz-h5 makes them). The HDF5 library itself is not
 * instrumented: a crash inside it is a finding about the library, reported with its stack;
 * tests/fuzz/triage.py tells those from ours. The library's are kept in tests/fuzz/h5-findings/,
 * which make test replays through the commands; ours are fixed and their inputs kept in
 * tests/fuzz/regress-h5/, which tests/unit/test_h5damaged.c replays in-process as this target does. */
#include "../../src/io/io.h"

#include <hdf5.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int sd_cmd_xdmf(int argc, char **argv);

static char dir[64], h5[96], xmf[96];
static FILE *sink;

static void cleanup(void)
{
    unlink(h5);
    unlink(xmf);
    rmdir(dir);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!dir[0]) {
        /* in memory when the machine has a tmpfs at /dev/shm: one file written and removed per
         * execution */
        snprintf(dir, sizeof dir, "/dev/shm/sd_fuzz_h5_XXXXXX");
        if (!mkdtemp(dir)) {
            snprintf(dir, sizeof dir, "/tmp/sd_fuzz_h5_XXXXXX");
            if (!mkdtemp(dir)) abort();
        }
        snprintf(h5, sizeof h5, "%s/in.h5", dir);
        snprintf(xmf, sizeof xmf, "%s/in.xmf", dir);
        sink = fopen("/dev/null", "w");
        /* HDF5's own free lists without limits: every H5Fopen allocates a metadata cache of
         * about 1 MB, which with the default limits went back to malloc at every H5Fclose and
         * under ASan came back as freshly mapped pages (most of an execution's time). Kept on the
         * library's list, it is reused. The library is not instrumented, so ASan loses nothing. */
        H5set_free_list_limits(-1, -1, -1, -1, -1, -1);
        atexit(cleanup);
    }
    FILE *f = fopen(h5, "wb");
    if (!f) return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    static const char *const groups[] = {"sweep_e_up", "sweep_h_down", "critical", "swim", "cycles", "beads9", "flow_disk_12",
                                         "farfield_bead9_23", "zeros_disk_31", "snaps_cycle1", "mesh", "results", "no_such_group"};
    /* One group per execution, chosen by the input's length (mutations that insert or erase bytes
     * move it through all of them): opening the file is most of an execution's cost, and every
     * group read through a damaged file shares the open, the link lookup and the dataspace checks. */
    char err[1024];
    err[0] = 0;
    if (sd_h5_export_group(h5, groups[size % (sizeof groups / sizeof groups[0])], sink, err, sizeof err) && !err[0]) abort();
    err[0] = 0;
    if (sd_h5_export_results(h5, sink, err, sizeof err) && !err[0]) abort();
    char *argv[] = {"xdmf", h5, "-o", xmf, NULL};
    sd_cmd_xdmf(4, argv);
    unlink(xmf);
    return 0;
}
