# cohort: the two set-up commands.
#   make run    install what is missing, build, run graphs/demo.yaml live, record it, print its metrics
#   make test   install what is missing, build, run every test (release, then sanitizers, then a
#               few seconds of each fuzz target)
# Also: make build, make bench, make asan, make fuzz, make format, make references, make clean.

BUILD      ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
# `make fuzz`: seconds each libFuzzer target runs (`make test` runs each FUZZ_SMOKE seconds).
FUZZ_SECONDS ?= 60
FUZZ_SMOKE   ?= 5
JOBS       ?= $(shell nproc)
# graphs/demo.yaml, the whole formation story (a tree without it runs the first example).
GRAPH      ?= $(if $(wildcard graphs/demo.yaml),graphs/demo.yaml,graphs/examples/integrator.yaml)
ARGS       ?=
RECORDING  ?= recordings/$(notdir $(GRAPH:.yaml=.mcap))
# `make run` serves the run live on LIVE ([ADDR:]PORT): open the http://.../ URL that cohort prints
# (the page in build/web) or connect Foxglove to the ws://... one. A live run is paced at real time,
# so the demo takes its 40 simulated seconds, then ends on its own and the metrics follow.
# `make run LIVE=` runs without the live server, as fast as possible; ARGS="--rate 0" keeps the
# server but does not pace.
LIVE       ?= 127.0.0.1:8765

# Debian packages cohort builds and tests with: compilers and build tools, the libraries CMake
# finds (cyclonedds-dev for framework/dds, libwebsocketpp-dev and libasio-dev for the live
# server), clang-format (the `format` test), cyclonedds-tools (idlc for the DDS interop test,
# ddsperf for the DDS benchmark), the zstd and lz4 tools (the MCAP conformance test decompresses
# with them), gnuplot-nox (`cohort plot`), nodejs (the live page's bundle, the conformance,
# graph-schema, live and browser tests; they also run npm, which NodeSource's nodejs includes and
# Debian's leaves to the package npm), chromium (the browser tests run it headless), iproute2 and
# nftables (the DDS tests across network namespaces: ip netns, a veth pair, packet loss by nft),
# clang and libclang-rt-14-dev (the fuzz targets: libFuzzer with the sanitizers).
DEB_PACKAGES := build-essential cmake ninja-build ccache pkg-config clang-format \
  libeigen3-dev libompl-dev libsimbody-dev libccd-dev cyclonedds-dev cyclonedds-tools \
  libyaml-cpp-dev nlohmann-json3-dev libzstd-dev liblz4-dev libcli11-dev libgtest-dev \
  libbenchmark-dev libwebsocketpp-dev libasio-dev zstd lz4 gnuplot-nox nodejs chromium \
  iproute2 nftables clang libclang-rt-14-dev

# ccache: paths under the checkout count as relative, so clones elsewhere share the cache.
export CCACHE_BASEDIR ?= $(CURDIR)

# Decided when CMake is configured, not when make starts: `deps` may have just installed them.
CMAKE_LAUNCHER = $$(command -v ccache >/dev/null 2>&1 && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
GENERATOR = $$(command -v ninja >/dev/null 2>&1 && echo -G Ninja)

.PHONY: run test build bench asan deps format clean test-release test-asan test-fuzz fuzz fuzz-build references

run: build
	@mkdir -p recordings
	./$(BUILD)/cohort run $(GRAPH) --record $(RECORDING) $(if $(LIVE),--live $(LIVE)) $(ARGS)
	./$(BUILD)/cohort metrics $(RECORDING)

test: test-release test-asan test-fuzz

test-release: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

test-asan: asan
	cd $(ASAN_BUILD) && ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 900 -LE no-sanitize

# Each libFuzzer target (fuzz/) on its corpus in $(FUZZ_BUILD)/corpus/<target> (seeded from the
# test material, and kept: it grows run after run); what breaks a reader is written to
# fuzz/found/<target>/, to be fixed and then kept under fuzz/regressions/<target>/ (every kept
# input is also run by the target here and by tests/fuzz in the normal suites).
fuzz: fuzz-build
	@FUZZ_BUILD=$(FUZZ_BUILD) ./fuzz/run_fuzz.sh $(FUZZ_SECONDS)

test-fuzz: fuzz-build
	@FUZZ_BUILD=$(FUZZ_BUILD) ./fuzz/run_fuzz.sh $(FUZZ_SMOKE)

fuzz-build: deps $(FUZZ_BUILD)/CMakeCache.txt
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_targets

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

asan: deps $(ASAN_BUILD)/CMakeCache.txt
	cmake --build $(ASAN_BUILD) -j $(JOBS)

bench: build
	@for b in $(BUILD)/bench/*; do [ -x "$$b" ] || continue; echo "== $$b"; "$$b" --benchmark_min_time=0.2 || exit 1; done
	@if [ -f $(BUILD)/web/index.html ]; then echo "== web_fps"; cmake --build $(BUILD) --target web_fps; fi

$(BUILD)/CMakeCache.txt: | deps
	cmake --preset release $(GENERATOR) $(CMAKE_LAUNCHER)

$(ASAN_BUILD)/CMakeCache.txt: | deps
	cmake --preset asan $(GENERATOR) $(CMAKE_LAUNCHER)

$(FUZZ_BUILD)/CMakeCache.txt: | deps
	cmake --preset fuzz $(GENERATOR) $(CMAKE_LAUNCHER)

# Installs the Debian packages that are missing; needs root (or sudo) only when something is.
deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "cohort: installing missing Debian packages:" $$missing; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; elif command -v sudo >/dev/null 2>&1; then SUDO=sudo; else \
	    echo "cohort: these packages are missing and I am not root: $$missing" >&2; \
	    echo "cohort: run 'make' as root, or: apt-get install $$missing" >&2; exit 1; fi; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi

# Regenerates the reference recordings that tests/framework/reference_test.cpp compares against;
# run it only when a change of behaviour is intended, and commit the files with that change.
references: build
	./$(BUILD)/cohort run graphs/paper/sim1_convergence.yaml --duration 3 -q --record recordings/reference/sim1_3s.mcap
	./$(BUILD)/cohort run graphs/examples/integrator.yaml -q --record recordings/reference/integrator.mcap

format:
	@git ls-files '*.h' '*.cpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
