#!/usr/bin/python3
"""The Dask farm through the workers' Python module against a charcoal process per chunk
(docs/performance.md, "Python"; docs/farm.md).

    PYTHONPATH=build/python python3 bench/bench_farm.py [--frames 12] [--size 960x540] [--chunk 2]

Writes a turntable of the bunny's G-buffers with `charcoal gbuffer`, starts a dask-scheduler and two
dask-worker processes on loopback (tests/farm/test_dask_farm.py's Cluster), and times, side by side in
one run: one `charcoal composite` over the whole range (no farm: the baseline), the farm --via process, and
the farm --via module. Prints each one's wall time and its ratio to the baseline, and checks that the
three wrote the same bytes. Not a test: timings vary with the machine.
"""
import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "farm"))
from test_dask_farm import Cluster, outputs  # noqa: E402  (the test's cluster, not a copy of it)

BUNNY = "/usr/share/glmark2/models/bunny.obj"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=12)
    parser.add_argument("--size", default="960x540")
    parser.add_argument("--chunk", type=int, default=2)
    parser.add_argument("--charcoal", default=str(ROOT / "build" / "bin" / "charcoal"))
    options = parser.parse_args()
    cli, frames = options.charcoal, f"1-{options.frames}"
    with tempfile.TemporaryDirectory(prefix="charcoal-bench-farm-") as scratch:
        work = Path(scratch)
        gbuffers = str(work / "gb" / "bunny.####.exr")
        subprocess.run([cli, "gbuffer", BUNNY, "--frames", frames, "--turntable", "--size", options.size, "-q",
                        "-o", gbuffers], check=True)
        # A warm pipeline cache for every path, as any second run has.
        subprocess.run([cli, "composite", gbuffers, "--frames", "1", "-q", "-o", str(work / "warm.png")],
                       check=True)
        times = {}
        start = time.perf_counter()
        subprocess.run([cli, "composite", gbuffers, "--frames", frames, "-q", "-o",
                        str(work / "one" / "bunny.####.png")], check=True)
        times["one charcoal composite, no farm"] = time.perf_counter() - start
        cluster = Cluster(work)
        try:
            for name in ("w1", "w2"):
                cluster.add_worker(name)
            cluster.wait_for_workers(2)
            driver = [sys.executable, str(ROOT / "tools" / "farm" / "charcoal_dask.py"), "--scheduler-file",
                      str(cluster.file), "--frames", frames, "--chunk", str(options.chunk), "--quiet"]
            for via, extra in (("process", ["--charcoal", cli]), ("module", [])):
                start = time.perf_counter()
                subprocess.run(driver + ["--via", via, *extra, "--", gbuffers, "-o", str(work / via / "bunny.####.png")],
                               check=True)
                times[f"farm --via {via}, 2 workers"] = time.perf_counter() - start
        finally:
            cluster.stop()
        same = outputs(work / "one") == outputs(work / "process") == outputs(work / "module")
    baseline = next(iter(times.values()))
    print(f"{options.frames} frames of {options.size}, chunks of {options.chunk}")
    print(f"  {'path':<36} {'wall s':>7} {'vs no farm':>11}")
    for label, seconds in times.items():
        print(f"  {label:<36} {seconds:7.2f} {seconds / baseline:10.2f}x")
    print(f"  the three wrote the same bytes: {'yes' if same else 'NO'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
