# Run inside Blender: blender -b --factory-startup --python tests/interop/blender_bvh.py -- IN.bvh OUT.bvh REPORT.json
# Imports IN.bvh (written by motiongen), reports the armature's bone count and
# the action's frame range, and exports the animation again as OUT.bvh (a BVH
# that motiongen's reader did not write).
import builtins
import json
import sys

# Debian's Blender 3.4 BVH importer opens files with mode 'rU', which Python 3.11 rejects.
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    return _open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_u

import bpy  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:]
src, dst, report = argv[0], argv[1], argv[2]

for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj, do_unlink=True)

bpy.ops.import_anim.bvh(filepath=src, update_scene_fps=True, update_scene_duration=True,
                        rotate_mode="NATIVE", axis_forward="-Z", axis_up="Y")
arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
action = arm.animation_data.action
first, last = (int(round(v)) for v in action.frame_range)
scene = bpy.context.scene
bpy.context.view_layer.objects.active = arm
arm.select_set(True)
bpy.ops.export_anim.bvh(filepath=dst, frame_start=first, frame_end=last, rotate_mode="NATIVE", root_transform_only=False)
with _open(report, "w") as f:
    json.dump({"bones": len(arm.data.bones), "frames": last - first + 1, "fps": scene.render.fps / scene.render.fps_base,
               "bone_names": [b.name for b in arm.data.bones]}, f)
