#!/usr/bin/env python3
"""Tests of scripts/tables-9-10: its permutation test and intervals on constructed runs with a
known answer and a false-positive rate within the binomial bound, and the script end to end on a tiny run (two seeds, 5 s halves), whose printout
must hold both tables in the paper's layout beside the paper's numbers and the three verdicts.

Usage: tests/scripts/tables_9_10_test.py ARENA
"""
import importlib.machinery
import importlib.util
import pathlib
import random
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
SCRIPT = ROOT / "scripts" / "tables-9-10"
ARENA = sys.argv.pop(1) if len(sys.argv) > 1 else str(ROOT / "build" / "arena")

loader = importlib.machinery.SourceFileLoader("tables_9_10", str(SCRIPT))
spec = importlib.util.spec_from_loader("tables_9_10", loader)
t910 = importlib.util.module_from_spec(spec)
loader.exec_module(t910)


def run_of(weights, selections=(3, 3, 3, 3)):
    return {p: (w, n) for p, w, n in zip(t910.PLAYS, weights, selections)}


class Statistics(unittest.TestCase):
    def test_kendall_distance_of_a_ranking_and_its_reverse(self):
        a = dict(zip(t910.PLAYS, (4, 3, 2, 1)))
        self.assertEqual(t910.kendall_distance(a, a), 0.0)
        self.assertEqual(t910.kendall_distance(a, dict(zip(t910.PLAYS, (1, 2, 3, 4)))), 1.0)
        # One pair tied in one ranking only counts a half.
        self.assertAlmostEqual(t910.kendall_distance(a, dict(zip(t910.PLAYS, (4, 4, 2, 1)))), 0.5 / 6)

    def test_opposite_rankings_are_significant_and_equal_ones_are_not(self):
        rng = random.Random(1)
        noisy = lambda base: [run_of([b + rng.uniform(-0.1, 0.1) for b in base]) for _ in range(12)]
        a, b = noisy((2, 1.5, 1, 0.5)), noisy((0.5, 1, 1.5, 2))
        self.assertEqual(t910.kendall_distance(t910.mean_weights(a), t910.mean_weights(b)), 1.0)
        d, p = t910.permutation_test(a, b, rng)
        self.assertGreater(d, 0.05)
        self.assertLess(p, 0.001)
        d, p = t910.permutation_test(noisy((1, 1, 1, 1)), noisy((1, 1, 1, 1)), rng)
        self.assertGreater(p, 0.05)

    def test_the_false_positive_rate_stays_near_alpha(self):
        rng = random.Random(7)
        t910.PERMUTATIONS = 199  # enough for a 5 % decision, and quick
        hits = 0
        for _ in range(100):
            runs = [run_of([rng.lognormvariate(0, 0.5) for _ in t910.PLAYS]) for _ in range(16)]
            hits += t910.permutation_test(runs[:8], runs[8:], rng)[1] < 0.05
        t910.PERMUTATIONS = 9999
        self.assertLessEqual(hits, 11)  # binomial(100, 0.05): P(X > 11) < 0.5 %

    def test_the_interval_holds_the_mean_and_narrows_with_more_runs(self):
        rng = random.Random(3)
        t910.RESAMPLES = 500
        few = [run_of([rng.uniform(0, 2)] * 4, [rng.randrange(6)] * 4) for _ in range(4)]
        many = few * 16
        s = t910.summary(few)
        ci_few, ci_many = t910.bootstrap(few, rng), t910.bootstrap(many, rng)
        t910.RESAMPLES = 10000
        for p in t910.PLAYS:
            for k in range(3):
                self.assertLessEqual(ci_few[p][k][0], s[p][k] + 1e-9)
                self.assertGreaterEqual(ci_few[p][k][1], s[p][k] - 1e-9)
            w_few = ci_few[p][0][1] - ci_few[p][0][0]
            w_many = ci_many[p][0][1] - ci_many[p][0][0]
            self.assertLess(w_many, w_few)


class EndToEnd(unittest.TestCase):
    def test_a_tiny_run_prints_both_tables_and_the_verdicts(self):
        with tempfile.TemporaryDirectory() as out:
            done = subprocess.run(
                [sys.executable, str(SCRIPT), "--arena", ARENA, "--seeds", "1-2", "--half-s", "5",
                 "--out", out, "--jobs", "2"], capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            text = done.stdout
            self.assertIn("against wall", text)
            self.assertIn("against man_to_man", text)
            self.assertIn("Table 9 (ToinAlbatross)", text)
            self.assertIn("Table 10 (Field Rangers)", text)
            for play in t910.PLAYS:
                self.assertEqual(text.count(f"  {play} "), 2)
            self.assertIn("2.631    11  19.00%", text)  # the paper's o1_points_deep, Table 9
            for verdict in ("  1. half-time weights", "  2. beyond the selection counts",
                            "  3. the best fixed play"):
                self.assertIn(verdict, text)
            again = subprocess.run([sys.executable, str(SCRIPT), "--report", out],
                                   capture_output=True, text=True)
            self.assertEqual(again.returncode, 0, again.stderr)
            self.assertEqual(again.stdout.split("\n", 1)[1], text.split("\n", 1)[1])

    def test_bad_input_exits_2_with_a_message(self):
        for args, words in ((["--opponents", "wall"], "two opponent styles"),
                            (["--opponents", "wall,nobody"], "playbooks/teams/nobody.json"),
                            (["--report", "/nonexistent"], "no results.jsonl")):
            done = subprocess.run([sys.executable, str(SCRIPT), "--arena", ARENA] + args,
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 2)
            self.assertIn(words, done.stderr)


if __name__ == "__main__":
    unittest.main()
