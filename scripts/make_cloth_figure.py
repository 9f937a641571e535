# A capture-like cloth set: a walking figure in a simulated skirt, made with Blender headless.
#
#   blender -b --factory-startup --python-exit-code 1 --python scripts/make_cloth_figure.py -- OUT_DIR [--frames N] [--seed S] [--blend FILE]
#
# Builds ONE closed, connected triangle mesh procedurally (no assets): a head, a torso, hips and
# two legs with capped feet (no arms), and a lined skirt that is part of the same surface: its
# outer layer hangs from the waist ring of the torso, turns at the hem and comes back up as the
# lining, which joins the hips just below the waist. (A single-layer skirt sewn onto the body
# would make every waist edge carry three triangles, which SparseDG rejects as non-manifold.)
# The mesh is skinned to an armature (hips, spine, chest, head, thighs, shins) with weights
# computed here, and animated: standing, a walk that speeds up, a 90 degree turn while walking,
# a stop, a hip sway and a rest, so the skirt swings, lags and settles. The modifier stack is
# Armature, then Cloth with the pin group = the body and the waistband (pinned vertices follow
# the armature); the skirt collides with a separate collider (the body without the skirt, with
# the same armature), which is not exported, and with itself (self-collision of the skirt's
# triangles keeps the lining inside the outer layer). The simulation starts PREROLL frames before the
# first exported frame, with the figure at rest, so the skirt hangs draped in frame 0.
#
# Writes OUT_DIR/frame_000.obj ... (vertices and triangles only, 1-based, Y up as Blender's OBJ
# exporter writes: x, z, -y; 17 significant digits) of the evaluated mesh, and fails unless every
# frame has frame 0's vertex count and triangles. --seed varies the walk (step length, period,
# sway) a little; the same arguments give the same files (two runs compared equal, Blender 3.4.1).
import argparse
import math
import os
import random
import sys
import time

import bmesh
import bpy
from mathutils import Matrix, Vector

PREROLL = 24


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="make_cloth_figure.py")
    p.add_argument("out_dir")
    p.add_argument("--frames", type=int, default=120)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--blend", help="also save the scene (simulated) as this .blend")
    return p.parse_args(argv)


# ---------------------------------------------------------------------------------------------
# Geometry: rings of vertices joined by triangle strips.

AROUND = 44          # vertices around the head, torso, skirt and hips
BRIDGE = 3           # vertices across the crotch between the legs
THICKNESS = 0.012    # between the skirt and its lining


class Builder:
    def __init__(self):
        self.verts = []     # positions (Blender, Z up, figure faces -Y)
        self.part = []      # per vertex: 'body', 'skirt'
        self.weights = []   # per vertex: {bone: weight}
        self.faces = []

    def add(self, p, part, weights):
        self.verts.append(tuple(p))
        self.part.append(part)
        self.weights.append(weights)
        return len(self.verts) - 1

    def ring(self, points, part, weights):
        return [self.add(p, part, weights(p) if callable(weights) else weights) for p in points]

    def strip(self, a, b):
        """Triangles between two closed rings of equal length, alternating diagonals."""
        n = len(a)
        assert len(b) == n
        for i in range(n):
            j = (i + 1) % n
            if i % 2 == 0:
                self.faces += [(a[i], b[i], b[j]), (a[i], b[j], a[j])]
            else:
                self.faces += [(a[i], b[i], a[j]), (a[j], b[i], b[j])]

    def cap(self, ring, pole):
        n = len(ring)
        for i in range(n):
            self.faces.append((ring[i], ring[(i + 1) % n], pole))


def ellipse(z, rx, ry, cx=0.0, cy=0.0, n=AROUND):
    # i = 0 at the front (-Y), then over the figure's left (+X) to the back (+Y).
    return [(cx + rx * math.sin(2 * math.pi * i / n), cy - ry * math.cos(2 * math.pi * i / n), z) for i in range(n)]


def smooth(t):
    t = min(1.0, max(0.0, t))
    return t * t * (3 - 2 * t)


def blend(z, z0, z1, lower, upper):
    """Weights {lower: 1-s, upper: s} with s going 0 -> 1 from z0 to z1."""
    s = smooth((z - z0) / (z1 - z0))
    return {k: v for k, v in ((lower, 1 - s), (upper, s)) if v > 1e-6}


