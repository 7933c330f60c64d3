#!/usr/bin/env python3
"""Writes ik_feet_character.glb: a game-style character whose deform bones have plain names
(Pelvis, Spine1, Spine2, Neck, Head, Collar.L, UpperArm.L, LowerArm.L, Hand.L, UpperLeg.L,
LowerLeg.L, Foot.L, Toe.L, and .R) and whose feet hang under IK control bones
(Root -> FootControl.L -> Foot.L) instead of under the shins, as Blender game rigs are often
exported; knee pole targets (KneePole.L) sit under Root too. Two strides of a simple walk,
1.2 m/s, at 30 fps. Each control bone is posed where the leg's forward kinematics put the
ankle, so the deform bones form a consistent body in the world whatever their parents.

Usage: python3 make_ik_feet_character.py OUT.glb   (no dependencies beyond Python 3)
"""
import json
import math
import struct
import sys


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def qaxis(axis, angle):
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def qrot(q, v):
    p = qmul(qmul(q, (0.0, v[0], v[1], v[2])), (q[0], -q[1], -q[2], -q[3]))
    return (p[1], p[2], p[3])


X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
ID = (1.0, 0.0, 0.0, 0.0)

# name, parent, rest translation (m; Y up, facing +Z, the character's left is +X)
BONES = [("Root", None, (0, 0, 0)), ("Pelvis", "Root", (0, 0.95, 0)), ("Spine1", "Pelvis", (0, 0.10, 0)),
         ("Spine2", "Spine1", (0, 0.15, 0)), ("Neck", "Spine2", (0, 0.22, 0)), ("Head", "Neck", (0, 0.10, 0)),
         ("Head_end", "Head", (0, 0.20, 0))]
for s, x in (("L", 1), ("R", -1)):
    BONES += [("Collar." + s, "Spine2", (0.02 * x, 0.18, 0)), ("UpperArm." + s, "Collar." + s, (0.16 * x, 0, 0)),
              ("LowerArm." + s, "UpperArm." + s, (0.28 * x, 0, 0)), ("Hand." + s, "LowerArm." + s, (0.25 * x, 0, 0)),
              ("Hand_end." + s, "Hand." + s, (0.18 * x, 0, 0)),
              ("UpperLeg." + s, "Pelvis", (0.09 * x, -0.05, 0)), ("LowerLeg." + s, "UpperLeg." + s, (0, -0.42, 0)),
              ("FootControl." + s, "Root", (0.09 * x, 0.08, 0)), ("Foot." + s, "FootControl." + s, (0, 0, 0)),
              ("Toe." + s, "Foot." + s, (0, -0.05, 0.13)), ("Toe_end." + s, "Toe." + s, (0, 0, 0.05)),
              ("KneePole." + s, "Root", (0.09 * x, 0.48, 0.5))]
SHIN = 0.40  # knee to ankle
INDEX = {b[0]: i for i, b in enumerate(BONES)}
REST = {b[0]: b[2] for b in BONES}

FPS, FRAMES, CYCLE, SPEED = 30, 61, 1.0, 1.2


