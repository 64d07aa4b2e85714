# The figures: scene -> HDF5 -> text exports and results -> plots (included by the Makefile).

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
#   eps-area      the other reading of eps (model choice 1, docs/model-choices.md): 5e-8 per unit area;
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
# a root attribute (a scene parameter) of an output; h5attr_all: with every digit (%.17g)
h5attr = $$(h5dump -a /$(2) $(1) | awk '/\(0\)/ {print $$2; exit}')
h5attr_all = $$(h5dump -m %.17g -a /$(2) $(1) | awk '/\(0\)/ {print $$2; exit}')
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
# (the same releases: runs of fraction 0 and 1 of their own give results equal to theirs in every
# digit at draft and paper quality); the seven inner fractions are runs of their own.
FIGREL_F := 0 0.125 0.25 0.375 0.5 0.625 0.75 0.875 1
figrel_h5 = $(if $(filter 0,$(1)),$(DATA)/fig-10.h5,$(if $(filter 1,$(1)),$(DATA)/fig-10-release-max.h5,$(DATA)/fig-release-f$(1).h5))
$(DATA)/fig-release-f%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(FIG10_RUN) --set swim.release=fraction --set swim.release_fraction=$* --set swim.cycles=2
# (each row's fraction is its run's own: swim.release_fraction, 0 for swim.release = "instability", 1 for "max")
$(DATA)/fig-release.tsv: $(foreach f,$(FIGREL_F),$(call figrel_h5,$(f))) bin/snapdisk
	@printf '# fraction\talpha_release\tdz_snap[R]\tdz_com_per_cycle[R]\talpha_c_f\talpha_c3_f\tdz_max[R]\n' > $@.tmp
	set -e; for h in $(foreach f,$(FIGREL_F),$(call figrel_h5,$(f))); do r=$$(h5dump -a /swim.release $$h | awk -F'"' '/\(0\)/ {print $$2; exit}'); \
	  case $$r in instability) f=0 ;; max) f=1 ;; fraction) f=$$(h5dump -m %.17g -a /swim.release_fraction $$h | awk '/\(0\)/ {printf "%.10g", $$2; exit}') ;; \
	    *) echo "$$h: swim.release = '$$r' is not a point of the release scan" >&2; exit 1 ;; esac; \
	  ./bin/snapdisk results $$h | awk -F'\t' -v f=$$f '{v[$$1] = $$2} \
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

# make converge (not part of make all or make test): every quantity of
# figures/fig-converge/quantities.tsv at the four levels of its runs (figures/fig-converge/runs.tsv),
# CONVERGE_JOBS runs at a time, and its limit of infinite resolution (Richardson, extrapolate.awk);
# fig-converge draws each quantity against 1/level with the extrapolation.
# make converge-headline (part of make all, through the report): the same for the headline
# quantities only (quantities.tsv's column headline) and their runs, into converge-headline*.tsv.
# Both sets run into data/QUALITY/converge/ and share the runs they have in common (the same run
# at the same level is one file): make converge comes after the headline set and reuses its runs,
# so that one make never runs a file twice at once. The report takes the headline quantities from
# converge-headline-results.tsv and the others from converge-results.tsv where make converge has run.
CONVERGE_JOBS ?= 2
CONVERGE_DEPS := bin/snapdisk figures/fig-converge/converge.sh figures/fig-converge/runs.tsv figures/fig-converge/quantities.tsv \
  figures/fig-converge/extrapolate.awk figures/figures.mk figures/fig-rate/period-paper.awk data/published.tsv
$(DATA)/converge-headline.tsv $(DATA)/converge-headline-results.tsv $(DATA)/converge-headline-table.tsv &: $(CONVERGE_DEPS)
	bash figures/fig-converge/converge.sh $(QUALITY) $(CONVERGE_JOBS) headline
converge-headline: $(DATA)/converge-headline-results.tsv $(DATA)/converge-headline-table.tsv
$(DATA)/converge.tsv $(DATA)/converge-results.tsv $(DATA)/converge-table.tsv &: $(CONVERGE_DEPS) $(DATA)/converge-headline-results.tsv
	bash figures/fig-converge/converge.sh $(QUALITY) $(CONVERGE_JOBS)
figures/fig-converge/$(QUALITY)/fig-converge.pdf figures/fig-converge/$(QUALITY)/fig-converge.png &: figures/fig-converge/plot.gp figures/common.gp \
    $(DATA)/converge.tsv $(DATA)/converge-results.tsv
	@mkdir -p figures/fig-converge/$(QUALITY)
	awk -F'\t' -f figures/fig-converge/panels.awk $(DATA)/converge.tsv $(DATA)/converge-results.tsv > $(DATA)/converge-plot.dat.tmp && mv $(DATA)/converge-plot.dat.tmp $(DATA)/converge-plot.dat
	gnuplot -e "data='$(DATA)'; out='figures/fig-converge/$(QUALITY)/fig-converge.tmp'; quality='$(QUALITY)'" figures/fig-converge/plot.gp
	mv figures/fig-converge/$(QUALITY)/fig-converge.tmp.pdf figures/fig-converge/$(QUALITY)/fig-converge.pdf
	mv figures/fig-converge/$(QUALITY)/fig-converge.tmp.png figures/fig-converge/$(QUALITY)/fig-converge.png
converge fig-converge: figures/fig-converge/$(QUALITY)/fig-converge.pdf figures/fig-converge/$(QUALITY)/fig-converge.png

