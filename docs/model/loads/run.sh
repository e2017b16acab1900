#!/usr/bin/env bash
# Reruns the loads study of docs/model/loads.md: the F-111 cases at 1x..16x nodes, their loads raw
# and through the telemetry filter at 200 Hz and 1 kHz, and F-111 under the paper's discrete release, as JSON, text tables and charts in
# this folder. About 2 minutes on 2 cores. Needs a graphics adapter for the charts (Mesa's
# lavapipe will do).
set -euo pipefail
cd "$(dirname "$0")"
linesail=${LINESAIL:-../../../target/release/linesail}
# MODEL.md's point bag, on which this study was made; the body bag's loads (the default)
# are in docs/validation/bag.md.
point=(--set bag.model=point)
study() { # name case
  local name=$1 case=$2
  "$linesail" converge "$case" "${point[@]}" --levels 5 --set loads.filter_hz=200 \
    --compare loads.filter_hz=1000 --json > "$name.json"
  "$linesail" converge "$case" "${point[@]}" --levels 5 --set loads.filter_hz=200 \
    --compare loads.filter_hz=1000 --plot "$name.png" > "$name.txt"
}
study f111 f111
study f111_paper f111_paper
# The paper's discrete release against the continuous payout (the resolved default).
"$linesail" converge f111 "${point[@]}" --levels 5 --set bag.payout=discrete --set loads.filter_hz=200 \
  --json > f111_discrete.json
"$linesail" converge f111 "${point[@]}" --levels 5 --set bag.payout=discrete --set loads.filter_hz=200 \
  --plot f111_discrete.png > f111_discrete.txt
# Lone peaks (docs/model/loads.md, "Lone peaks"): the largest raw peak near the riser of the
# sailing F-111 (the body bag, the default) in the nodes and in the step, the point bag's,
# F-111 at 0 deg, which has none, and the sailing F-111 with the zigzag control on.
{
  for sets in "" "lines.nodes=60 canopy.nodes=40" "lines.nodes=120 canopy.nodes=80" \
    "solver.courant=0.125" "solver.courant=0.0625" "bag.model=point"; do
    # shellcheck disable=SC2086
    cargo run -q --release -p linesail-core --example lone_peaks -- f111 --near 15 $sets
  done
  cargo run -q --release -p linesail-core --example lone_peaks -- f111 flight.aoa_deg=0
  # Their cause, the chain's odd-even mode: the same runs with the zigzag control on
  # (docs/model/loads.md, "Their cause"), and the whole chain's tallest lone peak with it.
  for sets in "" "lines.nodes=60 canopy.nodes=40" "lines.nodes=120 canopy.nodes=80" \
    "solver.courant=0.125" "solver.courant=0.0625"; do
    # shellcheck disable=SC2086
    cargo run -q --release -p linesail-core --example lone_peaks -- f111 --near 15 \
      lines.zigzag_damping=0.3 $sets
  done
  cargo run -q --release -p linesail-core --example lone_peaks -- f111 lines.zigzag_damping=0.3
} > lone_peaks.txt

