# riemlab: the two commands of the README's quick start, and a few more.
#   make run       install what is missing, build the riemlab program, regenerate the figures
#   make test      install what is missing, build everything, run the whole test suite (ctest)
#   make bench     build and run the benchmarks (Google Benchmark), then the application's own
#                  (riemlab figures, the explorer's frame times: bench/app_benchmarks.sh)
#   make sanitize  build with ASan + UBSan in build-asan/ and run the whole test suite there
#   make bless     re-bless the golden images after an intended change of the figures
BUILD ?= build
JOBS  ?= $(shell nproc)

.PHONY: all deps build run test bench sanitize bless clean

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
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIEMLAB_SANITIZE=ON -DRIEMLAB_BUILD_BENCH=OFF
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0 LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan-suppressions.txt \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

bless: build
	./scripts/bless-goldens.sh $(BUILD)

clean:
	rm -rf $(BUILD) build-asan
