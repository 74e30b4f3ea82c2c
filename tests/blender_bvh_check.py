"""Blender's own BVH importer on a file of pvhpose::bvh (a manual check, not run by CI).

    PVHPOSE_BVH_KEEP=out/bvh cargo test -p pvhpose-tests --test bvh_export true_joints
    python3 -m venv /tmp/bpy && /tmp/bpy/bin/pip install bpy
    /tmp/bpy/bin/python tests/blender_bvh_check.py out/bvh

Imports out/bvh/truth.bvh with Blender's default settings (BVH y up -> Blender z up,
forward -Z) and compares every bone's head, every frame, with the joints the file was
made from (out/bvh/truth.json, the rig's z-up world: Blender's axes are those turned
-90 degrees about z, (x, y, z) -> (y, -x, z)). Prints the worst and mean error.
"""
import json
import math
import sys

import bpy

folder = sys.argv[1]
truth = json.load(open(f"{folder}/truth.json"))
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_anim.bvh(filepath=f"{folder}/truth.bvh", update_scene_fps=True, update_scene_duration=True)
arm = bpy.context.selected_objects[0]
scene = bpy.context.scene
worst, total, n = 0.0, 0.0, 0
for f, pose in enumerate(truth["frames"]):
    scene.frame_set(scene.frame_start + f)
    for name, (x, y, z) in zip(truth["joints"], pose):
        head = arm.matrix_world @ arm.pose.bones[name].head
        want = (y, -x, z)
        e = math.dist(tuple(head), want)
        worst, total, n = max(worst, e), total + e, n + 1
print(f"Blender {bpy.app.version_string}: {len(truth['frames'])} frames, {n // len(truth['frames'])} bones: "
      f"worst {worst * 1000:.2f} mm, mean {total / n * 1000:.3f} mm")
