// Keeps the large per-frame buffers (clouds, normals, per-point ids: several MB each) in the
// heap between frames. glibc serves blocks above its mmap threshold with fresh mappings and
// returns them on free, so every frame page-faults its buffers in again; on the 2-core VM this
// project is measured on that costs a third of segmentation (docs/benchmarks.md).
#pragma once

namespace affmap {

/// Raises glibc's mmap threshold to 64 MiB and its trim threshold to 256 MiB, unless the
/// environment already tunes malloc (GLIBC_TUNABLES set) or AFFMAP_MALLOC_DEFAULTS=1. Call
/// once at the start of main, before any thread starts.
void TuneAllocatorForFrames();

}  // namespace affmap
