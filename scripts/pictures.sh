#!/usr/bin/env bash
# Redraws the pictures the docs show from the command line (assets/*.png and the GIF; the
# app's screenshots, assets/app*.png and web.png, are taken from the running app). Run after
# a change that moves the figures; look at each picture before committing it. Needs a
# graphics adapter (Mesa's lavapipe will do). About a minute on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
linesail=${LINESAIL:-target/release/linesail}
size=(--size 1600x900)
"$linesail" render f111 --every 0.025 "${size[@]}" --out assets/f111_overlay.png
line_stretch=$("$linesail" run f111 --json | sed -n 's/^  "line_stretch_s": \([0-9.]*\),*$/\1/p')
"$linesail" render f111 --time 0.12 --time "$line_stretch" "${size[@]}" --out assets/f111_sail.png
"$linesail" render f111 --set bag.model=point --every 0.025 "${size[@]}" --out assets/f111_point_overlay.png
"$linesail" render f111_paper --every 0.05 "${size[@]}" --out assets/f111_paper_overlay.png
"$linesail" render f111_pilot_x4 --every 0.025 "${size[@]}" --out assets/f111_pilot_x4_overlay.png
"$linesail" map f111 --x flight.aoa_deg=0:40:21 --y pilot.cds_scale=0.25:8:32 \
  --mark "20,1,the paper's F-111 run (pilot x1)" --mark "20,4,the paper's pilot x4 run" \
  --size 1400x900 --png assets/f111_map.png > /dev/null
"$linesail" size f111 --vary pilot.cds_scale=0.25:8 --smallest --over flight.aoa_deg=0:30:7 \
  --over flight.mach=1.0:1.4:3 --require no_sail --size 1400x800 --png assets/f111_size.png > /dev/null
"$linesail" render ground --data tests/data/ground_test.csv --every 0.04 --size 1400x500 \
  --view-box=-32,-4,8,4 --out assets/ground_data.png
"$linesail" render f111 --animation assets/f111_deployment.gif --size 800x450 --fps 250
# The report guide's picture: the first A4 page of the F-111 report as Chromium lays it out
# for print (needs tests/web's packages: npm ci there).
report=$(mktemp -d)
"$linesail" report f111 --out "$report/f111.html" 2>/dev/null
node tests/web/report_print.mjs "$report/f111.html" assets/report_first_page.png > /dev/null
rm -rf "$report"
