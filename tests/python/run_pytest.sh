#!/usr/bin/env bash
# Runs one pytest file in the project's virtual environment, for CTest.
# Usage: run_pytest.sh XILIGHT_BINARY TEST_FILE [pytest options]
# pytest's exit code 5 (nothing collected) is turned into a failure: a test file that
# collects nothing has lost its tests.
set -uo pipefail
export XILIGHT=$1
shift
here=$(cd "$(dirname "$0")" && pwd)
python=$(bash "$here/../../scripts/python-env.sh") || exit 1
"$python" -m pytest -q -p no:cacheprovider -s "$@"
rc=$?
if [ "$rc" -eq 5 ]; then
  echo "run_pytest: no tests collected from $*" >&2
  exit 1
fi
exit "$rc"