def upper_body_weights(p):
    z = p[2]
    if z >= 1.36:
        return blend(z, 1.38, 1.50, "chest", "head")
    if z >= 1.16:
        return blend(z, 1.16, 1.32, "spine", "chest")
    return blend(z, 0.96, 1.14, "hips", "spine")


def leg_weights(side):
    def w(p):
        z = p[2]
        if z > 0.62:
            return blend(-z, -0.86, -0.74, "hips", "thigh." + side)
        return blend(-z, -0.54, -0.42, "thigh." + side, "shin." + side)
    return w


def build_figure():
    b = Builder()
    # Head and neck, top down: (z, rx, ry).
    top = b.add((0.0, 0.0, 1.74), "body", {"head": 1.0})
    head = [(1.725, 0.045, 0.05), (1.70, 0.075, 0.085), (1.66, 0.095, 0.105), (1.61, 0.10, 0.11),
            (1.56, 0.095, 0.10), (1.52, 0.07, 0.075), (1.49, 0.05, 0.055), (1.46, 0.055, 0.055),
            (1.43, 0.12, 0.08), (1.40, 0.17, 0.10), (1.35, 0.18, 0.11), (1.28, 0.17, 0.11),
            (1.21, 0.155, 0.105), (1.14, 0.145, 0.10), (1.08, 0.14, 0.095)]
    rings = [b.ring(ellipse(z, rx, ry), "body", upper_body_weights) for z, rx, ry in head]
    b.cap(list(reversed(rings[0])), top)
    for r0, r1 in zip(rings, rings[1:]):
        b.strip(r0, r1)
    waist = b.ring(ellipse(1.03, 0.135, 0.095), "body", {"hips": 1.0})
    b.strip(rings[-1], waist)

    # The skirt: outer layer from the waist to the hem, lining back up to just below the waist.
    hem_z, hem_r, layers = 0.50, 0.33, 15
    def skirt_ring(t, inset):
        f = t ** 0.6
        rx = 0.135 + (hem_r - 0.135) * f - inset
        ry = 0.095 + (hem_r - 0.095) * f - inset
        return ellipse(1.03 - (1.03 - hem_z) * t, rx, ry)
    outer = [waist]
    for k in range(1, layers + 1):
        outer.append(b.ring(skirt_ring(k / layers, 0.0), "skirt", {"hips": 1.0}))
    for r0, r1 in zip(outer, outer[1:]):
        b.strip(r0, r1)
    lining = []
    for k in range(layers, 0, -1):
        lining.append(b.ring(skirt_ring(k / layers, THICKNESS), "skirt", {"hips": 1.0}))
    b.strip(outer[-1], lining[0])
    for r0, r1 in zip(lining, lining[1:]):
        b.strip(r0, r1)
    # The lining's top ring (t = 1/layers, just below the waist) turns into the hips.
    hips = [(0.95, 0.155, 0.105), (0.89, 0.165, 0.115), (0.83, 0.16, 0.11)]
    prev = lining[-1]
    for z, rx, ry in hips:
        r = b.ring(ellipse(z, rx, ry), "body", {"hips": 1.0})
        b.strip(prev, r)
        prev = r
    bottom = prev                       # ring at z = 0.83; index 0 front, AROUND // 2 back
    half = AROUND // 2
    front, back = bottom[0], bottom[half]
    fy, by = b.verts[front][1], b.verts[back][1]
    bridge = [b.add((0.0, fy + (by - fy) * (k + 1) / (BRIDGE + 1), 0.80), "body", {"hips": 1.0})
              for k in range(BRIDGE)]  # front to back, under the crotch

    # Legs: the first loop is half the hip ring plus the bridge; then circles around the leg.
    for side, sign in (("L", 1.0), ("R", -1.0)):
        if sign > 0:   # left (+X): ring front -> left -> back, then the bridge back -> front
            loop = bottom[0:half + 1] + list(reversed(bridge))
        else:          # right (-X): ring back -> right -> front, then the bridge front -> back
            loop = bottom[half:] + [bottom[0]] + bridge
        cx = 0.085 * sign
        n = len(loop)
        ang0 = [math.atan2(b.verts[v][1], b.verts[v][0] - cx) for v in loop]
        # unwrap to increasing (or decreasing) angles
        base = ang0[0]
        unwrapped = []
        for a in ang0:
            d = (a - base + math.pi) % (2 * math.pi) - math.pi
            unwrapped.append(base + d if not unwrapped else unwrapped[-1] + ((a - unwrapped[-1] + math.pi) % (2 * math.pi) - math.pi))
        direction = 1.0 if unwrapped[-1] > unwrapped[0] else -1.0
        uniform = [ang0[0] + direction * 2 * math.pi * i / n for i in range(n)]
        leg = [(0.78, 0.078), (0.72, 0.074), (0.65, 0.068), (0.58, 0.062), (0.52, 0.056), (0.47, 0.054),
               (0.42, 0.055), (0.35, 0.054), (0.28, 0.05), (0.21, 0.045), (0.15, 0.04), (0.10, 0.037),
               (0.07, 0.038), (0.04, 0.036)]
        prev = loop
        for k, (z, r) in enumerate(leg):
            s = smooth((k + 1) / 4.0)
            pts = []
            for i in range(n):
                a = unwrapped[i] * (1 - s) + uniform[i] * s
                pts.append((cx + r * math.cos(a), r * math.sin(a), z))
            ring = b.ring(pts, "body", leg_weights(side))
            b.strip(prev, ring)
            prev = ring
        pole = b.add((cx, 0.0, 0.015), "body", {"shin." + side: 1.0})
        b.cap(prev, pole)
    return b