def pose(t):
    """Local (translation, rotation) of every animated bone at time t."""
    phi = 2 * math.pi * t / CYCLE
    out = {}
    pelvis_t = (0.0, 0.95 + 0.02 * math.cos(2 * phi), SPEED * t)
    pelvis_q = qmul(qaxis(Y, 0.08 * math.sin(phi)), qaxis(Z, 0.03 * math.sin(phi)))
    out["Pelvis"] = (pelvis_t, pelvis_q)
    out["Spine1"] = (REST["Spine1"], qaxis(Y, -0.05 * math.sin(phi)))
    out["Spine2"] = (REST["Spine2"], qaxis(Y, -0.05 * math.sin(phi)))
    out["Neck"] = (REST["Neck"], qaxis(X, 0.05 * math.sin(2 * phi)))
    out["Head"] = (REST["Head"], qaxis(Y, 0.04 * math.sin(phi)))
    for s, x, shift in (("L", 1, 0.0), ("R", -1, math.pi)):
        p = phi + shift
        # Arms down from the T pose, swinging opposite to the leg of their side.
        out["Collar." + s] = (REST["Collar." + s], qaxis(Z, 0.05 * x * math.sin(p)))
        out["UpperArm." + s] = (REST["UpperArm." + s], qmul(qaxis(X, 0.35 * math.sin(p)), qaxis(Z, -1.25 * x)))
        out["LowerArm." + s] = (REST["LowerArm." + s], qaxis(Y, -0.3 * x - 0.15 * x * math.sin(p)))
        out["Hand." + s] = (REST["Hand." + s], qaxis(Z, 0.1 * x * math.sin(p)))
        hip_q = qaxis(X, -0.4 * math.sin(p))
        knee_q = qaxis(X, 0.1 + 0.55 * max(0.0, math.sin(p + 1.2)))
        ankle_q = qaxis(X, 0.15 * math.sin(p))
        out["UpperLeg." + s] = (REST["UpperLeg." + s], hip_q)
        out["LowerLeg." + s] = (REST["LowerLeg." + s], knee_q)
        # The control bone, child of the unanimated Root at the origin: the ankle's world pose.
        hip_w = qmul(pelvis_q, hip_q)
        knee_p = [a + b for a, b in zip(pelvis_t, qrot(pelvis_q, REST["UpperLeg." + s]))]
        knee_p = [a + b for a, b in zip(knee_p, qrot(hip_w, REST["LowerLeg." + s]))]
        knee_w = qmul(hip_w, knee_q)
        ankle_p = [a + b for a, b in zip(knee_p, qrot(knee_w, (0, -SHIN, 0)))]
        out["FootControl." + s] = (tuple(ankle_p), qmul(knee_w, ankle_q))
    return out


def main(path):
    times = [f / FPS for f in range(FRAMES)]
    poses = [pose(t) for t in times]
    animated = sorted(poses[0], key=lambda n: INDEX[n])
    blob = bytearray()
    views, accessors = [], []

    def add(values, kind, ncomp, minmax=False):
        offset = len(blob)
        for v in values:
            blob.extend(struct.pack("<%df" % ncomp, *(v if ncomp > 1 else (v,))))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset})
        acc = {"bufferView": len(views) - 1, "componentType": 5126, "count": len(values), "type": kind}
        if minmax:
            acc["min"], acc["max"] = [min(values)], [max(values)]
        accessors.append(acc)
        while len(blob) % 4:
            blob.append(0)
        return len(accessors) - 1

    t_acc = add(times, "SCALAR", 1, minmax=True)
    channels, samplers = [], []
    for name in animated:
        trs = [p[name] for p in poses]
        tr = add([v[0] for v in trs], "VEC3", 3)
        rot = add([(q[1], q[2], q[3], q[0]) for _, q in trs], "VEC4", 4)  # glTF: x y z w
        for acc, target in ((tr, "translation"), (rot, "rotation")):
            samplers.append({"input": t_acc, "output": acc, "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": INDEX[name], "path": target}})
    nodes = []
    for name, parent, t in BONES:
        node = {"name": name, "translation": list(t)}
        kids = [INDEX[b[0]] for b in BONES if b[1] == name]
        if kids:
            node["children"] = kids
        nodes.append(node)
    doc = {"asset": {"version": "2.0", "generator": "Poise tests/data/make_ik_feet_character.py"},
           "scene": 0, "scenes": [{"nodes": [0]}], "nodes": nodes,
           "animations": [{"name": "Walk", "channels": channels, "samplers": samplers}],
           "buffers": [{"byteLength": len(blob)}], "bufferViews": views, "accessors": accessors}
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(blob)))
        f.write(struct.pack("<II", len(text), 0x4E4F534A) + text)
        f.write(struct.pack("<II", len(blob), 0x004E4942) + bytes(blob))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "ik_feet_character.glb")
