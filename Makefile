# Two commands on a fresh Debian 12 machine: `make run` and `make test`.
BUILD_DIR    ?= build
SANITIZE_DIR ?= build-sanitize
JOBS         ?= $(shell nproc)
CMAKE_FLAGS  ?=
SLENDER      := $(BUILD_DIR)/apps/slender/slender

.PHONY: all deps build run test test-sanitize bench clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job on the default robot.
run: build
	$(SLENDER) check
	@echo
	$(SLENDER) mission

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# Optimised (-O2 -g): Eigen without optimisation makes the statics tests minutes long under ASan.
test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSLENDER_SANITIZE=ON -DSLENDER_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD_DIR)/bench/slender_bench --benchmark_min_time=0.2

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR)
