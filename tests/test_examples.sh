#!/usr/bin/env bash
# Runs every examples/*/example.sh as written, with the geodome under test, each in a fresh
# folder, and checks what its `expect` file lists:
#   file PATH             exists and is not empty
#   svg PATH              is well-formed XML (xmllint)
#   json PATH KEY VALUE   the JSON value at KEY (dots; numbers index arrays) is VALUE;
#                         KEY~NUMBER compares to 5 significant digits
#   stdout TEXT           the example printed TEXT
# Usage: tests/test_examples.sh GEODOME EXAMPLES_DIR
set -euo pipefail
geodome="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
examples="$(cd "$2" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0 ran=0
for script in "$examples"/*/example.sh; do
  name="$(basename "$(dirname "$script")")"
  dir="$work/$name"
  mkdir -p "$dir"
  ran=$((ran + 1))
  if ! (cd "$dir" && GEODOME="$geodome" bash "$script" >stdout.txt 2>stderr.txt); then
    echo "example $name: failed: $(tail -n 3 "$dir/stderr.txt")"
    failed=$((failed + 1))
    continue
  fi
  while read -r kind path rest; do
    case "$kind" in
    "" | "#"*) continue ;;
    file) [ -s "$dir/$path" ] || { echo "example $name: no $path"; failed=$((failed + 1)); } ;;
    svg) xmllint --noout "$dir/$path" 2>/dev/null ||
      { echo "example $name: $path is not well-formed SVG"; failed=$((failed + 1)); } ;;
    stdout) grep -qF -- "$path${rest:+ $rest}" "$dir/stdout.txt" ||
      { echo "example $name: did not print '$path${rest:+ $rest}'"; failed=$((failed + 1)); } ;;
    json)
      if ! python3 - "$dir/$path" "$rest" <<'PY'; then
import json, sys
data = json.load(open(sys.argv[1]))
arg = sys.argv[2]
approx = "~" in arg.split(" ")[0]
key, want = arg.split("~", 1) if approx else arg.split(" ", 1)
v = data
for part in key.split("."):
    v = v[int(part)] if isinstance(v, list) else v[part]
if approx:
    ok = abs(float(v) - float(want)) <= 5e-5 * max(1.0, abs(float(want)))
else:
    ok = v == json.loads(want)
if not ok:
    print(f"  {key} is {v!r}, not {want}")
sys.exit(0 if ok else 1)
PY
        echo "example $name: $path $rest"
        failed=$((failed + 1))
      fi
      ;;
    *) echo "example $name: unknown check '$kind'"; failed=$((failed + 1)) ;;
    esac
  done <"$(dirname "$script")/expect"
done
echo "examples: $ran run, $failed failed checks"
[ "$ran" -gt 0 ] && [ "$failed" -eq 0 ]
