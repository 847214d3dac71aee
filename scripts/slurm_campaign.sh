#!/usr/bin/env bash
# Submits a servowalk campaign to Slurm: its N shards as one job array, then the merge as a job
# that starts once every shard has ended, whatever its exit code (a shard exits 1 when a run
# failed a criterion, which is a result; the merge itself reports a shard that wrote no table).
# Usage: slurm_campaign.sh CAMPAIGN.yaml N [--out DIR] [--jobs J] [-- SBATCH_OPTION...]
#   --out DIR   the campaign's output directory, on a file system every node shares
#               (default: out/campaign_<campaign name>, as `servowalk campaign`'s)
#   --jobs J    runs at once in each shard, and the CPUs each array task asks for (default 1)
#   after --    options given to both sbatch calls (a partition, a time limit, an account)
# SERVOWALK names the binary (default: this repository's build/src/servowalk/app/servowalk).
# Prints "slurm_campaign: array <id> (N shards), merge <id> -> DIR/table.csv"; Slurm's output of
# shard i goes to DIR/slurm/shard-<i>.out, the merge's to DIR/slurm/merge.out. Bad arguments:
# one line on stderr, exit 2; a submission sbatch refused: exit 1. docs/scenario.md, Campaigns.
set -euo pipefail

usage="usage: slurm_campaign.sh CAMPAIGN.yaml N [--out DIR] [--jobs J] [-- SBATCH_OPTION...]"
bad_input() {
  echo "slurm_campaign: $*" >&2
  exit 2
}
absolute() { if [[ $1 == /* ]]; then printf '%s' "$1"; else printf '%s' "$PWD/$1"; fi; }
# Quotes a word for the job's /bin/sh.
quote() { printf "'%s'" "${1//\'/\'\\\'\'}"; }

here=${BASH_SOURCE[0]%/*}
[[ $here != "${BASH_SOURCE[0]}" ]] || here=.
root=$(cd "$here/.." && pwd)

positional=()
out=""
jobs=1
sbatch_options=()
while (($# > 0)); do
  case $1 in
    --out | --jobs)
      (($# >= 2)) || bad_input "$1: needs a value ($usage)"
      if [[ $1 == --out ]]; then out=$2; else jobs=$2; fi
      shift 2
      ;;
    --out=*) out=${1#--out=}; shift ;;
    --jobs=*) jobs=${1#--jobs=}; shift ;;
    --) shift; sbatch_options=("$@"); break ;;
    -h | --help) echo "$usage"; exit 0 ;;
    -[0-9]*) positional+=("$1"); shift ;;
    -?*) bad_input "$1: unknown option ($usage)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
((${#positional[@]} == 2)) || bad_input "expected CAMPAIGN.yaml and N ($usage)"
campaign=${positional[0]}
shards=${positional[1]}

[[ $shards =~ ^[1-9][0-9]{0,8}$ ]] || bad_input "N: must be a positive integer (got '$shards')"
if [[ ! $jobs =~ ^[1-9][0-9]{0,3}$ ]] || ((jobs > 4096)); then
  bad_input "--jobs: must be an integer within [1, 4096] (got '$jobs')"
fi
[[ -f $campaign && -r $campaign ]] || bad_input "$campaign: no such campaign file"
campaign=$(absolute "$campaign")
name=${campaign##*/}
stem=${name%.*}
[[ -n $stem ]] || stem=$name
[[ -n $out ]] || out=out/campaign_$stem
out=$(absolute "$out")
servowalk=$(absolute "${SERVOWALK:-$root/build/src/servowalk/app/servowalk}")
[[ -f $servowalk && -x $servowalk ]] \
  || bad_input "SERVOWALK: $servowalk is not an executable (build servowalk or set SERVOWALK)"
command -v sbatch >/dev/null || bad_input "sbatch: not on PATH (is this a Slurm login node?)"

# Earlier tables and summaries would let a merge take a stale shard, or leave an old table.csv
# in place of one the merge could not write.
mkdir -p "$out/slurm"
rm -f "$out"/table-*-of-*.csv "$out"/summary-*-of-*.json "$out/table.csv" "$out/summary.json"

command=("$(quote "$servowalk")" campaign "$(quote "$campaign")" --out "$(quote "$out")")
array=$(sbatch "${sbatch_options[@]}" --parsable --job-name="servowalk-$stem" \
  --array="0-$((shards - 1))" --cpus-per-task="$jobs" --chdir="$out" \
  --output="$out/slurm/shard-%a.out" \
  --wrap="exec ${command[*]} --shard \"\$SLURM_ARRAY_TASK_ID/$shards\" --jobs $jobs") || {
  echo "slurm_campaign: sbatch did not submit the shards of $campaign" >&2
  exit 1
}
array=${array%%;*}
merge=$(sbatch "${sbatch_options[@]}" --parsable --job-name="servowalk-$stem-merge" \
  --dependency="afterany:$array" --chdir="$out" --output="$out/slurm/merge.out" \
  --wrap="exec ${command[*]} --merge") || {
  echo "slurm_campaign: sbatch did not submit the merge; the shards are job array $array" \
    "(merge them with: $servowalk campaign $campaign --merge --out $out)" >&2
  exit 1
}
merge=${merge%%;*}
echo "slurm_campaign: array $array ($shards shards), merge $merge -> $out/table.csv"
