#!/usr/bin/env python3
# ctest blender.gltf_import: exports through the `poise` command, imports each file in
# Blender (blender_import.py) and checks what an artist gets: one armature with one bone per
# node of the source's skeleton (BVH end sites included; a skinned source: its skin's joints),
# one action, the clip's duration, and bone heads within 1 mm of the reference at three
# times. The reference is the exported file's own skeleton, evaluated here from its nodes and
# animation; ExportSkeleton.TheFileHoldsTheStagesWorldTransformsOfEveryBone checks that the
# file holds Poise's own world transform of every bone (read back by Poise, within 1 um), and
# the glTF round-trip tests that it re-imports to the same rig motion within 0.1 mm.
#
#   check_gltf_import.py POISE BLENDER_IMPORT_PY CLIP OUT_DIR [SHARED_DATA_DIR]
#
# A missing Blender is a failure with its reason (tools/setup.sh installs it); files of
# SHARED_DATA_DIR that are absent are skipped with a message.
import json
import math
import os
import shutil
import struct
import subprocess
import sys

TOLERANCE_M = 0.001
failures = []


def fail(msg):
    print("FAIL: " + msg)
    failures.append(msg)


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        raise RuntimeError("%s: exit %d\n%s\n%s" % (" ".join(cmd), p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
    return p.stdout


def read_glb(path):
    data = open(path, "rb").read()
    magic, _, _ = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF", path
    jlen, _ = struct.unpack_from("<II", data, 12)
    doc = json.loads(data[20:20 + jlen])
    bin_chunk = data[20 + jlen + 8:]
    return doc, bin_chunk


def accessor(doc, blob, index):
    a = doc["accessors"][index]
    v = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[a["type"]]
    n = a["count"] * width
    vals = struct.unpack_from("<%df" % n, blob, v.get("byteOffset", 0) + a.get("byteOffset", 0))
    return [vals[i * width:(i + 1) * width] for i in range(a["count"])]


# 4x4 matrices as nested lists; enough for a reference.
def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def trs_matrix(t, r, s):
    x, y, z, w = r
    rot = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
           [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
           [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m = [[rot[i][j] * s[j] for j in range(3)] + [t[i]] for i in range(3)]
    return m + [[0.0, 0.0, 0.0, 1.0]]


def blob_of(path):
    return read_glb(path)[1]


def reference(path):
    """Key times of the file's animation and, per key index, world positions of its skin joints."""
    doc, blob = read_glb(path)
    nodes = doc["nodes"]
    parent = {}
    for i, n in enumerate(nodes):
        for c in n.get("children", []):
            parent[c] = i
    anims = doc.get("animations", [])
    times = None
    keyed = {}
    if anims:
        a = anims[0]
        for ch in a["channels"]:
            smp = a["samplers"][ch["sampler"]]
            t = [x[0] for x in accessor(doc, blob, smp["input"])]
            times = t if times is None or len(t) > len(times) else times
            keyed[(ch["target"]["node"], ch["target"]["path"])] = (t, accessor(doc, blob, smp["output"]))

    def local(i, k):
        n = nodes[i]
        t = list(n.get("translation", [0, 0, 0]))
        r = list(n.get("rotation", [0, 0, 0, 1]))
        s = list(n.get("scale", [1, 1, 1]))
        for p, target in (("translation", t), ("rotation", r), ("scale", s)):
            if (i, p) in keyed:
                kt, vals = keyed[(i, p)]
                target[:] = vals[min(k, len(vals) - 1)]
        return trs_matrix(t, r, s)

    joints = doc["skins"][0]["joints"] if doc.get("skins") else []
    per_key = []
    for k in range(len(times or [0.0])):
        cache = {}

        def world(i):
            if i not in cache:
                m = local(i, k)
                cache[i] = mat_mul(world(parent[i]), m) if i in parent else m
            return cache[i]
        per_key.append({nodes[j]["name"]: [world(j)[r][3] for r in range(3)] for j in joints})
    return doc, (times or [0.0]), per_key


def blender_env():
    # Blender's embedded Python takes its home from the first python3 on PATH: a pyenv or
    # virtualenv one has no Debian numpy, which Blender's glTF importer needs.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYENV", "PYTHONHOME", "PYTHONPATH", "VIRTUAL_ENV"))}
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep) if ".pyenv" not in p and "venv" not in p)
    return env


def blender_import(blender, script, path, times):
    cmd = [blender, "--background", "--python-exit-code", "1", "--python", script, "--", path] + ["%.6f" % t for t in times]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=blender_env())
    for line in p.stdout.splitlines():
        if line.startswith("POISE_BLENDER_JSON "):
            return json.loads(line[len("POISE_BLENDER_JSON "):])
    raise RuntimeError("blender gave no report for %s (exit %d):\n%s\n%s" % (path, p.returncode, p.stdout[-3000:], p.stderr[-3000:]))


def check(name, glb, expected_bones, blender, script):
    doc, times, ref = reference(glb)
    picks = sorted({0, len(times) // 2, len(times) - 1})
    report = blender_import(blender, script, glb, [times[k] for k in picks])
    duration = times[-1] - times[0]
    arms = report["armatures"]
    print("[blender] %s: %d armature(s), bones %s, %d action(s) %s, %d empties, duration %.4f s (file %.4f s)" % (
        name, report["armature_count"], [a["bones"] for a in arms], report["action_count"],
        [a["name"] for a in report["actions"]], report["empty_count"],
        report["actions"][0]["duration_s"] if report["actions"] else -1, duration))
    if report["armature_count"] != 1:
        fail("%s: %d armatures, expected 1" % (name, report["armature_count"]))
        return
    arm = arms[0]
    if arm["bones"] != expected_bones:
        fail("%s: %d bones, expected %d (the source's joints)" % (name, arm["bones"], expected_bones))
    if report["action_count"] != len(doc.get("animations", [])):
        fail("%s: %d actions, expected %d" % (name, report["action_count"], len(doc.get("animations", []))))
    # Each animation has its action (Blender names it ANIMATION_OBJECT) lasting as long.
    for anim in doc.get("animations", []):
        inputs = {anim["samplers"][c["sampler"]]["input"] for c in anim["channels"]}
        keys = [t[0] for i in inputs for t in accessor(doc, blob_of(glb), i)]
        length = max(keys) - min(keys)
        matches = [a for a in report["actions"] if a["name"].startswith(anim.get("name", ""))]
        if not any(abs(a["duration_s"] - length) < 1e-3 for a in matches):
            fail("%s: no action of animation '%s' lasting %.4f s (actions: %s)" % (
                name, anim.get("name", ""), length, [(a["name"], round(a["duration_s"], 4)) for a in report["actions"]]))
    worst, worst_bone, compared = 0.0, "", 0
    for k, sample in zip(picks, arm["positions"]):
        for bone, g in ref[k].items():
            b = sample["heads"].get(bone)
            if b is None:
                fail("%s: bone %s missing in Blender" % (name, bone))
                continue
            # glTF is Y up, Blender Z up: (x, y, z) -> (x, -z, y).
            d = math.dist((g[0], -g[2], g[1]), b)
            compared += 1
            if d > worst:
                worst, worst_bone = d, "%s at %.4f s" % (bone, times[k])
    print("[blender] %s: %d bone heads at 3 times, worst %.4f mm (%s)" % (name, compared, 1000 * worst, worst_bone))
    if compared == 0:
        fail("%s: no bone positions compared" % name)
    if worst > TOLERANCE_M:
        fail("%s: bone head %.3f mm from the reference (%s)" % (name, 1000 * worst, worst_bone))


def joint_count(poise, path):
    info = json.loads(run([poise, "info", path, "--json"]))
    return sum(1 for b in info["bones"] if b["joint"]), len(info["bones"])


def main():
    if len(sys.argv) < 5:
        print(__doc__)
        return 2
    poise, script, clip, out = sys.argv[1:5]
    shared = sys.argv[5] if len(sys.argv) > 5 else ""
    blender = shutil.which("blender")
    if not blender:
        print("FAIL: blender is not installed (bash tools/setup.sh installs Debian's blender and python3-numpy)")
        return 1
    os.makedirs(out, exist_ok=True)
    joints, bones = joint_count(poise, clip)
    print("source %s: %d bones, %d joints" % (clip, bones, joints))

    cases = []
    glb = os.path.join(out, "retarget.glb")
    run([poise, "retarget", clip, "-o", glb])
    cases.append(("retarget", glb, bones))
    glb = os.path.join(out, "retarget_root_bone_kept_units.glb")
    run([poise, "retarget", clip, "-o", glb, "--root-motion", "root-bone", "--keep-units"])
    cases.append(("retarget --root-motion root-bone --keep-units", glb, bones + 1))
    glb = os.path.join(out, "retarget_in_place.glb")
    run([poise, "retarget", clip, "-o", glb, "--root-motion", "in-place"])
    cases.append(("retarget --root-motion in-place", glb, bones))
    glb = os.path.join(out, "clean.glb")
    run([poise, "clean", clip, "--range", "1.0:1.15", "--quiet", "-o", glb, "--report", os.path.join(out, "clean.json")])
    cases.append(("clean --range 1.0:1.15", glb, bones))

    for name, file in (("CesiumMan.glb", "CesiumMan.glb"), ("cmu_07_01 FBX", "cmu_07_01_walk_isaacgym.fbx")):
        src = os.path.join(shared, file) if shared else ""
        if not src or not os.path.isfile(src):
            print("skipped %s: %s not present (example motion files: POISE_DATA_DIR)" % (name, src or file))
            continue
        glb = os.path.join(out, os.path.splitext(file)[0] + ".glb")
        run([poise, "retarget", src, "-o", glb])
        doc, _ = read_glb(glb)
        # Skinned sources keep their own skins: the armature has the skin's joints.
        expected = len(doc["skins"][0]["joints"]) if doc.get("meshes") else joint_count(poise, src)[1]
        cases.append(("retarget " + name, glb, expected))

    for name, glb, expected in cases:
        try:
            check(name, glb, expected, blender, script)
        except Exception as e:  # one file's trouble is reported, the others still run
            fail("%s: %s" % (name, e))
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("all %d exports import in Blender as one armature with their action" % len(cases))
    return 0


if __name__ == "__main__":
    sys.exit(main())
