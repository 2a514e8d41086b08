# One entry point for the whole stack. See README.md.
#   make demo   install what is missing, build, run the main job headless
#   make test   install, build, run every gtest/rostest (two_hosts alone after the others),
#               the install-space test, format check and a short fuzz run;
#               last line "N passed, N failed"
#   make bench  Google Benchmark binaries of the cores
#   make fuzz   libFuzzer targets of the loaders and kinematics, FUZZ_TIME s each (fuzz/README.md)
#   make campaign  the validation campaign: 1000 randomised drives in-process on a Dask
#               LocalCluster (one worker per core), into bags/campaign (CAMPAIGN_ARGS: --drives,
#               --seed, --scheduler tcp://host:8786, ...; docs/campaign.md)
SHELL := /bin/bash
WS    := $(CURDIR)/catkin_ws
# Debian's ROS needs Debian's python3 (the machine's pyenv python lacks catkin_pkg).
ROSENV := export PATH=/usr/bin:$$PATH; export ROS_HOME=$(WS)/.ros_home; export ROS_LOG_DIR=$(WS)/.ros_home/log; export AURIGA_BAGS=$(CURDIR)/bags;
CATKIN := $(ROSENV) cd $(WS) && catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON
JOBS  ?= 2
VEHICLES := config/vehicles/auriga_off_off.yaml config/vehicles/auriga_off_on.yaml
DEMO_RATE ?= 3
SHOT_BAG ?= bags/off_on_reverse/run.bag
SHOT_TIMES ?= 40 110 180
FUZZ_TIME ?= 60
# make test fuzzes every target this long (7 targets: about 1.5 min, plus 2 min to build once)
FUZZ_TEST_TIME ?= 10

.PHONY: all deps build test test-install test-repeat test-two-hosts demo bench campaign screenshots fuzz format format-check clean

all: build

deps:
	@bash scripts/install_deps.sh

# catkin caches the environment of the tests (build/catkin_generated/setup_cached.sh) when CMake
# configures, and only with the directories that exist then: on a fresh clone the generated Python
# messages (devel/lib/python3/dist-packages) come later, so CMake is run once more when they are
# missing from it.
# Progress: one line per built target (scripts/progress.py); the whole output in build/make_build.log.
build: deps
	@mkdir -p $(WS)/build; echo "[build] catkin_make -j$(JOBS) (log: $(WS)/build/make_build.log)"
	@$(CATKIN) -j$(JOBS) 2>&1 | /usr/bin/python3 $(CURDIR)/scripts/progress.py build $(WS)/build/make_build.log; \
	  rc=$${PIPESTATUS[0]}; if [ $$rc -ne 0 ]; then tail -n 30 $(WS)/build/make_build.log; fi; exit $$rc
	@if [ -d $(WS)/devel/lib/python3/dist-packages ] && \
	    ! grep -q "devel/lib/python3/dist-packages" $(WS)/build/catkin_generated/setup_cached.sh; then \
	  echo "[build] re-running CMake: the test environment lacks the generated Python messages"; \
	  $(CATKIN) --force-cmake -j$(JOBS) 2>&1 | tail -n 5; exit $${PIPESTATUS[0]}; fi

test: build
	@rm -rf $(WS)/build/test_results
	@echo "[test] catkin_make run_tests: building the tests, then one line per test started (log: $(WS)/build/run_tests.log)"
	@$(CATKIN) -j$(JOBS) run_tests 2>&1 | /usr/bin/python3 $(CURDIR)/scripts/progress.py test $(WS)/build/run_tests.log; \
	  rc=$${PIPESTATUS[0]}; \
	  if [ $$rc -ne 0 ]; then tail -n 30 $(WS)/build/run_tests.log; echo "[test] catkin_make run_tests exited $$rc (see $(WS)/build/run_tests.log)"; fi
	@echo "[test] two_hosts.test alone (its stop-time claims need the cores to itself; log: $(WS)/build/two_hosts.log)"
	@$(ROSENV) source $(WS)/devel/setup.bash && \
	  rostest --results-base-dir $(WS)/build/test_results --results-filename two_hosts.xml \
	    auriga_bringup two_hosts.test > $(WS)/build/two_hosts.log 2>&1; \
	  grep -E "^(fault|link down|delay|60 %|stops without)|RESULT|skipped" $(WS)/build/two_hosts.log | sed 's/^/[two_hosts] /' || true
	@bash scripts/format_check.sh --junit $(WS)/build/test_results/format/format_check.xml || true
	@bash scripts/install_test.sh --junit $(WS)/build/test_results/install/install_space.xml || true
	@bash scripts/fuzz.sh --time $(FUZZ_TEST_TIME) --junit $(WS)/build/test_results/fuzz/fuzz.xml || true
	@$(ROSENV) /usr/bin/python3 scripts/test_summary.py $(WS)/build/test_results

# the stack from a `catkin_make install` prefix alone: compute_limits, a short lane experiment,
# analyze_bag (also part of `make test`)
test-install: deps
	@bash scripts/install_test.sh

# the whole suite N times from fresh clones of HEAD (HOGS busy loops beside it), with a table
N ?= 10
HOGS ?= 0
test-repeat: deps
	@bash scripts/test_repeat.sh -n $(N) --hogs $(HOGS)

# the two-computer rostest alone (root: network namespaces, veth, tc, nftables; also in `make test`)
test-two-hosts: build
	@$(ROSENV) source $(WS)/devel/setup.bash && rostest auriga_bringup two_hosts.test --text

demo: build
	@$(ROSENV) source $(WS)/devel/setup.bash && \
	  for f in $(VEHICLES); do rosrun auriga_trailers compute_limits $$f || exit 1; echo; done && \
	  rosrun auriga_bringup run_experiments --rate $(DEMO_RATE)

CAMPAIGN_ARGS ?=
campaign: build
	@$(ROSENV) source $(WS)/devel/setup.bash && rosrun auriga_bringup campaign $(CAMPAIGN_ARGS)

# RViz views rendered offscreen (Xvfb): the simulator live, and an experiment bag at chosen times
screenshots: build
	@$(ROSENV) source $(WS)/devel/setup.bash && mkdir -p out && \
	  for v in auriga_off_off auriga_off_on; do bash scripts/sim_screenshot.sh $$v out/rviz_$$v.png || exit 1; done && \
	  if [ -f $(SHOT_BAG) ]; then bash scripts/bag_screenshots.sh $(SHOT_BAG) auriga_off_on $(dir $(SHOT_BAG))screenshots $(SHOT_TIMES); \
	  else echo "no $(SHOT_BAG) yet (make demo writes it): bag screenshots skipped"; fi

bench: build
	@set -o pipefail; $(ROSENV) source $(WS)/devel/setup.bash && \
	  for b in $(WS)/devel/lib/*/bench_*; do echo "== $$(basename $$b)"; $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true | grep -v -E "_(mean|stddev|cv) " || exit 1; done

# libFuzzer (clang-14, ASan + UBSan), no ROS needed: fuzz/build, crashes into fuzz/artifacts/
fuzz: deps
	@bash scripts/fuzz.sh --time $(FUZZ_TIME)

format:
	@bash scripts/format_check.sh --fix

format-check:
	@bash scripts/format_check.sh

clean:
	rm -rf $(WS)/build $(WS)/devel $(WS)/.ros_home