# ---------------------------------------------------------------------------------------------
# Scene

BONES = [  # name, head, tail, parent
    ("hips", (0, 0, 0.92), (0, 0, 1.08), None),
    ("spine", (0, 0, 1.08), (0, 0, 1.26), "hips"),
    ("chest", (0, 0, 1.26), (0, 0, 1.44), "spine"),
    ("head", (0, 0, 1.44), (0, 0, 1.72), "chest"),
    ("thigh.L", (0.085, 0, 0.84), (0.085, 0, 0.48), "hips"),
    ("shin.L", (0.085, 0, 0.48), (0.085, 0, 0.06), "thigh.L"),
    ("thigh.R", (-0.085, 0, 0.84), (-0.085, 0, 0.48), "hips"),
    ("shin.R", (-0.085, 0, 0.48), (-0.085, 0, 0.06), "thigh.R"),
]


def make_armature():
    arm_data = bpy.data.armatures.new("Rig")
    rig = bpy.data.objects.new("Rig", arm_data)
    bpy.context.scene.collection.objects.link(rig)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    for name, head, tail, parent in BONES:
        e = arm_data.edit_bones.new(name)
        e.head, e.tail = Vector(head), Vector(tail)
        e.roll = 0.0
        if parent:
            e.parent = arm_data.edit_bones[parent]
            e.use_connect = False
    bpy.ops.object.mode_set(mode="OBJECT")
    for pb in rig.pose.bones:
        pb.rotation_mode = "XYZ"
    return rig


def make_mesh_object(name, b, keep=None):
    index = list(range(len(b.verts))) if keep is None else [i for i in range(len(b.verts)) if keep(i)]
    new = {old: k for k, old in enumerate(index)}
    faces = [tuple(new[v] for v in f) for f in b.faces if all(v in new for v in f)]
    me = bpy.data.meshes.new(name)
    me.from_pydata([b.verts[i] for i in index], [], faces)
    me.validate()
    bm = bmesh.new()
    bm.from_mesh(me)
    bmesh.ops.recalc_face_normals(bm, faces=bm.faces)
    bm.to_mesh(me)
    bm.free()
    ob = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(ob)
    groups = {}
    for k, old in enumerate(index):
        for bone, w in b.weights[old].items():
            if bone not in groups:
                groups[bone] = ob.vertex_groups.new(name=bone)
            groups[bone].add([k], w, "REPLACE")
    return ob, index


