# cellrt: streamed single-ray tracing on an emulated Cell, against Embree.
#
#   make            build build/rtbench (installs missing Debian packages first)
#   make test       unit, oracle and hard-case tests (Criterion), header check
#   make figures    regenerate results/ (the paper's figures and our studies)
#   make perf-check the baseline suite against results/baseline/ (counts exact)
#   make rebaseline rewrite results/baseline/ (when a change of counts is intended)
#   make deps       install the Debian packages the project needs
#   make asan       the tests under AddressSanitizer + UBSan (build/asan)
#   make tsan       the runtime's tests under ThreadSanitizer (build/tsan)
#   make scalar     the tests with the scalar SIMD build (build/scalar)
#   make wide-check the SIMD tests of the AVX2 and AVX-512 builds, where the CPU has them
#
# Variables: CI=true turns warnings into errors; SIMD=sse|scalar|avx2|avx512;
# ARCH=<gcc -march value> (default x86-64-v2: SSE4.2, every x86-64 CPU since
# about 2009); NATIVE=1 builds for this machine only; OPT=-O2|-O3|-O0.

CC      ?= gcc
CXX     ?= g++
BUILD   ?= build
SIMD    ?= sse
ARCH    ?= x86-64-v2
OPT     ?= -O3
SAN     ?=

ifeq ($(NATIVE),1)
ARCH := native
endif
# The wide builds (ours): the 8-wide layer over AVX2, and AVX-512. A binary
# checks its level before main (cell/isa_check.c) and exits 2 on a CPU
# without it.
ISA_LEVEL := 2
ifeq ($(SIMD),avx2)
ARCH := x86-64-v3
ISA_LEVEL := 3
endif
ifeq ($(SIMD),avx512)
ARCH := x86-64-v4
ISA_LEVEL := 4
endif

WARN := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes \
        -Wmissing-prototypes -Wundef -Wdouble-promotion
WARN_CXX := -Wall -Wextra -Wpedantic -Wshadow -Wundef
ifeq ($(CI),true)
WARN     += -Werror
WARN_CXX += -Werror
endif

# -ffp-contract=off: no fused multiply-add, so the SSE and scalar SIMD builds
# and the tracers round the same way on every machine.
CPPFLAGS := -I. -D_GNU_SOURCE -MMD -MP
ifeq ($(SIMD),scalar)
CPPFLAGS += -DCELLRT_SIMD_SCALAR
endif
COMMON   := $(OPT) -g -march=$(ARCH) -ffp-contract=off -pthread
ifneq ($(SAN),)
COMMON   += -fsanitize=$(SAN) -fno-omit-frame-pointer
endif
CFLAGS   := -std=c11 $(COMMON) $(WARN)
CXXFLAGS := -std=c++17 $(COMMON) $(WARN_CXX)
LDLIBS   := -lembree3 -lOpenImageIO -lOpenImageIO_Util -lassimp -lcjson \
            -lpthread -lm
TEST_LDLIBS := -lcriterion

# Debian packages: libraries, tools the harness calls, the test framework,
# and third-party meshes (valid and malformed) the tests load; clang and its
# runtime libraries for libFuzzer (make fuzz, which CI runs too).
DEBIAN_PACKAGES := build-essential libembree-dev libopenimageio-dev \
    openimageio-tools gnuplot-nox libassimp-dev libcjson-dev \
    libcriterion-dev assimp-testmodels clang libclang-rt-14-dev

SRC_DIRS := cell tracers tracers/grid tracers/hgrid tracers/bih_packet \
            scenes harness
