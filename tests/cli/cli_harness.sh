# The shared harness of the cgc command-line test scripts (run_cli_tests.sh,
# run_cli_options_tests.sh): argument checks, a fresh folder per case, cgc under `timeout 10`,
# the checks (expect_rc, out_has, err_has, file_has, only_files ...) and the ok / not ok report.
# Sourced, not run; the script defines case_NAME functions and calls `t NAME` for each.
set -u

if [ $# -ne 2 ]; then
    echo "usage: $0 path/to/cgc scratch-dir" >&2
    exit 2
fi
CGC=$1
SCRATCH=$2
case $CGC in /*) ;; *) CGC=$(pwd)/$CGC ;; esac
if [ ! -x "$CGC" ]; then
    echo "error: $CGC is not an executable" >&2
    exit 2
fi
mkdir -p "$SCRATCH" || exit 2
SCRATCH=$(cd "$SCRATCH" && pwd) || exit 2

passed=0
failed=0
# Per-case state: the case folder, and cgc's stdout/stderr files and exit status.
D=
OUT=
ERR=
RC=0
FAIL_WHY=

# begin NAME: fresh empty folder $SCRATCH/NAME, made the current directory.
begin() {
    D=$SCRATCH/$1
    rm -rf "$D" && mkdir -p "$D" && cd "$D" || exit 2
    OUT=$SCRATCH/$1.stdout
    ERR=$SCRATCH/$1.stderr
    FAIL_WHY=
}

# cgc ARGS...: runs cgc in $D (stdin from /dev/null unless redirected by the caller).
cgc() {
    timeout 10 "$CGC" "$@" >"$OUT" 2>"$ERR"
    RC=$?
}

# Checks; each records the first failure reason and returns non-zero on failure.
why() { [ -n "$FAIL_WHY" ] || FAIL_WHY=$1; return 1; }
expect_rc() { [ "$RC" -eq "$1" ] || why "exit status $RC, expected $1"; }
out_has() { grep -Eq -- "$1" "$OUT" || why "stdout lacks /$1/"; }
out_lacks() { ! grep -Eq -- "$1" "$OUT" || why "stdout has /$1/"; }
err_has() { grep -Eq -- "$1" "$ERR" || why "stderr lacks /$1/"; }
err_lacks() { ! grep -Eq -- "$1" "$ERR" || why "stderr has /$1/"; }
out_empty() { [ ! -s "$OUT" ] || why "stdout not empty"; }
err_empty() { [ ! -s "$ERR" ] || why "stderr not empty"; }
file_has() { [ -f "$1" ] && grep -Eq -- "$2" "$1" || why "$1 lacks /$2/"; }
no_file() { [ ! -e "$1" ] || why "$1 exists"; }
# only_files A B ...: the case folder holds exactly these names (no temporaries).
only_files() {
    local want have
    want=$(printf '%s\n' "$@" | sort)
    have=$(ls -A "$D" | sort)
    [ "$want" = "$have" ] || why "folder holds [$(echo $have)], expected [$(echo $want)]"
}

# report NAME STATUS: STATUS is the status of the case's checks.
report() {
    if [ "$2" -eq 0 ]; then
        echo "ok - $1"
        passed=$((passed + 1))
    else
        echo "not ok - $1${FAIL_WHY:+ ($FAIL_WHY)}"
        if [ -s "$ERR" ]; then sed -n '1,5s/^/#   stderr: /p' "$ERR"; fi
        failed=$((failed + 1))
    fi
}

# Runs a case function named case_NAME.
t() {
    begin "$1"
    "case_$1" </dev/null
    report "$1" $?
    cd "$SCRATCH" || exit 2
}

