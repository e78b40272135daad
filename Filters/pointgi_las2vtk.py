#!/usr/bin/env python3
"""Decode a LAS/LAZ file for VTK: streamed in chunks, or as a binary legacy .vtk POLYDATA.

    pointgi_las2vtk.py --stream INPUT.las|.laz [--max-level L]   (binary chunks on stdout)
    pointgi_las2vtk.py INPUT.las|.laz OUTPUT.vtk

--stream is what vtkPointGILASReader runs: no temporary file, and the reader
fills its arrays and ParaView's progress bar chunk by chunk as laspy decodes
them (laspy's chunk_iterator, CHUNK points at a time). The stream, all little
endian:
  one line of JSON: {"count", "version", "point_format", "scales", "offsets",
                     "rgb" (true for formats with colour), "crs", "crs_source";
                     COPC files also "copc", "copc_points" and "level_counts",
                     the points per level from the octree's hierarchy}
  then per chunk: int64 n (> 0), then n x 3 float64 x y z, n uint16 intensity,
                  n uint8 classification, n uint8 return number, n uint8
                  number of returns, for COPC files n uint8 octree level, and
                  with colour n x 3 uint16 red green blue
                  (as stored: the reader shifts 16-bit colour to 8 bits once it
                  has seen every point)
                  For COPC files, int64 -1 after each level's last chunk (the
                  reader can stop at a level's end: vtkPointGILASReader's
                  COPCFirstPoints).
  then int64 0.
COPC files (Cloud Optimized Point Cloud: LAZ 1.4 in octree order, a "copc" info
VLR) are read by level of detail through laspy's CopcReader, coarsest first, so
the first points of the stream are an even subset of the cloud; --max-level L
stops after level L.
An error (also halfway) prints its "pointgi-las: error:" line on stderr and
exits with status 1; the reader then drops what it read.

Decoding is laspy's (LAS 1.0-1.4, point formats 0-10) with the lazrs backend for
LAZ; this script only lays the result out for VTK, so that the C++ reader
vtkPointGILASReader (ParaView's File > Open, pvpython, pointgi-prepare) can run
it in the project's venv without ParaView's Python.

Output: double-precision points (scaled and offset coordinates, exactly as in
the file), one vertex cell per point, and point arrays
  RGB             unsigned char x3 (from LAS 16-bit colour: values > 255 are
                  shifted down by 8 bits; files that store 8-bit values in
                  the 16-bit fields are kept as they are); formats with colour only
  Intensity       unsigned short
  Classification  unsigned char
  ReturnNumber    unsigned char
  NumberOfReturns unsigned char
Field data: LASVersion, LASPointFormat, LASScale, LASOffset, and when the file
has a coordinate reference system, CRSBytes and CRSSourceBytes: the CRS as text
(UTF-8 bytes; vtkPointGILASReader turns them into the string arrays "CRS" and
"CRSSource"). The CRS comes from the OGC WKT VLR (LASF_Projection 2112, LAS 1.4
and many 1.2 files) when present, verbatim; else from the GeoTIFF keys
(LASF_Projection 34735-34737): as WKT when pyproj is importable
(laspy's header.parse_crs()), otherwise "EPSG:<code>" of the projected or
geographic CRS key, or the GeoTIFF citation of a user-defined CRS.

Errors (unreadable, not LAS, corrupt or truncated) print one line starting
with "pointgi-las: error:" on stderr and exit with status 1.
"""
import os
import sys


def fail(msg):
    sys.stderr.write("pointgi-las: error: %s\n" % msg)
    sys.exit(1)


class LasError(Exception):
    """A LAS/LAZ file that cannot be used, with a message for the user."""


