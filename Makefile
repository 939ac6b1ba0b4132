# AgeWalk: the two commands of the README.
#   make demo   install what is missing, build (Release), run the sample comparison
#   make test   install what is missing, build, run every test
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CLI := $(BUILD_DIR)/bin/agewalk-cli
# A virtual X server for rendering. -noreset: an X server resets when its last client leaves and
# refuses connections meanwhile, which the next test process could hit.
XVFB := xvfb-run -a -s "-screen 0 1920x1080x24 -noreset"

.PHONY: all deps configure build demo test test-sanitize fuzz bench format clean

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
	@mkdir -p out
	$(XVFB) $(CLI) render sample_sessions/young-vs-elderly.agewalk.json --output out/young-vs-elderly.mp4
	$(XVFB) $(CLI) snapshot sample_sessions/young-vs-elderly.agewalk.json --time 4 --width 1920 --height 1080 --output out/young-vs-elderly.png

# Tests that render need an X server: the whole suite runs under a virtual one.
test: build
	cd $(BUILD_DIR) && $(XVFB) ctest --output-on-failure -j $(JOBS)

# The whole suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
test-sanitize: deps
	@if [ ! -f build-sanitize/build.ninja ]; then \
	  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAGEWALK_SANITIZE=ON \
	    -DAGEWALK_BUILD_BENCH=OFF; \
	fi
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  $(XVFB) ctest --output-on-failure -j $(JOBS)

# libFuzzer on every parser of user files, RUNS executions each (default one million).
fuzz: build
	@scripts/install-deps.sh fuzz
	scripts/fuzz.sh

# Engine, rendering and export (Google Benchmark), then the desktop app's playback (as fast as it goes and
# one frame per refresh) and edit-to-replot times, timed by the app itself.
bench: build
	$(BUILD_DIR)/bin/agewalk-bench
	$(XVFB) $(BUILD_DIR)/bin/agewalk-bench-render
	for size in 1280x800 1600x1000 1920x1080; do \
	  $(XVFB) $(BUILD_DIR)/bin/agewalk --size $$size --benchmark-playback 5 || exit 1; done
	$(XVFB) $(BUILD_DIR)/bin/agewalk --size 1600x1000 --benchmark-playback 5 --paced
	$(XVFB) $(BUILD_DIR)/bin/agewalk --size 1600x1000 --benchmark-edits 40
	$(XVFB) $(BUILD_DIR)/bin/agewalk --size 1600x1000 --benchmark-playback 5 --views opengl

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD_DIR) build-sanitize build-fuzz
