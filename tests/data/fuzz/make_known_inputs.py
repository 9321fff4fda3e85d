#!/usr/bin/env python3
"""Writes the hand-made regression inputs for the known crash classes of issue 15
next to this script (the fuzzers' own finds are saved as they came). Each file is
named for what it is; fuzz_replay_<target> replays the folder it is in.

  gltf/deep_extras_nesting.gltf    "extras" nested 20,000 levels (tinygltf's recursive parse)
  glb/bin_chunk_past_end.glb       BIN chunk length 64 bytes past the end of the file
  glb/buffer_byte_length_zero.glb  a buffer of byteLength 0 ("vector::_M_range_check")
  glb/json_chunk_fills_file.glb    no BIN chunk header after the JSON chunk (a read past the end
                                   would be 8 bytes: the header tinygltf looks for)
  lesson/deep_nesting              lesson.json's "comment" nested 100,000 levels
"""
import json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(rel, data):
    path = os.path.join(HERE, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def triangle_doc():
    return {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
        "buffers": [{"byteLength": 44}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 6},
                        {"buffer": 0, "byteOffset": 8, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
                      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
    }


def triangle_bin():
    return struct.pack("<3H", 0, 1, 2) + b"\0\0" + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def glb(doc, binary, bin_length=None):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    length = len(binary) if bin_length is None else bin_length
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", length, b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


depth = 20000
doc = json.dumps(triangle_doc())
write("gltf/deep_extras_nesting.gltf",
      (doc[:-1] + ', "extras": ' + '{"a":' * depth + "1" + "}" * depth + "}").encode())

write("glb/bin_chunk_past_end.glb", glb(triangle_doc(), triangle_bin(), bin_length=44 + 64))

zero = triangle_doc()
zero["buffers"][0]["byteLength"] = 0
write("glb/buffer_byte_length_zero.glb", glb(zero, b""))

doc_only = json.dumps({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4}]}).encode()
doc_only += b" " * (-len(doc_only) % 4)
body = struct.pack("<I4s", len(doc_only), b"JSON") + doc_only
write("glb/json_chunk_fills_file.glb", struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)

depth = 100000
lesson = '{"title": "deep", "comment": ' + "[" * depth + "]" * depth + ', "scene": {"kind": "builtin", "id": "sphere"}}'
write("lesson/deep_nesting", lesson.encode() + b"\n--- lesson.md ---\n# deep\n")
