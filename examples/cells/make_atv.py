#!/usr/bin/env python3
"""Writes atv.yaml, the project's ATV-scale example cell, and checks its counts against the paper's figures
(17 parts, 12 stations + 1 contingency cell, 24 agents = 8 humans + 15 robots + 1 mobile platform,
148 HTN nodes of which 94 atomic). Run it after editing the line below: `python3 make_atv.py > atv.yaml`.
The YAML it prints is the native cell format (docs/cell-format.md)."""
import sys

# ---- the line: stations, their agents and the parts they fit -------------------------------------------------
STATIONS = [  # id, what it does
    ("A", "frame preparation"), ("B", "engine"), ("C", "drive train"), ("D", "rear suspension"),
    ("E", "front suspension"), ("F", "steering"), ("G", "brakes"), ("H", "fuel system"),
    ("I", "wiring"), ("J", "wheels"), ("K", "handlebar, controls and seat"), ("L", "body panels and inspection"),
]
CONTINGENCY = ("X", "contingency cell: disassembly and repair")

AGENTS = [("agv", "mobile", None)]  # the mobile platform carries the chassis from station to station
HUMANS = {"A", "C", "E", "H", "I", "K", "L", "X"}
ROBOTS = {"A": 1, "B": 2, "C": 1, "D": 2, "E": 1, "F": 1, "G": 2, "H": 1, "I": 1, "J": 2, "K": 1}
for sid, _ in STATIONS + [CONTINGENCY]:
    for k in range(1, ROBOTS.get(sid, 0) + 1):
        AGENTS.append((f"arm_{sid}{k}", "robot", sid))
    if sid in HUMANS:
        AGENTS.append((f"tech_{sid}", "human", sid))

PARTS = [
    ("frame", "welded steel chassis frame"), ("engine", "single-cylinder engine with its mounts"),
    ("transmission", "CVT transmission"), ("rear_axle", "rear axle with drive sprocket"),
    ("rear_suspension", "rear shock absorbers and swing arm"), ("front_suspension", "front A-arms and shocks"),
    ("steering_column", "steering column and tie rods"), ("brake_system", "calipers, lines and master cylinder"),
    ("fuel_tank", "fuel tank with lines and vent hose"), ("wiring_harness", "main wiring harness"),
    ("wheel_fl", "front left wheel"), ("wheel_fr", "front right wheel"), ("wheel_rl", "rear left wheel"),
    ("wheel_rr", "rear right wheel"), ("handlebar", "handlebar with throttle and brake levers"),
    ("seat", "seat"), ("body_panels", "front and rear fenders and the upper cover"),
]

# ---- the HTN ----------------------------------------------------------------------------------------------------
def seq(i, *c): return {"id": i, "type": "sequential", "children": list(c)}
def par(i, *c): return {"id": i, "type": "parallel", "children": list(c)}
def ind(i, *c): return {"id": i, "type": "independent", "children": list(c)}
def task(i, agents, parts=()): return {"id": i, "type": "atomic", "agents": agents, "parts": list(parts)}
def normal(m, s): return {"dist": "normal", "mean": m, "stddev": s}
def lognormal(m, s): return {"dist": "lognormal", "mean": m, "stddev": s}
def uniform(lo, hi): return {"dist": "uniform", "low": lo, "high": hi}
def transfer(sid, seconds): return task(f"{sid}_agv_transfer", {"agv": seconds})

