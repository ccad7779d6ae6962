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
# Under tests/run-tests (TEST_RUN_DIR) they were made before any suite started.
assembled_samples() {
    if [ -z "${TEST_RUN_DIR:-}" ]; then
        samples_log="build/test-logs/make-samples.log"
        mkdir -p build/test-logs
        make -s samples >"$samples_log" 2>&1 || fail "make samples failed: $(tail -n 5 "$samples_log")"
    fi
    echo build/samples
}

# The student kit as make dist writes it; prints its folder (dist/raycaster-student's counterpart), or says why
# not on stderr and returns 1. Read it only: copy it before changing anything. Under tests/run-tests
# (TEST_RUN_DIR) the first suite that asks makes it in the run's folder, once a run, and the others wait for it;
# a suite run on its own makes its own in its scratch folder NAME-kit.
student_kit() {
    if [ -z "${TEST_RUN_DIR:-}" ]; then
        kit_dir=$(scratch "$1-kit")
        make -s dist DIST_DIR="$kit_dir" >"$kit_dir.log" 2>&1 || { tail -n 5 "$kit_dir.log" >&2; return 1; }
        echo "$kit_dir/raycaster-student"
        return 0
    fi
    kit_dir=$TEST_RUN_DIR/kit
    until mkdir "$kit_dir.lock" 2>/dev/null; do sleep 1; done
    if [ ! -f "$kit_dir.made" ]; then
        rm -rf "$kit_dir"
        if ! make -s dist DIST_DIR="$kit_dir" >"$kit_dir.log" 2>&1; then
            rmdir "$kit_dir.lock"
            tail -n 5 "$kit_dir.log" >&2
            return 1
        fi
        : >"$kit_dir.made"
    fi
    rmdir "$kit_dir.lock"
    echo "$kit_dir/raycaster-student"
}

# Sets $sanitize to the flags for AddressSanitizer and UBSan when $cc builds and runs a program with them, or to ""
# (and says so) when it cannot; the probe is built in the folder given.
pick_sanitizers() {
    sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
    echo 'int main(void) { return 0; }' >"$1/probe.c"
    # shellcheck disable=SC2086
    "$cc" $sanitize -o "$1/probe" "$1/probe.c" >/dev/null 2>&1 && "$1/probe" ||
        { sanitize=""; ok "($cc has no working sanitizers: built without them)"; }
}

# unit NAME SOURCES...: builds tests/unit/NAME.c with the sources ($cc, $sanitize, $includes, into $scratchdir) and
# runs it with the arguments in $unit_args; every check must pass (the program prints "ok ..." for each, then "0 failed").
unit() {
    name=$1
    shift
    # shellcheck disable=SC2086
    "$cc" -std=gnu99 -g -Wall -Wextra -Werror $sanitize $includes -o "$scratchdir/$name" "tests/unit/$name.c" "$@" -lm \
        >"$scratchdir/$name.build" 2>&1 || fail "tests/unit/$name.c did not build: $(head -n 20 "$scratchdir/$name.build")"
    # shellcheck disable=SC2086
    "$scratchdir/$name" $unit_args >"$scratchdir/$name.log" 2>&1 ||
        fail "$name: $(grep -v '^ok' "$scratchdir/$name.log" | head -n 20)"
    grep -q '^0 failed$' "$scratchdir/$name.log" || fail "$name did not finish: $(tail -n 5 "$scratchdir/$name.log")"
    ok "$name: $(grep -c '^ok' "$scratchdir/$name.log") checks pass"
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