LIB_C    := $(filter-out harness/rtbench.c,$(wildcard $(addsuffix /*.c,$(SRC_DIRS))))
LIB_CXX  := $(wildcard $(addsuffix /*.cpp,$(SRC_DIRS)))
LIB_OBJ  := $(LIB_C:%.c=$(BUILD)/%.o) $(LIB_CXX:%.cpp=$(BUILD)/%.o)
MAIN_OBJ := $(BUILD)/harness/rtbench.o
TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
# Extra objects a test links besides the library (e.g. a scalar SIMD reference).
TEST_AUX := $(filter-out $(TEST_SRC),$(wildcard tests/*.c))
TEST_AUX_OBJ := $(TEST_AUX:%.c=$(BUILD)/%.o)
HEADERS  := $(wildcard $(addsuffix /*.h,$(SRC_DIRS)))

RTBENCH  := $(BUILD)/rtbench
# Linked into every program, before the library (cell/isa_check.c).
ISA_OBJ  := $(BUILD)/cell/isa_check.o

.PHONY: FORCE all deps test test-run headers figures figures-quick wide-builds perf-check rebaseline \
        asan tsan scalar wide-check fuzz \
        fuzz-build clean

all: $(RTBENCH)

deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' \
	    || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  sudo=""; [ "$$(id -u)" = 0 ] || sudo=sudo; \
	  $$sudo apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(LIB_OBJ) $(MAIN_OBJ) $(TEST_AUX_OBJ) $(TEST_BIN:%=%.o) $(BUILD)/tests/tsan/stress_runtime.o: | deps

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(BUILD)/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

$(BUILD)/libcellrt.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(RTBENCH): $(MAIN_OBJ) $(ISA_OBJ) $(BUILD)/libcellrt.a
	$(CXX) $(COMMON) -o $@ $^ $(LDLIBS)

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(TEST_AUX_OBJ) $(ISA_OBJ) $(BUILD)/libcellrt.a
	$(CXX) $(COMMON) -o $@ $^ $(LDLIBS) $(TEST_LDLIBS)

# The commit baked into results' provenance; rewritten only when it changes,
# so a build does not relink for nothing.
# The commit, and for a tree with changes a checksum of them, so that two
# builds of different uncommitted states never carry the same name.
$(BUILD)/commit.h: FORCE
	@mkdir -p $(BUILD)
	@c=$$(git describe --always --dirty 2>/dev/null || echo unknown); \
	  case $$c in *-dirty) c=$$c-$$(git diff HEAD | cksum | cut -c1-8);; esac; \
	  echo "#define CELLRT_COMMIT \"$$c\"" > $@.tmp; \
	  cmp -s $@.tmp $@ && rm -f $@.tmp || mv $@.tmp $@
$(BUILD)/harness/provenance.o: $(BUILD)/commit.h
$(BUILD)/harness/provenance.o: CPPFLAGS += -I$(BUILD) -DCELLRT_FLAGS='"$(CFLAGS)"'
FORCE:

# The scalar SIMD references are compiled as scalar in every build, so the
# SIMD tests can hold the two implementations against each other.
$(BUILD)/tests/simd_scalar_ref.o $(BUILD)/tests/simd8_ref.o $(BUILD)/tests/simd16_ref.o: \
  CPPFLAGS += -DCELLRT_SIMD_SCALAR

# SIMD=avx512: the grid pipeline (grid and hgrid) uses the 8-wide layer only
# (two packets a test), and gcc's AVX-512 code for the rest of it, its
# 4-wide walk in mask registers, made it 4-14 % slower than the same code
# in the avx2 build (results/notes/measurements.md); so it is compiled as
# in the avx2 build.
ifeq ($(SIMD),avx512)
$(BUILD)/tracers/grid/grid_trace.o: CFLAGS += -mno-avx512f
endif

# The instruction-set check runs before anything else and must not use the
# instructions it checks for: baseline x86-64 (the last -march wins).
$(ISA_OBJ): CFLAGS += -march=x86-64
$(ISA_OBJ): CPPFLAGS += -DCELLRT_ISA_LEVEL=$(ISA_LEVEL)

# Every header must compile on its own (it includes what it needs); the
# AVX2 layer only in a build with AVX2, the AVX-512 layer only with AVX-512.
HEADER_CHECK := $(filter-out $(if $(filter 2,$(ISA_LEVEL)),cell/simd8_avx2.h) \
                  $(if $(filter 4,$(ISA_LEVEL)),,cell/simd16_avx512.h),$(HEADERS))
headers: | deps
	@mkdir -p $(BUILD)/headers
	@for h in $(HEADER_CHECK); do \
	  printf '#include "%s"\n' $$h > $(BUILD)/headers/check.c; \
	  $(CC) $(CPPFLAGS) $(CFLAGS) -MF /dev/null -fsyntax-only $(BUILD)/headers/check.c || exit 1; \
	done; echo "headers: $(words $(HEADER_CHECK)) headers compile on their own"

# Tests are run one binary at a time; a failing binary does not stop the rest.
# Criterion runs every test in its own process, so a crash fails one test.
# A leak report printed when a test's process exits does not change
# Criterion's verdict, so under the sanitizers the output is searched too.
TEST_FILTER ?=
SAN_REPORT := $(if $(SAN),Sanitizer: detected memory leaks|ERROR: [A-Za-z]*Sanitizer|runtime error:)
test: headers $(RTBENCH) $(TEST_BIN)
	@failed=""; log=$$(mktemp); for t in $(filter $(if $(TEST_FILTER),%$(TEST_FILTER),%),$(TEST_BIN)); do \
	  echo "== $$t"; \
	  { RTBENCH=$(abspath $(RTBENCH)) $$t --jobs 2; echo $$? > $$log.rc; } 2>&1 | tee $$log; \
	  if [ "$$(cat $$log.rc)" != 0 ] || { [ -n "$(SAN_REPORT)" ] && grep -Eq "$(SAN_REPORT)" $$log; }; then \
	    failed="$$failed $$(basename $$t)"; fi; \
	done; rm -f $$log $$log.rc; \
	if [ -n "$$failed" ]; then echo "FAILED:$$failed"; exit 1; fi; echo "all tests passed"

# The simd part runs the wide builds beside this one ($(BUILD)/avx2,
# $(BUILD)/avx512), so they are built first where the CPU has them.
figures: $(RTBENCH) wide-builds
	$(RTBENCH) figures --out results

wide-builds: | deps
	@$(MAKE) -s build/isa-probe >/dev/null
	@for w in avx2:3 avx512:4; do isa=$${w%:*}; lvl=$${w#*:}; \
	  if build/isa-probe $$lvl; then \
	    $(MAKE) -s BUILD=$(BUILD)/$$isa SIMD=$$isa $(BUILD)/$$isa/rtbench || exit 1; \
	  else echo "wide-builds: no SIMD=$$isa build: this CPU lacks x86-64-v$$lvl"; fi; done

# The perf gate (.ci/run): the baseline suite now, against results/baseline/,
# counts exact, timings reported. make rebaseline rewrites results/baseline/
# when a change of the counts is intended; the commit says why.
perf-check: $(RTBENCH)
	@d=$$(mktemp -d); $(RTBENCH) baseline --out $$d/now >/dev/null && \
	  $(RTBENCH) compare results/baseline $$d/now; rc=$$?; rm -rf $$d; exit $$rc

rebaseline: $(RTBENCH)
	$(RTBENCH) baseline --out results/baseline

figures-quick: $(RTBENCH) wide-builds
	$(RTBENCH) figures --quick --out $(BUILD)/results-quick

# Undefined behaviour stops the test that meets it (so it fails), and leaks
# inside Criterion itself are not ours (tests/lsan.supp). Criterion is built
# without frame pointers, so only the slow unwinder sees the runner frame the
# suppression names (it costs the tests about half again in time).
asan:
	UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ASAN_OPTIONS=fast_unwind_on_malloc=0 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  $(MAKE) BUILD=build/asan SAN=address,undefined OPT=-O1 test

# ThreadSanitizer. Criterion cannot start under gcc's TSan (its arena
# collides with TSan's reservations, Criterion issue #274), so TSan runs a
# plain multi-worker stress program over the runtime, rtbench renders
# with several workers for every tracer that runs on the runtime (Embree's
# TBB is not instrumented, so the host reference stays out of it), the
# grids built on three threads, and the ablations with pairs at once (two
# renders in one process at a time).
TSAN_TRACERS ?= grid hgrid bih
tsan:
	$(MAKE) BUILD=build/tsan SAN=thread OPT=-O1 build/tsan/rtbench build/tsan/stress_runtime
	TSAN_OPTIONS=halt_on_error=1 build/tsan/stress_runtime
	@for t in $(TSAN_TRACERS); do \
	  echo "== tsan: rtbench render --tracer $$t"; \
	  TSAN_OPTIONS=halt_on_error=1 build/tsan/rtbench render --tracer $$t --scene spherebox:tris=5000 \
	    --width 96 --height 64 --depth 4 --workers 4 --tile 8x8 || exit 1; \
	done
	@for t in grid hgrid bih; do \
	  echo "== tsan: rtbench render --tracer $$t --build-threads 3 (the build on threads)"; \
	  TSAN_OPTIONS=halt_on_error=1 build/tsan/rtbench render --tracer $$t --scene forest:tris=40000 \
	    --width 32 --height 24 --workers 2 --build-threads 3 || exit 1; \
	done
	@echo "== tsan: rtbench figures --only ablations --pairs at-once (two renders at once)"; \
	d=$$(mktemp -d); TSAN_OPTIONS=halt_on_error=1 build/tsan/rtbench figures --quick --only ablations \
	  --pairs at-once --width 32 --height 24 --max-rounds 6 --out $$d/out 2>$$d/log; rc=$$?; \
	[ $$rc = 0 ] || grep -v '^figures:' $$d/log; rm -rf $$d; [ $$rc = 0 ] || exit 1; echo "tsan: clean"

$(BUILD)/stress_runtime: $(BUILD)/tests/tsan/stress_runtime.o $(BUILD)/libcellrt.a
	$(CXX) $(COMMON) -o $@ $^ $(LDLIBS)

scalar:
	$(MAKE) BUILD=build/scalar SIMD=scalar test

# The wide builds' tests where this CPU has their instructions, and a line
# saying so where it does not (CI runs it): scripts/wide-check.
wide-check: | deps
	scripts/wide-check "$(MAKE)"

# Says whether this CPU runs x86-64 level $1 (exit 0) or not (1).
build/isa-probe: scripts/isa_probe.c cell/isa_check.c cell/isa_check.h
	@mkdir -p build
	$(CC) -I. -O1 -march=x86-64 -o $@ scripts/isa_probe.c cell/isa_check.c

# libFuzzer (clang) over our mesh loading and validation, the scene's
# finalisation and every tracer's build and render (tests/fuzz/), for
# FUZZ_SECONDS in all, from the seed corpus in tests/fuzz/corpus/.
# scripts/fuzz-run runs the targets and replays every crash the mesh target
# finds inside Assimp through the sandboxed importer of an ASan rtbench,
# which must end it with exit status 2.
FUZZ_SECONDS ?= 60
FUZZ_BUILD := build/fuzz
fuzz: | deps
	$(MAKE) BUILD=$(FUZZ_BUILD) CC=clang CXX=clang++ SAN=fuzzer-no-link,address,undefined \
	  OPT=-O1 fuzz-build
	$(MAKE) BUILD=build/asan SAN=address,undefined OPT=-O1 build/asan/rtbench
	scripts/fuzz-run $(FUZZ_BUILD) build/asan/rtbench $(FUZZ_SECONDS)

fuzz-build: $(BUILD)/fuzz-scene $(BUILD)/fuzz-mesh

$(BUILD)/fuzz-%: $(BUILD)/tests/fuzz/fuzz_%.o $(BUILD)/tests/fuzz/fuzz_common.o $(BUILD)/libcellrt.a
	$(CXX) $(COMMON) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

clean:
	rm -rf build

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
