#!/usr/bin/env bash
# Installs the build into a temporary prefix and uses it from a folder outside the source
# tree: the program, its man page, its bash completion, the OpenSCAD library and schemas.
# Then packages the build as a .deb and reads its dependencies. With GEODOME_TEST_DPKG=1
# (CI, as root) it also installs the .deb with dpkg, runs /usr/bin/geodome and removes it.
# Usage: tests/test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "test_install: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
prefix="$tmp/prefix"
cd "$tmp" # nowhere near the source tree
"$prefix/bin/geodome" --version | grep -Eq '^geodome [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]{12}|unknown)\)$' ||
  fail "--version does not name the version and commit: $("$prefix/bin/geodome" --version)"
"$prefix/bin/geodome" build gd 2 0 --cut 1/2 -o dome >/dev/null || fail "the installed program cannot build"
[ -s dome/cutlist.json ] || fail "no cut list from the installed program"
cmp -s "$prefix/share/openscad/libraries/geodome/geodome.scad" "$src/templates/geodome.scad" ||
  fail "the OpenSCAD library is not installed where OpenSCAD looks"
for s in cutlist build analysis; do
  [ -s "$prefix/share/geodome/schema/$s.schema.json" ] || fail "no $s schema installed"
done
[ -s "$prefix/share/doc/geodome/examples/shelter/example.sh" ] || fail "no examples installed"
man="$prefix/share/man/man1/geodome.1.gz"
MANPAGER=cat MANWIDTH=100 man -l "$man" >man.txt 2>man.err || fail "man -l fails: $(cat man.err)"
for text in "EXIT STATUS" "geodome build KIND M N" "--riser-bracing" "footing.svg" "analyze" \
  "EXAMPLES" "ENVIRONMENT" "index.html" "dome.glb" "xvfb-run -a" \
  "geodome build gd 3 0 --cut 5/8 --radius 2m -o dome --stl"; do
  grep -qF -- "$text" man.txt || fail "the man page lacks '$text'"
done
# Every example in the man page runs (the ones that render are only parsed: --help).
sed -n '/^EXAMPLES/,/^SEE ALSO/p' man.txt | grep -E '^ +geodome ' | sed 's/^ *//; s/ >.*//' >examples.txt
[ "$(wc -l <examples.txt)" -ge 5 ] || fail "the man page has too few examples: $(cat examples.txt)"
while read -r example; do
  # shellcheck disable=SC2086
  (cd "$tmp" && rm -rf dome shelter lamp && "$prefix/bin/"${example/ --stl/} >/dev/null) ||
    fail "the man page's example fails: $example"
done <examples.txt
completion="$prefix/share/bash-completion/completions/geodome"
got="$(bash -c 'source "$1"; COMP_WORDS=(geodome bu); COMP_CWORD=1; _geodome; echo "${COMPREPLY[*]}"' _ "$completion")"
[ "$got" = build ] || fail "geodome bu completes to '$got', not build"
got="$(bash -c 'source "$1"; COMP_WORDS=(geodome build gd 3 0 --up ""); COMP_CWORD=6; _geodome; echo "${COMPREPLY[*]}"' _ "$completion")"
[ "$got" = "vertex face edge" ] || fail "--up completes to '$got'"
got="$(bash -c 'source "$1"; COMP_WORDS=(geodome build --); COMP_CWORD=2; _geodome; echo "${COMPREPLY[*]}"' _ "$completion")"
for o in --radius --cut --riser --sheet --load --stl --output; do
  [[ " $got " == *" $o "* ]] || fail "geodome build --<TAB> does not offer $o: $got"
done
got="$(bash -c 'source "$1"; COMP_WORDS=(geodome build gd 3 0 --cut ""); COMP_CWORD=6; _geodome; echo "${COMPREPLY[*]}"' _ "$completion")"
[ -z "$got" ] || fail "--cut <TAB> offers '$got' (file names?), not nothing"
got="$(bash -c 'source "$1"; COMP_WORDS=(geodome info gd 3 0 --hub-style ""); COMP_CWORD=6; _geodome; echo "${COMPREPLY[*]}"' _ "$completion")"
[ "$got" = "socket insert plate flat-plate none" ] || fail "--hub-style completes to '$got'"

# The .deb: its files, and dependencies found from the binary.
cpack --config "$build/CPackConfig.cmake" -B "$tmp/deb" >cpack.log 2>&1 || fail "cpack: $(tail -5 cpack.log)"
deb="$(ls "$tmp"/deb/*.deb)"
dpkg-deb --info "$deb" >info.txt
grep -q '^ Depends:.*libfmt' info.txt || fail "the .deb does not depend on libfmt: $(cat info.txt)"
grep -q '^ Recommends: openscad' info.txt || fail "the .deb does not recommend openscad"
dpkg-deb --contents "$deb" >contents.txt
for f in ./usr/bin/geodome ./usr/share/man/man1/geodome.1.gz ./usr/share/bash-completion/completions/geodome \
  ./usr/share/openscad/libraries/geodome/geodome.scad ./usr/share/doc/geodome/copyright \
  ./usr/share/doc/geodome/changelog.gz; do
  grep -qF " $f" contents.txt || fail "the .deb lacks $f"
done
grep -q '^ Maintainer: [^<>]* <[^<>@ ]*@[^<>@ ]*>$' info.txt || fail "the .deb has no maintainer: $(cat info.txt)"
# Debian's own checks: no error and no warning (information and pedantic notes allowed).
lintian --fail-on error,warning --tag-display-limit 0 "$deb" >lintian.txt 2>&1 ||
  fail "lintian finds errors or warnings in the .deb: $(grep -E '^[EW]: ' lintian.txt | tr '\n' ';')"
if [ "${GEODOME_TEST_DPKG:-0}" = 1 ]; then
  dpkg -i "$deb" >/dev/null || fail "dpkg -i fails"
  /usr/bin/geodome --version >/dev/null || fail "the packaged geodome does not run"
  # Into a file first: grep -q stops reading at the match, and geodome, still writing, would
  # see a closed pipe (exit 4) and fail the pipeline.
  /usr/bin/geodome info gd 3 0 --cut 5/8 >packaged-info.txt || fail "the packaged geodome's info fails"
  grep -q "165 struts, 61 hubs, 105 panels" packaged-info.txt ||
    fail "the packaged geodome gives another 3V 5/8 dome"
  man -w geodome >/dev/null || fail "man geodome is not found after dpkg -i"
  dpkg -r geodome >/dev/null || fail "dpkg -r fails"
fi
echo "test_install: installed, ran, man page, completion and .deb all good"
