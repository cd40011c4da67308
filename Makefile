# Thin wrapper over the CMake presets. Each target installs missing Debian packages first.
PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)

.PHONY: all deps configure build demo test test-asan bench format format-check clean

all: build

deps:
	@scripts/install-deps

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

# The main job on built-in defaults: the paper's study, results in out/paper/.
demo: build
	@scripts/demo $(BUILD)

test: build
	@ctest --preset $(PRESET)

test-asan:
	@$(MAKE) --no-print-directory PRESET=asan test

bench: build
	@$(BUILD)/bench/glidekit_bench --benchmark_min_time=0.2 $(BENCH_ARGS)

format:
	@find src apps tests bench python -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

format-check:
	@find src apps tests bench python -name '*.cpp' -o -name '*.hpp' | xargs clang-format --dry-run -Werror

clean:
	rm -rf build out
