#!/usr/bin/python3
"""tools/farm/charcoal_dask.py on a real Dask cluster: a dask-scheduler and two dask-worker processes on
loopback, started and stopped by this test (every wait bounded; everything it started is killed on the way
out, whatever happens).

    test_dask_farm.py CHARCOAL DRIVER WORK_DIR

Checks, on a G-buffer sequence made by `charcoal gbuffer`:
  1. the farm's outputs are byte-identical to one `charcoal composite` over the whole range, with every
     chunk failing once on the way (a wrapper) and so retried;
  2. run again, it resumes: every frame is skipped, no output rewritten;
  3. a worker killed (SIGKILL) while compositing a chunk loses no frame, and its charcoal dies with it;
  4. a chunk failing on every attempt makes the run exit 1 naming it;
  5. through the workers' Python module (--via module, the default; PYTHONPATH in this test's environment
     reaches the workers), the outputs are the same bytes, a second run skips every frame, no charcoal
     process is started, and a malformed flag stops the run with the command line's message.
Checks 1-4 run --via process (a charcoal per chunk), whose wrappers and children they need.
"""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

FRAMES = "1-8"
BUNNY = "/usr/share/glmark2/models/bunny.obj"
STEP_TIMEOUT = 120  # seconds for any one command; ctest's own TIMEOUT bounds the whole


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr, flush=True)
    raise SystemExit(1)


def check(condition, message):
    if not condition:
        fail(message)


def run(command, expect=0, **kwargs):
    started = time.monotonic()
    done = subprocess.run(command, capture_output=True, text=True, timeout=STEP_TIMEOUT, **kwargs)
    seconds = time.monotonic() - started
    if expect is not None and done.returncode != expect:
        fail(f"{' '.join(map(str, command))} exited {done.returncode}, expected {expect}\n"
             f"stdout: {done.stdout}\nstderr: {done.stderr}")
    print(f"ran ({seconds:.1f} s): {' '.join(map(str, command))[:160]}", flush=True)
    return done


def outputs(directory):
    return {p.name: p.read_bytes() for p in sorted(Path(directory).glob("*.png"))}


def children_of(pid):
    """The processes pid started, from /proc (every thread's children: the worker runs tasks on threads)."""
    found = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            found += [int(c) for c in (task / "children").read_text().split()]
        except OSError:
            pass
    return found


def alive(pid):
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        return state != "Z"
    except OSError:
        return False