# fig-rate (not in the paper): fig 10's disk under the dynamic protocol (swim.integrator = "dynamic":
# alpha(t) over the period T = swim.T_sw, the whole cycle integrated by BDF, the snap where the
# dynamics makes it) against T [eta R / k_out]. Series: scan (the scene's bias swim.bias), lowbias
# (RATE_LOWBIAS: the delay past alpha_c,f itself), bias (the scene's, RATE_LOWBIAS and RATE_BIAS_B at
# T = RATE_BIAS_T), eps0 (no attraction: the lag alone), seed (a one-time seed of RATE_SEED instead
# of a bias: remembered at T = 1e5, erased by the integration's own errors at 1e6), sine (the other
# profile, T = RATE_SINE_T), modes (the bias spread over the flat state's eight lowest modes at
# alpha_c,f: which shape wins). RATE_TRACE: the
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
RATE_LOWBIAS := 1e-10
RATE_SEED := 1e-3
RATE_BIAS_T := 1e7
RATE_BIAS_B := 1e-4 1e-8
RATE_SINE_T := 1e7
RATE_MODES_T := $(if $(filter paper,$(QUALITY)),1e4 1e6,1e3 1e5 1e8)
RATE_TRACE := 1e3 1e5 1e8
# The fast end (T below 1e4 at 3 periods a decade, 1-2-5, down to where the stroke from rest no
# longer snaps) in two strokes: from rest (rest: each cycle followed by a rest of RATE_REST at alpha =
# 1, long enough for the shape to return to the rest state to 1e-7 R: one cycle is the stroke) and
# periodic (periodic: back to back for up to RATE_PCYCLES cycles, until one repeats; where none does,
# the results give the later cycles' spread). The periodic series also reads the scan's runs at 1e3
# and 1e4. RATE_STAR_TOL: the bisection for T* (figures/fig-rate/star.sh) stops at a bracket of this
# ratio - 1 (T*'s error is half of it). restb (draft): the stroke from rest at ten times the bias,
# bisected again, T*'s dependence on the bias (the swimdyn test checks it too). sinerest (draft): the
# sine profile from rest. nf: the periodic stroke at RATE_NF_T, where the dome never flattens, at half the
# BDF tolerance (tol, draft) and at n_B = RATE_NF_NB (nb). At paper quality (a cycle at n_B = 60
# costs 5-15 s; docs/targets.md has the cost) the stroke from rest runs from 50, where it no longer
# snaps, to 5e3; the periodic series runs from 50 to 200 around its largest net (its net is smooth
# beyond, and the scan's 1e3 and 1e4 continue it), bounded at 8 cycles; the bisection stops at a
# bracket of 1.2 (T* to 10 %).
ifeq ($(QUALITY),paper)
RATE_REST_T := 50 100 200 500 1e3 2e3 5e3
RATE_PER_T := 50 100 200
RATE_PCYCLES := 8
RATE_STAR_TOL := 0.2
RATE_RESTB_T :=
RATE_SINEREST_T :=
RATE_NF_T := 100
RATE_NF_NB := 40
RATE_NF_RUNS := nfnb
else
RATE_REST_T := 20 30 50 70 100 150 200 300 500 700 1e3 2e3 5e3 1e4 1e5
RATE_PER_T := 7 10 12 15 17 20 30 50 70 100 150 200 300 500 700 2e3 5e3
RATE_PCYCLES := 24
RATE_STAR_TOL := 0.01
RATE_RESTB_T := 50 100
RATE_SINEREST_T := 30 50 70 100 200
RATE_NF_T := 30
RATE_NF_NB := 32
RATE_NF_RUNS := nftol nfnb
endif
RATE_REST := 2000
RATE_RESTB := 1e-5
# (RATE_KEYS: the dynamic protocol's keys, also those of make converge's run swim-rate-Y10kPa)
RATE_KEYS := --set swim.permeability=false --set swim.integrator=dynamic --set swim.snap_tol=1e-12 --set swim.cycles=6 \
  --set swim.snap_frame_dt=0 --set swim.steps=50
RATE_RUN = $(LAUNCH) ./bin/snapdisk run figures/fig-10/scene.cfg -o $@ --quality $(QUALITY) $(RATE_KEYS)
# the paper's swelling period at Y = 10 kPa in eta R / k_out, from data/published.tsv (the value of
# fig-rate-results.tsv's period_paper_Y10kPa): make converge's headline run swim-rate-Y10kPa
RATE_T_PAPER_Y10KPA = $(shell awk -F'\t' -f figures/fig-rate/period-paper.awk data/published.tsv)
# make converge's noise-and-rate run swim-sweep-Y10kPa: fig-thermal's sweep w1 (the hydrogel disk's
# k_BT and ramp rate at Y = 10 kPa and 1/f_sw, counted at the saddle, carried on through the cycle) as
# SWEEP_CONV_N trajectories from alpha = 1.001 (below the fold at every level) for an alpha range of
# 0.012, the height event at 0.02 R (fixed: past alpha_c,f, where it counts, the height grows through
# it within a small fraction of the band); fig 10's alpha_max read from its scene
FIG10_AMAX = $(shell awk '/^swim *=/ && match($$0, /alpha_max *= *[0-9.eE+-]+/) {v = substr($$0, RSTART, RLENGTH); sub(/.*= */, "", v); print v}' figures/fig-10/scene.cfg)
SWEEP_CONV_N := 20
SWEEP_CONV_KEYS = --set swim.permeability=false --set swim.integrator=brownian --set fluid.trajectories=$(SWEEP_CONV_N) \
  --set fluid.alpha=1.001 --set fluid.alpha_rate=$(shell awk -v a=$(FIG10_AMAX) -v T=$(RATE_T_PAPER_Y10KPA) 'BEGIN {printf "%.10g", 2 * (a - 1) / T}') \
  --set fluid.kT=$(shell awk -v e=$$(bash figures/fig-thermal/hydrogel.sh energy_kT 10) 'BEGIN {printf "%.10g", 1 / e}') --set fluid.dt=2 \
  --set fluid.duration=$(shell awk -v a=$(FIG10_AMAX) -v T=$(RATE_T_PAPER_Y10KPA) 'BEGIN {printf "%.10g", 0.012 / (2 * (a - 1) / T)}') \
  --set fluid.escape_dz=0.02 --set fluid.stop_at_escape=true --set fluid.escape=saddle --set fluid.carry=true --set fluid.drift_hold=true \
  --set fluid.sample_dt=1e9 --set relax.seed=6000
$(DATA)/fig-rate-scan-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$*
$(DATA)/fig-rate-lowbias-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set swim.bias=$(RATE_LOWBIAS)
$(DATA)/fig-rate-bias-b%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$(RATE_BIAS_T) --set swim.bias=$*
$(DATA)/fig-rate-eps0-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set frame.epsilon=0
$(DATA)/fig-rate-seed-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set swim.imperfection=seed --set swim.bias=$(RATE_SEED)
$(DATA)/fig-rate-modes-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set swim.bias_modes=8
$(DATA)/fig-rate-sine.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$(RATE_SINE_T) --set swim.profile=sine
$(DATA)/fig-rate-scan-T%-swim.dat: $(DATA)/fig-rate-scan-T%.h5 bin/snapdisk
	./bin/snapdisk export $< swim > $@.tmp && mv $@.tmp $@
RATE_REST_RUN = $(RATE_RUN) --set swim.rest=$(RATE_REST) --set swim.cycles=1
$(DATA)/fig-rate-rest-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_REST_RUN) --set swim.T_sw=$*
$(DATA)/fig-rate-restb-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_REST_RUN) --set swim.T_sw=$* --set swim.bias=$(RATE_RESTB)
$(DATA)/fig-rate-sinerest-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_REST_RUN) --set swim.T_sw=$* --set swim.profile=sine
$(DATA)/fig-rate-periodic-T%.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$* --set swim.cycles=$(RATE_PCYCLES)
$(DATA)/fig-rate-nf-tol.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$(RATE_NF_T) --set swim.cycles=$(RATE_PCYCLES) --set swim.snap_tol=5e-13
$(DATA)/fig-rate-nf-nb.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(RATE_RUN) --set swim.T_sw=$(RATE_NF_T) --set swim.cycles=$(RATE_PCYCLES) --set mesh.n_B=$(RATE_NF_NB)
$(DATA)/fig-rate-periodic-T%-swim.dat: $(DATA)/fig-rate-periodic-T%.h5 bin/snapdisk
	./bin/snapdisk export $< swim > $@.tmp && mv $@.tmp $@
