#!/usr/bin/env python3
"""Writes multi_anim_morph.glb: a small humanoid with three animations at three key rates,
a face box with two morph targets whose weights each animation drives, and one material
with a 2x2 embedded PNG texture. Plain glTF 2.0 JSON + one binary buffer, no dependencies.

    python3 tests/data/make_multi_anim_glb.py tests/data/multi_anim_morph.glb

Skeleton: Mixamo bone names (Hips, Spine, Spine1, Spine2, Neck, Head, HeadTop_End,
LeftShoulder, LeftArm, LeftForeArm, LeftHand, LeftHandMiddle4, LeftUpLeg, LeftLeg, LeftFoot,
LeftToeBase, LeftToe_End and the Right ones), metres, Y up, facing +Z, 1.79 m tall, in a
T-pose. Animations: "Wave" (30 Hz keys, 1 s: the left arm waves, Smile ramps up), "Nod"
(24 Hz, 0.5 s: the head nods, Blink pulses), "Squat" (25 Hz, 0.8 s: hips down and up, knees
bend, Smile held at 0.5).
"""
import json
import math
import struct
import sys
import zlib


def png_2x2():
    """A 2x2 RGBA PNG: red, green, blue, white."""
    rows = [bytes([0, 255, 0, 0, 255, 0, 255, 0, 255]), bytes([0, 0, 0, 255, 255, 255, 255, 255, 255])]
    raw = b"".join(rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", 2, 2, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def quat_axis(axis, angle):
    s = math.sin(angle / 2)
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2)]


