#!/usr/bin/env python3
"""Collects the raw reports of bench/server/run.sh into results.json and results.md."""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys


def load(work, name):
    """A JSON report of the run, or None when it is missing."""
    path = os.path.join(work, name)
    return json.load(open(path)) if os.path.exists(path) else None


def machine():
    """CPU model, core count and load average of this machine."""
    model = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "kernel": platform.release(),
            "loadavg_at_end": open("/proc/loadavg").read().split()[:3]}


def wrk_version():
    """wrk's version line."""
    run = subprocess.run(["wrk", "--version"], capture_output=True, text=True)
    return (run.stdout + run.stderr).splitlines()[0].strip()


def row(endpoint, load_kind, report):
    """One Markdown table row of a wrk report."""
    if report is None:
        return "| %s | %s | - | - | - | - | missing |" % (endpoint, load_kind)
    latency = report["latency_ms"]
    errors = sum(report["errors"].values())
    return "| %s | %s | %.0f | %.2f | %.2f | %.2f | %d |" % (
        endpoint, load_kind, report["requests_per_s"], latency["p50"], latency["p99"],
        latency["max"], errors)


def main():
    parser = argparse.ArgumentParser()
    for name in ("work", "out", "affmapd", "version", "big-source"):
        parser.add_argument("--" + name, required=True)
    for name in ("threads", "paced-connections", "rate", "stride", "upload-workers"):
        parser.add_argument("--" + name, type=int, required=True)
    args = parser.parse_args()
    work = args.work
    fill, the_map = load(work, "fill.json"), load(work, "map.json")
    queries = {}
    for endpoint in ("candidates", "segments"):
        for kind in ("c16", "c64", "paced"):
            queries["%s_%s" % (endpoint, kind)] = load(work, "wrk-%s-%s.json" % (endpoint, kind))
    alone, mixed = load(work, "upload-alone.json"), load(work, "upload-mixed.json")
    mixed_queries = load(work, "wrk-mixed.json")
    results = {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "affmapd": {"binary": args.affmapd, "version": args.version,
                    "upload_workers": args.upload_workers},
        "machine": machine(), "wrk": wrk_version(), "wrk_threads": args.threads,
        "paced": {"connections": args.paced_connections, "target_requests_per_s": args.rate},
        "map": the_map, "fill": fill, "fill_view_stride": args.stride,
        "queries": queries,
        "uploads_640x480": {"source": args.big_source, "alone": alone, "under_queries": mixed,
                            "queries_meanwhile": mixed_queries},
        "sample_answers": {e: load(work, "sample-%s.json" % e) for e in ("candidates",)},
    }
    os.makedirs(args.out, exist_ok=True)
    json.dump(results, open(os.path.join(args.out, "results.json"), "w"), indent=1)

    m = results["machine"]
    lines = [
        "# affmapd benchmark (bench/server/run.sh)",
        "",
        "%s, affmapd %s, %s, %d cores (%s), load at end %s; wrk and the server share the cores."
        % (results["date"], args.version, m["cpu"], m["cores"], m["kernel"],
           " ".join(m["loadavg_at_end"])),
        "",
        "Map `bench`: %d scans, %d segments, %d objects. Filled with %d uploads of %sx%s views "
        "(synthetic-office decimated by %d) in %.1f s: %.2f uploads/s, p50 %s ms, p99 %s ms; "
        "mean of the first 100 %s ms, of the last 100 %s ms; %d retries after 503, %d failures."
        % (the_map["num_scans"], the_map["num_segments"], the_map.get("num_objects", 0),
           fill["uploads"], fill["view_size"][0], fill["view_size"][1], args.stride,
           fill["seconds"], fill["uploads_per_s"], fill["latency_ms"]["p50"],
           fill["latency_ms"]["p99"], fill["first_100_mean_ms"], fill["last_100_mean_ms"],
           fill["retries_503"], fill["failures"]),
        "",
        "| endpoint | load (%d wrk threads) | requests/s | p50 ms | p99 ms | max ms | errors |"
        % args.threads,
        "|---|---|---|---|---|---|---|",
    ]
    labels = {"c16": "16 connections, unpaced", "c64": "64 connections, unpaced",
              "paced": "%d connections paced to ~%d/s" % (args.paced_connections, args.rate)}
    paths = {"candidates": "`GET .../candidates?affordance=liftable&limit=10`",
             "segments": "`GET .../segments?limit=100`"}
    for endpoint in ("candidates", "segments"):
        for kind in ("c16", "c64", "paced"):
            lines.append(row(paths[endpoint], labels[kind], queries["%s_%s" % (endpoint, kind)]))
    lines.append(row(paths["candidates"], "paced, while 640x480 uploads run", mixed_queries))
    lines += ["", "| uploads of 640x480 %s | uploads | uploads/s | p50 ms | p99 ms | failures |"
              % args.big_source, "|---|---|---|---|---|---|"]
    for label, report in (("alone, into a new empty map, 1 connection", alone),
                          ("into the filled map under paced candidate queries, 2 connections",
                           mixed)):
        if report:
            lines.append("| %s | %d | %.2f | %s | %s | %d |" % (
                label, report["uploads"], report["uploads_per_s"], report["latency_ms"]["p50"],
                report["latency_ms"]["p99"], report["failures"]))
    lines.append("")
    open(os.path.join(args.out, "results.md"), "w").write("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
