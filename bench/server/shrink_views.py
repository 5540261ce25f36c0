#!/usr/bin/env python3
"""Makes small organised views for filling a benchmark map quickly.

    shrink_views.py --stride S --out DIR SCENE_DIR...

Reads every view of each scene folder (scene.json + PCD, binary or binary_compressed), keeps
every S-th pixel of every S-th row (640 x 480 with S = 4 gives 160 x 120), and writes binary
PCDs with fields x y z rgb to DIR, plus DIR/views.json: [{"file", "sensor_pose",
"width", "height"}]. Python standard library only.
"""
import argparse
import json
import os
import struct
import sys
from array import array


def lzf_decompress(data, out_len):
    """Decompresses LZF (liblzf's format, as PCD binary_compressed uses)."""
    out = bytearray(out_len)
    ip, op, end = 0, 0, len(data)
    while ip < end:
        ctrl = data[ip]
        ip += 1
        if ctrl < 32:  # a literal run of ctrl + 1 bytes
            run = ctrl + 1
            out[op:op + run] = data[ip:ip + run]
            ip += run
            op += run
            continue
        run = ctrl >> 5
        ref = op - ((ctrl & 0x1F) << 8) - 1
        if run == 7:
            run += data[ip]
            ip += 1
        ref -= data[ip]
        ip += 1
        run += 2
        if ref + run <= op:
            out[op:op + run] = out[ref:ref + run]
        else:  # the copy overlaps what it writes
            for k in range(run):
                out[op + k] = out[ref + k]
        op += run
    if op != out_len:
        raise ValueError("LZF: %d bytes decoded, %d expected" % (op, out_len))
    return bytes(out)


def read_pcd(path):
    """(header dict, {field: array}) of a binary or binary_compressed PCD with 4-byte fields."""
    with open(path, "rb") as f:
        blob = f.read()
    header, offset = {}, 0
    while True:
        newline = blob.index(b"\n", offset)
        line = blob[offset:newline].decode("ascii").strip()
        offset = newline + 1
        if not line or line.startswith("#"):
            continue
        key, _, value = line.partition(" ")
        header[key] = value.split()
        if key == "DATA":
            break
    fields = header["FIELDS"]
    if any(s != "4" for s in header["SIZE"]) or any(c != "1" for c in header["COUNT"]):
        raise ValueError("%s: only 4-byte, count-1 fields are supported" % path)
    points = int(header["WIDTH"][0]) * int(header["HEIGHT"][0])
    codes = {"F": "f", "U": "I", "I": "i"}
    kind = header["DATA"][0]
    columns = {}
    if kind == "binary_compressed":
        packed, unpacked = struct.unpack_from("<II", blob, offset)
        raw = lzf_decompress(blob[offset + 8:offset + 8 + packed], unpacked)
        for i, (name, code) in enumerate(zip(fields, header["TYPE"])):
            columns[name] = array(codes[code], raw[i * 4 * points:(i + 1) * 4 * points])
    elif kind == "binary":
        stride = 4 * len(fields)
        raw = blob[offset:offset + stride * points]
        for i, (name, code) in enumerate(zip(fields, header["TYPE"])):
            column = array(codes[code])
            column.frombytes(b"".join(raw[p * stride + 4 * i:p * stride + 4 * i + 4]
                                      for p in range(points)))
            columns[name] = column
    else:
        raise ValueError("%s: DATA %s is not supported" % (path, kind))
    return header, columns


def write_small_pcd(path, header, columns, stride):
    """Writes the stride-decimated organised view as a binary x y z rgb PCD."""
    width, height = int(header["WIDTH"][0]), int(header["HEIGHT"][0])
    keep = [r * width + c for r in range(0, height, stride) for c in range(0, width, stride)]
    out_w, out_h = len(range(0, width, stride)), len(range(0, height, stride))
    names = [n for n in ("x", "y", "z", "rgb") if n in columns]
    body = bytearray()
    for index in keep:
        for name in names:
            body += struct.pack("<f" if columns[name].typecode == "f" else "<I",
                                columns[name][index])
    text = ("# .PCD v0.7 - decimated by shrink_views.py\nVERSION 0.7\nFIELDS %s\nSIZE %s\n"
            "TYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\n"
            "DATA binary\n") % (" ".join(names), " ".join("4" for _ in names),
                                " ".join("F" if columns[n].typecode == "f" else "U"
                                         for n in names),
                                " ".join("1" for _ in names), out_w, out_h, out_w * out_h)
    with open(path, "wb") as f:
        f.write(text.encode("ascii") + bytes(body))
    return out_w, out_h


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--stride", type=int, default=4)
    parser.add_argument("--out", required=True)
    parser.add_argument("scenes", nargs="+")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    views = []
    for scene_dir in args.scenes:
        scene = json.load(open(os.path.join(scene_dir, "scene.json")))
        name = os.path.basename(os.path.normpath(scene_dir))
        for view in scene["views"]:
            header, columns = read_pcd(os.path.join(scene_dir, view["file"]))
            file = "%s_%s" % (name, view["file"])
            width, height = write_small_pcd(os.path.join(args.out, file), header, columns,
                                            args.stride)
            views.append({"file": file, "sensor_pose": view["sensor_pose"],
                          "width": width, "height": height})
    json.dump(views, open(os.path.join(args.out, "views.json"), "w"), indent=1)
    print("shrink_views: %d views of %dx%d in %s" % (len(views), views[0]["width"],
                                                      views[0]["height"], args.out))


if __name__ == "__main__":
    sys.exit(main())
