/* snapdisk: the command. `snapdisk --help` says what it does. */
#include <errno.h>
#include <getopt.h>
#include <gsl/gsl_errno.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include "blaskernel.h"
#include "buildinfo.h"
#include "checkpoint.h"
#include "io.h"
#include "progress.h"
#include "readguard.h"
#include "scene.h"
#include "tasks.h"

extern void openblas_set_num_threads(int); /* OpenBLAS (we link -lopenblas) */

#ifndef SD_VERSION
#define SD_VERSION "unknown"
#endif

/* An interrupted run (Ctrl-C, make killed) removes its half-written OUT.h5.tmp: nothing is left
 * that could be mistaken for data. The path is prepared before the handler is installed. */
static char tmp_path[4096];

static void on_signal(int sig)
{
    if (tmp_path[0]) unlink(tmp_path);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void usage(FILE *f)
{
    fprintf(f,
            "snapdisk %s: snapping elastic disks (Wischnewski & Kierfeld), simulated from first principles.\n"
            "\n"
            "usage:\n"
            "  snapdisk run SCENE.cfg -o OUT.h5 [--quality Q] [--set KEY=VALUE]... [--threads N] [--quiet]\n"
            "      simulate the scene; the HDF5 file appears only when the run succeeds or ends with a\n"
            "      recorded outcome (results/outcome)\n"
            "  snapdisk export FILE.h5 GROUP     the 1-D series of GROUP as text columns (gnuplot)\n"
            "  snapdisk render FILE.h5 -o OUT.png [--group G --point K --beads A ...]  the mesh in 3D, off-screen (OSMesa); render --help\n"
            "  snapdisk xdmf FILE.h5 [-o OUT.xmf]   an XDMF descriptor beside FILE.h5, so ParaView opens its meshes and time series\n"
            "  snapdisk results FILE.h5          the derived numbers (/results) as TSV\n"
            "  snapdisk keys                     every scene key: type, default, range, unit, meaning\n"
            "  snapdisk --help | --version\n"
            "\n"
            "options of run:\n"
            "  -o, --output FILE   output HDF5 file (required)\n"
            "  -q, --quality Q     paper (default: the paper's parameters), draft (coarse, fast),\n"
            "                      fine or test: applies the scene's override group of that name\n"
            "  -s, --set KEY=VALUE override one scene key after the quality level, e.g.\n"
            "                      --set relax.delta_max=3e-4 (validated like the file; recorded in the output)\n"
            "  -t, --threads N     OpenMP threads (default: OMP_NUM_THREADS or all cores)\n"
            "      --resume        continue a killed run from its checkpoints OUT.h5.ckpt* (sweep, critical,\n"
            "                      flow, swim; same scene, quality, overrides and version; the result is\n"
            "                      the uninterrupted run's); without a checkpoint the run starts afresh\n"
            "      --checkpoint-every S  checkpoints every S seconds (default 60; 0: after every step)\n"
            "      --quiet         no progress on stderr\n"
            "\n"
            "Units: lengths in R_out, energies in k_out R_out^2. Exit status 0 on success (results/outcome\n"
            "= ok), 1 on a simulation or I/O error (no output), 2 on bad usage or a bad scene file, 3 when\n"
            "the run ended early with its outcome recorded in the output (results/outcome = mesh_folded:\n"
            "a snap's mesh folded over; the output holds the scene and results/outcome_message).\n",
            SD_VERSION);
}

static char **main_argv; /* (for a re-execution: sd_threads_choose) */

static int cmd_run(int argc, char **argv)
{
    static const struct option opts[] = {{"output", required_argument, 0, 'o'}, {"quality", required_argument, 0, 'q'},
                                         {"threads", required_argument, 0, 't'}, {"quiet", no_argument, 0, 'Q'},
                                         {"help", no_argument, 0, 'h'}, {"set", required_argument, 0, 's'},
                                         {"resume", no_argument, 0, 'R'}, {"checkpoint-every", required_argument, 0, 'C'}, {0, 0, 0, 0}};
    const char *sets[64];
    int nsets = 0;
    const char *out = NULL, *quality = "paper";
    int nthreads = omp_get_max_threads(), quiet = 0, resume = 0, c;
    double ck_every = 60.0;
    optind = 1;
    while ((c = getopt_long(argc, argv, "o:q:t:hs:", opts, NULL)) != -1) {
        switch (c) {
        case 's':
            if (nsets == 64) { fprintf(stderr, "snapdisk run: at most 64 --set options\n"); return 2; }
            sets[nsets++] = optarg;
            break;
        case 'o': out = optarg; break;
        case 'q': quality = optarg; break;
        case 't': {
            char *end;
            long v = strtol(optarg, &end, 10);
            if (*end || v < 1 || v > 256) { fprintf(stderr, "snapdisk run: --threads needs an integer in [1, 256], got '%s'\n", optarg); return 2; }
            nthreads = (int)v;
            break;
        }
        case 'Q': quiet = 1; break;
        case 'R': resume = 1; break;
        case 'C': {
            char *end;
            ck_every = strtod(optarg, &end);
            if (*end || !(ck_every >= 0 && ck_every <= 1e7)) { fprintf(stderr, "snapdisk run: --checkpoint-every needs seconds in [0, 1e7], got '%s'\n", optarg); return 2; }
            break;
        }
        case 'h': usage(stdout); return 0;
        default: fprintf(stderr, "snapdisk run: see 'snapdisk --help'\n"); return 2;
        }
    }
    if (optind != argc - 1) { fprintf(stderr, "snapdisk run: need exactly one scene file (see 'snapdisk --help')\n"); return 2; }
    if (!out) { fprintf(stderr, "snapdisk run: missing -o OUT.h5\n"); return 2; }
    const char *path = argv[optind];
    char err[512] = "";
    sd_scene *s;
    if (sd_scene_load_set(&s, path, quality, sets, nsets, err, sizeof err)) { fprintf(stderr, "snapdisk: %s\n", err); return 2; }
    /* the snaps of a continuation at n_B >= 85 (3 nv + 3 >= 2048 unknowns, nv ~ 0.096 n_B^2) run on
     * OpenBLAS's threads (swim.c): OpenMP's threads then wait passively (blaskernel.h) */
    sd_threads_choose(main_argv, s->p.task == SD_TASK_SWIM && s->p.integrator == SD_SWIM_CONTINUATION && s->p.n_B >= 85 && nthreads > 1);
    snprintf(tmp_path, sizeof tmp_path, "%s.tmp", out);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGHUP, on_signal);
    sd_h5 *h = sd_h5_create(out, err, sizeof err);
    if (!h) { fprintf(stderr, "snapdisk: %s\n", err); sd_scene_free(s); return 1; }
    sd_progress pr;
    sd_progress_init(&pr, quiet);
    sd_progress_label(&pr, out);
    omp_set_num_threads(nthreads); /* the Hessian's stars and the pair sums share these threads */
    /* OpenBLAS's own threads: our parallel work is in the OpenMP regions; the LAPACK calls between them
     * (banded and dense factorisations of ~10^3 unknowns) gain little from a second thread, and its
     * spin-waiting took 14 s of system time in a 36 s fig-10 run (30 s wall with one BLAS thread) */
    openblas_set_num_threads(1);
    sd_ckpt_setup(s, out, resume, ck_every);
    /* (beads9 and the swim task's dynamic, brownian and kramers protocols write no checkpoints; --resume,
     * which the Makefile passes to every run, simply runs them) */
    double t0 = sd_wall_time();
    int rc = sd_scene_write_h5(s, h, "/");
    sd_status outcome = SD_ERROR;
    if (rc) snprintf(err, sizeof err, "%s", sd_h5_error(h));
    if (!rc) {
        switch (s->p.task) {
        case SD_TASK_SWEEP: rc = sd_task_sweep(s, h, &pr, nthreads, err, sizeof err); break;
        case SD_TASK_CRITICAL: rc = sd_task_critical(s, h, &pr, nthreads, err, sizeof err); break;
        case SD_TASK_SWIM: rc = sd_task_swim(s, h, &pr, nthreads, err, sizeof err); break;
        case SD_TASK_BEADS9: rc = sd_task_beads9(s, h, &pr, nthreads, err, sizeof err); break;
        case SD_TASK_FLOW: rc = sd_task_flow(s, h, &pr, nthreads, err, sizeof err); break;
        }
        outcome = (sd_status)rc;
        /* an outcome that is a reading (sd_outcome_recorded) is written like a result */
        if (sd_outcome_recorded(outcome)) {
            rc = sd_run_outcome(h, outcome, err);
            if (rc) snprintf(err, sizeof err, "%s", sd_h5_error(h));
        }
    }
    if (!rc) {
        time_t now = time(NULL);
        char date[64];
        strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
        rc = sd_h5_attr_str(h, "/", "version", SD_VERSION) || sd_h5_attr_int(h, "/", "seed", s->p.seed) ||
             sd_h5_attr_int(h, "/", "threads", nthreads) || sd_h5_attr_double(h, "/", "wall_time_s", sd_wall_time() - t0) ||
             sd_h5_attr_str(h, "/", "created", date) || sd_h5_attr_str(h, "/", "program", "snapdisk") ||
             sd_h5_attr_str(h, "/", "blas_core", sd_blas_core()) || sd_h5_attr_str(h, "/", "blas_core_source", sd_blas_core_source()) ||
             sd_build_write(h);
        if (rc) snprintf(err, sizeof err, "%s", sd_h5_error(h));
    }
    if (rc) {
        sd_h5_abort(h);
        fprintf(stderr, "snapdisk: %s: %s (no output written)\n", path, err);
        sd_scene_free(s);
        return 1;
    }
    char why[512];
    snprintf(why, sizeof why, "%s", err);
    if (sd_h5_commit(h, err, sizeof err)) { fprintf(stderr, "snapdisk: %s\n", err); sd_scene_free(s); return 1; }
    sd_ckpt_clear();
    sd_progress_end(&pr);
    sd_scene_free(s);
    if (outcome != SD_OK) {
        fprintf(stderr, "snapdisk: %s: %s (outcome %s recorded in %s)\n", path, why, sd_status_name(outcome), out);
        return 3;
    }
    return 0;
}

