"""The sections of the benchmark report: each reads the raw results of one benchmark and gives
its Markdown lines, its JSON data, its plot data and the targets it decides.

A section is a dict: {"title", "lines": [markdown], "data": {...}, "plots": {name: rows},
"targets": [Target]}. A Target is a dict: {"target", "measured", "met": bool | None,
"margin", "why"}; met None means not measured. Python standard library only.
"""
import json
import math
import os

from gbench import Results

FRAME_TARGET_RATIO = 30.0
FRAME_TARGET_MS = 50.0
MAP_TARGET_RATIO = 5.0
QUERY_TARGET_P99_MS = 5.0
QUERY_TARGET_RATE = 2000.0
QUERY_TARGET_SCANS = 1000
# A paced run counts as "at 2,000 requests/s" when it reached this share of the rate.
RATE_TOLERANCE = 0.95
# Memory grows "at most linearly" when the RSS added per scan over the last step of the curve
# is at most this multiple of the RSS added per scan over the step before.
MEMORY_TOLERANCE = 1.25


def fmt(value, unit=""):
    """A number with 3 significant digits or so; '-' for None."""
    if value is None:
        return "-"
    if isinstance(value, float) and math.isnan(value):
        return "-"
    magnitude = abs(value)
    text = ("%.0f" % value if magnitude >= 100 else "%.1f" % value if magnitude >= 10
            else "%.2f" % value if magnitude >= 0.1 else "%.3f" % value)
    return text + unit


def ratio(baseline, ours):
    """baseline / ours, or None."""
    if baseline is None or ours is None or ours <= 0:
        return None
    return baseline / ours


def fmt_ratio(value):
    return "-" if value is None else ("%.1fx" % value if value < 100 else "%.0fx" % value)


def target(name, measured, met, margin="", why=""):
    """A row of the targets table."""
    return {"target": name, "measured": measured, "met": met, "margin": margin, "why": why}


def not_measured(name, reason):
    return target(name, "not measured", None, "", reason)


def skipped_note(results, names):
    """Lines naming the benchmarks that were skipped, with their reasons."""
    lines = []
    for name in names:
        bench = results.get(name)
        if bench is not None and bench.error:
            lines.append("Skipped `%s`: %s" % (name, bench.error))
    return lines


def load_note(results):
    """'N CPUs, load average a b c at start' from a Google Benchmark context."""
    context = results.context
    load = context.get("load_avg") or []
    return "%s CPUs, load average %s when the benchmark started" % (
        context.get("num_cpus", "?"), " ".join("%.2f" % x for x in load) or "?")


# --- One frame ---------------------------------------------------------------------------------

