#!/usr/bin/env python3
"""Writes the hand-made glTF test files next to this script (run it from anywhere).

Everything here is derived from one small triangle so that each malformed file
differs from a valid one in exactly the field its name says. The files are
committed; this script documents how they were made and can remake them.

  good/  valid files the Khronos samples do not cover: a .glb, an external .bin
         buffer, KHR_lights_punctual with an infinite-far camera.
  bad/   one defect each; tests/scene_gltf_test.cpp expects an error naming the
         file and the field.
"""
import base64, copy, json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))

# The Triangle.gltf buffer: u16 indices 0 1 2, 2 bytes of padding, then the
# positions (0,0,0) (1,0,0) (0,1,0) as float32: 6 + 2 + 36 = 44 bytes.
def triangle_bytes(indices=(0, 1, 2)):
    data = struct.pack("<3H", *indices) + b"\0\0"
    data += struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    return data

def data_uri(data):
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()

def triangle(buffer_uri=None, data=None):
    data = triangle_bytes() if data is None else data
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
        "buffers": [{"uri": buffer_uri or data_uri(data), "byteLength": len(data)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 6, "target": 34963},
            {"buffer": 0, "byteOffset": 8, "byteLength": 36, "target": 34962},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
        ],
    }

def write(relpath, text):
    path = os.path.join(HERE, relpath)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(text if isinstance(text, bytes) else text.encode())

def write_json(relpath, doc):
    write(relpath, json.dumps(doc, indent=2) + "\n")

# ---- good/ -----------------------------------------------------------------

# The triangle as a .glb (glTF 2.0 §4.4): header, JSON chunk padded with spaces
# to 4 bytes, BIN chunk padded with zeros. Buffer 0 has no uri: it is the BIN chunk.
doc = triangle()
del doc["buffers"][0]["uri"]
text = json.dumps(doc).encode()
text += b" " * (-len(text) % 4)
binary = triangle_bytes()
binary += b"\0" * (-len(binary) % 4)
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary))
glb += struct.pack("<I4s", len(text), b"JSON") + text
glb += struct.pack("<I4s", len(binary), b"BIN\0") + binary
write("good/Triangle.glb", glb)

# An external buffer beside the file: allowed.
write("good/triangle.bin", triangle_bytes())
write_json("good/TriangleExternal.gltf", triangle(buffer_uri="triangle.bin"))

# A point light of 10 cd at (0, 0, 2) and a spot light, and a perspective camera
# at (0.5, 0.5, 4) with no zfar (infinite).
doc = triangle()
doc["extensionsUsed"] = ["KHR_lights_punctual"]
doc["extensionsRequired"] = ["KHR_lights_punctual"]
doc["extensions"] = {"KHR_lights_punctual": {"lights": [
    {"type": "point", "name": "bulb", "color": [1.0, 0.5, 0.25], "intensity": 10.0},
    {"type": "directional", "name": "sun", "intensity": 3.0},
]}}
doc["scenes"][0]["nodes"] = [0, 1, 2, 3]
doc["nodes"] += [
    {"translation": [0, 0, 2], "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"rotation": [0, 0, 0, 1], "extensions": {"KHR_lights_punctual": {"light": 1}}},
    {"translation": [0.5, 0.5, 4], "camera": 0},
]
doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.05}}]
write_json("good/TriangleLit.gltf", doc)

# KHR_lights_punctual's spot (cone, range) and a directional light turned by its
# node (90° about x: its −Z becomes +y), a spot whose cones are the wrong way
# round (skipped), and an emissive material with KHR_materials_emissive_strength.
doc = triangle()
doc["extensionsUsed"] = ["KHR_lights_punctual", "KHR_materials_emissive_strength"]
doc["extensions"] = {"KHR_lights_punctual": {"lights": [
    {"type": "spot", "name": "spot", "intensity": 4.0, "range": 5.0,
     "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
    {"type": "directional", "name": "sun", "color": [0.5, 1.0, 1.0], "intensity": 2.0},
    {"type": "spot", "name": "inverted", "intensity": 1.0, "spot": {"innerConeAngle": 0.7, "outerConeAngle": 0.5}},
]}}
doc["materials"] = [{"emissiveFactor": [0.5, 0.25, 0.0],
                     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4.0}}}]