# T* by bisection (the stroke from rest, at the scene's bias and at RATE_RESTB)
$(DATA)/fig-rate-star-rest.tsv: figures/fig-rate/star.sh $(foreach T,$(RATE_REST_T),$(DATA)/fig-rate-rest-T$(T).h5)
	bash figures/fig-rate/star.sh $@ $(DATA)/fig-rate-star-rest $(RATE_STAR_TOL) $(filter %.h5,$^) -- $(RATE_REST_RUN) --quiet
$(DATA)/fig-rate-star-restb.tsv: figures/fig-rate/star.sh $(foreach T,$(RATE_RESTB_T),$(DATA)/fig-rate-restb-T$(T).h5)
	bash figures/fig-rate/star.sh $@ $(DATA)/fig-rate-star-restb $(RATE_STAR_TOL) $(filter %.h5,$^) -- $(RATE_REST_RUN) --quiet --set swim.bias=$(RATE_RESTB)
RATE_STARS := $(DATA)/fig-rate-star-rest.tsv $(if $(RATE_RESTB_T),$(DATA)/fig-rate-star-restb.tsv)
# the runs as series:file, the bias series in decreasing bias (results.sh reads each run's period and
# bias from its own attributes)
RATE_RUNS := $(foreach T,$(RATE_SCAN_T),scan:$(DATA)/fig-rate-scan-T$(T).h5) \
  $(foreach T,$(RATE_LOWB_T),lowbias:$(DATA)/fig-rate-lowbias-T$(T).h5) \
  bias:$(DATA)/fig-rate-bias-b$(word 1,$(RATE_BIAS_B)).h5 bias:$(DATA)/fig-rate-scan-T$(RATE_BIAS_T).h5 \
  bias:$(DATA)/fig-rate-bias-b$(word 2,$(RATE_BIAS_B)).h5 bias:$(DATA)/fig-rate-lowbias-T$(RATE_BIAS_T).h5 \
  $(foreach T,$(RATE_EPS0_T),eps0:$(DATA)/fig-rate-eps0-T$(T).h5) $(foreach T,$(RATE_SEED_T),seed:$(DATA)/fig-rate-seed-T$(T).h5) sine:$(DATA)/fig-rate-sine.h5 \
  $(foreach T,$(RATE_MODES_T),modes:$(DATA)/fig-rate-modes-T$(T).h5) \
  $(foreach T,$(RATE_REST_T),rest:$(DATA)/fig-rate-rest-T$(T).h5) $(foreach T,$(RATE_PER_T),periodic:$(DATA)/fig-rate-periodic-T$(T).h5) \
  $(foreach T,$(RATE_RESTB_T),restb:$(DATA)/fig-rate-restb-T$(T).h5) $(foreach T,$(RATE_SINEREST_T),sinerest:$(DATA)/fig-rate-sinerest-T$(T).h5) \
  periodic:$(DATA)/fig-rate-scan-T1e3.h5 periodic:$(DATA)/fig-rate-scan-T1e4.h5 \
  $(if $(filter nftol,$(RATE_NF_RUNS)),nftol:$(DATA)/fig-rate-nf-tol.h5) nfnb:$(DATA)/fig-rate-nf-nb.h5
RATE_H5 := $(foreach r,$(RATE_RUNS),$(lastword $(subst :, ,$(r))))
$(DATA)/fig-rate.tsv $(DATA)/fig-rate-results.tsv &: figures/fig-rate/results.sh $(sort $(RATE_H5)) $(DATA)/fig-10-results.tsv $(DATA)/fig-10-cycles2.h5 data/published.tsv bin/snapdisk \
    $(RATE_STARS)
	RATE_NF_T=$(RATE_NF_T) RATE_REST=$(RATE_REST) RATE_RESTB=$(RATE_RESTB) RATE_NF_NB=$(RATE_NF_NB) RATE_PCYCLES=$(RATE_PCYCLES) RATE_STARS='$(RATE_STARS)' bash figures/fig-rate/results.sh $(DATA) $(DATA)/fig-rate.tsv $(DATA)/fig-rate-results.tsv $(RATE_RUNS)
figures/fig-rate/$(QUALITY)/fig-rate.pdf figures/fig-rate/$(QUALITY)/fig-rate.png &: figures/fig-rate/plot.gp figures/common.gp $(DATA)/fig-rate.tsv \
    $(DATA)/fig-rate-results.tsv $(foreach T,$(RATE_TRACE),$(DATA)/fig-rate-scan-T$(T)-swim.dat) $(DATA)/fig-rate-periodic-T$(RATE_NF_T)-swim.dat
	@mkdir -p figures/fig-rate/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-rate/$(QUALITY)/fig-rate.tmp'; quality='$(QUALITY)'; traces='$(RATE_TRACE)'; nft='$(RATE_NF_T)'" figures/fig-rate/plot.gp
	mv figures/fig-rate/$(QUALITY)/fig-rate.tmp.pdf figures/fig-rate/$(QUALITY)/fig-rate.pdf
	mv figures/fig-rate/$(QUALITY)/fig-rate.tmp.png figures/fig-rate/$(QUALITY)/fig-rate.png
fig-rate: figures/fig-rate/$(QUALITY)/fig-rate.pdf figures/fig-rate/$(QUALITY)/fig-rate.png

# fig-thermal (not in the paper): thermal snapping of fig 10's disk. The Kramers-Langer rates across
# the band (swim.integrator = "kramers") at QUALITY's mesh; releases over the saddle at fractions
# THERMAL_REL_F of the band below alpha_c,f (two cycles, as fig-10-cycles2.h5, the fraction-0 end);
# the first-passage check at the draft mesh whatever QUALITY: THERMAL_N Brownian trajectories per set
# (h2 h4 h6: barrier / k_BT = 2, 4, 6; f4: free-draining; s4, t4: longer steps), each set one ensemble
# run of figures/fig-thermal/ensemble.sh (fluid.trajectories = THERMAL_N: one set-up, the trajectories
# on the run's threads, each with its own seed), data/thermal/mfpt-SET-nN.h5. The swelling sweeps under
# the hydrogel disk's noise and ramp (w1 w2 w3, each trajectory carried on through its cycle) at the
# mesh SWEEP_NB, with the kramers run of that mesh beside them (the rates they are compared with):
# $(DATA)/fig-thermal-sweep-SET-nN.h5, N = SWEEP_N (w3, the slower ramp, and the readings g1, e1 of the
# hydrogel disk's geometry and of eps: SWEEP_N3).
THERMAL_N := $(if $(filter paper,$(QUALITY)),100,20)
SWEEP_NB := $(if $(filter paper,$(QUALITY)),40,24)
SWEEP_N := $(if $(filter paper,$(QUALITY)),100,20)
SWEEP_N3 := 20
SWEEP_RUNS := $(DATA)/fig-thermal-sweep-w1-n$(SWEEP_N).h5 $(DATA)/fig-thermal-sweep-w2-n$(SWEEP_N).h5 $(DATA)/fig-thermal-sweep-w3-n$(SWEEP_N3).h5 \
  $(DATA)/fig-thermal-sweep-g1-n$(SWEEP_N3).h5 $(DATA)/fig-thermal-sweep-e1-n$(SWEEP_N3).h5
