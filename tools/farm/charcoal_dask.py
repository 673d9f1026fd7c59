#!/usr/bin/python3
"""Composites a frame sequence on a Dask distributed cluster (docs/farm.md).

    charcoal_dask.py --scheduler tcp://farm:8786 --frames 1-240 --chunk 10 -- \\
        'renders/shot.####.exr' -o 'out/shot.####.png' [any charcoal composite flag]

Splits --frames into chunks of --chunk frames, runs `charcoal composite ... --frames CHUNK --skip-existing`
once per chunk on the cluster's workers, and prints one progress line per finished chunk. With --via module
(the default) a worker runs its chunks in its own process through the Python module, on one
charcoal.Renderer it keeps for its lifetime (docs/python.md: Renderer.run): no process and no Vulkan device
started per chunk. With --via process it starts `charcoal` (--charcoal) once per chunk. Each frame's
output depends only on its input and the flags, so the chunks' outputs are byte-identical to one process
running the whole range. A chunk whose worker dies is given to another worker by Dask itself; a chunk that
fails (a non-zero exit, or Dask giving up on it) is submitted again up to --retries times, and since every
chunk runs with --skip-existing (charcoal's outputs are atomic, so an existing one is complete) a retry, or
the whole command run again after a crash, only redoes the frames not yet written. A usage error (exit 64)
is the same on every worker: the run stops at once.

Workers must see the same paths (a shared file system) and import charcoal (--via module: installed, or on
the workers' PYTHONPATH) or run it (--via process: --charcoal; the default is the `charcoal` on the
worker's PATH). A module worker runs one chunk at a time, its messages taken from its stdout and stderr
while the chunk runs; a process worker's chunk that is killed with its worker takes its charcoal with it,
which removes its temporary files, where a module worker killed outright (SIGKILL) may leave one
temporary file (never an output) behind. Exit status: 0 every frame written or skipped, 1 a chunk failed after its
retries (or the scheduler could not be reached, or --timeout passed), 64 a malformed argument.
"""
import argparse
import signal
import sys
import time

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 64
# charcoal's own limit (offline/frames/frame_sequence.cpp, kMaxFramesInList); a bigger list is a typo.
MAX_FRAMES = 1_000_000


class UsageError(Exception):
    pass


def parse_frames(text):
    """The frames of charcoal's --frames syntax (7, 1-100, 1-100x4, -5--1, 1..100; comma-separated), in
    order, each once: the same list `charcoal composite --frames` would draw."""

    def bad(item, why):
        return UsageError(f"--frames '{text}': '{item}' {why}; expected frames and ranges such as 1-100, "
                          "1-100x4 or 1,5,10-20")

    def number(word, item):
        try:
            return int(word, 10)
        except ValueError:
            raise bad(item, "is not a whole number") from None

    frames, seen = [], set()
    for item in text.split(","):
        if not item:
            raise bad(item, "is an empty item")
        spec, _, step_text = item.partition("x")
        if "x" in item and not step_text:
            raise bad(item, "ends in 'x' without a step (1-100x4: every 4th)")
        # A range's dash is the first one after the first character (which may be a minus sign).
        dots = spec.find("..")
        dash = spec.find("-", 1)
        if dots > 0:
            first, last = spec[:dots], spec[dots + 2:]
        elif dash > 0:
            first, last = spec[:dash], spec[dash + 1:]
        else:
            if step_text:
                raise bad(item, "has a step but is not a range")
            first = last = spec
        first, last = number(first, item), number(last, item)
        if last < first:
            raise bad(item, "runs backwards")
        step = number(step_text, item) if step_text else 1
        if step <= 0:
            raise bad(item, "has a step that is not a positive whole number")
        if (last - first) // step + 1 + len(frames) > MAX_FRAMES:
            raise UsageError(f"--frames '{text}' lists more than {MAX_FRAMES} frames")
        for frame in range(first, last + 1, step):
            if frame not in seen:
                seen.add(frame)
                frames.append(frame)
    return frames


def frames_text(frames):
    """A chunk as charcoal's --frames: runs of consecutive frames as ranges, '1-10,13,20-22'."""
    items, start = [], 0
    for i in range(1, len(frames) + 1):
        if i == len(frames) or frames[i] != frames[i - 1] + 1:
            first, last = frames[start], frames[i - 1]
            items.append(str(first) if first == last else f"{first}-{last}")
            start = i
    return ",".join(items)