def read_las(path):
    """Return a dict of numpy arrays read from a LAS/LAZ file (raises LasError)."""
    import numpy as np
    f, header, size = open_las(path)
    expected = int(header.point_count)
    try:
        with f:
            las = f.read()
    except Exception as e:  # laspy/lazrs raise several types for bad data
        kind = type(e).__name__
        raise LasError(
            "'%s' is not a readable LAS/LAZ file or is corrupt/truncated (%d bytes): %s: %s"
            % (path, size, kind, e))
    n = len(las.points)
    if n != expected:
        raise LasError(
            "'%s' is truncated: the header announces %d points, %d could be read"
            % (path, expected, n))
    x = np.asarray(las.x, dtype=np.float64)
    y = np.asarray(las.y, dtype=np.float64)
    z = np.asarray(las.z, dtype=np.float64)
    out = {
        "points": np.column_stack([x, y, z]),
        "Intensity": np.asarray(las.intensity, dtype=np.uint16),
        "Classification": np.asarray(las.classification, dtype=np.uint8),
        "ReturnNumber": np.asarray(las.return_number, dtype=np.uint8),
        "NumberOfReturns": np.asarray(las.number_of_returns, dtype=np.uint8),
        "version": str(header.version),
        "point_format": int(header.point_format.id),
        "scales": np.asarray(header.scales, dtype=np.float64),
        "offsets": np.asarray(header.offsets, dtype=np.float64),
    }
    out["crs"], out["crs_source"] = read_crs(header)
    names = set(las.point_format.dimension_names)
    if {"red", "green", "blue"} <= names:
        rgb = np.column_stack([np.asarray(las.red), np.asarray(las.green),
                               np.asarray(las.blue)]).astype(np.uint16)
        if n and rgb.max() > 255:
            rgb = rgb >> 8
        out["RGB"] = rgb.astype(np.uint8)
    if n and not np.all(np.isfinite(out["points"])):
        raise LasError("'%s' has non-finite coordinates (corrupt header scales/offsets?)" % path)
    return out


CHUNK = int(os.environ.get("POINTGI_LAS_CHUNK", "1000000"))  # points per chunk (tests: fewer)


def open_las(path):
    """(laspy reader, header, file size) of a LAS/LAZ file (raises LasError)."""
    try:
        import laspy
    except ImportError as e:
        raise LasError(
            "laspy is not installed in this Python (%s): run ./pointgi setup (%s)"
            % (sys.executable, e))
    if not os.path.isfile(path):
        raise LasError("cannot read '%s': no such file" % path)
    size = os.path.getsize(path)
    try:
        f = laspy.open(path)
    except Exception as e:
        raise LasError(
            "'%s' is not a readable LAS/LAZ file or is corrupt/truncated (%d bytes): %s: %s"
            % (path, size, type(e).__name__, e))
    header = f.header
    expected = int(header.point_count)
    if not header.are_points_compressed:
        need = int(header.offset_to_point_data) + expected * int(header.point_format.size)
        if size < need:
            f.close()
            raise LasError(
                "'%s' is truncated: %d points of %d bytes after byte %d need %d bytes, "
                "the file has %d" % (path, expected, header.point_format.size,
                                     header.offset_to_point_data, need, size))
    return f, header, size


def is_copc(header):
    """Whether a LAS header has COPC's info VLR (user id "copc", record 1)."""
    return any(getattr(v, "user_id", "") == "copc" and getattr(v, "record_id", -1) == 1
               for v in header.vlrs)


def stream_las(path, out, max_level=-1):
    """Write the --stream protocol for path to the binary file out (raises LasError)."""
    import json
    import struct
    import numpy as np
    f, header, size = open_las(path)
    if is_copc(header):
        f.close()
        return stream_copc(path, header, size, out, max_level)
    with f:
        expected = int(header.point_count)
        rgb = {"red", "green", "blue"} <= set(header.point_format.dimension_names)
        crs, source = read_crs(header)
        meta = {"count": expected, "version": str(header.version),
                "point_format": int(header.point_format.id),
                "scales": [float(v) for v in header.scales],
                "offsets": [float(v) for v in header.offsets],
                "rgb": bool(rgb), "crs": crs, "crs_source": source}
        out.write(json.dumps(meta).encode("utf-8") + b"\n")
        done = 0
        try:
            for chunk in f.chunk_iterator(CHUNK):
                n = len(chunk)
                if n == 0:
                    continue
                write_chunk(out, chunk, rgb)
                done += n
        except BrokenPipeError:
            raise
        except Exception as e:  # laspy/lazrs raise several types for bad data
            raise LasError(
                "'%s' is not a readable LAS/LAZ file or is corrupt/truncated (%d bytes): %s: %s"
                % (path, size, type(e).__name__, e))
        if done != expected:
            raise LasError("'%s' is truncated: the header announces %d points, %d could be read"
                           % (path, expected, done))
        out.write(struct.pack("<q", 0))
        out.flush()


