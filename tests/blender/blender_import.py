# Imports a .glb/.gltf or .fbx in Blender, headless, and prints what an artist would see as
# one JSON line after "POISE_BLENDER_JSON ": armatures and their bone counts, the actions
# with their frame ranges and durations, and the world position (Blender units, Z up: metres
# for glTF; an FBX as Blender's FBX importer scales it) of every bone head at the given times
# (seconds from the start of the armature's action, at the scene's rate: 24 fps after a glTF
# import, the file's rate after an FBX import).
#
#   blender --background --python-exit-code 1 --python tests/blender/blender_import.py -- FILE [TIME ...]
#
# Exits 1 (with a message) when the file cannot be imported.
import json
import os
import sys

# Debian's Blender 3.4 glTF importer still uses numpy's np.bool alias, which numpy 1.24
# removed; without this the import fails with AttributeError.
import numpy
numpy.bool = bool

import bpy  # noqa: E402


def fail(message):
    print("blender_import: " + message, file=sys.stderr)
    sys.stdout.flush()
    sys.exit(1)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if not argv:
        fail("usage: blender --background --python blender_import.py -- FILE [TIME ...]")
    path = argv[0]
    try:
        times = [float(t) for t in argv[1:]]
    except ValueError:
        fail("times must be numbers (seconds)")
    if not os.path.isfile(path):
        fail("no such file: " + path)

    bpy.ops.wm.read_factory_settings(use_empty=True)
    ext = os.path.splitext(path)[1].lower()
    if ext in (".glb", ".gltf"):
        result = bpy.ops.import_scene.gltf(filepath=path)
    elif ext == ".fbx":
        result = bpy.ops.import_scene.fbx(filepath=path)
    else:
        fail("unsupported extension '%s' (.glb, .gltf or .fbx)" % ext)
    if "FINISHED" not in result:
        fail("the importer did not finish: %s" % sorted(result))

    scene = bpy.context.scene
    fps = scene.render.fps / scene.render.fps_base
    actions = []
    for action in bpy.data.actions:
        start, end = action.frame_range
        actions.append({
            "name": action.name,
            "frame_start": start,
            "frame_end": end,
            "duration_s": (end - start) / fps,
        })

    armatures = []
    for obj in scene.objects:
        if obj.type != "ARMATURE":
            continue
        action = obj.animation_data.action if obj.animation_data else None
        entry = {
            "name": obj.name,
            "bones": len(obj.data.bones),
            "bone_names": [b.name for b in obj.data.bones],
            "action": action.name if action else None,
            "scale": list(obj.matrix_world.to_scale()),  # the armature object's, as the importer set it
            "positions": [],
        }
        start = action.frame_range[0] if action else scene.frame_start
        for t in times:
            frame = start + t * fps
            whole = int(frame // 1)
            scene.frame_set(whole, subframe=frame - whole)
            bpy.context.view_layer.update()
            heads = {pb.name: list(obj.matrix_world @ pb.head) for pb in obj.pose.bones}
            entry["positions"].append({"time_s": t, "frame": frame, "heads": heads})
        armatures.append(entry)

    report = {
        "file": path,
        "fps": fps,
        "armature_count": len(armatures),
        "armatures": armatures,
        "action_count": len(actions),
        "actions": actions,
        "empty_count": sum(1 for o in scene.objects if o.type == "EMPTY"),
        "mesh_count": sum(1 for o in scene.objects if o.type == "MESH"),
    }
    print("POISE_BLENDER_JSON " + json.dumps(report))
    sys.stdout.flush()


try:
    main()
except SystemExit:
    raise
except Exception as e:  # a Blender or importer error: say what, exit non-zero
    fail("%s: %s" % (type(e).__name__, e))
