#!/bin/bash
# Quick start, first command: install what is missing, build everything, and run the main job:
# mesh-skeleton on the bundled default mesh (CGAL's dino.off from the libcgal-demo package),
# writing the skeleton, the segmented mesh, a picture and the JSON report to build/output/.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
meshskeleton_install_packages
meshskeleton_build

output="$MESHSKELETON_BUILD/output"
mkdir -p "$output"
name=dino
mesh="$output/$name.off"
if [ ! -f "$mesh" ]; then
  tar -xzf /usr/share/doc/libcgal-demo/data.tar.gz -O "data/meshes/$name.off" > "$mesh.part"
  mv "$mesh.part" "$mesh"
fi
# The outputs are this script's own (in build/output), so re-running replaces them (--force).
run=()
if [ "$(cat "$MESHSKELETON_BUILD/MeshSkeletonRendering.txt")" = "x11" ] && [ -z "${DISPLAY:-}" ]; then
  run=(xvfb-run -a -s "-screen 0 1280x1024x24") # the picture needs an X display on this VTK
fi
"${run[@]}" "$MESHSKELETON_BUILD/bin/mesh-skeleton" "$mesh" --force \
  -o "$output/$name-skeleton.vtp" --segmentation "$output/$name-segmentation.vtp" \
  --png "$output/$name-skeleton.png"
"$MESHSKELETON_BUILD/bin/mesh-skeleton" "$mesh" --json > "$output/$name-report.json"
echo "Results in $output: $name-skeleton.vtp (the skeleton), $name-segmentation.vtp (the"
echo "segmented mesh), $name-skeleton.png (a picture) and $name-report.json (the report)."
