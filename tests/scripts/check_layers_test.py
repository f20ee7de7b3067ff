#!/usr/bin/env python3
"""Unit tests of scripts/check-layers on crafted trees: a clean tree passes, and a reach-up, a
reach past a layer, a breach of the wall into sim/ and a wire header that includes the world
each fail with a message naming the file and line."""
import pathlib
import subprocess
import sys
import tempfile
import unittest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "check-layers"


class CheckLayersTest(unittest.TestCase):
    def run_on(self, files):
        with tempfile.TemporaryDirectory() as root:
            for rel, text in files.items():
                path = pathlib.Path(root, rel)
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(text, encoding="utf-8")
            done = subprocess.run([sys.executable, str(SCRIPT), "--root", root],
                                  capture_output=True, text=True)
            return done.returncode, done.stderr

    def test_clean_tree_passes(self):
        rc, err = self.run_on({
            "stp/nav/navigator.h": '#include "stp/world/belief.h"\n#include "sim/wire/vec2.h"\n',
            "stp/skills/skill.h": '#include "stp/nav/robot_command.h"\n',
            "stp/team.h": '#include "stp/plays/play.h"\n#include "stp/nav/navigator.h"\n',
            "sim/wire/vec2.h": "#include <cmath>\n",
        })
        self.assertEqual(rc, 0, err)

    def test_reach_up_fails_with_file_and_line(self):
        rc, err = self.run_on({
            "stp/nav/navigator.h": '#pragma once\n\n#include "stp/skills/robot_command.h"\n',
        })
        self.assertEqual(rc, 1)
        self.assertIn("stp/nav/navigator.h:3: nav reaches up to skills", err)

    def test_reach_past_skills_into_nav_fails(self):
        rc, err = self.run_on({"stp/tactics/tactic.cpp": '#include "stp/nav/motion_control.h"\n'})
        self.assertEqual(rc, 1)
        self.assertIn("stp/tactics/tactic.cpp:1: tactics reaches past its layer to nav", err)
        self.assertIn("tactics may include vision, tracking, world, eval, skills, sim/wire", err)

    def test_ground_truth_fails(self):
        rc, err = self.run_on({"stp/world/world_model.cpp": '#include "sim/truth.h"\n'})
        self.assertEqual(rc, 1)
        self.assertIn("stp/world/world_model.cpp:1: stp may include only stp/ and sim/wire/", err)

    def test_wire_including_the_world_fails(self):
        rc, err = self.run_on({"stp/vision/vision.h": "", "sim/wire/paint.h": '#include "sim/ball.h"\n'})
        self.assertEqual(rc, 1)
        self.assertIn("sim/wire/paint.h:1: sim/wire may include only sim/wire", err)

    def test_unknown_layer_folder_fails(self):
        rc, err = self.run_on({"stp/brain/x.h": ""})
        self.assertEqual(rc, 1)
        self.assertIn("folder stp/brain is in no layer", err)


if __name__ == "__main__":
    unittest.main()
