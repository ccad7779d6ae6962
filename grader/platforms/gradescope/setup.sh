#!/bin/sh
# setup.sh - Gradescope runs this once, as root, when it builds the
# autograder's image from the zip (unpacked in /autograder/source). It builds
# the grader from its sources in raycaster/: a C compiler and make are all it
# needs, and build-essential is installed if either is missing.
set -e
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v cc >/dev/null 2>&1 || ! command -v make >/dev/null 2>&1; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends build-essential
fi
make -C "$here/raycaster" -j"$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 2)" grader
chmod 755 "$here/run_autograder"
echo "setup.sh: built $here/raycaster/build/grade"
