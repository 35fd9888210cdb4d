#!/usr/bin/env bash
# The Slurm recipe of experiments/slurm/README.md run for real: a single-node Slurm
# (Debian's slurm-wlm, with munge) started on this machine for the test alone, the job
# array of replan-array.sbatch over a small experiment in 3 shards, and the dependent
# merge-and-report job; the merged runs.csv must hold the rows of an unsharded run of the
# same experiment (the CPU-seconds column aside, which differs between any two runs).
#
#   tests/slurm/slurm_test.sh [BUILD]   # BUILD: a built tree (default build/main)
#
# Runs as root only (it starts daemons; exits 77, "skipped", otherwise). Installs the
# packages when missing. Everything the daemons keep (key, state, spool, logs) lives in a
# scratch folder; they talk over the loopback only, on ports found free, and are stopped
# and the folder removed on exit, so a second run starts from nothing again.
set -euo pipefail

source_tree=$(cd "$(dirname "$0")/../.." && pwd)
step() { echo "slurm_test: $*"; }
fail() {
  echo "slurm_test: FAILED: $*" >&2
  exit 1
}

if ((EUID != 0)); then
  echo "slurm_test: SKIPPED: starting slurmctld, slurmd and munged takes root"
  exit 77
fi
build=$(cd "${1:-$source_tree/build/main}" && pwd)
replan=$build/experiments/replan
[[ -x $replan ]] || fail "$replan is not built: scripts/build.sh ${1:-build/main}"

