# riemlab: the two commands of the README's quick start, and a few more.
#   make run       install what is missing, build the riemlab program, regenerate the figures
#   make test      install what is missing, build everything, run the whole test suite (ctest)
#   make bench     build and run the benchmarks (Google Benchmark), then the application's own
#                  (riemlab figures, the explorer's frame times: bench/app_benchmarks.sh)
#   make sanitize  build with ASan + UBSan in build-asan/ and run the whole test suite there
#   make bless     re-bless the golden images after an intended change of the figures
#   make fuzz      build the libFuzzer targets with clang in build-fuzz/ and run each for
#                  FUZZ_SECONDS (60) seconds (tests/fuzz/run.sh; FUZZ_TARGETS picks some)
#   make sanitize-ci  what CI runs under ASan + UBSan (.ci/run): the engine tests, the loader tests
#                  and the replayed fuzz inputs, built at -O1 in build-sanitize-ci/
BUILD ?= build
JOBS  ?= $(shell nproc)
# Every build directory made here is configured for Ninja (cmake reads CMAKE_GENERATOR): on a
# fresh clone `make test`'s build took 437 s against 514 s with CMake's Makefiles, which spend
# CPU on each of the ~100 targets' recursive makes (docs/development.md, "Build time"). An
# existing build directory keeps the generator it was made with.
export CMAKE_GENERATOR ?= Ninja

.PHONY: all deps build run test bench sanitize sanitize-ci fuzz bless clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# The figures need only the riemlab program (and the libraries it links), not the tests.
run: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target riemlab
	./$(BUILD)/app/riemlab figures --out figures
	@echo "The paper's figures are in $(CURDIR)/figures/ (NAME.png, with NAME.json holding the numbers each one shows)."

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	./$(BUILD)/bench/riemlab_bench --benchmark_counters_tabular=true
	./bench/app_benchmarks.sh $(BUILD)

sanitize: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIEMLAB_SANITIZE=ON -DRIEMLAB_BUILD_BENCH=OFF -DRIEMLAB_BUILD_PYTHON=OFF
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0 LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan-suppressions.txt \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

FUZZ_BUILD ?= build-fuzz

fuzz: deps
	BUILD=$(FUZZ_BUILD) JOBS=$(JOBS) ./tests/fuzz/run.sh

# The sanitizer stage of CI: only the binaries it runs are built (the engine's tests, the readers
# of every input a user hands riemlab, the fuzz regressions: the tests added with SANITIZE, the
# target riemlab_sanitize_ci of tests/CMakeLists.txt), at -O1 with line tables.
SANITIZE_CI_BUILD ?= build-sanitize-ci
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan-suppressions.txt UBSAN_OPTIONS=print_stacktrace=1

sanitize-ci: deps
	cmake -S . -B $(SANITIZE_CI_BUILD) -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" \
	  -DRIEMLAB_SANITIZE=ON -DRIEMLAB_BUILD_BENCH=OFF -DRIEMLAB_BUILD_PYTHON=OFF
	cmake --build $(SANITIZE_CI_BUILD) -j $(JOBS) --target riemlab_sanitize_ci
	cd $(SANITIZE_CI_BUILD) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) -L '(^|,)sanitize(,|$$)'
	cd $(SANITIZE_CI_BUILD) && $(SANITIZE_ENV) ./tests/bimanual/test_bimanual '[csv]' && \
	  $(SANITIZE_ENV) ./tests/gui/test_gui_parts '[events]'

bless: build
	./scripts/bless-goldens.sh $(BUILD)

clean:
	rm -rf $(BUILD) build-asan
