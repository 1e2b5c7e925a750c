#!/usr/bin/env python3
"""Checks that every folder's C++ files include headers only from the folders it may depend on
(README "Layout"; issue 15). CMake's target links say what a folder may link; this says what
its sources may include, so a report file that reaches for distributed/ fails here even though
the header would compile. Exit 0 when every include is allowed, 1 with the offending lines."""
import pathlib
import re
import sys

# folder -> folders its sources may include (besides its own). One way only: no folder lists
# a folder above it.
ALLOWED = {
    "control": set(),
    "plant": {"control"},
    "optimizer": set(),
    "distributed": set(),
    "simulation": {"plant", "control"},
    "objectives": {"simulation", "plant", "control"},
    "config": {"objectives", "simulation", "optimizer", "plant", "control"},
    "output": {"config", "simulation", "plant", "control"},
    "tuning": {"config", "output", "objectives", "simulation", "optimizer", "plant", "control"},
    "cluster": {"tuning", "config", "output", "objectives", "simulation", "optimizer", "plant", "control",
                "distributed"},
    "report": {"config", "output", "objectives", "simulation", "plant", "control"},
    "compare": {"config", "optimizer"},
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
