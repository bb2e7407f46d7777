#!/usr/bin/env bash
# The Slurm recipe of docs/farm.md on a real single-node cluster: an array job
# of 4 tasks renders a clip into one folder; every frame must equal a
# one-process render byte for byte. Exit 77 (skipped) where Slurm is missing.
#   slurm_farm_test.sh PAPILIO_BINARY SCRATCH_DIR
set -u
papilio=$1 dir=$2
here=$(cd "$(dirname "$0")" && pwd)
for tool in slurmctld slurmd munged sbatch sinfo; do
  command -v $tool >/dev/null || { echo "skipped: $tool is not installed (bash cmake/setup.sh test installs slurm-wlm and munge)"; exit 77; }
done
# slurmd 22.05 always sets up its cgroup plugin; a chroot has no cgroup filesystem.
if ! awk '$2 == "/sys/fs/cgroup" {found = 1} END {exit !found}' /proc/mounts; then
  echo "skipped: no cgroup filesystem at /sys/fs/cgroup, which slurmd needs (a chroot lacks it)"
  exit 77
fi
source "$here/slurm_cluster.sh"
rm -rf "$dir" && mkdir -p "$dir"
trap 'slurm_stop "$dir/cluster"' EXIT
slurm_start "$dir/cluster" || exit 1

args="--size 96x54 --set simulation.duration_s=2"  # 121 frames, 0-120
# shellcheck disable=SC2086
"$papilio" render --quiet $args --output "$dir/reference/f_####.png" || exit 1
# -c 1: two tasks at once on this 2-core node.
sbatch --wait --array=0-3 -c 1 --output="$dir/task_%a.log" \
  --export=ALL,PAPILIO="$papilio",OUTPUT="$dir/farm/f_####.png",CHUNK=31,LAST_FRAME=120,PAPILIO_ARGS="$args" \
  "$here/../../docs/farm/render_array.sbatch" || {
  echo "FAIL: the array job failed"; cat "$dir"/task_*.log; tail -n 20 "$dir"/cluster/log/*.log; exit 1; }

frames=$(ls "$dir/farm" | wc -l)
if [[ $frames -ne 121 ]]; then echo "FAIL: $frames frames, expected 121"; exit 1; fi
if ! diff -r "$dir/reference" "$dir/farm" >/dev/null; then echo "FAIL: the array job's frames differ from one process's"; exit 1; fi
echo "slurm array job: 4 tasks, 121 frames, byte-identical to one process"

# The two-step job of docs/farm.md: one task writes the flight cache, the
# array waits for it (afterok) and reads it; the frames are the same bytes.
scene_args="--set render.width_px=96 --set render.height_px=54 --set simulation.duration_s=2"
cache_job=$(sbatch --parsable -c 1 --output="$dir/cache.log" \
  --export=ALL,PAPILIO="$papilio",CACHE="$dir/flight.papilio-cache",PAPILIO_ARGS="$scene_args" \
  "$here/../../docs/farm/flight_cache.sbatch") || exit 1
sbatch --wait --dependency=afterok:"$cache_job" --array=0-3 -c 1 --output="$dir/cached_%a.log" \
  --export=ALL,PAPILIO="$papilio",OUTPUT="$dir/cached/f_####.png",CHUNK=31,LAST_FRAME=120,CACHE="$dir/flight.papilio-cache",PAPILIO_ARGS="$scene_args" \
  "$here/../../docs/farm/render_array.sbatch" || {
  echo "FAIL: the cached array job failed"; cat "$dir"/cache.log "$dir"/cached_*.log; exit 1; }
if [[ ! -s "$dir/flight.papilio-cache" ]]; then echo "FAIL: no flight cache"; exit 1; fi
if ! diff -r "$dir/reference" "$dir/cached" >/dev/null; then echo "FAIL: the cached array's frames differ from one process's"; exit 1; fi
echo "slurm cache then array (afterok): 121 frames, byte-identical to one process"

# scancel sends SIGTERM: the running tasks stop between sub-frames and leave
# only whole frames, no temporary file and no placeholder.
job=$(sbatch --parsable --array=0-1 -c 1 --output="$dir/cancel_%a.log" \
  --export=ALL,PAPILIO="$papilio",OUTPUT="$dir/cancel/f_####.png",CHUNK=600,LAST_FRAME=1200,PAPILIO_ARGS="--motion-blur 64 --placeholders" \
  "$here/../../docs/farm/render_array.sbatch") || exit 1
for _ in $(seq 1 600); do  # until both tasks render: each has claimed its first frame (60 s at most)
  [[ -e "$dir/cancel/f_0000.png" && -e "$dir/cancel/f_0600.png" ]] && break
  sleep 0.1
done
scancel "$job"
for _ in $(seq 1 100); do  # gone within 10 s (SIGKILL would follow only after KillWait, 30 s)
  [[ -z "$(squeue -h -j "$job")" ]] && break
  sleep 0.1
done
if [[ -n "$(squeue -h -j "$job")" ]]; then echo "FAIL: the cancelled job did not stop"; exit 1; fi
left=$(find "$dir/cancel" -name '.*' -o -name '*.png' -size 0 2>/dev/null)
if [[ -n "$left" ]]; then echo "FAIL: a cancelled task left: $left"; exit 1; fi
if [[ $(grep -l "interrupted by SIGTERM" "$dir"/cancel_*.log | wc -l) -ne 2 ]]; then
  echo "FAIL: the tasks did not report the stop"; cat "$dir"/cancel_*.log; exit 1
fi
echo "scancel: both tasks stopped on SIGTERM, nothing left behind"
echo "3 passed, 0 failed"
