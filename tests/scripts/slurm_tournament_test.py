#!/usr/bin/env python3
"""Test of scripts/slurm_tournament.sh on a real one-node Slurm cluster: Debian's slurm-wlm and
munge (scripts/setup installs them), controller and node on this machine, configured in a
temporary folder (its own munge key and socket, its own ports, no cgroups, no accounting) and
stopped afterwards. A small tournament played as a 3-task job array and merged must give the
journal of a single-process run, line for line but for the wall-clock key "wall".

slurmd starts job steps as the submitting user, so it needs root: without root, or when a
daemon cannot start here (a container that forbids what it needs), the test prints why and
exits 77, which ctest reports as skipped (SKIP_RETURN_CODE). A job that fails is a failure.

Usage: tests/scripts/slurm_tournament_test.py ARENA
"""
import json
import os
import pathlib
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

from tournament_fixture import journal, run_single, write_spec

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
ARENA = sys.argv.pop(1) if len(sys.argv) > 1 else str(ROOT / "build" / "arena")
SKIP = 77
PROGRAMS = ["munged", "slurmctld", "slurmd", "sbatch", "sinfo", "scontrol"]
FINAL = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY",
         "BOOT_FAIL", "DEADLINE"}


class Skip(Exception):
    """The cluster cannot run on this machine; the message says why."""


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def tail(path, lines=15):
    try:
        return "\n".join(path.read_text(errors="replace").splitlines()[-lines:])
    except OSError:
        return "(no log)"


