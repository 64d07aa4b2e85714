# snapdisk: the reproduction pipeline.  `make help` lists the targets.
#
#   make all            set up, build, reproduce every figure built so far (QUALITY=paper)
#   make test           set up, build, run the unit tests and pipeline checks
#   make fig-5          one figure;   QUALITY=draft|paper picks the accuracy level
#
# Data flow: figures/fig-N/scene.cfg -> bin/snapdisk -> data/$(QUALITY)/fig-N.h5
#            -> data/$(QUALITY)/fig-N-*.dat (text export) -> figures/fig-N/plot.gp
#            -> figures/fig-N/$(QUALITY)/fig-N.{pdf,png}

QUALITY ?= paper
ifeq ($(filter $(QUALITY),draft paper),)
$(error QUALITY must be draft or paper, not '$(QUALITY)')
endif
# LAUNCH prefixes every simulation command (`snapdisk run`), e.g. on a Slurm cluster
#   make -j64 all LAUNCH='srun -n1 -c8'   (each run's threads follow OMP_NUM_THREADS)
LAUNCH ?=
# Every run continues from its checkpoints (OUT.h5.ckpt*, written every 60 s) when a killed make
# left some: a checkpoint of another scene, quality, --set or program version is refused and the
# run starts afresh. RESUME= runs everything from the start.
RESUME ?= --resume
# OpenMP threads sleep between parallel regions instead of spinning. Spinning costs nothing to a
# run alone, but with make -j running several (each with a thread per core) a spinning thread
# takes the core another run needs: two fig-10 draft runs at once took 5.4 s spinning, 3.4 s
# sleeping (either alone: 2.5 s, 2.3 s). Set OMP_WAIT_POLICY in the environment to override.
OMP_WAIT_POLICY ?= passive
export OMP_WAIT_POLICY

.DELETE_ON_ERROR:
.SUFFIXES:
# Data and figures are never deleted as intermediates (every rule there writes a .tmp and renames
# it, so nothing half-written can remain). Not `.SECONDARY:`, which made every file intermediate: a
# lost dataset, export or results table was then not rebuilt while the figure was newer.
.PRECIOUS: data/% figures/%

SHELL := bash
CC ?= cc
PKGS := gsl hdf5 libconfig arpack qhull_r osmesa libpng
# -fno-math-errno lets GCC vectorise sqrt (see PERFORMANCE.md); -ffp-contract=off keeps
# results independent of FMA contraction so outputs are reproducible across builds. -O3 against
# -O2: 13 % less CPU on fig 5's draft sweep and bitwise the same outputs (figs 5, 8, 10, 14 compared
# by h5diff: GCC reorders no floating-point sums without -ffast-math).
OPTFLAGS ?= -O3 -fno-math-errno -ffp-contract=off
CFLAGS_ALL = -std=c17 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Wno-unused-parameter $(OPTFLAGS) -fopenmp \
  $(shell pkg-config --cflags $(PKGS) 2>/dev/null) -DSD_VERSION='"$(VERSION)"' $(SANFLAGS)
LDLIBS_ALL = $(shell pkg-config --libs $(PKGS) 2>/dev/null | sed 's/-lgslcblas//') -llbfgs -lopenblas -llapack -lm -fopenmp $(SANFLAGS)
# SAN=1: AddressSanitizer + UndefinedBehaviorSanitizer. Its objects and programs live apart, in
# build/san/ (so a sanitized object never mixes with a normal one); `make test SAN=1` runs them.
ifeq ($(SAN),1)
SANFLAGS = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
O := build/san
BIN := build/san/bin
SAN_ENV := SD_SKIP_PAPER=1 SD_SKIP_MACHINE=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
O := build
BIN := bin
endif
# The version written into every output: the last commit that changed src/, and "-dirty" when src/
# has uncommitted changes (changes elsewhere, to a plot or the README, rebuild no data). A stamp
# file makes main.o follow it.
VERSION := $(or $(shell git log -1 --format=%h -- src 2>/dev/null),unknown)$(shell git diff --quiet HEAD -- src 2>/dev/null || echo -dirty)
VERSION_STAMP := build/.version
$(shell mkdir -p build && (echo '$(VERSION)' | cmp -s - $(VERSION_STAMP) || echo '$(VERSION)' > $(VERSION_STAMP)))