def write_chunk(out, chunk, rgb, level=None):
    """One chunk of the --stream protocol (a laspy point record; level: COPC's, or None)."""
    import struct
    import numpy as np
    n = len(chunk)
    xyz = np.empty((n, 3), dtype="<f8")
    xyz[:, 0] = chunk.x
    xyz[:, 1] = chunk.y
    xyz[:, 2] = chunk.z
    parts = [struct.pack("<q", n), xyz.tobytes(),
             np.asarray(chunk.intensity, dtype="<u2").tobytes(),
             np.asarray(chunk.classification, dtype="u1").tobytes(),
             np.asarray(chunk.return_number, dtype="u1").tobytes(),
             np.asarray(chunk.number_of_returns, dtype="u1").tobytes()]
    if level is not None:
        parts.append(np.full(n, level, dtype="u1").tobytes())
    if rgb:
        c = np.empty((n, 3), dtype="<u2")
        c[:, 0] = chunk.red
        c[:, 1] = chunk.green
        c[:, 2] = chunk.blue
        parts.append(c.tobytes())
    for p in parts:
        out.write(p)


def stream_copc(path, header, size, out, max_level):
    """The --stream protocol for a COPC file, level by level, coarsest first: each level is
    queried and sent before the next is decoded."""
    import json
    import struct
    import laspy
    try:
        reader = laspy.CopcReader.open(path)
    except Exception as e:
        raise LasError("'%s' has a COPC info record but cannot be read as COPC: %s: %s"
                       % (path, type(e).__name__, e))
    with reader:
        rgb = {"red", "green", "blue"} <= set(header.point_format.dimension_names)
        crs, source = read_crs(header)
        expected = int(header.point_count)
        # count: what the reader reserves and its progress bar counts towards (unknown
        # when only the coarse levels are read).
        meta = {"count": expected if max_level < 0 else 0, "version": str(header.version),
                "point_format": int(header.point_format.id),
                "scales": [float(v) for v in header.scales],
                "offsets": [float(v) for v in header.offsets],
                "rgb": bool(rgb), "crs": crs, "crs_source": source,
                "copc": True, "copc_points": expected,
                "level_counts": level_counts(reader)}
        out.write(json.dumps(meta).encode("utf-8") + b"\n")
        total = 0
        level = 0
        while max_level < 0 or level <= max_level:
            try:
                points = reader.query(level=level)
            except Exception as e:
                raise LasError("'%s' is not a readable COPC file (level %d): %s: %s"
                               % (path, level, type(e).__name__, e))
            if len(points) == 0:
                break  # the octree has no gaps: the first empty level ends it
            for start in range(0, len(points), CHUNK):
                write_chunk(out, points[start:start + CHUNK], rgb, level)
            out.write(struct.pack("<q", -1))  # the level is complete
            out.flush()
            total += len(points)
            level += 1
        if max_level < 0 and total != expected:
            raise LasError("'%s' is truncated: the header announces %d points, its COPC octree "
                           "holds %d" % (path, expected, total))
        out.write(struct.pack("<q", 0))
        out.flush()


def level_counts(reader):
    """Points per octree level of a COPC file from its hierarchy alone (no point is
    decoded), or [] when laspy's hierarchy cannot be walked."""
    try:
        from laspy.copc import load_octree_for_query
        nodes = load_octree_for_query(reader.source, reader.copc_info, reader.root_page)
        counts = {}
        for node in nodes:
            counts[node.key.level] = counts.get(node.key.level, 0) + int(node.point_count)
        return [counts.get(k, 0) for k in range(max(counts) + 1)] if counts else []
    except Exception:  # an older or newer laspy: the reader then pauses by count
        return []


def read_crs(header):
    """(crs text, source) of a laspy header, or ("", "") when the file has none."""
    vlrs = list(header.vlrs) + list(getattr(header, "evlrs", None) or [])
    for v in vlrs:
        if type(v).__name__ == "WktCoordinateSystemVlr" and getattr(v, "string", ""):
            return v.string.strip("\x00 \n"), "LAS WKT VLR (LASF_Projection 2112)"
    geokeys = [v for v in vlrs if type(v).__name__ == "GeoKeyDirectoryVlr"]
    if not geokeys:
        return "", ""
    try:
        crs = header.parse_crs()
        if crs is not None:
            return crs.to_wkt(), "LAS GeoTIFF keys (LASF_Projection 34735), via pyproj"
    except Exception:  # pyproj missing or keys it cannot read
        pass
    keys = {k.id: k for k in geokeys[0].geo_keys}
    for key_id in (3072, 2048):   # ProjectedCSTypeGeoKey, GeographicTypeGeoKey
        k = keys.get(key_id)
        if k is not None and k.tiff_tag_location == 0 and 0 < k.value_offset < 32767:
            return "EPSG:%d" % k.value_offset, "LAS GeoTIFF keys (LASF_Projection 34735)"
    ascii_vlr = [v for v in vlrs if type(v).__name__ == "GeoAsciiParamsVlr"]
    citation = "|".join(s for s in (ascii_vlr[0].strings if ascii_vlr else []) if s).strip("|")
    return ("GeoTIFF user-defined CRS: " + citation if citation else "GeoTIFF user-defined CRS"), \
        "LAS GeoTIFF keys (LASF_Projection 34735)"


