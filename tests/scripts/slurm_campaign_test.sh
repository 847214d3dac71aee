#!/usr/bin/env bash
# Tests scripts/slurm_campaign.sh. Usage: slurm_campaign_test.sh SERVOWALK_BINARY SOURCE_DIR
#   (a) bad arguments: exit 2, one line on stderr naming the argument;
#   (b) on a one-machine Slurm (munged, slurmctld and slurmd started here with their own key,
#       socket, ports and state in a scratch directory, stopped at the end): data/
#       slurm_campaign.yaml's 4 runs as 2 shards. The shard holding the failing run ends FAILED,
#       the merge runs all the same, its summary.json counts 4 runs, 3 successes, and its
#       table.csv equals a local run's but for the wall-clock columns (wall_time_s,
#       realtime_factor).
set -euo pipefail
servowalk=$1
script="$2/scripts/slurm_campaign.sh"
campaign="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/data/slurm_campaign.yaml"
# The daemons are in /usr/sbin; the caller's Slurm settings would point sbatch elsewhere.
export PATH="$PATH:/usr/sbin:/sbin"
unset "${!SBATCH_@}" "${!SLURM_@}"
tmp=$(mktemp -d)
daemons=()    # pids of the daemons started here, in start order
submitted=()  # ids of the jobs submitted here

fail() {
  echo "slurm_campaign_test: FAIL: $*" >&2
  exit 1
}

# Polls COMMAND... every 0.2 s; false if it has not succeeded within SECONDS.
wait_until() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.2
  done
}