int sd_cmd_render(int argc, char **argv); /* render_cmd.c */
int sd_cmd_xdmf(int argc, char **argv);   /* xdmf_cmd.c */

int main(int argc, char **argv)
{
    main_argv = argv;
    sd_blas_choose(argv);        /* OpenBLAS's kernels for a CPU it does not know (blaskernel.h) */
    gsl_set_error_handler_off(); /* GSL reports through return codes; we never abort on them */
    if (argc < 2) { usage(stderr); return 2; }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) { usage(stdout); return 0; }
    if (!strcmp(cmd, "--version")) {
        printf("snapdisk %s (OpenBLAS kernels: %s, chosen by %s)\n", SD_VERSION, sd_blas_core(), sd_blas_core_source());
        sd_build_print(stdout); /* the build and the machine, as every output's root attributes */
        return fflush(stdout) ? 1 : 0;
    }
    if (!strcmp(cmd, "run")) return cmd_run(argc - 1, argv + 1);
    if (!strcmp(cmd, "keys")) { sd_scene_print_keys(stdout); return 0; }
    /* the read-only commands: a crash of libhdf5 on a damaged file becomes a message and exit 1
     * (readguard.h); `run` keeps the default handlers */
    sd_readguard_enable();
    if (!strcmp(cmd, "render")) return sd_cmd_render(argc - 1, argv + 1);
    if (!strcmp(cmd, "xdmf")) return sd_cmd_xdmf(argc - 1, argv + 1);
    char err[512] = "";
    if (!strcmp(cmd, "export")) {
        if (argc != 4) { fprintf(stderr, "usage: snapdisk export FILE.h5 GROUP\n"); return 2; }
        sd_readguard_begin(argv[2]);
        int rc = sd_h5_export_group(argv[2], argv[3], stdout, err, sizeof err);
        sd_readguard_end();
        if (rc) { fprintf(stderr, "snapdisk: %s\n", err); return 1; }
        return fflush(stdout) ? 1 : 0;
    }
    if (!strcmp(cmd, "results")) {
        if (argc != 3) { fprintf(stderr, "usage: snapdisk results FILE.h5\n"); return 2; }
        sd_readguard_begin(argv[2]);
        int rc = sd_h5_export_results(argv[2], stdout, err, sizeof err);
        sd_readguard_end();
        if (rc) { fprintf(stderr, "snapdisk: %s\n", err); return 1; }
        return fflush(stdout) ? 1 : 0;
    }
    fprintf(stderr, "snapdisk: unknown command '%s' (see 'snapdisk --help')\n", cmd);
    return 2;
}
