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
# The net as one PDF at true size (issue 24): poppler reads it, a page per net sheet of the
# sheet's size, and draws each page as librsvg draws its SVG.
"$geodome" build gd 2 1 --radius 120mm --strut-diameter 2mm --sheet Letter --tabs -o "$work/paper" >/dev/null
for folder in lamp paper; do
  pdf="$work/$folder/net.pdf"
  sheets=$(ls "$work/$folder"/net-*.svg | wc -l)
  pdfinfo "$pdf" >"$work/info.txt" 2>&1 || fail "pdfinfo cannot read $folder/net.pdf: $(cat "$work/info.txt")"
  pages=$(sed -n 's/^Pages: *//p' "$work/info.txt")
  [ "$pages" = "$sheets" ] || fail "$folder/net.pdf has $pages pages for $sheets net sheets"
  size=$(sed -n 's/^Page size: *//p' "$work/info.txt")
  case $folder in
    lamp) want="1700.79 x 1133.86 pts" ;; # the default 600 x 400 mm sheet
    paper) want="612 x 792 pts (letter)" ;;
  esac
  [ "$size" = "$want" ] || fail "$folder/net.pdf's pages are $size, not $want"
  for k in $(seq 1 "$sheets"); do
    pdftoppm -r 30 -gray -singlefile -f "$k" -l "$k" "$pdf" "$work/draw/$folder-pdf-$k"
    rsvg-convert -s "$src/tools/preview.css" -f pdf "$work/$folder/net-$k.svg" -o "$work/draw/$folder-svg-$k.pdf"
    pdftoppm -r 30 -gray -singlefile "$work/draw/$folder-svg-$k.pdf" "$work/draw/$folder-svg-$k"
    $py "$src/tests/compare_drawings.py" "$work/draw/$folder-pdf-$k.pgm" "$work/draw/$folder-svg-$k.pgm" 24 0.75 ||
      fail "page $k of $folder/net.pdf is not net-$k.svg"
  done
done
cmp -s "$work/lamp/net.pdf" "$work/again/net.pdf" || fail "net.pdf differs between two builds"
echo "test_dxf: every DXF read, audited and matched; LibreCAD draws what the SVG shows; net.pdf is the net at true size"
