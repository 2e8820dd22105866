#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Renders the figures of the manual's Lamp page from the scenes in examples/ and lays them out
# as labelled contact sheets in docs/gallery/ (see docs/gallery.md). Each figure is a variant
# of one scene file made with --set, rendered into a scratch folder, then joined with
# ImageMagick's `montage` (Debian package imagemagick; only this script needs it).
#
#   scripts/gallery.sh [LUCERNA]       LUCERNA defaults to build/lucerna (`make gallery`)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
lucerna=${1:-$root/build/lucerna}
out=$root/docs/gallery

if ! command -v montage >/dev/null 2>&1; then
  echo "gallery.sh: ImageMagick's 'montage' is missing; it lays out the contact sheets." >&2
  echo "gallery.sh: install it with:  apt-get install imagemagick   (Debian 12)" >&2
  exit 1
fi
if [ ! -x "$lucerna" ]; then
  echo "gallery.sh: no lucerna binary at '$lucerna'; run 'make' first or pass its path" >&2
  exit 1
fi

tiles=$(mktemp -d "${TMPDIR:-/tmp}/lucerna-gallery.XXXXXX")
trap 'rm -rf "$tiles"' EXIT
mkdir -p "$out"

# render TILE SCENE WIDTH HEIGHT [--set K=V]...: one render into the scratch folder.
render() {
  local tile=$1 scene=$2 w=$3 h=$4
  shift 4
  echo "  $tile"
  "$lucerna" render "$root/examples/$scene" -o "$tiles/$tile.png" --progress none \
    --set render.resolution_x="$w" --set render.resolution_y="$h" \
    --set render.resolution_percentage=100 --set render.antialiasing_samples=8 "$@"
}

