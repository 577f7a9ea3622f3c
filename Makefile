# SPDX-License-Identifier: Apache-2.0
# What users type: make, make test, make run, make lint, make synth, make profile, make coverage,
# make format, make formal, make sanitize, make fuzz, make mutate, make soak.
# Every target installs missing Debian packages first (scripts/install-deps says which).

BUILD  ?= build
JOBS   ?= 2
FAMILY ?= xc7
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test soak lint synth run profile coverage format format-check formal sanitize fuzz mutate clean

all: build

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j$(JOBS)

# The regression; the soak run (label soak) is not part of it.
test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS) -LE soak

# The soak run (docs/robustness.md, "Soak"): random scenarios through the system top, one shard
# per CPU (cmake -DHELIOS_SOAK_SHARDS=n), each starting seeds for SOAK_SECONDS; a CI job gives
# each run its own SOAK_SEED_BASE (1,000,000 apart), so a longer soak is more jobs.
SOAK_SECONDS ?= 60
SOAK_SEED_BASE ?= 0
soak: deps configure
	cmake --build $(BUILD) -j$(JOBS) --target test_system_soak
	HELIOS_SOAK_SECONDS=$(SOAK_SECONDS) HELIOS_SOAK_SEED_BASE=$(SOAK_SEED_BASE) \
	  ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS) -L soak

# Verilator -Wall on every registered core variant, a Yosys elaboration with no latch, the RTL
# file headers, and the C++ format: rebuilt only for what changed (CMake dependencies).
lint: deps configure format-check
	cmake --build $(BUILD) -j$(JOBS) --target lint

# Yosys synth_xilinx of every core, variant and the system top for xc4v (the thesis's FX60) and
# xc7: build/reports/resources.json and docs/resources.md. `make synth FAMILY=xc4v` prints one
# family's table only (FAMILY=xc3s: the camera front end on the Spartan-3 of Table 2.1).
synth: deps configure
ifneq ($(filter command line environment,$(origin FAMILY)),)
	cmake --build $(BUILD) -j$(JOBS) --target synth_$(FAMILY)
else
	cmake --build $(BUILD) -j$(JOBS) --target synth
endif

# The main job: both built-in scenarios (docs/run.md) through the on-board main loop on
# RUN_BACKEND, into out/run/hover and out/run/track, each with an index.html of its pictures.
RUN_BACKEND ?= both
run: deps configure
	cmake --build $(BUILD) -j$(JOBS) --target helios
	$(BUILD)/helios run --scenario hover --backend $(RUN_BACKEND) --out out/run/hover
	$(BUILD)/helios run --scenario track --backend $(RUN_BACKEND) --out out/run/track
	@echo "pictures: out/run/hover/index.html out/run/track/index.html"

# The stream-rule proofs beside the RTL (docs/robustness.md): BMC and k-induction, yosys-smtbmc
# with z3; also ctest -L formal.
formal: deps
	FORMAL_DIR=$(BUILD)/formal scripts/formal

# ASan + UBSan build of everything (golden models, harness, software, tools) in SAN_BUILD, then
# the regression there (docs/robustness.md). SANITIZE_TARGETS / SANITIZE_LABELS narrow it, e.g.
# make sanitize SANITIZE_TARGETS="test_golden_tm test_sw_color" SANITIZE_LABELS="tm-golden|color-sw".
SAN_BUILD ?= build-sanitize
SANITIZE_TARGETS ?=
SANITIZE_LABELS ?=
sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHELIOS_SANITIZE=ON
	cmake --build $(SAN_BUILD) -j$(JOBS) $(if $(SANITIZE_TARGETS),--target $(SANITIZE_TARGETS))
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j$(JOBS) \
	  $(if $(SANITIZE_LABELS),-L '$(SANITIZE_LABELS)')

# libFuzzer (clang, ASan + UBSan) on every parser of external input, FUZZ_SECONDS each
# (docs/robustness.md). The seeds are host/fuzz/corpus/<target>; what a run adds goes to
# FUZZ_BUILD/corpus, a crash to FUZZ_BUILD/crashes (copy it into the seed corpus: ctest -L fuzz
# then replays it in every regression run).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
# Seconds one input may take before libFuzzer reports it as a hang (its default is 1,200).
FUZZ_INPUT_TIMEOUT ?= 10
FUZZ_TARGETS ?= link_stream pq_lists streak_words config image_input calibration pair_words
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DHELIOS_FUZZ=ON
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	@mkdir -p $(FUZZ_BUILD)/crashes
	@set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD)/host/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=$(FUZZ_INPUT_TIMEOUT) \
	    -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/crashes/$$t- $(FUZZ_BUILD)/corpus/$$t \
	    host/fuzz/corpus/$$t >$(FUZZ_BUILD)/$$t.log 2>&1 || \
	    { tail -n 40 $(FUZZ_BUILD)/$$t.log; echo "fuzz: $$t failed"; exit 1; }; \
	  grep -E "^stat::(number_of_executed_units|new_units_added)" $(FUZZ_BUILD)/$$t.log; \
	done

# Mutation testing (docs/robustness.md): each row of scripts/mutations.toml applied alone to a
# copy of the tree in MUTATE_DIR, its targets rebuilt and its tests run; caught/survived per
# mutation and the score per area in build/reports/mutate.json. MUTATE_ONLY=id,id reruns some.
mutate: deps
	JOBS=$(JOBS) scripts/mutate

# Cycles per core and for the top, simulation speed (Verilator bare, harness, FST; Icarus):
# build/reports/profile.json, simspeed.json and docs/performance.md.
profile: deps configure
	cmake --build $(BUILD) -j$(JOBS) --target profile

# Verilator line and toggle coverage of the whole regression, in a build of its own
# ($(BUILD)-coverage): build/reports/coverage.txt and build/reports/coverage-html/.
coverage: deps
	scripts/coverage $(BUILD)-coverage $(BUILD)/reports $(JOBS)

# clang-format over every C++ file git knows (.clang-format); format-check changes nothing.
format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

format-check:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror && echo "format: clean"

clean:
	rm -rf $(BUILD) out
