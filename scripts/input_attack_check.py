#!/usr/bin/env python3
"""The attacker's families of issue 17 that are about inputs, as a check beside
scripts/mutation_check.py (which runs a sample of them after its own): deeply nested JSON,
work limits, special files as inputs, a checkpoint tampered with, and inputs edited between a
run and its resume. Every case must exit 2 naming what is at fault, within its time, print no
"internal error" and write nothing; special files must be refused within 2 seconds.

FIFOs and device nodes are made only inside this script's own temporary directories (a FIFO
with mkfifo, a copy of /dev/zero's node with mknod c 1 5 when running as root); nothing under
/dev is touched.

    scripts/input_attack_check.py [--tool build/bin/ladrc-tune] [--sample K]
"""
import argparse
import json
import os
import shutil
import stat
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mutation_check import ROOT, workspace  # noqa: E402  (a fresh copy of configs/)
from mutation_check import snapshot as tree  # noqa: E402  (what a refused run must leave alone)


def quick(ws):
    return json.load(open(os.path.join(ws, "configs/quick.json")))


def write(ws, rel, text):
    path = os.path.join(ws, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text if isinstance(text, str) else json.dumps(text, indent=2))
    return rel


def nested(key, depth):
    return '{"%s": %s%s}' % (key, "[" * depth, "]" * depth)


# Each family: a list of cases (name, setup). setup(ws) returns (argv, names, seconds): the
# command to run in ws, what its message must name, and how long it may take.

def deep_nesting():
    cases = []
    for depth in (65, 1000, 60000):
        cases.append(("job %d deep" % depth,
                      lambda ws, d=depth: (["validate", write(ws, "configs/deep.json", nested("stages", d))],
                                           ["deep.json", "nested deeper"], 10)))
        cases.append(("scenario %d deep" % depth,
                      lambda ws, d=depth: (["simulate", write(ws, "deep_s.json", nested("references", d)), "--quiet"],
                                           ["deep_s.json", "nested deeper"], 10)))
        cases.append(("gains %d deep" % depth,
                      lambda ws, d=depth: (["simulate", "configs/scenarios/paper_mass_plus30.json", "--quiet",
                                            "--gains", write(ws, "deep_g.json", nested("controllers", d))],
                                           ["deep_g.json", "nested deeper"], 10)))
        cases.append(("checkpoint %d deep" % depth,
                      lambda ws, d=depth: (["tune", "--resume",
                                            os.path.dirname(write(ws, "run/checkpoint.json", nested("inputs", d))),
                                            "--quiet"], ["checkpoint.json", "nested deeper"], 10)))
    return cases


def scenario_job(ws, scenario_edits, entry=None, validation=None):
    s = json.load(open(os.path.join(ws, "configs/scenarios/paper_hover_noise.json")))
    s.update(scenario_edits)
    write(ws, "configs/scenarios/edited.json", s)
    job = quick(ws)
    job["stages"] = job["stages"][:1]
    job["stages"][0]["scenarios"] = [entry if entry is not None else "scenarios/edited.json"]
    if validation is not None:
        job["validation"] = validation
    return write(ws, "configs/work.json", job)


