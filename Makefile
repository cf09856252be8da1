# Thin wrapper over CMake presets. `make run` and `make test` are the two commands of the README.
JOBS ?= 2
BUILD := build/release
FUZZ_BUILD := build/fuzz
HAWSER := $(BUILD)/hawser
EXAMPLE := examples/semi-400m
FUZZ_SECONDS ?= 10

.PHONY: all deps build run test regold fuzz bench format clean

all: build

deps:
	@scripts/install-deps.sh

build: deps
	@cmake --preset release > /dev/null
	@cmake --build --preset release -j $(JOBS)

run: build
	@scripts/run-example.sh $(HAWSER) $(EXAMPLE) out

test: build fuzz
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE long

# Rewrites the expected part of every golden file (tests/regression/) from the current executable,
# keeping the tolerances; review the diff (`git diff tests/regression`) like code.
regold:
	@cmake --preset release > /dev/null
	@cmake --build --preset release -j $(JOBS) --target hawser
	@scripts/golden.py regen --hawser $(HAWSER)

# Short libFuzzer runs of every reader (seeded with the example decks); FUZZ_SECONDS each, JOBS
# readers at a time (each run is one process on one core).
fuzz: deps
	@cmake --preset fuzz > /dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	@scripts/run-fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(JOBS)

bench: build
	@$(BUILD)/bench/hawser_bench --benchmark_min_time=0.2

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf build out
