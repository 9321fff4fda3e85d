#!/usr/bin/env python3
"""Builds a fuzz target's seed corpus from the project's own files (run at build time).

  make_seeds.py gltf   OUT FILE_OR_FOLDER...   every .gltf, copied
  make_seeds.py glb    OUT FILE_OR_FOLDER...   every .glb copied, and every .gltf whose
                                               buffers are data: URIs packed as a .glb
  make_seeds.py lesson OUT FOLDER...           every lesson folder (FOLDER itself or its
                                               subfolders) as lesson.json + the separator
                                               line + its text, the input fuzz_lesson.cpp reads
  make_seeds.py shader_test OUT FILE_OR_FOLDER...  every .shader_test, copied
"""
import base64, glob, json, os, shutil, struct, sys

LESSON_SEPARATOR = b"\n--- lesson.md ---\n"


def files(roots, ext):
    out = []
    for r in roots:
        if os.path.isdir(r):
            out += glob.glob(os.path.join(r, "**", "*" + ext), recursive=True)
        elif r.endswith(ext):
            out.append(r)
    return sorted(out)


def seed_name(path):
    # Unique and readable: the path's last two parts.
    parts = os.path.normpath(path).split(os.sep)
    return "-".join(parts[-2:])


def glb_from_gltf(path):
    """A .gltf with embedded (base64) buffers as the GLB container (glTF 2.0 spec §4.4):
    12-byte header, a JSON chunk padded with spaces, a BIN chunk padded with zeros."""
    with open(path, "rb") as f:
        doc = json.load(f)
    buffers = doc.get("buffers", [])
    if len(buffers) != 1 or not str(buffers[0].get("uri", "")).startswith("data:"):
        return None
    uri = buffers[0]["uri"]
    data = base64.b64decode(uri.split(",", 1)[1])
    del buffers[0]["uri"]  # buffer 0 without a uri is the BIN chunk
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(data), b"BIN\0") + data
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def main():
    kind, out, roots = sys.argv[1], sys.argv[2], sys.argv[3:]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    count = 0
    if kind == "gltf":
        for p in files(roots, ".gltf"):
            shutil.copy(p, os.path.join(out, seed_name(p)))
            count += 1
    elif kind == "glb":
        for p in files(roots, ".glb"):
            shutil.copy(p, os.path.join(out, seed_name(p)))
            count += 1
        for p in files(roots, ".gltf"):
            try:
                glb = glb_from_gltf(p)
            except (ValueError, KeyError, TypeError, AttributeError):
                glb = None  # a deliberately malformed file: not a seed for the binary form
            if glb:
                with open(os.path.join(out, seed_name(p)[: -len(".gltf")] + ".glb"), "wb") as f:
                    f.write(glb)
                count += 1
    elif kind == "lesson":
        folders = []
        for r in roots:
            if os.path.isfile(os.path.join(r, "lesson.json")):
                folders.append(r)
            folders += sorted(os.path.dirname(p) for p in glob.glob(os.path.join(r, "*", "lesson.json")))
        for d in folders:
            with open(os.path.join(d, "lesson.json"), "rb") as f:
                seed = f.read()
            try:
                name = json.loads(seed).get("text", "lesson.md")
            except (ValueError, AttributeError):
                name = "lesson.md"
            text_path = os.path.join(d, str(name))
            if os.path.isfile(text_path):
                with open(text_path, "rb") as f:
                    seed += LESSON_SEPARATOR + f.read()
            with open(os.path.join(out, seed_name(d)), "wb") as f:
                f.write(seed)
            count += 1
    elif kind == "shader_test":
        for p in files(roots, ".shader_test"):
            shutil.copy(p, os.path.join(out, seed_name(p)))
            count += 1
    else:
        sys.exit("make_seeds.py: unknown kind " + kind)
    if count == 0:
        sys.exit("make_seeds.py: no seeds for " + kind + " in " + " ".join(roots))


if __name__ == "__main__":
    main()
