#!/usr/bin/env python3
"""Writes data/characters/mannequin.json and mobile_manipulator.json.

The mannequin (§4.1 of the paper): 20 rigid bodies, 19 joints (18 plus the free-flying root), 53 DOFs, five
chains meeting at the pelvis. Segment lengths are the stature fractions of Drillis & Contini as tabulated by
Winter (Biomechanics and Motor Control of Human Movement) for a 1.75 m adult; the loader rescales by height.

Conventions: every body frame at rest is the joint frame of its parent joint. Limbs have their joint frame x
axis along the limb (pointing away from the parent) and z lateral (outward), so that the Euler singularity of
a spherical joint (middle angle = ±90°) is a limb straight out sideways, a pose the limits keep away from.
Spine and head frames are aligned with the body (x forward, y left, z up).

The mobile manipulator: a planar base carrying a UR5 (link offsets from the UR5 URDF in shared/data/robots).
"""
import json
import math
import os

H = 1.75
D = math.radians


def origin(xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return {"xyz": [round(v, 6) for v in xyz], "rpy": [round(v, 9) for v in rpy]}


def capsule_along_x(r, length, start=0.0):
    # Capsule shapes lie along their local Z; turn them onto the limb's x axis.
    return {"type": "capsule", "radius": r, "length": length, **origin((start + length / 2, 0, 0), (0, math.pi / 2, 0))}


def capsule(r, length, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return {"type": "capsule", "radius": r, "length": length, **origin(xyz, rpy)}


def box(he, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return {"type": "box", "half_extents": list(he), **origin(xyz, rpy)}


def sphere(r, xyz=(0, 0, 0)):
    return {"type": "sphere", "radius": r, **origin(xyz)}


def limb_frame_rpy(side):
    """rpy of a limb joint frame whose x points down and z outward (side +1 left, -1 right)."""
    # Columns x = (0,0,-1), z = (0, side, 0), y = z × x.
    # Solve R = Rz(yaw) Ry(pitch) Rx(roll) for these columns.
    x = (0.0, 0.0, -1.0)
    z = (0.0, float(side), 0.0)
    y = (z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0])
    R = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    pitch = math.asin(max(-1, min(1, -R[2][0])))
    if abs(math.cos(pitch)) > 1e-9:
        roll = math.atan2(R[2][1], R[2][2])
        yaw = math.atan2(R[1][0], R[0][0])
    else:
        roll = 0.0
        yaw = math.atan2(-R[0][1], R[1][1])
    return (roll, pitch, yaw)


def mannequin():
    # Stature fractions (Winter, after Drillis & Contini).
    upper_arm, forearm, hand = 0.186 * H, 0.146 * H, 0.108 * H
    thigh, shank, ankle_h = 0.245 * H, 0.246 * H, 0.039 * H
    hip_z = ankle_h + shank + thigh  # 0.927 m
    pelvis_z = hip_z + 0.07
    hip_half = 0.191 * H / 2         # hip breadth 0.191 H, across the thighs' outer surfaces
    thigh_r = 0.07
    hip_y = hip_half - thigh_r       # hip joint centre: the thigh's outer surface at the hip breadth
    shoulder_z = 0.818 * H
    shoulder_y = 0.2 * H / 2         # between shoulder joint centres

    joints = []

    def j(name, type_, parent, body, org, group, lower=None, upper=None, axis=None, collision=(), rest=None):
        d = {"name": name, "type": type_, "parent": parent, "body": body, "origin": org, "group": group,
             "collision": list(collision)}
        if axis is not None:
            d["axis"] = axis
        if lower is not None:
            d["lower"] = [round(v, 6) for v in lower]
            d["upper"] = [round(v, 6) for v in upper]
        joints.append(d)

    j("root", "freeflyer", None, "pelvis", origin(), "locomotion", [-1000, -1000, -10], [1000, 1000, 10],
      collision=[capsule(0.11, 2 * (hip_half - 0.11), (0, 0, -0.03), (math.pi / 2, 0, 0))])
    # Spine and head (adaptability).
    lumbar_z, abdomen_z, thorax_z, neck_z, head_z = 0.08, 0.09, 0.11, 0.25, 0.07
    j("lumbar", "spherical", "pelvis", "lumbar", origin((0, 0, lumbar_z)), "adaptability",
      [D(-15), D(-15), D(-20)], [D(15), D(35), D(20)], collision=[capsule(0.11, 0.06, (0, 0, 0.045), (math.pi / 2, 0, 0))])
    j("abdomen", "revolute", "lumbar", "abdomen", origin((0, 0, abdomen_z)), "adaptability",
      [D(-10)], [D(30)], axis=[0, 1, 0], collision=[capsule(0.115, 0.08, (0, 0, 0.055), (math.pi / 2, 0, 0))])
    j("thorax", "spherical", "abdomen", "thorax", origin((0, 0, thorax_z)), "adaptability",
      [D(-10), D(-10), D(-20)], [D(10), D(25), D(20)], collision=[box((0.1, 0.15, 0.13), (0, 0, 0.13))])
    j("neck", "spherical", "thorax", "neck", origin((0, 0, neck_z)), "adaptability",
      [D(-25), D(-30), D(-50)], [D(25), D(40), D(50)], collision=[capsule(0.05, 0.05, (0, 0, 0.04))])
    head_r = 0.1
    j("head", "spherical", "neck", "head", origin((0, 0, head_z)), "adaptability",
      [D(-20), D(-25), D(-30)], [D(20), D(30), D(30)], collision=[sphere(head_r, (0.01, 0, 0.055))])

    shoulder_from_thorax_z = shoulder_z - (pelvis_z + lumbar_z + abdomen_z + thorax_z)
    arms = []
    for side, p in ((1, "l"), (-1, "r")):
        s = float(side)
        # Clavicle: from the sternum to the shoulder (grasp group; IK holds it at rest).
        j(f"{p}_clavicle", "spherical", "thorax", f"{p}_clavicle", origin((0, s * 0.03, shoulder_from_thorax_z + 0.03)),
          "grasp", [D(-10), D(-10), D(-15)], [D(10), D(10), D(15)],
          collision=[capsule(0.035, shoulder_y - 0.07, (0, s * (shoulder_y - 0.03) / 2, -0.015), (math.pi / 2, 0, 0))])
        # Shoulder: angles (twist about the arm, ab/adduction, flexion/extension); positive flexion forward on
        # the right arm, backward on the left (mirrored frames), hence mirrored limits.
        flex_lo, flex_hi = (D(-150), D(45)) if side > 0 else (D(-45), D(150))
        twist_lo, twist_hi = (D(-80), D(90)) if side > 0 else (D(-90), D(80))
        j(f"{p}_shoulder", "spherical", f"{p}_clavicle", f"{p}_upperarm",
          origin((0, s * (shoulder_y - 0.03), -0.03), limb_frame_rpy(side)), "grasp",
          [twist_lo, D(-80), flex_lo], [twist_hi, D(40), flex_hi], collision=[capsule_along_x(0.05, upper_arm - 0.1, 0.05)])
        # The forearm's capsule ends wrist_gap short of the wrist centre. That centre sits the hand's half-thickness
        # (1.5 cm) off a held surface, less than the capsule's radius: a capsule reaching it stands 2.5 cm into
        # whatever the palm holds. The last few centimetres, where a real forearm narrows to the wrist, are the
        # hand's; stage I's grasp filter keeps a capsule of its own over them off the environment.
        forearm_r, wrist_gap = 0.04, 0.05
        j(f"{p}_elbow", "revolute", f"{p}_upperarm", f"{p}_forearm", origin((upper_arm, 0, 0)), "grasp",
          [0.0], [D(145)], axis=[0, 0, -s],
          collision=[capsule_along_x(forearm_r, forearm - 2 * forearm_r - wrist_gap, forearm_r)])
        pron_lo, pron_hi = D(-85), D(85)
        j(f"{p}_wrist", "spherical", f"{p}_forearm", f"{p}_hand", origin((forearm, 0, 0)), "grasp",
          [pron_lo, D(-70), D(-30) if side > 0 else D(-40)], [pron_hi, D(70), D(40) if side > 0 else D(30)],
          collision=[box((hand / 2 - 0.005, 0.04, 0.015), (hand / 2, 0, 0))])
        arms.append((p, side))

    for side, p in ((1, "l"), (-1, "r")):
        s = float(side)
        flex_lo, flex_hi = (D(-120), D(30)) if side > 0 else (D(-30), D(120))
        j(f"{p}_hip", "spherical", "pelvis", f"{p}_thigh", origin((0, s * hip_y, hip_z - pelvis_z), limb_frame_rpy(side)),
          "locomotion", [D(-40), D(-45), flex_lo], [D(40), D(25), flex_hi],
          collision=[capsule_along_x(thigh_r, thigh - 2 * thigh_r, thigh_r)])
        j(f"{p}_knee", "revolute", f"{p}_thigh", f"{p}_shin", origin((thigh, 0, 0)), "locomotion", [0.0], [D(140)],
          axis=[0, 0, s], collision=[capsule_along_x(0.05, shank - 0.1, 0.05)])
        # Foot frame: x down, forward is -y on the left, +y on the right.
        j(f"{p}_ankle", "spherical", f"{p}_shin", f"{p}_foot", origin((shank, 0, 0)), "locomotion",
          [D(-20), D(-25), D(-35)], [D(20), D(25), D(35)],
          collision=[box((ankle_h / 2 - 0.002, 0.13, 0.045), (ankle_h / 2, -s * 0.08, 0))])

    frames = []
    for p, side in arms:
        # Grip frame: x along the fingers, z out of the back of the hand; the palm presses along -z.
        frames.append({"name": f"{p}_grip", "body": f"{p}_hand", **origin((0.075, 0, -0.015))})
    for side, p in ((1, "l"), (-1, "r")):
        s = float(side)
        frames.append({"name": f"{p}_heel", "body": f"{p}_foot", **origin((ankle_h, s * 0.05, 0))})
        frames.append({"name": f"{p}_toe", "body": f"{p}_foot", **origin((ankle_h, -s * 0.2, 0))})
    frames.append({"name": "eyes", "body": "head", **origin((0.09, 0, 0.06))})

    reach_max = upper_arm + forearm + 0.075
    elbow_max = D(145)
    # Shortest shoulder-to-grip distance: elbow fully flexed.
    a, b = upper_arm, forearm + 0.075
    reach_min = math.sqrt(a * a + b * b - 2 * a * b * math.cos(math.pi - elbow_max))
    arm_defs = []
    for p, side in arms:
        arm_defs.append({"name": "left" if side > 0 else "right",
                         "joints": [f"{p}_shoulder", f"{p}_elbow", f"{p}_wrist"], "effector": f"{p}_grip",
                         "shoulder": [0.0, side * shoulder_y, shoulder_z],
                         "min_reach": round(reach_min * 1.15, 4), "max_reach": round(reach_max * 0.93, 4),
                         "cone_axis": [1, 0, 0], "cone_half_angle_deg": 80})

    # Rest: standing, arms relaxed a little forward, elbows slightly bent.
    rest = {"root": [0, 0, pelvis_z, 0, 0, 0, 1],
            "l_shoulder": [0, D(-8), D(-10)], "r_shoulder": [0, D(-8), D(10)],
            "l_elbow": [D(15)], "r_elbow": [D(15)]}
    return {"name": "mannequin", "kind": "mannequin", "height": H, "scalable": True,
            "doc": "Walking mannequin of §4.1: 20 bodies, 53 DOFs; see scripts/make_characters.py.",
            "joints": joints, "frames": frames, "arms": arm_defs, "rest": rest,
            # The legs swing fore and aft, the hips are narrow: a box bounds the locomotion DOFs more tightly than a
            # cylinder, which matters in doorways.
            "locomotion_bound": {"type": "box", "half_extents": [0.3, 0.2, round((pelvis_z + 0.03) / 2, 4)]}}


def mobile_manipulator():
    # UR5 link offsets (URDF of shared/data/robots/ur5).
    base_h = 0.45
    joints = []

    def j(name, type_, parent, body, org, group, lower=None, upper=None, axis=None, collision=()):
        d = {"name": name, "type": type_, "parent": parent, "body": body, "origin": org, "group": group,
             "collision": list(collision)}
        if axis is not None:
            d["axis"] = axis
        if lower is not None:
            d["lower"] = lower
            d["upper"] = upper
        joints.append(d)

    two_pi = 2 * math.pi
    j("base", "planar", None, "base", origin(), "locomotion", [-1000, -1000, -1e9], [1000, 1000, 1e9],
      collision=[box((0.32, 0.26, base_h / 2), (0, 0, base_h / 2))])
    # The arm is mounted at the front of the platform.
    j("shoulder_pan", "revolute", "base", "shoulder_link", origin((0.12, 0, base_h + 0.089159)), "grasp",
      [-two_pi], [two_pi], axis=[0, 0, 1], collision=[capsule(0.06, 0.1, (0, 0, 0))])
    j("shoulder_lift", "revolute", "shoulder_link", "upper_arm_link", origin((0, 0.13585, 0), (0, math.pi / 2, 0)),
      "grasp", [-two_pi], [two_pi], axis=[0, 1, 0], collision=[capsule(0.055, 0.3, (0, 0, 0.2125))])
    j("elbow", "revolute", "upper_arm_link", "forearm_link", origin((0, -0.1197, 0.425)), "grasp",
      [-math.pi], [math.pi], axis=[0, 1, 0], collision=[capsule(0.045, 0.28, (0, 0, 0.196))])
    j("wrist_1", "revolute", "forearm_link", "wrist_1_link", origin((0, 0, 0.39225), (0, math.pi / 2, 0)), "grasp",
      [-two_pi], [two_pi], axis=[0, 1, 0], collision=[capsule(0.04, 0.04, (0, 0.093, 0), (math.pi / 2, 0, 0))])
    j("wrist_2", "revolute", "wrist_1_link", "wrist_2_link", origin((0, 0.093, 0)), "grasp",
      [-two_pi], [two_pi], axis=[0, 0, 1], collision=[capsule(0.04, 0.03, (0, 0, 0.09465))])
    j("wrist_3", "revolute", "wrist_2_link", "wrist_3_link", origin((0, 0, 0.09465)), "grasp",
      [-two_pi], [two_pi], axis=[0, 1, 0], collision=[capsule(0.04, 0.02, (0, 0.07, 0), (math.pi / 2, 0, 0))])
    frames = [
        # UR5 tool0 (z out of the flange), and the gripper frame 5 cm further out, turned so that, as for a
        # hand's grip frame, the gripper presses along its -z.
        {"name": "tool0", "body": "wrist_3_link", **origin((0, 0.0823, 0), (-math.pi / 2, 0, 0))},
        {"name": "gripper", "body": "wrist_3_link", **origin((0, 0.1323, 0), (math.pi / 2, 0, 0))},
    ]
    shoulder = [0.12, 0.0, base_h + 0.089159]
    arm = {"name": "arm", "joints": ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"],
           "effector": "gripper", "shoulder": shoulder, "min_reach": 0.25, "max_reach": 0.8,
           "cone_axis": [1, 0, 0], "cone_half_angle_deg": 100}
    rest = {"shoulder_lift": [-math.pi / 2], "elbow": [math.pi / 2], "wrist_1": [-math.pi / 2]}
    return {"name": "mobile_manipulator", "kind": "robot", "height": 1.3, "scalable": False,
            "doc": "Planar base carrying a UR5 6R arm (9 DOFs, 7 bodies); see scripts/make_characters.py.",
            "joints": joints, "frames": frames, "arms": [arm], "rest": rest, "turning_radius": 0.4,
            "locomotion_bound": {"type": "box", "half_extents": [0.36, 0.3, round(base_h / 2 + 0.02, 4)]}}


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "characters")
    os.makedirs(out, exist_ok=True)
    for c in (mannequin(), mobile_manipulator()):
        with open(os.path.join(out, c["name"] + ".json"), "w") as f:
            json.dump(c, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
