#!/bin/sh
# kit-drift: the skeleton and the reference cannot drift apart.
# tests/kit/check_drift.py checks that skeleton/FILE and reference/FILE (for
# linalg.c player.c raycaster.c renderer.c) are identical outside the student
# functions' bodies and the reference's own static helpers; that every student
# function of the contract is defined in both, once, not static, with exactly
# its signature, and declared so in its header; that every skeleton stub holds
# a TODO; the list of functions is skeleton/tools/kit_api.def. Then it makes sure
# the checker fails on copies with each kind of drift put in on purpose.
. tests/suites/lib.sh
# The interpreter itself, not a wrapper that looks it up on every call (a pyenv shim costs a second under load).
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"

expect_status 0 "$python" tests/kit/check_drift.py
printf '%s\n' "$OUT" | sed 's/^/    /'
[ "$(printf '%s\n' "$OUT" | grep -c '^ok ')" -ge 20 ] || fail "check_drift.py made fewer checks than expected"
ok "check_drift.py: skeleton and reference agree"

# The checker must catch drift: each case is a fresh copy with one change.
scratchdir=$(scratch kit-drift)
fresh() {
    rm -rf "$scratchdir/copy"
    mkdir -p "$scratchdir/copy" || fail "cannot make $scratchdir/copy"
    cp -R skeleton reference "$scratchdir/copy/" || fail "cannot copy skeleton/ and reference/"
}
# edit FILE PYTHON-EXPRESSION: rewrites FILE's text s with the expression's value.
edit() {
    "$python" -c 'import sys
path = sys.argv[1]
s = open(path).read()
t = eval(sys.argv[2])
if t == s:
    sys.exit("the edit of %s changed nothing" % path)
open(path, "w").write(t)' "$scratchdir/copy/$1" "$2" || fail "cannot edit $1"
}
# catches WHAT PHRASE: check_drift.py on the copy fails, saying PHRASE.
catches() {
    expect_status 1 "$python" tests/kit/check_drift.py --root "$scratchdir/copy"
    expect_output "$2"
    ok "check_drift.py catches $1"
}

fresh
edit reference/raycaster.c 's.replace("Takes a unit ray. Returns the step", "Takes a unit ray. Gives the step", 1)'
catches "a changed comment in the reference" "- * Takes a unit ray. Returns the step"
fresh
edit skeleton/linalg.c 's.replace("#include \"linalg.h\"", "#include \"linalg.h\"\n#include <math.h>", 1)'
catches "an include only the skeleton has" "-#include <math.h>"
fresh
edit reference/player.c 's.replace("rotatePlayer(Matrix3f *rotMatrix)", "rotatePlayer(Matrix3f *m)", 1)'
catches "a changed parameter name" "rotatePlayer has the signature"
fresh
edit skeleton/renderer.c 's.replace("float calculateWallColumnHeight(float rayLength)\n{", "double calculateWallColumnHeight(float rayLength)\n{", 1)'
catches "a changed return type" "calculateWallColumnHeight has the signature"
fresh
edit skeleton/linalg.c 's.replace("/* TODO (stage 1): return s * v in x and y, with z = 1. */", "/* return s * v */", 1)'
catches "a stub without its TODO" "the body of homogeneousVectorScale holds no TODO"
fresh
edit reference/raycaster.c 's.replace("\nvoid setupRaycaster(void)", "\nstatic void setupRaycaster(void)", 1)'
catches "a static student function" "setupRaycaster is static"
fresh
edit reference/linalg.c 's + "\nfloat helperWithLinkage(float x)\n{\n    return x;\n}\n"'
catches "an extra function with external linkage" "defines helperWithLinkage with external linkage"
fresh
edit skeleton/raycaster.c 's.replace("\nRay raycast(Ray ray, Vector3f rayStart)\n{", "\nRay raycastRenamed(Ray ray, Vector3f rayStart)\n{", 1)'
catches "a missing student function" "raycast is not defined"
fresh
cp skeleton/linalg.c "$scratchdir/copy/reference/linalg.c" || fail "cannot copy"
catches "a reference file that is the skeleton's" "the reference's body of homogeneousVectorSubtract is the skeleton's stub"

# What is allowed: a new static helper (with its comment) in the reference only, and a changed body.
fresh
edit reference/player.c 's.replace("/*\n * rotatePlayer", "/* Takes nothing; returns two. */\nstatic int two(void)\n{\n    return 2;\n}\n\n/*\n * rotatePlayer", 1)'
edit reference/player.c 's.replace("    matrixVectorMultiply(rotMatrix, &viewplaneDir);\n", "    matrixVectorMultiply(rotMatrix, &viewplaneDir);\n    (void)two();\n", 1)'
expect_status 0 "$python" tests/kit/check_drift.py --root "$scratchdir/copy"
ok "check_drift.py allows a static helper of the reference's own, and any body"
