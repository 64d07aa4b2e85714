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
# it, so nothing half-written can remain). Not `.SECONDARY:`, which would make every file
# intermediate: a lost dataset, export or results table would not be rebuilt while the figure is newer.
.PRECIOUS: data/% figures/%

SHELL := bash

FIGS := 1 2 3 4 5 6 7 8 9 10 11 12 13 14
# figures not in the paper: fig-release (the release scan of the swimming disk), fig-rate (the
# dynamic protocol against the swelling period), fig-thermal (thermal snapping: Kramers-Langer rates,
# first passages, the hydrogel disk's snap points)
EXTRA_FIGS := release rate thermal
DATA := data/$(QUALITY)
FIGDIR = figures/fig-$*/$(QUALITY)

.PHONY: all test test-targets golden test-clients test-thermal test-cluster help clean setup build bench tradeoff tradeoff-swim table-1 paper converge converge-headline fig-converge map fig-map curves $(addprefix fig-,$(FIGS) $(EXTRA_FIGS))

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
	@echo "  make converge   the compared quantities at four meshes (step counts) each, extrapolated -> data/QUALITY/converge-results.tsv, fig-converge"
	@echo "  make map        the designer's map: fig 10's disk over attraction depth x thickness, band and net per cycle -> data/QUALITY/map/map.tsv, fig-map"
	@echo "  make curves     the band's two ends continued in epsilon and in gamma_FvK (part of make map) -> data/QUALITY/map/curve-results.tsv"
	@echo "  make converge-headline  the headline quantities only (part of make all) -> data/QUALITY/converge-headline-results.tsv"
	@echo "  make tradeoff   headline observables against each accuracy knob, with costs -> data/tradeoff.tsv, figures/tradeoff/"
	@echo "  make test-targets  every target of docs/targets.md built at draft quality (tests/regress/targets-check.sh)"
	@echo "  make golden REF=C  every draft run of tests/regress/machine/runs.tsv against commit C's program: identical outputs?"
	@echo "  make movie-10   one swelling cycle of fig 10's disk as MP4 and GIF (figures/fig-10/QUALITY/movie-10.*); movie-13: the 9-bead cycle"
	@echo "  make xdmf       XDMF descriptors beside the HDF5 outputs (data/QUALITY/fig-N.xmf), for ParaView (part of make all)"

# The figures in the order make starts them: the longest chains first, so that with -j the cores
# stay busy to the end instead of one long run finishing alone. make -j walks the prerequisites in
# this order and starts every run it can; a run whose input is still being made is only looked at
# again when the whole walk is over (GNU make does not revisit a target within one walk). So the
# longest single run, fig 10's paper protocol, is started first (ALL_FIRST), and fig 10 itself
# comes after figs 5 and 8: at paper quality, by the time the walk reaches the run that needs the
# paper protocol's snap point (release-c2f), the paper protocol is done, and that run starts then
# instead of after the whole walk.
ALL_FIRST := $(DATA)/fig-10-paper.h5
ALL_ORDER := 5 8 10 14 6 11 release rate thermal 1 4 13 2 3 7 9 12
ifneq ($(sort $(ALL_ORDER)),$(sort $(FIGS) $(EXTRA_FIGS)))
$(error ALL_ORDER must list every figure of FIGS and EXTRA_FIGS once)
endif
all: $(ALL_FIRST) $(addprefix fig-,$(ALL_ORDER)) table-1 converge-headline paper

# The machine check: a stamp that depends on the package list, so a new package re-runs setup.
build/.setup: env/packages.txt env/setup.sh
	bash env/setup.sh
	@mkdir -p build && touch $@
setup: build/.setup


# the parts, each beside what it builds
include src/build.mk
include figures/figures.mk
include paper/paper.mk
include tests/tests.mk

clean:
	rm -rf build bin data/draft data/paper data/thermal figures/*/draft figures/*/paper paper/build paper/draft paper/paper paper/reproduction*.pdf
