#!/usr/bin/env python3
"""Broken jobs, scenarios and gains files, made by mutating the shipped configs, fed to every
subcommand that reads them (issue 10, "How it will be checked"; docs/hardening.md).

    scripts/mutation_check.py [--tool build/bin/ladrc-tune] [--sample K] [--jobs N] [--list]

Every value of configs/*.json, configs/scenarios/*.json and configs/gains/*.json is broken in
each of these ways, one at a time:

    delete      the key removed                      (refused unless the key is optional)
    type        a value of the wrong JSON type       (refused)
    null        null                                 (refused)
    unknown     an unknown key added to an object    (refused)
    literal     NaN, Infinity, -Infinity, 1e400, -1e400 in place of a number (refused)
    inverted    a stage given a [high, low] box for b0, w0, wc of its first loop (refused)
    enum        a string replaced by "bogus"         (refused unless the string is free text)
    negative    a positive number negated            (may be valid)
    zero        a non-zero number set to 0           (may be valid)
    huge        a number set to 1e300                (may be valid)
    truncated   the file cut at 1/7 ... 6/7 and one byte short; empty; not JSON (refused)

and each broken file goes where the tool reads such a file:

    job         validate JOB; tune JOB --out; compare JOB --out
    scenario    simulate SCENARIO --trace --metrics; report --scenarios DIR --out (the paper's
                scenarios, the ones report flies); and
                validate / tune / compare of a job that flies it (a shipped job naming it, or
                configs/quick.json with it as the first stage's first scenario)
    gains       simulate --gains; report --gains --out; validate / tune / compare of
                configs/quick.json with "initial_gains" naming it
    airframe    validate AIRFRAME; validate / tune / compare of a shipped job naming it (or
                configs/quick.json with "plant" naming it)
The real airframes' jobs, scenarios and gains (not the paper's) are sampled 4 times more
sparsely: they share the paper's readers.

A refusal must exit 2, name the broken file and the JSON pointer of the field (whole-file
breakage: the file), print no "internal error", and leave the workspace exactly as it was:
no output folder, trace, metrics or temporary file. A mutation a subcommand accepts is a
failure where the table above says "refused"; otherwise it is counted as accepted (and
listed with --list), and only validate and simulate, which are quick, run it (tune would
start tuning). Any exit code other than 0 and 2, and any run over --timeout seconds, fails.

Then the output families of scripts/output_check.py (special files as outputs, SIGKILL
between the renames, a full disk, two runs on one --out), sampled by the same --sample.

--sample K runs every K-th mutation of each file and kind (deterministic); the default, 1,
runs all of them. Exit status: 0 when nothing failed, 1 otherwise (each failure listed).
"""
import argparse
import concurrent.futures
import copy
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLACEHOLDER = "__MUTATION_LITERAL__"

# Strings that are free text (any value is valid): the mutation "enum" is then accepted.
FREE_TEXT_KEYS = {"name", "description", "title", "note", "notes", "header_namespace"}


def pointers(node, at=""):
    """(pointer, value, parent key) of every value, the root first."""
    yield at, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from pointers(v, at + "/" + k.replace("~", "~0").replace("/", "~1"))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from pointers(v, at + "/" + str(i))


def parts(pointer):
    return [p.replace("~1", "/").replace("~0", "~") for p in pointer.split("/")[1:]]


def locate(doc, pointer):
    """(container, key) of the value at pointer (pointer not the root)."""
    ps = parts(pointer)
    node = doc
    for p in ps[:-1]:
        node = node[int(p)] if isinstance(node, list) else node[p]
    last = ps[-1]
    return node, (int(last) if isinstance(node, list) else last)


def wrong_type(v):
    # A number is never put where an object was: a bare number is a valid reference (the
    # constant shorthand of reference signals).
    if isinstance(v, bool):
        return "true"
    if isinstance(v, (int, float)):
        return "7"
    if isinstance(v, str):
        return 7
    if isinstance(v, dict):
        return []
    if isinstance(v, list):
        return {}
    return 1


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


# Inside these sections of a gains file is what tune recorded about its run: shown, never read
# into gains, so anything there is accepted (the sections themselves must be objects).
GAINS_INFORMATIONAL = ("/provenance/", "/cost/", "/optimizer/", "/job/")