def work_limits():
    seeds = list(range(1, 201))
    hundred = [1.0 + i * 1e-3 for i in range(100)]
    return [
        ("wave of 1e-5 s over an hour", lambda ws: (["validate", scenario_job(ws, {
            "duration": 3600, "references": {"z": {"rectangular": {"amplitude": 1, "period": 1e-5}}}})],
            ["/references/z/rectangular/period"], 10)),
        ("sample time 1e-7", lambda ws: (["validate", scenario_job(ws, {"plant": {"sample_time": 1e-7}})],
                                         ["/duration"], 10)),
        ("200 noise seeds on a 2000 s flight", lambda ws: (["validate", scenario_job(
            ws, {"duration": 2000}, {"file": "scenarios/edited.json", "variants": {"noise_seeds": seeds}})],
            ["/stages/0/scenarios"], 10)),
        ("10^6 variant combinations", lambda ws: (["validate", scenario_job(ws, {}, {
            "file": "scenarios/edited.json",
            "variants": {"noise_seeds": seeds[:100], "mass_scale": hundred, "inertia_scale": hundred}})],
            ["/stages/0/scenarios/0/variants"], 10)),
        ("1000 validation seeds on a 200 s flight", lambda ws: (["validate", scenario_job(
            ws, {"duration": 200}, validation={"noise_seeds": 1000})], ["/validation/noise_seeds"], 10)),
        ("no flight: empty file name", lambda ws: (["validate", scenario_job(ws, {}, "")],
                                                   ["/stages/0/scenarios/0"], 10)),
        ("no flight: no rotor fault", lambda ws: (["validate", scenario_job(ws, {}, {
            "file": "scenarios/edited.json", "variants": {"rotor_faults": []}})],
            ["/stages/0/scenarios/0/variants/rotor_faults"], 10)),
        ("sweep step 1e-9 %", lambda ws: (["simulate", "configs/scenarios/paper_rotor_fault.json", "--quiet",
                                           "--fault-sweep", "--fault-time", "5", "--sweep-step", "1e-9"],
                                          ["--sweep-step"], 10)),
        ("sweep step 1e-4 %", lambda ws: (["simulate", "configs/scenarios/paper_rotor_fault.json", "--quiet",
                                           "--fault-sweep", "--sweep-step", "1e-4"], ["--sweep-step"], 10)),
        ("tune --threads 100000", lambda ws: (["tune", "configs/quick.json", "--quiet", "--threads", "100000",
                                               "--out", "out"], ["--threads"], 10)),
        ("simulate --threads 100000", lambda ws: (["simulate", "configs/scenarios/paper_rotor_fault.json", "--quiet",
                                                   "--fault-sweep", "--threads", "100000"], ["--threads"], 10)),
    ]


def special(kind):
    """Makes a special file of `kind` in ws (never under /dev); None when it cannot be made."""
    def make(ws):
        path = os.path.join(ws, "special.json")
        if kind == "fifo":
            os.mkfifo(path)
        elif kind == "char device":
            try:
                os.mknod(path, 0o600 | stat.S_IFCHR, os.makedev(1, 5))  # a copy of /dev/zero's node
            except PermissionError:
                return None
        else:
            os.mkdir(path)
        return path
    return make


def special_files():
    cases = []
    for kind in ("fifo", "char device", "directory"):
        for role in ("job", "scenario", "gains", "scenario of a job", "initial_gains"):
            def setup(ws, kind=kind, role=role):
                path = special(kind)(ws)
                if path is None:
                    return None
                if role == "job":
                    argv = ["validate", path]
                elif role == "scenario":
                    argv = ["simulate", path, "--quiet"]
                elif role == "gains":
                    argv = ["simulate", "configs/scenarios/paper_mass_plus30.json", "--quiet", "--gains", path]
                else:
                    job = quick(ws)
                    if role == "initial_gains":
                        job["initial_gains"] = path
                    else:
                        job["stages"][0]["scenarios"][0] = path
                    argv = ["tune", write(ws, "configs/special_job.json", job), "--quiet", "--out", "out"]
                return argv, [path], 2
            cases.append(("%s as %s" % (kind, role), setup))
    return cases


def tiny_run(tool, ws):
    job = quick(ws)
    job["optimizer"].update({"swarm_size": 6, "iterations": 2, "budget": 40})
    job["validation"] = {"noise_seeds": 0}
    job["initial_gains"] = "gains/hand_picked.json"
    write(ws, "configs/tiny.json", job)
    subprocess.run([tool, "tune", "configs/tiny.json", "--quiet", "--threads", "1", "--out", "run"], cwd=ws,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)


def edit_checkpoint(change):
    def setup(ws):
        path = os.path.join(ws, "run/checkpoint.json")
        doc = json.load(open(path))
        change(doc)
        with open(path, "w") as f:
            json.dump(doc, f)
        return ["tune", "--resume", "run", "--quiet"], ["checkpoint.json"], 30
    return setup


def set_cost(value):
    def change(doc):
        doc["stage_batches"][0][0]["cost_bits"][0] = value
    return change


