#!/usr/bin/env bash
# The report page and the glTF of two real build folders, a 3V 5/8 dome with its structural
# check, rendered and sliced (prusa-slicer), a GP(2,1) lamp and its panels alone, in headless chromium and the Khronos validator
# (tests/browser/report.test.js; tools/setup installs its node packages from the lock file).
# Usage: tests/test_report.sh GEODOME SOURCE_DIR
set -euo pipefail
geodome="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
[ -d "$src/tests/browser/node_modules/puppeteer-core" ] ||
  { echo "test_report: run tools/setup first (npm ci in tests/browser)" >&2; exit 1; }
"$geodome" build gd 3 0 --cut 5/8 --radius 2m --section emt-3/4 \
  --material steel --load self+snow=1kPa -o "$work/dome" >/dev/null
# The dome's hubs rendered and sliced, so the page shows what they cost.
"$geodome" render "$work/dome" --slice >/dev/null
"$geodome" build gp 2 1 --radius 150mm --strut-diameter 4mm --panel-thickness 3mm --tabs \
  -o "$work/lamp" >/dev/null
# Panels alone (--hub-style none): no strut or hub anywhere on the page.
"$geodome" build gp 2 1 --radius 150mm --hub-style none -o "$work/panels" >/dev/null
cd "$src/tests/browser"
node report.test.js "$work/dome" "$work/lamp" "$work/panels"
