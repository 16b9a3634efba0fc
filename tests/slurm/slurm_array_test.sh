#!/bin/bash
# CI test: a single-node Slurm cluster (munge + slurmctld + slurmd from
# Debian's packages, no systemd; recipe of ../shared/docs/slurm-single-node.md)
# runs a 4-shard pocsynth enumeration as a job array plus an afterok merge;
# the merged catalogue's digest must equal the single-process run's. Then one
# task is made to fail and `pocsynth merge` must refuse, naming it.
# Usage: slurm_array_test.sh POCSYNTH_BINARY REPOSITORY_ROOT
# Exit 77 (skipped) when it cannot run here (not root, no apt-get).
set -euo pipefail
bin=$(readlink -f "$1")
repo=$(readlink -f "$2")
args="--legs 3 --max-joints 3"
shards=4

if [[ $(id -u) -ne 0 ]] || ! command -v apt-get >/dev/null; then
  echo "skipped: needs root and apt-get to start a Slurm cluster"
  exit 77
fi
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null ||
    { apt-get update >/dev/null && apt-get install -y --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null; }
fi

work=$(mktemp -d /tmp/pocsynth_slurm.XXXXXX)
chmod 0755 "$work"
started=()
cleanup() {
  for f in /run/slurmd.pid /run/slurmctld.pid /run/munge/munged.pid; do
    [[ -s $f ]] || continue
    p=$(cat "$f")
    kill "$p" 2>/dev/null || true
    for _ in $(seq 100); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    rm -f "$f"
  done
  rm -rf /var/spool/slurmctld /var/spool/slurmd /var/log/slurm "$work"
}
trap cleanup EXIT

# munge
[[ -s /etc/munge/munge.key ]] || { mungekey --create --force; chown munge:munge /etc/munge/munge.key; chmod 0400 /etc/munge/munge.key; }
install -d -o munge -g munge -m 0755 /run/munge
runuser -u munge -- /usr/sbin/munged
munge -n | unmunge >/dev/null

# slurm
host=$(hostname -s)
getent hosts "$host" >/dev/null || echo "127.0.0.1 $host" >>/etc/hosts
install -d -o slurm -g slurm /var/spool/slurmctld /var/log/slurm
install -d /var/spool/slurmd
cat >/etc/slurm/slurm.conf <<CONF
ClusterName=ci
SlurmctldHost=$host
SlurmUser=slurm
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0
DependencyParameters=kill_invalid_depend
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc=/var/log/slurm/jobcomp.log
MinJobAge=300
NodeName=$host CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
/usr/sbin/slurmctld
/usr/sbin/slurmd
for _ in $(seq 150); do sinfo -h -o %T | grep -qx idle && break; sleep 0.2; done
sinfo -h -o %T | grep -qx idle || { echo "FAIL: slurm node not idle"; cat /var/log/slurm/*.log; exit 1; }

wait_jobs() {
  for _ in $(seq 1200); do
    [[ -z $(squeue -h -j "$1" 2>/dev/null) ]] && return 0
    sleep 0.1
  done
  echo "FAIL: jobs $1 did not finish"; squeue; exit 1
}

# 1. The single-process reference.
"$bin" enumerate --db "$work/single.db" $args >/dev/null
reference=$("$bin" query --all --db "$work/single.db" --csv | sha256sum)

# 2. The array and the merge, through the deploy scripts.
export POCSYNTH="$bin"
read -r _ array _ merge < <("$repo/deploy/slurm/submit.sh" "$work/run" "$shards" "$args")
wait_jobs "$array,$merge"
state=$(scontrol show job "$merge" | grep -oE 'JobState=\S+' | head -1)
[[ $state == JobState=COMPLETED ]] || { echo "FAIL: merge job $state"; cat "$work"/run/*.out; exit 1; }
merged=$("$bin" query --all --db "$work/run/catalogue.db" --csv | sha256sum)
[[ $merged == "$reference" ]] || { echo "FAIL: merged digest $merged != $reference"; exit 1; }
for ((i = 0; i < shards; i++)); do
  rows=$("$bin" query --all --db "$work/run/shard_${i}_of_${shards}.db" --csv | tail -n +2 | wc -l)
  echo "shard $i/$shards: $rows rows"
done
echo "ok: merged digest equals the single-process run (${merged%% *})"

# 3. One task fails (its catalogue path is a directory): the merge job never
#    runs, and merging by hand refuses, naming that shard.
mkdir -p "$work/fail/shard_2_of_${shards}.db"
read -r _ array _ merge < <("$repo/deploy/slurm/submit.sh" "$work/fail" "$shards" "$args")
wait_jobs "$array,$merge"
failed=$(squeue -t all -h -j "$array" -o '%i %T' | grep -c FAILED || true)
((failed == 1)) || { echo "FAIL: expected one failed task"; squeue -t all -j "$array"; exit 1; }
[[ ! -e $work/fail/catalogue.db ]] || { echo "FAIL: merge ran after a failed task"; exit 1; }
shards_list=()
for ((i = 0; i < shards; i++)); do shards_list+=("$work/fail/shard_${i}_of_${shards}.db"); done
if message=$("$bin" merge "$work/fail/catalogue.db" "${shards_list[@]}" 2>&1); then
  echo "FAIL: merge accepted a failed shard"; exit 1
fi
[[ $message == *"shard_2_of_${shards}.db"* ]] || { echo "FAIL: merge message does not name the shard: $message"; exit 1; }
echo "ok: merge refuses: $message"