# Not in scripts/install-deps.sh: daemons that one test needs have no place on every
# machine that builds replan.
packages=(slurm-wlm munge)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  step "installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/replan-slurm.XXXXXX")
daemons=()
stop_everything() {
  local status=$?
  if [[ -n ${SLURM_CONF:-} ]] && ((${#daemons[@]} > 0)); then
    # Steps run under slurmstepd, outside this script's process tree: cancel them first.
    scancel --user=root 2>/dev/null || true
    for _ in $(seq 50); do
      [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.1
    done
  fi
  for pid in "${daemons[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${daemons[@]}"; do wait "$pid" 2>/dev/null || true; done
  if ((status != 0)); then
    for log in "$scratch"/*.log "$scratch"/checkout/*.log "$scratch"/checkout/*.out; do
      [[ -f $log ]] && { echo "--- $log"; tail -n 20 "$log"; }
    done >&2
  fi
  cd /
  rm -rf "$scratch"
  exit "$status"
}
trap stop_everything EXIT
# Slurm settings of whatever job or shell runs the test would reach sbatch and the tasks.
unset "${!SLURM_@}" "${!SBATCH_@}" SHARDS OUT REPLAN

# Polls COMMAND every 0.2 s until it succeeds, for at most SECONDS.
wait_for() {
  local seconds=$1 what=$2
  shift 2
  local tries=$((seconds * 5))
  until "$@" >/dev/null 2>&1; do
    ((--tries > 0)) || fail "$what: not after ${seconds} s"
    sleep 0.2
  done
}
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

step "starting munged with a key of its own"
munge_dir=$scratch/munge
# munged wants the way to its socket open to every user, as clients run as any.
chmod 0711 "$scratch"
mkdir -m 0711 "$munge_dir"
mungekey --create --keyfile="$munge_dir/munge.key"
socket=$munge_dir/munge.socket
munged --foreground --socket="$socket" --key-file="$munge_dir/munge.key" \
  --pid-file="$munge_dir/munged.pid" --log-file="$scratch/munged.log" \
  --seed-file="$munge_dir/munged.seed" >"$scratch/munged.out" 2>&1 &
daemons+=($!)
credential_decodes() { munge --no-input --socket="$socket" | unmunge --socket="$socket"; }
wait_for 10 "munged answering on $socket" credential_decodes

ctld_port=6817
until port_free "$ctld_port" && port_free "$((ctld_port + 1))"; do
  ((ctld_port += 2))
  ((ctld_port < 7817)) || fail "no two free ports from 6817 on"
done
host=$(hostname -s)
cpus=$(nproc)
memory_mib=$(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo)
export SLURM_CONF=$scratch/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=replan-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
PlugStackConfig=$scratch/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MailProg=/bin/true
# A job whose dependency failed is cancelled instead of pending for ever.
DependencyParameters=kill_invalid_depend
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mib State=UNKNOWN
PartitionName=replan-test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
: >"$scratch/plugstack.conf"
mkdir -p "$scratch/state" "$scratch/spool"

step "starting slurmctld (port $ctld_port) and slurmd for node $host ($cpus CPUs, $memory_mib MiB)"
started=$SECONDS
slurmctld -D -c -f "$SLURM_CONF" >"$scratch/slurmctld.out" 2>&1 &
daemons+=($!)
wait_for 30 "slurmctld answering" scontrol ping
slurmd -D -N "$host" -f "$SLURM_CONF" >"$scratch/slurmd.out" 2>&1 &
daemons+=($!)
node_idle() { [[ $(sinfo -h -n "$host" -o %T) == idle ]]; }
wait_for 30 "node $host idle in sinfo" node_idle
step "node idle after $((SECONDS - started)) s: $(sinfo -h -o '%P %a %D %T %C')"

# The README's commands as they stand, from a checkout of symbolic links to this one with
# BUILD as its build/main: defaults, logs and results land in the scratch folder. The
# tasks ask for one CPU each, as this machine may have fewer than the script's default.
checkout=$scratch/checkout
mkdir -p "$checkout/build"
for part in experiments tests data; do ln -s "$source_tree/$part" "$checkout/$part"; done
ln -s "$build" "$checkout/build/main"
cd "$checkout"
experiment=tests/data/experiments/tiny.toml
started=$SECONDS
array=$(sbatch --parsable --cpus-per-task=1 --array=1-3 experiments/slurm/replan-array.sbatch "$experiment")
merge=$(sbatch --parsable --dependency=afterok:"$array" --wrap \
  "build/main/experiments/replan merge results/tiny results/tiny-shards/shard-* &&
   build/main/experiments/replan report results/tiny")
step "submitted the array $array (3 tasks) and the merge $merge"
queue_empty() {
  local jobs
  jobs=$(squeue -h -o %i) && [[ -z $jobs ]]
}
# One line a job: its id, array task, state and exit code.
job_states() {
  scontrol -o show job "$1" | awk '{ line = ""
    for (i = 1; i <= NF; ++i) if ($i ~ /^(JobId|ArrayTaskId|JobState|ExitCode)=/) line = line " " $i
    print line }'
}
wait_for 90 "the jobs finishing" queue_empty
array_states=$(job_states "$array")
merge_state=$(job_states "$merge")
printf '%s\n' "$array_states" "$merge_state"
[[ $(grep -c 'JobState=COMPLETED ExitCode=0:0' <<<"$array_states") == 3 ]] || fail "the array's tasks did not all complete"
[[ $merge_state == *'JobState=COMPLETED ExitCode=0:0' ]] || fail "the merge job did not complete"
step "array and merge done after $((SECONDS - started)) s"

for shard in 1 2 3; do
  [[ -f results/tiny-shards/shard-$shard-of-3/runs.csv ]] || fail "shard $shard of 3 wrote no runs.csv"
done
[[ -f results/tiny/summary.md ]] || fail "the merge job wrote no report"

step "the same experiment unsharded"
"$build/experiments/replan" experiment "$experiment" --out "$scratch/whole" >/dev/null 2>&1 ||
  fail "the unsharded experiment failed"

# A runs.csv without its planning_cpu_seconds and peak_rss_mib columns (they vary from
# machine to machine), header first, rows sorted.
without_machine_measures() {
  awk -F, -v OFS=, '
    NR == 1 { for (i = 1; i <= NF; ++i) { if ($i == "planning_cpu_seconds") cpu = i; if ($i == "peak_rss_mib") memory = i }
              if (!cpu || !memory) { print FILENAME ": no planning_cpu_seconds or peak_rss_mib column" > "/dev/stderr"; exit 1 } }
    { $cpu = ""; $memory = ""; print }' "$1" | {
    IFS= read -r header && echo "$header"
    LC_ALL=C sort
  }
}
without_machine_measures results/tiny/runs.csv >"$scratch/merged.rows"
without_machine_measures "$scratch/whole/runs.csv" >"$scratch/whole.rows"
runs=$(($(wc -l <"$scratch/whole.rows") - 1))
shard_runs=0
for shard in 1 2 3; do
  rows=$(($(wc -l <"results/tiny-shards/shard-$shard-of-3/runs.csv") - 1))
  ((rows > 0)) || fail "shard $shard of 3 holds no run"
  ((shard_runs += rows))
done
((runs > 0 && shard_runs == runs)) || fail "the shards hold $shard_runs runs, the unsharded run $runs"
diff -u "$scratch/whole.rows" "$scratch/merged.rows" >&2 ||
  fail "the merged runs.csv differs from the unsharded one (above: - unsharded, + merged)"
step "merged runs.csv of the 3 shards = the unsharded runs.csv: $runs runs (planning_cpu_seconds and peak_rss_mib aside)"

# The README's resubmission of one task: shard 2 loses all but its first run, as if its
# task had been killed, and a new one-task array told the number of shards completes it.
shard2=results/tiny-shards/shard-2-of-3/runs.csv
without_machine_measures "$shard2" >"$scratch/shard2.rows"
head -n 2 "$shard2" >"$shard2.kept" && mv "$shard2.kept" "$shard2"
started=$SECONDS
again=$(SHARDS=3 sbatch --parsable --cpus-per-task=1 --array=2 experiments/slurm/replan-array.sbatch "$experiment")
wait_for 60 "the resubmitted task finishing" queue_empty
again_state=$(job_states "$again")
echo "$again_state"
[[ $again_state == *'JobState=COMPLETED ExitCode=0:0' ]] || fail "the resubmitted task did not complete"
grep -q '1 already there' "replan-${again}_2.log" || fail "the resubmitted task did not resume: $(cat "replan-${again}_2.log")"
without_machine_measures "$shard2" >"$scratch/shard2-again.rows"
diff -u "$scratch/shard2.rows" "$scratch/shard2-again.rows" >&2 ||
  fail "the resumed shard 2 differs from its first run (above: - first, + resumed)"
step "SHARDS=3 --array=2 resumed shard 2 of 3 to its $(($(wc -l <"$scratch/shard2.rows") - 1)) runs after $((SECONDS - started)) s"
