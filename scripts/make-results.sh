#!/usr/bin/env bash
# Regenerates docs/results.md with its figures and data: the path-traced references (cached
# under build/references), the speed-against-error sweep, the plots and the report.
# The full preset is a benchmark (about half an hour on 2 cores), not a test; CI runs the
# ci preset through the same command into a temporary folder (tests/python).
# Usage: scripts/make-results.sh [--preset full|ci] [--doc FILE] [--data DIR] [--work DIR] [--cache DIR]
#   XILIGHT  the xilight binary (default: build/release/engine/app/xilight, built if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=full
doc=docs/results.md
data=docs/results
work=
cache=build/references
while [ $# -gt 0 ]; do
  case $1 in
    --preset) preset=$2 ;;
    --doc) doc=$2 ;;
    --data) data=$2 ;;
    --work) work=$2 ;;
    --cache) cache=$2 ;;
    *) echo "make-results: unknown option $1" >&2; exit 64 ;;
  esac
  shift 2
done
work=${work:-build/results/$preset}
xilight=${XILIGHT:-build/release/engine/app/xilight}
if [ -z "${XILIGHT:-}" ] && [ ! -x "$xilight" ]; then bash scripts/build.sh release; fi
python=$(bash scripts/python-env.sh)
command="bash scripts/make-results.sh"
[ "$preset" = full ] || command+=" --preset $preset"
start=$SECONDS
"$python" scripts/sweep.py --preset "$preset" --out "$work" --xilight "$xilight" --cache "$cache"
"$python" scripts/report.py "$work" --doc "$doc" --data "$data" --command "$command"
echo "make-results: done in $((SECONDS - start)) s"
