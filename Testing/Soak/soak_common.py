# SPDX-License-Identifier: BSD-3-Clause
"""Resident-memory bookkeeping shared by the soak tests (Testing/Soak/README.md).

A soak samples every watched process's VmRSS after each frame. The first `warm_up` frames
(libraries, lazy code pages, the window's buffers, allocator arenas, TBB's threads) are not
judged. The data's size follows a cycle of `window` frames, so one sample depends on where in
the cycle it falls (one dataset more or less is alive): the figures compared are the mean of
the last `window` samples, taken at the end of the warm-up (the baseline) and at the end of the
run, which see every phase of the cycle once. A leak of L bytes a frame still shows as L per
frame; the mean only removes the cycle's ripple.

Every 10% of the run a line gives, per process: the frame, RSS now, the windowed mean, its
growth over the baseline and the peak (VmHWM). At the end the verdict: growth of the windowed
mean over the baseline at most `limit` percent (5 by default) for every process. A run whose
growth passes `abort` percent (100 by default) at a checkpoint stops there and fails, so that a
leaking build does not take the machine's memory in a 10,000-frame run.
"""
import ctypes
import ctypes.util
import os
import sys
import time

MiB = 1024.0 * 1024.0


def proc_status(pid="self"):
    """(VmRSS, VmHWM) of a process in bytes; None once it is gone."""
    out = {}
    try:
        with open("/proc/%s/status" % pid) as f:
            for line in f:
                key, _, value = line.partition(":")
                if key in ("VmRSS", "VmHWM"):
                    out[key] = int(value.split()[0]) * 1024
    except OSError:
        return None
    return out.get("VmRSS", 0), out.get("VmHWM", 0)


