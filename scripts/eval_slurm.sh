#!/usr/bin/env bash
# Runs an eval sweep on a Slurm cluster: a job array with one shard per task
# (eval --shard K/N), then a job that depends on every task (afterok) and
# merges the shards (eval merge) into one trials.csv, summary.md and the
# figures. The outputs go to a folder every node sees (a shared file system).
#
# Resumable: run the same command again and a shard whose folder says
# `complete: true` (sweep.yaml) is neither submitted nor run again; only the
# missing or killed shards are, then the merge.
#
#   scripts/eval_slurm.sh --out /shared/sweep --shards 40 [--cpus-per-task 4]
#       [--time 02:00:00] [--partition P] [--app PATH] [--sbatch-arg ARG]...
#       [--wait] -- EVAL_OPTIONS...
#
# Layout of --out: shard-K-of-N/ (each shard's eval output), merged/ (the
# merged sweep), slurm/ (the job scripts, eval_args, the jobs' logs).
# docs/cli.md "Sweeps on a cluster".
set -euo pipefail

usage() {
  sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
fail() {
  echo "eval_slurm: $*" >&2
  exit 2
}

out="" shards="" cpus=1 time_limit="" partition="" app="" wait=0
sbatch_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="${2:?--out needs a folder}"; shift 2 ;;
    --shards) shards="${2:?--shards needs a count}"; shift 2 ;;
    --cpus-per-task) cpus="${2:?--cpus-per-task needs a count}"; shift 2 ;;
    --time) time_limit="${2:?--time needs a limit}"; shift 2 ;;
    --partition) partition="${2:?--partition needs a name}"; shift 2 ;;
    --app) app="${2:?--app needs a path}"; shift 2 ;;
    --sbatch-arg) sbatch_args+=("${2:?--sbatch-arg needs an argument}"); shift 2 ;;
    --wait) wait=1; shift ;;
    --) shift; break ;;
    -h|--help) usage ;;
    *) fail "unknown option '$1' (eval's options go after --)" ;;
  esac
done
eval_args=("$@")

[ -n "$out" ] || fail "--out: required (a folder every node of the cluster sees)"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards: must be a whole number >= 1 (got '$shards')"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || fail "--cpus-per-task: must be a whole number >= 1 (got '$cpus')"
for a in "${eval_args[@]}"; do
  case "$a" in
    --shard|--shard=*|--out|--out=*|--jobs|--jobs=*) fail "eval option $a: set by the script (--shards, --out, --cpus-per-task)" ;;
  esac
done
command -v sbatch > /dev/null || fail "sbatch not found (Debian: slurm-client; is this a Slurm submit host?)"
if [ -z "$app" ]; then
  app="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build/apps/corridor_push"
  [ -x "$app" ] || app="$(command -v corridor_push || true)"
fi
[ -x "$app" ] || fail "--app: no corridor_push executable (got '$app')"
app="$(cd "$(dirname "$app")" && pwd)/$(basename "$app")"

mkdir -p "$out/slurm/logs"
out="$(cd "$out" && pwd)"

# One folder, one sweep: the eval options of a rerun must be the first run's.
args_file="$out/slurm/eval_args"
printf '%q ' "${eval_args[@]}" "shards=$shards" > "$args_file.new"
if [ -f "$args_file" ] && ! cmp -s "$args_file" "$args_file.new"; then
  rm -f "$args_file.new"
  fail "$out holds a sweep of other options ($(cat "$args_file")); give a new --out"
fi
mv "$args_file.new" "$args_file"

shard_dir() { echo "$out/shard-$1-of-$shards"; }
is_complete() { [ -f "$1/sweep.yaml" ] && grep -qx 'complete: true' "$1/sweep.yaml"; }

todo=()
for ((k = 1; k <= shards; ++k)); do
  is_complete "$(shard_dir "$k")" || todo+=("$k")
done
echo "eval_slurm: $shards shards, $((shards - ${#todo[@]})) complete, ${#todo[@]} to run; outputs in $out"

quoted_args="$(printf '%q ' "${eval_args[@]}")"
no_figures="--no-figures"
for a in "${eval_args[@]}"; do [ "$a" = "--no-figures" ] && no_figures=""; done
cat > "$out/slurm/shard.sh" << EOF
#!/usr/bin/env bash
# Array task K: shard K/$shards of the sweep (written by scripts/eval_slurm.sh).
set -euo pipefail
k="\${SLURM_ARRAY_TASK_ID:?not a Slurm array task}"
dir="$out/shard-\$k-of-$shards"
if [ -f "\$dir/sweep.yaml" ] && grep -qx 'complete: true' "\$dir/sweep.yaml"; then
  echo "shard \$k/$shards: complete, skipped"
  exit 0
fi
# No figures here: the merge draws them for the whole sweep.
exec $(printf '%q' "$app") eval $quoted_args $no_figures --shard "\$k/$shards" --jobs "\${SLURM_CPUS_PER_TASK:-$cpus}" --out "\$dir"
EOF
shard_dirs=""
for ((k = 1; k <= shards; ++k)); do shard_dirs+="$(printf '%q' "$(shard_dir "$k")") "; done
cat > "$out/slurm/merge.sh" << EOF
#!/usr/bin/env bash
# The shards of the sweep merged (written by scripts/eval_slurm.sh).
set -euo pipefail
exec $(printf '%q' "$app") eval merge $(printf '%q' "$out/merged") $shard_dirs
EOF
chmod +x "$out/slurm/shard.sh" "$out/slurm/merge.sh"

common=()
[ -n "$partition" ] && common+=(--partition "$partition")
[ -n "$time_limit" ] && common+=(--time "$time_limit")
common+=("${sbatch_args[@]}")

dependency=()
if [ ${#todo[@]} -gt 0 ]; then
  list="$(IFS=,; echo "${todo[*]}")"
  array_job="$(sbatch --parsable --array="$list" --cpus-per-task="$cpus" --job-name=cp-eval-shard \
    --output="$out/slurm/logs/shard-%a.log" "${common[@]}" "$out/slurm/shard.sh")"
  array_job="${array_job%%;*}"
  echo "eval_slurm: shards $list: job array $array_job"
  dependency=(--dependency="afterok:$array_job")
fi
merge_job="$(sbatch --parsable --cpus-per-task=1 --job-name=cp-eval-merge --output="$out/slurm/logs/merge.log" \
  "${dependency[@]}" "${common[@]}" "$out/slurm/merge.sh")"
merge_job="${merge_job%%;*}"
echo "eval_slurm: merge: job $merge_job${dependency:+ (after the array)}; result in $out/merged"
echo "$merge_job" > "$out/slurm/merge_job"

[ "$wait" -eq 1 ] || exit 0
# --wait: until the merge job has left the queue (a failed shard leaves it
# pending with DependencyNeverSatisfied: then it is cancelled and reported).
while :; do
  state="$(squeue -h -j "$merge_job" -o '%T %r' 2> /dev/null || true)"
  [ -z "$state" ] && break
  if [[ "$state" == *DependencyNeverSatisfied* ]]; then
    scancel "$merge_job" || true
    echo "eval_slurm: a shard failed (logs in $out/slurm/logs); run the same command again to resume" >&2
    exit 1
  fi
  sleep 2
done
if is_complete "$out/merged"; then
  echo "eval_slurm: merged: $out/merged/summary.md"
else
  echo "eval_slurm: the merge did not complete (log: $out/slurm/logs/merge.log)" >&2
  exit 1
fi
