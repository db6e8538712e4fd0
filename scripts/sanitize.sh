#!/bin/bash
# Builds the tree with clang 14, AddressSanitizer and UndefinedBehaviorSanitizer in build-sanitize/
# and runs the ctest suite there: any out-of-bounds access, use after free or undefined behavior
# fails the test that hit it. The sanitizer runtime is shared (-shared-libasan) and preloaded in
# every process, so that /usr/bin/python3 and pvbatch, which are not instrumented, can load the
# instrumented module too. Leaks are not reported (VTK and Python keep allocations to exit).
#
# Two tests are left out: MeshSkeleton.AsVTKModule and MeshSkeleton.FindPackage configure and
# build the tree again in a project of their own, with their own (uninstrumented) flags; they test
# the CMake packaging, not the code, and would double the time.
#
# usage: scripts/sanitize.sh [CTEST_ARGUMENT...]   (for example -R Tool to run a subset)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
meshskeleton_install_packages

BUILD="$MESHSKELETON_ROOT/build-sanitize"
RUNTIME=$(clang-14 -print-file-name=libclang_rt.asan-x86_64.so)
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -shared-libasan"
# The instrumented programs find the shared runtime themselves: the build runs some of them
# (WritePluginXML generates the plugin's XML), before anything is preloaded.
LINK_FLAGS="$FLAGS -Wl,-rpath,$(dirname "$RUNTIME")"
SUPPRESSIONS="$MESHSKELETON_ROOT/scripts/sanitizers/asan.supp" # why: see the file
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1:abort_on_error=0:suppressions=$SUPPRESSIONS"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
LAUNCHER=()
if command -v ccache > /dev/null; then
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$MESHSKELETON_ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  "${LAUNCHER[@]}" "-DCMAKE_C_FLAGS=$FLAGS" "-DCMAKE_CXX_FLAGS=$FLAGS" \
  "-DCMAKE_EXE_LINKER_FLAGS=$LINK_FLAGS" "-DCMAKE_SHARED_LINKER_FLAGS=$LINK_FLAGS" \
  "-DCMAKE_MODULE_LINKER_FLAGS=$LINK_FLAGS"
cmake --build "$BUILD" --parallel "$(nproc)"

export LD_PRELOAD="$RUNTIME"
cd "$BUILD"
CTEST=(ctest --output-on-failure --parallel "$(nproc)" -E "MeshSkeleton\.(AsVTKModule|FindPackage)"
  "$@")
start=$(date +%s)
if [ "$(cat MeshSkeletonRendering.txt)" = "x11" ]; then
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${CTEST[@]}"
else
  "${CTEST[@]}"
fi
echo "sanitized ctest: $(($(date +%s) - start)) s"