HTN = seq("atv_line",
    seq("station_A",
        transfer("A", 15),
        seq("A_frame_setup",
            task("A_pick_frame", {"arm_A1": 9}, ["frame"]),
            task("A_place_frame", {"arm_A1": 7}, ["frame"]),
            task("A_clamp_frame", {"arm_A1": 4, "tech_A": 6}, ["frame"])),
        par("A_frame_checks",
            task("A_inspect_welds", {"tech_A": normal(20, 3)}, ["frame"]),
            task("A_mark_datums", {"arm_A1": 6}, ["frame"]))),
    seq("station_B",
        transfer("B", 25),
        par("B_engine_prep",
            task("B_pick_engine", {"arm_B1": 8}, ["engine"]),
            task("B_pick_engine_mounts", {"arm_B2": 5}, ["engine"])),
        seq("B_engine_install",
            task("B_insert_engine", {"arm_B1": 12}, ["engine"]),
            ind("B_engine_mounts",
                task("B_fasten_mount_left", {"arm_B2": 6, "arm_B1": 7}, ["engine"]),
                task("B_fasten_mount_right", {"arm_B2": 6, "arm_B1": 7}, ["engine"]))),
        task("B_fill_engine_oil", {"arm_B2": uniform(8, 12)}, ["engine"])),
    seq("station_C",
        transfer("C", 22),
        ind("C_drive_train",
            seq("C_transmission",
                task("C_pick_transmission", {"arm_C1": 7}, ["transmission"]),
                task("C_insert_transmission", {"arm_C1": 11}, ["transmission"]),
                task("C_fasten_transmission", {"tech_C": normal(15, 2), "arm_C1": 12}, ["transmission"])),
            seq("C_rear_axle",
                task("C_pick_rear_axle", {"arm_C1": 8}, ["rear_axle"]),
                task("C_insert_rear_axle", {"arm_C1": 10}, ["rear_axle"]),
                task("C_fasten_rear_axle", {"tech_C": 14}, ["rear_axle"]))),
        task("C_connect_drive_chain", {"tech_C": lognormal(18, 4)}, ["transmission", "rear_axle"])),
    seq("station_D",
        transfer("D", 20),
        par("D_rear_shocks",
            seq("D_left_shock",
                task("D_pick_shock_left", {"arm_D1": 6}, ["rear_suspension"]),
                task("D_insert_shock_left", {"arm_D1": 9}, ["rear_suspension"]),
                task("D_fasten_shock_left", {"arm_D1": 8, "arm_D2": 8}, ["rear_suspension"])),
            seq("D_right_shock",
                task("D_pick_shock_right", {"arm_D2": 6}, ["rear_suspension"]),
                task("D_insert_shock_right", {"arm_D2": 9}, ["rear_suspension"]),
                task("D_fasten_shock_right", {"arm_D2": 8, "arm_D1": 8}, ["rear_suspension"]))),
        task("D_fasten_swing_arm", {"arm_D1": 10}, ["rear_suspension"])),
    seq("station_E",
        transfer("E", 20),
        ind("E_front_arms",
            seq("E_left_arms",
                task("E_place_arm_left", {"arm_E1": 8}, ["front_suspension"]),
                task("E_fasten_arm_left", {"tech_E": normal(12, 2)}, ["front_suspension"])),
            seq("E_right_arms",
                task("E_place_arm_right", {"arm_E1": 8}, ["front_suspension"]),
                task("E_fasten_arm_right", {"tech_E": normal(12, 2)}, ["front_suspension"]))),
        seq("E_front_shocks",
            task("E_insert_front_shocks", {"arm_E1": 10}, ["front_suspension"]),
            task("E_fasten_front_shocks", {"tech_E": 14, "arm_E1": 18}, ["front_suspension"]))),
    seq("station_F",
        transfer("F", 18),
        seq("F_steering",
            task("F_pick_steering_column", {"arm_F1": 6}, ["steering_column"]),
            task("F_insert_steering_column", {"arm_F1": 12}, ["steering_column"]),
            task("F_fasten_steering_column", {"arm_F1": 9}, ["steering_column"]),
            task("F_connect_tie_rods", {"arm_F1": 14}, ["steering_column", "front_suspension"]))),
    seq("station_G",
        transfer("G", 20),
        par("G_calipers",
            seq("G_front_brakes",
                task("G_mount_front_calipers", {"arm_G1": 10}, ["brake_system"]),
                task("G_fasten_front_calipers", {"arm_G1": 8}, ["brake_system"])),
            seq("G_rear_brakes",
                task("G_mount_rear_caliper", {"arm_G2": 9}, ["brake_system"]),
                task("G_fasten_rear_caliper", {"arm_G2": 7}, ["brake_system"]))),
        seq("G_brake_lines",
            task("G_route_brake_lines", {"arm_G1": 16, "arm_G2": 16}, ["brake_system"]),
            task("G_connect_master_cylinder", {"arm_G2": 8}, ["brake_system"]),
            task("G_bleed_brakes", {"arm_G1": uniform(15, 25)}, ["brake_system"]))),
    seq("station_H",
        transfer("H", 20),
        seq("H_fuel_tank",
            task("H_pick_fuel_tank", {"arm_H1": 7}, ["fuel_tank"]),
            task("H_place_fuel_tank", {"arm_H1": 9}, ["fuel_tank"]),
            task("H_fasten_tank_straps", {"tech_H": 12}, ["fuel_tank"])),
        ind("H_fuel_lines",
            task("H_connect_fuel_line", {"tech_H": normal(10, 2)}, ["fuel_tank", "engine"]),
            task("H_connect_vent_hose", {"tech_H": 6}, ["fuel_tank"]))),
    seq("station_I",
        transfer("I", 18),
        seq("I_harness",
            task("I_place_harness", {"arm_I1": 10, "tech_I": 14}, ["wiring_harness"]),
            task("I_route_harness", {"tech_I": lognormal(30, 6)}, ["wiring_harness"]),
            task("I_clip_harness", {"tech_I": 12, "arm_I1": 15}, ["wiring_harness"])),
        ind("I_connections",
            task("I_connect_ignition", {"tech_I": 8}, ["wiring_harness", "engine"]),
            task("I_connect_starter", {"tech_I": 8}, ["wiring_harness", "engine"]),
            task("I_connect_lights", {"tech_I": 10}, ["wiring_harness"]),
            task("I_connect_brake_switch", {"tech_I": 6}, ["wiring_harness", "brake_system"]))),
    seq("station_J",
        transfer("J", 20),
        par("J_wheels",
            ind("J_front_wheels",
                seq("J_wheel_fl",
                    task("J_place_wheel_fl", {"arm_J1": 6}, ["wheel_fl"]),
                    task("J_fasten_wheel_fl", {"arm_J1": 10}, ["wheel_fl"])),
                seq("J_wheel_fr",
                    task("J_place_wheel_fr", {"arm_J1": 6}, ["wheel_fr"]),
                    task("J_fasten_wheel_fr", {"arm_J1": 10}, ["wheel_fr"]))),
            ind("J_rear_wheels",
                seq("J_wheel_rl",
                    task("J_place_wheel_rl", {"arm_J2": 6}, ["wheel_rl"]),
                    task("J_fasten_wheel_rl", {"arm_J2": 10}, ["wheel_rl"])),
                seq("J_wheel_rr",
                    task("J_place_wheel_rr", {"arm_J2": 6}, ["wheel_rr"]),
                    task("J_fasten_wheel_rr", {"arm_J2": 10}, ["wheel_rr"])))),
        task("J_check_wheel_torque", {"arm_J1": 8, "arm_J2": 8}, ["wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"])),
    seq("station_K",
        transfer("K", 18),
        par("K_top",
            seq("K_handlebar",
                task("K_pick_handlebar", {"arm_K1": 6}, ["handlebar"]),
                task("K_mount_handlebar", {"arm_K1": 10}, ["handlebar", "steering_column"]),
                task("K_fasten_handlebar", {"tech_K": 12}, ["handlebar"])),
            seq("K_controls",
                task("K_attach_throttle_lever", {"tech_K": normal(9, 1.5)}, ["handlebar"]),
                task("K_attach_brake_levers", {"tech_K": 11}, ["handlebar", "brake_system"]))),
        seq("K_seat",
            task("K_place_seat", {"arm_K1": 8, "tech_K": 10}, ["seat"]),
            task("K_fasten_seat", {"tech_K": 7}, ["seat"]))),
    seq("station_L",
        transfer("L", 20),
        ind("L_fenders",
            seq("L_front_fender",
                task("L_place_front_fender", {"tech_L": 12}, ["body_panels"]),
                task("L_screw_front_fender", {"tech_L": 10}, ["body_panels"])),
            seq("L_rear_fender",
                task("L_place_rear_fender", {"tech_L": 12}, ["body_panels"]),
                task("L_screw_rear_fender", {"tech_L": 10}, ["body_panels"]))),
        seq("L_upper_cover",
            task("L_place_upper_cover", {"tech_L": 14}, ["body_panels"]),
            task("L_screw_upper_cover", {"tech_L": lognormal(18, 4)}, ["body_panels"])),
        par("L_finish",
            seq("L_inspection",
                task("L_inspect_fasteners", {"tech_L": normal(40, 6)}),
                task("L_test_lights", {"tech_L": 8}, ["wiring_harness"]),
                task("L_test_brakes", {"tech_L": 10}, ["brake_system"]),
                task("L_label_vin", {"tech_L": 5}, ["frame"])),
            task("L_fill_fuel", {"tech_L": uniform(20, 30)}, ["fuel_tank"]),
            task("L_agv_to_exit", {"agv": 15}))),
)

