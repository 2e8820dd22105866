# Thin wrapper around CMake. `make` builds into build/, `make test` runs every test,
# `make asan` builds into build-asan/ with ASan + UBSan and runs the whole suite there.
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all test asan clean setup

all: build/Makefile
	cmake --build build -j $(JOBS)

build/Makefile: CMakeLists.txt
	cmake -S . -B build $(CMAKE_FLAGS)

test: all
	ctest --test-dir build --output-on-failure -j $(JOBS)

asan:
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DLC_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build build-asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build-asan --output-on-failure -j $(JOBS)

setup:
	scripts/setup.sh

clean:
	rm -rf build build-asan

# Re-renders the Lamp page's figures from examples/ into docs/gallery/ (needs ImageMagick).
.PHONY: gallery
gallery: all
	scripts/gallery.sh build/lucerna
