# uvswarm — two entry points: `make reproduce` (install everything, run the paper reproduction)
# and `make test` (install everything, run ctest and pytest).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
BUILD  ?= build/ctest
JOBS   ?= $(shell nproc)

.PHONY: all deps venv install install-dev reproduce safety test ctest pytest bench clean sanitize tsan

all: install

deps:
	bash scripts/install-system-deps.sh

$(VENV)/bin/python:
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip

venv: $(VENV)/bin/python

# The way users install it: isolated build of the wheel (scikit-build-core + pybind11).
# pyrvo (RVO2 oracle of the ORCA tests) without its unused heavy dependency: --no-deps.
PYRVO := "pyrvo>=0.4.3,<0.5"

install: deps venv
	$(PY) -m pip install -q ".[test,plot,progress,campaign]"
	$(PY) -m pip install -q --no-deps $(PYRVO)

# Fast edit-compile loop for developers.
install-dev: deps venv
	$(PY) -m pip install -q scikit-build-core pybind11 ninja ".[test,plot,progress,campaign]"
	$(PY) -m pip install -q --no-build-isolation -e .
	$(PY) -m pip install -q --no-deps $(PYRVO)

reproduce: install
	$(VENV)/bin/uvswarm reproduce --out results

# The safety campaign of issue 9 (resumable: rerun after an interruption; see README).
safety: install
	$(VENV)/bin/uvswarm campaign --spec safety --out results/safety --backend dask

ctest: deps venv
	$(PY) -m pip install -q pybind11
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	      -DUVSWARM_BUILD_TESTS=ON -DUVSWARM_BUILD_PYTHON=OFF
	cmake --build $(BUILD) -j $(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure --no-tests=error -j $(JOBS)

# Sanitizer runs (a CI step, not part of `make test`: the instrumented build of every ctest
# executable takes several minutes on 2 cores). ASan + UBSan incl. float-cast-overflow over the
# whole ctest suite; ThreadSanitizer over the multi-threaded simulator test.
sanitize: deps venv
	$(PY) -m pip install -q pybind11
	cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DUVSWARM_BUILD_TESTS=ON -DUVSWARM_BUILD_PYTHON=OFF -DUVSWARM_SANITIZE=ON
	cmake --build build/asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	      ctest --test-dir build/asan --output-on-failure --no-tests=error -j $(JOBS)

tsan: deps venv
	$(PY) -m pip install -q pybind11
	cmake -S . -B build/tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DUVSWARM_BUILD_TESTS=ON -DUVSWARM_BUILD_PYTHON=OFF -DUVSWARM_SANITIZE_THREAD=ON
	cmake --build build/tsan -j $(JOBS) --target test_simulator
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	      ctest --test-dir build/tsan -R '^test_simulator$$' --output-on-failure --no-tests=error

pytest: install
	$(PY) -m pytest -q tests

test: ctest pytest

bench: install
	$(PY) bench/run.py --out bench/results

clean:
	rm -rf build $(VENV) results