class Cluster:
    """munged, slurmctld and slurmd of one node, all in `tmp`."""

    def __init__(self, tmp):
        self.tmp = tmp
        self.daemons = []
        self.conf = tmp / "slurm.conf"
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))

    def start(self):
        tmp = self.tmp
        for sub in ("munge", "state", "spool"):
            (tmp / sub).mkdir(mode=0o700)
        key = tmp / "munge" / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        sock = tmp / "munge" / "munge.socket"
        self.run_daemon("munged", ["munged", "--foreground", "--force", f"--socket={sock}",
                                   f"--key-file={key}", f"--log-file={tmp / 'munged.log'}",
                                   f"--pid-file={tmp / 'munge' / 'munged.pid'}",
                                   f"--seed-file={tmp / 'munge' / 'munged.seed'}"],
                        tmp / "munged.log", ready=lambda: sock.exists())
        memory_mb = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // (1 << 20)
        self.conf.write_text("\n".join([
            "ClusterName=stparena", "SlurmctldHost=localhost(127.0.0.1)",
            f"SlurmctldPort={free_port()}", f"SlurmdPort={free_port()}",
            "AuthType=auth/munge", "CredType=cred/munge", f"AuthInfo=socket={sock}",
            "SlurmUser=root", "SlurmdUser=root",
            f"StateSaveLocation={tmp / 'state'}", f"SlurmdSpoolDir={tmp / 'spool'}",
            f"SlurmctldPidFile={tmp / 'slurmctld.pid'}", f"SlurmdPidFile={tmp / 'slurmd.pid'}",
            f"SlurmctldLogFile={tmp / 'slurmctld.log'}", f"SlurmdLogFile={tmp / 'slurmd.log'}",
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
            "JobAcctGatherType=jobacct_gather/none", "AccountingStorageType=accounting_storage/none",
            "JobCompType=jobcomp/none", "MpiDefault=none", "SwitchType=switch/none",
            "SchedulerType=sched/builtin", "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_CPU", "ReturnToService=2", "SlurmdTimeout=30",
            f"NodeName=stpnode NodeAddr=127.0.0.1 CPUs={os.cpu_count()} "
            f"RealMemory={min(memory_mb, 2048)} State=UNKNOWN",
            "PartitionName=test Nodes=stpnode Default=YES MaxTime=INFINITE State=UP", ""]))
        self.run_daemon("slurmctld", ["slurmctld", "-D", "-c", "-f", str(self.conf)],
                        tmp / "slurmctld.log", ready=lambda: self.sinfo() is not None)
        self.run_daemon("slurmd", ["slurmd", "-D", "-N", "stpnode", "-f", str(self.conf)],
                        tmp / "slurmd.log", ready=lambda: self.sinfo() == "idle")

    def wait(self, job, seconds):
        """The final "STATE EXITCODE" of each task of array `job`, once none is left to run
        (scontrol, polled: sbatch --wait polls every ten seconds or so)."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            p = subprocess.run(["scontrol", "-o", "show", "job", job], capture_output=True,
                               text=True, env=self.env)
            tasks = [dict(f.split("=", 1) for f in line.split() if "=" in f)
                     for line in p.stdout.splitlines()]
            if tasks and all(t.get("JobState") in FINAL for t in tasks):
                return [f"{t['JobState']} {t.get('ExitCode')}"
                        for t in sorted(tasks, key=lambda t: t.get("ArrayTaskId", ""))]
            time.sleep(0.25)
        return ["still running after %d s" % seconds]

    def sinfo(self):
        p = subprocess.run(["sinfo", "-h", "-n", "stpnode", "-o", "%T"], capture_output=True,
                           text=True, env=self.env)
        return p.stdout.strip() if p.returncode == 0 else None

    def run_daemon(self, name, command, log, ready, seconds=60):
        daemon = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                  env=self.env)
        self.daemons.append(daemon)
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if daemon.poll() is not None:
                raise Skip(f"{name} cannot run on this machine (exit {daemon.returncode}): "
                           f"{daemon.stderr.read().decode(errors='replace').strip()}\n"
                           f"{tail(log)}")
            if ready():
                return
            time.sleep(0.25)
        raise Skip(f"{name} did not become ready in {seconds} s:\n{tail(log)}")

    def stop(self):
        for daemon in reversed(self.daemons):
            daemon.terminate()
            try:
                daemon.wait(timeout=20)
            except subprocess.TimeoutExpired:
                daemon.kill()
                daemon.wait()
            daemon.stderr.close()


class SlurmTournamentTest(unittest.TestCase):
    def test_a_job_array_of_three_shards_merges_into_the_single_run(self):
        with tempfile.TemporaryDirectory() as d:
            tmp = pathlib.Path(d)
            spec = write_spec(tmp, "slurm")
            single = run_single(ARENA, spec, tmp / "single")
            self.assertEqual(single.returncode, 0, single.stderr)
            cluster = Cluster(tmp / "cluster-state")
            (tmp / "cluster-state").mkdir(mode=0o700)
            try:
                try:
                    cluster.start()
                except Skip as e:
                    self.skipTest(str(e))
                # One CPU a task so that the node's cores run several tasks at once; the
                # script's own #SBATCH lines ask for the rest (--requeue).
                submitted = subprocess.run(
                    ["sbatch", "--parsable", "--array=1-3", "--cpus-per-task=1", "--mem=100M",
                     f"--chdir={ROOT}", f"--output={tmp}/slurm-%A_%a.out",
                     f"--export=ALL,STP_ARENA={ARENA}", str(ROOT / "scripts/slurm_tournament.sh"),
                     str(spec), str(tmp / "out")],
                    capture_output=True, text=True, env=cluster.env)
                self.assertEqual(submitted.returncode, 0, submitted.stdout + submitted.stderr)
                states = cluster.wait(submitted.stdout.strip().split(";")[0], seconds=600)
                outputs = "\n".join(f"{p.name}:\n{p.read_text()}"
                                    for p in sorted(tmp.glob("slurm-*.out")))
                self.assertEqual(states, ["COMPLETED 0:0"] * 3,
                                 outputs + tail(tmp / "cluster-state" / "slurmctld.log") +
                                 tail(tmp / "cluster-state" / "slurmd.log"))
            finally:
                cluster.stop()
            self.assertEqual(len(list(tmp.glob("slurm-*.out"))), 3, "one output per array task")
            merged = subprocess.run([str(ROOT / "scripts/slurm_tournament.sh"), "--merge", "3",
                                     str(tmp / "out")], capture_output=True, text=True,
                                    env=dict(os.environ, STP_ARENA=ARENA), cwd=ROOT)
            self.assertEqual(merged.returncode, 0, merged.stdout + merged.stderr)
            for k in (1, 2, 3):
                header = json.loads(
                    (tmp / "out" / f"shard-{k}" / "results.jsonl").read_text().splitlines()[0])
                self.assertEqual(header.get("shard"), f"{k}/3")
            self.assertEqual(journal(tmp / "out" / "merged"), journal(tmp / "single"))
            self.assertEqual(len(journal(tmp / "single")), 1 + 6)


def main():
    missing = [p for p in PROGRAMS if shutil.which(p) is None]
    if missing:
        print(f"slurm_tournament_test: {', '.join(missing)} missing: scripts/setup installs "
              "slurm-wlm and munge", file=sys.stderr)
        return 1
    if os.geteuid() != 0:
        print("SKIPPED: slurmd needs root to start job steps as their user; run as root",
              file=sys.stderr)
        return SKIP
    result = unittest.main(exit=False).result
    skipped = [reason for _, reason in result.skipped]
    if skipped:
        print("SKIPPED: " + "; ".join(skipped), file=sys.stderr)
        return SKIP
    return 0 if result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
