# The program, its library and the test and benchmark programs (included by the Makefile).

CC ?= cc
PKGS := gsl hdf5 libconfig arpack qhull_r osmesa libpng
# -fno-math-errno lets GCC vectorise sqrt (docs/targets.md, the machine); -ffp-contract=off keeps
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
$(O)/%.o: src/%.c $(SRC_H) build/.setup $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(SRC_INC) -c $< -o $@
$(O)/tests/%.o: tests/%.c $(SRC_H) tests/unit/*.h build/.setup $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(shell pkg-config --cflags check) $(SRC_INC) -Itests/unit -c $< -o $@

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
