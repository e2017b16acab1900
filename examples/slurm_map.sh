#!/bin/bash
# A line-sail map split over a Slurm job array: each array task runs the cells whose index
# mod N is its own and writes one part file; a dependent job merges the parts into exactly
# the files a one-machine run writes.
#
#   sbatch examples/slurm_map.sh            # submits the array; it submits the merge itself
#
# Needs `linesail` on PATH on the compute nodes (cargo install --path . --locked) and a
# folder every node can write (OUT below). The array's size is the shard count: change
# --array and nothing else. `--shard auto` reads SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT
# and SLURM_ARRAY_TASK_MIN, so --array=1-16 works as well as --array=0-15.
#SBATCH --job-name=linesail-map
#SBATCH --array=0-15
#SBATCH --cpus-per-task=8
#SBATCH --time=00:30:00
#SBATCH --output=linesail-map-%A_%a.log
set -euo pipefail

OUT=${OUT:-$PWD/linesail-map}
CASE=${CASE:-f111}
X=${X:-flight.aoa_deg=0:40:81}
Y=${Y:-pilot.cds_scale=0.25:4:61}
mkdir -p "$OUT"

# Each task uses its own cores (rayon reads the allocation through the CPU count).
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
linesail map "$CASE" --x "$X" --y "$Y" --shard auto --part "$OUT/part_${SLURM_ARRAY_TASK_ID}.json"

# The last task to start submits the merge, to run once every task of the array is done.
if [ "${SLURM_ARRAY_TASK_ID}" = "${SLURM_ARRAY_TASK_MAX:-15}" ]; then
  sbatch --dependency=afterok:"${SLURM_ARRAY_JOB_ID}" --job-name=linesail-merge \
    --output=linesail-merge-%j.log --wrap \
    "linesail merge $OUT/part_*.json --out $OUT/map.png && linesail merge $OUT/part_*.json --out $OUT/map.csv && linesail merge $OUT/part_*.json --out $OUT/map.json"
fi
