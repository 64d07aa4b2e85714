# The checks, benchmarks, speed-against-accuracy tables and fuzzers (included by the Makefile).

# The swimming disk's accuracy knobs and their cost (not part of `all`; ~15 min)
tradeoff-swim: data/tradeoff-swim.tsv
data/tradeoff-swim.tsv: tests/bench/tradeoff-swim.sh tests/scenes/swim_small.cfg bin/snapdisk
	@mkdir -p data
	bash tests/bench/tradeoff-swim.sh > $@.tmp && mv $@.tmp $@

# the same knobs on fig 10's own disk at draft quality (n_B = 24, three cycles of 2 x 50 steps)
tradeoff-swim: data/tradeoff-swim-fig10-draft.tsv
data/tradeoff-swim-fig10-draft.tsv: tests/bench/tradeoff-swim.sh figures/fig-10/scene.cfg bin/snapdisk
	bash tests/bench/tradeoff-swim.sh figures/fig-10/scene.cfg --quality draft > $@.tmp && mv $@.tmp $@

# Kernel rates (pairs per second, gradients per second), with the plain reference loop measured in
# the same run; written to data/bench.tsv as well.
# Then the cost of each stage against N up to n_B = 240 with fitted exponents, and whole runs as rates
# (tests/bench/bench-runs.sh: a 9-bead cycle, a disk swelling cycle at n_B = 60, fig-5 sweep points).
bench: bin/bench bin/snapdisk
	@mkdir -p data
	{ ./bin/bench && bash tests/bench/bench-runs.sh; } | tee data/bench.tsv.tmp && mv data/bench.tsv.tmp data/bench.tsv

# Speed against accuracy (not part of `all`; ~4 min): the cheap headline observables against each
# knob on its own, with costs (tests/bench/tradeoff.sh), the converged values, errors and observed orders
# (tests/bench/tradeoff-analyse.awk) and the error-against-cost plot (with make tradeoff-swim's table
# when it exists).
tradeoff: data/tradeoff.tsv figures/tradeoff/tradeoff.pdf figures/tradeoff/tradeoff.png
data/tradeoff-runs.tsv: tests/bench/tradeoff.sh figures/fig-8/scene.cfg figures/fig-13/scene.cfg bin/snapdisk
	@mkdir -p data
	bash tests/bench/tradeoff.sh > $@.tmp && mv $@.tmp $@
data/tradeoff.tsv: data/tradeoff-runs.tsv tests/bench/tradeoff-analyse.awk
	awk -f tests/bench/tradeoff-analyse.awk $< > $@.tmp && mv $@.tmp $@
figures/tradeoff/tradeoff.pdf figures/tradeoff/tradeoff.png &: figures/tradeoff/plot.gp figures/common.gp data/tradeoff.tsv $(wildcard data/tradeoff-swim.tsv)
	gnuplot -e "out='figures/tradeoff/tradeoff.tmp'" figures/tradeoff/plot.gp
	mv figures/tradeoff/tradeoff.tmp.pdf figures/tradeoff/tradeoff.pdf
	mv figures/tradeoff/tradeoff.tmp.png figures/tradeoff/tradeoff.png

# make test-targets: every target of docs/targets.md's table built at draft quality, each by its own
# make (tests/regress/targets-check.sh; the checks, benchmarks, fuzzers and installers are named there as
# left out). CI runs it before make test.
test-targets: $(BIN)/snapdisk
	bash tests/regress/targets-check.sh

# make golden REF=COMMIT: every draft run of tests/regress/machine/runs.tsv with REF's program and with this
# tree's, compared with h5diff but for the attributes that record the run (tests/regress/golden-check.sh):
# the check for a change that must leave every output as it was. Not part of make test.
REF ?= HEAD
golden: $(BIN)/snapdisk
	bash tests/regress/golden-check.sh $(REF)

