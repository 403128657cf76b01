# Run inside Blender: blender -b --factory-startup --python tests/interop/blender_gltf.py -- IN.glb POSITIONS.npy FPS REPORT.json
# Imports IN.glb (written by motiongen convert), and reports the armature's bone
# count, the animation's frame count and the largest distance over every frame
# between the pose bones' heads and POSITIONS.npy (motiongen export of the same
# clip as BVH: frames x points x 3, the joints first), with glTF's Y-up turned
# into Blender's Z-up as the importer does: (x, y, z) -> (x, -z, y). Blender keys a
# glTF animation at the scene's frame rate (24 by default): the scene is set to FPS first.
import json
import sys

import bpy
import numpy as np

argv = sys.argv[sys.argv.index("--") + 1:]
src, positions, clip_fps, report = argv[0], argv[1], float(argv[2]), argv[3]
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj, do_unlink=True)
bpy.context.scene.render.fps = int(round(clip_fps))
bpy.context.scene.render.fps_base = round(clip_fps) / clip_fps
bpy.ops.import_scene.gltf(filepath=src)
arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
action = arm.animation_data.action
first, last = (int(round(v)) for v in action.frame_range)
want = np.load(positions)
names = [b.name for b in arm.data.bones]
scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
worst, frames = 0.0, last - first + 1
joint_names = json.load(open(report + ".joints"))  # motiongen's joint order
for k, f in enumerate(range(first, last + 1)):
    scene.frame_set(f)
    for j, name in enumerate(joint_names):
        head = arm.matrix_world @ arm.pose.bones[name].head
        x, y, z = want[k, j]
        worst = max(worst, float(np.linalg.norm(np.array(head) - np.array([x, -z, y]))))
with open(report, "w") as out:
    json.dump({"bones": len(names), "frames": frames, "fps": fps, "worst": worst,
               "missing": [n for n in joint_names if n not in names]}, out)