# (the draft mesh's runs whatever QUALITY: one directory for both qualities and make test-thermal)
THERMAL_DIR := data/thermal
THERMAL_SETS := h2 h4 h6 f4 s4 t4
THERMAL_REL_F := 0.02 0.1 0.25 0.5 0.75 0.95
THERMAL_MFPT := $(foreach s,$(THERMAL_SETS),$(THERMAL_DIR)/mfpt-$(s)-n$(THERMAL_N).h5)
KL_RUN = $(LAUNCH) ./bin/snapdisk run figures/fig-10/scene.cfg -o $@ --set swim.permeability=false --set swim.integrator=kramers
$(DATA)/fig-thermal-kramers.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(KL_RUN) --quality $(QUALITY)
$(THERMAL_DIR)/kl-small.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(KL_RUN) --quality draft
$(THERMAL_DIR)/kl-small-at.h5: $(THERMAL_DIR)/kl-small.h5
	$(KL_RUN) --quality draft --set fluid.alpha=$$(./bin/snapdisk results $< | awk -F'\t' '$$1 == "alpha_prefactor_max" {print $$2}')
$(THERMAL_DIR)/mfpt-%.h5: $(THERMAL_DIR)/kl-small-at.h5 figures/fig-thermal/ensemble.sh
	$(LAUNCH) bash figures/fig-thermal/ensemble.sh $* $< $@
$(DATA)/fig-thermal-kramers-sweep.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(KL_RUN) --quality $(QUALITY) --set mesh.n_B=$(SWEEP_NB)
$(DATA)/fig-thermal-sweep-w%.h5: $(DATA)/fig-thermal-kramers-sweep.h5 figures/fig-thermal/ensemble.sh
	$(LAUNCH) bash figures/fig-thermal/ensemble.sh w$* $< $@ $(QUALITY) $(SWEEP_NB)
# first passages at fixed alpha in the upper band (barriers of a few k_BT or less) at the sweeps' mesh and
# the hydrogel disk's k_BT at 10 kPa (r1a..r1d) and 100 kPa (r2a..r2d): the rate measured where the
# harmonic formula is outside its range, FPT_N trajectories each
FPT_N := 20
FPT_RUNS := $(foreach s,r1a r1b r1c r1d r2a r2b r2c r2d,$(DATA)/fig-thermal-fpt-$(s)-n$(FPT_N).h5)
$(DATA)/fig-thermal-fpt-%.h5: $(DATA)/fig-thermal-kramers-sweep.h5 figures/fig-thermal/ensemble.sh
	$(LAUNCH) bash figures/fig-thermal/ensemble.sh $* $< $@ $(QUALITY) $(SWEEP_NB)
# the hydrogel disk at its own geometry (gamma_FvK of figures/fig-thermal/hydrogel.sh): its band at the sweeps' mesh, its sweep g1
$(DATA)/fig-thermal-hg-kramers-sweep.h5: figures/fig-10/scene.cfg bin/snapdisk figures/fig-thermal/hydrogel.sh data/published.tsv
	@mkdir -p $(@D)
	$(KL_RUN) --quality $(QUALITY) --set mesh.n_B=$(SWEEP_NB) --set material.gamma_FvK=$$(bash figures/fig-thermal/hydrogel.sh gamma)
$(DATA)/fig-thermal-sweep-g%.h5: $(DATA)/fig-thermal-hg-kramers-sweep.h5 figures/fig-thermal/ensemble.sh figures/fig-thermal/hydrogel.sh
	$(LAUNCH) bash figures/fig-thermal/ensemble.sh g$* $< $@ $(QUALITY) $(SWEEP_NB)
# the other reading of eps (5e-8 per unit area, as fig-10-eps-area): its band at the sweeps' mesh, its sweep e1
$(DATA)/fig-thermal-eps-kramers-sweep.h5: figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(KL_RUN) --quality $(QUALITY) --set mesh.n_B=$(SWEEP_NB) --set frame.epsilon=5e-8
$(DATA)/fig-thermal-sweep-e%.h5: $(DATA)/fig-thermal-eps-kramers-sweep.h5 figures/fig-thermal/ensemble.sh
	$(LAUNCH) bash figures/fig-thermal/ensemble.sh e$* $< $@ $(QUALITY) $(SWEEP_NB)
# the release at alpha_c,f - F (alpha_c,f - alpha_c3,f), the band from the kramers run
$(DATA)/fig-thermal-rel-f%.h5: $(DATA)/fig-thermal-kramers.h5
	$(FIG10_RUN) --set swim.cycles=2 --set swim.periodic=false --set swim.release=alpha \
	  --set swim.release_alpha=$$(./bin/snapdisk results $< | awk -F'\t' -v f=$* '{v[$$1] = $$2} END {printf "%.12f", v["alpha_c_f"] - f * v["band_width"]}')
# The hydrogel disk at its own geometry (model choice 19, docs/model-choices.md): fig 10's disk at
# gamma_FvK = 12 (1 - nu^2) (R/h)^2 of data/published.tsv's disk (R = diameter / 2, h, nu = 1/3 of the
# spring network), computed by figures/fig-thermal/hydrogel.sh, in the four readings fig 10's disk has:
#   hg-kramers      the Kramers-Langer run: the band alpha_c3,f .. alpha_c,f and its barriers;
#   hg-instability  released at alpha_c,f (two integrated cycles, as fig-10-cycles2.h5);
#   hg-release-max  released at alpha_max (two integrated cycles);
#   hg-rate-YNkPa   the dynamic protocol at the paper's period 1/f_sw in eta R / k_out of Y = N kPa (as
#                   fig-rate's runs: RATE_RUN), for each published Y (HG_Y).
# fig-thermal-hg-results.tsv (figures/fig-thermal/hg-results.sh) reads them.
HG := bash figures/fig-thermal/hydrogel.sh
HG_Y := $(shell $(HG) young_kPa)
HG_GAMMA_SET = g=$$($(HG) gamma) && echo "gamma_FvK = $$g (figures/fig-thermal/hydrogel.sh gamma)" &&
HG_DEPS := figures/fig-10/scene.cfg bin/snapdisk figures/fig-thermal/hydrogel.sh data/published.tsv
HG_H5 := $(addprefix $(DATA)/fig-thermal-hg-,kramers.h5 instability.h5 release-max.h5 $(foreach y,$(HG_Y),rate-Y$(y)kPa.h5))
$(DATA)/fig-thermal-hg-kramers.h5: $(HG_DEPS)
	@mkdir -p $(@D)
	$(HG_GAMMA_SET) $(KL_RUN) --quality $(QUALITY) --set material.gamma_FvK=$$g
