-- wrk script for the affmapd benchmark.
--   WRK_TOKEN     bearer token sent with every request ("" none)
--   WRK_DELAY_MS  pause of each connection between its requests (paced runs; unset: none)
--   WRK_REPORT    file the JSON summary is written to (latencies in milliseconds)
local token = os.getenv("WRK_TOKEN") or ""
if token ~= "" then
  wrk.headers["Authorization"] = "Bearer " .. token
end

local delay_ms = tonumber(os.getenv("WRK_DELAY_MS") or "")
if delay_ms and delay_ms > 0 then
  function delay()
    return delay_ms
  end
end

function done(summary, latency, requests)
  local seconds = summary.duration / 1e6
  local errors = summary.errors
  local report = string.format(
    '{"requests": %d, "seconds": %.3f, "requests_per_s": %.1f, "bytes": %d, ' ..
    '"latency_ms": {"p50": %.3f, "p90": %.3f, "p99": %.3f, "p999": %.3f, "max": %.3f, ' ..
    '"mean": %.3f, "stdev": %.3f}, "errors": {"connect": %d, "read": %d, "write": %d, ' ..
    '"status": %d, "timeout": %d}}',
    summary.requests, seconds, summary.requests / seconds, summary.bytes,
    latency:percentile(50) / 1e3, latency:percentile(90) / 1e3, latency:percentile(99) / 1e3,
    latency:percentile(99.9) / 1e3, latency.max / 1e3, latency.mean / 1e3, latency.stdev / 1e3,
    errors.connect, errors.read, errors.write, errors.status, errors.timeout)
  local path = os.getenv("WRK_REPORT")
  if path and path ~= "" then
    local file = assert(io.open(path, "w"))
    file:write(report, "\n")
    file:close()
  end
  io.write("report: ", report, "\n")
end
