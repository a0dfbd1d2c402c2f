# Thin wrapper: the README's two commands. CMake presets do the real work.
JOBS ?= $(shell nproc)
SHARED ?= $(abspath ../shared)

.PHONY: all deps build-release build-dev run test asan clean format

all: build-release

deps:
	@bash packaging/install-deps.sh

build-release: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

build-dev: deps
	cmake --preset dev
	cmake --build --preset dev -j $(JOBS)

# Until the wizard exists: solve the paper's dual-robot data with the command line.
run: build-release
	./build/release/app/wirecal-cli solve --input $(SHARED)/data/mao2023/dual_robot.csv --reference KUKA

test: build-dev
	ctest --preset dev -j $(JOBS)

asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

format:
	git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build