# sheet NAME COLUMNS TILE LABEL [TILE LABEL]...: a contact sheet, each tile labelled.
sheet() {
  local name=$1 cols=$2
  shift 2
  local args=()
  while [ $# -gt 0 ]; do
    args+=(-label "$2" "$tiles/$1.png")
    shift 2
  done
  montage "${args[@]}" -tile "${cols}x" -geometry +3+3 -background '#1b1b1f' -fill '#e8e8e8' \
    -font DejaVu-Sans -pointsize 13 -define png:compression-level=9 \
    -define png:exclude-chunk=date,time "$out/$name.png"
  echo "docs/gallery/$name.png"
}

L=objects.Lamp.lamp
W=320 H=180

echo "Render example"
"$lucerna" render "$root/examples/receding-spheres.yaml" -o "$out/receding-spheres.png" \
  --progress none --set render.resolution_x=480 --set render.resolution_y=270 \
  --set render.resolution_percentage=100
echo "docs/gallery/receding-spheres.png"

echo "Various Distance settings (Inverse Linear), Quad enabled, Sphere"
for d in 10 100 1000; do
  render dist-$d distance-planes.yaml $W $H --set $L.distance=$d
  render quad-$d distance-planes.yaml $W $H --set $L.distance=$d \
    --set $L.falloff_type=LINEAR_QUADRATIC_WEIGHTED \
    --set $L.quadratic_attenuation=1 --set $L.linear_attenuation=0
done
for d in 10 20 40; do
  render sphere-$d distance-planes.yaml $W $H --set $L.distance=$d --set $L.use_sphere=true
done
sheet distance 3 dist-10 "Dist 10" dist-100 "Dist 100" dist-1000 "Dist 1000"
sheet quad 3 quad-10 "Quad 1, Linear 0, Dist 10" quad-100 "Quad 1, Linear 0, Dist 100" \
  quad-1000 "Quad 1, Linear 0, Dist 1000"
sheet sphere 3 sphere-10 "Sphere, Dist 10" sphere-20 "Sphere, Dist 20" sphere-40 "Sphere, Dist 40"

echo "Falloff types"
render ft-linquad distance-planes.yaml $W $H --set $L.falloff_type=LINEAR_QUADRATIC_WEIGHTED
render ft-invsquare distance-planes.yaml $W $H --set $L.falloff_type=INVERSE_SQUARE
render ft-invlinear distance-planes.yaml $W $H --set $L.falloff_type=INVERSE_LINEAR
render ft-constant distance-planes.yaml $W $H --set $L.falloff_type=CONSTANT
render ft-constant-sphere distance-planes.yaml $W $H --set $L.falloff_type=CONSTANT \
  --set $L.use_sphere=true
render ft-invsquare-400 distance-planes.yaml $W $H --set $L.falloff_type=INVERSE_SQUARE \
  --set $L.distance=400
sheet falloff-types 3 ft-linquad "Lin/Quad Weighted (defaults), Dist 20" \
  ft-invsquare "Inverse Square, Dist 20" ft-invlinear "Inverse Linear, Dist 20" \
  ft-constant "Constant" ft-constant-sphere "Constant + Sphere, Dist 20" \
  ft-invsquare-400 "Inverse Square, Dist 400 (= Lin/Quad, Dist 20)"

curve=$L.falloff_curve
render curve-default distance-planes.yaml $W $H --set $L.falloff_type=CUSTOM_CURVE \
  --set $L.distance=40
render curve-reversed distance-planes.yaml $W $H --set $L.falloff_type=CUSTOM_CURVE \
  --set $L.distance=40 --set "$curve={points: [[0, 0], [1, 1]]}"
render curve-wave distance-planes.yaml $W $H --set $L.falloff_type=CUSTOM_CURVE \
  --set $L.distance=40 \
  --set "$curve={points: [[0, 1], [0.2, 0.2], [0.4, 1], [0.6, 0.2], [0.8, 1], [1, 0.2]]}"
sheet custom-curve 3 curve-default "Custom Curve (default), Dist 40" \
  curve-reversed "Reversed curve: brighter with distance" curve-wave "Oscillating curve"

echo "Soft shadows: Soft Size x Samples"
table=()
for size in 0.5 1 2 4; do
  for samples in 1 2 4 8; do
    render soft-$size-$samples soft-shadows.yaml 240 135 --set $L.shadow_soft_size=$size \
      --set $L.shadow_ray_samples=$samples
    table+=(soft-$size-$samples "Soft Size $size, Samples $samples")
  done
done
sheet soft-shadows 4 "${table[@]}"

for m in CONSTANT_QMC ADAPTIVE_QMC; do
  render qmc-$m soft-shadows.yaml $W $H --set $L.shadow_soft_size=3 \
    --set $L.shadow_ray_samples=4 --set $L.shadow_ray_sample_method=$m
done
sheet qmc 2 qmc-CONSTANT_QMC "Constant QMC, Soft Size 3, Samples 4" \
  qmc-ADAPTIVE_QMC "Adaptive QMC, Soft Size 3, Samples 4"

render only-shadow-off only-shadow.yaml $W $H --set objects.Shadow.lamp.energy=0
render only-shadow-on only-shadow.yaml $W $H
sheet only-shadow 2 only-shadow-off "Key lamp alone (no shadow)" \
  only-shadow-on "+ an Only Shadow lamp places the shadow"

echo "Negative, No Diffuse, No Specular, Layer"
render opt-plain lamp-options.yaml $W $H
render opt-negative lamp-options.yaml $W $H --set $L.use_negative=true
render opt-nodiffuse lamp-options.yaml $W $H --set $L.use_diffuse=false
render opt-nospecular lamp-options.yaml $W $H --set $L.use_specular=false
render opt-layer lamp-options.yaml $W $H --set $L.use_own_layer=true
sheet negative 2 opt-plain "Lamp" opt-negative "Lamp with Negative"
sheet no-diffuse 2 opt-plain "Lamp" opt-nodiffuse "Lamp with No Diffuse"
sheet no-specular 2 opt-plain "Lamp" opt-nospecular "Lamp with No Specular"
sheet layer 2 opt-plain "Lamp" opt-layer "Lamp with Layer (lights layer 2 only)"

du -ch "$out"/*.png | tail -n 1
