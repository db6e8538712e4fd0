#!/bin/bash
# Quick start, first command: install what is missing, build everything, and run the main job,
# mesh-skeleton on the bundled default mesh (CGAL's hand.off from the libcgal-demo package).
# Results: build/output/.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
meshskeleton_install_packages
meshskeleton_build

output="$MESHSKELETON_BUILD/output"
mkdir -p "$output"
mesh="$output/hand.off"
if [ ! -f "$mesh" ]; then
  tar -xzf /usr/share/doc/libcgal-demo/data.tar.gz -O data/meshes/hand.off > "$mesh.part"
  mv "$mesh.part" "$mesh"
fi
# The outputs are this script's own (in build/output), so re-running replaces them.
"$MESHSKELETON_BUILD/bin/mesh-skeleton" "$mesh" --prepared "$output/hand-prepared.vtp" --force
"$MESHSKELETON_BUILD/bin/mesh-skeleton" "$mesh" --json > "$output/hand-report.json"
echo "Results in $output: hand-prepared.vtp (the prepared mesh), hand-report.json (the report)."
