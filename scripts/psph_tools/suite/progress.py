"""A text progress bar for one psph run: percent of TimeMax reached (from psph's "step ... t ..."
lines), elapsed wall time and an estimate of the time remaining. A resumed run (psph -r) starts
part-way: its rate is measured from the first step line it prints, not from TimeBegin."""

import re
import sys
import time

STEP_LINE = re.compile(r"^step\s+(\d+)\s+t\s+([-+0-9.eE]+)")
WIDTH = 30


def parse_step(line):
    """(step, t) from a psph step line, or None for any other line."""
    match = STEP_LINE.match(line)
    return (int(match.group(1)), float(match.group(2))) if match else None


def format_seconds(seconds):
    """Seconds as 42s, 3m05s or 2h07m."""
    seconds = int(round(seconds))
    if seconds < 60:
        return f"{seconds}s"
    if seconds < 3600:
        return f"{seconds // 60}m{seconds % 60:02d}s"
    return f"{seconds // 3600}h{(seconds % 3600) // 60:02d}m"


class ProgressBar:
    """Redraws one line (on a terminal) or prints a line every 10% (otherwise) to stream."""

    def __init__(self, label, time_begin, time_max, stream=None, clock=time.monotonic, resumed=False):
        self.label, self.t0, self.t1 = label, time_begin, time_max
        self.stream = stream or sys.stderr
        self.clock = clock
        self.start = clock()
        self.fraction = 0.0
        self.base = None if resumed else 0.0  # fraction at which this leg of the run started
        self.step = 0
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self._last_decile = -1

    def update(self, step, t):
        """Record that psph reached time t at step."""
        span = self.t1 - self.t0
        self.fraction = 1.0 if span <= 0.0 else min(max((t - self.t0) / span, 0.0), 1.0)
        if self.base is None:
            self.base = self.fraction
        self.step = step
        self._draw()

    def text(self):
        """The bar as a string: label, bar, percent, step, elapsed and remaining time."""
        elapsed = self.clock() - self.start
        filled = int(round(WIDTH * self.fraction))
        done = self.fraction - (self.base or 0.0)
        remaining = elapsed * (1.0 - self.fraction) / done if done > 0 else None
        eta = format_seconds(remaining) if remaining is not None else "?"
        return (f"{self.label:<28} [{'#' * filled}{'.' * (WIDTH - filled)}] "
                f"{100.0 * self.fraction:5.1f}%  step {self.step:<6d} elapsed "
                f"{format_seconds(elapsed):>6}  remaining ~{eta}")

    def _draw(self):
        decile = int(10.0 * self.fraction)
        if self.tty:
            self.stream.write("\r" + self.text())
        elif decile > self._last_decile:
            self.stream.write(self.text() + "\n")
        self._last_decile = max(decile, self._last_decile)
        self.stream.flush()

    def finish(self, ok):
        """Final line: done (or failed) with the total wall time."""
        status = "done" if ok else "FAILED"
        elapsed = format_seconds(self.clock() - self.start)
        line = f"{self.label:<28} {status} in {elapsed} ({self.step} steps)"
        self.stream.write(("\r" + line + " " * 40 + "\n") if self.tty else line + "\n")
        self.stream.flush()
