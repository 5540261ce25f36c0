// A small PNG decoder for the browser tests: 8-bit RGB or RGBA, non-interlaced (what Chromium's
// screenshots are), into { width, height, rgba: Uint8Array }. Throws on anything else.
import zlib from 'node:zlib';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

function paeth(a, b, c) {
  const p = a + b - c;
  const pa = Math.abs(p - a);
  const pb = Math.abs(p - b);
  const pc = Math.abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

/** Decodes a PNG buffer. */
export function decodePng(buf) {
  if (!buf.subarray(0, 8).equals(SIGNATURE)) throw new Error('not a PNG');
  let at = 8;
  let width = 0;
  let height = 0;
  let colorType = 0;
  const idat = [];
  while (at < buf.length) {
    const len = buf.readUInt32BE(at);
    const type = buf.toString('ascii', at + 4, at + 8);
    const data = buf.subarray(at + 8, at + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const depth = data[8];
      colorType = data[9];
      if (depth !== 8 || (colorType !== 2 && colorType !== 6) || data[12] !== 0) {
        throw new Error(`unsupported PNG: depth ${depth}, colour type ${colorType}, interlace ${data[12]}`);
      }
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
    at += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const bpp = colorType === 6 ? 4 : 3;
  const stride = width * bpp;
  const pixels = new Uint8Array(stride * height);
  for (let y = 0; y < height; y += 1) {
    const filter = raw[y * (stride + 1)];
    const src = y * (stride + 1) + 1;
    const dst = y * stride;
    for (let x = 0; x < stride; x += 1) {
      const a = x >= bpp ? pixels[dst + x - bpp] : 0;
      const b = y > 0 ? pixels[dst - stride + x] : 0;
      const c = x >= bpp && y > 0 ? pixels[dst - stride + x - bpp] : 0;
      const v = raw[src + x];
      let out;
      if (filter === 0) out = v;
      else if (filter === 1) out = v + a;
      else if (filter === 2) out = v + b;
      else if (filter === 3) out = v + ((a + b) >> 1);
      else if (filter === 4) out = v + paeth(a, b, c);
      else throw new Error(`bad PNG filter ${filter}`);
      pixels[dst + x] = out & 0xff;
    }
  }
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i += 1) {
    rgba[4 * i] = pixels[bpp * i];
    rgba[4 * i + 1] = pixels[bpp * i + 1];
    rgba[4 * i + 2] = pixels[bpp * i + 2];
    rgba[4 * i + 3] = bpp === 4 ? pixels[bpp * i + 3] : 255;
  }
  return { width, height, rgba };
}

/**
 * Pixel statistics of a screenshot of the 3D view: the fraction of "drawn" pixels (any channel
 * above 110, brighter than the background and the grid) and a 512-bin colour histogram of them.
 */
export function pixelStats(png) {
  const hist = new Float64Array(512);
  let drawn = 0;
  const n = png.width * png.height;
  for (let i = 0; i < n; i += 1) {
    const r = png.rgba[4 * i];
    const g = png.rgba[4 * i + 1];
    const b = png.rgba[4 * i + 2];
    if (Math.max(r, g, b) <= 110) continue;
    drawn += 1;
    hist[((r >> 5) << 6) | ((g >> 5) << 3) | (b >> 5)] += 1;
  }
  if (drawn) for (let k = 0; k < hist.length; k += 1) hist[k] /= drawn;
  return { drawnFraction: drawn / n, hist };
}

/** Half the L1 distance of two normalised histograms: 0 same colours, 1 disjoint. */
export function histogramDistance(a, b) {
  let d = 0;
  for (let k = 0; k < a.length; k += 1) d += Math.abs(a[k] - b[k]);
  return d / 2;
}
