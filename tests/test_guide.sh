#!/usr/bin/env bash
# Runs every command of docs/guide.md (each line of its ```sh blocks that starts with
# "geodome "), as written, with the geodome under test, in one fresh folder; then checks each
# picture: the drawing under it (a "<!-- picture PNG: FILE sha256 HEX -->" comment) must be
# the file the commands wrote, byte for byte, and rendered as the guide says
# (rsvg-convert -w 800 -b white -s docs/guide/view.css) it must have the picture's size.
# With --update it writes the pictures and the hashes instead. And the README stays a front
# page: under 300 lines.
# Usage: tests/test_guide.sh GEODOME [--update]
set -euo pipefail
geodome="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
update="${2:-}"
root="$(cd "$(dirname "$0")/.." && pwd)"
guide="$root/docs/guide.md"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0 ran=0

# The commands, in order.
awk '/^```sh$/ {on = 1; next} /^```$/ {on = 0} on && /^geodome / {print}' "$guide" >"$work/commands"
[ -s "$work/commands" ] || { echo "guide: no commands found in $guide"; exit 1; }
while IFS= read -r line; do
  ran=$((ran + 1))
  # The line's words as the shell reads them, the first replaced by the geodome under test.
  if ! (cd "$work" && eval "\"$geodome\" ${line#geodome }" >>"$work/out.txt" 2>"$work/err.txt"); then
    echo "guide: '$line' failed: $(tail -n 2 "$work/err.txt")"
    failed=$((failed + 1))
  fi
done <"$work/commands"

# A PNG's width and height, from its IHDR chunk.
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{print ($1*16777216+$2*65536+$3*256+$4) "x" ($5*16777216+$6*65536+$7*256+$8)}'; }

pictures=0
while read -r _ _ png from _ hash _; do
  png="${png%:}"
  pictures=$((pictures + 1))
  if [ ! -f "$work/$from" ]; then
    echo "guide: $png: the commands wrote no $from"
    failed=$((failed + 1))
    continue
  fi
  made="$(sha256sum "$work/$from" | cut -d' ' -f1)"
  rendered="$work/rendered.png"
  rsvg-convert -w 800 -b white -s "$root/docs/guide/view.css" "$work/$from" -o "$rendered"
  if [ "$update" = "--update" ]; then
    cp "$rendered" "$root/docs/$png"
    sed -i "s|<!-- picture $png: $from sha256 [0-9a-f]* -->|<!-- picture $png: $from sha256 $made -->|" "$guide"
    continue
  fi
  if [ "$made" != "$hash" ]; then
    echo "guide: $png shows $from as it was, not as these commands write it now (sha256 $made); run tests/test_guide.sh GEODOME --update"
    failed=$((failed + 1))
  fi
  if [ ! -f "$root/docs/$png" ] || [ "$(png_size "$rendered")" != "$(png_size "$root/docs/$png")" ]; then
    echo "guide: docs/$png is not $from rendered as the guide says"
    failed=$((failed + 1))
  fi
done < <(grep -o '<!-- picture [^ ]*: [^ ]* sha256 [0-9a-f]* -->' "$guide")
[ "$pictures" -gt 0 ] || { echo "guide: no pictures found"; failed=$((failed + 1)); }

readme_lines="$(wc -l <"$root/README.md")"
if [ "$readme_lines" -ge 300 ]; then
  echo "guide: README.md has $readme_lines lines; it is the front page (under 300), the rest is docs/"
  failed=$((failed + 1))
fi
echo "guide: $ran commands run, $pictures pictures checked"
echo "guide: $((ran + pictures + 1 - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
