#!/usr/bin/env python3
"""Uploads views to an affmapd map, over and over, each time at a new robot base pose.

    upload.py --url URL --map MAP --views DIR/views.json (--count N | --duration S)
              [--token T] [--concurrency C] [--spacing M] [--first-index I] --out FILE.json

views.json: [{"file", "sensor_pose"}] with files beside it. Upload i uses view i mod len and
a base pose on a square grid (spacing M metres, yaw 0.7 i rad), so scans do not pile up in one
place. A 503 is retried after its Retry-After (and counted). Writes a JSON summary: uploads,
seconds, uploads_per_s, latency percentiles (ms), segments, points, retries, failures.
Python standard library only.
"""
import argparse
import http.client
import json
import math
import os
import sys
import threading
import time
import urllib.parse
import uuid


def percentile(sorted_values, q):
    """The q-th percentile (0..100) by nearest rank; None when empty."""
    if not sorted_values:
        return None
    rank = max(0, min(len(sorted_values) - 1, math.ceil(q / 100 * len(sorted_values)) - 1))
    return sorted_values[rank]


def base_pose(index, spacing):
    """The robot base pose of upload `index`: a grid cell and a yaw."""
    side = 32
    yaw = (0.7 * index) % (2 * math.pi)
    return {"t": [spacing * (index % side), spacing * (index // side % side), 0.0],
            "q": [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]}


def multipart(cloud, file_name, meta):
    """(body, content type) of a cloud + meta multipart/form-data request."""
    boundary = "affmapbench" + uuid.uuid4().hex
    head = ("--%s\r\nContent-Disposition: form-data; name=\"cloud\"; filename=\"%s\"\r\n"
            "Content-Type: application/octet-stream\r\n\r\n" % (boundary, file_name)).encode()
    middle = ("\r\n--%s\r\nContent-Disposition: form-data; name=\"meta\"\r\n"
              "Content-Type: application/json\r\n\r\n" % boundary).encode()
    tail = ("\r\n--%s--\r\n" % boundary).encode()
    body = head + cloud + middle + json.dumps(meta).encode() + tail
    return body, "multipart/form-data; boundary=" + boundary


class Uploader:
    """Shared state of the upload threads."""

    def __init__(self, args, views, clouds):
        self.args, self.views, self.clouds = args, views, clouds
        self.lock = threading.Lock()
        self.next_index = args.first_index
        self.latencies_ms, self.segments, self.points = [], 0, 0
        self.retries, self.failures, self.errors = 0, 0, []
        self.deadline = None

    def take_index(self):
        """The next upload index, or None when the count or the time is used up."""
        with self.lock:
            done = self.next_index - self.args.first_index
            if self.args.count is not None and done >= self.args.count:
                return None
            if self.deadline is not None and time.monotonic() >= self.deadline:
                return None
            self.next_index += 1
            return self.next_index - 1

    def post(self, conn, index):
        """Uploads one scan; (status, answer JSON or text)."""
        view = self.views[index % len(self.views)]
        meta = {"sensor_pose": view["sensor_pose"], "base_pose": base_pose(index, self.args.spacing),
                "name": "bench-%d-%s" % (index, view["file"])}
        body, content_type = multipart(self.clouds[view["file"]], view["file"], meta)
        headers = {"Content-Type": content_type, "Content-Length": str(len(body))}
        if self.args.token:
            headers["Authorization"] = "Bearer " + self.args.token
        conn.request("POST", "/v1/maps/%s/scans" % self.args.map, body=body, headers=headers)
        response = conn.getresponse()
        text = response.read()
        retry_after = response.getheader("Retry-After")
        try:
            return response.status, json.loads(text), retry_after
        except ValueError:
            return response.status, text[:200], retry_after

    def run_thread(self, host, port):
        """One client connection uploading until there is nothing left to do."""
        conn = http.client.HTTPConnection(host, port, timeout=300)
        while (index := self.take_index()) is not None:
            while True:
                start = time.monotonic()
                try:
                    status, answer, retry_after = self.post(conn, index)
                except (OSError, http.client.HTTPException) as error:
                    conn.close()
                    conn = http.client.HTTPConnection(host, port, timeout=300)
                    status, answer, retry_after = 0, str(error), None
                elapsed_ms = (time.monotonic() - start) * 1000
                if status == 503:
                    with self.lock:
                        self.retries += 1
                    time.sleep(float(retry_after or 1))
                    continue
                with self.lock:
                    if status == 201:
                        self.latencies_ms.append(elapsed_ms)
                        self.segments += answer.get("num_segments", 0)
                        self.points += answer.get("num_points", 0)
                    else:
                        self.failures += 1
                        if len(self.errors) < 5:
                            self.errors.append({"status": status, "answer": str(answer)})
                break
        conn.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--url", required=True)
    parser.add_argument("--map", required=True)
    parser.add_argument("--views", required=True)
    parser.add_argument("--token", default="")
    parser.add_argument("--count", type=int)
    parser.add_argument("--duration", type=float)
    parser.add_argument("--concurrency", type=int, default=2)
    parser.add_argument("--spacing", type=float, default=10.0)
    parser.add_argument("--first-index", type=int, default=0)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    if (args.count is None) == (args.duration is None):
        parser.error("give exactly one of --count and --duration")
    folder = os.path.dirname(os.path.abspath(args.views))
    views = json.load(open(args.views))
    clouds = {v["file"]: open(os.path.join(folder, v["file"]), "rb").read() for v in views}
    target = urllib.parse.urlsplit(args.url)
    uploader = Uploader(args, views, clouds)
    start = time.monotonic()
    if args.duration is not None:
        uploader.deadline = start + args.duration
    threads = [threading.Thread(target=uploader.run_thread, args=(target.hostname, target.port))
               for _ in range(args.concurrency)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    seconds = time.monotonic() - start
    latencies = sorted(uploader.latencies_ms)
    summary = {
        "uploads": len(latencies), "seconds": round(seconds, 2),
        "uploads_per_s": round(len(latencies) / seconds, 3) if seconds > 0 else None,
        "concurrency": args.concurrency,
        "latency_ms": {"p50": percentile(latencies, 50), "p90": percentile(latencies, 90),
                       "p99": percentile(latencies, 99), "max": latencies[-1] if latencies else None,
                       "mean": sum(latencies) / len(latencies) if latencies else None},
        "first_100_mean_ms": (sum(uploader.latencies_ms[:100]) / min(100, len(latencies))
                              if latencies else None),
        "last_100_mean_ms": (sum(uploader.latencies_ms[-100:]) / min(100, len(latencies))
                             if latencies else None),
        "segments": uploader.segments, "points": uploader.points,
        "segments_per_scan": round(uploader.segments / len(latencies), 2) if latencies else None,
        "retries_503": uploader.retries, "failures": uploader.failures,
        "errors": uploader.errors,
        "view_size": [views[0].get("width"), views[0].get("height")],
    }
    for key, value in summary["latency_ms"].items():
        if value is not None:
            summary["latency_ms"][key] = round(value, 1)
    for key in ("first_100_mean_ms", "last_100_mean_ms"):
        if summary[key] is not None:
            summary[key] = round(summary[key], 1)
    json.dump(summary, open(args.out, "w"), indent=1)
    print("upload: %d scans in %.1f s (%.2f/s), p50 %s ms, p99 %s ms, %d segments, "
          "%d retries, %d failures" % (summary["uploads"], seconds, summary["uploads_per_s"] or 0,
                                       summary["latency_ms"]["p50"], summary["latency_ms"]["p99"],
                                       summary["segments"], uploader.retries, uploader.failures))
    return 0 if uploader.failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
