#!/usr/bin/env python3
"""Test of scripts/parallel_tournament.sh with Debian's GNU parallel (scripts/setup installs it):
a small tournament played in 3 shards on this machine and merged must give the journal of a
single-process run, line for line but for the wall-clock key "wall".

Usage: tests/scripts/parallel_tournament_test.py ARENA
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

from tournament_fixture import journal, run_single, write_spec

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
ARENA = sys.argv.pop(1) if len(sys.argv) > 1 else str(ROOT / "build" / "arena")


class ParallelTournamentTest(unittest.TestCase):
    def test_three_shards_with_gnu_parallel_merge_into_the_single_run(self):
        self.assertIsNotNone(shutil.which("parallel"),
                             "GNU parallel is not installed: scripts/setup installs it")
        with tempfile.TemporaryDirectory() as d:
            tmp = pathlib.Path(d)
            spec = write_spec(tmp, "parallel")
            single = run_single(ARENA, spec, tmp / "single")
            self.assertEqual(single.returncode, 0, single.stderr)
            env = dict(os.environ, STP_ARENA=ARENA)
            sharded = subprocess.run([str(ROOT / "scripts" / "parallel_tournament.sh"), str(spec),
                                      str(tmp / "cluster"), "3", "--", "-j", "2"],
                                     capture_output=True, text=True, env=env, cwd=ROOT)
            self.assertEqual(sharded.returncode, 0, sharded.stdout + sharded.stderr)
            for k in (1, 2, 3):
                header = json.loads(
                    (tmp / "cluster" / f"shard-{k}" / "results.jsonl").read_text().splitlines()[0])
                self.assertEqual(header.get("shard"), f"{k}/3")
            self.assertEqual(journal(tmp / "cluster" / "merged"), journal(tmp / "single"))
            self.assertEqual(len(journal(tmp / "single")), 1 + 6)


if __name__ == "__main__":
    unittest.main()
