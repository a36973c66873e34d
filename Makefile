# Convenience front end; everything goes through CMake in build/.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all deps configure build demo test test-asan bench clean

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the embedded defaults: validate, show and schedule the project's ATV example cell.
demo: build
	scripts/demo $(BUILD)

# The one test command (README and .ci/run): installs what is missing, builds, runs every test.
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The suite under AddressSanitizer and UndefinedBehaviorSanitizer.
test-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DMEND_SANITIZE=ON
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ctest --output-on-failure -j $(JOBS)

bench: build
	scripts/run-bench $(BUILD)

clean:
	rm -rf $(BUILD) build-asan
