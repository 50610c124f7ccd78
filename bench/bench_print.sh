#!/usr/bin/env bash
# Print-time benchmark, with the openscad and prusa-slicer on PATH: the README dome's 61 hubs
# (3V 5/8, radius 2 m, 21.3 mm struts) built for and sliced on a stock Original Prusa i3 MK3S
# at its 0.30 mm layer (PrusaSlicer's own presets), as lean sockets and as inserts for the
# 21.3 x 2.6 mm tube: per hub type the sliced time and filament, the plates, and the totals
# against the 72 h and 2 kg of PLA issue 39 asks for. Prints figures; it tests nothing (the
# socket and insert probes are test_scad's).
#   bench/bench_print.sh [build/geodome] [printers]
set -euo pipefail
geodome=${1:-build/geodome}
printers=${2:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mk3s=(--printer 'Original Prusa i3 MK3S & MK3S+' --layer-height 0.3)
for style in socket insert; do
  start=$(date +%s.%N)
  "$geodome" build gd 3 0 --cut 5/8 --radius 2m --strut-diameter 21.3mm --hub-style "$style" \
    -o "$work/$style" --stl --only hubs --slice --printers "$printers" "${mk3s[@]}" >/dev/null
  took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }')
  echo "== $style hubs (built, rendered and sliced in $took s)"
  python3 - "$work/$style/print-list.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
head = rows[0]
col = {name: i for i, name in enumerate(head)}
print(f"{'hub':4} {'count':>5} {'each':>12} {'filament':>9} {'all':>10} {'size mm':>14}")
hubs = [r for r in rows[1:] if r[col['kind']] == 'hub']
for r in hubs:
    n, s = int(r[col['count']]), float(r[col['print_s']])
    print(f"{r[col['name']]:4} {n:5} {r[col['print_time']]:>12} {float(r[col['filament_cm3']]):7.1f} cm3"
          f" {n * s / 3600:8.1f} h {r[col['size_mm']]:>14}")
plates = [r for r in rows[1:] if r[col['kind']] == 'plate']
print(f"plates: {len(plates)} distinct, {sum(int(r[col['count']]) for r in plates)} prints:",
      "; ".join(f"{r[col['name']]} x{r[col['count']]} ({r[col['print_time']]})" for r in plates))
total = next(r for r in rows if r[0] == 'total')
on = next((r for r in rows if r[0] == 'printers'), None)
hours, grams = float(total[col['print_s']]) / 3600, float(total[col[head[5]]])
print(f"total: {hours:.1f} h ({float(total[col['days']]):.2f} days), "
      f"{float(total[col['filament_cm3']]):,.0f} cm3, {grams / 1000:.2f} kg of PLA"
      + (f"; on {on[col['count']]} printer(s): {float(on[col['print_s']]) / 3600:.1f} h" if on else ""))
print(f"issue 39's target, 72 h and 2 kg: {'met' if hours <= 72 and grams <= 2000 else 'not met'}"
      f" ({hours / 72:.2f} x the time, {grams / 2000:.2f} x the plastic)")
PY
done
