#!/usr/bin/env python3
"""The Python module's overhead against the CLI: the same decomposition (same input, settings
and output) as `sparsedg decompose` and through `sparsedg` in Python, runs interleaved, the
median of each. Two measures per data set:

  process   wall time of the whole process (Python: interpreter start, import of sparsedg and
            NumPy, about 0.1 s of CPU; CLI: the program), as a user runs either;
  in all    load + decompose + save inside the process (the CLI's own "N s in all"; Python's
            load_sequence, decompose, save timed around the calls);
  cpu       user + system CPU time of the whole process (less sensitive than wall time to other
            work on a shared machine, with --threads 1 most of all).

    scripts/bench_python.py [--build BUILD] [--repeats 3] [--data cyl5k,bone,face] [--threads N]

Prints one row per data set and measure: the median and the fastest run of the CLI and of
Python, and Python's overhead in per cent of each. On a shared machine the fastest run is the
steadier figure; --threads 1 keeps OpenMP's barriers out of the noise.
"""
import argparse
import os
import resource
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)

# name -> (input, CLI options, the same settings as Python keywords)
DATA = {
    "cyl5k": ("data/splocs-cyl5k/splocs-cyl5k.h5", ["--method", "vertex", "--compat", "-K", "50"],
              {"method": "vertex", "compat": True, "K": 50}),
    "bone": ("data/dembones-bone/dembones-bone.h5", ["-K", "10"], {"K": 10}),
    "face": ("data/ict-facehead/ict-facehead.h5", ["-K", "20"], {"K": 20}),
}

PYTHON_RUN = r"""
import sys, time
start = time.perf_counter()
import numpy, sparsedg  # numpy too: the module imports it at its first array
imported = time.perf_counter()
settings = eval(sys.argv[3])
result = sparsedg.decompose(sparsedg.load_sequence(sys.argv[1]), **settings)
result.save(sys.argv[2])
done = time.perf_counter()
print("in all %.6f import %.6f objective %.6f" % (done - imported, imported - start, result.objectives[-1]))
"""


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_cli(cli, path, options, out):
    cpu = children_cpu()
    start = time.perf_counter()
    done = subprocess.run([cli, "decompose", path, "-o", out, "-q", *options], capture_output=True, text=True, check=True)
    wall = time.perf_counter() - start
    cpu = children_cpu() - cpu
    in_all = float(re.search(r"([\d.]+) s in all", done.stdout).group(1))
    objective = float(re.search(r"objective ([\d.]+)", done.stdout).group(1))
    return wall, in_all, cpu, objective


def run_python(python, pythonpath, path, settings, out):
    env = dict(os.environ, PYTHONPATH=pythonpath)
    cpu = children_cpu()
    start = time.perf_counter()
    done = subprocess.run([python, "-c", PYTHON_RUN, path, out, repr(settings)], capture_output=True, text=True, check=True, env=env)
    wall = time.perf_counter() - start
    cpu = children_cpu() - cpu
    fields = done.stdout.split()
    return wall, float(fields[2]), cpu, float(fields[6])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(SOURCE, "build"))
    parser.add_argument("--python", default="/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--data", default="cyl5k,bone,face")
    parser.add_argument("--threads", type=int, default=0, help="threads of both (0: all cores, the default of both)")
    args = parser.parse_args()
    cli = os.path.join(args.build, "bin", "sparsedg")
    pythonpath = os.path.join(args.build, "python")
    print("%-6s %-8s %22s %22s %18s   %s" % ("data", "measure", "CLI s (median, min)", "Python s (median, min)",
                                         "overhead (median, min)", "objective (CLI / Python)"))
    with tempfile.TemporaryDirectory() as work:
        for name in args.data.split(","):
            relative, options, settings = DATA[name]
            if args.threads:
                options, settings = options + ["--threads", str(args.threads)], dict(settings, threads=args.threads)
            path = os.path.join(SOURCE, relative)
            cli_runs, python_runs = [], []
            for repeat in range(args.repeats):  # interleaved, in turn first: the machine's load falls on both alike
                runs = [lambda: cli_runs.append(run_cli(cli, path, options, os.path.join(work, "cli.h5"))),
                        lambda: python_runs.append(run_python(args.python, pythonpath, path, settings,
                                                              os.path.join(work, "python.h5")))]
                for run in runs if repeat % 2 == 0 else reversed(runs):
                    run()
            for i, measure in enumerate(("process", "in all", "cpu")):
                c = [statistics.median(r[i] for r in cli_runs), min(r[i] for r in cli_runs)]
                p = [statistics.median(r[i] for r in python_runs), min(r[i] for r in python_runs)]
                print("%-6s %-8s %10.3f %10.3f  %10.3f %10.3f  %7.1f%% %7.1f%%   %.6f / %.6f" % (
                    name, measure, c[0], c[1], p[0], p[1], 100 * (p[0] - c[0]) / c[0], 100 * (p[1] - c[1]) / c[1],
                    cli_runs[0][3], python_runs[0][3]), flush=True)


if __name__ == "__main__":
    main()