def mutations(text, free=lambda pointer: False):
    """(kind, pointer, must_refuse, broken text) of every mutation of a JSON file's text;
    `free(pointer)`: any value is valid there."""
    doc = json.loads(text)
    out = []

    def emit(kind, pointer, must, new_doc, literal=None):
        must = must and not free(pointer)
        t = json.dumps(new_doc, indent=2)
        if literal is not None:
            t = t.replace('"' + PLACEHOLDER + '"', literal)
        out.append((kind, pointer, must, t))

    def replaced(pointer, value):
        d = copy.deepcopy(doc)
        if pointer == "":
            return value
        c, k = locate(d, pointer)
        c[k] = value
        return d

    for p, v in pointers(doc):
        key = parts(p)[-1] if p else ""
        if p and isinstance(locate(doc, p)[0], dict):
            d = copy.deepcopy(doc)
            c, k = locate(d, p)
            del c[k]
            emit("delete", p, False, d)
        emit("type", p, True, replaced(p, wrong_type(v)))
        emit("null", p, True, replaced(p, None))
        if isinstance(v, dict):
            d = copy.deepcopy(doc)
            (locate(d, p)[0][locate(d, p)[1]] if p else d)["bogus_key"] = 1
            emit("unknown", p + "/bogus_key", True, d)
        if is_number(v):
            for lit in ("NaN", "Infinity", "-Infinity", "1e400", "-1e400"):
                emit("literal", p, True, replaced(p, PLACEHOLDER), lit)
            if v > 0:
                emit("negative", p, False, replaced(p, -v))
            if v != 0:
                emit("zero", p, False, replaced(p, 0))
            emit("huge", p, False, replaced(p, 1e300))
        if isinstance(v, str):
            emit("enum", p, key not in FREE_TEXT_KEYS and key != "cascade", replaced(p, "bogus"))
    # The shipped jobs search each stage's default box: give a stage an inverted one.
    for i, stage in enumerate(doc.get("stages", []) if isinstance(doc, dict) else []):
        loops = stage.get("loops") if isinstance(stage, dict) else None
        if not loops or not isinstance(loops[0], str):
            continue
        for param in ("b0", "w0", "wc"):
            d = copy.deepcopy(doc)
            d["stages"][i]["bounds"] = {loops[0]: {param: [50.0, 5.0]}}
            emit("inverted", "/stages/%d/bounds/%s/%s" % (i, loops[0], param), True, d)
    for k in range(1, 7):
        out.append(("truncated", None, True, text[: len(text) * k // 7]))
    out.append(("truncated", None, True, text[:-2]))  # the closing brace gone
    out.append(("truncated", None, True, ""))
    out.append(("truncated", None, True, "this is not JSON\n"))
    return out


def snapshot(root):
    """Every path under root with its size and mtime: what a refused run must leave alone."""
    state = {}
    for d, dirs, files in os.walk(root):
        for n in dirs + files:
            path = os.path.join(d, n)
            st = os.lstat(path)
            state[os.path.relpath(path, root)] = (st.st_size, st.st_mtime_ns)
    return state


class Checker:
    def __init__(self, tool, timeout):
        self.tool = tool
        self.timeout = timeout

    def run(self, ws, args):
        try:
            p = subprocess.run([self.tool] + args, cwd=ws, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=self.timeout, env=dict(os.environ, OMP_NUM_THREADS="1"))
            return p.returncode, p.stdout.decode("utf-8", "replace")
        except subprocess.TimeoutExpired:
            return None, "timed out after %g s" % self.timeout

    def check(self, ws, args, must, names, quick_only):
        """One subcommand on one broken file: (outcome, detail). outcome: refused, accepted, FAIL."""
        before = snapshot(ws)
        code, output = self.run(ws, args)
        after = snapshot(ws)
        cmd = " ".join(args)
        if code is None:
            return "FAIL", cmd + ": " + output
        if code == 2:
            missing = [n for n in names if n not in output]
            if missing:
                return "FAIL", "%s: exit 2 but the message does not name %s:\n%s" % (cmd, missing, output.strip())
            if "internal error" in output:
                return "FAIL", cmd + ": 'internal error' in a refusal:\n" + output.strip()
            if after != before:
                changed = sorted(set(after) ^ set(before)) or sorted(k for k in after if after[k] != before.get(k))
                return "FAIL", "%s: exit 2 but wrote or changed %s" % (cmd, changed)
            return "refused", ""
        if code == 0:
            if must:
                return "FAIL", "%s: accepted (exit 0)%s" % (cmd, (":\n" + output.strip()[:400]) if output.strip() else "")
            return "accepted", cmd
        return "FAIL", "%s: exit %d:\n%s" % (cmd, code, output.strip()[-1500:])


def workspace():
    ws = tempfile.mkdtemp(prefix="ladrc-mutation-")
    shutil.copytree(os.path.join(ROOT, "configs"), os.path.join(ws, "configs"))
    return ws


def jobs_naming(scenario_name, folder="scenarios/"):
    out = []
    for j in sorted(os.listdir(os.path.join(ROOT, "configs"))):
        if j.endswith(".json") and (folder + scenario_name) in open(os.path.join(ROOT, "configs", j)).read():
            out.append("configs/" + j)
    return out


def job_commands(job):
    return [["validate", job], ["tune", job, "--quiet", "--out", "out-tune"],
            ["compare", job, "--quiet", "--seeds", "1", "--budget", "20", "--optimizers", "pso", "--out", "out-compare"]]


def check_one(checker, kind_of_file, rel, kind, pointer, must, text):
    """Writes the broken file into a fresh workspace and runs every subcommand that reads it."""
    ws = workspace()
    try:
        base = os.path.basename(rel)
        names = [base] + ([pointer or "/"] if pointer is not None else [])
        if kind in ("delete", "zero", "negative", "huge"):
            # A deleted key is named by its pointer (required) or, when its absence breaks a
            # rule of the object it was in, by that object's; so is a value that is valid on
            # its own but breaks such a rule (a zeroed weight leaving a stage unscored). The
            # parent's pointer is a prefix of the key's, so naming either satisfies this.
            names = [base, pointer.rsplit("/", 1)[0] or "/"]
        commands = []  # (argv, names the message must contain)
        if kind_of_file == "job":
            target = rel
            commands = [(c, names) for c in job_commands(target)]
        elif kind_of_file == "scenario":
            target = rel
            commands.append((["simulate", target, "--quiet", "--trace", "trace.csv", "--metrics", "metrics.json"], names))
            # report flies the paper's section-4 scenarios (paper_<name>.json) only: the other
            # airframes' scenarios in the folder are not its to read.
            if base.startswith("paper_"):
                commands.append((["report", "--scenarios", "configs/scenarios", "--gnuplot", "/bin/false", "--quiet",
                                  "--out", "out-report"], names))
            jobs = jobs_naming(base)
            if not jobs:
                quick = json.load(open(os.path.join(ws, "configs/quick.json")))
                quick["stages"][0]["scenarios"][0] = "scenarios/" + base
                with open(os.path.join(ws, "configs/flies_it.json"), "w") as f:
                    json.dump(quick, f, indent=2)
                jobs = ["configs/flies_it.json"]
            for j in jobs[:1]:
                commands += [(c, names) for c in job_commands(j)]
        elif kind_of_file == "airframe":
            target = rel
            commands.append((["validate", target], names))
            jobs = jobs_naming("airframes/" + base, "")
            if not jobs:
                quick = json.load(open(os.path.join(ws, "configs/quick.json")))
                quick["plant"] = "airframes/" + base
                with open(os.path.join(ws, "configs/flies_on_it.json"), "w") as f:
                    json.dump(quick, f, indent=2)
                jobs = ["configs/flies_on_it.json"]
            for j in jobs[:1]:
                commands += [(c, names) for c in job_commands(j)]
        else:
            target = rel
            commands.append((["simulate", "configs/scenarios/paper_mass_plus30.json", "--quiet", "--gains", target,
                              "--trace", "trace.csv", "--metrics", "metrics.json"], names))
            commands.append((["report", "--gains", target, "--gnuplot", "/bin/false", "--quiet", "--out", "out-report"],
                             names))
            quick = json.load(open(os.path.join(ws, "configs/quick.json")))
            quick["initial_gains"] = os.path.relpath(target, "configs")
            with open(os.path.join(ws, "configs/starts_from_it.json"), "w") as f:
                json.dump(quick, f, indent=2)
            commands += [(c, names) for c in job_commands("configs/starts_from_it.json")]
        with open(os.path.join(ws, target), "w") as f:
            f.write(text)
        results = []
        for argv, want in commands:
            sub = argv[0]
            # An accepted mutation of a "may be valid" kind only goes to the quick subcommands:
            # tune, compare and report would run for real.
            if not must and sub in ("tune", "compare", "report") and any(r[1] == "accepted" for r in results):
                continue
            outcome, detail = checker.check(ws, argv, must, want, False)
            results.append((sub, outcome, detail))
            if outcome == "FAIL" and must and detail.find("accepted") >= 0 and sub == "validate":
                break  # the job would be tuned for real by the next commands
        return (kind_of_file, rel, kind, pointer, results)
    finally:
        shutil.rmtree(ws, ignore_errors=True)


def is_paper_family(rel):
    """The paper's own configs (its job, the quick job, its scenarios and gains)."""
    base = os.path.basename(rel)
    return base in ("paper.json", "quick.json", "paper_tuned.json", "hand_picked.json") or base.startswith("paper_")


def shipped():
    files = []
    for kind, folder in (("job", "configs"), ("scenario", "configs/scenarios"), ("gains", "configs/gains"),
                         ("airframe", "configs/airframes")):
        for n in sorted(os.listdir(os.path.join(ROOT, folder))):
            if n.endswith(".json"):
                files.append((kind, folder + "/" + n))
    return files


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--tool", default=os.path.join(ROOT, "build/bin/ladrc-tune"))
    a.add_argument("--sample", type=int, default=1, help="every K-th mutation of each file and kind")
    a.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a.add_argument("--timeout", type=float, default=120.0)
    a.add_argument("--list", action="store_true", help="also list every accepted mutation")
    opt = a.parse_args()
    tool = os.path.abspath(opt.tool)
    if not os.access(tool, os.X_OK):
        sys.exit("mutation_check: no tool at %s (build first, or give --tool)" % tool)
    checker = Checker(tool, opt.timeout)

    tasks = []
    for kind_of_file, rel in shipped():
        by_kind = {}
        free = {"gains": lambda p: p.startswith(GAINS_INFORMATIONAL),
                "airframe": lambda p: p.startswith("/sources/")}.get(kind_of_file, lambda p: False)
        for m in mutations(open(os.path.join(ROOT, rel)).read(), free):
            by_kind.setdefault(m[0], []).append(m)
        # The real airframes' jobs, scenarios and gains have the shape of the paper's and go
        # through the same readers: sampled four times more sparsely, so that the check stays
        # within CI's time (every airframe file itself is sampled like the paper's files).
        sample = max(1, opt.sample) * (1 if kind_of_file == "airframe" or is_paper_family(rel) else 4)
        for kind, ms in sorted(by_kind.items()):
            for m in ms[::sample]:
                tasks.append((kind_of_file, rel) + m)

    failures, counts, accepted = [], {}, []
    runs = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, opt.jobs)) as pool:
        for kind_of_file, rel, kind, pointer, results in pool.map(lambda t: check_one(checker, *t), tasks):
            for sub, outcome, detail in results:
                runs += 1
                key = (kind_of_file, kind)
                c = counts.setdefault(key, {"refused": 0, "accepted": 0, "FAIL": 0})
                c[outcome] += 1
                if outcome == "FAIL":
                    failures.append("%s %s %s [%s] %s" % (rel, kind, pointer, sub, detail))
                elif outcome == "accepted":
                    accepted.append("%s %s %s [%s]" % (rel, kind, pointer, sub))

    print("| file kind | mutation | runs refused | runs accepted | failures |")
    print("| --- | --- | ---: | ---: | ---: |")
    for (kf, k), c in sorted(counts.items()):
        print("| %s | %s | %d | %d | %d |" % (kf, k, c["refused"], c["accepted"], c["FAIL"]))
    if opt.list:
        for line in accepted:
            print("accepted: " + line)
    # The input families of issue 17 (scripts/input_attack_check.py), sampled the same way.
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import input_attack_check
    rows, attacks = input_attack_check.run_families(tool, opt.sample)
    for family, refused, skipped, failed in rows:
        print("input attacks, %s: %d refused, %d skipped, %d failures" % (family, refused, skipped, failed))
    failures += attacks
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    # The output families (special files, kills between the renames, a full disk, two runs on
    # one --out, scripts/output_check.py), sampled the same way.
    import output_check
    output_runs, output_failures = output_check.run(tool, opt.sample)
    print("%d mutations of %d files, %d subcommand runs, %d input attacks, %d failures; "
          "%d output-safety cases, %d failures" %
          (len(tasks), len(shipped()), runs, sum(r[1] + r[2] + r[3] for r in rows), len(failures), output_runs,
           output_failures))
    return 1 if failures or output_failures else 0


if __name__ == "__main__":
    sys.exit(main())
