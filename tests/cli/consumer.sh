#!/usr/bin/env bash
# An outside project against the installed package alone: `cmake --install`
# into a fresh prefix, then examples/sphere_on_layer configured in Release
# with only that prefix, built, and run (its force against the closed form).
# The installed package files must not name the source or build tree.
# Usage: consumer.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -uo pipefail
src=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || fail "install: $(tail -5 "$work/install.log")"
if grep -rl -e "$(realpath "$src")" -e "$(realpath "$build")" "$prefix/lib/cmake" > "$work/leaks" 2>/dev/null; then
  fail "installed package files name the source or build tree: $(cat "$work/leaks")"
fi
cp -r "$src/examples/sphere_on_layer" "$work/project"  # outside the source tree, as a user's would be
cmake -S "$work/project" -B "$work/project-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log" 2>&1 || fail "configure: $(tail -20 "$work/configure.log")"
cmake --build "$work/project-build" -j2 > "$work/build.log" 2>&1 || fail "build: $(tail -30 "$work/build.log")"
grep -q -- "-DNDEBUG" "$work/project-build/CMakeFiles/sphere_on_layer.dir/flags.make" ||
  fail "the Release build did not define NDEBUG, so it does not test the -UNDEBUG guard"
"$work/project-build/sphere_on_layer" || fail "the example's force is off the closed form"
echo "outside project: configured, built in Release and run against the installed package"
