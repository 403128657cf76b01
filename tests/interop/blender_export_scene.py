# Run inside Blender: blender -b --factory-startup --python tests/interop/blender_export_scene.py -- IN.bvh OUT.fbx OUT.glb
# Imports IN.bvh (written by motiongen) and exports the armature and its action as
# FBX and as glTF binary: files motiongen's scene reader did not write, for it to read.
import builtins
import sys

_open = builtins.open  # Debian's Blender 3.4 BVH importer opens files with mode 'rU'
builtins.open = lambda file, mode="r", *a, **k: _open(file, mode.replace("U", ""), *a, **k)

import bpy  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:]
src, fbx, glb = argv[0], argv[1], argv[2]
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj, do_unlink=True)
bpy.ops.import_anim.bvh(filepath=src, update_scene_fps=True, update_scene_duration=True,
                        rotate_mode="NATIVE", axis_forward="-Z", axis_up="Y")
arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
first, last = (int(round(v)) for v in arm.animation_data.action.frame_range)
bpy.context.scene.frame_start, bpy.context.scene.frame_end = first, last  # the clip's frames, no more
bpy.ops.export_scene.fbx(filepath=fbx, add_leaf_bones=False, bake_anim=True, bake_anim_use_all_actions=False, bake_anim_use_nla_strips=False,
                         bake_anim_simplify_factor=0.0, axis_forward="-Z", axis_up="Y")
bpy.ops.export_scene.gltf(filepath=glb, export_format="GLB", export_animations=True)