def frame_section(raw):
    results = Results(os.path.join(raw, "frame.json"))
    section = {"title": "One 640 x 480 frame, per stage, against the PCL tutorial pipeline",
               "lines": [], "data": {}, "plots": {"frame": []}, "targets": []}
    if results.missing:
        section["lines"].append("Not measured: %s." % results.missing)
        for name in ("frame >= %.0fx faster than the PCL pipeline" % FRAME_TARGET_RATIO,
                     "frame median <= %.0f ms" % FRAME_TARGET_MS):
            section["targets"].append(not_measured(name, results.missing))
        return section
    lines = section["lines"]
    lines += [
        "bench_frame (bench/frame): the file's bytes in memory to per-segment probabilities "
        "for affmap (decode, segment + transform to the base frame, features, classify; "
        "2 threads where the work splits), against the PCL region-growing tutorial pipeline on the decoded cloud "
        "(removeNaNFromPointCloud, NormalEstimationOMP k = 50 on 2 threads, RegionGrowing "
        "30 neighbours, 3 degrees, curvature 1.0). The PCL pipeline stops at clusters: it has "
        "no features and no classifier, so the whole-frame ratio is conservative.",
        "",
        "| input | stage | affmap (ms) | PCL (ms) | PCL / affmap | affmap CPU time (ms) |",
        "|---|---|---:|---:|---:|---:|",
    ]
    data = {}
    ratio_rows, ms_rows = [], []
    for input_name in ("office1", "synthetic"):
        a = lambda stage: results.ms("%s/affmap/%s" % (input_name, stage))
        b = lambda stage: results.ms("%s/baseline/%s" % (input_name, stage))
        seg_baseline = (b("normals") + b("region_growing")
                        if b("normals") is not None and b("region_growing") is not None else None)
        cpu = {"decode (bytes in memory)": "decode", "features": "features",
               "classify": "classify", "**whole frame**": "frame",
               "segmentation: segment + to base / normals + region growing": "segment"}
        rows = [
            ("decode (bytes in memory)", a("decode"), None),
            ("NaN removal", None, b("nan_removal")),
            ("normals (k = 50, 2 threads)", None, b("normals")),
            ("region growing", None, b("region_growing")),
            ("segmentation: segment + to base / normals + region growing", a("segment"),
             seg_baseline),
            ("features", a("features"), None),
            ("classify", a("classify"), None),
            ("**whole frame**", a("frame"), b("frame")),
        ]
        for stage, ours, theirs in rows:
            r = ratio(theirs, ours)
            cpu_ms = (results.cpu_ms("%s/affmap/%s" % (input_name, cpu[stage]))
                      if stage in cpu else None)
            lines.append("| %s | %s | %s | %s | %s | %s |" % (
                input_name, stage, fmt(ours), fmt(theirs), fmt_ratio(r), fmt(cpu_ms)))
        whole = ratio(b("frame"), a("frame"))
        data[input_name] = {
            "affmap_ms": {s: a(s) for s in ("decode", "segment", "features", "classify", "frame")},
            "pcl_ms": {s: b(s) for s in ("nan_removal", "normals", "region_growing", "frame")},
            "affmap_frame_cpu_ms": results.cpu_ms("%s/affmap/frame" % input_name),
            "affmap_cpu_ms": {s: results.cpu_ms("%s/affmap/%s" % (input_name, s))
                              for s in ("decode", "segment", "features", "classify", "frame")},
            "frame_ratio": whole,
            "segmentation_ratio": ratio(seg_baseline, a("segment")),
        }
        bench = results.get("%s/affmap/segment" % input_name)
        if bench is not None and bench.ok():
            data[input_name]["segments"] = bench.counters.get("segments")
        section["plots"]["frame"].append([input_name, a("frame"), b("frame")])
        ratio_rows.append((input_name, whole))
        ms_rows.append((input_name, a("frame"), data[input_name]["affmap_cpu_ms"]))
    lines += ["", "Medians of the repetitions, wall time; %s. %s. The CPU time column is "
              "the median CPU time of the process (all of affmap's threads): on a busy machine "
              "it tells what the frame costs, whatever the wall time waited for a core." % (
                  load_note(results), results.context.get("baseline_threads", ""))]
    lines += skipped_note(results, sorted(results.benchmarks))
    section["data"] = data

    measured = [(n, r) for n, r in ratio_rows if r is not None]
    name = "frame >= %.0fx faster than the PCL pipeline" % FRAME_TARGET_RATIO
    if not measured:
        section["targets"].append(not_measured(name, "no whole-frame pair was measured"))
    else:
        worst = min(r for _, r in measured)
        met = worst >= FRAME_TARGET_RATIO
        margin = ("%.1fx above" % (worst / FRAME_TARGET_RATIO) if met else
                  "%.0f %% short (%.1fx of %.0fx)" % (100 * (1 - worst / FRAME_TARGET_RATIO),
                                                      worst, FRAME_TARGET_RATIO))
        why = ""
        if not met:
            worst_name = min(measured, key=lambda row: row[1])[0]
            d = data[worst_name]
            why = ("%s: affmap's frame includes features (%s ms CPU time) and classify (%s ms), "
                   "which the PCL pipeline does not do; segmentation alone is %s faster" % (
                       worst_name, fmt(d["affmap_cpu_ms"]["features"]),
                       fmt(d["affmap_cpu_ms"]["classify"]), fmt_ratio(d["segmentation_ratio"])))
        section["targets"].append(target(
            name, ", ".join("%s %s" % (n, fmt_ratio(r)) for n, r in measured), met, margin, why))
    name = "frame median <= %.0f ms" % FRAME_TARGET_MS
    measured = [(n, ms, stages) for n, ms, stages in ms_rows if ms is not None]
    if not measured:
        section["targets"].append(not_measured(name, "affmap/frame was not measured"))
    else:
        worst_name, worst, stages = max(measured, key=lambda row: row[1])
        met = worst <= FRAME_TARGET_MS
        margin = ("%.0f %% under" % (100 * (1 - worst / FRAME_TARGET_MS)) if met else
                  "%.1f ms (%.0f %%) over" % (worst - FRAME_TARGET_MS,
                                              100 * (worst / FRAME_TARGET_MS - 1)))
        why = ""
        if not met:
            parts = {k: v for k, v in stages.items() if k != "frame" and v is not None}
            why = ("%s, CPU time per stage: %s; the frame's own CPU time is %s ms, so even an "
                   "idle core misses the target" % (
                       worst_name, ", ".join("%s %s ms" % (k, fmt(v)) for k, v in parts.items()),
                       fmt(stages.get("frame"))))
            if stages.get("frame") is not None and stages["frame"] <= FRAME_TARGET_MS:
                why = ("%s: the frame's CPU time is %s ms, within the target: the wall time "
                       "is the machine's load" % (worst_name, fmt(stages["frame"])))
        cpu_note = ", ".join("%s %s ms" % (n, fmt(data[n]["affmap_frame_cpu_ms"]))
                             for n, _, _ in measured if data[n]["affmap_frame_cpu_ms"])
        section["targets"].append(target(
            name, ", ".join("%s %s ms" % (n, fmt(ms)) for n, ms, _ in measured)
            + (" (CPU time: %s)" % cpu_note if cpu_note else ""), met, margin, why))
    return section


