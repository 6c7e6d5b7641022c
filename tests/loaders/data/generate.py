#!/usr/bin/env python3
"""Writes the small hand-made glTF files the loader tests use (run from this folder).
Each bad file has exactly one defect; the tests check the resulting ImportError."""
import base64, json, struct

def tri_bin(indices=(0, 1, 2)):
    idx = struct.pack('<3H', *indices) + b'\0\0'
    pos = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)
    return idx + pos

def tri_gltf(uri='triangle.bin', length=44, **over):
    d = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "triangle"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1.0, 1.0],
                                                 "metallicFactor": 1.0, "roughnessFactor": 0.5},
                       "emissiveFactor": [0.1, 0.2, 0.3]}],
        "buffers": [{"uri": uri, "byteLength": length}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 6},
                        {"buffer": 0, "byteOffset": 8, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
                      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
    }
    for k, v in over.items():
        d[k] = v
    return d

def write(name, d):
    with open(name, 'w') as f:
        json.dump(d, f, indent=1)
        f.write('\n')

def glb(d, bin_bytes, version=2, length_delta=0, truncate=0):
    j = json.dumps(d).encode()
    j += b' ' * ((4 - len(j) % 4) % 4)
    b = bin_bytes + b'\0' * ((4 - len(bin_bytes) % 4) % 4)
    body = struct.pack('<II', len(j), 0x4E4F534A) + j + struct.pack('<II', len(b), 0x004E4942) + b
    total = 12 + len(body)
    data = struct.pack('<III', 0x46546C67, version, total + length_delta) + body
    return data[:len(data) - truncate] if truncate else data

with open('triangle.bin', 'wb') as f:
    f.write(tri_bin())
with open('triangle_bad_index.bin', 'wb') as f:
    f.write(tri_bin((0, 1, 3)))
write('triangle.gltf', tri_gltf())

# GLB variants of the triangle.
g = tri_gltf()
del g['buffers'][0]['uri']
with open('triangle.glb', 'wb') as f: f.write(glb(g, tri_bin()))
with open('truncated.glb', 'wb') as f: f.write(glb(g, tri_bin(), truncate=20))
with open('bad_version.glb', 'wb') as f: f.write(glb(g, tri_bin(), version=1))
with open('bad_length.glb', 'wb') as f: f.write(glb(g, tri_bin(), length_delta=-8))
with open('bad_magic.glb', 'wb') as f: f.write(b'glTX' + glb(g, tri_bin())[4:])

# Strip and fan of five vertices (normals given, so nothing is un-indexed).
pos = struct.pack('<15f', 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0)
nrm = struct.pack('<15f', *([0, 0, 1] * 5))
data = pos + nrm
write('strip_fan.gltf', {
    "asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "mode": 5},
                               {"attributes": {"POSITION": 0, "NORMAL": 1}, "mode": 6},
                               {"attributes": {"POSITION": 0}, "mode": 1}]}],
    "buffers": [{"uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode(),
                 "byteLength": len(data)}],
    "bufferViews": [{"buffer": 0, "byteLength": 60}, {"buffer": 0, "byteOffset": 60, "byteLength": 60}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 5, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5126, "count": 5, "type": "VEC3"}]})

# A box from -1 to 1 (no camera, no light): the default camera and headlight.
corners = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
box_pos = struct.pack('<24f', *[c for p in corners for c in p])
box_idx = struct.pack('<36H', *[0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                               2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3])
box = box_idx + box_pos
write('box_no_camera.gltf', {
    "asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "translation": [1, 2, 3], "scale": [2, 2, 2]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
    "buffers": [{"uri": "data:application/gltf-buffer;base64," + base64.b64encode(box).decode(),
                 "byteLength": len(box)}],
    "bufferViews": [{"buffer": 0, "byteLength": 72}, {"buffer": 0, "byteOffset": 72, "byteLength": 96}],
    "accessors": [{"bufferView": 0, "componentType": 5123, "count": 36, "type": "SCALAR"},
                  {"bufferView": 1, "componentType": 5126, "count": 8, "type": "VEC3"}]})

# --- bad files, one defect each ------------------------------------------------------
with open('invalid_json.gltf', 'w') as f:
    f.write('{\n  "asset": {"version": "2.0"},\n  "scenes": [ } ]\n}\n')
write('missing_bin.gltf', tri_gltf(uri='missing.bin'))
d = tri_gltf()
d['images'] = [{"uri": "missing.png"}]
write('missing_image.gltf', d)
write('escape_uri.gltf', tri_gltf(uri='../outside.bin'))
write('absolute_uri.gltf', tri_gltf(uri='/etc/passwd'))
write('http_uri.gltf', tri_gltf(uri='http://example.com/triangle.bin'))
d = tri_gltf()
d['accessors'][1]['count'] = 4
write('accessor_out_of_view.gltf', d)
write('index_out_of_range.gltf', tri_gltf(uri='triangle_bad_index.bin'))
d = tri_gltf()
d['accessors'][1]['count'] = 1000000000
write('huge_count.gltf', d)
d = tri_gltf()
d['nodes'] = [{"children": [1]}, {"children": [0], "mesh": 0}]
d['scenes'] = [{"nodes": []}]
write('node_cycle.gltf', d)
d = tri_gltf()
d['extensionsUsed'] = ['KHR_texture_basisu']
d['extensionsRequired'] = ['KHR_texture_basisu']
write('unsupported_extension.gltf', d)
d = tri_gltf()
d['extensionsUsed'] = ['EXT_made_up_optional', 'TESSERA_m3g']
write('unknown_optional_extension.gltf', d)
