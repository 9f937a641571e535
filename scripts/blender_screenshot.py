# The Blender page's screenshots (docs/blender.md): Blender with its window (under xvfb-run, no
# background mode), the add-on enabled, the modal decomposition of the active mesh run from the
# UI as a user starts it, then the sidebar's SparseDG tab with the pose at chosen weights.
#
#   blender SCENE.blend --enable-event-simulate --python blender_screenshot.py -- OUT_PREFIX K WEIGHTS [VIEW [ITERATION]]
#
# WEIGHTS: k=w[,k=w...], or "auto:N" (the N components that move the mesh most, at weight 1).
# VIEW: "front" (looking along +Y) or the default "perspective". The screenshot while it runs is
# taken at its ITERATION-th outer iteration (default 3), if it gets there.
# SCENE.blend: an animated mesh, active, and the scene's frame range (blender-screenshots.sh
# makes it). Writes OUT_PREFIX-running.png (during the decomposition: the progress in the status
# bar) and OUT_PREFIX-posed.png (the posed mesh and the sliders), then quits.
import sys
import time

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
prefix, K = args[0], int(args[1])
weights = None if args[2].startswith("auto:") else {int(k): float(w) for k, w in (item.split("=") for item in args[2].split(","))}
view = args[3] if len(args) > 3 else "perspective"
shot_iteration = int(args[4]) if len(args) > 4 else 3
state = {"phase": "start", "shots": 0, "t": time.monotonic()}


def window_area():
    win = bpy.context.window_manager.windows[0]
    area = next(a for a in win.screen.areas if a.type == "VIEW_3D")
    return win, area


def shot(name):
    win, area = window_area()
    with bpy.context.temp_override(window=win, area=area):
        bpy.ops.screen.screenshot(filepath="%s-%s.png" % (prefix, name))
    print("SPARSEDG_SCREENSHOT %s-%s.png" % (prefix, name), flush=True)


def step():
    win, area = window_area()
    phase = state["phase"]
    if phase == "start":
        bpy.ops.preferences.addon_enable(module="sparsedg_blender")
        bpy.context.preferences.view.show_splash = False
        space = area.spaces.active
        space.show_region_ui = True
        space.overlay.show_floor = True
        space.shading.type = "SOLID"
        space.shading.color_type = "SINGLE"
        space.shading.single_color = (0.8, 0.62, 0.5)
        space.shading.show_cavity = True
        source = bpy.context.view_layer.objects.active
        region = next(r for r in area.regions if r.type == "WINDOW")
        with bpy.context.temp_override(window=win, area=area, region=region):
            if view == "front":
                bpy.ops.view3d.view_axis(type="FRONT")
            bpy.ops.view3d.view_selected()
            bpy.ops.sparsedg.decompose("INVOKE_DEFAULT", components=K)
        state.update(phase="running", source=source)
        return 0.05
    if phase == "running":
        source = state["source"]
        if source.sparsedg.pose is None:
            import sparsedg_blender

            job = sparsedg_blender.decompose_operator.running_job()
            if state["shots"] == 1:  # one redraw of the status bar later
                shot("running")
                state["shots"] = 2
            if state["shots"] == 0 and job is not None and job.stage == "iteration" and job.step >= shot_iteration:
                state["shots"] = 1
                return 0.4
            if time.monotonic() - state["t"] > 600:
                print("SPARSEDG_SCREENSHOT timed out", flush=True)
                bpy.ops.wm.quit_blender()
            return 0.05
        pose = source.sparsedg.pose
        import numpy as np
        import sparsedg_blender

        chosen = weights
        if chosen is None:  # the components that move the mesh most
            result = sparsedg_blender.live_pose.result_of(pose)
            rest = result.reconstruct()
            moves = [np.abs(result.reconstruct({k: 1.0}) - rest).max() for k in range(result.K)]
            chosen = {int(k): 1.0 for k in np.argsort(moves)[::-1][:int(args[2][5:])]}
        print("SPARSEDG_SCREENSHOT weights", chosen, flush=True)
        sparsedg_blender.set_weights(pose, chosen)
        # The sidebar's SparseDG tab: Ctrl+wheel over the tabs cycles them (Item, Tool, View,
        # SparseDG). The pointer is moved there first and the wheel turned at the next step: sent
        # at once, the wheel events came before the pointer was over the tabs and were lost.
        ui = next(r for r in area.regions if r.type == "UI")
        state["tabs"] = ui.x + ui.width - 8, ui.y + ui.height - 60
        print("SPARSEDG_SCREENSHOT ui region", ui.x, ui.y, ui.width, ui.height, flush=True)
        win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=state["tabs"][0], y=state["tabs"][1])
        state["phase"] = "tab"
        return 0.5
    if phase == "tab":
        x, y = state["tabs"]
        for _ in range(3):
            win.event_simulate(type="WHEELDOWNMOUSE", value="PRESS", x=x, y=y, ctrl=True)
        region = next(r for r in area.regions if r.type == "WINDOW")
        with bpy.context.temp_override(window=win, area=area, region=region):
            bpy.ops.view3d.view_selected()
        state["phase"] = "posed"
        return 1.0
    if phase == "posed":
        shot("posed")
        bpy.ops.wm.quit_blender()
    return None


bpy.app.timers.register(step, first_interval=1.0)
