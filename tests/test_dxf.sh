#!/usr/bin/env bash
# DXF beside every 2D drawing (issue 25), read by real engines: Debian's ezdxf reads each
# strictly, audits it (no errors, no fixes) and matches its polylines and text to the SVG's
# (tests/check_dxf.py); LibreCAD (dxf2pdf) renders one drawing of each kind, compared with
# librsvg's rendering of the SVG (tests/compare_drawings.py); and the same input gives the
# same bytes.
# Usage: tests/test_dxf.sh GEODOME SOURCE_DIR
set -euo pipefail
geodome="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "test_dxf: $*" >&2; exit 1; }
py=/usr/bin/python3
"$geodome" build gp 2 1 --radius 150mm --strut-diameter 4mm --tabs --kerf 0.15mm -o "$work/lamp" >/dev/null
"$geodome" build gp 2 1 --radius 150mm --strut-diameter 4mm --tabs --kerf 0.15mm -o "$work/again" >/dev/null
"$geodome" build gd 3 0 --cut 5/8 --radius 2m --riser 0.78m --door 2m --section emt-1 \
  --material steel --load self+snow=1kPa --sheet 1220x2440 --net off \
  -o "$work/shelter" >/dev/null
"$geodome" build gd 2 0 --cut 1/2 --radius 1m --hub-style flat-plate --strut-section rect:38x89 \
  --sheet 1220x610mm --kerf 0.2mm --net off -o "$work/plates" >/dev/null
$py "$src/tests/check_dxf.py" "$work/lamp" "$work/shelter" "$work/plates"
for f in "$work"/lamp/*.dxf; do
  cmp -s "$f" "$work/again/$(basename "$f")" || fail "$(basename "$f") differs between two builds"
done
# One of each kind, drawn by LibreCAD from the DXF and by librsvg from the SVG (its
# hairlines made visible by tools/preview.css).
mkdir "$work/draw"
for d in lamp/panels-1 lamp/net-1 shelter/footing shelter/schematic shelter/forces plates/plates-1; do
  name="$(basename "$d")"
  cp "$work/$d.dxf" "$work/draw/$name.dxf"
  (cd "$work/draw" && QT_QPA_PLATFORM=offscreen librecad dxf2pdf -a "$name.dxf" >/dev/null 2>&1) ||
    fail "librecad cannot draw $d.dxf"
  [ -s "$work/draw/$name.pdf" ] || fail "librecad drew nothing of $d.dxf"
  rsvg-convert -s "$src/tools/preview.css" -f pdf "$work/$d.svg" -o "$work/draw/$name-svg.pdf"
  pdftoppm -r 30 -gray -singlefile "$work/draw/$name.pdf" "$work/draw/$name-dxf"
  pdftoppm -r 30 -gray -singlefile "$work/draw/$name-svg.pdf" "$work/draw/$name-svg"
  $py "$src/tests/compare_drawings.py" "$work/draw/$name-dxf.pgm" "$work/draw/$name-svg.pgm" 24 0.75 ||
    fail "LibreCAD's drawing of $d.dxf is not the SVG's"
done
# And the comparison can fail: a net sheet against another.
if $py "$src/tests/compare_drawings.py" "$work/draw/net-1-dxf.pgm" "$work/draw/footing-svg.pgm" 24 0.75 >/dev/null; then
  fail "the drawing comparison does not tell two drawings apart"
fi
echo "test_dxf: every DXF read, audited and matched; LibreCAD draws what the SVG shows"