def checkpoint_tampering():
    def flip(doc):
        doc["stage_batches"][0][0]["cost_bits"][0] ^= 1

    def old(doc):
        doc["version"] = 1
        doc.pop("inputs", None)
        doc.pop("checksum", None)
    return [
        ("a bit of a logged cost", edit_checkpoint(flip)),
        ("a cost of 1e-300", edit_checkpoint(set_cost(1e-300))),
        ("a cost of -inf's bits", edit_checkpoint(set_cost(0xfff0000000000000))),
        ("job_text", edit_checkpoint(lambda d: d.__setitem__("job_text", d["job_text"] + " "))),
        ("only_stage", edit_checkpoint(lambda d: d.__setitem__("only_stage", "yaw"))),
        ("version 1", edit_checkpoint(old)),
        ("--resume \"\"", lambda ws: (["tune", "--resume", "", "--quiet"], ["--resume"], 10)),
        ("--resume DIR --out OTHER", lambda ws: (["tune", "--resume", "run", "--out", "other", "--quiet"],
                                                 ["--out"], 10)),
    ]


def edited_inputs():
    def edit(rel, remove=False):
        def setup(ws):
            path = os.path.join(ws, "configs", rel)
            if remove:
                os.remove(path)
            else:
                with open(path, "a") as f:
                    f.write(" ")
            return ["tune", "--resume", "run", "--quiet"], [os.path.basename(rel)], 30
        return setup
    return [("job file", edit("tiny.json")),
            ("first stage's scenario", edit("scenarios/paper_hover_noise.json")),
            ("last stage's scenario", edit("scenarios/paper_inertia_minus30.json")),
            ("initial gains", edit("gains/hand_picked.json")),
            ("scenario removed", edit("scenarios/paper_disturbance.json", remove=True))]


FAMILIES = [("deep nesting", deep_nesting, False), ("work limits", work_limits, False),
            ("special files", special_files, False), ("checkpoint tampering", checkpoint_tampering, True),
            ("edited inputs", edited_inputs, True)]


def run_case(tool, setup, needs_run):
    ws = workspace()
    try:
        if needs_run:
            tiny_run(tool, ws)
        made = setup(ws)
        if made is None:
            return "skipped", ""
        argv, names, seconds = made
        before = tree(ws)
        start = time.monotonic()
        try:
            p = subprocess.run([tool] + argv, cwd=ws, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=max(seconds, 10) + 5, env=dict(os.environ, OMP_NUM_THREADS="1"))
        except subprocess.TimeoutExpired:
            return "FAIL", "%s: timed out" % " ".join(argv)
        elapsed = time.monotonic() - start
        out = p.stdout.decode("utf-8", "replace")
        cmd = " ".join(argv)
        if p.returncode != 2:
            return "FAIL", "%s: exit %d:\n%s" % (cmd, p.returncode, out.strip()[-800:])
        missing = [n for n in names if n not in out]
        if missing:
            return "FAIL", "%s: exit 2 but does not name %s:\n%s" % (cmd, missing, out.strip()[-800:])
        if "internal error" in out:
            return "FAIL", cmd + ": 'internal error' in a refusal"
        if elapsed > seconds:
            return "FAIL", "%s: took %.1f s (at most %g)" % (cmd, elapsed, seconds)
        if tree(ws) != before:
            return "FAIL", cmd + ": exit 2 but wrote or changed files"
        return "refused", ""
    finally:
        shutil.rmtree(ws, ignore_errors=True)


def run_families(tool, sample=1):
    """Every `sample`-th case of each family: (rows of (family, refused, skipped, failed), failures)."""
    rows, failures = [], []
    for family, cases, needs_run in FAMILIES:
        counts = {"refused": 0, "skipped": 0, "FAIL": 0}
        for name, setup in cases()[:: max(1, sample)]:
            outcome, detail = run_case(tool, setup, needs_run)
            counts[outcome] += 1
            if outcome == "FAIL":
                failures.append("%s / %s: %s" % (family, name, detail))
        rows.append((family, counts["refused"], counts["skipped"], counts["FAIL"]))
    return rows, failures


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--tool", default=os.path.join(ROOT, "build/bin/ladrc-tune"))
    a.add_argument("--sample", type=int, default=1, help="every K-th case of each family")
    opt = a.parse_args()
    rows, failures = run_families(os.path.abspath(opt.tool), opt.sample)
    for family, refused, skipped, failed in rows:
        print("%s: %d refused, %d skipped, %d failures" % (family, refused, skipped, failed))
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    print("input attacks: %d cases, %d failures" % (sum(r[1] + r[2] + r[3] for r in rows), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