$(DATA)/fig-thermal-hg-instability.h5: $(HG_DEPS)
	@mkdir -p $(@D)
	$(HG_GAMMA_SET) $(FIG10_RUN) --set material.gamma_FvK=$$g --set swim.cycles=2 --set swim.periodic=false
$(DATA)/fig-thermal-hg-release-max.h5: $(HG_DEPS)
	@mkdir -p $(@D)
	$(HG_GAMMA_SET) $(FIG10_RUN) --set material.gamma_FvK=$$g --set swim.cycles=2 --set swim.periodic=false --set swim.release=max
$(DATA)/fig-thermal-hg-rate-Y%kPa.h5: $(HG_DEPS)
	@mkdir -p $(@D)
	$(HG_GAMMA_SET) T=$$($(HG) period $*) && $(RATE_RUN) --set material.gamma_FvK=$$g --set swim.T_sw=$$T
$(DATA)/fig-thermal-hg-results.tsv: figures/fig-thermal/hg-results.sh figures/fig-thermal/hydrogel.sh data/published.tsv $(HG_H5) bin/snapdisk
	bash figures/fig-thermal/hg-results.sh $(DATA) > $@.tmp && mv $@.tmp $@
THERMAL_TABLES := $(addprefix $(DATA)/fig-thermal-,rates.tsv dist.tsv snap.tsv mfpt.tsv release.tsv sweeps.tsv results.tsv)
$(THERMAL_TABLES) &: figures/fig-thermal/results.sh $(DATA)/fig-thermal-kramers.h5 $(THERMAL_DIR)/kl-small-at.h5 $(THERMAL_MFPT) \
    $(DATA)/fig-thermal-kramers-sweep.h5 $(SWEEP_RUNS) $(FPT_RUNS) figures/fig-thermal/hydrogel.sh \
    $(foreach f,$(THERMAL_REL_F),$(DATA)/fig-thermal-rel-f$(f).h5) $(DATA)/fig-10-cycles2.h5 $(DATA)/fig-10-results.tsv $(DATA)/fig-rate-results.tsv data/published.tsv
	SWEEP_FILES='$(SWEEP_RUNS)' FPT_FILES='$(FPT_RUNS)' bash figures/fig-thermal/results.sh $(DATA) $(THERMAL_DIR) $(THERMAL_N) $(THERMAL_TABLES) $(THERMAL_REL_F)
figures/fig-thermal/$(QUALITY)/fig-thermal.pdf figures/fig-thermal/$(QUALITY)/fig-thermal.png &: figures/fig-thermal/plot.gp figures/common.gp $(THERMAL_TABLES)
	@mkdir -p figures/fig-thermal/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-thermal/$(QUALITY)/fig-thermal.tmp'; quality='$(QUALITY)'" figures/fig-thermal/plot.gp
	mv figures/fig-thermal/$(QUALITY)/fig-thermal.tmp.pdf figures/fig-thermal/$(QUALITY)/fig-thermal.pdf
	mv figures/fig-thermal/$(QUALITY)/fig-thermal.tmp.png figures/fig-thermal/$(QUALITY)/fig-thermal.png
fig-thermal: figures/fig-thermal/$(QUALITY)/fig-thermal.pdf figures/fig-thermal/$(QUALITY)/fig-thermal.png $(DATA)/fig-thermal-hg-results.tsv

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
$(DATA)/fig-8-results.tsv: data/published.tsv $(DATA)/fig-8-cont-kin.h5
$(DATA)/fig-5-results.tsv $(DATA)/fig-8-results.tsv: $(DATA)/fig-%-results.tsv: $(DATA)/fig-%.h5 $(DATA)/fig-%-cont.h5 bin/snapdisk
	{ ./bin/snapdisk results $(DATA)/fig-$*.h5 && ./bin/snapdisk results $(DATA)/fig-$*-cont.h5 | \
	    awk -F'\t' -v OFS='\t' -v keys='$(CONT_KEYS_$*)' -v f=fig-$*-cont.h5 'BEGIN {n = split(keys, k, " "); for (i = 1; i <= n; i++) want[k[i]] = 1} \
	      $$1 in want {if ($$4 ~ /^the same/) $$4 = "located on the continued flat branch (" f ")"; print}'; } > $@.tmp
	if [ $* = 8 ]; then awk -F'\t' 'FNR == NR {p[$$1] = $$2; next} $$1 == "barrier_flat_max" {b = $$2} END { \
	    R = p["hydrogel_diameter"] / 2 * 1e-6; h = p["hydrogel_thickness"] * 1e-6; kT = 1.380649e-23 * p["water_T"]; \
	    ul = sqrt(3) / 2 * p["hydrogel_Y3D_low"] * h * R * R / kT; uh = sqrt(3) / 2 * p["hydrogel_Y3D_high"] * h * R * R / kT; \
	    printf "barrier_kT_unit_hydrogel\t%.10g\tk_B T\tthe energy unit k_out R^2 for the hydrogel disk (R = %g um, h = %g um), Y = %g kPa, k_B T at the water temperature %g K\n", ul, R * 1e6, h * 1e6, p["hydrogel_Y3D_low"] / 1e3, p["water_T"]; \
	    printf "barrier_kT_unit_hydrogel_Y%gkPa\t%.10g\tk_B T\tthe same at Y = %g kPa\n", p["hydrogel_Y3D_high"] / 1e3, uh, p["hydrogel_Y3D_high"] / 1e3; \
	    printf "barrier_kT_hydrogel\t%.6g\tk_B T\tbarrier_flat_max for the hydrogel disk, Y = %g kPa\n", b * ul, p["hydrogel_Y3D_low"] / 1e3; \
	    printf "barrier_kT_hydrogel_Y%gkPa\t%.6g\tk_B T\tthe same at Y = %g kPa\n", p["hydrogel_Y3D_high"] / 1e3, b * uh, p["hydrogel_Y3D_high"] / 1e3}' \
	    data/published.tsv $@.tmp >> $@.tmp2 && cat $@.tmp2 >> $@.tmp && rm -f $@.tmp2 && \
	  ./bin/snapdisk results $(DATA)/fig-8-cont-kin.h5 | awk -F'\t' -v OFS='\t' -v r=$(call h5attr_all,$(DATA)/fig-8-cont-kin.h5,material.k_in_over_k_out) \
	    -v e=$(call h5attr_all,$(DATA)/fig-8-cont-kin.h5,frame.epsilon) '$$1 == "alpha_c_f" || $$1 == "alpha_c3_f_fold" || $$1 == "barrier_flat_max" \
	    {x = sprintf("%.6g", e / r); sub(/e-0/, "e-", x); $$1 = $$1 "_kin"; $$4 = $$4 sprintf(", the material of fig 5 (k_in/k_out = %.6g, eps = %s k_in)", r, x); print}' >> $@.tmp; fi
	mv $@.tmp $@

