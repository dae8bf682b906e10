# The front door. CMake is the build; these targets are what the README shows.
#   make run     install missing Debian packages, build (Release), render Cornell
#   make test    build and run every test through ctest
#   make asan    the whole test suite under AddressSanitizer + UBSan
#   make asan-inputs  the same for the tests that feed the program untrusted
#                files and options (what CI runs besides make test)
#   make bench   benchmarks (figures printed, never asserted)
#   make scenes  regenerate scenes/*.gltf from scenes/generate_scenes.cpp
#   make golden  rerun the golden runs, rewrite tests/golden/golden.expected
#                (their files in $(OUT)/golden/; notes/formats.md, "Golden runs")
#   make conformance  rewrite the conformance set: tests/data/conformance/*.gltf
#                and the hashes of its runs (their files in $(OUT)/conformance/;
#                notes/formats.md, "Conformance set")

BUILD     ?= build
ASAN      ?= build-asan
JOBS      ?= 2
OUT       ?= out
PACKAGES  := g++ make cmake pkg-config libtinygltf-dev libopenexr-dev libgtest-dev libstb-dev
BIN       := $(BUILD)/photonshoot

.PHONY: all deps build run test asan asan-inputs bench scenes golden conformance clean

all: build

# Installs what is missing, and only that; says clearly why when it cannot.
deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" != 0 ]; then \
	    echo "photonshoot: missing Debian packages:$$missing; run 'make deps' as root (or: sudo apt-get install$$missing)" >&2; exit 1; \
	  fi; \
	  echo "photonshoot: installing$$missing"; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  { apt-get update -qq && apt-get install -y -qq --no-install-recommends $$missing; } || \
	    { echo "photonshoot: apt-get could not install$$missing (no network or no Debian mirror?)" >&2; exit 1; }; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

run: build
	@mkdir -p $(OUT)
	$(BIN) render scenes/cornell.gltf --method pt --spp 64 --width 256 --height 256 --seed 1 --out $(OUT)/cornell.exr

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

asan: deps
	cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DPHOTONSHOOT_SANITIZE=ON
	cmake --build $(ASAN) -j $(JOBS)
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

# The tests whose input is a file or an option a user wrote: parsers, the fuzz
# cases, the I/O error paths. Only their binaries are built (ctest label = binary).
ASAN_INPUT_TESTS := test_fuzz_inputs test_json_reader test_gltf_json_checks test_gltf_errors \
                    test_gltf_reader test_rays_hits test_input_files test_exr_io test_options \
                    test_scene_scale
empty :=
space := $(empty) $(empty)
asan-inputs: deps
	cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DPHOTONSHOOT_SANITIZE=ON
	cmake --build $(ASAN) -j $(JOBS) --target $(ASAN_INPUT_TESTS)
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -L '^($(subst $(space),|,$(strip $(ASAN_INPUT_TESTS))))$$'

bench: build
	bash tests/bench/run_bench.sh $(BUILD)

scenes: build
	$(BUILD)/generate_scenes scenes

# A change that moves a golden hash says why in its commit message.
golden: build
	bash tests/golden/make_golden.sh $(BUILD) $(OUT)/golden > tests/golden/golden.expected.tmp
	mv tests/golden/golden.expected.tmp tests/golden/golden.expected
	@echo "make golden: $$(wc -l < tests/golden/golden.expected) stage outputs hashed into tests/golden/golden.expected"

# A change that moves a conformance hash says why in its commit message.
conformance: build
	$(BUILD)/generate_conformance tests/data/conformance
	bash tests/conformance/run_conformance.sh $(BUILD) $(OUT)/conformance
	cp $(OUT)/conformance/hashes.txt tests/data/conformance/conformance.expected
	@echo "make conformance: $$(wc -l < tests/data/conformance/conformance.expected) outputs hashed into tests/data/conformance/conformance.expected"

clean:
	rm -rf $(BUILD) $(ASAN)

