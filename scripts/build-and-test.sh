#!/bin/bash
# Quick start, second command: install what is missing, build everything, and run all tests.
# Image tests need an X display when VTK renders through GLX only (Debian's does): then ctest runs
# under xvfb-run; a VTK with OSMesa or EGL renders offscreen without it (build/MeshSkeletonRendering.txt
# says which, read from VTK's own configuration at configure time).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
meshskeleton_install_packages
meshskeleton_build

cd "$MESHSKELETON_BUILD"
if [ "$(cat MeshSkeletonRendering.txt)" = "x11" ]; then
  # -noreset: by default Xvfb resets when its last client disconnects, and a test that connects
  # during the reset gets "bad X server connection" (the serial plugin test, started right after
  # the others ended, did so in about one run in three).
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure --parallel "$(nproc)"
else
  ctest --output-on-failure --parallel "$(nproc)"
fi