class Cluster:
    """One scheduler and its workers on 127.0.0.1, each a process of ours."""

    def __init__(self, work):
        self.work = work
        self.file = work / "scheduler.json"
        self.processes = []
        self.workers = {}
        self.start(["dask-scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                    "--scheduler-file", str(self.file)], "scheduler")
        deadline = time.monotonic() + 60
        while not (self.file.exists() and self.file.stat().st_size > 0):
            check(time.monotonic() < deadline, "dask-scheduler wrote no scheduler file within 60 s")
            check(self.processes[0].poll() is None, "dask-scheduler exited: see scheduler.log")
            time.sleep(0.2)
        print(f"scheduler at {json.loads(self.file.read_text())['address']}", flush=True)

    def start(self, command, name):
        log = open(self.work / f"{name}.log", "w")
        # The workers inherit PYTHONPATH, which reaches the charcoal module of the build tree (ctest sets it).
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                   env=os.environ.copy())
        self.processes.append(process)
        return process

    def add_worker(self, name):
        # --no-nanny: the process started is the one running the tasks, so killing it kills a worker
        # mid-task (a nanny would only restart it).
        self.workers[name] = self.start(
            ["dask-worker", "--scheduler-file", str(self.file), "--nthreads", "1", "--no-nanny",
             "--no-dashboard", "--name", name, "--local-directory", str(self.work / name),
             "--death-timeout", "60"], name)

    def wait_for_workers(self, count):
        from distributed import Client
        with Client(scheduler_file=str(self.file), timeout=60) as client:
            client.wait_for_workers(count, timeout=60)

    def stop(self):
        for process in reversed(self.processes):
            if process.poll() is None:
                process.terminate()
        for process in reversed(self.processes):
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


def main(charcoal, driver, work):
    work = Path(work)
    subprocess.run(["rm", "-rf", str(work)], check=True)
    work.mkdir(parents=True)
    gbuffers = work / "gb" / "bunny.####.exr"
    run([charcoal, "gbuffer", BUNNY, "--frames", FRAMES, "--turntable", "--size", "128x96", "-q", "-o",
         str(gbuffers)])
    run([charcoal, "composite", str(gbuffers), "--frames", FRAMES, "-q", "-o", str(work / "one" / "bunny.####.png")])
    reference = outputs(work / "one")
    check(len(reference) == 8, f"one process wrote {len(reference)} frames, expected 8")

    # Fails each chunk's first attempt (a marker file per chunk), then runs charcoal: every chunk retried.
    flaky = work / "fail-once.sh"
    flaky.write_text(f"""#!/bin/sh
marker="{work}/failed-once.$(echo "$@" | md5sum | cut -c1-12)"
if [ ! -e "$marker" ]; then : > "$marker"; echo "charcoal: error: a flaky disk (test)" >&2; exit 1; fi
exec "{charcoal}" "$@"
""")
    flaky.chmod(0o755)

    cluster = Cluster(work)
    try:
        cluster.add_worker("w1")
        cluster.add_worker("w2")
        cluster.wait_for_workers(2)
        farm = [sys.executable, driver, "--scheduler-file", str(cluster.file), "--frames", FRAMES,
                "--timeout", "100"]

        # 1. Byte-identical, every chunk retried once.
        out = work / "farm" / "bunny.####.png"
        done = run(farm + ["--chunk", "2", "--via", "process", "--charcoal", str(flaky), "--", str(gbuffers), "-o", str(out)])
        check(done.stdout.count("retrying chunk") == 4, f"expected 4 retries:\n{done.stdout}")
        check("progress: 100% (8/8)" in done.stdout, f"no final progress line:\n{done.stdout}")
        check(outputs(work / "farm") == reference, "the farm's frames differ from one process's")
        # Issue #28: a successful run printed asyncio's "Future exception was never retrieved ...
        # TimeoutError" as the client closed.
        for stray in ("never retrieved", "Traceback"):
            check(stray not in done.stderr, f"a successful run printed '{stray}':\n{done.stderr}")
        print("1. byte-identical to one process, 4 chunks retried", flush=True)

        # 2. Resumes: every frame skipped, nothing rewritten.
        stamps = {p.name: p.stat().st_mtime_ns for p in (work / "farm").glob("*.png")}
        done = run(farm + ["--chunk", "4", "--via", "process", "--charcoal", charcoal, "--", str(gbuffers), "-o", str(out)])
        for stray in ("never retrieved", "Traceback"):
            check(stray not in done.stderr, f"a successful run printed '{stray}':\n{done.stderr}")
        check({p.name: p.stat().st_mtime_ns for p in (work / "farm").glob("*.png")} == stamps,
              "a run over complete outputs rewrote some")
        print("2. a second run skips every frame", flush=True)

        # 3. A worker killed mid-chunk: no frame lost.
        out = work / "killed" / "bunny.####.png"
        driver_run = subprocess.Popen(
            farm + ["--chunk", "1", "--via", "process", "--charcoal", charcoal, "--", str(gbuffers), "-o", str(out)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        cluster.processes.append(driver_run)
        victim = cluster.workers["w1"]
        deadline = time.monotonic() + 60
        composite = None
        while composite is None:
            check(time.monotonic() < deadline, "worker w1 ran no chunk within 60 s")
            check(driver_run.poll() is None, "the run ended before w1 ran a chunk")
            for child in children_of(victim.pid):
                try:
                    if b"composite" in Path(f"/proc/{child}/cmdline").read_bytes():
                        composite = child
                except OSError:  # it ended between the listing and the read
                    pass
            time.sleep(0.01)  # a chunk of one small frame lasts a few tenths of a second
        victim.kill()
        victim.wait(timeout=10)
        deadline = time.monotonic() + 10
        while alive(composite):
            check(time.monotonic() < deadline, f"charcoal {composite} outlived its killed worker by 10 s")
            time.sleep(0.05)
        print(f"3. killed w1 (pid {victim.pid}) while its charcoal (pid {composite}) ran; it died too", flush=True)
        stdout, stderr = driver_run.communicate(timeout=STEP_TIMEOUT)
        check(driver_run.returncode == 0, f"the run with a killed worker exited {driver_run.returncode}:\n"
                                          f"{stdout}\n{stderr}")
        check(outputs(work / "killed") == reference, "frames lost or different after a worker was killed")
        leftovers = [p.name for p in (work / "killed").iterdir() if ".tmp-" in p.name]
        check(not leftovers, f"temporaries left behind: {leftovers}")
        print("3. every frame there and byte-identical after the kill", flush=True)

        # 4. A chunk failing on every attempt: exit 1, named.
        done = run(farm + ["--chunk", "4", "--retries", "1", "--via", "process", "--charcoal", "/bin/false", "--", str(gbuffers),
                           "-o", str(work / "never" / "bunny.####.png")], expect=1)
        check("chunk 1-4 failed after 2 attempt(s): charcoal exited with 1" in done.stderr, done.stderr)
        check("chunk 5-8 failed after 2 attempt(s)" in done.stderr, done.stderr)
        print("4. a chunk failing every attempt makes the run exit 1 naming it", flush=True)

        # 5. Through the workers' module: the same bytes, resumable, no process per chunk, usage errors said.
        out = work / "module" / "bunny.####.png"
        module_run = subprocess.Popen(farm + ["--chunk", "2", "--", str(gbuffers), "-o", str(out)],
                                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        cluster.processes.append(module_run)
        started = set()
        while module_run.poll() is None:  # the workers start no charcoal process of their own
            for worker in cluster.workers.values():
                if worker.poll() is None:
                    started.update(children_of(worker.pid))
            time.sleep(0.01)
        stdout, stderr = module_run.communicate(timeout=STEP_TIMEOUT)
        check(module_run.returncode == 0, f"--via module exited {module_run.returncode}:\n{stdout}\n{stderr}")
        check("through the workers' charcoal module" in stdout, stdout)
        check(not started, f"the module's workers started processes {sorted(started)}")
        check(outputs(work / "module") == reference, "the module's frames differ from one process's")
        stamps = {p.name: p.stat().st_mtime_ns for p in (work / "module").glob("*.png")}
        done = run(farm + ["--chunk", "4", "--", str(gbuffers), "-o", str(out)])
        check("8 frames: 8 done or skipped" in done.stdout, done.stdout)
        check({p.name: p.stat().st_mtime_ns for p in (work / "module").glob("*.png")} == stamps,
              "a module run over complete outputs rewrote some")
        done = run(farm + ["--chunk", "4", "--", str(gbuffers), "-o", str(work / "bad" / "b.####.png"), "--ratio",
                           "7"], expect=64)
        check("--ratio = 7 is out of range [0, 1]" in done.stderr, done.stderr)
        print("5. through the module: byte-identical, resumable, no processes, usage errors stop", flush=True)
    finally:
        cluster.stop()
    print("PASS", flush=True)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        sys.exit(64)
    main(*sys.argv[1:])