def write_vtk(data, path):
    """Binary legacy VTK (big-endian), classic cell layout (readable by VTK 9.2)."""
    import numpy as np
    pts = data["points"]
    n = pts.shape[0]
    with open(path, "wb") as f:
        w = f.write
        w(b"# vtk DataFile Version 3.0\nPointGI LAS/LAZ import\nBINARY\nDATASET POLYDATA\n")
        crs = [(name, text.encode("utf-8")) for name, text in (
            ("CRSBytes", data.get("crs", "")), ("CRSSourceBytes", data.get("crs_source", ""))) if text]
        w(("FIELD FieldData %d\n" % (4 + len(crs))).encode())
        for name, raw in crs:
            w(("%s 1 %d unsigned_char\n" % (name, len(raw))).encode())
            w(raw)
            w(b"\n")
        for name, arr, typ in (("LASScale", data["scales"], "double"),
                               ("LASOffset", data["offsets"], "double")):
            w(("%s 3 1 %s\n" % (name, typ)).encode())
            w(np.asarray(arr, dtype=">f8").tobytes())
            w(b"\n")
        w(b"LASPointFormat 1 1 int\n")
        w(np.asarray([data["point_format"]], dtype=">i4").tobytes())
        w(b"\n")
        major, minor = (data["version"].split(".") + ["0"])[:2]
        w(b"LASVersion 2 1 int\n")
        w(np.asarray([int(major), int(minor)], dtype=">i4").tobytes())
        w(b"\n")
        w(("POINTS %d double\n" % n).encode())
        w(np.ascontiguousarray(pts, dtype=">f8").tobytes())
        w(b"\n")
        if n:
            cells = np.empty((n, 2), dtype=">i4")
            cells[:, 0] = 1
            cells[:, 1] = np.arange(n, dtype=np.int64)
            w(("VERTICES %d %d\n" % (n, 2 * n)).encode())
            w(cells.tobytes())
            w(b"\n")
        arrays = [(k, data[k], t) for k, t in (
            ("RGB", "unsigned_char"), ("Intensity", "unsigned_short"),
            ("Classification", "unsigned_char"), ("ReturnNumber", "unsigned_char"),
            ("NumberOfReturns", "unsigned_char")) if k in data]
        w(("POINT_DATA %d\nFIELD PointArrays %d\n" % (n, len(arrays))).encode())
        be = {"unsigned_char": ">u1", "unsigned_short": ">u2"}
        for name, arr, typ in arrays:
            comps = arr.shape[1] if arr.ndim == 2 else 1
            w(("%s %d %d %s\n" % (name, comps, n, typ)).encode())
            w(np.ascontiguousarray(arr, dtype=be[typ]).tobytes())
            w(b"\n")


def main(argv):
    if len(argv) in (3, 5) and argv[1] == "--stream" and (len(argv) == 3 or argv[3] == "--max-level"):
        try:
            stream_las(argv[2], sys.stdout.buffer, int(argv[4]) if len(argv) == 5 else -1)
        except LasError as e:
            fail(str(e))
        except BrokenPipeError:
            return 1  # the reader stopped (aborted)
        return 0
    if len(argv) != 3 or argv[1] in ("-h", "--help"):
        sys.stderr.write("usage: pointgi_las2vtk.py --stream INPUT.las|.laz [--max-level L]\n"
                         "       pointgi_las2vtk.py INPUT.las|.laz OUTPUT.vtk\n")
        return 2
    try:
        data = read_las(argv[1])
    except LasError as e:
        fail(str(e))
    write_vtk(data, argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
