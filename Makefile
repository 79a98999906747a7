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
EXTRAS ?= test,plot,progress

SKBUILD := -Cbuild-dir=$(BUILD) $(if $(CCACHE),-Ccmake.define.CMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))
PIP     := CMAKE_BUILD_PARALLEL_LEVEL=$(JOBS) bash scripts/pip-install.sh $(PY) $(BUILD)-pip.log

.PHONY: all deps venv install install-tests install-dev reproduce test ctest pytest bench clean

all: install

deps:
	bash scripts/install-system-deps.sh

$(VENV)/bin/python:
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip

venv: $(VENV)/bin/python

# The way users install it: isolated build of the wheel (scikit-build-core + pybind11).
install: deps venv
	$(PIP) $(SKBUILD) ".[$(EXTRAS)]"

# The same install, with the ctest executables built in the same tree.
install-tests: deps venv
	$(PIP) $(SKBUILD) -Ccmake.define.UVSWARM_BUILD_TESTS=ON ".[$(EXTRAS)]"

# Fast edit-compile loop for developers.
install-dev: deps venv
	$(PY) -m pip install -q scikit-build-core pybind11 ninja ".[test,plot,progress]"
	$(PY) -m pip install -q --no-build-isolation -e .

reproduce: install
	$(VENV)/bin/uvswarm reproduce --out results
	@echo "uvswarm is installed in $(VENV): run $(VENV)/bin/uvswarm, or 'source $(VENV)/bin/activate' first"

ctest: install-tests
	ctest --test-dir $(BUILD) --output-on-failure --no-tests=error -j $(JOBS)

pytest: install-tests
	$(PY) -m pytest -q --durations=15 tests

test: ctest pytest

bench: install
	$(PY) bench/run.py --out bench/results

clean:
	rm -rf build $(VENV) results