DISASSEMBLY = {
    "inverse_verbs": [("insert", "remove"), ("fasten", "unfasten"), ("screw", "unscrew"), ("place", "pick"),
                      ("mount", "dismount"), ("attach", "detach"), ("connect", "disconnect"), ("clip", "unclip"),
                      ("route", "unroute"), ("pick", "")],  # a pick is undone by the removal before it
    "agent": "tech_X",
    "duration_factor": 0.8,
    "scope": "subassembly",
    # what must come off before a part can be reached (direct covers only)
    "access": [("engine", ["body_panels", "seat", "fuel_tank", "wiring_harness"]),
               ("transmission", ["body_panels", "seat"]),
               ("rear_axle", ["wheel_rl", "wheel_rr", "rear_suspension"]),
               ("rear_suspension", ["wheel_rl", "wheel_rr"]),
               ("front_suspension", ["wheel_fl", "wheel_fr"]),
               ("steering_column", ["handlebar", "body_panels"]),
               ("brake_system", ["wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"]),
               ("fuel_tank", ["body_panels", "seat"]),
               ("wiring_harness", ["body_panels", "seat"])],
    "transfer_duration": 30,  # the agv's trip between the line and the contingency cell X
}

PAPER = {"parts": 17, "stations": 12, "contingency": 1, "agents": 24, "human": 8, "robot": 15, "mobile": 1,
         "nodes": 148, "atomic": 94}


