# lib.sh - helpers shared by the test suites (sourced, not run).
# Every check prints one line; fail stops the suite with a reason.

fail() {
    echo "FAIL: $*"
    exit 1
}

ok() {
    echo "ok: $*"
}

# Runs a command that must exit with the given status; its output is in $OUT.
expect_status() {
    want=$1
    shift
    OUT=$("$@" 2>&1)
    got=$?
    [ "$got" -eq "$want" ] || fail "'$*' exited $got, wanted $want; it said: $(printf '%s' "$OUT" | head -5)"
}

# Fails unless $OUT contains the text.
expect_output() {
    printf '%s' "$OUT" | grep -qF -- "$1" || fail "expected output containing '$1', got: $(printf '%s' "$OUT" | head -5)"
}

# A fresh scratch folder under build/, removed by the next run of the same suite.
scratch() {
    dir="build/test-scratch/$1"
    rm -rf "$dir"
    mkdir -p "$dir"
    echo "$dir"
}

# The sample submissions assembled (tests/assemble_samples.py) into build/samples,
# made fresh when tests/submissions or the reference changed; prints that folder.
assembled_samples() {
    samples_log="build/test-logs/make-samples.log"
    mkdir -p build/test-logs
    make -s samples >"$samples_log" 2>&1 || fail "make samples failed: $(tail -n 5 "$samples_log")"
    echo build/samples
}

# The options of a program's table (grader/core/options.h), read from its source FILE: every entry's
# name, the aliases, or the names of those whose value is checked (OPTION_PARSED).
option_names() {
    sed -n 's/^ *{OPTION_[A-Z]*, "\(-[^"]*\)".*/\1/p' "$1"
}
option_aliases() {
    sed -n 's/.*\.alias = "\(-[^"]*\)".*/\1/p' "$1"
}
checked_options() {
    sed -n 's/^ *{OPTION_PARSED, "\(-[^"]*\)".*/\1/p' "$1"
}
