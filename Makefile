# Two commands on a fresh Debian 12 machine: `make run` and `make test`.
#   make run          the slender CLI alone (and what it links), then the main job on the default robot
#   make test         the library, the CLI and the tests; every test but the `long` ones
#   make test-long    the `long` tests (sweeps, matrices, a pass over every benchmark), Release
#   make test-sanitize  the library, the CLI and the tests under ASan + UBSan; every test but `long`
#   make bench        the Google Benchmark suite
#   make fuzz         the libFuzzer targets (clang), FUZZ_SECONDS each (docs/fuzzing.md)
# docs/testing.md says what runs where.
BUILD_DIR    ?= build
SANITIZE_DIR ?= build-sanitize
FUZZ_DIR     ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := robot_file scene_file csv lists configuration_file
JOBS         ?= $(shell nproc)
CMAKE_FLAGS  ?=
SLENDER      := $(BUILD_DIR)/apps/slender/slender
CTEST        := ctest --output-on-failure -j $(JOBS)

.PHONY: all deps build cli run test test-long build-sanitize test-sanitize bench build-fuzz fuzz clean

all: build

deps:
	@./scripts/install-deps.sh

# The CLI's and the tests' own code at -O1, the library at Release's -O3 (cmake/SlenderHelpers.cmake).
$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DSLENDER_APP_OPTIMIZATION=-O1 \
	      -DPython_EXECUTABLE=/usr/bin/python3 $(CMAKE_FLAGS)

# The library, the CLI and the tests (not the benchmarks: `make bench`).
build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

cli: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS) --target slender_cli

# The main job on the default robot.
run: cli
	$(SLENDER) check
	@echo
	$(SLENDER) mission

# Each ctest run also writes a JUnit file into its build folder (scripts/ci-times.sh reads them).
test: build
	$(CTEST) --test-dir $(BUILD_DIR) --label-exclude long --output-junit junit-test.xml

test-long: build
	cmake --build $(BUILD_DIR) -j $(JOBS) --target slender_bench
	$(CTEST) --test-dir $(BUILD_DIR) --label-regex long --output-junit junit-test-long.xml

# The library at -O1 without debug information, the CLI's and the tests' own code at -O0, without
# benchmarks or long tests (it never runs them): Eigen without optimisation makes the statics
# tests minutes long under ASan, while -O2 -g (session 5's) compiles a statics file about twice as
# slowly (generalized_forces.cpp under ASan, same load: -O2 -g 112 s, -O1 -g 62 s, -O1 53 s); the
# tests' and the CLI's own code do no computing of their own and compile 2.5 times faster at -O0.
# Reports still name functions (frame pointers); for file:line, build
# it yourself with CMAKE_FLAGS='-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g"'.
build-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" \
	      -DSLENDER_APP_OPTIMIZATION=-O0 -DSLENDER_SANITIZE=ON -DSLENDER_BUILD_BENCHMARKS=OFF \
	      -DSLENDER_BUILD_LONG_TESTS=OFF -DSLENDER_BUILD_PYTHON=OFF $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)

# The reach-patch suite and one loaded navigate, 43 and 25 s of the same planner under ASan, are
# left to the Release run (docs/testing.md): the reach solver and navigate run under the
# sanitizers in PlanningReach.* and the CLI's other navigate tests too.
SANITIZE_SKIP ?= ^ReachPatch\.\*$$|^Reliability\.NavigateWithTheLoadedArmInCollisionIsNotComplete$$
test-sanitize: build-sanitize
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  $(CTEST) --test-dir $(SANITIZE_DIR) --label-exclude long --exclude-regex '$(SANITIZE_SKIP)' \
	  --output-junit junit-test-sanitize.xml

bench: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS) --target slender_bench
	$(BUILD_DIR)/bench/slender_bench --benchmark_min_time=0.2

# The fuzz targets of fuzz/ with clang, libFuzzer, ASan and UBSan (docs/fuzzing.md): only the
# library and the targets, at -O1 (reports name functions; for file:line add
# CMAKE_FLAGS='-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g"').
build-fuzz: deps
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" -DSLENDER_FUZZ=ON -DSLENDER_BUILD_TESTS=OFF \
	      -DSLENDER_BUILD_BENCHMARKS=OFF -DSLENDER_BUILD_APPS=OFF -DSLENDER_BUILD_PYTHON=OFF -DSLENDER_PCH=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_DIR) -j $(JOBS)

# Each target for FUZZ_SECONDS on its own copy of fuzz/corpus/<target> in $(FUZZ_DIR)/corpus
# (which it grows; the repository's seeds stay as they are). A crash, a leak, a sanitizer report,
# an input slower than 10 s or an exception other than slender::Error is a finding: its input is
# written to $(FUZZ_DIR)/findings/, the other targets still run, and make fails.
fuzz: build-fuzz
	@status=0; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$t $(FUZZ_DIR)/findings; \
	  cp -n fuzz/corpus/$$t/* $(FUZZ_DIR)/corpus/$$t/; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  SLENDER_DATA_DIR=$(CURDIR) $(FUZZ_DIR)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	    -print_final_stats=1 -artifact_prefix=$(FUZZ_DIR)/findings/$$t- $(FUZZ_DIR)/corpus/$$t \
	    || { echo "fuzz: $$t FOUND a problem (input in $(FUZZ_DIR)/findings/)"; status=1; }; \
	done; exit $$status

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
