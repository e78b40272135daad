#!/usr/bin/env python3
"""Write a LAS/LAZ file as COPC (Cloud Optimized Point Cloud), for benchmarks.

    .venv/bin/python Benchmarks/make_copc.py INPUT.laz OUTPUT.copc.laz

laspy reads COPC but does not write it; copclib (pip, its FileWriter) writes the
octree's nodes. The octree is built here: a cube around the points, each node
split into G^3 cells (G = 128, the COPC spacing 2 halfsize / G at the root); at
depth d the remaining points give one point per occupied cell of the 128 2^d
grid to that depth's nodes, until every point has a node (the deepest level
takes the rest). So each level is an even subset, about four times the one
above on a surface, as in COPC files written by PDAL or untwine. Points are
written in LAS 1.4 point format 7 (xyz, intensity, returns, classification,
GPS time 0, RGB), with the input's scales and offsets. `./pointgi bench copc`
uses it (Benchmarks/copc_first.py).
"""
import sys

G = 128


def main(src_path, out_path):
    import laspy
    import numpy as np
    import copclib as copc

    src = laspy.read(src_path)
    n = len(src.points)
    X = np.asarray(src.X, dtype=np.int64)
    Y = np.asarray(src.Y, dtype=np.int64)
    Z = np.asarray(src.Z, dtype=np.int64)
    scale = [float(v) for v in src.header.scales]
    offset = [float(v) for v in src.header.offsets]
    xyz = np.stack([X * scale[0] + offset[0], Y * scale[1] + offset[1], Z * scale[2] + offset[2]], axis=1)
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    center = 0.5 * (lo + hi)
    half = 0.5 * float(np.max(hi - lo)) * 1.0001 + 1e-9
    rel = (xyz - (center - half)) / (2.0 * half)  # in [0, 1)
    rel = np.clip(rel, 0.0, 1.0 - 1e-12)

    # Point records, format 7 (36 bytes).
    dt = np.dtype([("X", "<i4"), ("Y", "<i4"), ("Z", "<i4"), ("intensity", "<u2"), ("returns", "u1"),
                   ("flags", "u1"), ("classification", "u1"), ("user_data", "u1"), ("scan_angle", "<i2"),
                   ("point_source_id", "<u2"), ("gps_time", "<f8"), ("red", "<u2"), ("green", "<u2"),
                   ("blue", "<u2")])
    rec = np.zeros(n, dtype=dt)
    rec["X"], rec["Y"], rec["Z"] = X, Y, Z
    rec["intensity"] = np.asarray(src.intensity)
    rn = np.clip(np.asarray(src.return_number), 1, 15).astype(np.uint8)
    nr = np.clip(np.asarray(src.number_of_returns), 1, 15).astype(np.uint8)
    rec["returns"] = rn | (nr << 4)
    rec["classification"] = np.asarray(src.classification)
    names = set(src.point_format.dimension_names)
    if {"red", "green", "blue"} <= names:
        rec["red"], rec["green"], rec["blue"] = src.red, src.green, src.blue

    cfg = copc.CopcConfigWriter(7, copc.Vector3(*scale), copc.Vector3(*offset))
    cfg.las_header.min = copc.Vector3(*lo.tolist())
    cfg.las_header.max = copc.Vector3(*hi.tolist())
    cfg.copc_info.center_x, cfg.copc_info.center_y, cfg.copc_info.center_z = center.tolist()
    cfg.copc_info.halfsize = half
    cfg.copc_info.spacing = 2.0 * half / G
    writer = copc.FileWriter(out_path, cfg)

    remaining = np.arange(n)
    depth = 0
    levels = []
    while remaining.size:
        cells = G * (1 << depth)
        c = np.floor(rel[remaining] * cells).astype(np.int64)
        last = depth >= 20 or remaining.size <= 64
        if last:
            take = np.ones(remaining.size, dtype=bool)
        else:
            key = (c[:, 0] * cells + c[:, 1]) * cells + c[:, 2]
            _, first = np.unique(key, return_index=True)
            take = np.zeros(remaining.size, dtype=bool)
            take[first] = True
        ids = remaining[take]
        nodes = c[take] // G
        nkey = (nodes[:, 0] << 42) | (nodes[:, 1] << 21) | nodes[:, 2]
        order = np.argsort(nkey, kind="stable")
        ids, nkey, nodes = ids[order], nkey[order], nodes[order]
        bounds = np.flatnonzero(np.diff(nkey)) + 1
        starts = np.concatenate([[0], bounds])
        ends = np.concatenate([bounds, [ids.size]])
        for s, e in zip(starts, ends):
            k = nodes[s]
            data = rec[ids[s:e]].tobytes()
            writer.AddNode(copc.VoxelKey(depth, int(k[0]), int(k[1]), int(k[2])), copc.VectorChar(memoryview(np.frombuffer(data, dtype=np.int8))))
        levels.append(int(ids.size))
        remaining = remaining[~take]
        depth += 1
    writer.Close()
    print("%s: %d points, %d levels %s" % (out_path, n, len(levels), levels))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