# a key of a scene file's top-level group: $(call scene_key,FILE,GROUP,KEY) (a group written on one
# line, "GROUP = { ... KEY = VALUE; ... };", as the scenes write theirs)
scene_key = $(or $(shell sed -n 's/^$(2) = {\(.*[ {]\)\{0,1\}$(3) = \([^;]*\);.*/\2/p' $(1)),$(error $(1): no $(2).$(3)))
# fig 8 read as "the same system as fig 5" (the paper's text): fig 5's k_in/k_out and the caption's
# eps (fig 8's scene) per k_in, i.e. k_in/k_out x eps per area in k_out (the scene reads one
# material, k_in = k_out)
FIG8_KIN_RATIO = $(call scene_key,figures/fig-5/scene.cfg,material,k_in_over_k_out)
FIG8_KIN_EPS = $(call scene_key,figures/fig-8/scene.cfg,frame,epsilon)
$(DATA)/fig-8-cont-kin.h5: figures/fig-8/scene.cfg figures/fig-5/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set sweep.method=continuation \
	  --set material.k_in_over_k_out=$(FIG8_KIN_RATIO) --set frame.epsilon=$$(awk 'BEGIN {printf "%.8g", $(FIG8_KIN_RATIO) * $(FIG8_KIN_EPS)}')

$(DATA)/fig-8-cont-eps-%.h5: figures/fig-8/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set sweep.method=continuation --set frame.epsilon=$* --set sweep.d_alpha=$(FIG8_EPS_DALPHA)

$(DATA)/fig-8-cont-eps-table.tsv: $(DATA)/fig-8-cont.h5 $(foreach e,$(FIG8_EPS),$(DATA)/fig-8-cont-eps-$(e).h5) bin/snapdisk
	@rm -f $@.rows; printf '# epsilon[k_out]\talpha_c_f\talpha_c3_f_fold\tbarrier_flat_max[k_out R^2]\tbarrier_dome_max[k_out R^2]\n' > $@.tmp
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
# gamma_FvK(h) = 12 (1 - nu^2) / h^2 (nu = 1/3) and alpha_max(h), as awk expressions in h: the one place
# of each formula (the runs get them through FIG11_SET; the tables read them back from each run's
# attributes, and evaluate them here only for a thickness without a run)
FIG11_GAMMA := 12 * (1 - 1 / 9.0) / (h * h)
FIG11_AMAX := 1 + 0.1 * (h / 0.1) ^ 2
fig11_eval = $$(awk -v h=$(1) 'BEGIN {printf "%.8g", $(2)}')
FIG11_SET = --set material.gamma_FvK=$(call fig11_eval,$(1),$(FIG11_GAMMA)) \
	  --set swim.alpha_max=$(call fig11_eval,$(1),$(FIG11_AMAX))
# A disk whose snap cannot be followed on its mesh (a triangle collapsing during the snap) is a reading
# to report, not a broken pipeline: snapdisk writes RUN.h5 with results/outcome = mesh_folded (and
# results/outcome_message, the reason) and exits 3; the run is then done like any other, so make does
# not retry it until the scene or the program changes, and the table gives that thickness NaN (make
# prints the reason). Any other failure stops make.
# (FIG11_OUTCOME FILE NAME: the string result NAME of FILE, from `snapdisk results`)
FIG11_OUTCOME = ./bin/snapdisk results $(1) | awk -F'\t' '$$1 == "$(2)" {print $$2}'
FIG11_RUN = echo $(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) $(call FIG11_SET,$*) $(1); \
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) $(call FIG11_SET,$*) $(1); rc=$$?; \
	if [ $$rc -eq 3 ] && [ "$$($(call FIG11_OUTCOME,$@,outcome))" = mesh_folded ]; then \
	  echo "fig 11: $@: no reading: $$($(call FIG11_OUTCOME,$@,outcome_message))" >&2; exit 0; fi; \
	exit $$rc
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
	  if [ "$$$$(./bin/snapdisk results $$$$f | awk -F'\t' '$$$$1 == "outcome" {print $$$$2}')" = mesh_folded ]; then \
	    echo "fig 11: h = $$$$h has no reading: $$$$(./bin/snapdisk results $$$$f | awk -F'\t' '$$$$1 == "outcome_message" {print $$$$2}')" >&2; \
	    awk -v h=$$$$h 'BEGIN {printf "%s\t%.8g\t%.8g\tNaN\tNaN\tNaN\tNaN\tNaN\tNaN\tNaN\n", h, $(FIG11_GAMMA), $(FIG11_AMAX)}' >> $$@.tmp; continue; fi; \
	  ./bin/snapdisk export $$$$f cycles | awk '!/^#/ {c[$$$$1] = $$$$2} END {printf "%s\t%s", c[1], c[2]}' > $$@.row; \
	  ./bin/snapdisk results $$$$f | awk -F'\t' -v h=$$$$h -v row="$$$$(cat $$@.row)" -v g="$$$$(h5dump -m %.17g -a /material.gamma_FvK $$$$f | awk '/\(0\)/ {print $$$$2; exit}')" \
	    -v am="$$$$(h5dump -m %.17g -a /swim.alpha_max $$$$f | awk '/\(0\)/ {print $$$$2; exit}')" '{v[$$$$1] = $$$$2} END {split(row, r, "\t"); \
	    printf "%s\t%.8g\t%.8g\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", h, g, am, \
	      v["dz_snap"], v["dz_com_per_cycle"], r[1], r[2], v["alpha_snap"], v["dz_max"], v["alpha_c_f"]}' >> $$@.tmp; \
	done; rm -f $$@.row
	mv $$@.tmp $$@
endef
$(eval $(call fig11_table,))
$(eval $(call fig11_table,-max))
$(DATA)/fig-11-bead9.tsv: $(foreach d,$(FIG11_DZ),$(DATA)/fig-11-dz$(d).h5) bin/snapdisk
	@printf '# dz[R]\tdz_com_per_cycle[R]\n' > $@.tmp
	for f in $(filter %.h5,$^); do ./bin/snapdisk results $$f | awk -F'\t' -v d=$(call h5attr_all,$$f,beads9.dz) '$$1 == "dz_com_per_cycle" {printf "%.10g\t%s\n", d, $$2}' >> $@.tmp; done
	mv $@.tmp $@
