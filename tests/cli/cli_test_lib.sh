# Shared by the CLI test scripts: source it as
#   source "$(dirname "$0")/../cli_test_lib.sh" SUBCOMMAND HIC_SIM SOURCE_DIR
# It gives $HIC_SIM (absolute), $SRC, $PY (Debian's python3 with numpy), $WORK (a temporary
# directory removed at exit), and fail / expect_exit / expect_in / finish.
set -u
SUBCOMMAND=$1
HIC_SIM=$2
SRC=${3:-}
case $HIC_SIM in */*) HIC_SIM=$(cd "$(dirname "$HIC_SIM")" && pwd)/$(basename "$HIC_SIM") ;; esac
PY=/usr/bin/python3
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_exit CODE ARGS...: runs hic-sim SUBCOMMAND ARGS; stdout in $WORK/out, stderr in $WORK/err.
expect_exit() {
  local want=$1
  shift
  "$HIC_SIM" "$SUBCOMMAND" "$@" >"$WORK/out" 2>"$WORK/err"
  local got=$?
  [ "$got" -eq "$want" ] ||
    fail "$SUBCOMMAND $* exited $got, expected $want; stderr: $(cat "$WORK/err")"
}

# expect_in FILE TEXT: FILE contains TEXT.
expect_in() { grep -qF -- "$2" "$1" || fail "'$2' not in $1: $(head -c 2000 "$1")"; }

# finish: the verdict line and the exit status.
finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures $SUBCOMMAND CLI check(s) failed"
    exit 1
  fi
  echo "all $SUBCOMMAND CLI checks passed"
  exit 0
}
