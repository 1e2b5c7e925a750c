#!/usr/bin/env python3
"""The deviation a rotor fault causes, isolated from noise and tracking lag (docs/fault_tolerance.md).

Flies SCENARIO twice with `ladrc-tune simulate --trace`: as given, and with its "faults"
removed (same name, so the same noise realisation). The difference of the two true positions
after the first fault is what the fault did. Prints its peak, its RMS from the fault to the
end, and the time after the fault from which it stays below THRESHOLD metres.

usage: scripts/fault_effect.py LADRC_TUNE SCENARIO.json [simulate options ...] [--threshold M]
"""
import csv, json, math, os, subprocess, sys, tempfile


def trace(cli, scenario, options, path):
    subprocess.run([cli, "simulate", scenario, "--quiet", "--trace", path] + options, check=True)
    with open(path) as f:
        # The trace's leading '#' lines carry the plant's parameters, not rows.
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main():
    args = sys.argv[1:]
    threshold = 0.005
    if "--threshold" in args:
        i = args.index("--threshold")
        threshold = float(args[i + 1])
        del args[i:i + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    cli, scenario, options = args[0], args[1], args[2:]
    with open(scenario) as f:
        spec = json.load(f)
    faults = [f for f in spec.get("faults", []) if f.get("alpha", 1.0) != 1.0]
    if not faults:
        sys.exit(scenario + ": no fault to isolate")
    fault_time = min(f.get("start", 0.0) for f in faults)
    spec.setdefault("name", os.path.splitext(os.path.basename(scenario))[0])
    spec["faults"] = []
    with tempfile.TemporaryDirectory() as tmp:
        healthy_path = os.path.join(tmp, "healthy.json")
        with open(healthy_path, "w") as f:
            json.dump(spec, f)
        faulty = trace(cli, scenario, options, os.path.join(tmp, "faulty.csv"))
        healthy = trace(cli, healthy_path, options, os.path.join(tmp, "healthy.csv"))
    peak, peak_at, sq, n, last_above = 0.0, None, 0.0, 0, None
    for a, b in zip(faulty, healthy):
        t = float(a["t"])
        if t < fault_time - 1e-9:
            continue
        d = math.sqrt(sum((float(a[c]) - float(b[c])) ** 2 for c in ("x", "y", "z")))
        if d > peak:
            peak, peak_at = d, t - fault_time
        sq += d * d
        n += 1
        if d >= threshold:
            last_above = t
    ts = float(faulty[1]["t"]) - float(faulty[0]["t"])
    ended_above = last_above is not None and last_above >= float(faulty[-1]["t"]) - 1e-9
    below = ("never above" if last_above is None else "never (above at the end)" if ended_above
             else "%.2f s" % (last_above + ts - fault_time))
    print("fault-induced position deviation after t = %g s: peak %.4g m (%.2f s after), RMS %.4g m, below %g m for good after %s"
          % (fault_time, peak, peak_at, math.sqrt(sq / n), threshold, below))


if __name__ == "__main__":
    main()
