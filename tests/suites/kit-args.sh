#!/bin/sh
# kit-args: the viewer's command line. --help exits 0 and documents every
# option; every usage error (an unknown option, a missing value, a bad --view,
# --ray-scale or --bench, --bench with --png) prints the usage on stderr and
# exits 2; with no --png and no terminal it says so and exits 2; a --png path
# that cannot be written gives exit 1 with a message.
. tests/suites/lib.sh

viewer=build/reference/raycaster
[ -x "$viewer" ] || fail "no $viewer; run make first"
scratchdir=$(scratch kit-args)

# --help: on stdout, exit 0, every option of the usage line documented.
"$viewer" --help >"$scratchdir/help.out" 2>"$scratchdir/help.err"
status=$?
[ $status -eq 0 ] || fail "--help exited $status"
[ ! -s "$scratchdir/help.err" ] || fail "--help wrote to stderr: $(cat "$scratchdir/help.err")"
grep -q '^usage: raycaster ' "$scratchdir/help.out" || fail "--help has no usage line"
usage_options=$(sed -n '/^usage:/,/^$/p' "$scratchdir/help.out" | grep -o -- '--[a-z-]*' | sort -u)
for option in --png --view --keys --map --ray-scale --print-state --bench --help; do
    printf '%s\n' "$usage_options" | grep -qx -- "$option" || fail "the usage line does not show $option"
done
for option in $usage_options; do
    grep -q -- "^  $option\( \|\$\)" "$scratchdir/help.out" ||
        fail "--help shows $option in the usage but does not document it"
done
documented=$(grep -o -- '^  --[a-z-]*' "$scratchdir/help.out" | sed 's/^  //' | sort -u)
[ "$documented" = "$usage_options" ] ||
    fail "--help documents $(echo $documented) but the usage shows $(echo $usage_options)"
grep -q '^Exit status' "$scratchdir/help.out" || fail "--help does not say what the exit statuses mean"
ok "--help: exit 0, stdout only, documents every option of the usage: $(echo $usage_options)"
"$viewer" -h >"$scratchdir/h.out" 2>&1 || fail "-h exited non-zero"
cmp -s "$scratchdir/help.out" "$scratchdir/h.out" || fail "-h does not print the same as --help"
ok "-h is --help"

# usage_error PHRASE ARGS...: exit 2, nothing on stdout, the message, the usage and the --help hint on stderr.
usage_error() {
    phrase=$1
    shift
    "$@" >"$scratchdir/out" 2>"$scratchdir/err" </dev/null
    status=$?
    [ $status -eq 2 ] || fail "'$*' exited $status, wanted 2; it said: $(head -n 3 "$scratchdir/err")"
    [ ! -s "$scratchdir/out" ] || fail "'$*' wrote to stdout: $(head -n 3 "$scratchdir/out")"
    grep -qF -- "$phrase" "$scratchdir/err" || fail "'$*': no '$phrase' in: $(head -n 3 "$scratchdir/err")"
    grep -q '^usage: raycaster ' "$scratchdir/err" || fail "'$*': no usage line in: $(cat "$scratchdir/err")"
    grep -q -- "--help" "$scratchdir/err" || fail "'$*': no pointer to --help"
    command=$*
    ok "'${command#"$viewer" }': exit 2 with the usage: $(head -n 1 "$scratchdir/err")"
}
png=$scratchdir/never.png
usage_error "unknown argument --frobnicate" "$viewer" --frobnicate
usage_error "unknown argument -x" "$viewer" -x
usage_error "unknown argument frame.png" "$viewer" frame.png
usage_error "unknown argument --PNG" "$viewer" --PNG "$png"
usage_error "unknown argument --frobnicate" "$viewer" --png "$png" --frobnicate
for option in --png --view --keys --map --ray-scale --bench; do
    usage_error "$option needs a value" "$viewer" $option
done
usage_error "--png needs a value" "$viewer" --view map --png
for view in side Scene "" "scene "; do
    usage_error "--view takes scene, map or both" "$viewer" --png "$png" --view "$view"
done
for scale in 0 -1 0.0001 1000001 1e7 abc 1x "" nan inf; do
    usage_error "--ray-scale takes a number" "$viewer" --png "$png" --ray-scale "$scale"