# The paper's experiments (issue #5; tests/experiments/, notes/results.md):
#   make references         the reference image per scene into scenes/ (hours)
#   make experiments        the full experiment into notes/results/full/ (about 24 h)
#   make references-scaled  the references at a sixteenth of the pixels (about 32 min)
#   make experiments-scaled the experiment at a sixteenth of pixels, photons and
#                           time, into notes/results/scaled-v2/ (about 90 min; the
#                           first run, made by older code, stays in notes/results/scaled/)
#   make experiments-quick  the same pipeline, small, into notes/results/quick/ (minutes)
#   make experiments-sweep  each method at 20 settings (photons per pass x R_0) on the
#                           Door and the Dark Room, into notes/results/scaled-v3/sweep.csv,
#                           sweep_best.md and sweep_best.csv (scaled: 3.8 h of machine time in all,
#                           at 37.5 s; run it in parts: SCENES=door, SEEDS=1, METHODS="ups rapt";
#                           it resumes)
#   make experiments-sweep-plan  the sweep's runs still to do and their machine time
#   make experiments-hard-door   the Door opened 3 degrees, every method, 3 seeds at
#                           the longest Door budget, into the variant's results (scaled-v2)/hard_door/
#                           (scaled: 1.1 h of runs and an 8 min reference); SETTINGS=best: each
#                           method at its best Door setting of the sweep, into scaled-v3/hard_door_best/
#   make experiments-hard-door-plan  its runs still to do and their machine time
#   make experiments-mechanism   ups, rapt and ours at equal iterations, 16 seeds: the
#                           per-pixel variance binned by ours' maps, into
#                           notes/results/scaled-v3/mechanism/ (about 35 min of machine time)
#   make experiments-mechanism-plan  its runs still to do and their machine time
# VARIANT is scaled unless given (quick: the same in minutes, as a check).
# PHOTONSHOOT is the binary the experiments run (default: this build's); give a
# frozen one so that code changes during a long run do not mix two binaries.
# NICE (default 0) runs the experiments under nice -n NICE.
# Runs resume: a finished run is kept, so each target can be stopped and rerun.
# Only these targets install the plotting and image tools.
EXPERIMENT_PACKAGES := gnuplot-nox imagemagick fonts-dejavu-core

VARIANT ?= scaled
PHOTONSHOOT ?= $(BIN)
NICE ?= 0
EXPERIMENT_RUN = PHOTONSHOOT=$(PHOTONSHOOT) JOBS=$(JOBS) nice -n $(NICE)

.PHONY: experiment-deps references experiments experiments-quick references-scaled experiments-scaled sppm-bias \
        experiments-sweep experiments-sweep-plan experiments-hard-door experiments-hard-door-plan \
        experiments-mechanism experiments-mechanism-plan

experiment-deps:
	@$(MAKE) --no-print-directory deps PACKAGES="$(PACKAGES) $(EXPERIMENT_PACKAGES)"

references: build
	PHOTONSHOOT=$(PHOTONSHOOT) bash tests/experiments/make_references.sh --jobs $(JOBS)

experiments: build experiment-deps
	$(EXPERIMENT_RUN) bash tests/experiments/run_experiments.sh full

references-scaled: build
	PHOTONSHOOT=$(PHOTONSHOOT) bash tests/experiments/make_references.sh --profile scaled --out-dir scenes/reference-scaled --jobs $(JOBS)

experiments-scaled: build experiment-deps
	$(EXPERIMENT_RUN) bash tests/experiments/run_experiments.sh scaled

experiments-quick: build experiment-deps
	rm -rf notes/results/quick/runs
	$(EXPERIMENT_RUN) bash tests/experiments/run_experiments.sh quick

experiments-sweep: build experiment-deps
	$(EXPERIMENT_RUN) bash tests/experiments/sweep.sh $(VARIANT)

experiments-sweep-plan: build
	PHOTONSHOOT=$(PHOTONSHOOT) JOBS=$(JOBS) DRY_RUN=1 bash tests/experiments/sweep.sh $(VARIANT)

experiments-hard-door: build experiment-deps
	GENERATE_SCENES=$(BUILD)/generate_scenes $(EXPERIMENT_RUN) bash tests/experiments/hard_door.sh $(VARIANT)

experiments-hard-door-plan: build
	PHOTONSHOOT=$(PHOTONSHOOT) GENERATE_SCENES=$(BUILD)/generate_scenes JOBS=$(JOBS) DRY_RUN=1 bash tests/experiments/hard_door.sh $(VARIANT)

# The mechanism at equal iterations (issue 27, part 1; not timed, so JOBS=1
# on a loaded machine only spares the others): tests/tools/variance_bins
# makes the statistics.
experiments-mechanism: build experiment-deps
	VARIANCE_BINS=$(BUILD)/variance_bins $(EXPERIMENT_RUN) bash tests/experiments/variance_mechanism.sh $(VARIANT)

experiments-mechanism-plan: build
	PHOTONSHOOT=$(PHOTONSHOOT) JOBS=$(JOBS) DRY_RUN=1 bash tests/experiments/variance_mechanism.sh $(VARIANT)

# SPPM's own bias against iterations (issue 12, notes/sppm_bias.md): UPS
# against the path tracer on the three scenes, the Door's edges at 128x72
# and a thin gap, into notes/results/sppm_bias/ (about 18 min of one core,
# JOBS cases at once).
# Never part of make test.
sppm-bias: build
	PHOTONSHOOT=$(PHOTONSHOOT) JOBS=$(JOBS) THIN_GAP_SCENE=$(BUILD)/thin_gap_scene REGION_BIAS=$(BUILD)/region_bias \
	  bash tests/experiments/sppm_bias.sh notes/results/sppm_bias
