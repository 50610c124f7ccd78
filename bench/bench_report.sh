#!/usr/bin/env bash
# Benchmark of the report page: its weight (index.html and the scripts it loads) and the time
# until its 3D view is ready in headless chromium, for a 3V, a 6V and a GP dome. It prints
# figures; the checks of tests/browser/report.test.js run on each folder too.
#   bench/bench_report.sh [build/geodome]
set -euo pipefail
geodome="$(cd "$(dirname "${1:-build/geodome}")" && pwd)/$(basename "${1:-build/geodome}")"
src="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$geodome" build gd 3 0 --cut 5/8 --radius 2m -o "$work/gd3-5_8" >/dev/null
"$geodome" build gd 6 0 --cut 5/8 --radius 4m -o "$work/gd6-5_8" >/dev/null
"$geodome" build gp 5 0 --radius 1m -o "$work/gp5" >/dev/null
cd "$src/tests/browser"
node report.test.js "$work/gd3-5_8" "$work/gd6-5_8" "$work/gp5"
