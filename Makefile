# Quick start (fresh Debian 12):  make demo   |   make test
# Both install missing Debian packages (scripts/install-deps.sh), configure and build first.
BUILD      ?= build
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=
GENERATOR  := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")
# ccache keys on paths relative to the checkout, so a clone elsewhere reuses the cache.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := true
ifdef CI
CMAKE_ARGS += -DAIRET_WERROR=ON
endif

.PHONY: all deps configure build demo test sanitize tsan fuzz format format-check clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@if [ ! -f $(BUILD)/CMakeCache.txt ]; then cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_ARGS); \
	 else cmake $(BUILD) $(CMAKE_ARGS) >/dev/null; fi

build: configure
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BUILD)/bin/airet demo

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# ASan + UBSan build of everything, then the whole test suite under it.
sanitize: deps
	cmake -S . -B build-asan $(GENERATOR) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="-O1" \
	  -DAIRET_SANITIZE=ON -DAIRET_BUILD_BENCH=OFF $(CMAKE_ARGS)
	cmake --build build-asan -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-asan --output-on-failure -j$(JOBS)

# ThreadSanitizer build of the bt room alone (its library, CLI and tests), then the bt tests under
# it: the thread tests, the Groot2 publisher's and the rest. libzmq is linked, not loaded later;
# tests/bt/tsan.supp lists what TSan cannot see inside it.
TSAN_FLAGS := -fsanitize=thread -fno-omit-frame-pointer
tsan: deps
	cmake -S . -B build-tsan $(GENERATOR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS="$(TSAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(TSAN_FLAGS)" \
	  -DCMAKE_SHARED_LINKER_FLAGS="$(TSAN_FLAGS)" -DAIRET_ROOMS=bt -DAIRET_DEFER_LIBRARIES=OFF \
	  -DAIRET_BUILD_BENCH=OFF -DAIRET_BUILD_EXAMPLES=OFF $(CMAKE_ARGS)
	cmake --build build-tsan -j$(JOBS) --target test_bt
	TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(CURDIR)/tests/bt/tsan.supp" \
	  build-tsan/tests/test_bt

# libFuzzer targets (clang), each run for FUZZ_SECONDS.
FUZZ_SECONDS ?= 30
FUZZ_ROOMS   ?= knowledge;bt
fuzz: deps
	CXX=clang++ cmake -S . -B build-fuzz $(GENERATOR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAIRET_FUZZ=ON \
	  -DAIRET_ROOMS="$(FUZZ_ROOMS)" \
	  -DAIRET_BUILD_TESTS=OFF -DAIRET_BUILD_BENCH=OFF
	cmake --build build-fuzz -j$(JOBS)
	bash scripts/run-fuzzers.sh build-fuzz/fuzz $(FUZZ_SECONDS)

SOURCES = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)
format:
	clang-format -i $(SOURCES)

format-check:
	clang-format --dry-run --Werror $(SOURCES)

clean:
	rm -rf $(BUILD) build-asan build-tsan build-fuzz
