#!/usr/bin/env bash
# Plays a tournament on a Slurm cluster as a job array, one shard per array task, then merges.
#
#   sbatch --array=1-16 scripts/slurm_tournament.sh SPEC.json OUT_ROOT
#   # when all tasks are done (or: sbatch --dependency=afterok:<jobid> ... merge):
#   scripts/slurm_tournament.sh --merge 16 OUT_ROOT
#
# Task K of N plays shard K/N into OUT_ROOT/shard-K (the matches whose index mod N is K-1); a
# task that is killed or preempted and requeued resumes its own journal. The merged folder
# OUT_ROOT/merged has the same journal and standings as one machine playing the whole spec.
#SBATCH --job-name=stp-tournament
#SBATCH --cpus-per-task=2
#SBATCH --mem=1G
#SBATCH --requeue
set -euo pipefail
arena="${STP_ARENA:-build/arena}"
if [ "${1:-}" = "--merge" ]; then
  n="$2"; root="$3"
  shards=()
  for k in $(seq 1 "$n"); do shards+=("$root/shard-$k"); done
  exec "$arena" merge "${shards[@]}" --out "$root/merged"
fi
spec="$1"; root="$2"
k="${SLURM_ARRAY_TASK_ID:?run this with sbatch --array=1-N}"
n="${SLURM_ARRAY_TASK_COUNT:?run this with sbatch --array=1-N}"
out="$root/shard-$k"
resume=()
if [ -f "$out/results.jsonl" ]; then resume=(--resume); fi
exec "$arena" tournament "$spec" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out" "${resume[@]}"
