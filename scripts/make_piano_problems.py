#!/usr/bin/env python3
"""Writes Porter's own piano-movers' problems into data/problems/: a grand piano outline, nothing carrying it,
through the doors of an apartment of primitives (30k+ triangles), in centimetres ("unit": "cm").
Run from the repository root: python3 scripts/make_piano_problems.py"""
import json, math, os

def box(name, cx, cy, cz, hx, hy, hz):
    return {"name": name, "shapes": [{"type": "box", "half_extents": [hx, hy, hz], "xyz": [cx, cy, cz]}]}

def wall_x(name, y, x0, x1, doors, height=260, thick=12):
    """A wall along x at y from x0 to x1, with door gaps [(centre, width)]."""
    items, x = [], x0
    for i, (c, w) in enumerate(sorted(doors) + [(x1 + 1e9, 0)]):
        a, b = x, min(c - w / 2, x1)
        if b - a > 1:
            items.append(box(f"{name}_{i}", (a + b) / 2, y, height / 2, (b - a) / 2, thick / 2, height / 2))
        x = c + w / 2
    return items

def wall_y(name, x, y0, y1, doors, height=260, thick=12):
    items = wall_x(name, 0, y0, y1, doors, height, thick)
    for it in items:  # swap axes
        s = it["shapes"][0]
        s["xyz"] = [x, s["xyz"][0], s["xyz"][2]]
        s["half_extents"] = [s["half_extents"][1], s["half_extents"][0], s["half_extents"][2]]
    return items

def furniture(rooms):
    """Round furniture of fine tessellation: tables on turned legs, lamps, plants, rugs' rolls."""
    items = []
    for k, (x0, y0, x1, y1) in enumerate(rooms):
        # A round table against the room's north wall, on four legs.
        tx, ty = x0 + 90, y1 - 80
        items.append({"name": f"room{k}/table", "xyz": [tx, ty, 0], "shapes": [
            {"type": "cylinder", "radius": 55, "length": 4, "xyz": [0, 0, 74], "segments": 96}] + [
            {"type": "cylinder", "radius": 3, "length": 72, "xyz": [dx, dy, 36], "segments": 32}
            for dx, dy in ((35, 0), (-35, 0), (0, 35), (0, -35))]})
        # A floor lamp and a plant in the corners, finely round.
        items.append({"name": f"room{k}/lamp", "xyz": [x1 - 40, y1 - 40, 0], "shapes": [
            {"type": "cylinder", "radius": 2, "length": 160, "xyz": [0, 0, 80], "segments": 32},
            {"type": "sphere", "radius": 22, "xyz": [0, 0, 170], "segments": 64, "rings": 32}]})
        items.append({"name": f"room{k}/plant", "xyz": [x0 + 40, y0 + 40, 0], "shapes": [
            {"type": "cylinder", "radius": 18, "length": 40, "xyz": [0, 0, 20], "segments": 64},
            {"type": "sphere", "radius": 30, "xyz": [0, 0, 75], "segments": 64, "rings": 32},
            {"type": "torus", "radius": 18, "minor_radius": 3, "xyz": [0, 0, 40], "segments": 64, "minor_segments": 16}]})
    return items

def piano():
    """A grand piano's outline (cm): the case as an extrusion of its curved plan, on three legs."""
    outline = [[-75, -95], [75, -95], [75, 20]]
    for i in range(1, 12):  # the bent side
        t = i / 12
        outline.append([75 - 70 * t, 20 + 75 * math.sin(t * math.pi / 2)])
    outline += [[-20, 95], [-75, 60]]
    return [{"type": "extrusion", "outline": outline, "length": 35, "xyz": [0, 0, 82]},
            {"type": "box", "half_extents": [75, 18, 8], "xyz": [0, -110, 72]},  # the keyboard
            {"type": "cylinder", "radius": 5, "length": 62, "xyz": [-65, -85, 31], "segments": 24},
            {"type": "cylinder", "radius": 5, "length": 62, "xyz": [65, -85, 31], "segments": 24},
            {"type": "cylinder", "radius": 5, "length": 62, "xyz": [-10, 80, 31], "segments": 24}]

def apartment(name, door, turn):
    # Three rooms of 500 x 500 cm in a row along x, doors in the cross walls; with `turn`, a fourth room north of
    # the third, through a door in its north wall.
    rooms = [(0, 0, 500, 500), (500, 0, 1000, 500), (1000, 0, 1500, 500)]
    env = [{"name": "floor", "shapes": [{"type": "box", "half_extents": [800, 600, 5],
                                          "xyz": [750, 500 if turn else 250, -6]}]}]
    env += wall_x("wall_south", 0, 0, 1500, [])
    env += wall_y("wall_west", 0, 0, 500, [])
    env += wall_y("wall_a", 500, 0, 500, [(160, door)])
    env += wall_y("wall_b", 1000, 0, 500, [(340, door)])
    if turn:
        env += wall_x("wall_north", 500, 0, 1500, [(1250, door)])
        rooms.append((1000, 500, 1500, 1000))
        env += wall_y("wall_east", 1500, 0, 1000, [])
        env += wall_y("wall_c", 1000, 500, 1000, [])
        env += wall_x("wall_far", 1000, 1000, 1500, [])
        goal = {"xyz": [1250, 780, 0], "yaw": math.pi / 2}
    else:
        env += wall_x("wall_north", 500, 0, 1500, [])
        env += wall_y("wall_east", 1500, 0, 500, [])
        goal = {"xyz": [1250, 250, 0], "yaw": 0}
    env += furniture(rooms)
    return {"format": "porter-scene", "version": 1, "name": name, "unit": "cm",
            "description": f"A piano-movers' problem of Porter's own: a grand piano outline (150 x 205 cm), nothing "
                           f"carrying it, through {door:.0f} cm doors of an apartment of round furniture, in "
                           f"centimetres.",
            "parameters": {"seed": 1, "collision_step": 2, "v_max": 50, "a_max": 30},
            "bounds": {"min": [0, 0, 0], "max": [1500, 1000 if turn else 500, 10]},
            "characters": [],
            "object": {"name": "piano", "constraints": {"keep_horizontal": True}, "grasps": [], "shapes": piano()},
            "start": {"object": {"xyz": [200, 250, 0], "yaw": 0}, "characters": {}},
            "goal": {"object": goal, "characters": {}},
            "environment": env}

os.makedirs("data/problems", exist_ok=True)
for name, door, turn in (("piano_apartment", 180, False), ("piano_apartment_turn", 175, True)):
    with open(f"data/problems/{name}.json", "w") as f:
        json.dump(apartment(name, door, turn), f, indent=1)
        f.write("\n")
print("wrote data/problems/piano_apartment.json, piano_apartment_turn.json")