# ---- checks -----------------------------------------------------------------------------------------------------
def walk(node):
    yield node
    for c in node.get("children", []):
        yield from walk(c)


def check():
    nodes = list(walk(HTN))
    kinds = {k: sum(1 for n in nodes if n["type"] == k) for k in ("sequential", "parallel", "independent", "atomic")}
    agents = {k: sum(1 for a in AGENTS if a[1] == k) for k in ("human", "robot", "mobile")}
    got = {"parts": len(PARTS), "stations": len(STATIONS), "contingency": 1, "agents": len(AGENTS), **agents,
           "nodes": len(nodes), "atomic": kinds["atomic"]}
    errors = [f"{k}: {got[k]} (the paper: {v})" for k, v in PAPER.items() if got[k] != v]
    ids = [n["id"] for n in nodes]
    errors += [f"duplicate node id {i}" for i in sorted({i for i in ids if ids.count(i) > 1})]
    names = {a[0]: a[2] for a in AGENTS}
    parts = {p[0] for p in PARTS}
    for part, covers in DISASSEMBLY["access"]:
        errors += [f"access: unknown part {p}" for p in [part, *covers] if p not in parts]
    for n in nodes:
        for a in n.get("agents", {}):
            if a not in names:
                errors.append(f"{n['id']}: unknown agent {a}")
            elif names[a] is not None and not n["id"].startswith(names[a] + "_"):
                errors.append(f"{n['id']}: agent {a} works at station {names[a]}")
        errors += [f"{n['id']}: unknown part {p}" for p in n.get("parts", []) if p not in parts]
    if min(kinds[k] for k in ("sequential", "parallel", "independent")) == 0:
        errors.append("every composite kind must be used")
    if errors:
        sys.exit("make_atv.py: " + "; ".join(errors))
    return kinds