# --- Map insertion -----------------------------------------------------------------------------

def map_section(raw):
    results = Results(os.path.join(raw, "map.json"))
    section = {"title": "Map insertion per scan against plain OctoMap (0.05 m, 5 m range)",
               "lines": [], "data": {}, "plots": {"map": []}, "targets": []}
    name = "map insertion >= %.0fx faster than plain OctoMap at 0.05 m" % MAP_TARGET_RATIO
    if results.missing:
        section["lines"].append("Not measured: %s." % results.missing)
        section["targets"].append(not_measured(name, results.missing))
        return section
    lines = section["lines"]
    lines += [
        "bench_map (bench/map): OccupancyMap::InsertScan against OcTree::insertPointCloud of "
        "the same finite points from the same origin at the same resolution and range, with "
        "discretize off (plain) and on. fresh: into an empty map; again: the same scan into a "
        "map that already holds it (a sensor that keeps looking at the same room).",
        "",
        "| input | case | points | affmap (ms) | OctoMap plain (ms) | plain / affmap "
        "| OctoMap discretized (ms) | discretized / affmap |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    ratios = []
    for input_name in ("office1", "synthetic"):
        for case in ("fresh", "again"):
            prefix = "%s/%s/" % (input_name, case)
            ours = results.ms(prefix + "InsertScan")
            plain = results.ms(prefix + "octomap_plain")
            disc = results.ms(prefix + "octomap_discretized")
            bench = results.get(prefix + "InsertScan")
            points = bench.counters.get("points") if bench is not None else None
            r_plain, r_disc = ratio(plain, ours), ratio(disc, ours)
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                input_name, case, "-" if points is None else "%d" % points, fmt(ours),
                fmt(plain), fmt_ratio(r_plain), fmt(disc), fmt_ratio(r_disc)))
            section["data"]["%s/%s" % (input_name, case)] = {
                "points": points, "affmap_ms": ours, "octomap_plain_ms": plain,
                "octomap_discretized_ms": disc, "plain_ratio": r_plain,
                "discretized_ratio": r_disc}
            section["plots"]["map"].append(["%s %s" % (input_name, case), ours, plain, disc])
            if r_plain is not None:
                ratios.append(("%s %s" % (input_name, case), r_plain))
    lines += ["", "Medians of the repetitions, wall time; %s." % load_note(results)]
    lines += skipped_note(results, sorted(results.benchmarks))
    if not ratios:
        section["targets"].append(not_measured(name, "no InsertScan / octomap_plain pair"))
        return section
    worst_name, worst = min(ratios, key=lambda row: row[1])
    met = worst >= MAP_TARGET_RATIO
    margin = ("%.1fx above (worst: %s)" % (worst / MAP_TARGET_RATIO, worst_name) if met else
              "%.0f %% short on %s (%.1fx)" % (100 * (1 - worst / MAP_TARGET_RATIO),
                                               worst_name, worst))
    why = "" if met else ("%s: affmap %s ms against plain OctoMap %s ms" % (
        worst_name, fmt(section["data"][worst_name.replace(" ", "/")]["affmap_ms"]),
        fmt(section["data"][worst_name.replace(" ", "/")]["octomap_plain_ms"])))
    section["targets"].append(target(
        name, ", ".join("%s %s" % (n, fmt_ratio(r)) for n, r in ratios), met, margin, why))
    return section


