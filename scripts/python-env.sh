#!/usr/bin/env bash
# Creates the project's Python virtual environment (.venv at the repository root) with
# scripts/requirements.txt, and prints the path of its python. Idempotent: when the
# environment exists and the requirements have not changed it only prints the path.
# Concurrent callers (parallel CTest) wait for one another. Nothing is installed globally.
# Usage: python="$(bash scripts/python-env.sh)"
#   XILIGHT_VENV    where the environment lives (default: REPO/.venv)
#   XILIGHT_PYTHON  the interpreter that creates it (default: Debian's /usr/bin/python3)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
venv=${XILIGHT_VENV:-$root/.venv}
requirements=$root/scripts/requirements.txt
want=$(sha256sum "$requirements" | cut -d' ' -f1)
stamp=$venv/.requirements.sha256

ready() { [ -x "$venv/bin/python" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$want" ]; }

if ! ready; then
  mkdir -p "$venv"
  exec 9>"$venv/.lock"
  flock 9
  if ! ready; then
    python=${XILIGHT_PYTHON:-/usr/bin/python3}
    [ -x "$python" ] || python=$(command -v python3)
    echo "python-env: creating $venv from $requirements" >&2
    "$python" -m venv "$venv" >&2 || {
      echo "python-env: '$python -m venv' failed; on Debian install python3-venv" >&2; exit 1; }
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$requirements" >&2
    echo "$want" >"$stamp"
  fi
fi
echo "$venv/bin/python"
