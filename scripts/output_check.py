#!/usr/bin/env python3
"""What the tool's outputs promise, tried as an attacker would (issue 17 points 1-4;
docs/hardening.md, "Outputs"). Called by scripts/mutation_check.py; also runs alone:

    scripts/output_check.py [--tool build/bin/ladrc-tune] [--sample K] [--kills N]

Families, each case in its own temporary directory (device nodes, FIFOs, sockets and links
are made there, never in /dev):

    special     a directory, a symlink (to a file, dangling), a socket, a FIFO with and without
                a reader, copies of /dev/null and /dev/full (mknod; skipped if not permitted)
                as simulate --metrics / --trace, tune --log-jsonl and each of tune's output
                names: refused with exit 2 before any work, or written through (FIFO,
                character device: exit 0, or 1 naming the file; a full --log-jsonl warns
                naming it and the run goes on), and never replaced
    kill        SIGKILL at the n-th rename, link, mkdir or fsync of a tune that replaces a
                previous set (strace -e inject; without strace, kill -9 at random moments):
                --out holds the whole previous set or the whole new one, the checkpoint says
                complete only beside its own set, and the next run leaves nothing stale
    full-disk   --out on a small tmpfs (mount -t tmpfs inside the temporary directory;
                skipped with a message where mount is not permitted), part-filled so that the
                run runs out of space at different files: exit 0, or exit 1 naming the file
                with the previous set whole and no generation or temporary left
    two-runs    a second tune on a --out a first one is writing: exit 2 naming the first's
                pid; two runs started 0.3 s apart leave one whole set

--sample K runs every K-th case of each family (CI: 4). Exit status 0 when nothing failed.
"""
import argparse
import json
import os
import random
import shutil
import socket
import stat
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SET = ["gains.json", "table.md", "table.csv", "gains.hpp", "history.csv", "metrics.json"]
SCENARIO = os.path.join(ROOT, "configs/scenarios/paper_attitude_steps.json")