# the fits (gnuplot's nonlinear least squares) write the results; one gnuplot run draws both outputs
$(DATA)/fig-11-results.tsv figures/fig-11/$(QUALITY)/fig-11.pdf figures/fig-11/$(QUALITY)/fig-11.png &: figures/fig-11/plot.gp figures/common.gp data/published.tsv \
    $(DATA)/fig-11-disk.tsv $(DATA)/fig-11-disk-max.tsv $(DATA)/fig-11-bead9.tsv
	@mkdir -p figures/fig-11/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-11/$(QUALITY)/fig-11.tmp'; quality='$(QUALITY)'; res='$(DATA)/fig-11-results.tsv.tmp'; \
	  pubc=$$(awk -F'\t' '$$1 == "fig11_prefactor_c" {print $$2}' data/published.tsv)" figures/fig-11/plot.gp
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

# Table 1 (gamma) comes from the same flow run as fig 14, and its disk's state 3 also read at
# alpha_max (flow.state3 = "alpha_max": the dome as deswelling begins, the paper's "beginning of
# phase 3->1"; the scene's state 3 is the first instant of the snap back)
$(DATA)/fig-14-state3max.h5: figures/fig-14/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(LAUNCH) ./bin/snapdisk run $< -o $@ --quality $(QUALITY) $(RESUME) --set flow.state3=alpha_max
table-1: $(DATA)/table-1-results.tsv
$(DATA)/table-1-results.tsv $(DATA)/table-1.txt $(DATA)/table-1.tex &: $(DATA)/fig-14-results.tsv $(DATA)/fig-14-state3max-results.tsv \
    figures/table-1.sh data/published.tsv
	bash figures/table-1.sh $(DATA)

# make map (= make fig-map, part of make all): the designer's map. Fig 10's disk (its scene, swim.permeability =
# false) on a grid of the attraction depth frame.epsilon (MAP_EPS) by the thickness h/R (MAP_H; a
# token P_Q reads P/Q; gamma_FvK = 12 (1 - nu^2) (R/h)^2, nu = 1/3, by figures/fig-map/gamma.sh), each
# cell in two protocols: the kramers run (the band alpha_c3,f .. alpha_c,f) and the dynamic protocol
# at the paper's period for Y = 10 kPa (RATE_KEYS, swim.T_sw = RATE_T_PAPER_Y10KPA in eta R / k_out:
# the rate picks the snap point, no noise). Each run writes a record $(DATA)/map/PROTOCOL-CELL.tsv
# (figures/fig-map/cell.sh): its status (ok, no_band, mesh_folded, failed), wall time and results; a
# run that does not end ok is a record too, not a stop, and is not retried until its inputs change.
# figures/fig-map/table.sh writes map.tsv (a row per cell) and map-results.tsv from the records.
# The map is the baseline of one-parameter runs that a two-parameter continuation of the band's
# edges is checked against (docs/map.md).
# fig-map is part of make all. Its cost at paper quality (a budget of 8 min of make -j2 all's
# wall time on two cores) sets the map's mesh and grid there: MAP_N_B (empty: QUALITY's mesh) and
# MAP_GRID (full: the whole grid; budget: the thicknesses MAP_H_BUDGET only, without the thinnest
# disk, whose first instability is not axisymmetric at the paper mesh) and MAP_FIG8 (yes: make curves
# also continues fig 8's disk at fig-8-cont's mesh against fig-8-eps; n_B = 120 at paper). The
# defaults: at draft QUALITY's mesh, the full grid and fig 8's curve; at paper n_B = 40, the budget
# grid and no fig 8 curve (docs/map.md gives the measured costs and the mesh error);
# make QUALITY=paper fig-map MAP_N_B= MAP_GRID=full MAP_FIG8=yes runs the whole map on the paper mesh.
# A change of MAP_N_B or MAP_GRID reruns the map (the stamp $(MAP_DIR)/mesh.stamp).
MAP_N_B ?= $(if $(filter paper,$(QUALITY)),40)
MAP_GRID ?= $(if $(filter paper,$(QUALITY)),budget,full)
MAP_FIG8 ?= $(if $(filter paper,$(QUALITY)),no,yes)
ifeq ($(filter $(MAP_GRID),full budget),)
$(error MAP_GRID must be full or budget, not '$(MAP_GRID)')
endif
MAP_EPS := 0 1e-7 2e-7 3.979e-7 8e-7 1.6e-6
MAP_H_FULL := 0.05 0.1 0.2 1_3
MAP_H_BUDGET := 0.1 0.2 1_3
MAP_H := $(if $(filter budget,$(MAP_GRID)),$(MAP_H_BUDGET),$(MAP_H_FULL))
MAP_MESH := $(if $(MAP_N_B),--set mesh.n_B=$(MAP_N_B))
MAP_DIR := $(DATA)/map
MAP_CELLS := $(foreach h,$(MAP_H),$(foreach e,$(MAP_EPS),e$(e)-h$(h)))
MAP_RECORDS := $(foreach c,$(MAP_CELLS),$(MAP_DIR)/kramers-$(c).tsv $(MAP_DIR)/rate-$(c).tsv)
MAP_STAMP := $(MAP_DIR)/mesh.stamp
MAP_DEPS := figures/fig-10/scene.cfg bin/snapdisk figures/fig-map/cell.sh figures/fig-map/gamma.sh $(MAP_STAMP)
MAP_CMD = $(LAUNCH) ./bin/snapdisk run figures/fig-10/scene.cfg --quality $(QUALITY)
# the stamp holds the map's mesh keys and grid; it is rewritten (and the map rerun) only when they change
.PHONY: map-stamp-check
$(MAP_STAMP): map-stamp-check
	@mkdir -p $(@D); printf 'mesh %s\ngrid %s %s\n' '$(MAP_MESH)' '$(MAP_GRID)' '$(MAP_H)' | cmp -s - $@ || printf 'mesh %s\ngrid %s %s\n' '$(MAP_MESH)' '$(MAP_GRID)' '$(MAP_H)' > $@
$(MAP_DIR)/kramers-%.tsv: $(MAP_DEPS)
	@mkdir -p $(@D)
	bash figures/fig-map/cell.sh $* $(MAP_DIR)/kramers-$*.h5 $@ -- $(MAP_CMD) $(MAP_MESH) --set swim.permeability=false --set swim.integrator=kramers
$(MAP_DIR)/rate-%.tsv: $(MAP_DEPS) data/published.tsv figures/fig-rate/period-paper.awk
	@mkdir -p $(@D)
	bash figures/fig-map/cell.sh $* $(MAP_DIR)/rate-$*.h5 $@ -- $(MAP_CMD) $(MAP_MESH) $(RATE_KEYS) --set swim.T_sw=$(RATE_T_PAPER_Y10KPA)
$(MAP_DIR)/map.tsv $(MAP_DIR)/map-results.tsv &: figures/fig-map/table.sh data/published.tsv $(MAP_RECORDS)
	bash figures/fig-map/table.sh $(MAP_DIR) data/published.tsv $(MAP_DIR)/map.tsv $(MAP_DIR)/map-results.tsv '$(MAP_EPS)' '$(MAP_H)'
