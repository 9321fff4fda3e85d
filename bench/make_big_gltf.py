#!/usr/bin/env python3
"""Million-triangle .glb files of different shapes, for `pipelens bench FILE.glb --perf`
and build/bench/pipelens_frame_hashes (issue 16: the model against llvmpipe's draw,
and one-pixel / whole-frame recording, at a million triangles).

    bench/make_big_gltf.py OUT_DIR [--triangles N]

writes, each with about N triangles (default 1,000,000):
  torus.glb        a torus (R = 1, r = 0.35), positions + normals, uint32 indices
  torus-bare.glb   the same torus with positions only (no normals: GL's default (0,0,1))
  grazing.glb      a dense grid plane with normals + uvs, seen at a grazing angle
                   (its own glTF camera 0.15 above the plane): most triangles are far
                   away and smaller than a pixel, the near ones large
  instanced.glb    1,000 nodes, each a small sphere mesh (~N/1000 triangles) placed on
                   a 10×10×10 lattice (1,000 mesh instances)
  offscreen.glb    a single-sided sphere seen from inside its own camera's view of a
                   corner: most triangles off screen, half of the rest back-facing
  uint16.glb       a grid split into primitives of < 65,536 vertices, uint16 indices,
                   with normals and uvs
Plain Python (no numpy): the arrays are built with the array module.
"""
import array
import json
import math
import os
import struct
import sys


def glb(path, gltf, chunks):
    """Writes a .glb: the JSON chunk, then the BIN chunk holding `chunks` (bytes) in order."""
    data = b""
    views = []
    for c in chunks:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(c)})
        data += c + b"\0" * (-len(c) % 4)
    gltf["asset"] = {"version": "2.0"}
    gltf["bufferViews"] = views
    gltf["buffers"] = [{"byteLength": len(data)}]
    js = json.dumps(gltf).encode()
    js += b" " * (-len(js) % 4)
    out = (b"glTF" + struct.pack("<II", 2, 12 + 8 + len(js) + 8 + len(data)) + struct.pack("<I", len(js)) +
           b"JSON" + js + struct.pack("<I", len(data)) + b"BIN\0" + data)
    with open(path, "wb") as f:
        f.write(out)


def bounds(pos):
    return [min(pos[k::3]) for k in range(3)], [max(pos[k::3]) for k in range(3)]


class Builder:
    """Accessors and buffer views added in order; the views are the chunks glb() writes."""

    def __init__(self):
        self.accessors, self.chunks = [], []

    def add(self, arr, type_, component, with_bounds=False):
        count = len(arr) // {"SCALAR": 1, "VEC2": 2, "VEC3": 3}[type_]
        acc = {"bufferView": len(self.chunks), "componentType": component, "count": count, "type": type_}
        if with_bounds:
            acc["min"], acc["max"] = bounds(arr)
        self.chunks.append(arr.tobytes())
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def primitive(self, pos, nrm=None, uv=None, idx=None, idx_type="I"):
        attrs = {"POSITION": self.add(pos, "VEC3", 5126, True)}
        if nrm is not None:
            attrs["NORMAL"] = self.add(nrm, "VEC3", 5126)
        if uv is not None:
            attrs["TEXCOORD_0"] = self.add(uv, "VEC2", 5126)
        p = {"attributes": attrs}
        if idx is not None:
            p["indices"] = self.add(idx, "SCALAR", 5125 if idx_type == "I" else 5123)
        return p


def torus(u, v, normals=True):
    R, r = 1.0, 0.35
    pos, nrm, idx = array.array("f"), array.array("f"), array.array("I")
    for i in range(u):
        a = 2 * math.pi * i / u
        ca, sa = math.cos(a), math.sin(a)
        for j in range(v):
            b = 2 * math.pi * j / v
            cb, sb = math.cos(b), math.sin(b)
            pos.extend(((R + r * cb) * ca, r * sb, (R + r * cb) * sa))
            nrm.extend((cb * ca, sb, cb * sa))
    for i in range(u):
        for j in range(v):
            a, b = i * v + j, ((i + 1) % u) * v + j
            c, d = ((i + 1) % u) * v + (j + 1) % v, i * v + (j + 1) % v
            idx.extend((a, d, b, b, d, c))
    return pos, (nrm if normals else None), idx


