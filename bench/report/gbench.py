"""Reads Google Benchmark JSON output (--benchmark_out_format=json): one median per benchmark.

Benchmark names are reduced to their base (no /real_time, /repeats:N, ...): e.g.
"office1/affmap/frame" or "merge/incremental/1000". With repetitions the median aggregate is
used; a single run (no aggregates) gives the median of its iteration entries. Python standard
library only.
"""
import json
import os
import re
import statistics

UNIT_TO_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
_DECORATIONS = re.compile(r"^(real_time|process_time|repeats:\d+|iterations:\d+|min_time:.*|"
                          r"threads:\d+)$")
_NOT_COUNTERS = {
    "name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations",
    "real_time", "cpu_time", "time_unit", "aggregate_name", "aggregate_unit", "family_index",
    "per_family_instance_index", "label", "error_occurred", "error_message",
}


def base_name(name):
    """The benchmark name without Google Benchmark's decorations."""
    return "/".join(part for part in name.split("/") if not _DECORATIONS.match(part))


class Benchmark:
    """One benchmark's result: median wall time in ms, counters, or the error that skipped it."""

    def __init__(self, name):
        self.name = name
        self.median_ms = None
        self.cpu_ms = None       # median CPU time of the process (all threads), ms
        self.cv = None           # coefficient of variation of the repetitions (0..1), if known
        self.repetitions = 0
        self.counters = {}
        self.label = ""
        self.error = None

    def ok(self):
        """True when a time was measured."""
        return self.error is None and self.median_ms is not None


class Results:
    """The benchmarks of one JSON file; empty (with .missing) when the file is absent or bad."""

    def __init__(self, path):
        self.path = path
        self.context = {}
        self.benchmarks = {}
        self.missing = None
        if not os.path.exists(path):
            self.missing = "%s was not written" % os.path.basename(path)
            return
        try:
            data = json.load(open(path))
        except ValueError as error:
            self.missing = "%s is not JSON (%s): the benchmark did not finish" % (path, error)
            return
        self.context = data.get("context", {})
        groups = {}
        for entry in data.get("benchmarks", []):
            groups.setdefault(base_name(entry.get("run_name", entry["name"])), []).append(entry)
        for name, entries in groups.items():
            self.benchmarks[name] = _summarise(name, entries)

    def get(self, name):
        """The Benchmark of this base name, or None."""
        return self.benchmarks.get(name)

    def cpu_ms(self, name):
        """The median CPU time in ms, or None when missing or skipped."""
        bench = self.get(name)
        return bench.cpu_ms if bench is not None and bench.ok() else None

    def ms(self, name):
        """The median in ms, or None when missing or skipped."""
        bench = self.get(name)
        return bench.median_ms if bench is not None and bench.ok() else None


def _to_ms(entry, key="real_time"):
    return entry[key] * UNIT_TO_MS[entry.get("time_unit", "ns")]


def _counters(entry):
    return {k: v for k, v in entry.items()
            if k not in _NOT_COUNTERS and isinstance(v, (int, float))}


def _summarise(name, entries):
    bench = Benchmark(name)
    errors = [e for e in entries if e.get("error_occurred")]
    if errors:
        bench.error = errors[0].get("error_message", "skipped")
        return bench
    medians = [e for e in entries if e.get("run_type") == "aggregate"
               and e.get("aggregate_name") == "median"]
    iterations = [e for e in entries if e.get("run_type", "iteration") == "iteration"]
    if medians:
        bench.median_ms = _to_ms(medians[0])
        bench.cpu_ms = _to_ms(medians[0], "cpu_time")
        bench.counters = _counters(medians[0])
        bench.label = medians[0].get("label", "")
        bench.repetitions = medians[0].get("repetitions", 0)
        cvs = [e for e in entries if e.get("aggregate_name") == "cv"]
        if cvs:
            bench.cv = cvs[0]["real_time"]
    elif iterations:
        bench.median_ms = statistics.median(_to_ms(e) for e in iterations)
        bench.cpu_ms = statistics.median(_to_ms(e, "cpu_time") for e in iterations)
        bench.counters = _counters(iterations[0])
        bench.label = iterations[0].get("label", "")
        bench.repetitions = len(iterations)
    return bench
