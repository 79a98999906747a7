#!/usr/bin/env bash
# Installs uvswarm and the dependencies of the given extras into a venv, with visible progress.
#
#   pip-install.sh PYTHON LOG EXTRAS [pip build options, e.g. --config-settings=...]
#
# The C++ build (minutes) and the download and unpacking of the Python dependencies (tens of
# seconds, mostly I/O) are independent, so they run at the same time: the dependencies of the
# project and of EXTRAS (read from pyproject.toml) are installed in the background while pip
# builds the wheel with --no-deps; the wheel is installed once both are done. The result is the
# same as `pip install ".[EXTRAS]"`. Python files are not compiled to bytecode at install time
# (--no-compile): Python compiles each module the first time it is imported, and the test suite
# imports a small part of scipy, matplotlib and Dask (README "Measured install times").
#
# The full verbose log goes to LOG (the dependency install to LOG.deps); the terminal gets the
# build's progress lines ("[12/67] Building CXX object ..."), and on failure the last lines of
# the failing log.
set -uo pipefail
py=$1
log=$2
extras=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
mkdir -p "$(dirname "$log")"
dist="$log.dist"
start=$(date +%s)

fail() {  # fail MESSAGE LOGFILE
  echo "$1; last lines of $2:" >&2
  tail -n 60 "$2" >&2
  exit 1
}

if ! deps_txt=$("$py" "$here/project-deps.py" "$root/pyproject.toml" "$extras" 2>"$log.deps"); then
  # No TOML reader in this Python (< 3.11 without tomli) or an unknown extra: one serial install.
  cat "$log.deps" >&2
  echo "pip: installing uvswarm[$extras] in one step (full log: $log)"
  "$py" -m pip install -v --no-compile "$@" "$root[$extras]" >"$log" 2>&1 \
    || fail "pip install failed" "$log"
  echo "pip install done in $(( $(date +%s) - start )) s"
  exit 0
fi
mapfile -t deps <<<"$deps_txt"
echo "pip: installing ${#deps[@]} dependencies in the background (log: $log.deps)"
"$py" -m pip install -q --no-compile "${deps[@]}" >"$log.deps" 2>&1 &
deps_pid=$!

echo "pip: building the uvswarm wheel (full log: $log)"
rm -rf "$dist"
"$py" -m pip wheel -v --no-deps -w "$dist" "$@" "$root" 2>&1 | tee "$log" | grep --line-buffered -E \
  '^ *\[[0-9]+/[0-9]+\] |^\*\*\* |CMake Error|error:|ERROR' \
  | sed -u -E 's/^ +//; s/^(\[[0-9]+\/[0-9]+\] [A-Za-z ]+ [^ ]+).*/\1/'
rc=${PIPESTATUS[0]}
if ! wait "$deps_pid"; then
  fail "pip: installing the dependencies failed" "$log.deps"
fi
[ "$rc" -eq 0 ] || fail "pip: building the wheel failed (exit $rc)" "$log"

wheel=$(ls "$dist"/uvswarm-*.whl 2>/dev/null | head -n 1)
[ -n "$wheel" ] || fail "pip: no wheel in $dist" "$log"
"$py" -m pip install -q --no-compile --no-deps --force-reinstall "$wheel" >>"$log" 2>&1 \
  || fail "pip: installing $wheel failed" "$log"
echo "pip install done in $(( $(date +%s) - start )) s"
