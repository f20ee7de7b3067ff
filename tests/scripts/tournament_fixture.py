"""What the cluster-engine tests share (parallel_tournament_test.py, slurm_tournament_test.py):
a small tournament spec, its single-process run to compare against, and a journal's lines
without the wall-clock key "wall", the only key a sharded run may change."""
import json
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
TEAMS = ROOT / "playbooks" / "teams"


def journal(folder):
    lines = []
    for line in (folder / "results.jsonl").read_text().splitlines():
        entry = json.loads(line)
        entry.pop("wall", None)
        lines.append(json.dumps(entry, sort_keys=True))
    return lines


def write_spec(tmp, name):
    """paper against wall on seeds 3-5, both colours (6 matches of 2 x 2 s, detections)."""
    spec = tmp / "spec.json"
    spec.write_text(json.dumps({
        "name": name, "teams": [str(TEAMS / "paper.json"), str(TEAMS / "wall.json")],
        "pairings": "round_robin", "seeds": [3, 4, 5],
        "match": {"half_s": 2, "perception": "detections",
                  "referee": {"half_time_break_s": 0.5}}}))
    return spec


def run_single(arena, spec, out):
    """The spec in one process with two workers; the completed process."""
    return subprocess.run([arena, "tournament", str(spec), "--jobs", "2", "--out", str(out)],
                          capture_output=True, text=True)
