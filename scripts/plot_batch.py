#!/usr/bin/python3
"""Draw many figures in one Python process: what `privmap run` calls instead of one process
per figure, so the interpreter and matplotlib start once (about 1.3 s each) for a whole run.

Input: JOBS_JSON, a JSON list of jobs, each {"script": "plot_sweep.py", "args": [...]}: a
figure script beside this one and the command line it would be given (its -o included).

Each job runs the script's main(args) in turn, exactly as `scripts/SCRIPT ARGS...` would: the
same figure, the same files, the same one-line errors on stderr. A job that fails (status 1, a
usage error, or an unexpected exception, reported as one line) does not stop the others, and
every job starts with matplotlib's figures closed.

Output: RESULTS_JSON, a JSON list in the order of the jobs, each {"status": N, "seconds": S},
written to a temporary file beside it and renamed into place once complete, so a reader never
sees half a list. The exit status is 0 when the results were written, whatever the jobs did;
1 when JOBS_JSON cannot be read or is not such a list.

Usage:
    scripts/plot_batch.py JOBS_JSON RESULTS_JSON
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
import time
from pathlib import Path

HERE = Path(os.path.realpath(__file__)).parent
# The plotting package sits beside this script, wherever it is run from.
sys.path.insert(0, str(HERE))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load_jobs(path: Path) -> list[dict]:
    """The job list, checked: a list of {"script": name beside this file, "args": [str]}."""
    jobs = json.loads(path.read_text())
    if not isinstance(jobs, list):
        raise ValueError("not a JSON list of jobs")
    for i, job in enumerate(jobs):
        script, args = job.get("script"), job.get("args")
        if (not isinstance(script, str) or "/" in script or not (HERE / script).is_file()
                or not isinstance(args, list) or not all(isinstance(a, str) for a in args)):
            raise ValueError(f"job {i}: needs a figure script beside plot_batch.py and string args")
    return jobs


def script_main(script: str, modules: dict):
    """The script's main function, its module imported once (not as __main__)."""
    if script not in modules:
        name = "privmap_" + script.removesuffix(".py")
        spec = importlib.util.spec_from_file_location(name, HERE / script)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        modules[script] = module.main
    return modules[script]


def run_job(job: dict, modules: dict) -> int:
    """One figure, as its script's command line would draw it; the exit status."""
    try:
        return int(script_main(job["script"], modules)(job["args"]) or 0)
    except SystemExit as stop:  # argparse's usage errors
        return stop.code if isinstance(stop.code, int) else 1
    except Exception as error:  # noqa: BLE001 - one job's bug must not lose the others
        print(f"{job['script']}: error: {type(error).__name__}: {error}", file=sys.stderr)
        return 1
    finally:
        plt.close("all")


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: plot_batch.py JOBS_JSON RESULTS_JSON", file=sys.stderr)
        return 2
    jobs_file, results_file = Path(argv[0]), Path(argv[1])
    try:
        jobs = load_jobs(jobs_file)
    except (OSError, ValueError) as error:
        print(f"plot_batch.py: error: {jobs_file}: {error}", file=sys.stderr)
        return 1
    modules: dict = {}
    results = []
    for job in jobs:
        start = time.monotonic()
        status = run_job(job, modules)
        results.append({"status": status, "seconds": round(time.monotonic() - start, 3)})
    partial = results_file.with_name(results_file.name + ".partial")
    partial.write_text(json.dumps(results) + "\n")
    os.replace(partial, results_file)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