# --- Merge -------------------------------------------------------------------------------------

def merge_section(raw):
    results = Results(os.path.join(raw, "merge.json"))
    section = {"title": "Merging n segments into objects: incremental against all pairs",
               "lines": [], "data": {"rows": []}, "plots": {"merge": [], "merge_fit": []},
               "targets": []}
    if results.missing:
        section["lines"].append("Not measured: %s." % results.missing)
        return section
    lines = section["lines"]
    sizes = sorted({int(name.rsplit("/", 1)[1]) for name in results.benchmarks})
    measured_pairs = [(n, results.ms("merge/all_pairs/%d" % n)) for n in sizes
                      if results.ms("merge/all_pairs/%d" % n) is not None]
    # O(n^2) fit through the largest measured all-pairs size: t(n) = t0 n (n - 1) / (n0 (n0 - 1)).
    fit = None
    if measured_pairs:
        n0, t0 = measured_pairs[-1]
        fit = {"n0": n0, "ms_at_n0": t0, "ms_per_pair": t0 / (n0 * (n0 - 1) / 2)}
    exponent = None
    if len(measured_pairs) >= 2:
        (n1, t1), (n2, t2) = measured_pairs[-2], measured_pairs[-1]
        exponent = math.log(t2 / t1) / math.log(n2 / n1)
    lines += [
        "bench_merge (bench/merge): n synthetic segments of about 50 sample points each (what "
        "the server keeps per segment), boxes 0.2-0.5 m wide standing 1 m apart on a floor "
        "that grows with n, in views of 250 segments (n / 4 below 1,000) overlapping by half, "
        "so most boxes are seen twice; six label prototypes. Incremental: a MultiViewMerger "
        "fed every view with AddView, then Objects(); all pairs: MergeAllPairs of the same "
        "views (proximity 0.05 m, similarity 0.7 for both). Both must find the same objects.",
        "",
        "| n segments | views | incremental (ms) | all pairs (ms) | all pairs / incremental "
        "| objects (incremental / all pairs / boxes) | incremental per segment (us) |",
        "|---:|---:|---:|---:|---:|---|---:|",
    ]
    for n in sizes:
        inc = results.get("merge/incremental/%d" % n)
        allp = results.get("merge/all_pairs/%d" % n)
        inc_ms = inc.median_ms if inc is not None and inc.ok() else None
        all_ms = allp.median_ms if allp is not None and allp.ok() else None
        extrapolated = False
        if all_ms is None and fit is not None and n > fit["n0"]:
            all_ms = fit["ms_per_pair"] * n * (n - 1) / 2
            extrapolated = True
        counters = inc.counters if inc is not None else {}
        objects_inc = counters.get("objects")
        objects_all = allp.counters.get("objects") if allp is not None and allp.ok() else None
        boxes = counters.get("boxes")
        r = ratio(all_ms, inc_ms)
        lines.append("| %d | %s | %s | %s%s | %s%s | %s / %s / %s | %s |" % (
            n, "%d" % counters["views"] if "views" in counters else "-", fmt(inc_ms),
            fmt(all_ms), " (extrapolated)" if extrapolated else "", fmt_ratio(r),
            " (extrapolated)" if extrapolated else "",
            "-" if objects_inc is None else "%d" % objects_inc,
            "-" if objects_all is None else "%d" % objects_all,
            "-" if boxes is None else "%d" % boxes,
            fmt(1000 * inc_ms / n) if inc_ms is not None else "-"))
        section["data"]["rows"].append({
            "n": n, "incremental_ms": inc_ms, "all_pairs_ms": all_ms,
            "all_pairs_extrapolated": extrapolated, "ratio": r, "objects_incremental": objects_inc,
            "objects_all_pairs": objects_all, "boxes": boxes})
        section["plots"]["merge"].append([n, inc_ms, None if extrapolated else all_ms])
        if extrapolated or (fit is not None and n == fit["n0"]):
            section["plots"]["merge_fit"].append([n, all_ms])
    section["data"]["all_pairs_fit"] = fit
    section["data"]["all_pairs_exponent"] = exponent
    notes = ["", "Medians of the repetitions, wall time; %s." % load_note(results)]
    if fit is not None and any(row["all_pairs_extrapolated"] for row in section["data"]["rows"]):
        notes.append(
            "All pairs was measured up to n = %d (bench_merge --max_all_pairs=%s); larger n are "
            "extrapolated from it as O(n^2): %.3g us per segment pair, times n (n - 1) / 2."
            % (fit["n0"], results.context.get("max_all_pairs", "?"),
               1000 * fit["ms_per_pair"]))
    if exponent is not None:
        notes.append("Measured growth of all pairs between the two largest measured sizes: "
                     "n^%.2f." % exponent)
    mismatched = [row["n"] for row in section["data"]["rows"]
                  if row["objects_all_pairs"] is not None
                  and row["objects_all_pairs"] != row["objects_incremental"]]
    if mismatched:
        notes.append("**The two merges disagree on the number of objects at n = %s.**"
                     % ", ".join(map(str, mismatched)))
    lines += notes
    lines += skipped_note(results, sorted(results.benchmarks))
    return section


