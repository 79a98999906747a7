#!/usr/bin/env bash
# pip install with visible progress: the full verbose log goes to $LOG, the terminal gets the
# build's progress lines ("[12/67] Building CXX object ..."), pip's download/install summary
# and, on failure, the last 60 lines of the log. Usage: pip-install.sh PYTHON LOG ARGS...
set -uo pipefail
py=$1
log=$2
shift 2
mkdir -p "$(dirname "$log")"
start=$(date +%s)
echo "pip install $* (full log: $log)"
"$py" -m pip install -v "$@" 2>&1 | tee "$log" | grep --line-buffered -E \
  '^ *\[[0-9]+/[0-9]+\] |^Collecting |^Successfully |^\*\*\* |CMake Error|error:|ERROR' \
  | sed -u -E 's/^ +//; s/^(\[[0-9]+\/[0-9]+\] [A-Za-z ]+ [^ ]+).*/\1/'
rc=${PIPESTATUS[0]}
if [ "$rc" -ne 0 ]; then
  echo "pip install failed (exit $rc); last lines of $log:" >&2
  tail -n 60 "$log" >&2
  exit "$rc"
fi
echo "pip install done in $(( $(date +%s) - start )) s"
