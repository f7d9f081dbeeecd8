# Thin entry points; CMake does the building (see README.md).
#   make demo   installs missing Debian packages (as root), builds, runs the default scenario
#   make test   the same set-up, then every test through CTest
#   make bench  benchmarks (not part of make test)
DEB_PACKAGES := cmake make g++ libeigen3-dev libsundials-dev libtomlplusplus-dev libcli11-dev \
                libgtest-dev zlib1g-dev python3-matplotlib python3-numpy \
                gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm clang libclang-rt-14-dev
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
SHELL := /bin/bash
PRESET ?= release

.PHONY: deps configure build demo test test-asan bench update-traces clean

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

# CTest prints skipped tests after its summary; the summary line is repeated last.
test: build
	@set -o pipefail; ctest --preset $(PRESET) -j$(JOBS) 2>&1 | tee build/$(PRESET)/ctest.log; \
	  status=$$?; grep -E "tests passed|tests failed" build/$(PRESET)/ctest.log | tail -1; exit $$status

test-asan:
	$(MAKE) test PRESET=asan

bench: build
	./build/$(PRESET)/tools/afodrive-bench
	./build/$(PRESET)/plant_sim/afo_bench_plant
	./build/$(PRESET)/tests/pil/afo-pil-bench
	./build/$(PRESET)/tests/pil/afo-pil-bench scenarios/paper_fig15_reversal_250_fw.toml
	./build/$(PRESET)/tests/pil/afo-pil-bench scenarios/default.toml
	./build/$(PRESET)/tests/pil/afo-pil-bench --fixed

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
