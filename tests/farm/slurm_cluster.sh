# Sourced by the Slurm farm test: a single-node Slurm cluster (slurmctld,
# slurmd and its own munged) in a private folder, on ports of its own, so it
# touches nothing of the machine's. slurm_start DIR; slurm_stop DIR.
# Daemons are addressed as 127.0.0.1: a fresh machine (or a chroot) need not
# resolve its own host name.

slurm_start() {
  local dir=$1 host port
  host=$(hostname -s)
  port=$((20000 + $$ % 20000))
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  # munged insists on a private key file.
  head -c 1024 /dev/urandom >"$dir/munge.key"
  chmod 600 "$dir/munge.key"
  cat >"$dir/slurm.conf" <<CONF
ClusterName=papilio_test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=60 State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  munged --force --socket="$dir/munge.socket" --key-file="$dir/munge.key" \
    --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge.seed" || return 1
  slurmctld -f "$SLURM_CONF" || return 1
  slurmd -f "$SLURM_CONF" || return 1
  local i
  for i in $(seq 1 100); do  # up to 10 s for the node to come up
    if sinfo -h -o '%t' 2>/dev/null | grep -q idle; then return 0; fi
    sleep 0.1
  done
  echo "slurm_start: the node did not come up; the end of its logs:" >&2
  tail -n 15 "$dir"/log/*.log >&2
  return 1
}

slurm_stop() {
  local dir=$1 f
  scancel --quiet --user=root 2>/dev/null || true
  for f in slurmd slurmctld munged; do
    if [[ -f "$dir/$f.pid" ]]; then kill "$(cat "$dir/$f.pid")" 2>/dev/null || true; fi
  done
  for f in slurmd slurmctld munged; do  # wait until each has gone
    if [[ -f "$dir/$f.pid" ]]; then
      local pid
      pid=$(cat "$dir/$f.pid")
      for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
  done
}