stop() {
  local status=$? i pid
  if ((${#submitted[@]} > 0)); then
    scancel "${submitted[@]}" 2>/dev/null || true
    wait_until 10 no_jobs_left || true
  fi
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
    pid=${daemons[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    wait_until 10 gone "$pid" || kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  rm -rf "$tmp"
  exit "$status"
}
trap stop EXIT
gone() { ! kill -0 "$1" 2>/dev/null; }
no_jobs_left() { [[ -z $(squeue -h -j "$(IFS=,; echo "${submitted[*]}")" 2>/dev/null) ]]; }

# Fails unless the script, run as COMMAND..., exits 2 with one line on stderr containing TEXT.
expect_bad_arguments() {
  local text=$1 status=0
  shift
  "$@" >/dev/null 2>"$tmp/stderr" || status=$?
  [[ $status == 2 ]] || fail "exit status $status for '${*:2}', expected 2"
  [[ $(wc -l <"$tmp/stderr") == 1 ]] \
    || fail "'${*:2}': expected one line on stderr, got: $(cat "$tmp/stderr")"
  grep -qF -- "$text" "$tmp/stderr" \
    || fail "'${*:2}': stderr does not name $text: $(cat "$tmp/stderr")"
}

# (a) bad arguments, checked before anything is submitted
export SERVOWALK=$servowalk
expect_bad_arguments CAMPAIGN.yaml bash "$script"
expect_bad_arguments CAMPAIGN.yaml bash "$script" "$campaign"
expect_bad_arguments "N:" bash "$script" "$campaign" 0
expect_bad_arguments "N:" bash "$script" "$campaign" two
expect_bad_arguments "$tmp/missing.yaml" bash "$script" "$tmp/missing.yaml" 2
expect_bad_arguments "--jobs" bash "$script" "$campaign" 2 --jobs 0
expect_bad_arguments "--out" bash "$script" "$campaign" 2 --out
expect_bad_arguments "--bogus" bash "$script" "$campaign" 2 --bogus
expect_bad_arguments SERVOWALK env SERVOWALK="$tmp/none" bash "$script" "$campaign" 2
expect_bad_arguments sbatch env PATH=/nonexistent /bin/bash "$script" "$campaign" 2

# (b) a one-machine Slurm
missing=()
for command in munged slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  path=$(command -v "$command") && [[ -x $path ]] || missing+=("$command")
done
((${#missing[@]} == 0)) \
  || fail "${missing[*]} not installed (scripts/setup.sh installs slurm-wlm and munge)"

dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" \
  >"$tmp/munged.out" 2>&1 &
daemons+=($!)
wait_until 10 test -S "$tmp/munge.socket" \
  || fail "munged did not start: $(cat "$tmp/munged.out" "$tmp/munged.log" 2>/dev/null)"

# Two free ports, so that a Slurm already running on this machine is left alone.
ports=$(/usr/bin/python3 -c '
import socket
sockets = [socket.socket() for _ in range(2)]
for s in sockets:
    s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in sockets))') || fail "no free port on 127.0.0.1"
read -r controller_port node_port <<<"$ports"
hardware=$(slurmd -C) || fail "slurmd -C: $hardware"
hardware=${hardware%%$'\n'*}  # "NodeName=<host> CPUs=... RealMemory=...", as slurmd sees it
node=${hardware#NodeName=}
node=${node%% *}
mkdir "$tmp/state" "$tmp/spool"
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=servowalk-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
$hardware NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
daemons+=($!)
node_idle() { [[ $(sinfo -h -n "$node" -o %T 2>/dev/null) == idle ]]; }
wait_until 60 node_idle \
  || fail "node $node not idle within 60 s (sinfo: $(sinfo -h -n "$node" -o %T 2>&1));" \
    "slurmctld: $(tail -n 5 "$tmp/slurmctld.log" "$tmp/slurmctld.out" 2>&1);" \
    "slurmd: $(tail -n 5 "$tmp/slurmd.log" "$tmp/slurmd.out" 2>&1)"

out=$tmp/slurm_campaign
bash "$script" "$campaign" 2 --out "$out" >"$tmp/submit.out"
line=$(cat "$tmp/submit.out")
pattern="^slurm_campaign: array ([0-9]+) \(2 shards\), merge ([0-9]+) -> $out/table.csv$"
[[ $line =~ $pattern ]] || fail "unexpected submission output: $line"
array=${BASH_REMATCH[1]}
merge=${BASH_REMATCH[2]}
submitted=("$array" "$merge")

# FIELD=value of a job in `scontrol -o show job` LINE.
field() { if [[ " $1 " =~ \ $2=([^ ]*)\  ]]; then echo "${BASH_REMATCH[1]}"; fi; }
merge_ended() {
  local job
  job=$(scontrol -o show job "$merge")
  [[ $(field "$job" Reason) != DependencyNeverSatisfied ]] \
    || fail "the merge will never run (DependencyNeverSatisfied): $job"
  [[ $(field "$job" JobState) =~ ^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY)$ ]]
}
wait_until 120 merge_ended || fail "the merge had not ended after 120 s: $(squeue 2>&1)"
job=$(scontrol -o show job "$merge")
[[ $(field "$job" JobState) == COMPLETED && $(field "$job" ExitCode) == 0:0 ]] \
  || fail "merge job: $job; its output: $(cat "$out/slurm/merge.out" 2>&1)"
# The run that fails is run 3, in shard 1 (runs k with k % 2 == 1).
tasks=0
while read -r job; do
  tasks=$((tasks + 1))
  task=$(field "$job" ArrayTaskId)
  state="$(field "$job" JobState) $(field "$job" ExitCode)"
  case $task in
    0) expected="COMPLETED 0:0" ;;
    1) expected="FAILED 1:0" ;;
    *) fail "unexpected array task $task: $job" ;;
  esac
  [[ $state == "$expected" ]] || fail "shard $task: $state, expected $expected;" \
    "its output: $(cat "$out/slurm/shard-$task.out" 2>&1)"
done < <(scontrol -o show job "$array")
[[ $tasks == 2 ]] || fail "job array $array: $tasks tasks, expected 2"
for file in shard-0.out shard-1.out merge.out; do
  [[ -s $out/slurm/$file ]] || fail "Slurm's output $out/slurm/$file missing or empty"
done

# The same campaign run here
status=0
"$servowalk" campaign "$campaign" --out "$tmp/local" --jobs 2 >"$tmp/local.out" || status=$?
[[ $status == 1 ]] \
  || fail "local campaign: exit status $status, expected 1: $(cat "$tmp/local.out")"
"$servowalk" campaign "$campaign" --out "$tmp/local" --merge >/dev/null

/usr/bin/python3 - "$out" "$tmp/local" <<'PY' || fail "the merge on Slurm is not the local run's"
import csv, json, sys
slurm, local = sys.argv[1], sys.argv[2]
WALL_CLOCK = ("wall_time_s", "realtime_factor")

def table(directory):
    with open(f"{directory}/table.csv", newline="") as f:
        rows = list(csv.reader(f))
    missing = [c for c in WALL_CLOCK if c not in rows[0]]
    if missing:
        sys.exit(f"{directory}/table.csv: no column {missing[0]}")
    kept = [i for i, c in enumerate(rows[0]) if c not in WALL_CLOCK]
    return [[row[i] for i in kept] for row in rows]

a, b = table(slurm), table(local)
if len(a) != 5:
    sys.exit(f"{slurm}/table.csv: {len(a) - 1} rows, expected 4")
for row_a, row_b in zip(a, b):
    if row_a != row_b:
        sys.exit(f"{slurm}/table.csv: {row_a}\n{local}/table.csv: {row_b}")
if len(a) != len(b):
    sys.exit(f"{len(a) - 1} rows from Slurm, {len(b) - 1} here")
summary = json.load(open(f"{slurm}/summary.json"))
expected = {"runs": 4, "shards": 2, "successes": 3, "failures": [3],
            "exit_codes": {"0": 3, "1": 1}}
got = {key: summary.get(key) for key in expected}
if got != expected:
    sys.exit(f"{slurm}/summary.json: {got}, expected {expected}")
PY
echo "slurm_campaign_test: OK"
