# Run by tests/cli/animations.cmake: blender --background --python blender_morphs.py -- FILE.glb
# Imports a multi-animation export with Blender's own glTF importer and prints what a user
# sees: the shape keys of each mesh, the actions, the materials and images.
# Debian's Blender 3.4 glTF importer still uses numpy's alias np.bool, which numpy 1.24
# removed: put it back before the importer loads.
import numpy
numpy.bool = bool
import sys

import bpy

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
for o in bpy.data.objects:
    if o.type == "MESH" and o.data.shape_keys:
        print("POISE_SHAPE_KEYS %s %s" % (o.name, ",".join(k.name for k in o.data.shape_keys.key_blocks)))
print("POISE_ACTIONS %s" % ",".join(sorted(a.name for a in bpy.data.actions)))
print("POISE_MATERIALS %s" % ",".join(m.name for m in bpy.data.materials))
print("POISE_IMAGES %d" % len([i for i in bpy.data.images if i.size[0] > 0]))