def small_job(ws, seed, budget=48):
    """quick.json's yaw stage on a small budget: a tune of about half a second."""
    job = json.load(open(os.path.join(ROOT, "configs/quick.json")))
    yaw = job["stages"][3]
    yaw["scenarios"] = [os.path.join(ROOT, "configs", s) for s in yaw["scenarios"]]
    job["stages"] = [yaw]
    job["seed"] = seed
    job["name"] = "seed%d" % seed
    job["optimizer"].update({"budget": budget, "swarm_size": 8, "iterations": max(3, budget // 8)})
    path = os.path.join(ws, "job%d-%d.json" % (seed, budget))
    json.dump(job, open(path, "w"), indent=2)
    return path


class Tool:
    def __init__(self, path, timeout=60.0):
        self.path = path
        self.timeout = timeout

    def run(self, args, prefix=(), cwd=None):
        try:
            p = subprocess.run(list(prefix) + [self.path] + args, cwd=cwd, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, timeout=self.timeout)
            return p.returncode, p.stdout.decode("utf-8", "replace")
        except subprocess.TimeoutExpired:
            return None, "timed out after %g s" % self.timeout

    def tune(self, job, out, prefix=()):
        return self.run(["tune", job, "--quiet", "--threads", "1", "--out", out], prefix)


def normalised_set(out):
    """The six outputs, less the wall times two runs of one job differ in; None when missing."""
    files = {}
    for n in SET:
        p = os.path.join(out, n)
        if not os.path.exists(p):
            return None
        lines = open(p, errors="replace").read().split("\n")
        if n == "table.md":
            lines = [l for l in lines if " evaluations on " not in l]
        if n == "history.csv":
            lines = [l.rsplit(",", 1)[0] for l in lines]
        files[n] = "\n".join(lines)
    return files


def which_set(out, sets):
    now = normalised_set(out)
    for i, s in enumerate(sets):
        if now == s:
            return i
    return -1


def leftovers(out):
    """What a clean --out holds besides the set: one generation, its link, the lock, the checkpoint."""
    names = set(os.listdir(out))
    gens = [n for n in names if n.startswith(".gen-")]
    extra = names - set(SET) - {".current", ".lock", "checkpoint.json"} - set(gens)
    if len(gens) > 1:
        extra |= set(gens)
    return sorted(extra)


def node_state(path):
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return None
    target = os.readlink(path) if stat.S_ISLNK(st.st_mode) else None
    return (stat.S_IFMT(st.st_mode), st.st_ino, target)


def make_node(kind, path):
    """Makes `kind` at path; False where the system does not permit it (mknod)."""
    if kind == "directory":
        os.mkdir(path)
    elif kind == "symlink":
        open(path + ".target", "w").write("theirs\n")
        os.symlink(path + ".target", path)
    elif kind == "dangling-symlink":
        os.symlink(path + ".nothing", path)
    elif kind == "socket":
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.bind(path)
        s.close()
    elif kind in ("fifo", "fifo-read"):
        os.mkfifo(path)
    elif kind in ("null-copy", "full-copy"):
        try:
            os.mknod(path, stat.S_IFCHR | 0o600, os.makedev(1, 3 if kind == "null-copy" else 7))
        except PermissionError:
            return False
    return True


REFUSED = {"directory", "symlink", "dangling-symlink", "socket"}


def special_cases():
    kinds = ["directory", "symlink", "dangling-symlink", "socket", "fifo", "fifo-read", "null-copy", "full-copy"]
    cases = []
    for kind in kinds:
        cases.append((kind, "simulate --metrics"))
        cases.append((kind, "simulate --trace"))
        cases.append((kind, "tune --log-jsonl"))
    for kind in ["directory", "symlink", "dangling-symlink", "socket", "fifo", "null-copy"]:
        for name in SET + ["checkpoint.json"]:
            cases.append((kind, "tune --out/" + name))
    return cases


def check_special(tool, kind, where):
    ws = tempfile.mkdtemp(prefix="ladrc-output-check-")
    try:
        job = small_job(ws, 1)
        if where.startswith("tune --out/"):
            out = os.path.join(ws, "out")
            os.mkdir(out)
            node = os.path.join(out, where.split("/", 1)[1])
        else:
            out = os.path.join(ws, "out")
            node = os.path.join(ws, "node")
        if not make_node(kind, node):
            return "skipped", "mknod not permitted"
        before = node_state(node)
        reader = None
        if kind == "fifo-read":
            reader = subprocess.Popen(["cat", node], stdout=subprocess.DEVNULL)
            time.sleep(0.1)
        if where == "simulate --metrics":
            code, output = tool.run(["simulate", SCENARIO, "--quiet", "--metrics", node])
        elif where == "simulate --trace":
            code, output = tool.run(["simulate", SCENARIO, "--quiet", "--trace", node])
        elif where == "tune --log-jsonl":
            code, output = tool.run(["tune", job, "--quiet", "--out", out, "--log-jsonl", node])
        else:
            code, output = tool.tune(job, out)
        what = "%s as %s" % (kind, where)
        if reader:
            try:
                reader.wait(timeout=10)
            except subprocess.TimeoutExpired:
                reader.kill()  # the tool never wrote through the FIFO
                reader.wait()
                return "FAIL", what + ": the FIFO's reader got nothing (was the FIFO replaced?)"
        after = node_state(node)
        if code is None:
            return "FAIL", what + ": " + output
        if after != before:
            return "FAIL", "%s: the node was replaced or changed (%s -> %s)" % (what, before, after)
        if "internal error" in output:
            return "FAIL", what + ": internal error: " + output.strip()[-400:]
        refused = kind in REFUSED or where.startswith("tune --out/")
        if refused:
            if code != 2 or node not in output:
                return "FAIL", "%s: exit %s, expected 2 naming %s:\n%s" % (what, code, node, output.strip()[-400:])
            if where == "tune --log-jsonl" and os.path.exists(out):
                return "FAIL", what + ": --out created before the refusal"
            if where.startswith("tune --out/") and set(os.listdir(out)) != {os.path.basename(node)} | (
                    {os.path.basename(node) + ".target"} if kind == "symlink" else set()):
                return "FAIL", "%s: refused but wrote %s" % (what, sorted(os.listdir(out)))
            return "ok", ""
        # Written through: a reader got it, a full device or a FIFO nobody reads fails naming it
        # (exit 1). The log is opened before the run, so a FIFO nobody reads is refused there
        # (exit 2), and a full log warns and stops logging, never the run (exit 0).
        expected = {"full-copy": 1, "fifo": 1}.get(kind, 0)
        if where == "tune --log-jsonl":
            expected = {"fifo": 2}.get(kind, 0)
        if expected and (code != expected or node not in output):
            return "FAIL", "%s: exit %s, expected %d naming the file:\n%s" % (what, code, expected, output.strip()[-400:])
        if kind == "full-copy" and node not in output:
            return "FAIL", "%s: the failed write is not reported:\n%s" % (what, output.strip()[-400:])
        expect_failure = expected != 0
        if not expect_failure and code != 0:
            return "FAIL", "%s: exit %s, expected 0:\n%s" % (what, code, output.strip()[-400:])
        return "ok", ""
    finally:
        shutil.rmtree(ws, ignore_errors=True)


class TwoSets:
    """A previous job and a next one, with the sets each writes."""

    def __init__(self, tool, ws):
        self.previous, self.next = small_job(ws, 1), small_job(ws, 2)
        self.sets = []
        for j in (self.previous, self.next):
            ref = os.path.join(ws, "reference-" + os.path.basename(j))
            code, output = tool.tune(j, ref)
            if code != 0:
                raise RuntimeError("reference run failed: " + output)
            self.sets.append(normalised_set(ref))
        self.texts = [open(self.previous).read(), open(self.next).read()]


def check_whole(out, two, what):
    held = which_set(out, two.sets)
    if held == -1:
        return "%s: --out holds a mix or a partial set" % what
    try:
        checkpoint = json.load(open(os.path.join(out, "checkpoint.json")))
    except (OSError, ValueError) as e:
        return "%s: checkpoint.json unreadable: %s" % (what, e)
    if checkpoint.get("complete") and checkpoint.get("job_text") != two.texts[held]:
        return "%s: the checkpoint says complete for another job than the set's" % what
    return None


def check_kill(tool, two, ws, case):
    call, n = case
    out = os.path.join(ws, "kill-%s-%d" % (call or "random", n))
    code, output = tool.tune(two.previous, out)
    if code != 0:
        return "FAIL", "previous run: " + output
    what = "SIGKILL at %s" % ("%s call %d" % (call, n) if call else "a random moment (%d ms)" % n)
    if call:
        tool.tune(two.next, out, prefix=["strace", "-f", "-qq", "-o", out + ".strace", "-e", "trace=" + call, "-e",
                                         "inject=%s:signal=SIGKILL:when=%d" % (call, n)])
    else:
        p = subprocess.Popen([tool.path, "tune", two.next, "--quiet", "--threads", "1", "--out", out],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(n / 1000.0)
        p.kill()
        p.wait()
    problem = check_whole(out, two, what)
    if problem:
        return "FAIL", problem
    held = "previous set" if which_set(out, two.sets) == 0 else "new set"
    code, output = tool.tune(two.next, out)
    if code != 0 or which_set(out, two.sets) != 1 or leftovers(out):
        return "FAIL", "%s, then a clean run: exit %s, leftovers %s" % (what, code, leftovers(out))
    return "ok", held


def kill_cases(kills):
    if shutil.which("strace"):
        cases = [(c, n) for c in ("renameat", "symlinkat", "linkat", "mkdirat") for n in (1, 2, 3)]
        cases += [("fsync", n) for n in range(1, 14)]
        cases += [("unlinkat", n) for n in (1, 2)]
    else:
        print("output_check: strace not found: kills at random moments only", file=sys.stderr)
        cases = []
    rng = random.Random(17)
    cases += [("", rng.randint(20, 700)) for _ in range(kills)]
    return cases


def check_full_disk(tool, two, ws, filler_kb, mount_dir):
    out = os.path.join(mount_dir, "out")
    shutil.rmtree(out, ignore_errors=True)
    code, output = tool.tune(two.previous, out)
    if code != 0:
        return "FAIL", "the previous set does not fit an empty tmpfs: " + output.strip()[-300:]
    free = os.statvfs(mount_dir)
    free_kb = free.f_bavail * free.f_frsize // 1024
    with open(os.path.join(mount_dir, "filler"), "wb") as f:
        f.write(b"\0" * max(0, free_kb - filler_kb) * 1024)
    code, output = tool.tune(two.next, out)
    what = "a full disk with %d kB free" % filler_kb
    if code not in (0, 1):
        return "FAIL", "%s: exit %s:\n%s" % (what, code, output.strip()[-400:])
    if code == 1 and (out not in output or "internal error" in output):
        return "FAIL", "%s: exit 1 without naming a file in --out:\n%s" % (what, output.strip()[-400:])
    problem = check_whole(out, two, what)
    if problem:
        return "FAIL", problem
    if leftovers(out):
        return "FAIL", "%s: left %s" % (what, leftovers(out))
    os.remove(os.path.join(mount_dir, "filler"))
    return "ok", "exit %d" % code


def check_two_runs(tool, ws, gap):
    out = os.path.join(ws, "two-%g" % gap)
    long_job = small_job(ws, 3, budget=3000)
    first = subprocess.Popen([tool.path, "tune", long_job if gap == 0 else small_job(ws, 1), "--quiet", "--threads",
                              "1", "--out", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if gap == 0:
        deadline = time.time() + 30
        while time.time() < deadline and not (os.path.exists(out + "/.lock") and open(out + "/.lock").read()):
            time.sleep(0.005)
    else:
        time.sleep(gap)
    code, output = tool.tune(small_job(ws, 2), out)
    if gap == 0:
        first.send_signal(2)  # done: SIGINT writes its checkpoint and ends it
    first_code = first.wait(timeout=60)
    if gap == 0:
        if code != 2 or ("pid %d" % first.pid) not in output:
            return "FAIL", "second run on a locked --out: exit %s, expected 2 naming pid %d:\n%s" % (
                code, first.pid, output.strip()[-300:])
        return "ok", ""
    if code == 2 and ("pid %d" % first.pid) not in output:
        return "FAIL", "refused second run does not name pid %d: %s" % (first.pid, output.strip()[-300:])
    if first_code != 0 or code not in (0, 2):
        return "FAIL", "runs 0.3 s apart: exits %s and %s" % (first_code, code)
    if normalised_set(out) is None or leftovers(out):
        return "FAIL", "runs %g s apart: the set is not whole (%s)" % (gap, leftovers(out))
    return "ok", ""


def run(tool_path, sample=1, kills=8, report=print, timeout=60.0):
    """Runs every family; returns (runs, failures)."""
    tool = Tool(tool_path, timeout)
    step = max(1, sample)
    failures, counts = [], {}

    def record(family, outcome, detail):
        c = counts.setdefault(family, {"ok": 0, "skipped": 0, "FAIL": 0})
        c[outcome] += 1
        if detail and outcome == "ok":
            c.setdefault("notes", {}).setdefault(detail, 0)
            c["notes"][detail] += 1
        if outcome == "FAIL":
            failures.append("%s: %s" % (family, detail))

    for kind, where in special_cases()[::step]:
        record("special", *check_special(tool, kind, where))

    ws = tempfile.mkdtemp(prefix="ladrc-output-check-")
    try:
        two = TwoSets(tool, ws)
        for case in kill_cases(kills)[::step]:
            record("kill", *check_kill(tool, two, ws, case))

        mount_dir = os.path.join(ws, "tmpfs")
        os.mkdir(mount_dir)
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=160k", "tmpfs", mount_dir],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0
        if not mounted:
            report("output_check: full-disk family skipped: mount -t tmpfs is not permitted here")
            record("full-disk", "skipped", "")
        else:
            try:
                for filler_kb in list(range(4, 100, 8))[::step]:
                    record("full-disk", *check_full_disk(tool, two, ws, filler_kb, mount_dir))
            finally:
                subprocess.run(["umount", mount_dir])

        for gap in (0, 0.3):
            record("two-runs", *check_two_runs(tool, ws, gap))
    finally:
        shutil.rmtree(ws, ignore_errors=True)

    report("| output family | ok | skipped | failures | outcomes |")
    report("| --- | ---: | ---: | ---: | --- |")
    for family, c in counts.items():
        notes = ", ".join("%s: %d" % kv for kv in sorted(c.get("notes", {}).items()))
        report("| %s | %d | %d | %d | %s |" % (family, c["ok"], c["skipped"], c["FAIL"], notes))
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    return sum(c["ok"] + c["skipped"] + c["FAIL"] for c in counts.values()), len(failures)


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--tool", default=os.path.join(ROOT, "build/bin/ladrc-tune"))
    a.add_argument("--sample", type=int, default=1, help="every K-th case of each family")
    a.add_argument("--kills", type=int, default=8, help="kill -9 at random moments, this many runs")
    a.add_argument("--timeout", type=float, default=60.0, help="seconds a run may take (a hang fails)")
    opt = a.parse_args()
    tool = os.path.abspath(opt.tool)
    if not os.access(tool, os.X_OK):
        sys.exit("output_check: no tool at %s (build first, or give --tool)" % tool)
    runs, failures = run(tool, opt.sample, opt.kills, timeout=opt.timeout)
    print("%d output-safety cases, %d failures" % (runs, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