done
for frames in 0 -5 1.5 abc "" 1e10 nan; do
    usage_error "--bench takes a whole number" "$viewer" --bench "$frames"
done
usage_error "--bench and --png do not go together" "$viewer" --bench 10 --png "$png"
usage_error "--bench and --png do not go together" "$viewer" --png "$png" --bench 10
[ ! -e "$png" ] || fail "a usage error wrote $png"
ok "no usage error wrote a frame"

for scale in 0.001 1000000 1 2.5 50; do
    expect_status 0 "$viewer" --png "$scratchdir/scale.png" --view map --ray-scale "$scale"
done
ok "--ray-scale takes 0.001, 1000000, 1, 2.5 and 50"
expect_status 0 "$viewer" --bench 1
expect_output "fps"
ok "--bench 1 runs: $OUT"

# No --png and no terminal: a clear message and exit 2, whatever else is given.
for extra in "" "--view map" "--keys wwaa" "--map tests/maps/good-custom.txt"; do
    # shellcheck disable=SC2086
    "$viewer" $extra >"$scratchdir/out" 2>"$scratchdir/err" </dev/null
    status=$?
    [ $status -eq 2 ] || fail "'raycaster $extra' with no terminal exited $status, wanted 2"
    [ ! -s "$scratchdir/out" ] || fail "'raycaster $extra' with no terminal wrote to stdout: $(head -c 200 "$scratchdir/out")"
    grep -q "not a terminal" "$scratchdir/err" || fail "'raycaster $extra' with no terminal said: $(cat "$scratchdir/err")"
    grep -q -- "--png" "$scratchdir/err" || fail "the no-terminal message does not point to --png"
done
"$viewer" 2>"$scratchdir/err" </dev/null | cat >"$scratchdir/out"
grep -q "not a terminal" "$scratchdir/err" || fail "with stdout a pipe: $(cat "$scratchdir/err")"
ok "no --png, stdout not a terminal: exit 2, $(cat "$scratchdir/err")"

# A --png path that cannot be written: exit 1 with a message, and nothing left behind.
unwritable() {
    path=$1
    "$viewer" --png "$path" >"$scratchdir/out" 2>"$scratchdir/err"
    status=$?
    [ $status -eq 1 ] || fail "--png $path exited $status, wanted 1; it said: $(cat "$scratchdir/err")"
    grep -qF "cannot write $path" "$scratchdir/err" || fail "--png $path said: $(cat "$scratchdir/err")"
    ok "--png $path: exit 1, $(cat "$scratchdir/err")"
}
unwritable "$scratchdir/no-such-directory/frame.png"
mkdir -p "$scratchdir/a-directory" || fail "cannot make a directory"
unwritable "$scratchdir/a-directory"
[ -z "$(ls -A "$scratchdir/a-directory")" ] || fail "a failed --png left $(ls -A "$scratchdir/a-directory") behind"
: >"$scratchdir/a-file"
unwritable "$scratchdir/a-file/frame.png"
unwritable ""
if [ "$(id -u)" -ne 0 ]; then
    { mkdir -p "$scratchdir/read-only" && chmod 555 "$scratchdir/read-only"; } || fail "cannot make a read-only directory"
    unwritable "$scratchdir/read-only/frame.png"
    chmod 755 "$scratchdir/read-only"
    [ -z "$(ls -A "$scratchdir/read-only")" ] || fail "a failed --png left $(ls -A "$scratchdir/read-only") behind"
else
    ok "(running as root: the read-only directory check is skipped, root may write there)"
fi

# --png through a symbolic link writes the link's target and keeps the link; a pipe is written, not replaced.
ln -s target.png "$scratchdir/link.png" || fail "cannot make a link"
expect_status 0 "$viewer" --png "$scratchdir/link.png"
[ -L "$scratchdir/link.png" ] && [ -s "$scratchdir/target.png" ] || fail "--png replaced the symbolic link"
mkfifo "$scratchdir/pipe" || fail "cannot make a pipe"
cat "$scratchdir/pipe" >"$scratchdir/from-pipe.png" &
reader=$!
expect_status 0 "$viewer" --png "$scratchdir/pipe"
wait $reader
[ -p "$scratchdir/pipe" ] && [ -s "$scratchdir/from-pipe.png" ] || fail "--png replaced the pipe"
ok "--png writes through a symbolic link or a pipe instead of replacing it"
