# Quick start: `make run` and `make test`. Everything else goes through CMake presets.
JOBS ?= $(shell nproc)
BUILD := build/release
SPHASE := $(BUILD)/apps/sphase/sphase

.PHONY: deps build run test bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

# The default case (the paper's Rayleigh-Taylor at 60x120), compared with its reference and plotted.
run: build
	$(SPHASE) validate rayleigh_taylor --overwrite --output output/rayleigh_taylor

test: build
	ctest --preset release -j $(JOBS)

bench: build
	$(BUILD)/bench/sphase_bench

clean:
	rm -rf build
