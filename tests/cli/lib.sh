# Shared by the command-line test scripts: a scratch folder and three checks
# that count passes and failures. Source it after setting `set -u`.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

# expect CODE DESCRIPTION -- COMMAND...: runs it, checks the exit code; stdout in $work/out, stderr in $work/err.
expect() {
  local want=$1 what=$2
  shift 3
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then
    passes=$((passes + 1))
  else
    failures=$((failures + 1))
    echo "FAIL: $what: exit $got, expected $want"
    sed 's/^/    /' "$work/out" "$work/err" | head -5
  fi
}

# has FILE TEXT DESCRIPTION: FILE ($work/out or $work/err) contains TEXT
has() {
  if grep -qF -- "$2" "$1"; then passes=$((passes + 1)); else
    failures=$((failures + 1)); echo "FAIL: $3: $(basename "$1") lacks '$2'"; sed 's/^/    /' "$1" | head -5; fi
}

check() {  # check DESCRIPTION COMMAND...: a condition that must hold
  local what=$1
  shift
  if "$@"; then passes=$((passes + 1)); else failures=$((failures + 1)); echo "FAIL: $what"; fi
}

# require_tool COMMAND WHAT: a tool the rest of the script needs. The install
# script installs it (scripts/install-deps.sh), so its absence is a failure,
# not a skip: a check that silently did not run would read as a pass.
require_tool() {
  command -v "$1" >/dev/null && return 0
  echo "FAIL: the test needs $2 ('$1' is not on PATH); bash scripts/install-deps.sh installs it"
  exit 1
}

# Ends the script with the closing line CTest logs show.
finish() {
  echo "$passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