# The band's two ends as curves (swim.integrator = "curve"): alpha_c,f and alpha_c3,f continued in
# frame.epsilon at the map's h/R = 0.1 from fig 10's scene value 3.979e-7 down four decades (the limit
# epsilon -> 0) and on the map's own grid from 1e-7 up to 1.6e-6 in steps of 1e-7, and in
# material.gamma_FvK from the hydrogel disk's 96 to 1e5 (h/R from 1/3 to 0.01), each point also found by
# the one-parameter band (curve.compare: the agreement and the cost ratio); figures/fig-map/curve.sh
# writes their tables and curve-results.tsv (docs/map.md).
CURVE_GAMMA_H01 := $(shell bash figures/fig-map/gamma.sh gamma 0.1)
CURVE_EPS_KEYS := --set material.gamma_FvK=$(CURVE_GAMMA_H01) --set curve.parameter=epsilon --set curve.start=3.979e-7 --set curve.end=3.979e-11 --set curve.steps=16 --set curve.spacing=log
CURVE_EPS_UP_KEYS := --set material.gamma_FvK=$(CURVE_GAMMA_H01) --set curve.parameter=epsilon --set curve.start=1e-7 --set curve.end=1.6e-6 --set curve.steps=15
CURVE_GAMMA_KEYS := --set curve.parameter=gamma_FvK --set curve.start=96 --set curve.end=1e5 --set curve.steps=24 --set curve.spacing=log
$(MAP_DIR)/curve-epsilon.h5: figures/fig-10/scene.cfg bin/snapdisk figures/fig-map/gamma.sh $(MAP_STAMP)
	@mkdir -p $(@D)
	$(MAP_CMD) $(MAP_MESH) -o $@ --set swim.permeability=false --set swim.integrator=curve --set curve.compare=true $(CURVE_EPS_KEYS)
$(MAP_DIR)/curve-epsilon-up.h5: figures/fig-10/scene.cfg bin/snapdisk figures/fig-map/gamma.sh $(MAP_STAMP)
	@mkdir -p $(@D)
	$(MAP_CMD) $(MAP_MESH) -o $@ --set swim.permeability=false --set swim.integrator=curve --set curve.compare=true $(CURVE_EPS_UP_KEYS)
$(MAP_DIR)/curve-gamma.h5: figures/fig-10/scene.cfg bin/snapdisk $(MAP_STAMP)
	@mkdir -p $(@D)
	$(MAP_CMD) $(MAP_MESH) -o $@ --set swim.permeability=false --set swim.integrator=curve --set curve.compare=true $(CURVE_GAMMA_KEYS)
# fig 8's disk (fig 10's scene at fig-8-cont.h5's n_B and Newton tolerance; the rest of the two
# scenes' disk is the same) continued in epsilon over fig-8-eps's range in steps of 1e-8, which hold
# every FIG8_EPS and fig 8's own epsilon: its points against fig-8-eps's one-parameter continuations
$(MAP_DIR)/curve-fig8.h5: $(DATA)/fig-8-cont.h5 figures/fig-10/scene.cfg bin/snapdisk
	@mkdir -p $(@D)
	$(MAP_CMD) -o $@ --set swim.permeability=false --set swim.integrator=curve --set mesh.n_B=$(call h5attr,$<,mesh.n_B) \
	  --set continuation.newton_tol=$(call h5attr_all,$<,continuation.newton_tol) --set material.gamma_FvK=$(call h5attr_all,$<,material.gamma_FvK) \
	  --set curve.parameter=epsilon --set curve.start=1e-6 --set curve.end=1e-7 --set curve.steps=90
CURVE_RUNS := $(MAP_DIR)/curve-epsilon.h5 $(MAP_DIR)/curve-epsilon-up.h5 $(MAP_DIR)/curve-gamma.h5
CURVE_TABLES := $(MAP_DIR)/curve-epsilon.txt $(MAP_DIR)/curve-epsilon-up.txt $(MAP_DIR)/curve-gamma.txt
CURVE_FIG8_IN := $(if $(filter yes,$(MAP_FIG8)),$(MAP_DIR)/curve-fig8.h5 $(DATA)/fig-8-cont-eps-table.tsv)
$(CURVE_TABLES) $(MAP_DIR)/curve-results.tsv &: figures/fig-map/curve.sh $(CURVE_RUNS) $(MAP_DIR)/map.tsv $(CURVE_FIG8_IN)
	bash figures/fig-map/curve.sh $(CURVE_RUNS) $(CURVE_TABLES) $(MAP_DIR)/curve-results.tsv $(MAP_DIR)/map.tsv $(CURVE_FIG8_IN)
curves: $(MAP_DIR)/curve-results.tsv
# fig-map's results: the designer's keys (figures/fig-map/results.sh, docs/map.md), with fig-thermal's
# net of fig 10's disk under noise and rate together against the rate alone (the map's proxy)
MAP_PAPER_EPS := $(shell sed -n 's/^frame = {.*epsilon = \([^;]*\);.*/\1/p' figures/fig-10/scene.cfg)
$(DATA)/fig-map-results.tsv: figures/fig-map/results.sh figures/fig-map/gamma.sh data/published.tsv $(DATA)/fig-thermal-results.tsv \
    $(MAP_DIR)/map.tsv $(MAP_DIR)/map-results.tsv $(MAP_DIR)/curve-results.tsv
	bash figures/fig-map/results.sh $(MAP_DIR) data/published.tsv $(DATA)/fig-thermal-results.tsv $@ '$(MAP_EPS)' '$(MAP_H)' $(MAP_PAPER_EPS) 0.1
figures/fig-map/$(QUALITY)/fig-map.pdf figures/fig-map/$(QUALITY)/fig-map.png &: figures/fig-map/plot.gp figures/common.gp \
    $(MAP_DIR)/map.tsv $(MAP_DIR)/map-results.tsv $(DATA)/fig-map-results.tsv \
    $(CURVE_TABLES) $(MAP_DIR)/curve-results.tsv
	@mkdir -p figures/fig-map/$(QUALITY)
	gnuplot -e "data='$(DATA)'; out='figures/fig-map/$(QUALITY)/fig-map.tmp'; quality='$(QUALITY)'" figures/fig-map/plot.gp
	mv figures/fig-map/$(QUALITY)/fig-map.tmp.pdf figures/fig-map/$(QUALITY)/fig-map.pdf
	mv figures/fig-map/$(QUALITY)/fig-map.tmp.png figures/fig-map/$(QUALITY)/fig-map.png
map fig-map: figures/fig-map/$(QUALITY)/fig-map.pdf figures/fig-map/$(QUALITY)/fig-map.png $(DATA)/fig-map-results.tsv
