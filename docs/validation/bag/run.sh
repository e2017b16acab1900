#!/usr/bin/env bash
# Reruns the bag-as-a-body study of docs/validation/bag.md: every option of the body bag
# alone and the physically argued combination, at 1x, 2x and 4x nodes (the step following
# the segments), on F-111 at 0, 10, 20 and 30 deg, f111_pilot_x4, mach124 and ground, as
# JSON in this folder; the F-111 loads to 8x, the step refined alone, the velocity
# material leaves with, and the rounding probe. About 3 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")"
linesail=${LINESAIL:-../../../target/release/linesail}
# Inputs from their sources (docs/model/bag.md): the bag's crossflow load (a cylinder's,
# Allen and Perkins, with MODEL.md's cylinder table); lip friction mu 0.2 to 0.5 (textile on
# textile, nylon on nylon about 0.4); the pilot's filling time n D0 / V with Knacke's
# ribbon constant n = 8 to 14, D0 = 5 ft and V = 1404 ft/s (Mach 1.28 at 5000 ft): 0.028 to
# 0.050 s, 0.039 s at n = 11; packing density 20 to 40 lb/ft^3; a bridle of 5 forebody
# diameters (7.5 ft) beside the 15 ft default. A line restraint of 100 and 300 lb is the
# hypothesis under test, with no source (the paper found none in the ground test).
combined=(--set bag.model=body --set bag.crossflow=cylinder --set bag.lip_friction=0.4
  --set pilot.fill_time_s=0.039)
study() { # name case [--set ...]
  local name=$1; shift
  local common=(--set loads.filter_hz=200 --levels 3 --json)
  "$linesail" converge "$@" --set bag.model=point "${common[@]}" --compare bag.model=body \
    --compare pilot.fill_time_s=0.028 --compare pilot.fill_time_s=0.05 > "${name}_options.json"
  "$linesail" converge "$@" --set bag.model=body "${common[@]}" \
    --compare bag.crossflow=cylinder --compare bag.lip_friction=0.2 --compare bag.lip_friction=0.5 \
    --compare lines.bag_friction_lb=100 --compare lines.bag_friction_lb=300 \
    --compare pilot.after_canopy_stretch=released --compare pilot.bridle_length_ft=7.5 \
    --compare bag.packing_density_lb_ft3=20 --compare bag.packing_density_lb_ft3=40 \
    --compare pilot.fill_time_s=0.028 --compare pilot.fill_time_s=0.05 > "${name}_body.json"
  "$linesail" converge "$@" "${combined[@]}" "${common[@]}" \
    --compare bag.lip_friction=0.2 --compare bag.lip_friction=0.5 \
    --compare lines.bag_friction_lb=100 --compare lines.bag_friction_lb=300 \
    > "${name}_combined.json"
}
study f111_aoa00 f111 --set flight.aoa_deg=0
study f111_aoa10 f111 --set flight.aoa_deg=10
study f111_aoa20 f111 --set flight.aoa_deg=20
study f111_aoa30 f111 --set flight.aoa_deg=30
study f111_pilot_x4 f111_pilot_x4
study mach124 mach124
study ground ground
# What speeds the body's payout at 20 deg: a bag of no packed length (its empty 0.625 ft
# throughout, a diagnostic, not an input), and with it a short bridle and a light pilot.
"$linesail" converge f111 --set bag.model=body --set loads.filter_hz=200 --levels 3 \
  --compare bag.packing_density_lb_ft3=1000000 --json > f111_aoa20_diagnostic.json
"$linesail" converge f111 --set bag.model=body --set bag.packing_density_lb_ft3=1000000 \
  --set loads.filter_hz=200 --levels 3 --compare pilot.bridle_length_ft=1 \
  --compare pilot.weight_lb=0.5 --json > f111_aoa20_no_length.json
# The loads with the body bag to 8x nodes, and the step refined alone: against the point
# bag, and the body's crossflow load alone.
for refine in both time; do
  "$linesail" converge f111 --set bag.model=point --set loads.filter_hz=200 --levels 4 \
    --refine $refine --compare bag.model=body --json > "f111_loads_$refine.json"
  "$linesail" converge f111 --set bag.model=body --set loads.filter_hz=200 --levels 4 \
    --refine $refine --compare bag.crossflow=cylinder --json > "f111_crossflow_loads_$refine.json"
  "$linesail" converge f111 "${combined[@]}" --set loads.filter_hz=200 --levels 4 \
    --refine $refine --compare lines.bag_friction_lb=300 --json > "f111_combined_loads_$refine.json"
done
# The velocity packed material leaves the body with (docs/model/bag.md, "The step, in
# order"): the centre's (the default) against the mouth's, in the nodes and in the step.
for refine in both time; do
  "$linesail" converge f111 --set bag.model=body --set loads.filter_hz=200 --levels 3 \
    --refine $refine --compare bag.exit_velocity=mouth --json > "f111_exit_velocity_$refine.json"
done
# The rounding probe of the body bag and of the argued combination at 20 deg: the spread
# one ulp gives.
"$linesail" montecarlo f111 --set bag.model=body --set loads.filter_hz=200 \
  --spread ../../../cases/rounding_probe.ron --n 64 --seed 1 --csv f111_body_probe.csv > /dev/null
"$linesail" montecarlo f111 "${combined[@]}" --set loads.filter_hz=200 \
  --spread ../../../cases/rounding_probe.ron --n 64 --seed 1 --csv f111_combined_probe.csv > /dev/null
# The step probe: the same runs with the step moved by up to 10 % of itself (step_probe.ron),
# at the default step and at an eighth of it, for the point bag, the body and the body with
# its crossflow load. A figure whose distribution holds from dt0 to dt0/8 is converged in
# the step even where a single run is chaotic.
for variant in point body crossflow; do
  case $variant in
    point) sets=(--set bag.model=point) ;;
    body) sets=(--set bag.model=body) ;;
    crossflow) sets=(--set bag.model=body --set bag.crossflow=cylinder) ;;
  esac
  for courant in 0.25 0.03125; do
    "$linesail" montecarlo f111 "${sets[@]}" --set loads.filter_hz=200 --set solver.courant=$courant \
      --spread step_probe.ron --n 65 --seed 1 --csv "f111_${variant}_step_probe_$courant.csv" > /dev/null
  done
done
# The body bag's loads in the nodes judged by distributions: the rounding probe at 4x and 8x
# (25 samples each, so the median is a sample).
for k in 4 8; do
  "$linesail" montecarlo f111 --set bag.model=body --set loads.filter_hz=200 \
    --set lines.nodes=$((30 * k)) --set canopy.nodes=$((20 * k)) \
    --spread ../../../cases/rounding_probe.ron --n 25 --seed 1 --csv "f111_body_probe_${k}x.csv" > /dev/null
done
