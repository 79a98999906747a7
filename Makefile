# uvswarm — two entry points: `make reproduce` (install everything, run the paper reproduction)
# and `make test` (install everything, run ctest and pytest).
#
# One CMake build: the wheel is built by pip (isolated scikit-build-core build) in the kept
# directory $(BUILD); `make test` configures the same tree with UVSWARM_BUILD_TESTS=ON, so the
# ctest executables reuse the core objects the module was built from (no second build), and
# ctest runs in that directory. ccache is used when installed. Progress is printed while
# building (the full log is in $(BUILD)-pip.log).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
BUILD  ?= build/wheel
JOBS   ?= $(shell nproc)
CCACHE := $(shell command -v ccache 2>/dev/null)
EXTRAS ?= test,plot,progress,campaign
# pyrvo (RVO2, the oracle of the ORCA tests) without its unused heavy dependency: --no-deps.
PYRVO  := "pyrvo>=0.4.3,<0.5"

SKBUILD := --config-settings=build-dir=$(BUILD) \
           $(if $(CCACHE),--config-settings=cmake.define.CMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))
PIP     := CMAKE_BUILD_PARALLEL_LEVEL=$(JOBS) bash scripts/pip-install.sh $(PY) $(BUILD)-pip.log

.PHONY: all deps venv install install-tests install-dev reproduce safety test ctest pytest bench clean \
        sanitize tsan

all: install

deps:
	bash scripts/install-system-deps.sh

$(VENV)/bin/python:
	$(PYTHON) -m venv $(VENV)

venv: $(VENV)/bin/python

# The way users install it: isolated build of the wheel (scikit-build-core + pybind11).
install: deps venv
	$(PIP) "$(EXTRAS)" $(SKBUILD)
	$(PY) -m pip install -q --no-compile --no-deps $(PYRVO)

# The same install, with the ctest executables built in the same tree.
install-tests: deps venv
	$(PIP) "$(EXTRAS)" $(SKBUILD) --config-settings=cmake.define.UVSWARM_BUILD_TESTS=ON
	$(PY) -m pip install -q --no-compile --no-deps $(PYRVO)

# Fast edit-compile loop for developers.
install-dev: deps venv
	$(PY) -m pip install -q scikit-build-core pybind11 ninja ".[$(EXTRAS)]"
	$(PY) -m pip install -q --no-build-isolation -e .
	$(PY) -m pip install -q --no-compile --no-deps $(PYRVO)

# The reproduction needs only the plotting and progress extras (not the test oracles or Dask).
reproduce: EXTRAS = plot,progress
reproduce: install
	$(VENV)/bin/uvswarm reproduce --out results
	@echo "uvswarm is installed in $(VENV): run $(VENV)/bin/uvswarm, or 'source $(VENV)/bin/activate' first"

# The safety campaign of issue 9 (resumable: rerun after an interruption; see README).
safety: install
	$(VENV)/bin/uvswarm campaign --spec safety --out results/safety --backend dask

# Sanitizer runs (a CI step, not part of `make test`: the instrumented build of every ctest
# executable takes several minutes on 2 cores). ASan + UBSan incl. float-cast-overflow over the
# whole ctest suite; ThreadSanitizer over the multi-threaded simulator test.
SAN_CCACHE := $(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))
sanitize: deps venv
	cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DUVSWARM_BUILD_TESTS=ON -DUVSWARM_BUILD_PYTHON=OFF -DUVSWARM_SANITIZE=ON $(SAN_CCACHE)
	cmake --build build/asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	      ctest --test-dir build/asan --output-on-failure --no-tests=error -j $(JOBS)

tsan: deps venv
	cmake -S . -B build/tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DUVSWARM_BUILD_TESTS=ON -DUVSWARM_BUILD_PYTHON=OFF -DUVSWARM_SANITIZE_THREAD=ON $(SAN_CCACHE)
	cmake --build build/tsan -j $(JOBS) --target test_simulator
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	      ctest --test-dir build/tsan -R '^test_simulator$$' --output-on-failure --no-tests=error

ctest: install-tests
	ctest --test-dir $(BUILD) --output-on-failure --no-tests=error -j $(JOBS)

# pytest-xdist: one worker per core; --dist loadfile keeps a module's tests (and its
# module-scoped fixtures, e.g. the 60-encounter safety campaign) on one worker.
pytest: install-tests
	$(PY) -m pytest -q -n $(JOBS) --dist loadfile --durations=15 tests

test: ctest pytest

bench: install
	$(PY) bench/run.py --out bench/results

clean:
	rm -rf build $(VENV) results
