# An OBJ that SparseDG exports from a textured input opens in Blender with its image:
#
#   blender -b --factory-startup --python-exit-code 1 --python check_obj_texture.py -- \
#       SPARSEDG_CLI SCRATCH_FOLDER
#
# Blender writes a textured quad (two frames, a checker PNG, an .mtl with map_Kd, an `o` line),
# `sparsedg convert` writes it as OBJ frames into another folder (the surface writer: the .mtl
# and the texture copied beside), and Blender's OBJ importer reads the exported frame: the
# object has the input's name, its material's image texture node holds the copied image, which
# loads with the checker's size and pixels.
import os
import shutil
import subprocess
import sys

import bpy


def main():
    cli, scratch = sys.argv[sys.argv.index("--") + 1:][:2]
    shutil.rmtree(scratch, ignore_errors=True)
    source, exported = os.path.join(scratch, "input"), os.path.join(scratch, "exported")
    os.makedirs(source)

    image = bpy.data.images.new("checker", width=8, height=8)
    pixels = []
    for y in range(8):
        for x in range(8):
            pixels += [0.9, 0.1, 0.1, 1.0] if (x // 4 + y // 4) % 2 else [0.1, 0.2, 0.9, 1.0]
    image.pixels = pixels
    image.filepath_raw = os.path.join(source, "checker.png")
    image.file_format = "PNG"
    image.save()
    with open(os.path.join(source, "quad.mtl"), "w") as f:
        f.write("newmtl checker\nKd 1 1 1\nmap_Kd checker.png\n")
    for frame in range(2):
        with open(os.path.join(source, "frame_%d.obj" % frame), "w") as f:
            f.write("mtllib quad.mtl\no Quad\nv -1 -1 0\nv 1 -1 0\nv 1 1 %g\nv -1 1 0\n" % (0.1 * frame))
            f.write("vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl checker\nf 1/1 2/2 3/3 4/4\n")

    subprocess.run([cli, "convert", source, "-o", exported], check=True)
    frames = sorted(n for n in os.listdir(exported) if n.endswith(".obj"))
    assert frames, "no OBJ written into " + exported
    assert os.path.isfile(os.path.join(exported, "checker.png")), "the texture is not beside the export"

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.wm.obj_import(filepath=os.path.join(exported, frames[0]))
    objects = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    assert [o.name for o in objects] == ["Quad"], [o.name for o in objects]
    material = objects[0].active_material
    assert material is not None and material.name == "checker", material
    nodes = [n for n in material.node_tree.nodes if n.type == "TEX_IMAGE"]
    assert len(nodes) == 1 and nodes[0].image is not None, "no image texture node"
    loaded = nodes[0].image
    path = bpy.path.abspath(loaded.filepath)
    assert os.path.samefile(path, os.path.join(exported, "checker.png")), path
    assert tuple(loaded.size) == (8, 8), tuple(loaded.size)
    px = list(loaded.pixels)
    # Two texels: a blue square at the bottom left, a red one beside it.
    first, right = px[0:3], px[4 * 4:4 * 4 + 3]
    assert first[2] > 0.5 > first[0], first
    assert right[0] > 0.5 > right[2], right
    print("check_obj_texture: %s opens as object Quad with %s (%dx%d)" % (frames[0], path, loaded.size[0], loaded.size[1]))


try:
    main()
except Exception:
    import traceback

    traceback.print_exc()
    sys.exit(1)
