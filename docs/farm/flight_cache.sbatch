#!/bin/bash
# papilio on Slurm, step one of two: plan and fly the clip's cast once into a
# flight cache, which the render array then reads (docs/farm.md "A flight
# cache"), so no task plans or flies again.
#
#   cache=$(sbatch --parsable --export=ALL,CACHE=/shared/shot/flight.papilio-cache docs/farm/flight_cache.sbatch)
#   sbatch --dependency=afterok:$cache --array=0-12 \
#     --export=ALL,CACHE=/shared/shot/flight.papilio-cache,OUTPUT=/shared/shot/frame_####.png \
#     docs/farm/render_array.sbatch
#
# Settings come from the environment (sbatch passes it on):
#   CACHE         where the cache goes, on a folder every node sees (required)
#   PAPILIO       the papilio binary (default: papilio on PATH)
#   PAPILIO_ARGS  the scene's options (--scene F, --set K=V): the render
#                 array's must name the same scene and settings
#SBATCH --job-name=papilio-flight-cache
#SBATCH --cpus-per-task=2
set -euo pipefail
: "${CACHE:?set CACHE to a file such as /shared/shot/flight.papilio-cache}"
# shellcheck disable=SC2086  # PAPILIO_ARGS is a list of options
exec "${PAPILIO:-papilio}" simulate --quiet --cache "$CACHE" ${PAPILIO_ARGS:-}
