#!/usr/bin/python3
"""Draw many figures in one Python start-up: what `privmap run` calls instead of one process
per figure, so the interpreter, matplotlib, pandas and the figure scripts load once (about 1.3 s
each time) for a whole run.

Input: JOBS_JSON, a JSON list of jobs, each {"script": "plot_sweep.py", "args": [...]}: a
figure script beside this one and the command line it would be given (its -o included).

Each job runs the script's main(args) in turn, exactly as `scripts/SCRIPT ARGS...` would: the
same figure, the same files, the same one-line errors on stderr. A job that fails (status 1, a
usage error, or an unexpected exception, reported as one line) does not stop the others, and
every job starts with matplotlib's figures closed. With --workers N (N > 1) the loaded process
forks N workers that take the jobs in turn as each finishes one, so the cores stay busy when one
figure is slow; a worker dies with the process that forked it.

Output: RESULTS_JSON, a JSON list in the order of the jobs, each {"status": N, "seconds": S},
written to a temporary file beside it and renamed into place once complete, so a reader never
sees half a list. The exit status is 0 when the results were written, whatever the jobs did;
1 when JOBS_JSON cannot be read or is not such a list.

Usage:
    scripts/plot_batch.py JOBS_JSON RESULTS_JSON [--workers N]
"""

from __future__ import annotations

import argparse
import ctypes
import importlib.util
import json
import multiprocessing
import os
import signal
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


MODULES: dict = {}  # script name -> its main, loaded before the workers fork


def run_job(job: dict) -> int:
    """One figure, as its script's command line would draw it; the exit status."""
    try:
        return int(script_main(job["script"], MODULES)(job["args"]) or 0)
    except SystemExit as stop:  # argparse's usage errors
        return stop.code if isinstance(stop.code, int) else 1
    except Exception as error:  # noqa: BLE001 - one job's bug must not lose the others
        print(f"{job['script']}: error: {type(error).__name__}: {error}", file=sys.stderr)
        return 1
    finally:
        plt.close("all")


def timed_job(job: dict) -> dict:
    start = time.monotonic()
    status = run_job(job)
    return {"status": status, "seconds": round(time.monotonic() - start, 3)}


def die_with_parent(parent: int) -> None:
    """A worker gets SIGKILL when the process that forked it ends (Linux's PR_SET_PDEATHSIG),
    so a killed run never leaves figure workers behind."""
    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # 1: PR_SET_PDEATHSIG
    if os.getppid() != parent:
        os._exit(1)


def draw_all(jobs: list[dict], workers: int) -> list[dict]:
    for job in jobs:  # load every script once, before forking, so the workers share them
        try:
            script_main(job["script"], MODULES)
        except Exception:  # noqa: BLE001 - reported by the job itself
            pass
    workers = min(workers, len(jobs))
    if workers <= 1:
        return [timed_job(job) for job in jobs]
    context = multiprocessing.get_context("fork")
    with context.Pool(workers, initializer=die_with_parent, initargs=(os.getpid(),)) as pool:
        return pool.map(timed_job, jobs, chunksize=1)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description="Draw many figures in one Python start-up.")
    parser.add_argument("jobs", type=Path, metavar="JOBS_JSON")
    parser.add_argument("results", type=Path, metavar="RESULTS_JSON")
    parser.add_argument("--workers", type=int, default=1, help="processes drawing at once")
    args = parser.parse_args(argv)
    try:
        jobs = load_jobs(args.jobs)
    except (OSError, ValueError) as error:
        print(f"plot_batch.py: error: {args.jobs}: {error}", file=sys.stderr)
        return 1
    results = draw_all(jobs, max(1, args.workers))
    partial = args.results.with_name(args.results.name + ".partial")
    partial.write_text(json.dumps(results) + "\n")
    os.replace(partial, args.results)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