def grid(nx, nz, x0, z0, size_x, size_z, idx_type="I", base_u=0.0, base_v=0.0, uv_scale=1.0):
    """(nx+1)×(nz+1) vertices on y = 0, counter-clockwise seen from +y."""
    pos, nrm, uv, idx = array.array("f"), array.array("f"), array.array("f"), array.array(idx_type)
    for k in range(nz + 1):
        for i in range(nx + 1):
            x, z = x0 + size_x * i / nx, z0 + size_z * k / nz
            pos.extend((x, 0.0, z))
            nrm.extend((0.0, 1.0, 0.0))
            uv.extend((x * uv_scale, z * uv_scale))
    for k in range(nz):
        for i in range(nx):
            a = k * (nx + 1) + i
            b, c, d = a + 1, a + nx + 2, a + nx + 1
            idx.extend((a, d, b, b, d, c))
    return pos, nrm, uv, idx


def sphere(seg, radius=1.0, center=(0.0, 0.0, 0.0), inward=False):
    rings = seg // 2
    pos, nrm, idx = array.array("f"), array.array("f"), array.array("I")
    for k in range(rings + 1):
        th = math.pi * k / rings
        for i in range(seg + 1):
            ph = 2 * math.pi * i / seg
            n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            pos.extend(tuple(center[c] + radius * n[c] for c in range(3)))
            nrm.extend(tuple(-x for x in n) if inward else n)
    for k in range(rings):
        for i in range(seg):
            a = k * (seg + 1) + i
            b, c, d = a + 1, a + seg + 2, a + seg + 1
            idx.extend((a, b, d, b, c, d) if not inward else (a, d, b, b, d, c))
    return pos, nrm, idx


def look_at_node(eye, target, yfov=0.8):
    """A node holding camera 0 at `eye` looking at `target` (glTF cameras look down −z)."""
    f = [target[i] - eye[i] for i in range(3)]
    n = math.sqrt(sum(x * x for x in f))
    f = [x / n for x in f]
    up = [0.0, 1.0, 0.0]
    s = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
    n = math.sqrt(sum(x * x for x in s))
    s = [x / n for x in s]
    u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]]
    # Columns of the rotation: x = s, y = u, z = −f; as a quaternion (x, y, z, w).
    m = [[s[0], u[0], -f[0]], [s[1], u[1], -f[1]], [s[2], u[2], -f[2]]]
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        w = math.sqrt(1 + tr) / 2
        q = [(m[2][1] - m[1][2]) / (4 * w), (m[0][2] - m[2][0]) / (4 * w), (m[1][0] - m[0][1]) / (4 * w), w]
    else:
        i = max(range(3), key=lambda k: m[k][k])
        j, k = (i + 1) % 3, (i + 2) % 3
        t = math.sqrt(1 + m[i][i] - m[j][j] - m[k][k]) / 2
        q = [0.0] * 4
        q[i] = t
        q[j] = (m[j][i] + m[i][j]) / (4 * t)
        q[k] = (m[k][i] + m[i][k]) / (4 * t)
        q[3] = (m[k][j] - m[j][k]) / (4 * t)
    return {"camera": 0, "translation": list(eye), "rotation": q}


CAMERA = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.01, "zfar": 100.0, "aspectRatio": 16 / 9}}]


