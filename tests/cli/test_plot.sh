#!/bin/sh
# SPDX-License-Identifier: MIT
# `lucerna falloff --plot` end to end: the SVG's legend text and curve paths, the PNG's size,
# the table printed alongside, --variant / several --lamp / --preset, and the command-line
# errors (exit 2, nothing written) and write errors (exit 1, nothing left). LC_CLI is the
# binary. Ends with "N passed, N failed" and exits nonzero on any failure.
set -u

CLI=${LC_CLI:?LC_CLI must name the lucerna binary}
case $CLI in /*) ;; *) CLI=$(pwd)/$CLI ;; esac
PASS=0
FAIL=0
T=$(mktemp -d "${TMPDIR:-/tmp}/lc_plot.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT HUP INT TERM

ok() { PASS=$((PASS + 1)); }
bad() { FAIL=$((FAIL + 1)); echo "FAIL: $*" >&2; }
check() { # check DESCRIPTION COMMAND...
    desc=$1
    shift
    if "$@"; then ok; else bad "$desc"; fi
}
run() { # run ARGS...: in $T/work; sets RC, leaves $T/out and $T/err
    (cd "$T/work" && "$CLI" "$@") >"$T/out" 2>"$T/err"
    RC=$?
}
expect_rc() {
    if [ "$RC" -eq "$1" ]; then ok; else bad "$2: exit $RC, expected $1 (stderr: $(head -c 300 "$T/err"))"; fi
}
err_has() { if grep -q -e "$1" "$T/err"; then ok; else bad "$2: stderr lacks '$1'"; fi; }
has() { if grep -q -F -e "$2" "$1"; then ok; else bad "$3: $1 lacks '$2'"; fi; }
empty_dir() { [ -z "$(ls -A "$1")" ]; }
be32() { od -An -tu1 -j "$2" -N4 "$1" | awk '{ print ((($1 * 256 + $2) * 256 + $3) * 256 + $4) }'; }
# count FILE STRING: how many lines hold STRING (cairo writes one element a line).
count() { grep -c -F -e "$2" "$1"; }

# The palette colours as cairo's SVG writes them, percentages of 255 to 6 decimals:
# 31/255 = 12.156863 %, 119/255 = 46.666667 %, 180/255 = 70.588235 % (colour 0), and so on.
C0='stroke:rgb(12.156863%,46.666667%,70.588235%)'
C1='stroke:rgb(83.921569%,15.294118%,15.686275%)'
C2='stroke:rgb(17.254902%,62.745098%,17.254902%)'
C3='stroke:rgb(100%,49.803922%,5.490196%)'

mkdir -p "$T/work"

# ---- three variants on one SVG ----
run falloff --compat 2.49 --from 0 --to 40 --steps 41 \
    --variant 'near: distance=5' --variant 'far : distance = 50 ' \
    --variant 'square: falloff_type=INVERSE_SQUARE; use_sphere=true' --plot v.svg
expect_rc 0 "variants plot"
S=$T/work/v.svg
check "the SVG exists" test -s "$S"
has "$S" '<svg' "SVG root"
has "$S" '<title>Lamp distance falloff (compat 2.49)</title>' "default title"
# The legend labels as text, one a line in <desc>.
has "$S" '<desc>near' "label near"
has "$S" 'far' "label far"
has "$S" 'square</desc>' "label square"
# Each curve is one <path> in its colour, and its legend swatch one more: 2 per curve.
check "colour 0: curve + swatch" [ "$(count "$S" "$C0")" -eq 2 ]
check "colour 1: curve + swatch" [ "$(count "$S" "$C1")" -eq 2 ]
check "colour 2: curve + swatch" [ "$(count "$S" "$C2")" -eq 2 ]
check "no fourth curve" [ "$(count "$S" "$C3")" -eq 0 ]
check "no dashes" [ "$(count "$S" 'stroke-dasharray')" -eq 0 ]
check "only v.svg written" [ "$(ls -A "$T/work")" = "v.svg" ]
# The table still goes to stdout: 41 rows + the header, 1 + 3·2 columns.
check "table rows" [ "$(wc -l <"$T/out")" -eq 42 ]
has "$T/out" "$(printf 'distance\tvisibility (near)\tintensity (near)\tvisibility (far)\tintensity (far)\tvisibility (square)\tintensity (square)')" "wide header"
# At r = 10: near D = 5, Inverse Linear 5/15 = 1/3; far D = 50: 50/60 = 5/6; square
# D = 20: 20/(20 + 100) = 1/6, times Sphere (20 − 10)/20 = 1/12.
row=$(awk -F '\t' '$1 == "10"' "$T/out")
check "r = 10 row" sh -c "echo '$row' | awk -F '\t' '{ e = 1e-6; exit !(NF == 7 &&
    (\$2 - 1/3)^2 < e && (\$3 - 1/3)^2 < e && (\$4 - 5/6)^2 < e && (\$6 - 1/12)^2 < e) }'"

# ---- one curve: the plain table, a label describing the lamp ----
run falloff --compat 2.79 --at 0,25 --plot one.svg --title 'A & B <1>'
expect_rc 0 "one curve"
check "plain header" [ "$(head -n 1 "$T/out")" = "$(printf 'distance\tvisibility\tintensity')" ]
# 2.79 default lamp: Inverse Square, Dist 25; at r = 25: 25/(25 + 625) = 1/26.
check "r = 25" sh -c "awk -F '\t' 'NR == 3 { exit !((\$2 - 1/26)^2 < 1e-12) }' '$T/out'"
has "$T/work/one.svg" '<desc>Inverse Square, Dist 25</desc>' "described lamp"
has "$T/work/one.svg" '<title>A &amp; B &lt;1&gt;</title>' "escaped title"
check "one curve + swatch" [ "$(count "$T/work/one.svg" "$C0")" -eq 2 ]

# ---- the preset: 8 curves, 4 colours, the Sphere ones dashed ----
run falloff --preset light-decays --plot decays.svg
expect_rc 0 "preset"
P=$T/work/decays.svg
has "$P" '<title>Light decays (Dist D = 20 BU)</title>' "preset title (2.49: D = 20)"
for label in '(a) Inverse Linear' '(b) Lin/Quad, Linear 0, Quad 1' '(c) Lin/Quad, Linear 0.5, Quad 0.5' \
    '(d) Lin/Quad, Linear 0, Quad 0' '(a) Inverse Linear, Sphere' '(d) Lin/Quad, Linear 0, Quad 0, Sphere'; do
    has "$P" "$label" "preset label"
done
for c in "$C0" "$C1" "$C2" "$C3"; do
    check "preset colour: 2 curves + 2 swatches" [ "$(count "$P" "$c")" -eq 4 ]
done
check "4 dashed curves + 4 dashed swatches" [ "$(count "$P" 'stroke-dasharray')" -eq 8 ]
# 0 to 2D = 40 in 401 steps: 402 lines; at r = 20 (row 201): (a) 1/2, (a) Sphere 0 (the
# cut-off), (b) 1/(1 + 1) = 1/2, (d) 1.
check "preset rows" [ "$(wc -l <"$T/out")" -eq 402 ]
check "preset r = 20" sh -c "awk -F '\t' 'NR == 202 { exit !(\$1 == 20 && (\$2 - 0.5)^2 < 1e-12 &&
    \$4 == 0 && (\$6 - 0.5)^2 < 1e-12 && \$14 == 1) }' '$T/out'"

# ---- PNG size ----
run falloff --compat 2.49 --from 0 --to 10 --steps 11 --plot p.PNG --plot-size 640x400
expect_rc 0 "PNG plot"
F=$T/work/p.PNG
check "PNG signature" [ "$(od -An -tx1 -N8 "$F" | tr -d ' \n')" = "89504e470d0a1a0a" ]
check "PNG width 640" [ "$(be32 "$F" 16)" -eq 640 ]
check "PNG height 400" [ "$(be32 "$F" 20)" -eq 400 ]
run falloff --compat 2.49 --at 1 --plot d.png
check "default size 800 x 500" [ "$(be32 "$T/work/d.png" 16)" -eq 800 ] && [ "$(be32 "$T/work/d.png" 20)" -eq 500 ]

# ---- several lamps of a scene ----
mkdir -p "$T/scenes"
cat >"$T/scenes/two.yaml" <<'EOF'
format: lucerna/1
objects:
  - {name: Key, type: LAMP, lamp: {distance: 10}}
  - {name: Fill, type: LAMP, lamp: {falloff_type: CONSTANT, energy: 0.5}}
EOF
run falloff "$T/scenes/two.yaml" --lamp Key --lamp Fill --at 10 --plot two.svg
expect_rc 0 "two lamps"
has "$T/work/two.svg" 'Key: Inverse Linear, Dist 10' "lamp Key label"
has "$T/work/two.svg" 'Fill: Constant, Dist 20' "lamp Fill label"
# Key at 10: 10/20 = 0.5; Fill: constant 1, intensity 0.5.
check "two lamps row" sh -c "awk -F '\t' 'NR == 2 { exit !(\$2 == 0.5 && \$4 == 1 && \$5 == 0.5) }' '$T/out'"
run falloff "$T/scenes/two.yaml" --lamp Key --lamp Fill --variant 'half: energy=0.5' --at 0 --plot x.svg
expect_rc 0 "lamps x variants"
has "$T/work/x.svg" 'Key: half' "lamp: variant label"
has "$T/work/x.svg" 'Fill: half' "lamp: variant label 2"

# ---- bad command lines: exit 2, nothing written, nothing printed ----
rm -f "$T/work"/*
for args in "--plot out.jpg" "--plot out" "--plot .svg" "--plot-size 640x400" "--plot o.png --plot-size 10x10" \
    "--plot o.png --plot-size 640" "--preset nope --plot o.png" "--variant nolabel --plot o.png" \
    "--variant :distance=5 --plot o.png" "--variant a:distance --plot o.png" \
    "--preset light-decays --variant a:distance=5 --plot o.png"; do
    # shellcheck disable=SC2086 # word splitting wanted
    run falloff --compat 2.49 --at 1 $args
    expect_rc 2 "falloff $args"
    check "falloff $args: no stdout" [ ! -s "$T/out" ]
    check "falloff $args: no file" empty_dir "$T/work"
done
run falloff --compat 2.49 --at 1 --plot out.jpg
err_has '\.svg or FILE\.png' "bad extension message"
run falloff --compat 2.49 --at 1 --variant 'v: distance=-1' --plot o.png
expect_rc 2 "invalid variant value"
err_has 'distance' "variant error names the key"
check "invalid variant: no file" empty_dir "$T/work"

# ---- a failed write: exit 1, nothing left; an existing file is kept on failure ----
run falloff --compat 2.49 --at 1 --plot missing/o.svg
expect_rc 1 "missing folder"
err_has 'missing/o.svg' "write error names the file"
check "missing folder: nothing left" empty_dir "$T/work"
mkdir "$T/work/o.svg"
run falloff --compat 2.49 --at 1 --plot o.svg
expect_rc 1 "target is a folder"
check "target folder: no temporary file" [ "$(ls -A "$T/work")" = "o.svg" ]
rmdir "$T/work/o.svg"

# ---- help ----
run falloff --help
expect_rc 0 "help"
check "help: --plot" grep -q -e '--plot FILE' "$T/out"
check "help: --variant" grep -q -e '--variant' "$T/out"
check "help: --preset" grep -q -e 'light-decays' "$T/out"

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