# --- Queries under wrk (bench/server/run.sh) --------------------------------------------------

def server_section(raw):
    path = os.path.join(raw, "server", "results.json")
    section = {"title": "Query latency and throughput under wrk, with uploads",
               "lines": [], "data": None, "plots": {"queries": []}, "targets": []}
    if not os.path.exists(path):
        section["lines"].append(
            "Not run (bench/run --quick or --skip-server; bench/server/run.sh fills a map "
            "with 1,000 scans first, about 15 minutes). The query target below reads the "
            "scans-in-a-map curve instead.")
        return section
    results = json.load(open(path))
    section["data"] = results
    lines = section["lines"]
    the_map, fill = results.get("map") or {}, results.get("fill") or {}
    view = fill.get("view_size") or ["?", "?"]
    lines += [
        "bench/server/run.sh: affmapd (Release) on a loopback port with bearer tokens, "
        "upload_workers 1, http_threads 16; map `bench` filled with %s uploads of %sx%s "
        "synthetic-office views (%s segments, %s objects) in %s s, then wrk (%s threads, "
        "`--latency`) on each endpoint unpaced and paced to about %s requests/s, and "
        "640x480 uploads of %s while paced candidate queries run. wrk, the uploader and the "
        "server share the machine's cores."
        % (fill.get("uploads", "?"), view[0], view[1], the_map.get("num_segments", "?"),
           the_map.get("num_objects", "?"), fill.get("seconds", "?"),
           results.get("wrk_threads", "?"), (results.get("paced") or {}).get(
               "target_requests_per_s", "?"), (results.get("uploads_640x480") or {}).get(
               "source", "?")),
        "",
        "| endpoint | load | requests/s | p50 (ms) | p99 (ms) | max (ms) | errors |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    paced = results.get("paced") or {}
    labels = {"c16": "16 connections, unpaced", "c64": "64 connections, unpaced",
              "paced": "%s connections, paced to ~%s/s" % (
                  paced.get("connections", "?"), paced.get("target_requests_per_s", "?"))}
    queries = results.get("queries") or {}
    rows = [(e, k, queries.get("%s_%s" % (e, k))) for e in ("candidates", "segments")
            for k in ("c16", "c64", "paced")]
    rows.append(("candidates", "during uploads",
                 (results.get("uploads_640x480") or {}).get("queries_meanwhile")))
    for endpoint, kind, report in rows:
        label = labels.get(kind, "paced, while 640x480 uploads run")
        if report is None:
            lines.append("| %s | %s | - | - | - | - | missing |" % (endpoint, label))
            continue
        latency = report["latency_ms"]
        lines.append("| %s | %s | %.0f | %s | %s | %s | %d |" % (
            endpoint, label, report["requests_per_s"], fmt(latency["p50"]), fmt(latency["p99"]),
            fmt(latency["max"]), sum(report["errors"].values())))
        section["plots"]["queries"].append(
            ["%s %s" % (endpoint, kind.replace("during uploads", "+uploads")), latency["p50"],
             latency["p99"], report["requests_per_s"]])
    uploads = results.get("uploads_640x480") or {}
    lines += ["", "| 640x480 uploads | uploads | uploads/s | p50 (ms) | p99 (ms) | failures |",
              "|---|---:|---:|---:|---:|---:|"]
    for label, key in (("alone, into an empty map, 1 connection", "alone"),
                       ("into the filled map under paced candidate queries, 2 connections",
                        "under_queries")):
        report = uploads.get(key)
        if report:
            lines.append("| %s | %d | %.2f | %s | %s | %d |" % (
                label, report["uploads"], report["uploads_per_s"] or 0,
                fmt(report["latency_ms"]["p50"]), fmt(report["latency_ms"]["p99"]),
                report["failures"]))
    lines += ["", "Fill: %s uploads/s, upload p50 %s ms, p99 %s ms; mean of the first 100 "
              "uploads %s ms, of the last 100 %s ms; %s failures. Machine load at the end: %s."
              % (fill.get("uploads_per_s", "?"), fill.get("latency_ms", {}).get("p50", "?"),
                 fill.get("latency_ms", {}).get("p99", "?"), fill.get("first_100_mean_ms", "?"),
                 fill.get("last_100_mean_ms", "?"), fill.get("failures", "?"),
                 " ".join((results.get("machine") or {}).get("loadavg_at_end", [])))]
    return section


def query_targets(server, scale):
    """The query target, from bench/server's paced runs or else the scale curve's 1,000 step."""
    name = ("query p99 <= %.0f ms at %.0f requests/s with %d scans"
            % (QUERY_TARGET_P99_MS, QUERY_TARGET_RATE, QUERY_TARGET_SCANS))
    runs, source = [], ""
    if server["data"] is not None:
        queries = server["data"].get("queries") or {}
        scans = (server["data"].get("map") or {}).get("num_scans")
        for endpoint in ("candidates", "segments"):
            report = queries.get("%s_paced" % endpoint)
            if report:
                runs.append((endpoint, report, queries.get("%s_c16" % endpoint)))
        source = "bench/server/run.sh, %s scans" % scans
    elif scale["data"]:
        step = next((s for s in scale["data"]["steps"]
                     if s["scans"] == QUERY_TARGET_SCANS and not s.get("capped")), None)
        if step is not None:
            for endpoint in ("candidates", "segments"):
                runs.append((endpoint, step[endpoint]["paced"], step[endpoint]["unpaced"]))
            source = ("scans-in-a-map curve, %d scans of %s (bench/server/run.sh not run)"
                      % (step["scans"], scale["data"]["view_size"]))
    if not runs:
        return [not_measured(name, "neither bench/server/run.sh nor a 1,000-scan step ran")]
    targets = []
    for endpoint, report, unpaced in runs:
        p99, rate = report["latency_ms"]["p99"], report["requests_per_s"]
        rate_ok = rate >= RATE_TOLERANCE * QUERY_TARGET_RATE
        met = p99 <= QUERY_TARGET_P99_MS and rate_ok
        measured = "%s: p99 %s ms at %.0f requests/s (%s)" % (endpoint, fmt(p99), rate, source)
        margins, whys = [], []
        if p99 > QUERY_TARGET_P99_MS:
            margins.append("p99 %s ms over (%.1fx the limit)" % (
                fmt(p99 - QUERY_TARGET_P99_MS), p99 / QUERY_TARGET_P99_MS))
        if not rate_ok:
            margins.append("reached %.0f %% of the rate" % (100 * rate / QUERY_TARGET_RATE))
            if unpaced:
                whys.append("unpaced with 16 connections the server answered %.0f requests/s "
                            "(p50 %s ms): its capacity here is below the rate"
                            % (unpaced["requests_per_s"], fmt(unpaced["latency_ms"]["p50"])))
        if met:
            margins.append("p99 %.0f %% under the limit" % (100 * (1 - p99 / QUERY_TARGET_P99_MS)))
        targets.append(target("%s (%s)" % (name, endpoint), measured, met, "; ".join(margins),
                              "; ".join(whys)))
    return targets


# --- Scale curves ------------------------------------------------------------------------------

def scale_frame_section(raw):
    results = Results(os.path.join(raw, "scale_frame.json"))
    section = {"title": "Scale curve: cost per frame against points per frame",
               "lines": [], "data": {"rows": []}, "plots": {"scale_frame": []}, "targets": []}
    if results.missing:
        section["lines"].append("Not measured: %s." % results.missing)
        return section
    lines = section["lines"]
    lines += [
        "bench_scale (bench/scale): scene 1 of the office generator rendered by the simulated "
        "Kinect from the same pose at each resolution with the same field of view (the focal "
        "length scales with the width; 1280 x 480 is the middle 480 rows of the 1280 x 960 "
        "render, twice the points of VGA), as binary PCD bytes in memory; affmap's whole frame "
        "(as bench_frame) against the PCL tutorial pipeline (as bench_frame).",
        "",
        "| frame | points | finite points | affmap (ms) | affmap per 1k finite points (ms) "
        "| segments | PCL (ms) | PCL / affmap |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for size in ("qvga", "vga", "2vga_wide", "2vga"):
        ours = results.get("%s/affmap/frame" % size)
        theirs = results.ms("%s/baseline/frame" % size)
        if ours is None:
            continue
        counters = ours.counters
        ours_ms = ours.median_ms if ours.ok() else None
        finite = counters.get("finite_points")
        r = ratio(theirs, ours_ms)
        lines.append("| %s (%sx%s) | %s | %s | %s | %s | %s | %s | %s |" % (
            size, int(counters.get("width", 0)), int(counters.get("height", 0)),
            "%d" % counters["points"] if "points" in counters else "-",
            "%d" % finite if finite else "-", fmt(ours_ms),
            fmt(1000 * ours_ms / finite) if ours_ms and finite else "-",
            "%d" % counters["segments"] if "segments" in counters else "-", fmt(theirs),
            fmt_ratio(r)))
        section["data"]["rows"].append({"size": size, "points": counters.get("points"),
                                        "finite_points": finite, "affmap_ms": ours_ms,
                                        "pcl_ms": theirs, "ratio": r})
        if finite:
            section["plots"]["scale_frame"].append([finite, ours_ms, theirs, size])
    lines += ["", "Medians of the repetitions, wall time; %s." % load_note(results)]
    lines += skipped_note(results, sorted(results.benchmarks))
    rows = [r for r in section["data"]["rows"] if r["affmap_ms"] and r["finite_points"]]
    if len(rows) >= 2:
        first, last = rows[0], rows[-1]
        exponent = (math.log(last["affmap_ms"] / first["affmap_ms"])
                    / math.log(last["finite_points"] / first["finite_points"]))
        section["data"]["affmap_exponent"] = exponent
        lines.append("affmap's cost grows as points^%.2f from %s to %s." % (
            exponent, first["size"], last["size"]))
    return section


def scale_server_section(raw):
    path = os.path.join(raw, "scale_server.json")
    section = {"title": "Scale curve: query latency and resident memory against scans in a map",
               "lines": [], "data": None, "plots": {"scale_latency": [], "scale_memory": []},
               "targets": []}
    name = "memory grows at most linearly in scans"
    if not os.path.exists(path):
        section["lines"].append("Not measured: scale_server.json was not written.")
        section["targets"].append(not_measured(name, "the scans-in-a-map curve did not run"))
        return section
    data = json.load(open(path))
    section["data"] = data
    steps = data["steps"]
    lines = section["lines"]
    lines += [
        "bench/scale/server_scale.sh: one affmapd (upload_workers 1, http_threads 16) fills "
        "map `scale` with %s synthetic-office views (decimated by %d; every scan at a new "
        "base pose on a 10 m grid of 32 x 32 places, so from 1,024 scans on places are "
        "revisited), and at each step reads VmRSS and VmHWM of /proc/PID/status, then runs "
        "wrk (2 threads, %d connections) on `candidates?affordance=liftable&limit=10` and "
        "`segments?limit=100`: %d s unpaced, then %d s paced to about %d requests/s."
        % (data["view_size"], data["stride"], data["connections"], data["unpaced_seconds"],
           data["paced_seconds"], data["paced_target_requests_per_s"]),
        "",
        "| scans | segments | objects | RSS (MB) | peak RSS (MB) | added RSS per scan (kB) "
        "| candidates unpaced (req/s) | candidates paced: req/s, p50, p99 (ms) "
        "| segments unpaced (req/s) | segments paced: req/s, p50, p99 (ms) | fill (uploads/s) |",
        "|---:|---:|---:|---:|---:|---:|---:|---|---:|---|---:|",
    ]
    previous = None
    marginals = []
    for step in steps:
        added = None
        if previous is not None and step["scans"] > previous["scans"]:
            added = (1024 * (step["rss_mb"] - previous["rss_mb"])
                     / (step["scans"] - previous["scans"]))
            marginals.append((previous["scans"], step["scans"], added))
        cells = []
        for endpoint in ("candidates", "segments"):
            unpaced, paced = step[endpoint]["unpaced"], step[endpoint]["paced"]
            cells.append("%.0f" % unpaced["requests_per_s"])
            cells.append("%.0f, %s, %s" % (paced["requests_per_s"], fmt(paced["latency_ms"]["p50"]),
                                            fmt(paced["latency_ms"]["p99"])))
        fill = step.get("fill") or {}
        scans = "%d" % step["scans"]
        if step.get("capped"):
            scans += " (capped; target %d)" % step["target_scans"]
        lines.append("| %s | %s | %s | %.0f | %.0f | %s | %s | %s | %s | %s | %s |" % (
            scans, step.get("num_segments", "-"), step.get("num_objects", "-"),
            step["rss_mb"], step["peak_rss_mb"], fmt(added), cells[0], cells[1], cells[2],
            cells[3], fmt(fill.get("uploads_per_s"))))
        section["plots"]["scale_latency"].append([
            step["scans"], step["candidates"]["paced"]["latency_ms"]["p50"],
            step["candidates"]["paced"]["latency_ms"]["p99"],
            step["segments"]["paced"]["latency_ms"]["p50"],
            step["segments"]["paced"]["latency_ms"]["p99"]])
        section["plots"]["scale_memory"].append([step["scans"], step["rss_mb"],
                                                 step["peak_rss_mb"]])
        previous = step
    section["data"]["added_kb_per_scan"] = [
        {"from": a, "to": b, "kb_per_scan": kb} for a, b, kb in marginals]
    lines += ["", "Added RSS per scan: the RSS difference to the previous step divided by the "
              "scans added. Fill uploads/s: the uploads of that step over their time."]
    capped = [step for step in steps if step.get("capped")]
    if capped:
        lines.append(
            "**Capped:** each step may upload for %s s (STEP_BUDGET); the step to %s reached "
            "only %s scans, because every upload gets slower as the map grows (see the fill "
            "rates), so it is measured where it stopped." % (
                data.get("step_budget_s", "?"),
                ", ".join("%d" % step["target_scans"] for step in capped),
                ", ".join("%d" % step["scans"] for step in capped)))
    if len(marginals) < 2:
        section["targets"].append(not_measured(name, "fewer than three steps on the curve"))
        return section
    (a1, b1, before), (a2, b2, last) = marginals[-2], marginals[-1]
    met = last <= MEMORY_TOLERANCE * max(before, 1e-9)
    measured = "%.0f kB/scan from %d to %d scans, %.0f kB/scan from %d to %d (%s scans)" % (
        before, a1, b1, last, a2, b2, data["view_size"])
    margin = ("the last step adds %.2fx the memory per scan of the step before (limit %.2fx)"
              % (last / before if before > 0 else float("inf"), MEMORY_TOLERANCE))
    why = "" if met else ("memory per scan rises with the map's size: some per-map structure "
                          "grows faster than the scans")
    section["targets"].append(target(name, measured, met, margin, why))
    return section
