#!/usr/bin/env bash
# A CI gate for playbook changes: plays the team config of the base branch (A) and of the change
# (B) against the shipped opponents on the same seeds and colours, and fails (exit 3) when B is
# significantly worse than A. Writes a JUnit XML summary for the CI's test view.
#
#   scripts/ci/playbook_gate.sh BASE_TEAM.json CHANGED_TEAM.json [SEEDS] [OUT]
#
# The GitHub Actions job in scripts/ci/playbook-gate.yml calls it with the base branch's
# playbooks checked out beside the change.
set -euo pipefail
cd "$(dirname "$0")/../.."
base="$1"; changed="$2"; seeds="${3:-1-10}"; out="${4:-runs/ci/playbook-gate}"
scripts/setup
scripts/build >/dev/null
opponents=playbooks/teams/wall.json,playbooks/teams/man_to_man.json,playbooks/teams/press.json
rm -rf "$out"
exec build/arena ab --a "$base" --b "$changed" --opponents "$opponents" --seeds "$seeds" \
  --half-s 60 --config scripts/ci/gate_match.json --out "$out" --gate --junit "$out/junit.xml"