doc["meshes"][0]["primitives"][0]["material"] = 0
doc["scenes"][0]["nodes"] = [0, 1, 2, 3]
doc["nodes"] += [
    {"translation": [0.5, 0.5, 2], "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"rotation": [0.7071067811865476, 0, 0, 0.7071067811865476], "extensions": {"KHR_lights_punctual": {"light": 1}}},
    {"extensions": {"KHR_lights_punctual": {"light": 2}}},
]
write_json("good/TriangleSpot.gltf", doc)

# A unit quad as a TRIANGLE_STRIP (mode 5) and as a TRIANGLE_FAN (mode 6), no
# indices; both must become 2 triangles, CCW seen from +z.
for name, mode, corners in (("QuadStrip", 5, [(0, 0), (1, 0), (0, 1), (1, 1)]),
                            ("QuadFan", 6, [(0, 0), (1, 0), (1, 1), (0, 1)])):
    data = b"".join(struct.pack("<3f", x, y, 0) for x, y in corners)
    doc = triangle(data=data)
    doc["meshes"][0]["primitives"][0] = {"attributes": {"POSITION": 0}, "mode": mode}
    doc["bufferViews"] = [{"buffer": 0, "byteOffset": 0, "byteLength": 48}]
    doc["accessors"] = [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                         "min": [0, 0, 0], "max": [1, 1, 0]}]
    write_json("good/%s.gltf" % name, doc)

# ---- bad/ ------------------------------------------------------------------

# A missing comma after "scene": 0, on line 3.
write("bad/bad_json.gltf", '{\n  "asset": {"version": "2.0"},\n  "scene": 0\n  "scenes": [{"nodes": []}]\n}\n')

doc = triangle(); doc["accessors"][1]["bufferView"] = 7
write_json("bad/accessor_bufferview_out_of_range.gltf", doc)

doc = triangle(data=triangle_bytes(indices=(0, 1, 3)))  # vertex 3 does not exist
write_json("bad/index_out_of_range.gltf", doc)

doc = triangle(); doc["accessors"][1]["count"] = 100  # 1200 bytes asked of a 36-byte view
write_json("bad/count_too_large.gltf", doc)

doc = triangle(); doc["accessors"] = {"0": doc["accessors"][0], "1": doc["accessors"][1]}
write_json("bad/accessors_object.gltf", doc)

doc = triangle()
doc["extensionsUsed"] = ["KHR_draco_mesh_compression"]
doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
write_json("bad/unknown_extension_required.gltf", doc)

# ../secret.bin exists (tests/data/gltf/secret.bin, a valid triangle buffer), so
# only the fence stops it from being read.
write("secret.bin", triangle_bytes())
write_json("bad/uri_escapes_folder.gltf", triangle(buffer_uri="../secret.bin"))
write_json("bad/uri_escapes_percent_encoded.gltf", triangle(buffer_uri="%2e%2e/secret.bin"))
write_json("bad/uri_absolute.gltf", triangle(buffer_uri="/etc/hostname"))

doc = triangle(); doc["bufferViews"][1]["byteLength"] = 400  # past the 44-byte buffer
write_json("bad/bufferview_past_buffer.gltf", doc)

doc = triangle(); doc["accessors"][1]["type"] = "VEC2"
write_json("bad/position_not_vec3.gltf", doc)

doc = triangle(); doc["nodes"] = [{"mesh": 0, "children": [1]}, {"children": [0]}]
write_json("bad/node_cycle.gltf", doc)

doc = triangle(); doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 5
write_json("bad/attribute_accessor_out_of_range.gltf", doc)

# A sparse accessor that replaces element 9 of a 3-element accessor.
data = triangle_bytes() + struct.pack("<H", 9) + b"\0\0" + struct.pack("<3f", 0, 0, 1)
doc = triangle(data=data)
doc["bufferViews"] += [{"buffer": 0, "byteOffset": 44, "byteLength": 2},
                       {"buffer": 0, "byteOffset": 48, "byteLength": 12}]
doc["accessors"][1]["sparse"] = {"count": 1,
                                 "indices": {"bufferView": 2, "componentType": 5123},
                                 "values": {"bufferView": 3}}
write_json("bad/sparse_index_out_of_range.gltf", doc)

doc = triangle(); doc["accessors"][1]["count"] = -3
write_json("bad/count_negative.gltf", doc)

doc = triangle(); doc["meshes"][0]["primitives"][0]["mode"] = 1  # LINES only
write_json("bad/lines_only.gltf", doc)
