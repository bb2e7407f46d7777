#!/usr/bin/env bash
# Remakes the figures of docs/reproduction.md as papilio draws them (gnuplot):
# the paper's Fig. 3 (wing forces against the tilt) and Fig. 4 (the flight seen
# from the side), into docs/figures/ (or the folder given second).
#   bash docs/figures/make_figures.sh [PAPILIO_BINARY] [OUT_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
papilio=${1:-"$here/../../build/papilio"}
out=${2:-"$here"}
[[ -x "$papilio" ]] || { echo "make_figures: no papilio binary at $papilio (build first)" >&2; exit 2; }
mkdir -p "$out"
"$papilio" analyze forces --vz 0,2,4 --plot "$out/fig3.png"
"$papilio" simulate --plot "$out/fig4.png" > /dev/null
echo "make_figures: wrote $(ls "$out"/fig*.png | wc -l) figures to $out"
