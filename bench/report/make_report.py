#!/usr/bin/env python3
"""Turns the raw results of bench/run into report.md, report.json and PNG plots.

    make_report.py --raw OUT/raw --out OUT

Reads raw/run.json (what ran, how long), the Google Benchmark JSON of bench_frame, bench_map,
bench_merge and bench_scale (frame.json, map.json, merge.json, scale_frame.json),
raw/scale_server.json (bench/scale/server_scale.sh) and raw/server/results.json
(bench/server/run.sh). Missing parts are reported as not measured. Plot data goes to
OUT/data/*.dat and gnuplot (the *.gp scripts beside this file) draws OUT/*.png.
Python standard library only.
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys

sys.dont_write_bytecode = True  # nothing written beside the sources
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sections  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PLOTS = {  # plot name: (section key of its rows, gnuplot script, alt text)
    "frame": ("frame", "frame.gp", "one frame, affmap and PCL"),
    "map": ("map", "map.gp", "map insertion, affmap and OctoMap"),
    "merge": ("merge", "merge.gp", "merge time against n"),
    "queries": ("server", "queries.gp", "query latency under wrk"),
    "scale_frame": ("scale_frame", "scale_frame.gp", "cost per frame against points"),
    "scale_latency": ("scale_server", "scale_latency.gp", "query latency against scans"),
    "scale_memory": ("scale_server", "scale_memory.gp", "resident memory against scans"),
}


def machine():
    """CPU model, cores and kernel of this machine."""
    model = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "kernel": platform.release()}


def cell(value):
    """A value of a gnuplot data file: '?' for missing, strings quoted."""
    if value is None:
        return "?"
    if isinstance(value, str):
        return '"%s"' % value.replace('"', "'")
    return repr(float(value))


def write_data(folder, name, rows):
    """folder/name.dat, one row per line."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name + ".dat"), "w") as out:
        for row in rows:
            out.write(" ".join(cell(v) for v in row) + "\n")


def with_linear_reference(rows):
    """Memory rows [scans, rss, peak] plus the straight line from the first to the last step."""
    if len(rows) < 2:
        return [row + [None] for row in rows]
    (n0, r0), (n1, r1) = (rows[0][0], rows[0][1]), (rows[-1][0], rows[-1][1])
    slope = (r1 - r0) / (n1 - n0) if n1 != n0 else 0.0
    return [row + [r0 + slope * (row[0] - n0)] for row in rows]


def draw(out, data_folder, name, script):
    """Runs gnuplot for one plot; the PNG's file name or None."""
    png = os.path.join(out, name + ".png")
    command = ["gnuplot", "-e", "dir='%s'; data='%s'; out='%s'" % (HERE, data_folder, png),
               os.path.join(HERE, script)]
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0 or not os.path.exists(png):
        sys.stderr.write("make_report: gnuplot %s failed: %s\n" % (script, run.stderr.strip()))
        return None
    return os.path.basename(png)


def plots(out, parts):
    """Writes the data files and draws every plot that has rows; {name: png}."""
    data_folder = os.path.join(out, "data")
    drawn = {}
    for name, (key, script, _) in PLOTS.items():
        rows = parts[key]["plots"].get(name) or []
        if name == "scale_memory":
            rows = with_linear_reference(rows)
        write_data(data_folder, name, rows)
        if name == "merge":
            write_data(data_folder, "merge_fit", parts[key]["plots"].get("merge_fit") or [])
        if rows:
            png = draw(out, data_folder, name, script)
            if png:
                drawn[name] = png
    return drawn


def result_word(met):
    return "not measured" if met is None else ("**met**" if met else "**missed**")


def header(run, host):
    """The opening lines: command, date, machine, load."""
    lines = ["# affmap benchmark report", ""]
    lines.append("`%s`, started %s, %s min in all. %s, %d cores, Linux %s; load average %s "
                 "at the start and %s at the end (the machine is shared: other people's builds "
                 "and tests run meanwhile, so every figure is pessimistic and noisy). Release "
                 "build (`cmake -DCMAKE_BUILD_TYPE=Release`, built with -j%s); each figure and "
                 "its baseline come from the same run."
                 % (run.get("command", "bench/run"), run.get("started_at", "?"),
                    "%.0f" % (run.get("seconds", 0) / 60), host["cpu"], host["cores"],
                    host["kernel"], run.get("load_average_at_start", "?"),
                    run.get("load_average_at_end", "?"), run.get("build_jobs", "?")))
    if run.get("quick"):
        lines += ["", "**Quick run** (`--quick`): fewer repetitions and shorter timings, all "
                  "pairs measured up to 1,000 segments, the PCL scale baseline up to VGA, the "
                  "scans-in-a-map curve up to 300 scans with short wrk runs, no "
                  "bench/server/run.sh. Use the full run for figures."]
    return lines


def targets_table(targets):
    lines = ["| target | measured | result | margin | why (when missed) |",
             "|---|---|---|---|---|"]
    for t in targets:
        lines.append("| %s | %s | %s | %s | %s |" % (t["target"], t["measured"],
                                                    result_word(t["met"]), t["margin"] or "-",
                                                    t["why"] or "-"))
    return lines


def steps_table(run):
    lines = ["| step | seconds | exit status | command |", "|---|---:|---:|---|"]
    for step in run.get("steps", []):
        lines.append("| %s | %d | %d | `%s` |" % (step["name"], step["seconds"],
                                                 step["exit_status"], step["command"]))
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--raw", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    run_path = os.path.join(args.raw, "run.json")
    run = json.load(open(run_path)) if os.path.exists(run_path) else {}
    host = machine()
    parts = {
        "frame": sections.frame_section(args.raw),
        "map": sections.map_section(args.raw),
        "merge": sections.merge_section(args.raw),
        "server": sections.server_section(args.raw),
        "scale_frame": sections.scale_frame_section(args.raw),
        "scale_server": sections.scale_server_section(args.raw),
    }
    targets = (parts["frame"]["targets"] + parts["map"]["targets"]
               + sections.query_targets(parts["server"], parts["scale_server"])
               + parts["scale_server"]["targets"])
    drawn = plots(args.out, parts)

    lines = header(run, host) + ["", "## Targets", ""] + targets_table(targets)
    order = ["frame", "map", "merge", "server", "scale_frame", "scale_server"]
    for number, key in enumerate(order, 1):
        part = parts[key]
        lines += ["", "## %d. %s" % (number, part["title"]), ""] + part["lines"]
        for name, (plot_key, _, alt) in PLOTS.items():
            if plot_key == key and name in drawn:
                lines += ["", "![%s](%s)" % (alt, drawn[name])]
    lines += ["", "## Steps of this run", ""] + steps_table(run)
    lines += ["", "Raw results: `raw/` beside this report (Google Benchmark JSON, wrk "
              "reports, logs); plot data: `data/`."]
    with open(os.path.join(args.out, "report.md"), "w") as out:
        out.write("\n".join(lines) + "\n")

    report = {
        "generated_at": datetime.datetime.now(datetime.timezone.utc).strftime(
            "%Y-%m-%dT%H:%M:%SZ"),
        "run": run, "machine": host, "targets": targets,
        "sections": {key: {"title": parts[key]["title"], "data": parts[key]["data"]}
                     for key in order},
        "plots": drawn,
    }
    with open(os.path.join(args.out, "report.json"), "w") as out:
        json.dump(report, out, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
