# SPDX-License-Identifier: MIT
# Thin wrapper around CMake. `make` builds into build/, `make test` runs every test,
# `make asan` builds into build-asan/ with ASan + UBSan and runs the whole suite there.
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all test asan clean setup bench install uninstall deb deb-check
# `make install` (docs/install.md): PREFIX (default /usr/local) and DESTDIR as usual; the GNU
# install dirs (bin, lib or lib/<multiarch>, include, share/man, …) follow from PREFIX.
PREFIX ?= /usr/local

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

# The benchmark (docs/performance.md): a Release build with the raw-Embree limit, then the
# runner; needs POV-Ray 3.7 (apt-get install povray). Not part of `make test`.
bench:
	cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DLC_BENCH=ON $(CMAKE_FLAGS)
	cmake --build build-bench --target lucerna_cli embree_limit -j 2
	python3 bench/run.py --build build-bench $(BENCH_FLAGS)

setup:
	scripts/setup.sh

install:
	cmake -S . -B build -DCMAKE_INSTALL_PREFIX=$(PREFIX) $(CMAKE_FLAGS)
	cmake --build build -j $(JOBS)
	DESTDIR=$(DESTDIR) cmake --install build

# Removes what the last `make install` installed (build/install_manifest.txt); the same DESTDIR.
uninstall:
	DESTDIR=$(DESTDIR) scripts/uninstall.sh build/install_manifest.txt

# The Debian packages (debian/): lucerna, liblucerna0, liblucerna-dev, python3-lucerna in ../
deb:
	dpkg-buildpackage -us -uc -b

# Builds the packages in a scratch copy and checks them: lintian, contents, install and use.
deb-check:
	scripts/deb-check.sh

clean:
	rm -rf build build-asan build-bench

# Re-renders the Lamp page's figures from examples/ into docs/gallery/ (needs ImageMagick).
.PHONY: gallery
gallery: all
	scripts/gallery.sh build/lucerna