LIB_SRC := $(filter-out src/main.c,$(wildcard src/*.c))
LIB_OBJ := $(patsubst src/%.c,$(O)/%.o,$(LIB_SRC))
TEST_SRC := $(wildcard tests/test_*.c)
# bench.c is its own program
TEST_OBJ := $(patsubst tests/%.c,$(O)/tests/%.o,$(TEST_SRC))

FIGS := 1 2 3 4 5 6 7 8 9 10 11 12 13 14
# figures not in the paper: fig-release (the release scan of the swimming disk), fig-rate (the
# dynamic protocol against the swelling period), fig-thermal (thermal snapping: Kramers-Langer rates,
# first passages, the hydrogel disk's snap points)
EXTRA_FIGS := release rate thermal
DATA := data/$(QUALITY)
FIGDIR = figures/fig-$*/$(QUALITY)

.PHONY: all test test-targets golden test-clients test-thermal test-cluster help clean setup build bench tradeoff tradeoff-swim table-1 paper $(addprefix fig-,$(FIGS) $(EXTRA_FIGS))

# The text exports each figure's plot script reads (one per HDF5 group).
FIG5_GROUPS := sweep_e_up sweep_e_down sweep_h_down sweep_h_up
FIG6_GROUPS := critical
FIG8_GROUPS := sweep_e_up sweep_e_down
FIG10_GROUPS := swim cycles
FIG13_GROUPS := beads9
FIG14_GROUPS := $(foreach k,flow beads zeros farfield stream,$(foreach w,disk bead9,$(foreach p,12 23 31,$(k)_$(w)_$(p))))
# figs 5 and 8 by continuation (sweep.method = "continuation"): every branch, stable and unstable
# (fig 8 also the energy barriers), drawn over the kick sweep; results fig-N-cont-results.tsv by the
# pattern rule below
FIG5C_GROUPS := continuation
# fig 8's continuation (sweep.method = "continuation"): every branch, stable and unstable, and the
# energy barriers, drawn over the kick sweep
FIG8C_GROUPS := continuation barrier
# fig 8 against the attraction depth, by continuation: the band [fold, bifurcation point] and the
# largest barriers for each eps (the grid step only sets where the barriers are sampled: the points
# themselves are located exactly, so a coarser d_alpha serves)
# (from eps ~ 1.5e-6 on, on the draft mesh, the flat state's first instability is not the
# axisymmetric dome mode: its +-phi branches are alike and return towards the flat branch, and the
# dome branch is born at a later bifurcation, which the continuation does not locate)
# The scene's own eps (7.3e-7) is the row of fig 8's continuation (fig-8-cont.h5, at the scene's finer
# d_alpha: the same located points, the barriers sampled more densely; a run of its own at 0.002 gave
# the same alpha_c,f, fold and dome -> flat barrier in every digit and the flat -> dome barrier to 8e-9);
# FIG8_EPS are the others
FIG8_EPS := 1e-7 2e-7 4e-7 1e-6
FIG8_EPS_DALPHA := 0.002
# fig 8's kick-size table: alpha_c2,f moves with delta_max (pseudo-hysteresis), alpha_c,f and
# alpha_c3,f do not (genuine hysteresis). Its first row is the scene's own sweep (fig-8.h5, the
# scene's relax.delta_max = 1e-4); FIG8_DELTAS are the other kick sizes, each a sweep of its own
# (sweep.hessian = false: the same minimisations, point for point, without the stability analysis)
FIG8_DELTAS := 3e-4 1e-3

help:
	@echo "snapdisk pipeline targets (QUALITY=$(QUALITY); choose QUALITY=draft|paper):"
	@echo "  make all        set up the machine, build, and reproduce every figure (fig $(FIGS)) and table 1"
	@echo "  make test       set up, build, run unit tests and pipeline checks"
	@echo "  make test-clients  ParaView (pvbatch, xvfb) opens every draft XDMF descriptor and checks it against the HDF5 file"
	@echo "  make test-cluster  a one-node Slurm cluster in a temporary directory runs draft figures through srun; outputs h5diff'ed against local runs"
	@echo "  make fig-N      one figure: figures/fig-N/QUALITY/fig-N.pdf and .png"
	@echo "  make table-1    table 1 (gamma) from the fig-14 run: data/QUALITY/table-1.{txt,tex}, table-1-results.tsv"
	@echo "  make paper      the reproduction report paper/reproduction.pdf (LaTeX) from the figures and results"
	@echo "  make build      build bin/snapdisk only"
	@echo "  make setup      install missing Debian packages (env/setup.sh)"
	@echo "  make clean      remove build outputs (data of all qualities and figures)"
	@echo "  make tradeoff-swim  net swimming distance against integrator, dt, force_tol, drive, with costs"
	@echo "  make bench      kernel rates, stage costs against N, whole-run rates -> data/bench.tsv"
	@echo "  make tradeoff   headline observables against each accuracy knob, with costs -> data/tradeoff.tsv, figures/tradeoff/"
	@echo "  make test-targets  every target of docs/targets.md built at draft quality (tests/targets-check.sh)"
	@echo "  make golden REF=C  every draft run of tests/machine/runs.tsv against commit C's program: identical outputs?"
	@echo "  make movie-10   one swelling cycle of fig 10's disk as MP4 and GIF (figures/fig-10/QUALITY/movie-10.*); movie-13: the 9-bead cycle"
	@echo "  make xdmf       XDMF descriptors beside the HDF5 outputs (data/QUALITY/fig-N.xmf), for ParaView (part of make all)"

# The figures in the order make starts them: the longest chains first, so that with -j the cores
# stay busy to the end instead of one long run finishing alone. make -j walks the prerequisites in
# this order and starts every run it can; a run whose input is still being made is only looked at
# again when the whole walk is over (GNU make does not revisit a target within one walk). So the
# longest single run, fig 10's paper protocol, is started first (ALL_FIRST), and fig 10 itself
# comes after figs 5 and 8: at paper quality, by the time the walk reaches the run that needs the
# paper protocol's snap point (release-c2f), the paper protocol is done, and that run starts then
# instead of after the whole walk (measured: at 841 s of 1278, where it had started at 1308 of 1355).
ALL_FIRST := $(DATA)/fig-10-paper.h5
ALL_ORDER := 5 8 10 14 6 11 release rate thermal 1 4 13 2 3 7 9 12
ifneq ($(sort $(ALL_ORDER)),$(sort $(FIGS) $(EXTRA_FIGS)))
$(error ALL_ORDER must list every figure of FIGS and EXTRA_FIGS once)
endif
all: $(ALL_FIRST) $(addprefix fig-,$(ALL_ORDER)) table-1 paper

# The machine check: a stamp that depends on the package list, so a new package re-runs setup.
build/.setup: env/packages.txt env/setup.sh
	bash env/setup.sh
	@mkdir -p build && touch $@
setup: build/.setup

# the compiler and its optimisation flags: objects are rebuilt when they change (not SD_VERSION,
# which changes with every commit and only main.o uses)
FLAGS_STAMP := $(O)/.flags
$(shell mkdir -p $(O) && (echo '$(CC) $(OPTFLAGS) $(SANFLAGS)' | cmp -s - $(FLAGS_STAMP) || echo '$(CC) $(OPTFLAGS) $(SANFLAGS)' > $(FLAGS_STAMP)))
$(O)/%.o: src/%.c src/*.h build/.setup $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -c $< -o $@
$(O)/tests/%.o: tests/%.c src/*.h tests/*.h build/.setup $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(shell pkg-config --cflags check) -Isrc -c $< -o $@

$(O)/libsnapdisk.a: $(LIB_OBJ)
	rm -f $@ && ar rcs $@ $^

$(O)/main.o: $(VERSION_STAMP)

$(BIN)/snapdisk: $(O)/main.o $(O)/libsnapdisk.a
	@mkdir -p $(@D)
	$(CC) -o $@ $^ $(LDLIBS_ALL)

$(BIN)/run_tests: $(TEST_OBJ) $(O)/libsnapdisk.a
	@mkdir -p $(@D)
	$(CC) -o $@ $^ $(shell pkg-config --libs check) $(LDLIBS_ALL)

build: bin/snapdisk

bin/bench: build/tests/bench.o build/libsnapdisk.a
	@mkdir -p bin
	$(CC) -o $@ $^ $(LDLIBS_ALL)

# The swimming disk's accuracy knobs and their cost (not part of `all`; ~15 min)
tradeoff-swim: data/tradeoff-swim.tsv
data/tradeoff-swim.tsv: tests/tradeoff-swim.sh tests/scenes/swim_small.cfg bin/snapdisk
	@mkdir -p data
	bash tests/tradeoff-swim.sh > $@.tmp && mv $@.tmp $@

# the same knobs on fig 10's own disk at draft quality (n_B = 24, three cycles of 2 x 50 steps)
tradeoff-swim: data/tradeoff-swim-fig10-draft.tsv
data/tradeoff-swim-fig10-draft.tsv: tests/tradeoff-swim.sh figures/fig-10/scene.cfg bin/snapdisk
	bash tests/tradeoff-swim.sh figures/fig-10/scene.cfg --quality draft > $@.tmp && mv $@.tmp $@

# Kernel rates (pairs per second, gradients per second), with the plain reference loop measured in
# the same run; written to data/bench.tsv as well.
# Then the cost of each stage against N up to n_B = 240 with fitted exponents, and whole runs as rates
# (tests/bench-runs.sh: a 9-bead cycle, a disk swelling cycle at n_B = 60, fig-5 sweep points).
bench: bin/bench bin/snapdisk
	@mkdir -p data
	{ ./bin/bench && bash tests/bench-runs.sh; } | tee data/bench.tsv.tmp && mv data/bench.tsv.tmp data/bench.tsv

# Speed against accuracy (not part of `all`; ~4 min): the cheap headline observables against each
# knob on its own, with costs (tests/tradeoff.sh), the converged values, errors and observed orders
# (tests/tradeoff-analyse.awk) and the error-against-cost plot (with make tradeoff-swim's table
# when it exists).
tradeoff: data/tradeoff.tsv figures/tradeoff/tradeoff.pdf figures/tradeoff/tradeoff.png
data/tradeoff-runs.tsv: tests/tradeoff.sh figures/fig-8/scene.cfg figures/fig-13/scene.cfg bin/snapdisk
	@mkdir -p data
	bash tests/tradeoff.sh > $@.tmp && mv $@.tmp $@
data/tradeoff.tsv: data/tradeoff-runs.tsv tests/tradeoff-analyse.awk
	awk -f tests/tradeoff-analyse.awk $< > $@.tmp && mv $@.tmp $@
figures/tradeoff/tradeoff.pdf figures/tradeoff/tradeoff.png &: figures/tradeoff/plot.gp figures/common.gp data/tradeoff.tsv $(wildcard data/tradeoff-swim.tsv)
	gnuplot -e "out='figures/tradeoff/tradeoff.tmp'" figures/tradeoff/plot.gp
	mv figures/tradeoff/tradeoff.tmp.pdf figures/tradeoff/tradeoff.pdf
	mv figures/tradeoff/tradeoff.tmp.png figures/tradeoff/tradeoff.png

# ---- the pipeline: scene -> HDF5 -> text exports + results -> plots ----------------------
# snapdisk writes OUT.h5.tmp and renames it only on success; exports and plots do the same.
$(DATA)/fig-%.h5: figures/fig-%/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME)

$(DATA)/fig-%-results.tsv: $(DATA)/fig-%.h5 bin/snapdisk
	./bin/snapdisk results $< > $@.tmp && mv $@.tmp $@

define export_rule
$(DATA)/fig-$(1)-$(2).dat: $(DATA)/fig-$(1).h5 bin/snapdisk
	./bin/snapdisk export $$< $(2) > $$@.tmp && mv $$@.tmp $$@
endef
$(foreach g,$(FIG5_GROUPS),$(eval $(call export_rule,5,$(g))))
$(foreach g,$(FIG6_GROUPS),$(eval $(call export_rule,6,$(g))))
$(foreach g,$(FIG8_GROUPS),$(eval $(call export_rule,8,$(g))))
$(foreach g,$(FIG8C_GROUPS),$(eval $(call export_rule,8-cont,$(g))))
$(foreach g,$(FIG5C_GROUPS),$(eval $(call export_rule,5-cont,$(g))))
$(foreach g,$(FIG10_GROUPS),$(eval $(call export_rule,10,$(g))))
$(foreach g,$(FIG13_GROUPS),$(eval $(call export_rule,13,$(g))))
$(foreach g,$(FIG14_GROUPS),$(eval $(call export_rule,14,$(g))))

# fig 10's readings, side by side. The scene's own run (fig-10.h5) is the default reading:
# continuation, the flat state released at its instability alpha_c,f. The others differ in one key:
#   release-max   released at alpha_max;
#   paper         the paper's protocol (kicks before every alpha step, relaxation to sum |f| < force_tol);
#   release-c2f   released where the paper protocol snaps on the same disk (its alpha_snap: the
#                 pseudo-hysteresis point alpha_c2,f of its kicks and threshold);
#   eps0          no attraction (no hysteresis: the scallop theorem's zero);
#   eps-area      the other reading of eps (AMBIGUITIES.md point 1): 5e-8 per unit area;
#   da2, da4      the default reading with 1/2 and 1/4 of the alpha steps (the order in dalpha);
#   max-nonaxi    released at alpha_max, seeded along its least axisymmetric unstable mode (what the
#                 other modes give). That mode keeps a symmetry of the lattice, and its path runs into
#                 a saddle of that symmetry: swim.seed_break = 1e-3 adds a symmetry-free part to the
#                 seed, so that the path leaves the saddle the same way on every machine;
#   cycles2       two cycles, both integrated (swim.periodic = false): cycle 2 - cycle 1, the check that
#                 repeating cycle 1 (what the other runs do for cycles 2..N) is what integrating gives.
FIG10_READ := release-max paper release-c2f eps0 eps-area da2 da4 max-nonaxi cycles2
# (the readings leave out the permeability against n_B: five dense solves, the same for every
# reading, which the scene's own run computes for the report)
FIG10_RUN = $(LAUNCH) ./bin/snapdisk run figures/fig-10/scene.cfg -o $@ --quality $(QUALITY) $(RESUME) --set swim.permeability=false
# a root attribute (a scene parameter) of an output
h5attr = $$(h5dump -a /$(2) $(1) | awk '/\(0\)/ {print $$2; exit}')
$(DATA)/fig-10-release-max.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set swim.release=max
$(DATA)/fig-10-max-nonaxi.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set swim.release=max --set swim.seed_mode=nonaxisymmetric --set swim.seed_break=1e-3 --set swim.cycles=2
$(DATA)/fig-10-paper.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set swim.release=paper
# (alpha_snap read from the paper protocol's output itself, not through its results file: with one
# prerequisite fewer, make -j starts this run as soon as the paper protocol is done; see ALL_ORDER)
$(DATA)/fig-10-release-c2f.h5: figures/fig-10/scene.cfg bin/snapdisk $(DATA)/fig-10-paper.h5
	@mkdir -p $(@D)
	a=$$(./bin/snapdisk results $(DATA)/fig-10-paper.h5 | awk -F'\t' '$$1 == "alpha_snap" {print $$2}') && [ -n "$$a" ] || \
	  { echo "$(DATA)/fig-10-paper.h5 has no alpha_snap (its run did not snap)" >&2; exit 1; } && \
	$(FIG10_RUN) --set swim.release=alpha --set swim.release_alpha=$$a
$(DATA)/fig-10-eps0.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set frame.epsilon=0 --set swim.cycles=2
$(DATA)/fig-10-cycles2.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set swim.cycles=2 --set swim.periodic=false
$(DATA)/fig-10-eps-area.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set frame.epsilon=5e-8
$(DATA)/fig-10-da%.h5: figures/fig-10/scene.cfg bin/snapdisk $(DATA)/fig-10.h5
	@mkdir -p $(@D)
	$(FIG10_RUN) --set swim.cycles=2 --set swim.steps=$$(( $(call h5attr,$(DATA)/fig-10.h5,swim.steps) / $* ))
$(DATA)/fig-10-%-swim.dat: $(DATA)/fig-10-%.h5 bin/snapdisk
	./bin/snapdisk export $< swim > $@.tmp && mv $@.tmp $@
# fig-10-results.tsv: the default run's results and each reading's net per cycle, the observed order in dalpha
$(DATA)/fig-10-results.tsv: figures/fig-10/results.sh $(DATA)/fig-10.h5 $(foreach r,$(FIG10_READ),$(DATA)/fig-10-$(r).h5) bin/snapdisk
	bash figures/fig-10/results.sh $(DATA) > $@.tmp && mv $@.tmp $@

# The release scan (not in the paper): fig 10's disk released at nine points from
# alpha_c,f (fraction 0) to alpha_max (fraction 1); net per cycle against the height right after the snap.
# Its end points are fig 10's own runs: the scene's reading (released at alpha_c,f) and release-max
# (the same releases: runs of fraction 0 and 1, which the scan used to make, gave results equal to
# theirs in every digit at draft and paper quality); the seven inner fractions are runs of their own.
FIGREL_F := 0 0.125 0.25 0.375 0.5 0.625 0.75 0.875 1
figrel_h5 = $(if $(filter 0,$(1)),$(DATA)/fig-10.h5,$(if $(filter 1,$(1)),$(DATA)/fig-10-release-max.h5,$(DATA)/fig-release-f$(1).h5))
$(DATA)/fig-release-f%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set swim.release=fraction --set swim.release_fraction=$* --set swim.cycles=2
$(DATA)/fig-release.tsv: $(foreach f,$(FIGREL_F),$(call figrel_h5,$(f))) bin/snapdisk
	@printf '# fraction\talpha_release\tdz_snap[R]\tdz_com_per_cycle[R]\talpha_c_f\talpha_c3_f\tdz_max[R]\n' > $@.tmp
	set -e; for p in $(foreach f,$(FIGREL_F),$(f):$(call figrel_h5,$(f))); do f=$${p%%:*}; ./bin/snapdisk results $${p#*:} | awk -F'\t' -v f=$$f '{v[$$1] = $$2} \
	  END {printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", f, v["alpha_release"], v["dz_snap"], v["dz_com_per_cycle"], v["alpha_c_f"], v["alpha_c3_f"], v["dz_max"]}' >> $@.tmp; done
	mv $@.tmp $@
$(DATA)/fig-release-results.tsv figures/fig-release/$(QUALITY)/fig-release.pdf figures/fig-release/$(QUALITY)/fig-release.png &: \
    figures/fig-release/plot.gp figures/common.gp $(DATA)/fig-release.tsv
	@mkdir -p figures/fig-release/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-release/$(QUALITY)/fig-release.tmp'; quality='$(QUALITY)'; res='$(DATA)/fig-release-results.tsv.tmp'" figures/fig-release/plot.gp
	mv $(DATA)/fig-release-results.tsv.tmp $(DATA)/fig-release-results.tsv
	mv figures/fig-release/$(QUALITY)/fig-release.tmp.pdf figures/fig-release/$(QUALITY)/fig-release.pdf
	mv figures/fig-release/$(QUALITY)/fig-release.tmp.png figures/fig-release/$(QUALITY)/fig-release.png
fig-release: figures/fig-release/$(QUALITY)/fig-release.pdf figures/fig-release/$(QUALITY)/fig-release.png

# fig-rate (not in the paper): fig 10's disk under the dynamic protocol (swim.integrator = "dynamic":
# alpha(t) over the period T = swim.T_sw, the whole cycle integrated by BDF, the snap where the
# dynamics makes it) against T [eta R / k_out]. Series: scan (the scene's bias, 1e-6 R), lowbias
# (1e-10 R: the delay past alpha_c,f itself), bias (four biases at T = 1e7), eps0 (no attraction:
# the lag alone), seed (a one-time seed of 1e-3 R instead of a bias: remembered at T = 1e5, erased
# by the integration's own errors at 1e6), sine (the other profile), modes (the bias spread over the
# flat state's eight lowest modes at alpha_c,f: which shape wins). RATE_TRACE: the
# periods whose z_CoM over two cycles panel (c) draws. The continuation readings come from fig 10.
# (a run at n_B = 60 takes 1-3 minutes: GSL's BDF factors its 1146 x 1146 iteration matrix at most
# steps, so the paper quality scans fewer periods; swim.steps = 50 sets only the output grid)
ifeq ($(QUALITY),paper)
RATE_SCAN_T := 1e3 1e4 1e5 1e6 1e7 1e8
RATE_LOWB_T := 1e6 1e7 1e8
RATE_EPS0_T := 1e6 1e7
else
RATE_SCAN_T := 3e2 1e3 1e4 1e5 1e6 1e7 1e8 1e9 1e10
RATE_LOWB_T := 1e6 1e7 1e8 1e9 1e10
RATE_EPS0_T := 1e5 1e6 1e7 1e8
endif
RATE_SEED_T := 1e5 1e6
RATE_MODES_T := $(if $(filter paper,$(QUALITY)),1e4 1e6,1e3 1e5 1e8)
RATE_TRACE := 1e3 1e5 1e8
RATE_RUN = $(LAUNCH) ./bin/snapdisk run figures/fig-10/scene.cfg -o $@ --quality $(QUALITY) --set swim.permeability=false \
  --set swim.integrator=dynamic --set swim.snap_tol=1e-12 --set swim.cycles=6 --set swim.snap_frame_dt=0 --set swim.steps=50
$(DATA)/fig-rate-scan-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$*
$(DATA)/fig-rate-lowbias-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set swim.bias=1e-10
$(DATA)/fig-rate-bias-b%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=1e7 --set swim.bias=$*
$(DATA)/fig-rate-eps0-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set frame.epsilon=0
$(DATA)/fig-rate-seed-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set swim.imperfection=seed --set swim.bias=1e-3
$(DATA)/fig-rate-modes-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set swim.bias_modes=8
$(DATA)/fig-rate-sine.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=1e7 --set swim.profile=sine
$(DATA)/fig-rate-scan-T%-swim.dat: $(DATA)/fig-rate-scan-T%.h5 bin/snapdisk
	./bin/snapdisk export $< swim > $@.tmp && mv $@.tmp $@
# the runs as series:period:bias:file
RATE_RUNS := $(foreach T,$(RATE_SCAN_T),scan:$(T):1e-6:$(DATA)/fig-rate-scan-T$(T).h5) \
  $(foreach T,$(RATE_LOWB_T),lowbias:$(T):1e-10:$(DATA)/fig-rate-lowbias-T$(T).h5) \
  bias:1e7:1e-4:$(DATA)/fig-rate-bias-b1e-4.h5 bias:1e7:1e-6:$(DATA)/fig-rate-scan-T1e7.h5 bias:1e7:1e-8:$(DATA)/fig-rate-bias-b1e-8.h5 \
  bias:1e7:1e-10:$(DATA)/fig-rate-lowbias-T1e7.h5 \
  $(foreach T,$(RATE_EPS0_T),eps0:$(T):1e-6:$(DATA)/fig-rate-eps0-T$(T).h5) $(foreach T,$(RATE_SEED_T),seed:$(T):1e-3:$(DATA)/fig-rate-seed-T$(T).h5) sine:1e7:1e-6:$(DATA)/fig-rate-sine.h5 \
  $(foreach T,$(RATE_MODES_T),modes:$(T):1e-6:$(DATA)/fig-rate-modes-T$(T).h5)
RATE_H5 := $(foreach r,$(RATE_RUNS),$(lastword $(subst :, ,$(r))))
$(DATA)/fig-rate.tsv $(DATA)/fig-rate-results.tsv &: figures/fig-rate/results.sh $(sort $(RATE_H5)) $(DATA)/fig-10-results.tsv $(DATA)/fig-10-cycles2.h5 data/published.tsv bin/snapdisk
	bash figures/fig-rate/results.sh $(DATA) $(DATA)/fig-rate.tsv $(DATA)/fig-rate-results.tsv $(RATE_RUNS)
figures/fig-rate/$(QUALITY)/fig-rate.pdf figures/fig-rate/$(QUALITY)/fig-rate.png &: figures/fig-rate/plot.gp figures/common.gp $(DATA)/fig-rate.tsv \
    $(DATA)/fig-rate-results.tsv $(foreach T,$(RATE_TRACE),$(DATA)/fig-rate-scan-T$(T)-swim.dat)
	@mkdir -p figures/fig-rate/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-rate/$(QUALITY)/fig-rate.tmp'; quality='$(QUALITY)'; traces='$(RATE_TRACE)'" figures/fig-rate/plot.gp
	mv figures/fig-rate/$(QUALITY)/fig-rate.tmp.pdf figures/fig-rate/$(QUALITY)/fig-rate.pdf
	mv figures/fig-rate/$(QUALITY)/fig-rate.tmp.png figures/fig-rate/$(QUALITY)/fig-rate.png
fig-rate: figures/fig-rate/$(QUALITY)/fig-rate.pdf figures/fig-rate/$(QUALITY)/fig-rate.png

# fig-thermal (not in the paper): thermal snapping of fig 10's disk. The Kramers-Langer rates across
# the band (swim.integrator = "kramers") at QUALITY's mesh; releases over the saddle at fractions
# THERMAL_REL_F of the band below alpha_c,f (two cycles, as fig-10-cycles2.h5, the fraction-0 end);
# the first-passage check at the draft mesh whatever QUALITY: THERMAL_N Brownian trajectories per set
# of figures/fig-thermal/trajectory.sh (h2 h4 h6: barrier / k_BT = 2, 4, 6; f4: free-draining; s4, t4:
# longer steps; w1 w2 w3: swelling sweeps under the hydrogel disk's noise), each an independent run
# with its own seed, so make -j and LAUNCH spread them.
THERMAL_N := $(if $(filter paper,$(QUALITY)),100,20)
# (the draft mesh's runs whatever QUALITY: one directory for both qualities and make test-thermal)
THERMAL_DIR := data/thermal
THERMAL_SETS := h2 h4 h6 f4 s4 t4 w1 w2 w3
THERMAL_REL_F := 0.02 0.1 0.25 0.5 0.75 0.95
THERMAL_MFPT := $(foreach s,$(THERMAL_SETS),$(foreach i,$(shell seq 1 $(THERMAL_N)),$(THERMAL_DIR)/mfpt-$(s)-$(i).h5))
KL_RUN = $(LAUNCH) ./bin/snapdisk run figures/fig-10/scene.cfg -o $@ --set swim.permeability=false --set swim.integrator=kramers
$(DATA)/fig-thermal-kramers.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(KL_RUN) --quality $(QUALITY)
$(THERMAL_DIR)/kl-small.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(KL_RUN) --quality draft
$(THERMAL_DIR)/kl-small-at.h5: $(THERMAL_DIR)/kl-small.h5
	$(KL_RUN) --quality draft --set fluid.alpha=$$(./bin/snapdisk results $< | awk -F'\t' '$$1 == "alpha_prefactor_max" {print $$2}')
$(THERMAL_DIR)/mfpt-%.h5: $(THERMAL_DIR)/kl-small-at.h5 figures/fig-thermal/trajectory.sh
	$(LAUNCH) bash figures/fig-thermal/trajectory.sh $* $< $@
# the release at alpha_c,f - F (alpha_c,f - alpha_c3,f), the band from the kramers run
$(DATA)/fig-thermal-rel-f%.h5: $(DATA)/fig-thermal-kramers.h5
	$(FIG10_RUN) --set swim.cycles=2 --set swim.periodic=false --set swim.release=alpha \
	  --set swim.release_alpha=$$(./bin/snapdisk results $< | awk -F'\t' -v f=$* '{v[$$1] = $$2} END {printf "%.12f", v["alpha_c_f"] - f * v["band_width"]}')
THERMAL_TABLES := $(addprefix $(DATA)/fig-thermal-,rates.tsv dist.tsv snap.tsv mfpt.tsv release.tsv sweeps.tsv results.tsv)
$(THERMAL_TABLES) &: figures/fig-thermal/results.sh $(DATA)/fig-thermal-kramers.h5 $(THERMAL_DIR)/kl-small-at.h5 $(THERMAL_MFPT) \
    $(foreach f,$(THERMAL_REL_F),$(DATA)/fig-thermal-rel-f$(f).h5) $(DATA)/fig-10-cycles2.h5 $(DATA)/fig-10-results.tsv $(DATA)/fig-rate-results.tsv data/published.tsv
	bash figures/fig-thermal/results.sh $(DATA) $(THERMAL_DIR) $(THERMAL_N) $(THERMAL_TABLES) $(THERMAL_REL_F)
figures/fig-thermal/$(QUALITY)/fig-thermal.pdf figures/fig-thermal/$(QUALITY)/fig-thermal.png &: figures/fig-thermal/plot.gp figures/common.gp $(THERMAL_TABLES)
	@mkdir -p figures/fig-thermal/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-thermal/$(QUALITY)/fig-thermal.tmp'; quality='$(QUALITY)'" figures/fig-thermal/plot.gp
	mv figures/fig-thermal/$(QUALITY)/fig-thermal.tmp.pdf figures/fig-thermal/$(QUALITY)/fig-thermal.pdf
	mv figures/fig-thermal/$(QUALITY)/fig-thermal.tmp.png figures/fig-thermal/$(QUALITY)/fig-thermal.png
fig-thermal: figures/fig-thermal/$(QUALITY)/fig-thermal.pdf figures/fig-thermal/$(QUALITY)/fig-thermal.png

# figs 5 and 8 by continuation (their results: fig-N-cont-results.tsv, by the pattern rule above)
$(DATA)/fig-5-cont.h5 $(DATA)/fig-8-cont.h5: $(DATA)/fig-%-cont.h5: figures/fig-%/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set sweep.method=continuation
# fig-5- and fig-8-results.tsv: the kick sweep's results, then the continuation's located points under
# the keys the report reads (fig-N-cont-results.tsv keeps all of them); fig 8 adds the largest flat -> dome
# barrier in k_B T for the report's hydrogel disk (R = diameter / 2, h, Y = 10 and 100 kPa of
# data/published.tsv; energy unit k_out R^2 with k_out = (sqrt 3 / 2) Y h)
CONT_KEYS_5 := alpha_c_e_cont alpha_c_h_cont branches
CONT_KEYS_8 := alpha_c_f_cont alpha_c3_f_fold barrier_flat_max branches
$(DATA)/fig-8-results.tsv: data/published.tsv
$(DATA)/fig-5-results.tsv $(DATA)/fig-8-results.tsv: $(DATA)/fig-%-results.tsv: $(DATA)/fig-%.h5 $(DATA)/fig-%-cont.h5 bin/snapdisk
	{ ./bin/snapdisk results $(DATA)/fig-$*.h5 && ./bin/snapdisk results $(DATA)/fig-$*-cont.h5 | \
	    awk -F'\t' -v OFS='\t' -v keys='$(CONT_KEYS_$*)' -v f=fig-$*-cont.h5 'BEGIN {n = split(keys, k, " "); for (i = 1; i <= n; i++) want[k[i]] = 1} \
	      $$1 in want {if ($$4 ~ /^the same/) $$4 = "located on the continued flat branch (" f ")"; print}'; } > $@.tmp
	if [ $* = 8 ]; then awk -F'\t' 'FNR == NR {p[$$1] = $$2; next} $$1 == "barrier_flat_max" {b = $$2} END { \
	    R = p["hydrogel_diameter"] / 2 * 1e-6; h = p["hydrogel_thickness"] * 1e-6; kT = p["kT_room"]; \
	    ul = sqrt(3) / 2 * p["hydrogel_Y3D_low"] * h * R * R / kT; uh = sqrt(3) / 2 * p["hydrogel_Y3D_high"] * h * R * R / kT; \
	    printf "barrier_kT_unit_hydrogel\t%.10g\tk_B T\tthe energy unit k_out R^2 for the hydrogel disk (R = %g um, h = %g um), Y = 10 kPa\n", ul, R * 1e6, h * 1e6; \
	    printf "barrier_kT_unit_hydrogel_Y100kPa\t%.10g\tk_B T\tthe same at Y = 100 kPa\n", uh; \
	    printf "barrier_kT_hydrogel\t%.6g\tk_B T\tbarrier_flat_max for the hydrogel disk, Y = 10 kPa\n", b * ul; \
	    printf "barrier_kT_hydrogel_Y100kPa\t%.6g\tk_B T\tthe same at Y = 100 kPa\n", b * uh}' \
	    data/published.tsv $@.tmp >> $@.tmp2 && cat $@.tmp2 >> $@.tmp && rm -f $@.tmp2; fi
	mv $@.tmp $@

$(DATA)/fig-8-cont-eps-%.h5: figures/fig-8/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set sweep.method=continuation --set frame.epsilon=$* --set sweep.d_alpha=$(FIG8_EPS_DALPHA)

$(DATA)/fig-8-cont-eps-table.tsv: $(DATA)/fig-8-cont.h5 $(foreach e,$(FIG8_EPS),$(DATA)/fig-8-cont-eps-$(e).h5) bin/snapdisk
	@rm -f $@.rows; printf '# epsilon[k_out R^-2]\talpha_c_f\talpha_c3_f_fold\tbarrier_flat_max[k_out R^2]\tbarrier_dome_max[k_out R^2]\n' > $@.tmp
	for f in $(filter %.h5,$^); do e=$(call h5attr,$$f,frame.epsilon); [ -n "$$e" ] || { echo "$$f: no frame.epsilon attribute" >&2; exit 1; }; \
	  ./bin/snapdisk results $$f | awk -F'\t' -v e=$$e '{v[$$1]=$$2} END {printf "%s\t%s\t%s\t%s\t%s\n", e, v["alpha_c_f"], v["alpha_c3_f_fold"], v["barrier_flat_max"], v["barrier_dome_max"]}' >> $@.rows; \
	  done
	sort -g $@.rows >> $@.tmp && rm -f $@.rows
	mv $@.tmp $@

figures/fig-8/$(QUALITY)/fig-8-eps.pdf figures/fig-8/$(QUALITY)/fig-8-eps.png &: figures/fig-8/eps.gp figures/common.gp $(DATA)/fig-8-cont-eps-table.tsv
	@mkdir -p $(@D)
	gnuplot -e "data='$(DATA)'; out='figures/fig-8/$(QUALITY)/fig-8-eps.tmp'; quality='$(QUALITY)'" figures/fig-8/eps.gp
	mv figures/fig-8/$(QUALITY)/fig-8-eps.tmp.pdf figures/fig-8/$(QUALITY)/fig-8-eps.pdf
	mv figures/fig-8/$(QUALITY)/fig-8-eps.tmp.png figures/fig-8/$(QUALITY)/fig-8-eps.png

$(DATA)/fig-8-delta-%.h5: figures/fig-8/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set relax.delta_max=$* --set sweep.hessian=false

# the linear theory of the whole-area attraction, for both rim conditions
$(DATA)/fig-8-theory-%.h5: figures/fig-8/theory.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set frame.hold=$*

$(DATA)/fig-8-theory-%.dat: $(DATA)/fig-8-theory-%.h5 bin/snapdisk
	./bin/snapdisk export $< critical > $@.tmp && mv $@.tmp $@

figures/fig-8/$(QUALITY)/fig-8-theory.pdf figures/fig-8/$(QUALITY)/fig-8-theory.png &: figures/fig-8/theory.gp figures/common.gp \
    $(DATA)/fig-8-theory-pinned.dat $(DATA)/fig-8-theory-clamped.dat
	@mkdir -p $(@D)
	gnuplot -e "data='$(DATA)'; out='figures/fig-8/$(QUALITY)/fig-8-theory.tmp'; quality='$(QUALITY)'" figures/fig-8/theory.gp
	mv figures/fig-8/$(QUALITY)/fig-8-theory.tmp.pdf figures/fig-8/$(QUALITY)/fig-8-theory.pdf
	mv figures/fig-8/$(QUALITY)/fig-8-theory.tmp.png figures/fig-8/$(QUALITY)/fig-8-theory.png

$(DATA)/fig-8-delta-table.tsv: $(DATA)/fig-8.h5 $(foreach d,$(FIG8_DELTAS),$(DATA)/fig-8-delta-$(d).h5) bin/snapdisk
	@printf '# delta_max[R]\talpha_c_f\talpha_c2_f\talpha_c3_f\n' > $@.tmp
	for f in $(filter %.h5,$^); do ./bin/snapdisk results $$f | awk -F'\t' '{v[$$1]=$$2} END {printf "%s\t%s\t%s\t%s\n", v["delta_max"], v["alpha_c_f"], v["alpha_c2_f"], v["alpha_c3_f"]}' >> $@.tmp; done
	mv $@.tmp $@

# One gnuplot run draws both the PDF and the PNG (a grouped target).
define figure_rule
figures/fig-$(1)/$(QUALITY)/fig-$(1).pdf figures/fig-$(1)/$(QUALITY)/fig-$(1).png &: figures/fig-$(1)/plot.gp figures/common.gp \
    $(DATA)/fig-$(1)-results.tsv $(foreach g,$(2),$(DATA)/fig-$(1)-$(g).dat)
	@mkdir -p figures/fig-$(1)/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-$(1)/$(QUALITY)/fig-$(1).tmp'; quality='$(QUALITY)'" figures/fig-$(1)/plot.gp
	mv figures/fig-$(1)/$(QUALITY)/fig-$(1).tmp.pdf figures/fig-$(1)/$(QUALITY)/fig-$(1).pdf
	mv figures/fig-$(1)/$(QUALITY)/fig-$(1).tmp.png figures/fig-$(1)/$(QUALITY)/fig-$(1).png
endef
$(eval $(call figure_rule,5,$(FIG5_GROUPS)))
$(eval $(call figure_rule,6,$(FIG6_GROUPS)))
$(eval $(call figure_rule,8,$(FIG8_GROUPS)))
$(eval $(call figure_rule,10,$(FIG10_GROUPS)))
$(eval $(call figure_rule,13,$(FIG13_GROUPS)))
$(eval $(call figure_rule,14,$(FIG14_GROUPS)))
figures/fig-10/$(QUALITY)/fig-10.pdf: $(foreach r,release-max paper release-c2f eps-area,$(DATA)/fig-10-$(r)-swim.dat $(DATA)/fig-10-$(r)-results.tsv)
figures/fig-8/$(QUALITY)/fig-8.pdf: $(DATA)/fig-8-delta-table.tsv $(DATA)/fig-8-cont-results.tsv $(foreach g,$(FIG8C_GROUPS),$(DATA)/fig-8-cont-$(g).dat)
figures/fig-6/$(QUALITY)/fig-6.pdf: data/published.tsv
figures/fig-5/$(QUALITY)/fig-5.pdf: $(DATA)/fig-5-cont-results.tsv $(foreach g,$(FIG5C_GROUPS),$(DATA)/fig-5-cont-$(g).dat)

$(foreach n,$(FIGS),$(eval fig-$(n): figures/fig-$(n)/$(QUALITY)/fig-$(n).pdf figures/fig-$(n)/$(QUALITY)/fig-$(n).png))
fig-8: figures/fig-8/$(QUALITY)/fig-8-theory.pdf figures/fig-8/$(QUALITY)/fig-8-theory.png \
    figures/fig-8/$(QUALITY)/fig-8-eps.pdf figures/fig-8/$(QUALITY)/fig-8-eps.png

# Fig 11: two swim runs per thickness h/R (the flat state released at alpha_c,f: fig-11-h*; at
# alpha_max: fig-11-max-h*), one 9-bead run per prescribed height dz
FIG11_H := 0.02 0.04 0.06 0.08 0.10 0.12 0.14
FIG11_DZ := 0.05 0.1 0.15 0.2 0.3 0.4 0.5
FIG11_SET = --set material.gamma_FvK=$$(awk -v h=$(1) 'BEGIN {printf "%.8g", 12 * (1 - 1 / 9.0) / (h * h)}') \
	  --set swim.alpha_max=$$(awk -v h=$(1) 'BEGIN {printf "%.8g", 1 + 0.1 * (h / 0.1) ^ 2}')
# A disk whose snap cannot be followed on its mesh (snapdisk: "the mesh folds over", a triangle collapsing
# during the snap; it writes nothing) is a reading to report, not a broken pipeline: the reason goes to
# RUN.h5.failed, the table gives that thickness NaN (make prints the reason), and the run is not retried until the
# scene or the program changes. Any other failure stops make.
FIG11_RUN = echo $(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) $(call FIG11_SET,$*) $(1); \
	if [ -f $@.failed ] && [ $@.failed -nt $< ] && [ $@.failed -nt bin/snapdisk ]; then cat $@.failed >&2; exit 0; fi; \
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) $(call FIG11_SET,$*) $(1) 2>&1 | tee $@.log >&2; rc=$${PIPESTATUS[0]}; \
	if [ $$rc -ne 0 ] && grep -q 'the mesh folds over' $@.log; then grep -o 'snap .*folds over.*on this mesh' $@.log > $@.failed; rm -f $@.log; exit 0; fi; \
	rm -f $@.log $@.failed; exit $$rc
$(DATA)/fig-11-h%.h5: figures/fig-11/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	@$(call FIG11_RUN,)
$(DATA)/fig-11-max-h%.h5: figures/fig-11/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	@$(call FIG11_RUN,--set swim.release=max)
$(DATA)/fig-11-dz%.h5: figures/fig-13/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set beads9.dz=$*
# one table per reading: h, gamma_FvK, alpha_max, dz right after the snap, net per cycle, cycles 1 and 2, alpha of the snap, largest dz
define fig11_table
$(DATA)/fig-11-disk$(1).tsv: $(foreach h,$(FIG11_H),$(DATA)/fig-11$(1)-h$(h).h5) bin/snapdisk
	@printf '# h_over_R\tgamma_FvK\talpha_max\tdz_snap[R]\tdz_com_per_cycle[R]\tdz_com_cycle1[R]\tdz_com_cycle2[R]\talpha_snap\tdz_max[R]\talpha_c_f\n' > $$@.tmp
	for h in $(FIG11_H); do f=$(DATA)/fig-11$(1)-h$$$$h.h5; \
	  if [ ! -f $$$$f ] && [ -f $$$$f.failed ]; then echo "fig 11: h = $$$$h has no reading: $$$$(cat $$$$f.failed)" >&2; \
	    awk -v h=$$$$h 'BEGIN {printf "%s\t%.8g\t%.8g\tNaN\tNaN\tNaN\tNaN\tNaN\tNaN\tNaN\n", h, 12 * (1 - 1 / 9.0) / (h * h), 1 + 0.1 * (h / 0.1) ^ 2}' >> $$@.tmp; continue; fi; \
	  ./bin/snapdisk export $$$$f cycles | awk '!/^#/ {c[$$$$1] = $$$$2} END {printf "%s\t%s", c[1], c[2]}' > $$@.row; \
	  ./bin/snapdisk results $$$$f | awk -F'\t' -v h=$$$$h -v row="$$$$(cat $$@.row)" '{v[$$$$1] = $$$$2} END {split(row, r, "\t"); \
	    printf "%s\t%.8g\t%.8g\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", h, 12 * (1 - 1 / 9.0) / (h * h), 1 + 0.1 * (h / 0.1) ^ 2, \
	      v["dz_snap"], v["dz_com_per_cycle"], r[1], r[2], v["alpha_snap"], v["dz_max"], v["alpha_c_f"]}' >> $$@.tmp; \
	done; rm -f $$@.row
	mv $$@.tmp $$@
endef
$(eval $(call fig11_table,))
$(eval $(call fig11_table,-max))
$(DATA)/fig-11-bead9.tsv: $(foreach d,$(FIG11_DZ),$(DATA)/fig-11-dz$(d).h5) bin/snapdisk
	@printf '# dz[R]\tdz_com_per_cycle[R]\n' > $@.tmp
	for d in $(FIG11_DZ); do ./bin/snapdisk results $(DATA)/fig-11-dz$$d.h5 | awk -F'\t' -v d=$$d '$$1 == "dz_com_per_cycle" {printf "%s\t%s\n", d, $$2}' >> $@.tmp; done
	mv $@.tmp $@
# the fits (gnuplot's nonlinear least squares) write the results; one gnuplot run draws both outputs
$(DATA)/fig-11-results.tsv figures/fig-11/$(QUALITY)/fig-11.pdf figures/fig-11/$(QUALITY)/fig-11.png &: figures/fig-11/plot.gp figures/common.gp \
    $(DATA)/fig-11-disk.tsv $(DATA)/fig-11-disk-max.tsv $(DATA)/fig-11-bead9.tsv
	@mkdir -p figures/fig-11/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-11/$(QUALITY)/fig-11.tmp'; quality='$(QUALITY)'; res='$(DATA)/fig-11-results.tsv.tmp'" figures/fig-11/plot.gp
	mv $(DATA)/fig-11-results.tsv.tmp $(DATA)/fig-11-results.tsv
	mv figures/fig-11/$(QUALITY)/fig-11.tmp.pdf figures/fig-11/$(QUALITY)/fig-11.pdf
	mv figures/fig-11/$(QUALITY)/fig-11.tmp.png figures/fig-11/$(QUALITY)/fig-11.png

# Figs 4 and 9: off-screen renders (snapdisk render, OSMesa) of fig 4's sweep, composed by gnuplot
# (its own name: figures/renders.mk, included below, sets RENDER for the other renders)
FIG4_R := ./bin/snapdisk render $(DATA)/fig-4.h5 --size 900x640 --elev 22 --azim -60 --half-height 0.72
figures/fig-4/$(QUALITY)/fig-4-flat.png: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG4_R) -o $@
figures/fig-4/$(QUALITY)/fig-4-elliptic.png: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG4_R) -o $@ --group sweep_e_up --point -1
figures/fig-4/$(QUALITY)/fig-4-hyperbolic.png: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG4_R) -o $@ --group sweep_h_down --point -1
figures/fig-4/$(QUALITY)/fig-4.pdf figures/fig-4/$(QUALITY)/fig-4.png &: figures/fig-4/plot.gp figures/common.gp \
    $(foreach k,flat elliptic hyperbolic,figures/fig-4/$(QUALITY)/fig-4-$(k).png)
	gnuplot -e "data='$(DATA)'; img='figures/fig-4/$(QUALITY)'; out='figures/fig-4/$(QUALITY)/fig-4.tmp'; quality='$(QUALITY)'" figures/fig-4/plot.gp
	mv figures/fig-4/$(QUALITY)/fig-4.tmp.pdf figures/fig-4/$(QUALITY)/fig-4.pdf
	mv figures/fig-4/$(QUALITY)/fig-4.tmp.png figures/fig-4/$(QUALITY)/fig-4.png
figures/fig-9/$(QUALITY)/fig-9-beads.png $(DATA)/fig-9-results.tsv &: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p figures/fig-9/$(QUALITY)
	./bin/snapdisk render $(DATA)/fig-4.h5 --size 1000x760 --elev 35 --azim -60 --half-height 0.8 --beads 0.1 \
	  -o figures/fig-9/$(QUALITY)/fig-9-beads.png > $(DATA)/fig-9-results.tsv.tmp
	mv $(DATA)/fig-9-results.tsv.tmp $(DATA)/fig-9-results.tsv
figures/fig-9/$(QUALITY)/fig-9.pdf figures/fig-9/$(QUALITY)/fig-9.png &: figures/fig-9/plot.gp figures/common.gp \
    figures/fig-9/$(QUALITY)/fig-9-beads.png $(DATA)/fig-9-results.tsv
	gnuplot -e "data='$(DATA)'; img='figures/fig-9/$(QUALITY)'; out='figures/fig-9/$(QUALITY)/fig-9.tmp'; quality='$(QUALITY)'" figures/fig-9/plot.gp
	mv figures/fig-9/$(QUALITY)/fig-9.tmp.pdf figures/fig-9/$(QUALITY)/fig-9.pdf
	mv figures/fig-9/$(QUALITY)/fig-9.tmp.png figures/fig-9/$(QUALITY)/fig-9.png

# Figs 1, 2, 3, 7, 12: the paper's illustrations, rendered from our outputs
include figures/renders.mk

# Table 1 (gamma) comes from the same flow run as fig 14
table-1: $(DATA)/table-1-results.tsv
$(DATA)/table-1-results.tsv $(DATA)/table-1.txt $(DATA)/table-1.tex &: $(DATA)/fig-14-results.tsv figures/table-1.sh data/published.tsv
	bash figures/table-1.sh $(DATA)

# The reproduction report: paper/macros.sh turns every results file, HDF5 root attributes, the
# tables and data/published.tsv into LaTeX macros; paper/build.sh runs pdflatex in paper/build/
# and fails on an undefined value, reference or missing figure. QUALITY=draft writes
# paper/reproduction-draft.pdf.
PAPER_PDF := paper/reproduction$(if $(filter paper,$(QUALITY)),,-$(QUALITY)).pdf
PAPER_SRC := paper/reproduction.tex paper/preamble.tex paper/macros.sh paper/build.sh paper/compare.tsv paper/summary.tsv $(wildcard paper/sections/*.tex) data/published.tsv
PAPER_DEPS := $(foreach n,$(FIGS),figures/fig-$(n)/$(QUALITY)/fig-$(n).pdf) $(DATA)/table-1-results.tsv \
  $(if $(filter 8,$(FIGS)),figures/fig-8/$(QUALITY)/fig-8-theory.pdf figures/fig-8/$(QUALITY)/fig-8-eps.pdf $(DATA)/fig-8-delta-table.tsv) \
  $(if $(filter 10,$(FIGS)),$(DATA)/fig-10-eps-area-results.tsv $(foreach r,release-max paper release-c2f,$(DATA)/fig-10-$(r)-results.tsv)) \
  $(foreach n,$(EXTRA_FIGS),figures/fig-$(n)/$(QUALITY)/fig-$(n).pdf $(DATA)/fig-$(n)-results.tsv)
# (the optional tables of make bench / make tradeoff-swim are read when present but are no
# prerequisites: a stale one would otherwise be rerun, for up to 1.5 h)
paper: $(PAPER_PDF)
$(PAPER_PDF): $(PAPER_SRC) $(PAPER_DEPS) build/.setup
	bash paper/build.sh $(QUALITY) "$(FIGS)" $@

# make test-targets: every target of docs/targets.md's table built at draft quality, each by its own
# make (tests/targets-check.sh; the checks, benchmarks, fuzzers and installers are named there as
# left out). CI runs it before make test.
test-targets: $(BIN)/snapdisk
	bash tests/targets-check.sh

# make golden REF=COMMIT: every draft run of tests/machine/runs.tsv with REF's program and with this
# tree's, compared with h5diff but for the attributes that record the run (tests/golden-check.sh):
# the check for a change that must leave every output as it was. Not part of make test.
REF ?= HEAD
golden: $(BIN)/snapdisk
	bash tests/golden-check.sh $(REF)

# make test-thermal: the first-passage check of the Kramers-Langer rates with 100 trajectories per
# set at the draft mesh (tests/thermal-check.sh; ~15 min on two cores). Not part of make test, whose
# brownian suite runs 60 at 3 k_BT.
test-thermal: bin/snapdisk
	bash tests/thermal-check.sh

test: $(BIN)/snapdisk $(BIN)/run_tests
	@$(SAN_ENV) SD_BIN=$(BIN)/snapdisk SD_RUN_TESTS=$(BIN)/run_tests bash tests/run.sh

# The client tests: real programs that users run on our outputs. Their Debian packages (ParaView,
# Xvfb, h5py; Slurm, munge) are in env/packages-clients.txt, installed only for these targets.
build/.setup-clients: env/packages-clients.txt env/setup.sh
	bash env/setup.sh env/packages-clients.txt
	@mkdir -p build && touch $@

# make test-clients: ParaView opens every XDMF descriptor of the draft outputs (make xdmf), steps
# through every time step and checks points, arrays and ranges against the HDF5 file; any reader
# error or warning fails it (tests/paraview-check.sh). One rendered frame per file for a person to
# look at: build/test-clients/fig-N.png.
test-clients: bin/snapdisk build/.setup-clients
	$(MAKE) --no-print-directory QUALITY=draft xdmf
	bash tests/paraview-check.sh build/test-clients $(foreach n,$(XDMF_FIGS),data/draft/fig-$(n).xmf)

# make test-cluster: a one-node Slurm cluster (munge, slurmctld, slurmd) in a temporary directory;
# a copy of the pipeline runs `make -j4 QUALITY=draft LAUNCH='srun -n1 -c1'` on figures of every
# task kind, every run must be a completed Slurm job and h5diff-identical to a local run of the
# same command; the daemons are stopped by pid (tests/cluster-check.sh).
test-cluster: bin/snapdisk build/.setup-clients
	bash tests/cluster-check.sh bin/snapdisk

# make fuzz: libFuzzer (clang) with ASan+UBSan on the scene parser for FUZZ_SECONDS, seeded with
# every scene we have; the dictionary comes from the key table. A crash is written to
# build/fuzz/crashes/; fix it and keep the input in tests/fuzz/regress/ (make test replays those).
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
FUZZ_SEEDS := $(wildcard figures/*/*.cfg tests/scenes/*.cfg tests/scenes/bad/*.cfg tests/fuzz/regress/*)
.PHONY: fuzz
build/fuzz/fuzz_scene: tests/fuzz/fuzz_scene.c src/scene.c src/io.c src/scene.h src/io.h build/.setup
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c17 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -g -O1 -fsanitize=fuzzer,address,undefined \
	  $(shell pkg-config --cflags hdf5 libconfig) tests/fuzz/fuzz_scene.c src/scene.c src/io.c -o $@ $(shell pkg-config --libs hdf5 libconfig)
build/fuzz/scene.dict: bin/snapdisk
	@mkdir -p $(@D)
	./bin/snapdisk keys | awk 'NR > 1 && $$1 ~ /^[a-z]/ { n = split($$1, a, "."); for (i = 1; i <= n; i++) w[a[i]] = 1; \
	    s = $$0; while (match(s, /"[a-z_0-9]+"/)) { w[substr(s, RSTART + 1, RLENGTH - 2)] = 1; s = substr(s, RSTART + RLENGTH) } } \
	  END { split("draft fine test paper true false @include = ; { } [ ] ( ) , : 1e400 -1 0x7fffffffffffffff nan inf", x, " "); \
	    for (i in x) w[x[i]] = 1; for (k in w) if (k != "") printf "\"%s\"\n", k; print "\"\\\"\"" }' > $@.tmp && mv $@.tmp $@
fuzz: build/fuzz/fuzz_scene build/fuzz/scene.dict
	@rm -rf build/fuzz/seed && mkdir -p build/fuzz/seed build/fuzz/corpus build/fuzz/crashes
	@for f in $(FUZZ_SEEDS); do cp "$$f" build/fuzz/seed/$$(echo "$$f" | tr / _); done
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 ./build/fuzz/fuzz_scene -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
	  -artifact_prefix=build/fuzz/crashes/ -dict=build/fuzz/scene.dict build/fuzz/corpus build/fuzz/seed

# make fuzz-h5: libFuzzer on the readers of our HDF5 outputs (export, results, xdmf; in-process),
# seeded with small outputs of every task kind (tests/fuzz/fuzz_h5.c). FUZZ_SECONDS limits the run,
# or FUZZ_RUNS (a number of executions; then no time limit unless FUZZ_SECONDS is also given).
# Debian's libhdf5 1.10.8 itself crashes on many damaged files, so the fuzzer runs in fork mode
# (FUZZ_JOBS children at a time, default 1, each restarted after a crash, leak or timeout) and a
# run goes on past them.
# Every finding goes to build/fuzz/crashes-h5/; tests/fuzz/triage.py sorts them into "inside
# libhdf5" and "in snapdisk". Keep new ones of the first kind in tests/fuzz/h5-findings/ (make
# test replays them through every read command); fix the second kind and keep its input in
# tests/fuzz/regress-h5/ (make test replays it in-process, tests/test_h5damaged.c).
# The sanitizer options are for speed: ASan's 256 MB quarantine made each execution map fresh
# pages (4 MB of quarantine still catches use-after-free); the reports are symbolised when
# triage.py replays them, not during the run. (ASan's filling of new blocks stays on although it
# costs ~5%: without it libhdf5's frees of uninitialised link fields, and any use of uninitialised
# memory of ours, go unseen.) The timeout (FUZZ_TIMEOUT, seconds) is generous by default because a
# nice'd run on a busy machine can wait seconds for a core; on idle cores 3 s is plenty (an
# execution takes milliseconds), and short is worth having: now and then a child stays for seconds
# inside libhdf5 (one caught in a pread under H5F__accum_read) on an input that alone replays in
# milliseconds (triage.py: "not reproduced"), and each such timeout costs the child's whole limit.
H5_SEEDS := build/fuzz/seed-h5
FUZZ_RUNS ?=
FUZZ_JOBS ?= 1
FUZZ_TIMEOUT ?= 30
H5_LIMIT = $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS) $(if $(filter command line environment,$(origin FUZZ_SECONDS)),-max_total_time=$(FUZZ_SECONDS)),-max_total_time=$(FUZZ_SECONDS))
H5_ASAN := quarantine_size_mb=4:symbolize=0
.PHONY: fuzz-h5
build/fuzz/fuzz_h5: tests/fuzz/fuzz_h5.c src/io.c src/xdmf_cmd.c src/readguard.c src/io.h src/readguard.h build/.setup
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c17 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -g -O1 -fsanitize=fuzzer,address,undefined \
	  $(shell pkg-config --cflags hdf5) tests/fuzz/fuzz_h5.c src/io.c src/xdmf_cmd.c src/readguard.c -o $@ $(shell pkg-config --libs hdf5) -lm
# The flow seed is five groups of a flow output (h5copy): the whole file is ~0.7 MB, mostly
# streamlines, and the fuzzer's speed goes with the size of what it mutates.
$(H5_SEEDS)/.done: bin/snapdisk tests/scenes/sweep_small.cfg tests/scenes/critical_small.cfg tests/scenes/flow_small.cfg tests/scenes/swim_small.cfg figures/fig-13/scene.cfg
	@rm -rf $(H5_SEEDS) && mkdir -p $(H5_SEEDS)
	./bin/snapdisk run tests/scenes/sweep_small.cfg -o $(H5_SEEDS)/sweep.h5 --quiet --threads 1 \
	  --set sweep.alpha_max=1.012 --set sweep.alpha_min=0.988 --set sweep.d_alpha=0.004 2> /dev/null
	./bin/snapdisk run tests/scenes/critical_small.cfg -o $(H5_SEEDS)/critical.h5 --quiet --threads 1
	./bin/snapdisk run tests/scenes/swim_small.cfg -o $(H5_SEEDS)/swim.h5 --quiet --threads 1 --set swim.cycles=1 --set swim.steps=6 2> /dev/null
	./bin/snapdisk run tests/scenes/flow_small.cfg -o build/fuzz/flow-whole.h5 --quiet --threads 1 --set flow.grid=5 2> /dev/null
	for g in flow_disk_12 farfield_bead9_23 zeros_disk_31 beads_disk_12 results; do \
	  h5copy -i build/fuzz/flow-whole.h5 -o $(H5_SEEDS)/flow.h5 -s /$$g -d /$$g || exit 1; done
	@rm -f build/fuzz/flow-whole.h5
	./bin/snapdisk run figures/fig-13/scene.cfg -o $(H5_SEEDS)/beads9.h5 --quiet --quality draft
	@touch $@
fuzz-h5: build/fuzz/fuzz_h5 $(H5_SEEDS)/.done
	@mkdir -p build/fuzz/corpus-h5 build/fuzz/crashes-h5
	@# (the watchdog kills children that deadlock in the sanitizer's allocator: tests/fuzz/watchdog.sh)
	ASAN_OPTIONS=$(H5_ASAN) LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 ./build/fuzz/fuzz_h5 \
	  -fork=$(FUZZ_JOBS) -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 $(H5_LIMIT) -timeout=$(FUZZ_TIMEOUT) -rss_limit_mb=2048 -close_fd_mask=2 \
	  -print_final_stats=1 -artifact_prefix=build/fuzz/crashes-h5/ build/fuzz/corpus-h5 $(H5_SEEDS) > build/fuzz/fuzz-h5.log 2>&1 & pid=$$!; \
	  bash tests/fuzz/watchdog.sh $$pid & tail --pid=$$pid -n +1 -f build/fuzz/fuzz-h5.log; wait $$pid || true
	@# (in fork mode the exit status is the last child's, a finding's more often than not: the run
	@# counts as done when it reached its limit)
	@grep -q 'wrapping up soon' build/fuzz/fuzz-h5.log || { echo "fuzz-h5: the fuzzer stopped before its limit (build/fuzz/fuzz-h5.log)"; exit 1; }
	@echo "fuzz-h5: $$(grep -o '^#[0-9]*' build/fuzz/fuzz-h5.log | tail -1 | tr -d '#') executions; $$(ls build/fuzz/crashes-h5 | wc -l) findings in build/fuzz/crashes-h5 (python3 tests/fuzz/triage.py build/fuzz/crashes-h5 sorts them)"
# make fuzz-h5-keep: the corpus merged (libFuzzer -merge=1: a smallest set of inputs with the whole
# corpus's coverage) into tests/fuzz/corpus-h5.tar.xz, which make test replays (suite h5damaged)
.PHONY: fuzz-h5-keep
fuzz-h5-keep: build/fuzz/fuzz_h5 $(H5_SEEDS)/.done
	rm -rf build/fuzz/keep && mkdir -p build/fuzz/keep/corpus-h5
	ASAN_OPTIONS=$(H5_ASAN):detect_leaks=0 ./build/fuzz/fuzz_h5 -merge=1 -timeout=30 -rss_limit_mb=2048 -artifact_prefix=build/fuzz/keep/ \
	  build/fuzz/keep/corpus-h5 build/fuzz/corpus-h5 $(H5_SEEDS) > build/fuzz/keep/merge.log 2>&1 || { tail build/fuzz/keep/merge.log; exit 1; }
	tar -C build/fuzz/keep -cf - corpus-h5 | xz -9 > tests/fuzz/corpus-h5.tar.xz.tmp && mv tests/fuzz/corpus-h5.tar.xz.tmp tests/fuzz/corpus-h5.tar.xz
	@echo "fuzz-h5-keep: $$(ls build/fuzz/keep/corpus-h5 | wc -l) inputs ($$(du -sh build/fuzz/keep/corpus-h5 | cut -f1)) -> tests/fuzz/corpus-h5.tar.xz ($$(du -h tests/fuzz/corpus-h5.tar.xz | cut -f1))"

clean:
	rm -rf build bin data/draft data/paper data/thermal figures/*/draft figures/*/paper paper/build paper/draft paper/paper paper/reproduction*.pdf
