#!/usr/bin/env bash
# Remakes the README's gallery: one still of the default clip per camera (in
# the default meadow) and per environment (from the follow camera), and one
# of the garden set's scene, at 400x225, into docs/gallery/ (or the folder
# given second).
#   bash docs/gallery/make_gallery.sh [PAPILIO_BINARY] [OUT_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
papilio=${1:-"$here/../../build/papilio"}
out=${2:-"$here"}
[[ -x "$papilio" ]] || { echo "make_gallery: no papilio binary at $papilio (build first)" >&2; exit 2; }
mkdir -p "$out"
still() {  # name, frame, then scene overrides
  local name=$1 frame=$2
  shift 2
  "$papilio" render --quiet --size 400x225 --frames "$frame" "$@" --output "$out/$name.png"
}
still follow 300 --camera follow
still side 300 --camera side
still fixed_hold 612 --camera fixed --set camera.hold_screen_fraction=0.3
still static 612 --camera static
still orbit 240 --camera orbit --set camera.orbit_elevation_deg=-10
still studio 300 --camera follow --set environment.style=studio
still checker 300 --camera follow --set environment.style=checker
still garden 60 --camera follow --scene "$here/../scenes/garden.toml"
echo "make_gallery: wrote $(ls "$out"/*.png | wc -l) stills to $out"
