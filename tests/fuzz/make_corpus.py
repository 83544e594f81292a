#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz targets into tests/fuzz/corpus/<target>/ (committed; run
again only to change the seeds). The headers follow raw_fuzz.cpp and gdal_fuzz.cpp. The
GeoTIFF and PNG seeds are made from an ASCII grid with gdal_translate (gdal-bin)."""
import os
import pathlib
import shutil
import struct
import subprocess
import tempfile
import zlib

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
CORPUS = HERE / "corpus"


def put(target, name, data):
    d = CORPUS / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def presets():
    for toml in sorted((ROOT / "presets").glob("*.toml")):
        put("preset", toml.name, toml.read_bytes())
    put("preset", "empty.toml", "")
    put("preset", "syntax-error.toml", "name = \"x\"\n[water\nlevel = 3\n")
    put("preset", "unknown-key.toml", "[water]\nlevle = 3.5\n")
    put("preset", "wrong-type.toml", "[sim]\nspacing = [1, 2]\nduration = \"long\"\n")
    put("preset", "layers.toml",
        "[[layers]]\nname = \"a\"\nthickness = 2\ncolour = [0.1, 0.2, 0.3]\n"
        "[[layers]]\nname = \"b\"\ntop = 3.0\ndip = 10\ndip_direction = 90\n"
        "[[layers]]\nname = \"c\"\ntop_raster = \"t.tif\"\nnoise_amplitude = 1e308\n"
        "[[layers]]\nname = \"bed\"\nerodible = false\n")
    put("preset", "auto.toml", "[sim]\nspacing = \"auto\"\nmax_particles = 4294967295\nseed = -1\n")


def overrides():
    lines = {
        "scene": "water.level=3.5\nsim.spacing=auto\nname=\"a \\u00e9 b\"\nforces.periodic=true",
        "layers": "layers[1].activation_energy=0.3\nlayers.shale.thickness=2\n"
                  "layers[2].top=4\nlayers[2].dip=30\nlayers[0].colour=[0.5, 0.5, 0.5]",
        "bad": "water.levle=1\nlayers[99].thickness=1\nlayers[x].name=a\nsim.duration=nan\n"
               "layers.nosuch.top=1\n=\nlayers[0].top=1\nseed=-5",
    }
    for i, (name, text) in enumerate(lines.items()):
        put("override", name, bytes([i]) + text.encode())


def raw():
    def header(flags, width, height, doubles=()):
        return (bytes([flags]) + struct.pack("<hh", width, height) +
                b"".join(struct.pack("<d", d) for d in doubles))
    r32 = b"".join(struct.pack("<f", v) for v in (1.0, 2.0, float("nan"), 4.0e9, -3.5, 0.0))
    put("raw", "r32-3x2", header(0, 3, 2) + r32)
    put("raw", "r32-fit", header(16, 2, 0) + r32)
    put("raw", "r32-wrong-size", header(0, 4, 4) + r32)
    r16 = struct.pack("<6H", 0, 1, 65535, 32768, 7, 9)
    put("raw", "r16-range", header(1 | 2 | 4, 3, 2, (2.5, -10.0, 250.0)) + r16)
    put("raw", "r16-no-range", header(1, 3, 2) + r16)
    put("raw", "r16-upper-absurd", header(1 | 4 | 8 | 32, 6, 1, (0.0, 1.0e6, 100.0)) + r16)


def gdal():
    asc = ("ncols 4\nnrows 3\nxllcorner 500000\nyllcorner 4000000\ncellsize 30\n"
           "NODATA_value -9999\n1 2 3 4\n5 -9999 7 8\n9 10 11 12\n")
    put("gdal", "grid.asc", bytes([0, 1]) + asc.encode())
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "g.asc")
        pathlib.Path(src).write_text(asc)
        tif, png = os.path.join(tmp, "g.tif"), os.path.join(tmp, "g.png")
        subprocess.run(["gdal_translate", "-q", "-a_srs", "EPSG:32632", "-ot", "Float32", src, tif],
                       check=True)
        subprocess.run(["gdal_translate", "-q", "-of", "PNG", "-ot", "UInt16", src, png],
                       check=True)
        geo = os.path.join(tmp, "geo.tif")
        subprocess.run(["gdal_translate", "-q", "-a_srs", "EPSG:4326", "-a_ullr", "10", "46", "10.4",
                        "45.7", "-ot", "Int16", src, geo], check=True)
        put("gdal", "utm.tif", bytes([0, 0]) + pathlib.Path(tif).read_bytes())
        put("gdal", "srcwin.tif", bytes([2, 0]) + struct.pack("<4h", 1, 1, 2, 2) +
            pathlib.Path(tif).read_bytes())
        put("gdal", "projwin.tif", bytes([4, 0]) +
            struct.pack("<4d", 500030, 4000090, 500090, 4000030) + pathlib.Path(tif).read_bytes())
        put("gdal", "range.png", bytes([8, 2]) + struct.pack("<2d", 0.0, 100.0) +
            pathlib.Path(png).read_bytes())
        put("gdal", "geographic.tif", bytes([32 | 1, 0, 1]) + struct.pack("<d", 111000.0) +
            pathlib.Path(geo).read_bytes())


def checkpoints():
    def text(s):
        b = s.encode()
        return struct.pack("<Q", len(b)) + b

    def array(fmt, values):
        return struct.pack("<Q", len(values)) + b"".join(struct.pack("<" + fmt, *v) for v in values)

    def checkpoint(n, dfsph, ids=None, version="0.1.0"):
        ids = ids if ids is not None else list(range(n))
        payload = text(version) + struct.pack("<I", 2) + text("config") + text("[sim]\n") + \
            text("wall_seconds") + text("1.5")
        payload += struct.pack("<qdffffqqiqq", 7, 0.035, 0.005, 0.005, 0.005, 1.25, 0, 0, 0, 0, 3)
        payload += struct.pack("<BBf", 1, 0, 0.005 if dfsph else 0.0)
        kinds = [float(i % 4) for i in range(n)]
        payload += array("ffff", [(0.1 * i, 0.2, 0.3, kinds[i]) for i in range(n)])
        payload += array("ffff", [(0.0, -0.1, 0.0, 0.0)] * n)
        payload += array("ff", [(1000.0, 0.01)] * n)
        payload += array("ff", [(0.5, 2.0)] * n)
        payload += array("ff", [(0.0, 0.0)] * (n if dfsph else 0))
        payload += array("f", [(0.0,)] * n)
        payload += array("f", [(0.05,)] * n)
        payload += array("f", [(-1.0,)] * n)
        payload += array("i", [(i % 2,) for i in range(n)])
        payload += array("I", [(i,) for i in ids])
        head = b"STRATACK" + struct.pack("<IIQ", 1, 0x01020304, len(payload)) + payload
        return head + struct.pack("<I", zlib.crc32(head))

    # Byte 0 (checkpoint_fuzz.cpp): 2 = restamp with the fuzzed build's stamp, 1 = reseal.
    put("checkpoint", "wcsph", bytes([3]) + checkpoint(4, False))
    put("checkpoint", "dfsph", bytes([3]) + checkpoint(3, True))
    put("checkpoint", "resealed-duplicate-id", bytes([3]) + checkpoint(3, False, ids=[0, 2, 2]))
    put("checkpoint", "other-version", bytes([0]) + checkpoint(2, False, version="0.0.1"))
    put("checkpoint", "truncated", bytes([3]) + checkpoint(4, False)[:70])


if __name__ == "__main__":
    shutil.rmtree(CORPUS, ignore_errors=True)
    presets()
    overrides()
    raw()
    checkpoints()
    gdal()
