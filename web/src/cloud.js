// Parses the binary cloud of GET /v1/maps/{map}/scans/{id}/cloud:
// "AFMC", uint32 version 1, uint32 count, then per point float32 x, y, z, int32 segment,
// uint32 rgb (0x00RRGGBB); little-endian, 20 bytes a point.

const MAGIC = 0x434d4641; // "AFMC" read as a little-endian uint32
const HEADER_BYTES = 12;
const POINT_BYTES = 20;

/**
 * Returns { positions: Float32Array(3n), segments: Int32Array(n), colors: Float32Array(3n) }
 * (colours in 0..1), or throws an Error naming what is wrong with the bytes.
 */
export function parseCloud(buffer) {
  if (buffer.byteLength < HEADER_BYTES) throw new Error('cloud: shorter than its header');
  const view = new DataView(buffer);
  if (view.getUint32(0, true) !== MAGIC) throw new Error('cloud: not an AFMC body');
  const version = view.getUint32(4, true);
  if (version !== 1) throw new Error(`cloud: unknown version ${version}`);
  const count = view.getUint32(8, true);
  if (buffer.byteLength < HEADER_BYTES + count * POINT_BYTES) {
    throw new Error(`cloud: ${count} points promised, ${buffer.byteLength} bytes sent`);
  }
  const positions = new Float32Array(count * 3);
  const segments = new Int32Array(count);
  const colors = new Float32Array(count * 3);
  for (let i = 0, at = HEADER_BYTES; i < count; i += 1, at += POINT_BYTES) {
    positions[3 * i] = view.getFloat32(at, true);
    positions[3 * i + 1] = view.getFloat32(at + 4, true);
    positions[3 * i + 2] = view.getFloat32(at + 8, true);
    segments[i] = view.getInt32(at + 12, true);
    const rgb = view.getUint32(at + 16, true);
    colors[3 * i] = ((rgb >> 16) & 0xff) / 255;
    colors[3 * i + 1] = ((rgb >> 8) & 0xff) / 255;
    colors[3 * i + 2] = (rgb & 0xff) / 255;
  }
  return { positions, segments, colors };
}
