"""How much memory loading a roadmap (and its labels) takes from Python, and that taking its
arrays takes none: the numbers docs/python.md quotes for a 64,000-vertex roadmap.

    PYTHONPATH=build/python /usr/bin/python3 tests/python/measure_load_memory.py R.roadmap [L.labels]

Prints the file sizes, the resident memory the process gains on load, and what it gains when
every view is taken and read end to end (summed) — then, for contrast, when one is copied.
"""

import sys
from pathlib import Path

import numpy as np

import privmap


def resident_bytes():
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


def mb(n):
    return f"{n / 1e6:.1f} MB"


def main(roadmap_file, labels_file=None):
    before = resident_bytes()
    roadmap = privmap.Roadmap.load(roadmap_file)
    loaded = resident_bytes()
    print(f"{roadmap}: file {mb(Path(roadmap_file).stat().st_size)}, "
          f"load +{mb(loaded - before)}")
    owners = [(roadmap, ["vertices", "offsets", "targets", "arc_lengths"])]
    if labels_file:
        labels = privmap.Labels.load(labels_file, roadmap)
        print(f"{labels}: file {mb(Path(labels_file).stat().st_size)}, "
              f"load +{mb(resident_bytes() - loaded)}")
        owners.append((labels, ["segments", "violating", "exposed_rays", "length", "violation"]))

    before_views = resident_bytes()
    held, total, checksum = [], 0, 0.0
    for owner, names in owners:
        for name in names:
            a = getattr(owner, name)
            assert a.base is owner and not a.flags.owndata and not a.flags.writeable, name
            held.append(a)
            total += a.nbytes
            checksum += float(a.sum())  # reads every element
    print(f"{len(held)} views over {mb(total)} taken and summed: "
          f"+{mb(resident_bytes() - before_views)} (sum {checksum:.6g})")
    before_copy = resident_bytes()
    copy = np.array(roadmap.targets) + 0  # a real copy, for contrast
    print(f"one copy of targets ({mb(copy.nbytes)}): +{mb(resident_bytes() - before_copy)}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