# ---- YAML output (readable: one task per few lines, small maps in flow style) ----------------------------------
def scalar(x):
    return str(x)


def duration(d):
    if isinstance(d, dict):
        return "{" + ", ".join(f"{k}: {v}" for k, v in d.items()) + "}"
    return scalar(d)


def emit_node(n, indent, out, comments, item=True):
    """A node as a block map; list items start with "- ", the root (the value of 'htn') does not."""
    pad = " " * indent
    first, rest = (pad + "- ", pad + "  ") if item else (pad, pad)
    if n["id"] in comments:
        out.append(f"{pad}# {comments[n['id']]}")
    out.append(f"{first}id: {n['id']}")
    out.append(f"{rest}type: {n['type']}")
    if n["type"] == "atomic":
        out.append(f"{rest}agents: {{" + ", ".join(f"{a}: {duration(d)}" for a, d in n["agents"].items()) + "}")
        if n["parts"]:
            out.append(f"{rest}parts: [" + ", ".join(n["parts"]) + "]")
    else:
        out.append(f"{rest}children:")
        for c in n["children"]:
            emit_node(c, len(rest) + 2, out, comments)


def main():
    kinds = check()
    out = [
        "# An ATV assembly line written for mend (generated by make_atv.py; edit the script, not this file).",
        "# Sized like the paper's cell: 17 parts, 12 stations (A..L) and one contingency cell (X), 24 agents",
        "# (8 humans, 15 robots, 1 mobile platform), 148 HTN nodes of which 94 atomic tasks",
        f"# ({kinds['sequential']} sequential, {kinds['parallel']} parallel, {kinds['independent']} independent).",
        "# The mobile platform 'agv' carries the chassis from station to station; durations are seconds.",
        "mend: 1",
        "name: atv_line",
        "",
        "stations:",
    ]
    for sid, what in STATIONS:
        out.append(f"  - {{id: {sid}, contingency: false}}  # {what}")
    out.append(f"  - {{id: {CONTINGENCY[0]}, contingency: true}}   # {CONTINGENCY[1]}")
    out += ["", "agents:"]
    for name, kind, station in AGENTS:
        out.append(f"  - {{id: {name}, kind: {kind}" + (f", station: {station}" if station else "") + "}")
    out += ["", "parts:"]
    for pid, what in PARTS:
        out.append(f"  - {{id: {pid}, state: ok, description: \"{what}\"}}")
    out += ["", "htn:"]
    comments = {f"station_{sid}": f"station {sid}: {what}" for sid, what in STATIONS}
    emit_node(HTN, 2, out, comments, item=False)
    out += ["", "# How completed work is undone when a repair needs access: the contingency cell's technician",
            "# inverts the covering tasks (verb by verb) at 0.8 times their assembly time.", "disassembly:",
            "  inverse_verbs:"]
    for verb, inverse in DISASSEMBLY["inverse_verbs"]:
        out.append(f"    {verb}: " + (inverse or '""'))
    out += [f"  agent: {DISASSEMBLY['agent']}", f"  duration_factor: {DISASSEMBLY['duration_factor']}",
            f"  scope: {DISASSEMBLY['scope']}", "  # to reach a part, the parts covering it come off first", "  access:"]
    for part, covers in DISASSEMBLY["access"]:
        out.append(f"    - {{part: {part}, covered_by: [" + ", ".join(covers) + "]}")
    out.append(f"  transfer_duration: {DISASSEMBLY['transfer_duration']}  # agv trip to or from the contingency cell")
    print("\n".join(out))


if __name__ == "__main__":
    main()