def run_chunk(charcoal, composite_args, frames):
    """On a worker: one `charcoal composite` over the chunk. Returns its exit code and output."""
    import ctypes as worker_ctypes
    import signal as worker_signal
    import subprocess as worker_subprocess

    from distributed import get_worker

    def die_with_the_worker():
        # PR_SET_PDEATHSIG: a worker killed outright (SIGKILL, a lost machine's OOM killer) takes its
        # charcoal with it, which then removes its temporaries (SIGTERM), rather than leaving an orphan
        # writing the outputs the chunk's retry is writing too.
        worker_ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, int(worker_signal.SIGTERM))

    command = [charcoal, "composite", *composite_args, "--frames", frames, "--skip-existing", "--progress",
               "lines"]
    done = worker_subprocess.run(command, stdin=worker_subprocess.DEVNULL, capture_output=True, text=True,
                                 preexec_fn=die_with_the_worker)
    return {"code": done.returncode, "out": done.stdout, "err": done.stderr, "worker": get_worker().name}


def run_chunk_in_module(composite_args, frames):
    """On a worker: the chunk through the Python module, on the worker's own charcoal.Renderer (made at its
    first chunk, kept while the worker lives). Returns what run_chunk returns."""
    import os as worker_os
    import tempfile as worker_tempfile
    import threading as worker_threading

    from distributed import get_worker

    worker = get_worker()
    state = getattr(worker, "charcoal_farm", None)
    if state is None:
        try:
            import charcoal
        except ImportError as error:
            return {"code": EXIT_USAGE, "out": "", "worker": worker.name,
                    "err": f"charcoal_dask: error: the worker cannot import the charcoal module ({error}): "
                           "install it (docs/python.md) or put it on the workers' PYTHONPATH, or run with "
                           "--via process"}
        state = worker.charcoal_farm = {"renderer": charcoal.Renderer(), "lock": worker_threading.Lock()}
    # The command prints on the process's descriptors 1 and 2: they go to files while the chunk runs, one
    # chunk at a time, so its messages come back with it as a process's would.
    with state["lock"], worker_tempfile.TemporaryFile() as out, worker_tempfile.TemporaryFile() as err:
        saved = [worker_os.dup(1), worker_os.dup(2)]
        try:
            worker_os.dup2(out.fileno(), 1)
            worker_os.dup2(err.fileno(), 2)
            code = state["renderer"].run("composite", *composite_args, "--frames", frames, "--skip-existing",
                                         "--progress", "lines")
        finally:
            for descriptor, original in zip((1, 2), saved):
                worker_os.dup2(original, descriptor)
                worker_os.close(original)
        texts = []
        for captured in (out, err):
            captured.seek(0)
            texts.append(captured.read().decode(errors="replace"))
    return {"code": code, "out": texts[0], "err": texts[1], "worker": worker.name}


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        prog="charcoal_dask.py",
        description="Composite a frame sequence with charcoal on a Dask distributed cluster.",
        epilog="Everything after -- goes to `charcoal composite` (INPUT, -o OUTPUT, any flag but --frames).")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", help="the scheduler's address, e.g. tcp://farm:8786")
    where.add_argument("--scheduler-file", help="the JSON file dask-scheduler --scheduler-file wrote")
    parser.add_argument("--frames", required=True, help="the frames, as charcoal's --frames: 1-240, 1-240x2, ...")
    parser.add_argument("--chunk", type=int, default=10, help="frames per task [default 10]")
    parser.add_argument("--retries", type=int, default=2, help="times a failed chunk is submitted again [default 2]")
    parser.add_argument("--via", choices=("module", "process"), default="module",
                        help="module: each worker runs its chunks through the charcoal Python module on one "
                             "Renderer it keeps; process: one charcoal process per chunk [default module]")
    parser.add_argument("--charcoal", help="--via process: charcoal on the workers [default: from PATH]")
    parser.add_argument("--timeout", type=float, default=0,
                        help="give up after this many seconds, waiting for workers included [default: never]")
    parser.add_argument("-q", "--quiet", action="store_true", help="print only errors")
    parser.add_argument("composite", nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
    try:
        options = parser.parse_args(argv)
    except SystemExit as exit:
        # argparse's own usage error is 2, which charcoal keeps for "no Vulkan device".
        raise SystemExit(EXIT_USAGE if exit.code else EXIT_OK)
    args = options.composite[1:] if options.composite[:1] == ["--"] else options.composite
    if not args:
        raise UsageError("no charcoal composite arguments: give them after --, e.g. -- 'in.####.exr' -o "
                         "'out/####.png'")
    if any(a == "--frames" or a.startswith("--frames=") for a in args):
        raise UsageError("--frames goes before --: the driver splits it into the chunks")
    if options.chunk <= 0:
        raise UsageError(f"--chunk {options.chunk}: expected a positive number of frames")
    if options.charcoal is not None and options.via != "process":
        raise UsageError("--charcoal names the program --via process starts; give --via process with it")
    if options.charcoal is None:
        options.charcoal = "charcoal"
    if options.retries < 0:
        raise UsageError(f"--retries {options.retries}: expected 0 or more")
    options.composite = args
    options.frame_list = parse_frames(options.frames)
    return options


class Run:
    """The chunks, their attempts and the progress of one run."""

    def __init__(self, options):
        self.options = options
        frames = options.frame_list
        self.chunks = [frames[i:i + options.chunk] for i in range(0, len(frames), options.chunk)]
        self.total = len(frames)
        self.finished = 0
        self.failed = []

    def say(self, line):
        if not self.options.quiet:
            print(line, flush=True)

    def error(self, line):
        print(f"charcoal_dask: error: {line}", file=sys.stderr, flush=True)

    def chunk_done(self, index, result):
        self.finished += len(self.chunks[index])
        percent = 100 * self.finished // self.total
        self.say(f"progress: {percent}% ({self.finished}/{self.total}) chunk {frames_text(self.chunks[index])} "
                 f"done on {result['worker']}")

    def chunk_lost(self, index):
        self.finished += len(self.chunks[index])
        self.failed.append(index)


def run(options):
    from distributed import Client, wait

    state = Run(options)
    deadline = time.monotonic() + options.timeout if options.timeout > 0 else None

    def remaining():
        if deadline is None:
            return None
        left = deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError
        return left

    where = options.scheduler or options.scheduler_file
    try:
        if options.scheduler:
            client = Client(options.scheduler, timeout=remaining() or 30)
        else:
            client = Client(scheduler_file=options.scheduler_file, timeout=remaining() or 30)
    except (OSError, TimeoutError, ValueError) as error:
        state.error(f"cannot reach the Dask scheduler '{where}': {error}")
        return EXIT_FAILED
    try:
        via = "the workers' charcoal module" if options.via == "module" else "a charcoal process per chunk"
        state.say(f"compositing {state.total} frame(s) of '{options.composite[0]}' in {len(state.chunks)} "
                  f"chunk(s) of up to {options.chunk} on {where}, through {via}")
        pending = {}  # future -> (chunk index, attempt)

        def submit(index, attempt):
            chunk = frames_text(state.chunks[index])
            task = (run_chunk_in_module, options.composite, chunk) if options.via == "module" else \
                (run_chunk, options.charcoal, options.composite, chunk)
            future = client.submit(*task, pure=False, key=f"charcoal-chunk-{index}-attempt-{attempt}")
            pending[future] = (index, attempt)

        for index in range(len(state.chunks)):
            submit(index, 0)
        try:
            while pending:
                finished, _ = wait(list(pending), timeout=remaining(), return_when="FIRST_COMPLETED")
                for future in finished:
                    index, attempt = pending.pop(future)
                    chunk = frames_text(state.chunks[index])
                    try:
                        result = future.result()
                    except Exception as error:  # Dask gave up on it: KilledWorker, a lost worker's data...
                        result, why = None, f"{type(error).__name__}: {error}"
                    if result is not None:
                        for line in result["err"].splitlines():
                            print(f"[chunk {chunk} on {result['worker']}] {line}", file=sys.stderr, flush=True)
                        if result["code"] == EXIT_OK:
                            state.chunk_done(index, result)
                            continue
                        why = f"charcoal exited with {result['code']} on {result['worker']}"
                        if result["code"] == EXIT_USAGE:
                            state.error(f"chunk {chunk}: {why} (a malformed argument): stopping")
                            for other in pending:
                                other.cancel()
                            return EXIT_USAGE
                    if attempt < options.retries:
                        state.say(f"retrying chunk {chunk} ({why}), attempt {attempt + 2} of {options.retries + 1}")
                        submit(index, attempt + 1)
                    else:
                        state.error(f"chunk {chunk} failed after {attempt + 1} attempt(s): {why}")
                        state.chunk_lost(index)
        except TimeoutError:
            state.error(f"--timeout {options.timeout:g} s passed with {len(pending)} chunk(s) unfinished; "
                        "run again with the same arguments to resume")
            return EXIT_FAILED
        lost = sum(len(state.chunks[i]) for i in state.failed)
        state.say(f"{state.total} frames: {state.total - lost} done or skipped, {lost} in failed chunks")
        return EXIT_FAILED if state.failed else EXIT_OK
    finally:
        client.close()


def main(argv):
    try:
        options = parse_arguments(argv)
    except UsageError as error:
        print(f"charcoal_dask: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    return run(options)


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends the driver quietly
    sys.exit(main(sys.argv[1:]))
