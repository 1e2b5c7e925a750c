#!/usr/bin/env python3
"""Checks that every folder's C++ files include headers only from the folders it may depend on
(README "Layout"; issue 15). CMake's target links say what a folder may link; this says what
its sources may include, so a report file that reaches for distributed/ fails here even though
the header would compile. Exit 0 when every include is allowed, 1 with the offending lines."""
import pathlib
import re
import sys

# parallel/ (the one parallel loop) is the bottom layer: every folder may include it except
# control/, the installed runtime, which uses the standard library only.
BOTTOM = {"parallel"}

# folder -> folders its sources may include (besides its own). One way only: no folder lists
# a folder above it.
ALLOWED = {
    "parallel": set(),
    "control": set(),
    "plant": {"control"} | BOTTOM,
    "optimizer": BOTTOM,
    "distributed": BOTTOM,
    "simulation": {"plant", "control"} | BOTTOM,
    "objectives": {"simulation", "plant", "control"} | BOTTOM,
    "config": {"objectives", "simulation", "optimizer", "plant", "control"} | BOTTOM,
    "output": {"config", "simulation", "plant", "control"} | BOTTOM,
    "tuning": {"config", "output", "objectives", "simulation", "optimizer", "plant", "control"} | BOTTOM,
    "cluster": {"tuning", "config", "output", "objectives", "simulation", "optimizer", "plant", "control",
                "distributed"} | BOTTOM,
    "report": {"config", "output", "objectives", "simulation", "plant", "control"} | BOTTOM,
    "compare": {"config", "optimizer"} | BOTTOM,
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    bad = []
    for folder, allowed in ALLOWED.items():
        for path in sorted((root / folder).rglob("*.[ch]pp")):
            for number, line in enumerate(path.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if m and m.group(1) != folder and m.group(1) in ALLOWED and m.group(1) not in allowed:
                    bad.append(f"{path.relative_to(root)}:{number}: {folder}/ may not include {m.group(1)}/ ({line.strip()})")
    if bad:
        print("\n".join(bad))
        return 1
    print(f"layering_check: every include of {len(ALLOWED)} folders points down the layout")
    return 0


if __name__ == "__main__":
    sys.exit(main())