# make costs: the cost table of a make all of QUALITY from its runs' wall_time_s, grouped by figure,
# with the critical path and a two-slot schedule (tests/bench/costs.sh) -> data/QUALITY/costs.md;
# make costs-doc puts the draft table into docs/targets.md (#make-costs). Reads the outputs; runs nothing.
.PHONY: costs cost costs-doc
costs:
	@mkdir -p $(DATA)
	bash tests/bench/costs.sh $(QUALITY) > $(DATA)/costs.md.tmp && mv $(DATA)/costs.md.tmp $(DATA)/costs.md
	@cat $(DATA)/costs.md
cost: costs
costs-doc:
	bash tests/bench/costs.sh draft --into docs/targets.md

# make test-thermal: the first-passage check of the Kramers-Langer rates with 100 trajectories per
# set at the draft mesh, one ensemble run per set (tests/regress/thermal-check.sh). Not part of make test, whose
# brownian suite runs 60 at 3 k_BT.
test-thermal: bin/snapdisk
	bash tests/regress/thermal-check.sh

test: $(BIN)/snapdisk $(BIN)/run_tests
	@$(SAN_ENV) SD_BIN=$(BIN)/snapdisk SD_RUN_TESTS=$(BIN)/run_tests bash tests/run.sh

# The client tests: real programs that users run on our outputs. Their Debian packages (ParaView,
# Xvfb, h5py; Slurm, munge) are in env/packages-clients.txt, installed only for these targets.
build/.setup-clients: env/packages-clients.txt env/setup.sh
	bash env/setup.sh env/packages-clients.txt
	@mkdir -p build && touch $@

# make test-clients: ParaView opens every XDMF descriptor of the draft outputs (make xdmf), steps
# through every time step and checks points, arrays and ranges against the HDF5 file; any reader
# error or warning fails it (tests/clients/paraview-check.sh). One rendered frame per file for a person to
# look at: build/test-clients/fig-N.png.
test-clients: bin/snapdisk build/.setup-clients
	$(MAKE) --no-print-directory QUALITY=draft xdmf
	bash tests/clients/paraview-check.sh build/test-clients $(foreach n,$(XDMF_FIGS),data/draft/fig-$(n).xmf)

# make test-cluster: a one-node Slurm cluster (munge, slurmctld, slurmd) in a temporary directory;
# a copy of the pipeline runs `make -j4 QUALITY=draft LAUNCH='srun -n1 -c1'` on figures of every
# task kind, every run must be a completed Slurm job and h5diff-identical to a local run of the
# same command; the daemons are stopped by pid (tests/clients/cluster-check.sh).
test-cluster: bin/snapdisk build/.setup-clients
	bash tests/clients/cluster-check.sh bin/snapdisk

# make fuzz: libFuzzer (clang) with ASan+UBSan on the scene parser for FUZZ_SECONDS, seeded with
# every scene we have; the dictionary comes from the key table. A crash is written to
# build/fuzz/crashes/; fix it and keep the input in tests/fuzz/regress/ (make test replays those).
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
FUZZ_SEEDS := $(wildcard figures/*/*.cfg tests/scenes/*.cfg tests/scenes/bad/*.cfg tests/fuzz/regress/*)
.PHONY: fuzz
build/fuzz/fuzz_scene: tests/fuzz/fuzz_scene.c src/io/scene.c src/io/io.c src/io/scene.h src/io/io.h build/.setup
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c17 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -g -O1 -fsanitize=fuzzer,address,undefined \
	  $(SRC_INC) $(shell pkg-config --cflags $(H5PKG) libconfig) tests/fuzz/fuzz_scene.c src/io/scene.c src/io/io.c -o $@ $(shell pkg-config --libs $(H5PKG) libconfig)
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
# tests/fuzz/regress-h5/ (make test replays it in-process, tests/unit/test_h5damaged.c).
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
build/fuzz/fuzz_h5: tests/fuzz/fuzz_h5.c src/io/io.c src/tools/xdmf_cmd.c src/io/readguard.c src/io/io.h src/io/readguard.h build/.setup
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c17 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -g -O1 -fsanitize=fuzzer,address,undefined \
	  $(SRC_INC) $(shell pkg-config --cflags $(H5PKG)) tests/fuzz/fuzz_h5.c src/io/io.c src/tools/xdmf_cmd.c src/io/readguard.c -o $@ $(shell pkg-config --libs $(H5PKG)) -lm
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
