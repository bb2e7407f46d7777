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
echo "1 passed, 0 failed"
