# The program, its library and the test and benchmark programs (included by the Makefile).

CC ?= cc
# hdf5-serial, not hdf5: Debian's hdf5.pc is an alternative that an MPI package (libhdf5-openmpi-dev)
# switches to the parallel library
H5PKG := hdf5-serial
PKGS := gsl $(H5PKG) libconfig arpack qhull_r osmesa libpng
# the Debian package (env/packages.txt) that provides each pkg-config name, for the message of a
# missing one
PKG_DEBIAN := gsl:libgsl-dev hdf5-serial:libhdf5-dev libconfig:libconfig-dev arpack:libarpack2-dev \
  qhull_r:libqhull-dev osmesa:libosmesa6-dev libpng:libpng-dev check:check
# -fno-math-errno lets GCC vectorise sqrt (docs/targets.md, the machine); -ffp-contract=off keeps
# results independent of FMA contraction so outputs are reproducible across builds. -O3 against
# -O2: 13 % less CPU on fig 5's draft sweep and bitwise the same outputs (figs 5, 8, 10, 14 compared
# by h5diff: GCC reorders no floating-point sums without -ffast-math).
OPTFLAGS ?= -O3 -fno-math-errno -ffp-contract=off
CFLAGS_BASE = -std=c17 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Wno-unused-parameter $(OPTFLAGS) -fopenmp \
  $(shell pkg-config --cflags $(PKGS)) $(SANFLAGS)
CFLAGS_ALL = $(CFLAGS_BASE) -DSD_VERSION='"$(VERSION)"'
LDLIBS_ALL = $(shell pkg-config --libs $(PKGS) | sed 's/-lgslcblas//') -llbfgs -lopenblas -llapack -lm -fopenmp $(SANFLAGS)
# $(call sd_cstring,TEXT): TEXT as a C string literal inside shell single quotes, for -DNAME=...
# (backslashes and double quotes escaped for C, single quotes for the shell)
sd_cstring = '"$(subst ','\'',$(subst ",\",$(subst \,\\,$(strip $(1)))))"'
# Every pkg-config name must be found before anything is compiled: otherwise pkg-config's own
# message, and the Debian package that provides the name. After the machine check (build/.setup),
# which installs them.
pkgs_found = pkg-config --print-errors --exists $(1) || { for p in $(1); do pkg-config --exists $$p && continue; \
  d=; for m in $(PKG_DEBIAN); do [ "$${m%%:*}" = "$$p" ] && d=$${m\#*:}; done; \
  echo "build: pkg-config finds no $$p$${d:+: install the Debian package $$d (env/packages.txt; make setup)}" >&2; done; exit 1; }
.PHONY: pkgs-found pkgs-found-check
pkgs-found: build/.setup
	@$(call pkgs_found,$(PKGS))
pkgs-found-check: build/.setup
	@$(call pkgs_found,check)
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

# src/ by concern: model (the mesh and its energy), solvers (minimisation, Hessians, modes,
# continuation), fluid (Stokes mobility, the swimmer, Brownian dynamics, rates, streamlines), tasks
# (what snapdisk run does), io (scenes, HDF5, checkpoints, progress), tools (render, xdmf); each
# folder's headers are found through SRC_INC
SRC_DIRS := model solvers fluid tasks io tools
SRC_INC := $(addprefix -Isrc/,$(SRC_DIRS))
SRC_H := $(wildcard $(addsuffix /*.h,$(addprefix src/,$(SRC_DIRS))))
LIB_SRC := $(wildcard $(addsuffix /*.c,$(addprefix src/,$(SRC_DIRS))))
LIB_OBJ := $(patsubst src/%.c,$(O)/%.o,$(LIB_SRC))
TEST_SRC := $(wildcard tests/unit/test_*.c)
# (tests/bench/bench.c is its own program)
TEST_OBJ := $(patsubst tests/%.c,$(O)/tests/%.o,$(TEST_SRC))

# the compiler and its optimisation flags: objects are rebuilt when they change (not SD_VERSION,
# which changes with every commit and only main.o uses)
FLAGS_STAMP := $(O)/.flags
$(shell mkdir -p $(O) && (echo '$(CC) $(OPTFLAGS) $(SANFLAGS)' | cmp -s - $(FLAGS_STAMP) || echo '$(CC) $(OPTFLAGS) $(SANFLAGS)' > $(FLAGS_STAMP)))
$(O)/%.o: src/%.c $(SRC_H) build/.setup $(FLAGS_STAMP) | pkgs-found
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(SRC_INC) -c $< -o $@
$(O)/tests/%.o: tests/%.c $(SRC_H) tests/unit/*.h build/.setup $(FLAGS_STAMP) | pkgs-found pkgs-found-check
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(shell pkg-config --cflags check) $(SRC_INC) -Itests/unit -c $< -o $@

# the flags every object is compiled with, recorded in every output (root attribute cflags)
$(O)/io/buildinfo.o: CFLAGS_ALL += -DSD_CFLAGS=$(call sd_cstring,$(CFLAGS_BASE))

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

bin/bench: build/tests/bench/bench.o build/libsnapdisk.a
	@mkdir -p bin
	$(CC) -o $@ $^ $(LDLIBS_ALL)