class Builder:
    def __init__(self):
        self.bin = bytearray()
        self.views, self.accessors = [], []

    def add(self, floats, kind, count, bounds=False, target=None, component=5126, fmt="f"):
        while len(self.bin) % 4:
            self.bin.append(0)
        offset = len(self.bin)
        self.bin += struct.pack("<%d%s" % (len(floats), fmt), *floats)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(self.bin) - offset}
        if target:
            view["target"] = target
        self.views.append(view)
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count, "type": kind}
        if bounds:
            width = len(floats) // count
            acc["min"] = [min(floats[i::width]) for i in range(width)]
            acc["max"] = [max(floats[i::width]) for i in range(width)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def add_bytes(self, data):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.views.append({"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)})
        self.bin += data
        return len(self.views) - 1


# name, parent, local translation
BONES = [("Hips", None, (0, 1.0, 0)), ("Spine", "Hips", (0, 0.1, 0)), ("Spine1", "Spine", (0, 0.12, 0)),
         ("Spine2", "Spine1", (0, 0.12, 0)), ("Neck", "Spine2", (0, 0.15, 0)), ("Head", "Neck", (0, 0.1, 0)),
         ("HeadTop_End", "Head", (0, 0.2, 0))]
for side, x in (("Left", 1), ("Right", -1)):
    BONES += [(side + "Shoulder", "Spine2", (0.05 * x, 0.1, 0)), (side + "Arm", side + "Shoulder", (0.12 * x, 0, 0)),
              (side + "ForeArm", side + "Arm", (0.28 * x, 0, 0)), (side + "Hand", side + "ForeArm", (0.25 * x, 0, 0)),
              (side + "HandMiddle4", side + "Hand", (0.18 * x, 0, 0)),
              (side + "UpLeg", "Hips", (0.1 * x, -0.05, 0)), (side + "Leg", side + "UpLeg", (0, -0.45, 0)),
              (side + "Foot", side + "Leg", (0, -0.42, 0)), (side + "ToeBase", side + "Foot", (0, -0.06, 0.12)),
              (side + "Toe_End", side + "ToeBase", (0, 0, 0.08))]


def cube(half):
    """24 vertices (a face each for normals and UVs), 36 indices."""
    pos, nrm, uv, idx = [], [], [], []
    for axis in range(3):
        for sign in (1, -1):
            n = [0, 0, 0]
            n[axis] = sign
            u, v = [(axis + 1) % 3, (axis + 2) % 3]
            base = len(pos) // 3
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0, 0, 0]
                p[axis], p[u], p[v] = sign * half, a * half, b * half * sign
                pos += p
                nrm += n
                uv += [(a + 1) / 2, (b + 1) / 2]
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, uv, idx


def main(out):
    g = Builder()
    names = [b[0] for b in BONES]
    nodes = []
    for name, parent, t in BONES:
        nodes.append({"name": name, "translation": list(t)})
    for i, (name, parent, t) in enumerate(BONES):
        if parent:
            nodes[names.index(parent)].setdefault("children", []).append(i)
    # The face: a rigid box in front of the head with two blend shapes.
    pos, nrm, uv, idx = cube(0.05)
    smile = [0.0] * len(pos)
    blink = [0.0] * len(pos)
    for k in range(0, len(pos), 3):
        if pos[k + 1] > 0:
            smile[k + 1] = 0.02   # the top rises
        if pos[k + 2] > 0:
            blink[k + 2] = -0.01  # the front moves in
    prim = {"attributes": {"POSITION": g.add(pos, "VEC3", len(pos) // 3, True, 34962),
                           "NORMAL": g.add(nrm, "VEC3", len(nrm) // 3, False, 34962),
                           "TEXCOORD_0": g.add(uv, "VEC2", len(uv) // 2, False, 34962)},
            "indices": g.add(idx, "SCALAR", len(idx), False, 34963, 5123, "H"),
            "material": 0, "mode": 4,
            "targets": [{"POSITION": g.add(smile, "VEC3", len(smile) // 3, True)},
                        {"POSITION": g.add(blink, "VEC3", len(blink) // 3, True)}]}
    nodes.append({"name": "Face", "translation": [0, 0.1, 0.1], "mesh": 0})
    face = len(nodes) - 1
    nodes[names.index("Head")].setdefault("children", []).append(face)
    meshes = [{"name": "Face", "primitives": [prim], "weights": [0.0, 0.0],
               "extras": {"targetNames": ["Smile", "Blink"]}}]
    image_view = g.add_bytes(png_2x2())

    def animation(name, rate, seconds, channels, weights):
        """channels: (bone, path, f(t) -> list); weights: f(t) -> [smile, blink]."""
        keys = int(round(seconds * rate)) + 1
        times = [k / rate for k in range(keys)]
        inp = g.add(times, "SCALAR", keys, True)
        samplers, chans = [], []
        for bone, path, f in channels:
            values = [x for t in times for x in f(t)]
            kind = "VEC4" if path == "rotation" else "VEC3"
            samplers.append({"input": inp, "output": g.add(values, kind, keys), "interpolation": "LINEAR"})
            chans.append({"sampler": len(samplers) - 1, "target": {"node": names.index(bone), "path": path}})
        values = [x for t in times for x in weights(t)]
        samplers.append({"input": inp, "output": g.add(values, "SCALAR", 2 * keys), "interpolation": "LINEAR"})
        chans.append({"sampler": len(samplers) - 1, "target": {"node": face, "path": "weights"}})
        return {"name": name, "samplers": samplers, "channels": chans}

    pi = math.pi
    animations = [
        animation("Wave", 30, 1.0,
                  [("Hips", "translation", lambda t: [0.02 * math.sin(2 * pi * t), 1.0, 0]),
                   ("LeftArm", "rotation", lambda t: quat_axis((0, 0, 1), 1.2 * math.sin(pi * t))),
                   ("LeftForeArm", "rotation", lambda t: quat_axis((0, 1, 0), 0.6 * math.sin(4 * pi * t)))],
                  lambda t: [t, 0.0]),
        animation("Nod", 24, 0.5,
                  [("Head", "rotation", lambda t: quat_axis((1, 0, 0), 0.3 * math.sin(4 * pi * t)))],
                  lambda t: [0.0, math.sin(2 * pi * t) ** 2]),
        animation("Squat", 25, 0.8,
                  [("Hips", "translation", lambda t: [0, 1.0 - 0.15 * math.sin(pi * t / 0.8), 0])] +
                  [(s + "UpLeg", "rotation", lambda t: quat_axis((1, 0, 0), -0.8 * math.sin(pi * t / 0.8)))
                   for s in ("Left", "Right")] +
                  [(s + "Leg", "rotation", lambda t: quat_axis((1, 0, 0), 1.4 * math.sin(pi * t / 0.8)))
                   for s in ("Left", "Right")],
                  lambda t: [0.5, 0.0]),
    ]
    gltf = {
        "asset": {"version": "2.0", "generator": "Poise tests/data/make_multi_anim_glb.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": [{"name": "FaceMaterial",
                       "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.8, 0.6, 1.0],
                                                "baseColorTexture": {"index": 0},
                                                "metallicFactor": 0.0, "roughnessFactor": 0.9}}],
        "samplers": [{}],
        "images": [{"bufferView": image_view, "mimeType": "image/png"}],
        "textures": [{"sampler": 0, "source": 0}],
        "animations": animations,
        "accessors": g.accessors,
        "bufferViews": g.views,
        "buffers": [{"byteLength": len(g.bin)}],
    }
    while len(g.bin) % 4:
        g.bin.append(0)
    gltf["buffers"][0]["byteLength"] = len(g.bin)
    text = json.dumps(gltf, separators=(",", ":")).encode()
    while len(text) % 4:
        text += b" "
    total = 12 + 8 + len(text) + 8 + len(g.bin)
    with open(out, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, total))
        f.write(struct.pack("<I4s", len(text), b"JSON") + text)
        f.write(struct.pack("<I4s", len(g.bin), b"BIN\0") + bytes(g.bin))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "multi_anim_morph.glb")
