#!/usr/bin/python3
"""Plot how privmap's stages grow with the roadmap, from `privmap bench scale`'s report.

Input: the JSON report of `privmap bench scale [--large]` (a file, or - for stdin). It reads
`scale.sizes` (one row per roadmap size: vertices, build_seconds, label_seconds, sweep_seconds,
peak_memory_mb) and `scale.growth_exponent` (the fitted b of time ~ a N^b per stage).

Output: one figure (PNG or PDF by the extension) with two log-log panels over the vertex count:
the seconds of each stage (roadmap build, labels, sweep of 100 queries x 7 weights), each with
its fitted exponent in the legend, and the process's peak resident memory.
"""

import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STAGES = [("build_seconds", "roadmap build", "build"),
          ("label_seconds", "labels (rays, occlusion)", "label"),
          ("sweep_seconds", "sweep (100 queries x 7 weights)", "sweep")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", help="bench scale JSON report, or - for stdin")
    parser.add_argument("-o", "--output", required=True, help="figure file (.png or .pdf)")
    args = parser.parse_args()
    try:
        text = sys.stdin.read() if args.report == "-" else open(args.report).read()
        report = json.loads(text)
        scale = report["scale"]
        rows = scale["sizes"]
        exponents = scale["growth_exponent"]
        n = [r["vertices"] for r in rows]
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.exit(f"plot_scale.py: {args.report}: not a bench scale report ({e})")

    fig, (times, memory) = plt.subplots(1, 2, figsize=(9, 3.6))
    for key, label, stage in STAGES:
        times.loglog(n, [r[key] for r in rows], marker="o",
                     label=f"{label}: N^{exponents[stage]:.2f}")
    times.set_xlabel("roadmap vertices N")
    times.set_ylabel("seconds")
    times.legend(fontsize=8)
    times.grid(True, which="both", alpha=0.3)
    memory.loglog(n, [r["peak_memory_mb"] for r in rows], marker="o", color="grey")
    memory.set_xlabel("roadmap vertices N")
    memory.set_ylabel("peak memory (MB)")
    memory.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"{scale['scene']} - {scale['group']}, {scale['threads']} threads", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)


if __name__ == "__main__":
    main()
