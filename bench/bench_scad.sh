#!/usr/bin/env bash
# Render-time benchmark, with the openscad on PATH: geodome's fused frame polyhedron against
# the naive frame (every strut a cylinder set by multmatrix, all unioned), for a 5V sphere,
# plus hub renders. Prints figures; it tests nothing.
#   bench/bench_scad.sh [build/geodome] [naive-fn ...]     e.g. bench/bench_scad.sh build/geodome 8
set -euo pipefail
geodome=${1:-build/geodome}
shift || true
naive_fns=("${@:-8}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

time_render() { # file [openscad args...] -> seconds, and whether the STL is one clean shell
  local f=$1; shift
  local start end
  start=$(date +%s.%N)
  openscad "$@" --export-format binstl -o "$work/out.stl" "$f" >"$work/log" 2>&1 || { echo "failed"; return; }
  end=$(date +%s.%N)
  local warn=""
  grep -q "WARNING" "$work/log" && warn=" (openscad warned: $(grep -m1 WARNING "$work/log" | cut -c1-60))"
  awk -v a="$start" -v b="$end" -v w="$warn" 'BEGIN { printf "%.1f s%s", b - a, w }'
}

"$geodome" build gd 5 0 --radius 2m --strut-diameter 21.3mm -o "$work/5v" >/dev/null
echo "5V sphere (GD(5,0), 750 struts, 252 hubs), openscad $(openscad --version 2>&1 | awk '{print $3}')"
echo "  fused frame polyhedron, 16-sided struts:  $(time_render "$work/5v/frame.scad")"
"$geodome" build gd 5 0 --radius 2m --strut-diameter 21.3mm --frame-sides 32 -o "$work/5v32" >/dev/null
echo "  fused frame polyhedron, 32-sided struts:  $(time_render "$work/5v32/frame.scad")"

# The naive frame: the same struts as cylinders, unioned by CGAL.
{
  echo 'include <geodome.scad>'
  echo 'include <dome_data.scad>'
  echo 'union() for (e = frame_struts) strut_between(frame_hubs[e[0]], frame_hubs[e[1]], frame_strut_diameter);'
} >"$work/5v/naive.scad"
for fn in "${naive_fns[@]}"; do
  echo "  naive union of cylinders, \$fn=$fn:        $(time_render "$work/5v/naive.scad" -D "\$fn=$fn")"
done

"$geodome" build gd 3 0 --cut 5/8 --radius 2m -o "$work/3v" >/dev/null
echo "3V 5/8 hubs at \$fn=32 (one render at a time):"
for h in "$work"/3v/hub_H*.scad; do
  n=$(basename "$h" .scad)
  echo "  $n: $(time_render "$h"), bolt holes $(time_render "$h" -D bolt_hole=5), labels $(time_render "$h" -D labels=true)"
done
start=$(date +%s.%N)
"$geodome" render "$work/3v" >/dev/null
echo "geodome render of all 13 parts of the 3V 5/8 dome, $(nproc) at a time: $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"
