#!/usr/bin/env bash
# Redraws the tutorial's pictures (docs/tutorial/*.svg) from its decks (examples/tutorial) with
# `csmp run --plot`. Usage: docs/tutorial/make_pictures.sh [CSMP]   (default: build/csmp)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
csmp=${1:-$here/build/csmp}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# draw DECK RUN=PICTURE...: runs examples/tutorial/DECK.csmp and keeps runN_plot1.svg of each run
draw() {
    local deck=$1
    shift
    (cd "$tmp" && "$csmp" run "$here/examples/tutorial/$deck.csmp" --plot "$deck" >/dev/null)
    for pair in "$@"; do
        cp "$tmp/$deck/run${pair%%=*}_plot1.svg" "$here/docs/tutorial/${pair#*=}.svg"
    done
}
draw 01_decay 1=01_decay
draw 02_oscillator 1=02_oscillator_c02 2=02_oscillator_c05 3=02_oscillator_c10
draw 03_tank 1=03_tank
draw 04_sampled_pi 1=04_sampled_pi
draw 05_macro_filter 1=05_filter_fr05 2=05_filter_fr10 3=05_filter_fr20
