# SPDX-License-Identifier: Apache-2.0
# What users type: make, make test, make run, make lint, make synth, make profile, make format,
# make formal.
# Every target installs missing Debian packages first (scripts/install-deps says which).

BUILD  ?= build
JOBS   ?= 2
FAMILY ?= xc7
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test lint synth run profile format format-check formal clean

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

# Resource table per core for FAMILY (xc7, or xc4v for the thesis's Virtex-4).
synth: deps configure
	cmake --build $(BUILD) -j$(JOBS) --target synth_$(FAMILY)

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

profile: build
	$(BUILD)/helios profile --out out/profile

# clang-format over every C++ file git knows (.clang-format); format-check changes nothing.
format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

format-check:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror && echo "format: clean"

clean:
	rm -rf $(BUILD) out