def write_all(out, n):
    os.makedirs(out, exist_ok=True)
    made = []

    # Torus: U·V·2 triangles, U = 2V.
    v = max(4, int(round(math.sqrt(n / 4))))
    u = max(4, int(round(n / (2 * v))))
    for name, normals in (("torus.glb", True), ("torus-bare.glb", False)):
        b = Builder()
        pos, nrm, idx = torus(u, v, normals)
        prim = b.primitive(pos, nrm, idx=idx)
        glb(os.path.join(out, name), {"scene": 0, "scenes": [{"nodes": [0]}],
                                      "nodes": [{"mesh": 0, "rotation": [0.3826834, 0, 0, 0.9238795]}],
                                      "meshes": [{"primitives": [prim]}], "accessors": b.accessors}, b.chunks)
        made.append((name, len(idx) // 3))

    # Grazing grid: side s, 2·s² triangles, 20 × 20 units, camera 0.15 above one edge.
    s = max(2, int(round(math.sqrt(n / 2))))
    b = Builder()
    pos, nrm, uv, idx = grid(s, s, -10.0, -10.0, 20.0, 20.0, uv_scale=0.5)
    prim = b.primitive(pos, nrm, uv, idx)
    glb(os.path.join(out, "grazing.glb"),
        {"scene": 0, "scenes": [{"nodes": [0, 1]}], "nodes": [{"mesh": 0}, look_at_node((0.0, 0.15, 10.5), (0.0, 0.0, 0.0))],
         "cameras": CAMERA, "meshes": [{"primitives": [prim]}], "accessors": b.accessors}, b.chunks)
    made.append(("grazing.glb", len(idx) // 3))

    # Instanced: one small sphere mesh, 1,000 nodes on a lattice.
    seg = max(4, int(round(math.sqrt(n / 1000))))
    b = Builder()
    pos, nrm, idx = sphere(seg, 0.4)
    prim = b.primitive(pos, nrm, idx=idx)
    nodes = [{"mesh": 0, "translation": [float(i), float(j), float(k)]} for i in range(10) for j in range(10)
             for k in range(10)]
    glb(os.path.join(out, "instanced.glb"),
        {"scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}], "nodes": nodes,
         "meshes": [{"primitives": [prim]}], "accessors": b.accessors}, b.chunks)
    made.append(("instanced.glb", len(nodes) * (len(idx) // 3)))

    # Off screen / back-facing: a sphere of radius 5 seen from outside, close to its
    # surface and looking at a small patch of it: most triangles are outside the view
    # volume, the far half faces away (single-sided: culled).
    seg = max(4, int(round(math.sqrt(n / 1.0))))
    b = Builder()
    pos, nrm, idx = sphere(seg, 5.0)
    prim = b.primitive(pos, nrm, idx=idx)
    glb(os.path.join(out, "offscreen.glb"),
        {"scene": 0, "scenes": [{"nodes": [0, 1]}], "nodes": [{"mesh": 0}, look_at_node((0.0, 1.5, 6.5), (0.0, 3.0, 0.0))],
         "cameras": CAMERA, "meshes": [{"primitives": [prim]}], "accessors": b.accessors}, b.chunks)
    made.append(("offscreen.glb", len(idx) // 3))

    # uint16: tiles of 180×180 quads (32,761 vertices each) side by side.
    tile = 180
    tiles = max(1, int(round(math.sqrt(n / (2 * tile * tile)))))
    b = Builder()
    prims = []
    triangles = 0
    for ty in range(tiles):
        for tx in range(tiles):
            pos, nrm, uv, idx = grid(tile, tile, -5.0 + 10.0 * tx / tiles, -5.0 + 10.0 * ty / tiles, 10.0 / tiles,
                                     10.0 / tiles, idx_type="H", uv_scale=1.0)
            prims.append(b.primitive(pos, nrm, uv, idx, idx_type="H"))
            triangles += len(idx) // 3
    glb(os.path.join(out, "uint16.glb"),
        {"scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "rotation": [0.5, 0, 0, 0.8660254]}],
         "meshes": [{"primitives": prims}], "accessors": b.accessors}, b.chunks)
    made.append(("uint16.glb", triangles))
    return made


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        print(__doc__)
        return 2
    n = 1_000_000
    if "--triangles" in args:
        n = int(args[args.index("--triangles") + 1])
    for name, tris in write_all(args[0], n):
        print(f"{os.path.join(args[0], name)}: {tris} triangles")
    return 0


if __name__ == "__main__":
    sys.exit(main())
