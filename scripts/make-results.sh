#!/usr/bin/env bash
# Regenerates docs/results.md with its figures and data: the path-traced references (cached
# under build/references), the speed-against-error sweep over every scene, the plots and the report.
# The full preset is a benchmark (about an hour on 2 cores with the references cached), not a test;
# it records the commit it measures, so it refuses a tree with changes, and builds the release
# binary from that tree first. CI runs the ci preset through the same command into a temporary
# folder (tests/python); the ci preset runs on any tree, and its report goes beside its sweep
# (build/results/ci) unless --doc and --data say otherwise, never into docs/.
# Usage: scripts/make-results.sh [--preset full|ci] [--doc FILE] [--data DIR] [--work DIR] [--cache DIR]
#   XILIGHT  the xilight binary (default: build/release/engine/app/xilight, built from the tree)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=full
doc=
data=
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
if [ "$preset" = full ]; then
  doc=${doc:-docs/results.md}
  data=${data:-docs/results}
else
  doc=${doc:-$work/results.md}
  data=${data:-$work/results}
fi
python=$(bash scripts/python-env.sh)
# Before anything takes long: the full preset measures a commit, not a tree with changes.
"$python" scripts/sweep.py --preset "$preset" --check-tree
xilight=${XILIGHT:-build/release/engine/app/xilight}
if [ -z "${XILIGHT:-}" ]; then bash scripts/build.sh release; fi  # up to date: a no-op
command="bash scripts/make-results.sh"
[ "$preset" = full ] || command+=" --preset $preset"
start=$SECONDS
"$python" scripts/sweep.py --preset "$preset" --out "$work" --xilight "$xilight" --cache "$cache"
"$python" scripts/report.py "$work" --doc "$doc" --data "$data" --command "$command"
echo "make-results: done in $((SECONDS - start)) s"