def animate(rig, frames, seed):
    """Keys every frame: stand, walk (speeding up), turn 90 degrees, stop, sway the hips, rest."""
    rng = random.Random(seed)
    period = 26.0 * rng.uniform(0.95, 1.05)        # frames per stride (two steps)
    swing = 0.42 * rng.uniform(0.9, 1.1)            # thigh swing, radians
    speed = 0.040 * rng.uniform(0.9, 1.1)           # metres per frame at full walk
    sway = 0.045 * rng.uniform(0.9, 1.1)            # hip sway amplitude, metres
    n = frames
    t_walk, t_turn0, t_turn1, t_stop, t_sway0, t_sway1 = (int(n * f) for f in (0.08, 0.40, 0.58, 0.70, 0.74, 0.92))
    heading, x, y, phase = 0.0, 0.0, 0.0, 0.0
    pb = rig.pose.bones
    for f in range(-PREROLL, n):
        # walking amount: ramps up after t_walk, down towards t_stop
        w = smooth((f - t_walk) / 10.0) * (1 - smooth((f - (t_stop - 8)) / 8.0))
        if f > 0:
            phase += 2 * math.pi / period * (0.6 + 0.4 * w) * (w > 1e-3)
        turn = smooth((f - t_turn0) / max(1, t_turn1 - t_turn0)) * (math.pi / 2)
        heading = turn
        v = speed * w
        if f > 0:
            x += v * math.sin(heading)
            y -= v * math.cos(heading)
        s_amt = smooth((f - t_sway0) / 6.0) * (1 - smooth((f - (t_sway1 - 6)) / 6.0))
        sway_phase = 2 * math.pi * (f - t_sway0) / 18.0
        # hips: translation, heading, walk bob / lateral shift / twist, and the sway
        lateral = w * 0.025 * math.sin(phase) + s_amt * sway * math.sin(sway_phase)
        bob = w * 0.015 * math.cos(2 * phase)
        twist = w * 0.10 * math.sin(phase) + s_amt * 0.35 * math.sin(sway_phase)
        roll = w * 0.05 * math.sin(phase) + s_amt * 0.12 * math.sin(sway_phase)
        ch, sh = math.cos(heading), math.sin(heading)
        # lateral offset perpendicular to the heading (figure's left is +X at heading 0)
        lx, ly = lateral * ch, lateral * sh
        # the hips bone's rest axis is +Z in the armature; pose it in armature space
        rot = Matrix.Rotation(heading + twist, 4, "Z") @ Matrix.Rotation(roll, 4, "Y")
        hips = pb["hips"]
        rest = hips.bone.matrix_local
        target = Matrix.Translation((x + lx, y + ly, bob)) @ Matrix.Translation(rest.translation) @ rot @ rest.to_3x3().to_4x4()
        hips.matrix_basis = rest.inverted() @ target
        hips.keyframe_insert("location", frame=f + PREROLL + 1)
        hips.keyframe_insert("rotation_euler", frame=f + PREROLL + 1)
        # spine and chest counter-rotate the twist a little; head looks ahead
        for name, k in (("spine", -0.4), ("chest", -0.4), ("head", -0.2)):
            b = pb[name]
            b.rotation_euler = (0.0, twist * k, 0.0)   # bone Y is along the spine (vertical)
            b.keyframe_insert("rotation_euler", frame=f + PREROLL + 1)
        for side, sgn in (("L", 1.0), ("R", -1.0)):
            ph = phase + (0.0 if sgn > 0 else math.pi)
            thigh = swing * w * math.sin(ph)
            knee = w * 0.75 * max(0.0, math.sin(ph - 0.9)) ** 1.5 + w * 0.08
            # sway: knees bend alternately
            knee += s_amt * 0.25 * max(0.0, sgn * math.sin(sway_phase))
            t, s = pb["thigh." + side], pb["shin." + side]
            t.rotation_euler = (THIGH_SIGN * thigh, 0.0, 0.0)
            s.rotation_euler = (-THIGH_SIGN * knee, 0.0, 0.0)
            t.keyframe_insert("rotation_euler", frame=f + PREROLL + 1)
            s.keyframe_insert("rotation_euler", frame=f + PREROLL + 1)


THIGH_SIGN = 1.0   # set in main() so that a positive swing moves the knee forward (-Y)


def calibrate_thigh_sign(rig):
    global THIGH_SIGN
    pb = rig.pose.bones["thigh.L"]
    pb.rotation_euler = (0.3, 0.0, 0.0)
    bpy.context.view_layer.update()
    tail = rig.matrix_world @ pb.tail
    pb.rotation_euler = (0.0, 0.0, 0.0)
    bpy.context.view_layer.update()
    THIGH_SIGN = 1.0 if tail.y < 0 else -1.0


