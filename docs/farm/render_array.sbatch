#!/bin/bash
# papilio on Slurm: an array job whose task k renders frames k*CHUNK ..
# k*CHUNK + CHUNK - 1 of the clip into one shared folder.
#
#   sbatch --array=0-12 --export=ALL,OUTPUT=/shared/shot/frame_####.png docs/farm/render_array.sbatch
#
# Settings come from the environment (sbatch passes it on):
#   OUTPUT        a '#' pattern on a folder every node sees (required)
#   PAPILIO       the papilio binary (default: papilio on PATH)
#   CHUNK         frames per task (default 100); tasks = ceil(frames / CHUNK)
#   LAST_FRAME    the clip's last frame (default 1200: 20 s at 60 fps)
#   PAPILIO_ARGS  more render options (--scene F, --size WxH, ...)
#   CACHE         a flight cache from flight_cache.sbatch (optional): the
#                 tasks read the cast from it and neither plan nor fly
# --no-overwrite makes a requeued or rerun task resume: finished frames stay.
#SBATCH --job-name=papilio-render
#SBATCH --cpus-per-task=2
set -euo pipefail
: "${OUTPUT:?set OUTPUT to a frame pattern such as /shared/shot/frame_####.png}"
chunk=${CHUNK:-100}
last=${LAST_FRAME:-1200}
first=$((SLURM_ARRAY_TASK_ID * chunk))
if ((first > last)); then exit 0; fi
end=$((first + chunk - 1))
if ((end > last)); then end=$last; fi
cache=()
if [[ -n "${CACHE:-}" ]]; then cache=(--cache "$CACHE"); fi
# shellcheck disable=SC2086  # PAPILIO_ARGS is a list of options
exec "${PAPILIO:-papilio}" render --quiet --no-overwrite --frames "$first-$end" --output "$OUTPUT" \
  "${cache[@]}" ${PAPILIO_ARGS:-}
