#!/usr/bin/env bash
# Plays a tournament in N shards with GNU parallel, on this machine or on several over ssh, then
# merges them:
#
#   scripts/parallel_tournament.sh SPEC.json OUT_ROOT N [-- extra GNU parallel options]
#   # e.g. across machines that share the folder (and have the same build):
#   scripts/parallel_tournament.sh spec.json /shared/runs 12 -- -S host1,host2,host3 --wd .
#
# Each shard K/N goes to OUT_ROOT/shard-K and resumes if it was interrupted; the merged result
# (OUT_ROOT/merged) equals a single-machine run of the whole spec.
set -euo pipefail
spec="$1"; root="$2"; n="$3"; shift 3
if [ "${1:-}" = "--" ]; then shift; fi
arena="${STP_ARENA:-build/arena}"
command -v parallel >/dev/null || { echo "GNU parallel is not installed (apt install parallel)" >&2; exit 2; }
mkdir -p "$root"
seq 1 "$n" | parallel --will-cite "$@" --halt now,fail=1 \
  "if [ -f '$root/shard-{}/results.jsonl' ]; then r=--resume; else r=; fi; \
   '$arena' tournament '$spec' --shard {}/$n --jobs 1 --out '$root/shard-{}' \$r > '$root/shard-{}.txt'"
shards=()
for k in $(seq 1 "$n"); do shards+=("$root/shard-$k"); done
exec "$arena" merge "${shards[@]}" --out "$root/merged"
