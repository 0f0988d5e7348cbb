# Opens a Porter export in Blender (run: blender -b --python blender_import.py -- GLB BVH OUT.json) and writes what
# Blender made of it: the glTF's objects and actions, the BVH's armature and frame range.
import builtins
import json
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 add-ons predate its numpy 1.24 and Python 3.11: two aliases they still use.
if not hasattr(numpy, "bool"):
    numpy.bool = bool
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    return _open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_u

glb, bvh, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
names = sorted(o.name for o in bpy.data.objects)
actions = [a.name for a in bpy.data.actions]
before = set(bpy.data.objects)
bpy.ops.import_anim.bvh(filepath=bvh, update_scene_duration=True)
armatures = [o for o in bpy.data.objects if o not in before and o.type == "ARMATURE"]
result = {"objects": names, "actions": actions, "armatures": len(armatures),
          "bones": sorted(b.name for b in armatures[0].data.bones) if armatures else [],
          "frame_start": bpy.context.scene.frame_start, "frame_end": bpy.context.scene.frame_end}
with _open(out, "w") as f:
    json.dump(result, f)
