# Thin entry points; CMake does the building (see README.md).
#   make demo   installs missing Debian packages (as root), builds, runs the default scenario
#   make test   the same set-up, then every test through CTest
#   make bench  benchmarks (not part of make test)
#   make fuzz   every fuzz target for FUZZ_RUNS executions (not part of make test)
DEB_PACKAGES := cmake make g++ libeigen3-dev libsundials-dev libtomlplusplus-dev libcli11-dev \
                libgtest-dev zlib1g-dev python3-matplotlib python3-numpy \
                gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm clang libclang-rt-14-dev
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
SHELL := /bin/bash
PRESET ?= release

.PHONY: deps configure build demo test test-asan bench fuzz update-traces clean

deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = "0" ]; then \
	    echo "installing Debian packages:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	  else \
	    echo "Missing Debian packages. Install them with:"; \
	    echo "  sudo apt-get install -y --no-install-recommends$$missing"; \
	    exit 1; \
	  fi; \
	fi

configure: deps
	@cmake --preset $(PRESET) > build-configure.log 2>&1 || (cat build-configure.log; exit 1)
	@rm -f build-configure.log

build: configure
	cmake --build --preset $(PRESET) -j$(JOBS)

demo: build
	./build/$(PRESET)/tools/afodrive-hil scenarios/default.toml --out out

# CTest counts a skipped test as passed. The last line here counts passes, failures and skips, and
# a skip fails `make test`: on a full install (make deps) every test runs, so a skip means a missing
# tool (QEMU, the cross compiler) or a test that did not do its job. Tests that a preset excludes
# by label (the sanitizer preset: "slow", CMakePresets.json) are listed by name, not run.
test: build
	@set -o pipefail; log=build/$(PRESET)/ctest.log; \
	  ctest --preset $(PRESET) -j$(JOBS) 2>&1 | tee $$log; status=$$?; \
	  names() { sed -n 's/^ *Test *#[0-9]*: //p' | sort; }; \
	  excluded=$$(comm -23 <(ctest --test-dir build/$(PRESET) -N | names) <(ctest --preset $(PRESET) -N | names)); \
	  n_excluded=$$(printf '%s' "$$excluded" | grep -c . || true); \
	  [ "$$n_excluded" = 0 ] || { echo "Not run by the $(PRESET) preset (excluded by label):"; echo "$$excluded" | sed 's/^/  /'; }; \
	  total=$$(sed -n 's/.*tests failed out of \([0-9]*\)$$/\1/p' $$log | tail -1); \
	  failed=$$(sed -n 's/.*tests passed, \([0-9]*\) tests\{0,1\} failed out of.*/\1/p' $$log | tail -1); \
	  skipped=$$(grep -cE '^[[:space:]]*[0-9]+ - .* \((Skipped|Disabled)\)$$' $$log || true); \
	  total=$${total:-0}; failed=$${failed:-0}; passed=$$((total - failed - skipped)); \
	  echo "$(PRESET): $$total tests: $$passed passed, $$failed failed, $$skipped skipped; $$n_excluded excluded by the preset"; \
	  [ "$$skipped" = 0 ] || { echo "make test: $$skipped test(s) skipped (listed above): a full install runs every test"; status=1; }; \
	  exit $$status

test-asan:
	$(MAKE) test PRESET=asan

bench: build
	./build/$(PRESET)/tools/afodrive-bench
	./build/$(PRESET)/plant_sim/afo_bench_plant
	./build/$(PRESET)/tests/pil/afo-pil-bench
	./build/$(PRESET)/tests/pil/afo-pil-bench scenarios/paper_fig15_reversal_250_fw.toml
	./build/$(PRESET)/tests/pil/afo-pil-bench scenarios/default.toml
	./build/$(PRESET)/tests/pil/afo-pil-bench --fixed

# Each libFuzzer target (tests/fuzz: motor, scenario, trace, design and replay inputs) for FUZZ_RUNS
# executions, or FUZZ_SECONDS per target if that is set and ends first, on a fresh copy of its seed
# corpus, one after the other; prints executions and coverage per target and fails on the first
# finding (its input is kept in build/PRESET/fuzz_runs_KIND/artifacts). make test runs the same
# targets for a few seconds each. A smaller allocator quarantine and shorter allocation stacks cut
# the sanitizer's share of each execution by about a quarter (docs/performance.md section 7).
FUZZ_RUNS ?= 1000000
FUZZ_SECONDS ?=
FUZZ_TARGETS := motor scenario trace design replay
fuzz: build
	@for k in $(FUZZ_TARGETS); do \
	  ASAN_OPTIONS=detect_leaks=1:quarantine_size_mb=8:malloc_context_size=4 cmake -DFUZZER=build/$(PRESET)/fuzz/fuzz_$$k -DSEEDS=tests/fuzz/corpus/$$k \
	    -DWORK=build/$(PRESET)/fuzz_runs_$$k -DRUNS=$(FUZZ_RUNS) -DSECONDS=$(FUZZ_SECONDS) -DROOT=$(CURDIR) \
	    -P tests/fuzz/run_fuzzer.cmake || exit 1; \
	done

# Re-record the committed regression traces (tests/traces/NAME.csv.gz: 1 ms rows, the regression
# columns, gzip; docs/trace-columns.md), after an intended change: the change of those files is
# then part of the review (afodrive-trace compare OLD NEW shows where they differ).
update-traces: build
	@tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	for f in scenarios/paper_*.toml scenarios/regen_*.toml scenarios/slow_*.toml; do \
	  [ -f "$$f" ] || continue; n=$$(basename $$f .toml); \
	  ./build/$(PRESET)/tools/afodrive-hil $$f --trace $$tmp/$$n.csv --fixed-columns --no-plot --decimation 10 > /dev/null && \
	  ./build/$(PRESET)/tools/afodrive-trace pack $$tmp/$$n.csv tests/traces/$$n.csv.gz > /dev/null && \
	  echo "recorded tests/traces/$$n.csv.gz" || exit 1; \
	done

clean:
	rm -rf build out
