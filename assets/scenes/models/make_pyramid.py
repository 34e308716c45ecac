#!/usr/bin/env python3
"""Writes pyramid.gltf: a square pyramid (1 m base, 1 m tall) with a red baseColorFactor,
its buffer embedded as a data: URI, instanced by two nodes (one plain, one turned 45° about Y,
scaled 0.5 and moved 1.5 m to the right). Run from this folder; the output is committed."""
import base64
import json
import math
import struct

positions = [(-0.5, 0, 0.5), (0.5, 0, 0.5), (0.5, 0, -0.5), (-0.5, 0, -0.5), (0, 1, 0)]
indices = [0, 2, 1, 0, 3, 2,  # base, facing down
           0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4]  # four sides, facing out
pos_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
idx_bytes = struct.pack("<%dH" % len(indices), *indices)
idx_bytes += b"\0" * (-len(idx_bytes) % 4)
blob = pos_bytes + idx_bytes
s = math.sin(math.radians(22.5))
c = math.cos(math.radians(22.5))
doc = {
    "asset": {"version": "2.0", "generator": "eyesim assets/scenes/models/make_pyramid.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1]}],
    "nodes": [
        {"name": "pyramid", "mesh": 0},
        {"name": "small pyramid", "mesh": 0, "translation": [1.5, 0, 0], "rotation": [0, s, 0, c], "scale": [0.5, 0.5, 0.5]},
    ],
    "meshes": [{"name": "pyramid", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
    "materials": [{"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1], "metallicFactor": 0, "roughnessFactor": 0.8}}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
         "min": [-0.5, 0, -0.5], "max": [0.5, 1, 0.5]},
        {"bufferView": 1, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
    ],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": len(pos_bytes), "target": 34962},
        {"buffer": 0, "byteOffset": len(pos_bytes), "byteLength": len(indices) * 2, "target": 34963},
    ],
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
}
with open("pyramid.gltf", "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
