#!/usr/bin/env python3
# ctest blender.fbx_import: `poise retarget CLIP -o jump.fbx`, imported in Blender headless
# (blender_import.py), must give what an artist expects: one armature with a bone per joint
# of the source, one action lasting the clip, and bone heads within 1 mm of Poise's own
# reference at three times. The reference is the same retarget written as .glb (whose round
# trip through Poise's importer the export tests check to 0.1 mm), evaluated here from its
# nodes and animation. The file also holds the one-triangle placeholder mesh that makes
# assimp write the bones as LimbNodes (docs/export.md): one mesh object, no empties.
#
#   check_fbx_import.py POISE BLENDER_IMPORT_PY CLIP OUT_DIR
import json
import os
import struct
import subprocess
import sys

TOLERANCE_M = 0.001


def run(cmd, env=None):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    if p.returncode != 0:
        raise RuntimeError("%s: exit %d\n%s\n%s" % (" ".join(cmd), p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
    return p.stdout


def glb_reference(path):
    """Key times and, per key, the world position (metres, Y up) of every named node."""
    data = open(path, "rb").read()
    jlen = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + jlen])
    blob = data[20 + jlen + 8:]

    def accessor(i):
        a = doc["accessors"][i]
        v = doc["bufferViews"][a["bufferView"]]
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
        vals = struct.unpack_from("<%df" % (a["count"] * width), blob, v.get("byteOffset", 0) + a.get("byteOffset", 0))
        return [vals[k * width:(k + 1) * width] for k in range(a["count"])]

    nodes = doc["nodes"]
    parent = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}
    anim = doc["animations"][0]
    keyed, times = {}, []
    for ch in anim["channels"]:
        smp = anim["samplers"][ch["sampler"]]
        t = [x[0] for x in accessor(smp["input"])]
        times = t if len(t) > len(times) else times
        keyed[(ch["target"]["node"], ch["target"]["path"])] = accessor(smp["output"])

    def matrix(t, r, s):
        x, y, z, w = r
        rot = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
               [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
               [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
        return [[rot[i][j] * s[j] for j in range(3)] + [t[i]] for i in range(3)] + [[0, 0, 0, 1]]

    def mul(a, b):
        return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]

    per_key = []
    for k in range(len(times)):
        cache = {}

        def world(i):
            if i not in cache:
                n = nodes[i]
                trs = {"translation": n.get("translation", [0, 0, 0]), "rotation": n.get("rotation", [0, 0, 0, 1]),
                       "scale": n.get("scale", [1, 1, 1])}
                for p in trs:
                    if (i, p) in keyed:
                        trs[p] = keyed[(i, p)][min(k, len(keyed[(i, p)]) - 1)]
                m = matrix(trs["translation"], trs["rotation"], trs["scale"])
                cache[i] = mul(world(parent[i]), m) if i in parent else m
            return cache[i]
        per_key.append({n.get("name", ""): [world(i)[r][3] for r in range(3)] for i, n in enumerate(nodes)})
    return times, per_key


def blender_env():
    # Blender's embedded Python takes its home from the first python3 on PATH: a pyenv or
    # virtualenv one lacks Debian's numpy.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYENV", "PYTHONHOME", "PYTHONPATH", "VIRTUAL_ENV"))}
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep) if ".pyenv" not in p and "venv" not in p)
    return env


def main():
    poise, script, clip, out_dir = sys.argv[1:5]
    os.makedirs(out_dir, exist_ok=True)
    fbx, glb = os.path.join(out_dir, "jump.fbx"), os.path.join(out_dir, "jump_reference.glb")
    for path in (fbx, glb):
        if os.path.exists(path):
            os.remove(path)
        run([poise, "retarget", clip, "-o", path])
    times, ref = glb_reference(glb)
    picks = [0, len(times) // 2, len(times) - 1]
    p = subprocess.run(["blender", "--background", "--python-exit-code", "1", "--python", script, "--", fbx] +
                       ["%.6f" % times[k] for k in picks], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=blender_env())
    line = [l for l in p.stdout.splitlines() if l.startswith("POISE_BLENDER_JSON ")]
    if not line:
        raise RuntimeError("blender gave no report (exit %d):\n%s\n%s" % (p.returncode, p.stdout[-3000:], p.stderr[-3000:]))
    report = json.loads(line[0][len("POISE_BLENDER_JSON "):])
    failures = []
    bones = run([poise, "info", clip]).split(" bones,")[0].split()[-1]
    duration = times[-1] - times[0]
    arms = report["armatures"]
    print("[blender fbx] %d armature(s), bones %s (source %s), %d action(s), duration %.4f s (clip %.4f s), fps %g, "
          "%d mesh(es), %d empties" % (report["armature_count"], [a["bones"] for a in arms], bones, report["action_count"],
                                      report["actions"][0]["duration_s"] if report["actions"] else -1, duration,
                                      report["fps"], report["mesh_count"], report["empty_count"]))
    if report["armature_count"] != 1:
        failures.append("%d armatures, expected 1" % report["armature_count"])
    if report["action_count"] != 1:
        failures.append("%d actions, expected 1" % report["action_count"])
    if report["mesh_count"] != 1 or report["empty_count"] != 0:
        failures.append("%d meshes and %d empties, expected the placeholder mesh only" % (report["mesh_count"], report["empty_count"]))
    if report["actions"] and abs(report["actions"][0]["duration_s"] - duration) > 1e-3:
        failures.append("the action lasts %.4f s, the clip %.4f s" % (report["actions"][0]["duration_s"], duration))
    if abs(report["fps"] - 1.0 / (times[1] - times[0])) > 1e-3:
        failures.append("Blender plays it at %g fps, the file's rate is %g" % (report["fps"], 1.0 / (times[1] - times[0])))
    if arms:
        arm = arms[0]
        # Metres baked into the joints: the FBX says metres (UnitScaleFactor 100), so Blender's
        # importer puts no scale on the armature object.
        print("[blender fbx] armature object scale %s" % ["%.4f" % v for v in arm["scale"]])
        if any(abs(v - 1.0) > 1e-4 for v in arm["scale"]):
            failures.append("the armature is scaled %s, expected 1 (metres in the joints)" % arm["scale"])
        if str(arm["bones"]) != bones:
            failures.append("%d bones, expected %s (the source's joints)" % (arm["bones"], bones))
        worst, where = 0.0, ""
        for k, at in zip(picks, arm["positions"]):
            for name, head in at["heads"].items():
                if name not in ref[k]:
                    failures.append("bone %s is not in the reference" % name)
                    continue
                x, y, z = ref[k][name]
                d = sum((a - b) ** 2 for a, b in zip(head, (x, -z, y))) ** 0.5  # Y up -> Blender's Z up
                if d > worst:
                    worst, where = d, "%s at %.3f s" % (name, times[k])
        print("[blender fbx] bone heads at %s s: worst %.4f mm (%s)" % (["%.3f" % times[k] for k in picks], 1000 * worst, where))
        if worst > TOLERANCE_M:
            failures.append("bone head %.3f mm from the reference (%s)" % (1000 * worst, where))
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
