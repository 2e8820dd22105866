#!/bin/sh
# End-to-end tests of `lucerna convert` (cli.md, "lucerna convert"). LC_CLI is the binary,
# LC_SOURCE_DIR the project. For every example scene, every ok-* scene of the fuzz corpus and
# every BI 2.79 reference case (tests/bi279, inline meshes exported from Blender):
# (a) the converted file loads, (b) converting it again gives the same bytes (but for the
# first comment line, which names the source), (c) YAML -> JSON -> YAML gives the same bytes,
# (d) rendering the converted file gives the same float image as rendering the source, bit
# for bit (PFM files compared with cmp, at 40 x 30 to stay fast). Then --set, mesh file
# paths, bad input and unwritable output. Ends with "N passed, N failed".
set -u

CLI=${LC_CLI:?LC_CLI must name the lucerna binary}
SRC=${LC_SOURCE_DIR:?LC_SOURCE_DIR must name the project}
case $CLI in /*) ;; *) CLI=$(pwd)/$CLI ;; esac
case $SRC in /*) ;; *) SRC=$(pwd)/$SRC ;; esac
PASS=0
FAIL=0
T=$(mktemp -d "${TMPDIR:-/tmp}/lc_convert.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT HUP INT TERM

ok() { PASS=$((PASS + 1)); }
bad() { FAIL=$((FAIL + 1)); echo "FAIL: $*" >&2; }
run() {
    "$CLI" "$@" >"$T/out" 2>"$T/err"
    RC=$?
}
expect_rc() {
    if [ "$RC" -eq "$1" ]; then ok; else bad "$2: exit $RC, expected $1 (stderr: $(head -c 300 "$T/err"))"; fi
}
err_has() { if grep -q -e "$1" "$T/err"; then ok; else bad "$2: stderr lacks '$1' ($(head -c 300 "$T/err"))"; fi; }
same_file() { # same_file A B DESCRIPTION
    if cmp -s "$1" "$2"; then ok; else bad "$3: $1 and $2 differ"; fi
}
body() { tail -n +2 "$1"; } # a converted YAML file without its first line (the source's name)
SMALL="--set render.resolution_x=40 --set render.resolution_y=30 --set render.resolution_percentage=100"
render_pfm() { # render_pfm SCENE OUT.pfm [--set ...]: a small float render
    scene=$1
    out=$2
    shift 2
    "$CLI" render "$scene" -o "$out" --progress none $SMALL "$@" 2>"$T/render_err"
}

mkdir -p "$T/conv"
cd "$T" || exit 1

# ---- every example and corpus scene ----
for f in "$SRC"/examples/*.yaml "$SRC"/tests/fuzz/corpus/scene/ok-* "$SRC"/tests/bi279/cases/*/scene.yaml; do
    b=$(basename "$f")
    [ "$b" = scene.yaml ] && b=$(basename "$(dirname "$f")").yaml # the BI 2.79 reference cases
    run convert "$f" -o "conv/$b.yaml"
    expect_rc 0 "convert $b"
    [ -s "conv/$b.yaml" ] && ok || bad "convert $b wrote nothing"
    if head -n 1 "conv/$b.yaml" | grep -q "^# $(basename "$f"), converted by lucerna [0-9.]* convert\$"; then ok; else
        bad "$b: the header comment is '$(head -n 1 "conv/$b.yaml")'"; fi
    if grep -q '^format: lucerna/1$' "conv/$b.yaml"; then ok; else bad "$b: no format line"; fi
    # Every section is written, in the documented order.
    sections=$(grep -E '^[a-z]+:' "conv/$b.yaml" | sed 's/:.*//' | tr '\n' ' ')
    if [ "$sections" = "format compat render world camera materials objects " ]; then ok; else
        bad "$b: sections '$sections'"; fi
    run info "conv/$b.yaml"
    expect_rc 0 "the conversion of $b loads"
    run convert "conv/$b.yaml" -o "conv/$b.again.yaml"
    expect_rc 0 "convert the conversion of $b"
    body "conv/$b.yaml" >"$T/body1"
    body "conv/$b.again.yaml" >"$T/body2"
    same_file "$T/body1" "$T/body2" "$b: converting twice is idempotent"
    run convert "conv/$b.yaml" -o "conv/$b.json"
    expect_rc 0 "$b to JSON"
    if [ "$(head -c 1 "conv/$b.json")" = "{" ]; then ok; else bad "$b: the JSON does not start with {"; fi
    run convert "conv/$b.json" -o "conv/$b.back.yaml"
    expect_rc 0 "$b JSON back to YAML"
    body "conv/$b.back.yaml" >"$T/body3"
    same_file "$T/body1" "$T/body3" "$b: YAML -> JSON -> YAML"
    if render_pfm "$f" "conv/$b.src.pfm" && render_pfm "conv/$b.yaml" "conv/$b.out.pfm" &&
        render_pfm "conv/$b.json" "conv/$b.json.pfm"; then ok; else bad "$b: render failed: $(cat "$T/render_err")"; fi
    same_file "conv/$b.src.pfm" "conv/$b.out.pfm" "$b: the render of the conversion is bit-identical"
    same_file "conv/$b.src.pfm" "conv/$b.json.pfm" "$b: the render of the JSON conversion is bit-identical"
    rm -f conv/*.pfm
done

# ---- .blend fixtures (tests/blend/data, once the .blend reader is in): a file that loads
# converts and renders bit-identically, and its conversion converts to itself; a file that
# does not load (a lamp type or a feature not built yet, a corrupt file) fails convert the
# same way, exit 2, with nothing written ----
BLENDS=0
for f in "$SRC"/tests/blend/data/*.blend; do
    [ -e "$f" ] || continue
    BLENDS=$((BLENDS + 1))
    b=$(basename "$f")
    if "$CLI" info "$f" >/dev/null 2>&1; then
        run convert "$f" -o "conv/$b.yaml"
        expect_rc 0 "convert $b"
        run convert "conv/$b.yaml" -o "conv/$b.again.yaml"
        expect_rc 0 "convert the conversion of $b"
        body "conv/$b.yaml" >"$T/body1"
        body "conv/$b.again.yaml" >"$T/body2"
        same_file "$T/body1" "$T/body2" "$b: converting the conversion is idempotent"
        if render_pfm "$f" "conv/$b.src.pfm" && render_pfm "conv/$b.yaml" "conv/$b.out.pfm"; then ok; else
            bad "$b: render failed: $(cat "$T/render_err")"; fi
        same_file "conv/$b.src.pfm" "conv/$b.out.pfm" "$b: the render of the conversion is bit-identical"
        rm -f conv/*.pfm
    else
        run convert "$f" -o "conv/$b.yaml"
        expect_rc 2 "convert $b, which does not load"
        [ ! -e "conv/$b.yaml" ] && ok || bad "convert $b wrote a file though it does not load"
    fi
done
echo "convert: $BLENDS .blend fixtures"

# ---- --set is applied before converting ----
LAMPS=$SRC/examples/lamp-options.yaml
run convert "$LAMPS" -o set.yaml --set render.resolution_x=123 --set 'camera.lens=50.5' \
    --set 'materials.red.diffuse_color=[0.25, 0.5, 1]'
expect_rc 0 "convert with --set"
if grep -q '^  resolution_x: 123$' set.yaml && grep -q '^  lens: 50.5$' set.yaml &&
    grep -q '^    diffuse_color: \[0.25, 0.5, 1\]$' set.yaml; then ok; else bad "--set values are not in the output"; fi
render_pfm "$LAMPS" src.pfm --set camera.lens=50.5 --set 'materials.red.diffuse_color=[0.25, 0.5, 1]'
render_pfm set.yaml out.pfm
same_file src.pfm out.pfm "--set: the render equals the source's with the same --set"
# 0.1 is the float 0.100000001490116…: written as 0.1, which reads back to it.
run convert "$LAMPS" -o tenth.json --set camera.shift_x=0.1 --set camera.shift_y=-0
expect_rc 0 "convert to JSON with --set"
if grep -q '"shift_x": 0.1,' tenth.json && grep -q '"shift_y": -0,' tenth.json; then ok; else
    bad "shift_x 0.1 / shift_y -0 in JSON: $(grep shift tenth.json)"; fi

# ---- mesh files: the path is rewritten relative to the output ----
mkdir -p src/models dst/deep
cp "$SRC/tests/fuzz/corpus/mesh/ok-cube.obj" src/models/cube.obj
cat >src/meshfile.yaml <<'YAML'
format: lucerna/1
camera: {location: [4, -5, 3], look_at: [0, 0, 0]}
objects:
  - {name: Cube, type: MESH, mesh: {file: models/cube.obj}}
  - {name: Lamp, type: LAMP, location: [3, -3, 4]}
YAML
run convert src/meshfile.yaml -o dst/deep/meshfile.yaml
expect_rc 0 "convert a scene with a mesh file"
if grep -q 'mesh: {file: "../../src/models/cube.obj"}' dst/deep/meshfile.yaml; then ok; else
    bad "mesh file path: $(grep file: dst/deep/meshfile.yaml)"; fi
run convert src/meshfile.yaml -o dst/meshfile.json
expect_rc 0 "convert a scene with a mesh file to JSON"
if grep -q '"file": "../src/models/cube.obj"' dst/meshfile.json; then ok; else
    bad "JSON mesh file path: $(grep file dst/meshfile.json)"; fi
render_pfm src/meshfile.yaml src.pfm
render_pfm dst/deep/meshfile.yaml out.pfm
same_file src.pfm out.pfm "mesh file: the render of the conversion is bit-identical"

# ---- names are quoted safely ----
cat >names.yaml <<'YAML'
format: lucerna/1
materials:
  - {name: "a \"quoted\" \\ name: #1\ttab", diffuse_color: [1, 0, 0]}
  - {name: "true", diffuse_color: [0, 1, 0]}
objects:
  - {name: "- [x]", type: MESH, material: "a \"quoted\" \\ name: #1\ttab", mesh: {primitive: CUBE}}
  - {name: "123", type: MESH, material: "true", location: [0, 0, 3], mesh: {primitive: PLANE}}
  - {name: "Lämpchen ✦", type: LAMP, location: [2, -3, 5]}
  - {name: "c1 \x81 bom \ufeff nel \u0085 ls \u2028 nonchar \uffff", type: LAMP, location: [-2, -3, 5]}
YAML
run convert names.yaml -o names.out.yaml
expect_rc 0 "convert odd names"
run convert names.out.yaml -o names.out.json
expect_rc 0 "convert odd names to JSON"
if grep -q '"a \\"quoted\\" \\\\ name: #1\\u0009tab"' names.out.json; then ok; else bad "escaped name: $(grep quoted names.out.json)"; fi
run convert names.out.json -o names.back.yaml
body names.out.yaml >"$T/body1"
body names.back.yaml >"$T/body2"
same_file "$T/body1" "$T/body2" "odd names survive YAML -> JSON -> YAML"
run info names.out.yaml
if grep -q 'Lämpchen ✦' "$T/out"; then ok; else bad "the UTF-8 lamp name is lost"; fi
# The characters YAML must not hold raw are escaped (C1 controls, BOM, U+FFFF); U+2028 is
# printable and stays raw.
if grep -q 'name: "c1 \\u0081 bom \\ufeff nel \\u0085 ls '"$(printf '\342\200\250')"' nonchar \\uffff"' names.out.yaml; then ok; else
    bad "escaped special characters: $(grep c1 names.out.yaml)"; fi
render_pfm names.yaml src.pfm
render_pfm names.out.yaml out.pfm
same_file src.pfm out.pfm "odd names: the render of the conversion is bit-identical"

# ---- bad command lines and bad input: exit 2, nothing written ----
mkdir -p empty
cd empty || exit 1
run convert --help
expect_rc 0 "convert --help"
for w in "-o OUT" "--set KEY=VALUE" "--scene NAME" "Exit status"; do
    if grep -q -e "$w" "$T/out"; then ok; else bad "convert --help lacks '$w'"; fi
done
run convert
expect_rc 2 "convert without a scene"
run convert "$LAMPS"
expect_rc 2 "convert without -o"
err_has "missing -o" "convert without -o"
run convert "$LAMPS" -o out.png
expect_rc 2 "convert to .png"
err_has "expected a .yaml, .yml or .json file" "convert to .png"
run convert "$LAMPS" -o out.yaml --bogus
expect_rc 2 "convert with an unknown option"
run convert "$SRC/tests/fuzz/corpus/scene/bad-format.yaml" -o out.yaml
expect_rc 2 "convert a bad scene"
err_has "bad-format.yaml:" "a bad scene's error names the file"
run convert "$LAMPS" -o out.yaml --set objects.NoSuch.location=[0,0,0]
expect_rc 2 "convert with a bad --set"
err_has "^--set:1:" "a bad --set cites --set:1"
run convert no-such-scene.yaml -o out.yaml
expect_rc 2 "convert a missing scene"
run convert "$LAMPS" -o out.yaml --scene Scene.001
expect_rc 2 "--scene with a YAML scene"
err_has "--scene Scene.001: only a .blend file has scenes to choose from" "--scene with a YAML scene"
if [ -z "$(ls -A .)" ]; then ok; else bad "bad input left files: $(ls -A .)"; fi

# ---- unwritable output: exit 1, nothing left behind ----
run convert "$LAMPS" -o no-such-folder/out.yaml
expect_rc 1 "convert into a missing folder"
err_has "cannot write 'no-such-folder/out.yaml'" "convert into a missing folder"
mkdir -p dir.yaml
run convert "$LAMPS" -o dir.yaml
expect_rc 1 "convert onto a folder"
if [ "$(ls -A .)" = "dir.yaml" ] && [ -z "$(ls -A dir.yaml)" ]; then ok; else bad "a failed write left files: $(ls -A . dir.yaml)"; fi
rmdir dir.yaml
# An existing file is replaced whole.
printf 'old\n' >keep.yaml
run convert "$LAMPS" -o keep.yaml
expect_rc 0 "convert over an existing file"
if grep -q '^format: lucerna/1$' keep.yaml && ! grep -q '^old$' keep.yaml; then ok; else bad "the old file was not replaced"; fi
if [ "$(ls -A .)" = "keep.yaml" ]; then ok; else bad "a temporary file was left: $(ls -A .)"; fi
cd "$T" || exit 1

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