def main():
    args = parse_args()
    started = time.monotonic()
    if args.frames < 2:
        sys.exit("--frames: at least 2")
    os.makedirs(args.out_dir, exist_ok=True)
    if any(f.endswith(".obj") for f in os.listdir(args.out_dir)):
        sys.exit(f"{args.out_dir}: has .obj files already")
    scene = bpy.context.scene
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob)
    scene.render.fps = 24
    scene.frame_start, scene.frame_end = 1, PREROLL + args.frames

    b = build_figure()
    rig = make_armature()
    calibrate_thigh_sign(rig)
    figure, _ = make_mesh_object("ClothFigure", b)
    collider, _ = make_mesh_object("Collider", b, keep=lambda i: b.part[i] == "body")
    for ob in (figure, collider):
        m = ob.modifiers.new("Armature", "ARMATURE")
        m.object = rig
    # Pin group: the body, and the waistband (the skirt's vertices within 4 cm below the waist).
    pin = figure.vertex_groups.new(name="pin")
    body = [i for i, part in enumerate(b.part) if part == "body"]
    band = [i for i, part in enumerate(b.part) if part == "skirt" and b.verts[i][2] > 0.985]
    pin.add(body + band, 1.0, "REPLACE")
    cloth = figure.modifiers.new("Cloth", "CLOTH")
    cs = cloth.settings
    cs.vertex_group_mass = "pin"
    cs.pin_stiffness = 1.0
    cs.quality = 6
    cs.mass = 0.25
    cs.air_damping = 1.0
    cs.tension_stiffness = cs.compression_stiffness = 12.0
    cs.shear_stiffness = 5.0
    cs.bending_stiffness = 0.8
    cs.tension_damping = cs.compression_damping = 5.0
    cloth.collision_settings.use_collision = True
    cloth.collision_settings.distance_min = 0.006
    cloth.collision_settings.collision_quality = 3
    # Self-collision keeps the lining inside the outer layer (without it a quarter of the
    # lining's vertices end up outside); the body's triangles (a group that Blender leaves out
    # of self-collision) do not take part.
    body_group = figure.vertex_groups.new(name="body")
    body_group.add(body, 1.0, "REPLACE")
    cloth.collision_settings.use_self_collision = True
    cloth.collision_settings.vertex_group_self_collisions = "body"
    cloth.collision_settings.self_distance_min = 0.004
    cloth.point_cache.frame_start = 1
    cloth.point_cache.frame_end = scene.frame_end
    coll = collider.modifiers.new("Collision", "COLLISION")
    collider.collision.thickness_outer = 0.012
    collider.collision.cloth_friction = 5.0
    collider.hide_render = True

    animate(rig, args.frames, args.seed)
    print(f"figure: {len(b.verts)} vertices, {len(b.faces)} triangles "
          f"({len(body)} body, {len(b.verts) - len(body)} skirt, {len(band)} of them pinned)", flush=True)

    reference_faces = None
    reference_count = None
    built = time.monotonic()
    for frame in range(1, scene.frame_end + 1):
        scene.frame_set(frame)
        if frame <= PREROLL:
            continue
        depsgraph = bpy.context.evaluated_depsgraph_get()
        ev = figure.evaluated_get(depsgraph)
        me = ev.to_mesh()
        faces = [tuple(p.vertices) for p in me.polygons]
        if any(len(f) != 3 for f in faces):
            sys.exit(f"frame {frame}: a face is not a triangle")
        coords = [ev.matrix_world @ v.co for v in me.vertices]
        ev.to_mesh_clear()
        if reference_faces is None:
            reference_faces, reference_count = faces, len(coords)
            if reference_count != len(b.verts) or len(faces) != len(b.faces):
                sys.exit(f"evaluated mesh has {reference_count} vertices, {len(faces)} faces; built {len(b.verts)}, {len(b.faces)}")
        elif len(coords) != reference_count or faces != reference_faces:
            sys.exit(f"frame {frame}: vertex count or triangles differ from the first frame's")
        for c in coords:
            if not all(math.isfinite(x) for x in c):
                sys.exit(f"frame {frame}: a coordinate is not finite")
        index = frame - PREROLL - 1
        lines = [f"# make_cloth_figure.py frame {index} (--frames {args.frames} --seed {args.seed}), Blender {bpy.app.version_string}\n"]
        lines += ["v %.17g %.17g %.17g\n" % (c.x, c.z, -c.y) for c in coords]
        lines += ["f %d %d %d\n" % (f[0] + 1, f[1] + 1, f[2] + 1) for f in faces]
        with open(os.path.join(args.out_dir, "frame_%03d.obj" % index), "w") as out:
            out.writelines(lines)
        if index % 20 == 0:
            print(f"frame {index}: {time.monotonic() - built:.1f} s", flush=True)
    if args.blend:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.blend))
    print(f"wrote {args.frames} frames to {args.out_dir}: {reference_count} vertices, {len(reference_faces)} triangles, "
          f"{time.monotonic() - started:.1f} s (simulation {time.monotonic() - built:.1f} s)", flush=True)


main()
