# SPDX-License-Identifier: Apache-2.0
# What users type: make, make test, make run, make lint, make synth, make profile, make coverage,
# make format.
# Every target installs missing Debian packages first (scripts/install-deps says which).

BUILD  ?= build
JOBS   ?= 2
FAMILY ?= xc7
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test lint synth run profile coverage format format-check clean

all: build

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# Verilator -Wall on every registered core variant, Yosys synth_xilinx with no latches, the RTL
# file headers, and the C++ format: rebuilt only for what changed (CMake dependencies).
lint: deps configure format-check
	cmake --build $(BUILD) -j$(JOBS) --target lint

# Yosys synth_xilinx of every core, variant and the system top for xc4v (the thesis's FX60) and
# xc7: build/reports/resources.json and docs/resources.md. `make synth FAMILY=xc4v` prints one
# family's table only.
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
