# Thin wrapper over CMake. On a fresh Debian 12 machine:
#   make report   install dependencies, build, run the main job (Dazhou sandstone comparison)
#   make test     install dependencies, build, run the whole test suite through ctest
BUILD ?= build
JOBS  ?= $(shell nproc)
OUT   ?= out/report
CCNBD  = $(BUILD)/cli/ccnbd

.PHONY: all deps build test report clean

all: build

deps:
	bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# The main job: the comparison report for the Dazhou sandstone specimens (default resolution).
report: build
	$(CCNBD) report --specimens data/dazhou-ccnbd.csv --out $(OUT) \
		--fem-convergence docs/fem-ystar-convergence-C-8.csv \
		$(if $(wildcard docs/gmethod-study-calibrated-runs.csv),--dem-resolution docs/gmethod-study-calibrated-runs.csv)
	$(CCNBD) geometry --specimens data/dazhou-ccnbd.csv --json $(OUT)/geometry.json
	$(CCNBD) kic --specimens data/dazhou-ccnbd.csv --json $(OUT)/kic.json
	cp data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml $(OUT)/dem-material.toml
	@if command -v python3 > /dev/null; then python3 tests/cli/check_report.py $(OUT); fi
	@echo "report: results in $(OUT)/"

clean:
	rm -rf $(BUILD)