class Monitor:
    """Samples processes {name: pid} after every frame and reports every 10% of `frames`."""

    def __init__(self, frames, processes, warm_up=None, window=8, limit=5.0, abort=100.0,
                 label="soak", out=sys.stdout):
        self.frames = frames
        self.processes = dict(processes)
        self.window = max(1, window)
        self.warm_up = warm_up if warm_up is not None else default_warm_up(frames, self.window)
        if self.warm_up < self.window or self.warm_up >= frames:
            raise ValueError("warm-up (%d) must be at least the window (%d) and below the frames "
                             "(%d)" % (self.warm_up, self.window, frames))
        self.limit, self.abort, self.label, self.out = limit, abort, label, out
        self.samples = {name: [] for name in self.processes}
        self.peak = {name: 0 for name in self.processes}
        self.baseline = {}
        self.start = time.monotonic()
        self.frame_times = []
        step = frames / 10.0
        self.checkpoints = sorted({min(frames, max(1, int(round(step * k)))) for k in range(1, 11)})
        self.failed_early = False

    def mean(self, name):
        s = self.samples[name][-self.window:]
        return sum(s) / len(s)

    def growth(self, name):
        return 100.0 * (self.mean(name) - self.baseline[name]) / self.baseline[name]

    def print(self, text):
        print("%s: %s" % (self.label, text), file=self.out, flush=True)

    def sample(self, frame, seconds=None):
        """After frame `frame` (1-based). Returns False when the run must stop (abort)."""
        if seconds is not None:
            self.frame_times.append(seconds)
        for name, pid in self.processes.items():
            status = proc_status(pid)
            if status is None:
                raise RuntimeError("%s (pid %s) is gone" % (name, pid))
            self.samples[name].append(status[0])
            self.peak[name] = max(self.peak[name], status[1])
        if frame == self.warm_up:
            for name in self.processes:
                self.baseline[name] = self.mean(name)
            self.print("warm-up done after %d frames: baseline %s" % (frame, ", ".join(
                "%s %.1f MiB" % (n, self.baseline[n] / MiB) for n in self.processes)))
        if frame in self.checkpoints:
            self.report(frame)
            if (frame < self.frames and self.baseline and
                    any(self.growth(n) > self.abort for n in self.processes)):
                self.print("growth over %.0f%% at frame %d: stopping the run" % (self.abort, frame))
                self.failed_early = True
                return False
        return True

    def report(self, frame):
        elapsed = time.monotonic() - self.start
        parts = []
        for name in self.processes:
            now = self.samples[name][-1] / MiB
            mean = self.mean(name) / MiB
            growth = ("%+.2f%%" % self.growth(name)) if self.baseline else "(warm-up)"
            parts.append("%s RSS %.1f MiB (mean of last %d %.1f, growth %s, peak %.1f)"
                         % (name, now, min(self.window, len(self.samples[name])), mean, growth,
                            self.peak[name] / MiB))
        self.print("frame %d/%d (%3.0f%%), %.0f s: %s"
                   % (frame, self.frames, 100.0 * frame / self.frames, elapsed, "; ".join(parts)))

    def finish(self):
        """Prints the verdict; returns the exit status (0 = within the limit)."""
        elapsed = time.monotonic() - self.start
        ok = not self.failed_early and bool(self.baseline)
        for name in self.processes:
            if name not in self.baseline:
                self.print("%s: the run ended before the warm-up did" % name)
                ok = False
                continue
            g = self.growth(name)
            ok = ok and g <= self.limit
            self.print("%s: warm-up RSS %.1f MiB, end RSS %.1f MiB, growth %+.2f%% (limit %.0f%%), "
                       "peak %.1f MiB" % (name, self.baseline[name] / MiB, self.mean(name) / MiB, g,
                                          self.limit, self.peak[name] / MiB))
        frames = len(self.frame_times)
        if frames:
            times = sorted(self.frame_times)
            self.print("%d frames in %.1f s (per frame: median %.0f ms, max %.0f ms)"
                       % (frames, elapsed, 1000 * times[frames // 2], 1000 * times[-1]))
        if ok:
            self.print("PASSED")
        elif self.failed_early:
            self.print("FAILED: stopped early, growth over %.0f%%" % self.abort)
        else:
            self.print("FAILED: resident memory grew more than %.0f%% after the warm-up"
                       % self.limit)
        return 0 if ok else 1


def trim():
    """glibc's malloc_trim(0): the allocator hands its free pages back to the kernel, so that
    RSS counts what is allocated rather than what the allocator keeps for later (a leak stays
    in it). False where there is no glibc."""
    try:
        return bool(ctypes.CDLL(ctypes.util.find_library("c")).malloc_trim(0) or True)
    except (OSError, AttributeError):
        return False


def default_warm_up(frames, window):
    """10% of the run, at least four windows (and below the run)."""
    return min(frames - 1, max(4 * window, frames // 10))


def add_arguments(parser, frames, cells):
    parser.add_argument("--frames", type=int, default=frames,
                        help="frames to run (default %(default)s; the long soak: 10000)")
    parser.add_argument("--cells", type=int, default=cells,
                        help="triangles of the largest dataset of the cycle (default %(default)s)")
    parser.add_argument("--warm-up", type=int, default=None,
                        help="frames not judged (default: 10%% of the run, at least four windows)")
    parser.add_argument("--window", type=int, default=8,
                        help="frames of the size cycle, averaged per figure (default %(default)s)")
    parser.add_argument("--limit", type=float, default=5.0,
                        help="allowed growth in percent (default %(default)s)")
    parser.add_argument("--abort", type=float, default=100.0,
                        help="stop and fail at a checkpoint past this growth (default %(default)s)")
    parser.add_argument("--trim", action="store_true",
                        help="malloc_trim(0) before each sample (this process only): RSS without "
                        "the free pages glibc keeps")


def cycle_scale(frame, window):
    """The dataset's relative size at `frame`: a cycle of `window` steps from 0.5 to 1."""
    k = frame % window
    return 0.5 + 0.5 * k / max(1, window - 1)


def elapsed_since(t0):
    return time.perf_counter() - t0


def pid_label():
    return "pid %d" % os.getpid()
