# AgeWalk: the two commands of the README.
#   make demo   install what is missing, build (Release), run the sample comparison
#   make test   install what is missing, build, run every test
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CLI := $(BUILD_DIR)/bin/agewalk-cli

.PHONY: all deps configure build demo test bench format clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@if [ ! -f $(BUILD_DIR)/build.ninja ]; then \
	  cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE); \
	fi

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job: the default sample session, young (25) against elderly (80) at their preferred speeds,
# then the seed paper's mechanism alone: the same body at the same speed with hip flexion scaled by 0.8.
demo: build
	$(CLI) metrics sample_sessions/young-vs-elderly.agewalk.json
	@echo
	$(CLI) metrics sample_sessions/identity-vs-reduced-hip.agewalk.json

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD_DIR)/bin/agewalk-bench

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD_DIR)
