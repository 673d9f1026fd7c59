#!/usr/bin/python3
"""The Python module against the command line on small frames (docs/performance.md, "Python").

    PYTHONPATH=build/python python3 bench/bench_python.py [--frames 100] [--size 64x48]

Writes a G-buffer of the bunny with `charcoal gbuffer`, then, side by side in one run:
  cli        `charcoal composite G.exr -o OUT.png` run once per image (a process, a device, the
             pipelines from the on-disk cache, each time)
  module     Renderer.composite(G.exr) + write_png per image, through one Renderer made beforehand
  startup    `charcoal --version` once per image: what starting the process alone costs
and prints each one's milliseconds per image and the ratio of cli to module. The module's pictures are
checked to be the command line's bytes. Not a test: timings vary with the machine.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import charcoal

ROOT = Path(__file__).resolve().parents[1]
BUNNY = Path("/usr/share/glmark2/models/bunny.obj")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--size", default="64x48")
    parser.add_argument("--charcoal", default=str(ROOT / "build" / "bin" / "charcoal"))
    options = parser.parse_args()
    cli = options.charcoal
    with tempfile.TemporaryDirectory(prefix="charcoal-bench-python-") as scratch:
        scratch = Path(scratch)
        gbuffer = scratch / "g.exr"
        subprocess.run([cli, "gbuffer", BUNNY, "-o", gbuffer, "--size", options.size, "--quiet"], check=True)
        # Both start from a warm on-disk pipeline cache, as a second run of either would.
        subprocess.run([cli, "composite", gbuffer, "-o", scratch / "warm.png", "--quiet"], check=True)

        def timed(label, each):
            start = time.perf_counter()
            for i in range(options.frames):
                each(i)
                if i % 10 == 9:
                    print(f"\r{label}: {i + 1}/{options.frames}", end="", file=sys.stderr, flush=True)
            print(file=sys.stderr)
            return (time.perf_counter() - start) * 1000 / options.frames

        startup_ms = timed("startup", lambda i: subprocess.run([cli, "--version"], check=True,
                                                                stdout=subprocess.DEVNULL))
        cli_ms = timed("cli", lambda i: subprocess.run(
            [cli, "composite", gbuffer, "-o", scratch / f"cli.{i:04d}.png", "--quiet"], check=True))
        made = time.perf_counter()
        renderer = charcoal.Renderer()
        renderer_ms = (time.perf_counter() - made) * 1000
        module_ms = timed("module", lambda i: charcoal.write_png(scratch / f"module.{i:04d}.png",
                                                                 renderer.composite(gbuffer)))
        same = all((scratch / f"cli.{i:04d}.png").read_bytes() == (scratch / f"module.{i:04d}.png").read_bytes()
                   for i in range(options.frames))
    print(f"{options.frames} composites of the bunny's {options.size} G-buffer on {renderer.device_name}")
    print(f"  {'path':<40} {'ms/image':>9} {'vs module':>10}")
    for label, ms in (("module: one Renderer, composite+write_png", module_ms),
                      ("cli: charcoal composite per image", cli_ms),
                      ("startup: charcoal --version per image", startup_ms)):
        print(f"  {label:<40} {ms:9.2f} {ms / module_ms:9.1f}x")
    print(f"  the Renderer itself (device, once): {renderer_ms:.0f} ms")
    print(f"  module pictures are the command line's bytes: {'yes' if same else 'NO'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
