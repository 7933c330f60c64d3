#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, from Debian's slurm-wlm and munge, to run and test
# `poise batch --scheduler slurm` without a farm. Run as root (the daemons run as root, munged
# as the munge user). Everything (munge key and socket, slurm.conf, state, spool, logs, pids)
# lives in one folder, $POISE_SLURM_DIR (default /tmp/poise-slurm), so it never touches
# /etc/slurm or the system's munged.
#
#   tools/slurm/local-cluster.sh start    # idempotent; fails with the daemon's log lines
#   eval "$(tools/slurm/local-cluster.sh env)"   # SLURM_CONF for sbatch, squeue, poise
#   tools/slurm/local-cluster.sh status   # exit 0 when up
#   tools/slurm/local-cluster.sh stop     # idempotent; nothing left running, folder removed
#
# POISE_SLURM_PORT (default 6817) is the controller's port, slurmd gets the next one.
set -euo pipefail

dir="${POISE_SLURM_DIR:-/tmp/poise-slurm}"
port="${POISE_SLURM_PORT:-6817}"
host="$(hostname -s)"
conf="$dir/slurm.conf"
munge_dir="$dir/munge"

say() { echo "local-cluster: $*" >&2; }

pid_of() {  # the live pid in a pid file, or nothing
  local f="$1" pid
  [ -s "$f" ] || return 1
  pid="$(cat "$f")"
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && echo "$pid"
}

daemons=(munged slurmctld slurmd)
pid_file() {
  case "$1" in
    munged) echo "$munge_dir/munged.pid" ;;
    *) echo "$dir/run/$1.pid" ;;
  esac
}

running() { pid_of "$(pid_file "$1")" >/dev/null; }

node_up() {  # the node answers and is usable (idle, mixed or allocated)
  SLURM_CONF="$conf" sinfo -h -n "$host" -o '%t' 2>/dev/null | grep -Eq '^(idle|mix|alloc)'
}

print_env() { echo "export SLURM_CONF=$conf"; }

usage() {
  say "running; use it with:"
  echo "  eval \"\$($0 env)\"   # or: export SLURM_CONF=$conf" >&2
  echo "  sinfo; poise batch IN_DIR -o OUT_DIR --scheduler slurm" >&2
  echo "  $0 stop" >&2
}

write_config() {
  mkdir -p "$dir"/{state,spool,run,log} "$munge_dir"
  chmod 0755 "$dir"
  if ! getent passwd munge >/dev/null; then
    say "no munge user: install Debian's munge (tools/setup.sh)"
    exit 1
  fi
  # A key of our own: the cluster needs one shared by its nodes, here only this one.
  if [ ! -s "$munge_dir/munge.key" ]; then
    dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 status=none
  fi
  chown -R munge:munge "$munge_dir"
  chmod 0755 "$munge_dir"
  chmod 0400 "$munge_dir/munge.key"
  cat >"$conf" <<CONF
# Written by tools/slurm/local-cluster.sh: one node, this host, controller and compute.
ClusterName=poise-local
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_dir/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
# Finished jobs stay visible to scontrol for a while: poise reads why a task ended.
MinJobAge=600
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
}

fail_with_log() {  # $1: daemon, $2: its log
  say "$1 did not start; its log ($2):"
  tail -n 20 "$2" >&2 2>/dev/null || say "(no log written)"
  local other
  for other in "$dir/log/slurmctld.log" "$dir/log/slurmd.log" "$munge_dir/munged.log"; do
    [ "$other" != "$2" ] && [ -s "$other" ] && grep -qiE "error|fatal" "$other" &&
      { say "errors in $other:"; grep -iE "error|fatal" "$other" | tail -n 5 >&2; }
  done
  stop_all
  exit 1
}

start_daemon() {
  local name="$1" log
  running "$name" && return 0
  case "$name" in
    munged)
      log="$munge_dir/munged.log"
      su -s /bin/sh munge -c "/usr/sbin/munged --socket=$munge_dir/munge.socket --key-file=$munge_dir/munge.key \
        --pid-file=$munge_dir/munged.pid --log-file=$log --seed-file=$munge_dir/munged.seed" \
        2>>"$dir/log/munged.stderr" || { cat "$dir/log/munged.stderr" >&2; fail_with_log munged "$log"; }
      ;;
    slurmctld)
      log="$dir/log/slurmctld.log"
      SLURM_CONF="$conf" /usr/sbin/slurmctld -f "$conf" 2>>"$log" || fail_with_log slurmctld "$log"
      ;;
    slurmd)
      log="$dir/log/slurmd.log"
      SLURM_CONF="$conf" /usr/sbin/slurmd -f "$conf" 2>>"$log" || fail_with_log slurmd "$log"
      ;;
  esac
  # Each daemon forks: wait for its pid file and a live process.
  for _ in $(seq 1 50); do
    running "$name" && return 0
    sleep 0.2
  done
  fail_with_log "$name" "$log"
}

stop_all() {
  local name pid
  for name in slurmd slurmctld munged; do
    pid="$(pid_of "$(pid_file "$name")" || true)"
    [ -n "$pid" ] || continue
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null || true
  done
}

case "${1:-}" in
  start)
    for b in /usr/sbin/slurmctld /usr/sbin/slurmd /usr/sbin/munged /usr/bin/sinfo; do
      [ -x "$b" ] || { say "$b missing: install slurm-wlm and munge (tools/setup.sh)"; exit 1; }
    done
    [ "$(id -u)" -eq 0 ] || { say "run as root (the daemons run as root)"; exit 1; }
    if running munged && running slurmctld && running slurmd && node_up; then
      usage
      exit 0
    fi
    if ! running slurmctld; then  # a fresh controller: no jobs left from an earlier cluster
      stop_all
      rm -rf "$dir/state" "$dir/spool"
      write_config
    fi
    for d in "${daemons[@]}"; do start_daemon "$d"; done
    for _ in $(seq 1 100); do
      node_up && { usage; exit 0; }
      sleep 0.3
    done
    say "the node $host did not come up in sinfo: $(SLURM_CONF="$conf" sinfo -N 2>&1 | tr '\n' ' ')"
    fail_with_log slurmd "$dir/log/slurmd.log"
    ;;
  stop)
    stop_all
    rm -rf "$dir"
    ;;
  status)
    code=0
    for d in "${daemons[@]}"; do
      if running "$d"; then echo "$d: running (pid $(pid_of "$(pid_file "$d")"))"; else echo "$d: stopped"; code=1; fi
    done
    if [ $code -eq 0 ]; then SLURM_CONF="$conf" sinfo; fi
    exit $code
    ;;
  env)
    print_env
    ;;
  *)
    echo "usage: $0 start|stop|status|env" >&2
    exit 2
    ;;
esac
