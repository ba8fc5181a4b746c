# gridnbv top-level commands. See README.md.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=

# Debian packages: the core set builds the library, the CLI, the tests, the benchmarks and the ROS
# node;
# deps-bench adds the peers bench_icp compares with (PCL, Open3D and their VTK and Qt), deps-fuzz
# clang for `make fuzz`. The build works without the extras (their cases are skipped, with a
# message from cmake).
DEB_CORE := build-essential cmake pkg-config git \
  libeigen3-dev libembree-dev libnanoflann-dev libceres-dev libyaml-cpp-dev nlohmann-json3-dev \
  libcli11-dev libassimp-dev libtinyxml2-dev libpng-dev libstb-dev \
  liboctomap-dev libgtest-dev libgmock-dev libbenchmark-dev libgif-dev \
  python3-matplotlib clang-format time
# ROS 1 (Debian's own packages): gridnbv_node, the simulator node, make test-ros, grid --bag.
DEB_ROS := libroscpp-dev librosbag-dev libtf2-ros-dev libactionlib-dev libsensor-msgs-dev \
  libnav-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev libstd-srvs-dev \
  libmove-base-msgs-dev libtopic-tools-dev python3-rosmaster python3-roslaunch python3
# The replay viewer's browser test (tests/viewer): Debian's Chromium, driven by puppeteer-core.
DEB_VIEWER := chromium
DEB_BENCH := libpcl-dev libopen3d-dev
DEB_FUZZ := clang libclang-rt-14-dev libomp-dev

.PHONY: deps deps-bench deps-fuzz build test test-asan test-ros demo bench fuzz clean

# apt-get only for the packages that are missing (idempotent, no root needed when none is).
define install_missing
	@missing=$$(for p in $(1); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; \
	done); \
	if [ -n "$$missing" ]; then \
	  echo "make $@: installing $$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "make $@: all packages present"; fi
endef

deps:
	$(call install_missing,$(DEB_CORE) $(DEB_ROS) $(DEB_VIEWER))
	@# Node.js and npm build the viewer (viewer/): Debian's, unless some npm is on the PATH already
	@# (Debian's npm package conflicts with NodeSource's nodejs, which brings its own npm).
	@if ! command -v npm >/dev/null; then \
	  echo "make deps: installing nodejs npm"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends nodejs npm; \
	fi

deps-bench: deps
	$(call install_missing,$(DEB_BENCH))

deps-fuzz: deps
	$(call install_missing,$(DEB_FUZZ))

build:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j$(JOBS)

test: deps build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

test-asan: deps
	$(MAKE) build BUILD=build-asan CMAKE_FLAGS="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRIDNBV_SANITIZE=ON -DGRIDNBV_BUILD_BENCH=OFF -DGRIDNBV_ROS=OFF"
	ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-asan --output-on-failure -j$(JOBS)

# The lab explored through ROS 1 alone (docs/ros.md): its own rosmaster on a free loopback port,
# gridnbv_sim_node, gridnbv_node; then `grid --bag` on the bag it recorded.
test-ros: deps build
	@test -x $(BUILD)/bin/gridnbv_ros_check || { echo "make test-ros: no gridnbv_ros_check (cmake found no ROS 1)"; exit 1; }
	$(BUILD)/bin/gridnbv_ros_check --out $(BUILD)/ros-check

# libFuzzer harnesses (fuzz/, docs/limits.md) with ASan and UBSan, FUZZ_SECONDS each (60).
FUZZ_SECONDS ?= 60
fuzz: deps-fuzz
	CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DGRIDNBV_FUZZ=ON -DGRIDNBV_BUILD_TESTS=OFF -DGRIDNBV_BUILD_BENCH=OFF
	cmake --build build-fuzz -j$(JOBS)
	FUZZ_SECONDS=$(FUZZ_SECONDS) fuzz/run.sh build-fuzz

demo: deps build
	$(BUILD)/bin/gridnbv explore --world builtin:lab --out out/demo --force

bench: deps-bench build
	@set -e; for b in $(BUILD)/bin/bench_*; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD) build-asan build-fuzz
