# The reproduction report (included by the Makefile).

# The reproduction report: paper/macros.sh turns every results file, HDF5 root attributes, the
# tables and data/published.tsv into LaTeX macros; paper/build.sh runs pdflatex in paper/build/
# and fails on an undefined value, reference or missing figure. QUALITY=draft writes
# paper/reproduction-draft.pdf.
PAPER_PDF := paper/reproduction$(if $(filter paper,$(QUALITY)),,-$(QUALITY)).pdf
PAPER_SRC := paper/reproduction.tex paper/preamble.tex paper/macros.sh paper/build.sh paper/compare.tsv paper/summary.tsv $(wildcard paper/sections/*.tex) data/published.tsv
PAPER_DEPS := $(foreach n,$(FIGS),figures/fig-$(n)/$(QUALITY)/fig-$(n).pdf) $(DATA)/table-1-results.tsv \
  $(if $(filter 8,$(FIGS)),figures/fig-8/$(QUALITY)/fig-8-theory.pdf figures/fig-8/$(QUALITY)/fig-8-eps.pdf $(DATA)/fig-8-delta-table.tsv) \
  $(if $(filter 10,$(FIGS)),$(DATA)/fig-10-eps-area-results.tsv $(foreach r,release-max paper release-c2f,$(DATA)/fig-10-$(r)-results.tsv)) \
  $(foreach n,$(EXTRA_FIGS),figures/fig-$(n)/$(QUALITY)/fig-$(n).pdf $(DATA)/fig-$(n)-results.tsv) \
  $(DATA)/converge-headline-results.tsv $(DATA)/converge-headline-table.tsv
# (the optional tables of make bench / make tradeoff-swim are read when present but are no
# prerequisites: a stale one would otherwise be rerun, for up to 1.5 h)
paper: $(PAPER_PDF)
$(PAPER_PDF): $(PAPER_SRC) $(PAPER_DEPS) build/.setup
	bash paper/build.sh $(QUALITY) "$(FIGS)" $@
