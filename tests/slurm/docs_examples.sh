#!/usr/bin/env bash
# Runs docs/commands.md's examples of a basin map on many machines as they are printed there (GNU
# parallel, a Slurm job array with its merge job, and the retry of one task), with a smaller grid,
# on a one-node Slurm cluster started here, and checks that each merged CSV and figure is the whole
# run's, byte for byte. Installs slurm-wlm, munge and parallel when they are missing (as root).
# The cluster's daemons run from WORK_DIR/cluster, without systemd, and are stopped at the end.
#   tests/slurm/docs_examples.sh SOURCE_DIR APFIELD WORK_DIR
set -euo pipefail
source_dir=$(realpath "$1")
apfield=$(realpath "$2")
work=$3
grid=48

missing=()
for package in slurm-wlm munge parallel; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed' ||
    missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

rm -rf "$work"
mkdir -p "$work/cluster/ctld" "$work/cluster/slurmd"
work=$(realpath "$work")
cluster=$work/cluster
daemons=()
stop_cluster() {
  for pid in "${daemons[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
}
trap stop_cluster EXIT
fail() {
  echo "FAILED: $*" >&2
  for log in "$cluster"/*.log; do echo "--- $log" >&2; tail -20 "$log" >&2; done
  exit 1
}

# munge: a key of our own and a socket under the work folder, so that the machine's munge (if it
# runs one) is left alone.
dd if=/dev/urandom of="$cluster/munge.key" bs=1024 count=1 status=none
chmod 400 "$cluster/munge.key"
munged --force --foreground --socket="$cluster/munge.socket" --key-file="$cluster/munge.key" \
  --pid-file="$cluster/munged.pid" --log-file="$cluster/munged.log" \
  --seed-file="$cluster/munged.seed" >"$cluster/munged.out.log" 2>&1 &
daemons+=($!)

node=$(hostname -s)
cat >"$cluster/slurm.conf" <<CONF
ClusterName=apfield
SlurmctldHost=$node
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$cluster/munge.socket
StateSaveLocation=$cluster/ctld
SlurmdSpoolDir=$cluster/slurmd
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/slurmctld.log
SlurmdLogFile=$cluster/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=$node CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$cluster/slurm.conf
for _ in $(seq 50); do [ -S "$cluster/munge.socket" ] && break; sleep 0.1; done
slurmctld -D -i >"$cluster/slurmctld.out.log" 2>&1 &
daemons+=($!)
slurmd -D >"$cluster/slurmd.out.log" 2>&1 &
daemons+=($!)
started=$SECONDS
until sinfo -h -o %T 2>/dev/null | grep -qx idle; do
  [ $((SECONDS - started)) -lt 60 ] || fail "the node did not come up in 60 s"
  sleep 0.5
done
echo "one-node cluster up in $((SECONDS - started)) s"

# The shell blocks of the section, in order, with the smaller grid.
blocks=$work/blocks
mkdir -p "$blocks"
awk -v dir="$blocks" -v grid="$grid" '
  /^## Running a basin map on many machines/ { section = 1; next }
  /^## / { section = 0 }
  section && /^```sh$/ { inside = 1; n++; next }
  section && inside && /^```$/ { inside = 0; next }
  section && inside { gsub(/--grid 2000/, "--grid " grid); print > (dir "/" n ".sh") }
' "$source_dir/docs/commands.md"
[ -f "$blocks/3.sh" ] || fail "docs/commands.md lost its parallel, job-array or retry example"

export PATH="$(dirname "$apfield"):$PATH"
scenario=figures/basin_two_discs_unicycle.yaml
in_checkout() {  # a folder that looks like the repository's root: figures/ and nothing else
  mkdir -p "$work/$1"
  ln -s "$source_dir/figures" "$work/$1/figures"
}
wait_for_jobs() {
  local since=$SECONDS
  while [ -n "$(squeue -h -o %i)" ]; do
    [ $((SECONDS - since)) -lt 300 ] || fail "jobs still queued after 300 s: $(squeue -h)"
    sleep 0.5
  done
}
same_as_whole() {
  cmp "$work/whole/map.csv" "$work/$1/map.csv" || fail "$1: the merged CSV differs"
  for figure in "$work"/whole/basin_two_discs_unicycle.*; do
    cmp "$figure" "$work/$1/map/$(basename "$figure")" || fail "$1: $(basename "$figure") differs"
  done
  echo "$1: the merged CSV and figure are the whole run's, byte for byte"
}

in_checkout whole
(cd "$work/whole" && apfield basin "$scenario" --grid "$grid" --quiet --csv map.csv --out .)

in_checkout parallel
(cd "$work/parallel" && bash -euo pipefail "$blocks/1.sh")
same_as_whole parallel

in_checkout slurm
(cd "$work/slurm" && bash -euo pipefail "$blocks/2.sh")
wait_for_jobs
[ "$(ls "$work"/slurm/shards/shard*.csv | wc -l)" -eq 16 ] || fail "not 16 shards"
same_as_whole slurm

# A lost task: its shard gone and the map with it, then the retry block.
rm -rf "$work/slurm/shards/shard7.csv" "$work/slurm/shards/shard7.csv.meta.json" "$work/slurm/map" "$work/slurm/map.csv"
(cd "$work/slurm" && apfield merge "$scenario" shards/shard*.csv --out map --csv map.csv \
  2>"$work/early_merge.err") && fail "merge took a set with shard 7 missing"
grep -q "shard 7 of 16 is missing" "$work/early_merge.err" || fail "$(cat "$work/early_merge.err")"
(cd "$work/slurm" && bash -euo pipefail "$blocks/3.sh")
wait_for_jobs
same_as_whole slurm

# What the docs promise of a failed task: the merge waiting on it is cancelled, not left pending.
failed_job=$(sbatch --parsable --output=/dev/null --wrap false)
waiting_job=$(sbatch --parsable --dependency=afterok:$failed_job --kill-on-invalid-dep=yes \
  --output=/dev/null --wrap true)
wait_for_jobs
state=$(scontrol show job "$waiting_job" | grep -o 'JobState=[A-Z_]*')
[ "$state" = JobState=CANCELLED ] || fail "the job waiting on a failed one ended as $state"
echo "a merge waiting on a failed task was cancelled"
