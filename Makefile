# Thin wrapper: the README's two commands. CMake presets do the real work.
JOBS ?= $(shell nproc)

.PHONY: all deps build-release build-dev run test asan tsan clean format package

all: build-release

deps:
	@bash packaging/install-deps.sh

build-release: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

build-dev: deps
	cmake --preset dev
	cmake --build --preset dev -j $(JOBS)

# The wizard on the demo: a simulated sensor and cell, no hardware needed. Without a display, the
# command line solves the paper's dual-robot data (the sample data in resources/data) instead.
run: build-release
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then ./build/release/app/wirecal --demo; \
	else echo "make run: no display; solving the paper's data with wirecal-cli instead"; \
	./build/release/app/wirecal-cli solve --input resources/data/mao2023/dual_robot.csv --reference KUKA; fi

test: build-dev fuzz
	ctest --preset dev -j $(JOBS)

# The Debian package (CPack) from the release build: build/release/package/wirecal_VERSION_ARCH.deb
package: build-release
	cd build/release && cpack -G DEB
	@ls -1 build/release/package/*.deb

# The parsers' libFuzzer targets (Clang, ASan + UBSan), FUZZ_SECONDS each on the committed seeds.
.PHONY: fuzz
FUZZ_SECONDS ?= 20
fuzz: deps
	cmake --preset fuzz
	cmake --build --preset fuzz -j $(JOBS)
	FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_JOBS=$(JOBS) bash tests/fuzz/run.sh build/fuzz

asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

# The calibration engine's tests under ThreadSanitizer: a solve runs its independent parts on all cores.
tsan: deps
	cmake --preset tsan
	cmake --build --preset tsan -j $(JOBS)
	ctest --preset tsan -j $(JOBS)

format:
	git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build
