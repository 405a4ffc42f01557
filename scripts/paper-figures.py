#!/usr/bin/env python3
"""Numbers, tables and figures of docs/paper-comparison.md from dexplan-cli result files.

    scripts/paper-figures.py WORK_DIR REPO_ROOT

WORK_DIR holds the result files, logs and timings written by scripts/paper-figures.sh. The
script writes the figures into docs/images/ and replaces every block between
`<!-- generated: NAME -->` and `<!-- end: NAME -->` in docs/paper-comparison.md. Standard
library only.
"""

import json
import math
import os
import re
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

WORK = sys.argv[1]
ROOT = sys.argv[2]
IMAGES = os.path.join(ROOT, "docs", "images")
DOC = os.path.join(ROOT, "docs", "paper-comparison.md")

# ---------------------------------------------------------------------------------------------
# Reading


def load(name):
    path = os.path.join(WORK, name + ".json")
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def strip_run(result):
    """The result without its timing fields, for comparing two runs."""
    r = dict(result)
    r.pop("run", None)
    return r


def best_of_two(name):
    """(first run's result, lower planning time of the two runs, both times)."""
    a, b = load(name + ".run1"), load(name + ".run2")
    if a is None:
        return None, None, []
    times = [x["run"]["elapsed_s"] for x in (a, b) if x is not None]
    if b is not None and strip_run(a) != strip_run(b):
        raise SystemExit(f"{name}: the two runs differ beyond their timings")
    return a, min(times), times


def read_times(name):
    out = {}
    path = os.path.join(WORK, name)
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            for line in f:
                k, v = line.split()
                out[k] = float(v)
    return out


# ---------------------------------------------------------------------------------------------
# Formatting


def deg(x):
    return f"{math.degrees(x):.1f}"


def pos_str(p, planar=False, digits=None):
    vals = p[:2] if planar else p
    out = []
    for v in vals:
        v = 0.0 if abs(v) < 1e-12 else v
        out.append(f"{v:.{digits}f}" if digits is not None else f"{round(v, 6):g}")
    return "(" + ", ".join(out) + ")"


def rpy_str(rpy):
    return "(" + ", ".join(f"{round(v):d}" for v in rpy) + ")°"


def yaw_label(deg_value):
    v = round(deg_value)
    return {0: "0", 45: "π/4", 90: "π/2"}.get(v, f"{v}°")


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def grp(n):
    """An integer with its thousands apart: 1 030 301."""
    return f"{n:,}".replace(",", "\u2009")


def esc(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


# ---------------------------------------------------------------------------------------------
# PNG: the CLI writes stored (uncompressed) deflate blocks; recompress losslessly.


def recompress_png(src, dst):
    with open(src, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", src
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour = struct.unpack(">IIBB", header[:10])
    assert depth == 8 and colour == 2, "8-bit RGB expected"
    raw = zlib.decompress(idat)
    stride = width * 3
    rows, prev = [], bytes(stride)
    for y in range(height):
        start = y * (stride + 1)
        assert raw[start] == 0, "unfiltered scanlines expected"
        line = raw[start + 1:start + 1 + stride]
        # Per row, the filter with the smallest sum of absolute residuals (None, Sub or Up).
        sub = bytes((line[i] - (line[i - 3] if i >= 3 else 0)) & 0xFF for i in range(stride))
        up = bytes((line[i] - prev[i]) & 0xFF for i in range(stride))

        def cost(b):
            return sum(v if v < 128 else 256 - v for v in b)

        best = min(((cost(line), 0, line), (cost(sub), 1, sub), (cost(up), 2, up)))
        rows.append(bytes([best[1]]) + best[2])
        prev = line

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) \
        + chunk(b"IEND", b"")
    with open(dst, "wb") as f:
        f.write(out)
    return len(out)


# ---------------------------------------------------------------------------------------------
# Colours


RAMP = [(68, 1, 84), (59, 82, 139), (33, 145, 140), (94, 201, 98), (253, 231, 37)]


def ramp(t):
    t = min(max(t, 0.0), 1.0) * 4.0
    i = min(3, int(t))
    f = t - i
    c = [round(RAMP[i][k] * (1 - f) + RAMP[i + 1][k] * f) for k in range(3)]
    return "#%02x%02x%02x" % tuple(c)


PART_COLOURS = [("q", "#d62728", "w_q·P_q (joint limits)"), ("fc", "#ff7f0e", "w_fc·P_fc (grasp quality)"),
                ("tau", "#f2d21b", "w_τ·P_τ (torques)"), ("a", "#7b8cb8", "w_a·P_a (normal direction)")]


# ---------------------------------------------------------------------------------------------
# Planar hand kinematics from the URDF and the hand profile (for the drawing and the checks)


class PlanarHand:
    def __init__(self, profile_path):
        with open(profile_path, encoding="utf-8") as f:
            self.profile = json.load(f)
        urdf = ET.parse(os.path.join(os.path.dirname(profile_path), self.profile["urdf"])).getroot()
        self.joints = {}
        self.parent_joint = {}
        for j in urdf.findall("joint"):
            o = j.find("origin")
            xyz = [float(v) for v in o.get("xyz").split()]
            rpy = [float(v) for v in o.get("rpy").split()]
            axis = j.find("axis")
            sign = float(axis.get("xyz").split()[2]) if axis is not None else 0.0
            child = j.find("child").get("link")
            self.joints[j.get("name")] = (xyz[0], xyz[1], rpy[2], sign, j.find("parent").get("link"), child)
            self.parent_joint[child] = j.get("name")
        self.boxes = {}
        for link in urdf.findall("link"):
            c = link.find("collision")
            if c is not None and c.find("geometry/box") is not None:
                o = c.find("origin")
                xyz = [float(v) for v in o.get("xyz").split()]
                rpy = [float(v) for v in o.get("rpy").split()]
                size = [float(v) for v in c.find("geometry/box").get("size").split()]
                self.boxes[link.get("name")] = (xyz[0], xyz[1], rpy[2], size[0], size[1])
        self.fingers = {}
        for f in self.profile["fingers"]:
            chain, link = [], f["tip_link"]
            while link in self.parent_joint:
                jn = self.parent_joint[link]
                chain.append(jn)
                link = self.joints[jn][4]
                if link in self.profile["palm_links"]:
                    break
            self.fingers[f["name"]] = (list(reversed(chain)), f["tip_center"], f["tip_radius"])

    @staticmethod
    def mul(a, b):
        x, y, t = a
        return (x + math.cos(t) * b[0] - math.sin(t) * b[1], y + math.sin(t) * b[0] + math.cos(t) * b[1], t + b[2])

    def frames(self, finger, q):
        """[(link, frame)] along the finger and the fingertip centre, in H."""
        chain, tip, _ = self.fingers[finger]
        frame, out = (0.0, 0.0, 0.0), []
        for name, angle in zip(chain, q):
            x, y, yaw, sign, _, child = self.joints[name]
            frame = self.mul(self.mul(frame, (x, y, yaw)), (0.0, 0.0, sign * angle))
            out.append((child, frame))
        return out, self.mul(frame, (tip[0], tip[1], 0.0))[:2]

    def box(self, link, frame):
        x, y, yaw, sx, sy = self.boxes[link]
        c = self.mul(frame, (x, y, yaw))
        return [self.mul(c, (u * sx / 2, v * sy / 2, 0.0))[:2] for u, v in ((-1, -1), (1, -1), (1, 1), (-1, 1))]


def rect_corners(position, rotation, size):
    c, s = rotation[0][0], rotation[1][0]
    out = []
    for u, v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        px, py = u * size[0] / 2, v * size[1] / 2
        out.append((position[0] + c * px - s * py, position[1] + s * px + c * py))
    return out


def overlap(a, b):
    """Overlap of two convex quadrilaterals along their best separating axis (< 0: apart by that much)."""
    best = float("inf")
    for poly in (a, b):
        for i in range(4):
            p, q = poly[i], poly[(i + 1) % 4]
            ax = (-(q[1] - p[1]), q[0] - p[0])
            n = math.hypot(*ax)
            ax = (ax[0] / n, ax[1] / n)
            pa = [x * ax[0] + y * ax[1] for x, y in a]
            pb = [x * ax[0] + y * ax[1] for x, y in b]
            best = min(best, min(max(pa), max(pb)) - max(min(pa), min(pb)))
    return best


def task_force(name):
    """The external force (x, y) of a planar sample task, weight included."""
    with open(os.path.join(ROOT, "samples", "tasks", name + ".json"), encoding="utf-8") as f:
        task = json.load(f)
    load_ = task["load"]
    m = task["object"]["mass"] if load_["weight"] else 0.0
    return [load_["force"][0], load_["force"][1] - m * load_["gravity"]]


def check_planar(result, hand, size, fext):
    """Independent checks of every valid candidate with via points: link boxes and palm against the
    rectangle, the fingertip centre at p − r·n, force and torque balance against fext, torque ratios."""
    fingers = result["parameters"]["fingers"]
    worst_gap, worst_tip, worst_force, worst_ratio, n = float("-inf"), 0.0, 0.0, 0.0, 0
    for c in result["candidates"]:
        if not c["valid"]:
            continue
        for via in c["via"]:
            R, p = via["rotation"], via["position"]
            rect = rect_corners(p, R, size)
            worst_gap = max(worst_gap, overlap(hand.box(hand.profile["palm_links"][0], (0.0, 0.0, 0.0)), rect))
            force = [0.0, 0.0]
            torque = 0.0
            for fi, fv in enumerate(via["fingers"]):
                frames, tip = hand.frames(fingers[fi], fv["q"])
                for link, frame in frames:
                    if link in hand.boxes:
                        worst_gap = max(worst_gap, overlap(hand.box(link, frame), rect))
                        n += 1
                cn = c["contacts"][fi]
                px = p[0] + R[0][0] * cn["point"][0] + R[0][1] * cn["point"][1]
                py = p[1] + R[1][0] * cn["point"][0] + R[1][1] * cn["point"][1]
                nx = R[0][0] * cn["normal"][0] + R[0][1] * cn["normal"][1]
                ny = R[1][0] * cn["normal"][0] + R[1][1] * cn["normal"][1]
                r = hand.fingers[fingers[fi]][2]
                worst_tip = max(worst_tip, math.hypot(tip[0] - (px - r * nx), tip[1] - (py - r * ny)))
                force[0] += fv["force"][0]
                force[1] += fv["force"][1]
                torque += (px - p[0]) * fv["force"][1] - (py - p[1]) * fv["force"][0]
                worst_ratio = max(worst_ratio, max(abs(t) for t in fv["tau"]))  # effort 1 N·m
            worst_force = max(worst_force, abs(force[0] + fext[0]), abs(force[1] + fext[1]), abs(torque))
    return {"links": n, "gap": worst_gap, "tip": worst_tip, "balance": worst_force, "ratio": worst_ratio}


def check_parts(result):
    """Every part of every valid candidate within [0, n_t], P their sum, fc = n_t (max Q − Q)/max Q."""
    nt, mq, bad = result["parameters"]["via_points"], result["max_quality"], 0
    for c in result["candidates"]:
        if not c["valid"]:
            continue
        parts = c["parts"]
        if any(not (-1e-12 <= v <= nt + 1e-9) for v in parts.values()):
            bad += 1
        if abs(sum(parts.values()) - c["p"]) > 1e-9 or abs(parts["fc"] - nt * (mq - c["quality"]) / mq) > 1e-9:
            bad += 1
        for via in c.get("via", []):
            if any(not (-1e-12 <= v <= 1 + 1e-9) for v in via["parts"].values()):
                bad += 1
    return bad


# ---------------------------------------------------------------------------------------------
# Sets of Fig. 5


ORDER = {"X": 0, "X_reach": 1, "X_feas": 2, "X_final": 3}


def set_counts(result):
    sp = result["start_poses"]
    return [sum(1 for s in sp if ORDER[s["set"]] >= k) for k in range(4)]


def valid_by_pose(result, pose_index):
    cs = [c for c in result["candidates"] if c["start_pose"] == pose_index and c["valid"]]
    return sorted(cs, key=lambda c: c["p"])


def reason_text(c):
    detail = c["detail"]
    detail = re.sub(r" collides with the object$", "", detail)
    return f"{c['rejection']} at via {c['rejected_at_via']} ({detail})" if detail else \
        f"{c['rejection']} at via {c['rejected_at_via']}"


# ---------------------------------------------------------------------------------------------
# Problem 1

PAPER_TABLE2 = [  # r, start pose, best by [16], best by the paper's method
    ("1,2,3", "(0, 0.5, ·)", "A", "—"),
    ("4", "(0, 1, 0)", "A–C", "C"),
    ("5", "(0, 1, π/4)", "A–D", "B"),
    ("6", "(0, 1, π/2)", "—", "G (text: C)"),
    ("7", "(0, 1.5, 0)", "A–E", "C"),
    ("8", "(0, 1.5, π/4)", "—", "B"),
    ("9", "(0, 1.5, π/2)", "—", "G"),
]
PAPER_P4 = {"C": 2.941, "D": 3.259, "B": 3.441, "E": 3.883, "A": 4.334}


def p1_blocks(r, friction, lam2):
    blocks = {}
    sp = r["start_poses"]
    # Table II, side by side.
    rows = []
    for k, (rr, pose, b16, bpaper) in enumerate(PAPER_TABLE2):
        idx = [0, 1, 2] if k == 0 else [k + 2]
        ours, ranking, rejected = [], [], []
        for i in idx:
            s = sp[i]
            v = valid_by_pose(r, i)
            label = f"(0, {s['position'][1]:g}, {yaw_label(s['rpy_deg'][2])})"
            if len(idx) > 1:
                ours.append(f"{label}: —" if not v else f"{label}: {v[0]['name']}")
            else:
                ours.append("—" if not v else f"**{v[0]['name']}** ({v[0]['p']:.3f})")
            if len(idx) == 1:
                ranking.append(" < ".join(f"{c['name']} {c['p']:.3f}" for c in v) or "none")
            rej = [c for c in r["candidates"] if c["start_pose"] == i and not c["valid"]]
            groups = {}
            for c in sorted(rej, key=lambda c: c["name"]):
                groups.setdefault(reason_text(c), []).append(c["name"])
            txt = "; ".join(f"{''.join(n)}: {why}" for why, n in groups.items())
            rejected.append((f"{label}: " if len(idx) > 1 else "") + (txt or "none"))
        rows.append([rr, pose, b16, bpaper, "<br>".join(ours) if len(idx) > 1 else ours[0],
                     "—" if len(idx) > 1 else ranking[0], "<br>".join(rejected)])
    blocks["p1-table2"] = table(
        ["r", "start pose (x, y, θ)", "best by [16]", "best, paper", "best, Dexplan (P)", "Dexplan's valid grasps, ranked by P",
         "Dexplan's rejected grasps: first reason at via point (link)"], rows)

    # The pose (0, 1, 0) in detail.
    i4 = 3
    ranked = valid_by_pose(r, i4)
    rank_of = {c["name"]: k + 1 for k, c in enumerate(ranked)}
    paper_rank = {n: k + 1 for k, n in enumerate(sorted(PAPER_P4, key=PAPER_P4.get))}
    rows = []
    for c in sorted([c for c in r["candidates"] if c["start_pose"] == i4], key=lambda c: c["name"]):
        pr = c["parts"]
        paper = f"{PAPER_P4[c['name']]:.3f} ({paper_rank[c['name']]})" if c["name"] in PAPER_P4 else "collides"
        if c["valid"]:
            rows.append([c["name"], paper, f"**{c['p']:.3f}** ({rank_of[c['name']]})", f"{c['quality']:.4f}",
                         f"{pr['q']:.4f}", f"{pr['a']:.1e}", f"{pr['fc']:.3f}", f"{pr['tau']:.3f}", "valid"])
        else:
            rows.append([c["name"], paper, "—", f"{c['quality']:.4f}", "", "", "", "", reason_text(c)])
    blocks["p1-pose4"] = table(["grasp", "paper P (rank)", "Dexplan P (rank)", "Q_g", "Σ w_q·P_q", "Σ w_a·P_a",
                                "Σ w_fc·P_fc", "Σ w_τ·P_τ", "status"], rows)

    # Findings in numbers.
    mq = r["max_quality"]
    nt = r["parameters"]["via_points"]
    all_q = max(c["quality"] for c in r["candidates"])
    best_all = max(r["candidates"], key=lambda c: c["quality"])
    # Ranking at (0, 1, 0) with max Q over every evaluated grasp instead of the valid ones.
    alt = sorted(ranked, key=lambda c: c["p"] - c["parts"]["fc"] + nt * (all_q - c["quality"]) / all_q)
    alt_txt = " < ".join(f"{c['name']} {c['p'] - c['parts']['fc'] + nt * (all_q - c['quality']) / all_q:.3f}" for c in alt)
    tau = [c["parts"]["tau"] for c in ranked]
    qs = {c["name"]: c["quality"] for c in ranked}
    counts = set_counts(r)
    lines = [
        f"- Start poses with a valid grasp: **{counts[3]} of {len(sp)}**; the three at y = 0.5 have none "
        f"(the paper: none either).",
        f"- At (0, 1, 0): valid {', '.join(c['name'] for c in ranked)}; "
        f"{', '.join(c['name'] for c in r['candidates'] if c['start_pose'] == i4 and not c['valid'])} collide "
        f"(the paper: F, G and H collide). Our order {' < '.join(c['name'] for c in ranked)}, "
        f"P from {ranked[0]['p']:.3f} to {ranked[-1]['p']:.3f}; the paper's order C < D < B < E < A, P from 2.941 to 4.334.",
        f"- The torque part Σ w_τ·P_τ is almost the same for every valid grasp at (0, 1, 0): "
        f"{min(tau):.3f} to {max(tau):.3f} (the paper's Fig. 8: \"almost the same for all grasp candidates\").",
        f"- max Q = {mq:.4f} (grasp {max(ranked, key=lambda c: c['quality'])['name']}), Q_B = Q_C = {qs.get('B', 0):.4f}, "
        f"Q_D = Q_E = {qs.get('D', 0):.4f}: the skewed grasps D and E pay {nt} · (max Q − Q)/max Q = "
        f"{nt * (mq - qs.get('D', 0)) / mq:.2f} for their quality alone, which puts them last.",
        f"- With γ = π every reachable contact is feasible, so Σ w_a·P_a is below "
        f"{max(c['parts']['a'] for c in r['candidates'] if c['valid']):.0e} everywhere; with λ_q = 10 the joint part "
        f"Σ w_q·P_q stays below {max(c['parts']['q'] for c in r['candidates'] if c['valid']):.3f}.",
        f"- ρ = {r['parameters']['torque_scale']:.4f} (the largest CM-to-shell distance), μ = {r['parameters']['mu']:g}, "
        f"n_t = {nt} via points, {r['parameters']['force_model']} forces.",
    ]
    blocks["p1-findings"] = "\n".join(lines)

    # Variants: the same poses under other decisions.
    def order(res, i, key=None):
        v = valid_by_pose(res, i)
        if key:
            v = sorted(v, key=key)
            return " < ".join(f"{c['name']} {key(c):.2f}" for c in v) or "none"
        return " < ".join(f"{c['name']} {c['p']:.2f}" for c in v) or "none"

    rows = []
    for i in range(3, 9):
        s = sp[i]
        label = f"(0, {s['position'][1]:g}, {yaw_label(s['rpy_deg'][2])})"
        rows.append([label, order(r, i),
                     order(r, i, key=lambda c: c["p"] - c["parts"]["fc"] + nt * (all_q - c["quality"]) / all_q),
                     order(lam2, i) if lam2 else "not run", order(friction, i) if friction else "not run"])
    blocks["p1-variants"] = table(
        ["start pose", "as run (min-norm, λ = 10, max Q over valid)", f"max Q over all 8 grasps ({all_q:.4f}, {best_all['name']})",
         "λ_q = λ_a = 2", "friction force model"], rows)
    fr_rej = []
    if friction:
        for c in friction["candidates"]:
            if c["start_pose"] == i4 and not c["valid"] and c["rejection"] == "torque-limit":
                fr_rej.append(f"{c['name']} ({c['detail']})")
    blocks["p1-variant-notes"] = (
        f"- With max Q over every evaluated grasp, the invalid F (Q = {best_all['quality']:.4f}) would set the scale and "
        f"A's quality part would rise from 0 to {nt * (all_q - qs.get('A', 0)) / all_q:.2f}: {alt_txt} at (0, 1, 0). "
        f"The order does not change; the magnitudes move toward each other.\n"
        + (f"- The friction model keeps every force inside its cone; the fingers must then squeeze, and at (0, 1, 0) "
           f"{', '.join(fr_rej) if fr_rej else 'no grasp'} exceed the torque limit.\n" if friction else ""))
    return blocks


def p1_chart(r, path):
    """Stacked bars of the penalty parts per valid (start pose, grasp), with the paper's totals at (0, 1, 0)."""
    sp = r["start_poses"]
    groups = []
    for i in range(len(sp)):
        v = sorted(valid_by_pose(r, i), key=lambda c: c["name"])
        if v:
            s = sp[i]
            groups.append((f"(0, {s['position'][1]:g}, {yaw_label(s['rpy_deg'][2])})", v,
                           [c["name"] for c in r["candidates"] if c["start_pose"] == i and not c["valid"]]))
    paper = sorted(PAPER_P4.items())
    ymax = max(max(c["p"] for _, v, _ in groups for c in v), max(PAPER_P4.values()))
    ymax = math.ceil(ymax)
    bar, gap, left, top, plot_h, min_group = 22, 18, 50, 40, 260, 96

    def group_width(n):
        return max(n * (bar + 4) - 4, min_group)

    width = left + sum(group_width(len(v)) for _, v, _ in groups) + group_width(len(paper)) \
        + (len(groups) + 2) * gap + 10
    height = top + plot_h + 110
    sy = plot_h / ymax
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="DejaVu Sans, sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left}" y="18" font-size="13">Penalty parts over the motion, Problem 1 (P = sum; lower is better)</text>']
    for k in range(ymax + 1):
        y = top + plot_h - k * sy
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{width - 10}" y2="{y:.1f}" stroke="#e0e0e0"/>')
        out.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end">{k}</text>')
    x = left + gap
    for label, v, invalid in groups:
        x0 = x
        end = x + group_width(len(v))
        x += (group_width(len(v)) - (len(v) * (bar + 4) - 4)) / 2
        for c in v:
            y = top + plot_h
            for key, colour, _ in PART_COLOURS:
                h = c["parts"][key] * sy
                if h > 0.05:
                    out.append(f'<rect x="{x}" y="{y - h:.2f}" width="{bar}" height="{h:.2f}" fill="{colour}"/>')
                y -= h
            out.append(f'<text x="{x + bar / 2}" y="{y - 4:.1f}" text-anchor="middle" font-size="8">{c["p"]:.2f}</text>')
            out.append(f'<text x="{x + bar / 2}" y="{top + plot_h + 13}" text-anchor="middle">{esc(c["name"])}</text>')
            x += bar + 4
        mid = (x0 + end) / 2
        out.append(f'<text x="{mid}" y="{top + plot_h + 28}" text-anchor="middle">{esc(label)}</text>')
        if invalid:
            out.append(f'<text x="{mid}" y="{top + plot_h + 41}" text-anchor="middle" fill="#666" font-size="9">'
                       f'{esc("".join(invalid))} invalid</text>')
        x = end + gap
    x += gap
    x0 = x
    for name, p in paper:
        h = p * sy
        out.append(f'<rect x="{x}" y="{top + plot_h - h:.2f}" width="{bar}" height="{h:.2f}" fill="#9e9e9e"/>')
        out.append(f'<text x="{x + bar / 2}" y="{top + plot_h - h - 4:.1f}" text-anchor="middle" font-size="8">{p:.2f}</text>')
        out.append(f'<text x="{x + bar / 2}" y="{top + plot_h + 13}" text-anchor="middle">{name}</text>')
        x += bar + 4
    mid = (x0 + x - 4) / 2
    out.append(f'<text x="{mid}" y="{top + plot_h + 28}" text-anchor="middle">paper, (0, 1, 0)</text>')
    out.append(f'<text x="{mid}" y="{top + plot_h + 41}" text-anchor="middle" fill="#666" font-size="9">its own A–E, totals only</text>')
    out.append(f'<line x1="{left}" y1="{top + plot_h}" x2="{width - 10}" y2="{top + plot_h}" stroke="black"/>')
    ly = top + plot_h + 62
    lx = left
    for _, colour, text in PART_COLOURS:
        out.append(f'<rect x="{lx}" y="{ly - 9}" width="10" height="10" fill="{colour}"/>')
        out.append(f'<text x="{lx + 14}" y="{ly}">{esc(text)}</text>')
        lx += 14 + 7 * len(text) + 16
    out.append(f'<rect x="{left}" y="{ly + 9}" width="10" height="10" fill="#9e9e9e"/>')
    out.append(f'<text x="{left + 14}" y="{ly + 18}">the paper\'s P (Sec. IV-B); its parts are only in its Fig. 8, not in the text</text>')
    out.append("</svg>")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


# ---------------------------------------------------------------------------------------------
# Problem 2


def p2_blocks(r, points):
    sp = r["start_poses"]
    counts = set_counts(r)
    valid = [s for s in sp if s["set"] == "X_final"]
    by_pos = {}
    for s in valid:
        by_pos.setdefault(tuple(round(v, 6) for v in s["position"]), []).append(s)
    positions = sorted({tuple(round(v, 6) for v in s["position"]) for s in sp})
    n_orient = len(sp) // len(positions)
    best = sp[r["best_pose"]]
    reasons = r["counts"]["by_reason"]
    hist = {}
    for ps in by_pos.values():
        hist[len(ps)] = hist.get(len(ps), 0) + 1
    most = max(by_pos.items(), key=lambda kv: len(kv[1]))
    # Orientation statistics: the paper's optimum turns -10 degrees about z.
    about = {}
    for s in valid:
        about.setdefault(tuple(round(v) for v in s["rpy_deg"]), []).append(s["best_p"])
    zero = about.get((0, 0, 0), [])
    yaw = {d: about.get((0, 0, d), []) for d in range(-30, 31, 10)}
    best_bp = [s for s in by_pos[tuple(round(v, 6) for v in best["position"])]]
    best_bp.sort(key=lambda s: s["best_p"])
    bc = r["candidates"][best["best_candidate"]]
    nearest = (0.054, None, 0.183)
    near = sorted([s for s in valid if abs(s["position"][0] - nearest[0]) < 1e-9 and abs(s["position"][2] - nearest[2]) < 1e-9],
                  key=lambda s: s["best_p"])
    cells = {tuple(s["grid_index"]) for s in valid}
    seen, stack = set(), [next(iter(cells))] if cells else []
    while stack:
        a = stack.pop()
        if a in seen:
            continue
        seen.add(a)
        for d in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)):
            b = (a[0] + d[0], a[1] + d[1], a[2] + d[2])
            if b in cells and b not in seen:
                stack.append(b)
    top = sorted(valid, key=lambda s: s["best_p"])[:20]
    small = sum(1 for s in top if max(abs(a) for a in s["rpy_deg"]) <= 10.5)
    lines = [
        f"- Sampled: {len(positions)} positions (x: {len({p[0] for p in positions})}, y: {len({p[1] for p in positions})}, "
        f"z: {len({p[2] for p in positions})} values) × {n_orient} orientations = **{len(sp)}** start poses.",
        f"- Sets (Fig. 5): |X| = {counts[0]}, |X_reach| = {counts[1]}, |X_feas| = {counts[2]}, "
        f"**|X_final| = {counts[3]}** start poses at **{len(by_pos)} of {len(positions)}** positions.",
        f"- First rejection reasons: " + ", ".join(f"{k} {v}" for k, v in reasons.items() if v and k != "valid") + ".",
        f"- Valid orientations per valid position: from {min(hist)} to {max(hist)} (median "
        f"{sorted(len(v) for v in by_pos.values())[len(by_pos) // 2]}); the most at {pos_str(most[0])} m with {len(most[1])}.",
        f"- **Best: {pos_str(best['position'])} m, rpy {rpy_str(best['rpy_deg'])}, P = {best['best_p']:.3f}** "
        f"(Q_g = {bc['quality']:.4f}, Σ w_τ·P_τ = {bc['parts']['tau']:.3f}, Σ w_a·P_a = {bc['parts']['a']:.3f}, "
        f"Σ w_q·P_q = {bc['parts']['q']:.3f}); at that position {len(best_bp)} orientations are valid, the next best "
        + ", ".join(f"{rpy_str(s['rpy_deg'])} {s['best_p']:.3f}" for s in best_bp[1:4]) + ".",
        f"- The valid positions form {'one connected region' if len(seen) == len(cells) else 'several regions'} "
        f"(grid neighbours along x, y, z); {small} of the 20 best poses are turned by at most 10° about every axis.",
        f"- Turned about z alone (the paper's −10°): valid poses and best P per angle: "
        + ", ".join(f"{d}°: {len(v)}" + (f" ({min(v):.3f})" if v else "") for d, v in yaw.items()) + ".",
        f"- Nearest grid column to the paper's x_opt in x and z, (0.054, ·, 0.183): "
        + (", ".join(f"y = {s['position'][1]:g} {rpy_str(s['rpy_deg'])} {s['best_p']:.3f}" for s in near[:3]) if near else "no valid pose")
        + f" ({len(near)} valid poses in that column).",
    ]
    if points:
        psp = points["start_poses"]
        for y in sorted({round(s["position"][1], 6) for s in psp}):
            ss = [s for s in psp if abs(s["position"][1] - y) < 1e-9]
            v = [s for s in ss if s["set"] == "X_final"]
            why = {}
            for s in ss:
                if s["set"] != "X_final":
                    why[(s["rejection"], s["detail"].split(":")[0])] = why.get((s["rejection"], s["detail"].split(":")[0]), 0) + 1
            wtxt = ", ".join(f"{k[0]} ({k[1]}) {n}" for k, n in sorted(why.items(), key=lambda kv: -kv[1]))
            lines.append(f"- The paper's position {pos_str(ss[0]['position'])} m: {len(v)} of {len(ss)} orientations valid; "
                         f"rejected: {wtxt}.")
    return {"p2-findings": "\n".join(lines)}, by_pos


def p2_scatter(r, by_pos, path):
    """Small multiples: one x–z panel per y; cell colour = best P, number = valid orientations."""
    sp = r["start_poses"]
    xs = sorted({round(s["position"][0], 6) for s in sp})
    ys = sorted({round(s["position"][1], 6) for s in sp})
    zs = sorted({round(s["position"][2], 6) for s in sp})
    ps = [min(s["best_p"] for s in v) for v in by_pos.values()]
    lo, hi = min(ps), max(ps)
    best = tuple(round(v, 6) for v in sp[r["best_pose"]]["position"])
    cell, cols = 22, 3
    pw, ph = len(xs) * cell + 50, len(zs) * cell + 50
    rows = math.ceil(len(ys) / cols)
    width, height = cols * pw + 90, rows * ph + 60
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="DejaVu Sans, sans-serif" font-size="10">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           '<text x="10" y="16" font-size="13">Problem 2: valid start positions (X_final), one panel per y; '
           'number = valid orientations, colour = best P</text>']
    for k, y in enumerate(ys):
        ox, oy = 40 + (k % cols) * pw, 40 + (k // cols) * ph
        out.append(f'<text x="{ox}" y="{oy - 4}">y = {y:g} m</text>')
        for i, x in enumerate(xs):
            for j, z in enumerate(zs):
                cx, cy = ox + i * cell, oy + (len(zs) - 1 - j) * cell
                v = by_pos.get((x, y, z))
                fill = ramp((min(s["best_p"] for s in v) - lo) / (hi - lo)) if v else "#e4e4e4"
                out.append(f'<rect x="{cx}" y="{cy}" width="{cell - 1}" height="{cell - 1}" fill="{fill}"/>')
                if v:
                    light = (min(s["best_p"] for s in v) - lo) / (hi - lo) > 0.55
                    out.append(f'<text x="{cx + cell / 2 - 0.5}" y="{cy + cell / 2 + 3}" text-anchor="middle" font-size="8" '
                               f'fill="{"black" if light else "white"}">{len(v)}</text>')
                if (x, y, z) == best:
                    out.append(f'<rect x="{cx - 1}" y="{cy - 1}" width="{cell + 1}" height="{cell + 1}" fill="none" '
                               f'stroke="red" stroke-width="2"/>')
        out.append(f'<text x="{ox}" y="{oy + len(zs) * cell + 12}">x {xs[0]:g}</text>')
        out.append(f'<text x="{ox + len(xs) * cell}" y="{oy + len(zs) * cell + 12}" text-anchor="end">{xs[-1]:g}</text>')
        out.append(f'<text x="{ox - 4}" y="{oy + 8}" text-anchor="end">{zs[-1]:g}</text>')
        out.append(f'<text x="{ox - 4}" y="{oy + len(zs) * cell}" text-anchor="end">z {zs[0]:g}</text>')
    bx = cols * pw + 40
    for t in range(100):
        out.append(f'<rect x="{bx}" y="{40 + t * 1.5:.1f}" width="12" height="1.6" fill="{ramp(t / 99)}"/>')
    out.append(f'<text x="{bx}" y="36">P</text>')
    out.append(f'<text x="{bx + 15}" y="48">{lo:.2f}</text>')
    out.append(f'<text x="{bx + 15}" y="190">{hi:.2f}</text>')
    out.append(f'<text x="10" y="{height - 8}" fill="#555">red frame: the best position; grey: no valid orientation. '
               f'Positions in m, in H of the sample DLR/HIT II.</text>')
    out.append("</svg>")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


# ---------------------------------------------------------------------------------------------
# Problem 3


def find_pose(result, x, y):
    for s in result["start_poses"]:
        if abs(s["position"][0] - x) < 1e-9 and abs(s["position"][1] - y) < 1e-9:
            return s
    return None


def shell_points(task):
    """' (N points)' from the task's `dexplan-cli info` output, if it was saved."""
    path = os.path.join(WORK, task + ".info.txt")
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            m = re.search(r"point shell\s+(\d+) points \(spacing ([0-9.]+) m\)", f.read())
            if m:
                return f" ({m.group(1)} points, spacing {m.group(2)} m)"
    return ""


def p3_blocks(r, lam2):
    sp = r["start_poses"]
    counts = set_counts(r)
    best = sp[r["best_pose"]]
    bc = r["candidates"][best["best_candidate"]]
    valid = sorted([s for s in sp if s["set"] == "X_final"], key=lambda s: s["best_p"])
    paper = find_pose(r, -0.25, 1.7)
    rank = 1 + sum(1 for s in valid if s["best_p"] < paper["best_p"]) if paper and paper["best_p"] is not None else None
    pc = r["candidates"][paper["best_candidate"]] if paper and paper["best_candidate"] >= 0 else None
    xs = [s["position"][0] for s in valid]
    ys = [s["position"][1] for s in valid]
    row = sorted([s for s in valid if abs(s["position"][1] - best["position"][1]) < 1e-9], key=lambda s: s["position"][0])
    near = [s for s in row if s["best_p"] <= best["best_p"] * 1.01]
    reasons = {}
    for s in sp:
        if s["set"] != "X_final":
            reasons[s["rejection"]] = reasons.get(s["rejection"], 0) + 1
    lines = [
        f"- {len(sp)} start positions (x from −1.5 to 1.5, y from 0 to 2.5, step 0.05; orientation 0); grasps: every "
        f"pair of shell points{shell_points('paper_problem3_2d')}; {r['counts']['evaluations']} (start pose, grasp) pairs "
        f"evaluated, {r['counts']['by_reason']['valid']} of them valid.",
        f"- Sets (Fig. 5): |X| = {counts[0]}, |X_reach| = {counts[1]}, |X_feas| = {counts[2]}, **|X_final| = {counts[3]}**, "
        f"spanning x ∈ [{min(xs):.2f}, {max(xs):.2f}], y ∈ [{min(ys):.2f}, {max(ys):.2f}]. Start positions without a "
        f"valid grasp, by the reason of their furthest candidate: " + ", ".join(f"{k} {v}" for k, v in sorted(reasons.items(), key=lambda kv: -kv[1])) + ".",
        f"- **Our optimum: ({best['position'][0]:.2f}, {best['position'][1]:.2f}), P = {best['best_p']:.3f}**, grasp "
        f"{bc['name']}: contacts at {pos_str(bc['contacts'][0]['point'], True, 4)} and {pos_str(bc['contacts'][1]['point'], True, 4)} in O "
        f"(the long sides, at mid-height), Q_g = {bc['quality']:.4f} = max Q; parts q {bc['parts']['q']:.3f}, "
        f"a {bc['parts']['a']:.4f}, fc {bc['parts']['fc']:.3f}, τ {bc['parts']['tau']:.3f}.",
        f"- At the optimum the torque part is {100 * bc['parts']['tau'] / bc['p']:.0f} % of P; the largest joint torque "
        f"ratio along the motion is {max(max(abs(t) for t in f['tau']) for v in bc['via'] for f in v['fingers']):.3f}.",
        f"- The optimum is flat along x: on the row y = {best['position'][1]:.2f}, x from {near[0]['position'][0]:.2f} to "
        f"{near[-1]['position'][0]:.2f} stays within 1 % of the best P.",
    ]
    if paper:
        lines.append(
            f"- At the paper's optimum (−0.25, 1.7), {best['position'][0] + 0.25:.2f} left of and "
            f"{best['position'][1] - 1.7:.2f} below ours: P = {paper['best_p']:.3f}, rank {rank} of {len(valid)} valid "
            f"positions (+{100 * (paper['best_p'] / best['best_p'] - 1):.0f} % over our optimum), best grasp "
            f"{pc['name'] if pc else '—'}" + (" (the same pair)." if pc and pc["name"] == bc["name"] else "."))
    if lam2:
        b2 = lam2["start_poses"][lam2["best_pose"]]
        p2 = find_pose(lam2, -0.25, 1.7)
        lines.append(f"- With λ_q = λ_a = 2 the optimum stays at ({b2['position'][0]:.2f}, {b2['position'][1]:.2f}) "
                     f"(P = {b2['best_p']:.3f}; at (−0.25, 1.7): {p2['best_p']:.3f}).")
    blocks = {"p3-findings": "\n".join(lines)}

    rows = []
    for label, cand in (("Dexplan's optimum", bc), ("the paper's optimum (−0.25, 1.7)", pc)):
        if not cand:
            continue
        for name, via in (("start", cand["via"][0]), ("end", cand["via"][-1])):
            f = via["fingers"]
            rows.append([label, name, pos_str(via["position"], True), f"({deg(f[0]['q'][0])}, {deg(f[0]['q'][1])})",
                         f"({deg(f[1]['q'][0])}, {deg(f[1]['q'][1])})",
                         f"{deg(f[0]['beta'])}, {deg(f[1]['beta'])}",
                         f"{max(abs(t) for t in f[0]['tau']):.3f}, {max(abs(t) for t in f[1]['tau']):.3f}"])
    blocks["p3-fig11"] = table(["", "via point", "object (x, y)", "left (q1, q2) °", "right (q1, q2) °", "β left, right °",
                                "largest \\|τ\\| left, right (N·m)"], rows)
    return blocks, bc, pc


def p3_drawing(r, hand, cands, path):
    """Fig. 11: the 2-D hand and the rectangle at the start and the end of the motion."""
    size = (0.5, 1.0)
    scale, pw, ph = 95, 330, 300
    x0, y0 = -1.7, -0.25  # world coordinates of a panel's lower-left corner
    panels = [(t, c) for t, c in cands if c]
    width, height = 2 * pw + 20, len(panels) * (ph + 30) + 40
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="DejaVu Sans, sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>']

    def P(ox, oy, x, y):
        return ox + (x - x0) * scale, oy + ph - (y - y0) * scale

    for row, (title, c) in enumerate(panels):
        for col, (name, via) in enumerate((("start", c["via"][0]), ("end", c["via"][-1]))):
            ox, oy = 10 + col * (pw + 0), 30 + row * (ph + 30)
            out.append(f'<text x="{ox + 4}" y="{oy - 6}">{esc(title)}: {name}</text>')
            out.append(f'<rect x="{ox}" y="{oy}" width="{pw - 4}" height="{ph}" fill="none" stroke="#ccc"/>')
            palm = hand.box(hand.profile["palm_links"][0], (0.0, 0.0, 0.0))
            pts = " ".join("%.1f,%.1f" % P(ox, oy, *q) for q in palm)
            out.append(f'<polygon points="{pts}" fill="#8c9099"/>')
            # The rectangle here (and faint at the other end), and the CM path over every via point.
            other = c["via"][-1] if name == "start" else c["via"][0]
            pts = " ".join("%.1f,%.1f" % P(ox, oy, *q) for q in rect_corners(other["position"], other["rotation"], size))
            out.append(f'<polygon points="{pts}" fill="none" stroke="#9ab" stroke-dasharray="2 2"/>')
            pts = " ".join("%.1f,%.1f" % P(ox, oy, *q) for q in rect_corners(via["position"], via["rotation"], size))
            out.append(f'<polygon points="{pts}" fill="#cfe3f5" stroke="#1f77b4"/>')
            path_pts = " ".join("%.1f,%.1f" % P(ox, oy, v["position"][0], v["position"][1]) for v in c["via"])
            out.append(f'<polyline points="{path_pts}" fill="none" stroke="#1f77b4" stroke-dasharray="4 3"/>')
            cx, cy = P(ox, oy, via["position"][0], via["position"][1])
            out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="2.5" fill="#1f77b4"/>')
            for fi, fv in enumerate(via["fingers"]):
                fname = r["parameters"]["fingers"][fi]
                frames, tip = hand.frames(fname, fv["q"])
                joints = [f[1][:2] for f in frames] + [tip]
                pts = " ".join("%.1f,%.1f" % P(ox, oy, *q) for q in joints)
                out.append(f'<polyline points="{pts}" fill="none" stroke="#b5651d" stroke-width="4" stroke-linecap="round"/>')
                for q in joints[:-1]:
                    jx, jy = P(ox, oy, *q)
                    out.append(f'<circle cx="{jx:.1f}" cy="{jy:.1f}" r="3.5" fill="white" stroke="#333"/>')
                tx, ty = P(ox, oy, *tip)
                rr = max(2.0, hand.fingers[fname][2] * scale)
                out.append(f'<circle cx="{tx:.1f}" cy="{ty:.1f}" r="{rr:.1f}" fill="#d62728"/>')
                fx, fy = fv["force"][0], fv["force"][1]
                ex, ey = P(ox, oy, tip[0] + fx * 0.6, tip[1] + fy * 0.6)
                out.append(f'<line x1="{tx:.1f}" y1="{ty:.1f}" x2="{ex:.1f}" y2="{ey:.1f}" stroke="#2ca02c" stroke-width="2"/>')
                q1, q2 = (math.degrees(v) for v in fv["q"])
                lx, ly = P(ox, oy, joints[0][0], joints[0][1])
                out.append(f'<text x="{lx:.1f}" y="{ly + 16:.1f}" text-anchor="middle" font-size="9">'
                           f'{fname} ({q1:.0f}°, {q2:.0f}°)</text>')
    out.append(f'<text x="10" y="{height - 22}" fill="#555" font-size="10">Dashed blue: the path of the CM over the '
               f'via points; dotted: the rectangle at the other end of the motion.</text>')
    out.append(f'<text x="10" y="{height - 8}" fill="#555" font-size="10">Green: the force each finger applies '
               f'(drawn 0.6 units per N); red: the fingertips; labels: joint angles (q1, q2).</text>')
    out.append("</svg>")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


# ---------------------------------------------------------------------------------------------
# Spatial Problem 3


def spatial_block(results):
    rows = []
    for label, r, t, times in results:
        if r is None:
            rows.append([label, "not run (its mesh is not available)", "", "", "", "", "", ""])
            continue
        sp = r["start_poses"]
        counts = set_counts(r)
        best = sp[r["best_pose"]] if r["best_pose"] >= 0 else None
        bc = r["candidates"][best["best_candidate"]] if best else None
        rows.append([label, f"{len(sp)}", f"{counts[1]} / {counts[2]} / **{counts[3]}**",
                     f"{r['counts']['evaluations']} ({r['counts']['by_reason']['valid']} valid)",
                     ", ".join(f"{k} {v}" for k, v in r["counts"]["by_reason"].items() if v and k != "valid"),
                     f"{pos_str(best['position'])}, P = {best['best_p']:.3f}, Q = {bc['quality']:.4f}" if best else "none",
                     f"{r['max_quality']:.4f}", f"{t:.2f} s"])
    return table(["task", "start poses", "X_reach / X_feas / X_final", "(pose, grasp) pairs evaluated",
                  "rejected by", "best start position (m), P", "max Q", "planning time"], rows)


def spatial_shell_note(results):
    lines = []
    for label, r, _, _ in results:
        if r is None:
            continue
        task = os.path.join(ROOT, "samples", "tasks", label + ".json")
        with open(task, encoding="utf-8") as f:
            t = json.load(f)
        shell = None
        logp = os.path.join(WORK, label + ".info.txt")
        if os.path.exists(logp):
            with open(logp, encoding="utf-8") as f:
                m = re.search(r"point shell\s+(\d+) points", f.read())
                shell = int(m.group(1)) if m else None
        stride = t["problem"].get("grasp_stride", 1)
        if shell:
            per = math.ceil(shell / stride)
            lines.append(f"- `{label}`: a shell of {shell} points, every {stride}{'nd' if stride == 2 else 'rd' if stride == 3 else 'th'} "
                         f"one a candidate: up to {per} points per finger, {grp(per ** 3)} three-finger combinations per start pose "
                         f"and {grp(per ** 3 * len(r['start_poses']))} over the {len(r['start_poses'])} positions; "
                         f"{grp(r['counts']['evaluations'])} pairs were evaluated after the per-finger pruning "
                         f"(a fraction {r['counts']['evaluations'] / (per ** 3 * len(r['start_poses'])):.1e}).")
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# Main


def machine_block(meta):
    return (f"Measured on {meta.get('cores', '?')} cores ({meta.get('cpu', '?')}), {meta.get('threads', '?')} planner "
            f"threads, {meta.get('date', '?')}; load average before the runs: {meta.get('load', '?')}; "
            f"{meta.get('version', '')}, source `{meta.get('build', '')}`.")


def main():
    os.makedirs(IMAGES, exist_ok=True)
    meta = {}
    mp = os.path.join(WORK, "meta.txt")
    if os.path.exists(mp):
        with open(mp, encoding="utf-8") as f:
            for line in f:
                k, _, v = line.rstrip("\n").partition("=")
                meta[k] = v
    map_times = read_times("maps_times.txt")

    p1, t1, t1s = best_of_two("paper_problem1_2d")
    p2, t2, t2s = best_of_two("paper_problem2_dlr")
    p3, t3, t3s = best_of_two("paper_problem3_2d")
    sph, ts, tss = best_of_two("dlr_problem3_sphere")
    ycb, ty, tys = best_of_two("dlr_problem3_ycb")
    fric = load("paper_problem1_2d_variant_friction")
    lam2 = load("paper_problem1_2d_variant_lambda2")
    points = load("paper_problem2_dlr_variant_paper_points")
    p3lam = load("paper_problem3_2d_variant_lambda2")

    blocks = {"machine": machine_block(meta)}
    blocks.update(p1_blocks(p1, fric, lam2))
    p1_chart(p1, os.path.join(IMAGES, "p1-penalties.svg"))

    b2, by_pos = p2_blocks(p2, points)
    blocks.update(b2)
    p2_scatter(p2, by_pos, os.path.join(IMAGES, "p2-valid-positions.svg"))

    b3, bc, pc = p3_blocks(p3, p3lam)
    blocks.update(b3)
    hand = PlanarHand(os.path.join(ROOT, "samples", "hands", "planar2d_r01", "planar2d_r01.profile.json"))
    bp = p3["start_poses"][p3["best_pose"]]["position"]
    p3_drawing(p3, hand, [(f"optimum ({bp[0]:.2f}, {bp[1]:.2f})", bc), ("paper's optimum (−0.25, 1.7)", pc)],
               os.path.join(IMAGES, "p3-hand.svg"))

    spatial = [("dlr_problem3_sphere", sph, ts, tss), ("dlr_problem3_ycb", ycb, ty, tys)]
    blocks["spatial"] = spatial_block(spatial)
    blocks["spatial-notes"] = spatial_shell_note(spatial)

    # Heat maps (recompressed CLI output).
    sizes = {}
    for src, dst in (("paper_problem2_dlr.xz.png", "p2-heatmap-xz.png"), ("paper_problem2_dlr.xy.png", "p2-heatmap-xy.png"),
                     ("paper_problem3_2d.png", "p3-heatmap.png"), ("dlr_problem3_sphere.png", "sphere-heatmap-xz.png")):
        s = os.path.join(WORK, src)
        if os.path.exists(s):
            sizes[dst] = recompress_png(s, os.path.join(IMAGES, dst))

    # Times.
    def tcell(t, ts_):
        return f"**{t:.2f} s**" + (f" ({', '.join(f'{x:.2f}' for x in ts_)})" if len(ts_) > 1 else "")

    def refcell(name, fast):
        ref = load(name + ".reference")
        if ref is None:
            return "not run"
        same = len(ref["start_poses"]) == len(fast["start_poses"]) and all(
            (a["best_p"] is None) == (b["best_p"] is None) and (a["best_p"] is None or abs(a["best_p"] - b["best_p"]) < 1e-9)
            for a, b in zip(ref["start_poses"], fast["start_poses"]))
        if not same:
            raise SystemExit(f"{name}: the reference evaluator disagrees with the planner")
        return f"{ref['run']['elapsed_s']:.2f} s, {ref['counts']['evaluations']} pairs; same P everywhere"

    def ratio(minutes, t):
        return f"{minutes * 60 / t:,.0f}×".replace(",", "\u2009")

    rows = [
        ["Problem 1 (`paper_problem1_2d`)", "65 min", tcell(t1, t1s), ratio(65, t1),
         f"{map_times.get('paper_problem1_2d', float('nan')):.1f} s", f"{p1['counts']['evaluations']}",
         f"{len(p1['start_poses'])} poses × 8 grasps", refcell("paper_problem1_2d", p1)],
        ["Problem 2 (`paper_problem2_dlr`)", "80 min", tcell(t2, t2s), ratio(80, t2),
         f"{map_times.get('paper_problem2_dlr', float('nan')):.1f} s", f"{p2['counts']['evaluations']}",
         f"{len(p2['start_poses'])} poses × 1 grasp", refcell("paper_problem2_dlr", p2)],
        ["Problem 3 (`paper_problem3_2d`)", "60 min", tcell(t3, t3s), ratio(60, t3),
         f"{map_times.get('paper_problem3_2d', float('nan')):.1f} s", f"{p3['counts']['evaluations']}",
         f"{len(p3['start_poses'])} positions, enumerated grasps", refcell("paper_problem3_2d", p3)],
        ["spatial Problem 3 (`dlr_problem3_sphere`)", "not solved", tcell(ts, tss), "",
         f"{map_times.get('dlr_problem3_sphere', float('nan')):.1f} s", f"{sph['counts']['evaluations']}",
         f"{len(sph['start_poses'])} positions, enumerated three-finger grasps", refcell("dlr_problem3_sphere", sph)],
    ]
    if ycb:
        rows.append(["spatial Problem 3 (`dlr_problem3_ycb`)", "not solved", tcell(ty, tys), "", "(same hand)",
                     f"{ycb['counts']['evaluations']}", f"{len(ycb['start_poses'])} positions, enumerated three-finger grasps",
                     refcell("dlr_problem3_ycb", ycb)])
    speed = []
    for name, minutes, fast_t in (("paper_problem2_dlr", 80, t2), ("paper_problem3_2d", 60, t3),
                                  ("dlr_problem3_sphere", None, ts)):
        ref = load(name + ".reference")
        if ref is None:
            continue
        rt = ref["run"]["elapsed_s"]
        speed.append((name, minutes, rt, fast_t))
    blocks["times-notes"] = (
        "The reference evaluator, the paper's algorithms run literally on one thread, already needs "
        + ", ".join((f"{rt / 60:.1f} min" if rt >= 60 else f"{rt:.0f} s") + f" for `{n}`"
                    + (f" ({m} min in the paper)" if m else "") for n, m, rt, _ in speed)
        + ". The per-finger pruning, Q_g cached per contact combination "
        "(it depends only on the contacts in O) and the second thread give the rest: "
        + ", ".join(f"{rt / ft:.1f}× for `{n}`" for n, _, rt, ft in speed)
        + ". What is left of the paper's hour is a decade of processors and the implementation.")
    blocks["times"] = table(["problem", "paper (desktop PC, 2012)", "Dexplan planning, best of two runs (both)",
                             "paper / Dexplan", "maps, built once (no cache)", "pairs evaluated", "search",
                             "reference evaluator (`--reference`, 1 thread)"], rows)

    # Independent checks.
    chk1 = check_planar(p1, PlanarHand(os.path.join(ROOT, "samples", "hands", "planar2d", "planar2d.profile.json")), (0.5, 1.0),
                        task_force("paper_problem1_2d"))
    chk3 = check_planar(p3, hand, (0.5, 1.0), task_force("paper_problem3_2d"))
    bad = {name: check_parts(res) for name, res in (("paper_problem1_2d", p1), ("paper_problem2_dlr", p2),
                                                       ("paper_problem3_2d", p3), ("dlr_problem3_sphere", sph))}
    if ycb:
        bad["dlr_problem3_ycb"] = check_parts(ycb)
    lines = []
    for name, c in (("Problem 1", chk1), ("Problem 3", chk3)):
        lines.append(f"- {name}: {c['links']} link placements of valid candidates re-checked against the rectangle from the "
                     f"URDF boxes: the closest link is {-c['gap'] * 1000:.3f} mm away (positive: no overlap); fingertip centres "
                     f"at p − r·n within {c['tip']:.1e} m; forces balance f_ext within {c['balance']:.1e}; the largest torque "
                     f"ratio {c['ratio']:.3f} ≤ 1.")
    lines.append("- Every part of every valid candidate lies in [0, n_t] (each via point's in [0, 1]), P is their sum and "
                 "the quality part equals n_t · (max Q − Q_g)/max Q: "
                 + ", ".join(f"{k} {'ok' if v == 0 else f'{v} violations'}" for k, v in bad.items()) + ".")
    lines.append("- Each result was computed twice; the two files are identical apart from their timings.")
    blocks["checks"] = "\n".join(lines)

    # Summary.
    best1 = valid_by_pose(p1, 3)
    bp2 = p2["start_poses"][p2["best_pose"]]
    bp3 = p3["start_poses"][p3["best_pose"]]
    c2 = set_counts(p2)
    summary = [
        ["Problem 1, (0, 1, 0)", "F, G, H collide; C < D < B < E < A, P 2.94–4.33",
         f"F, G, H collide; {' < '.join(c['name'] for c in best1)}, P {best1[0]['p']:.2f}–{best1[-1]['p']:.2f} "
         "(our own A–H)"],
        ["Problem 1, (0, 0.5, ·)", "no valid grasp (palm collision)", "no valid grasp (palm collision; at π/2 the fingers "
         "or, at the last via point, the palm)"],
        ["Problem 1, (0, 1, π/2) and (0, 1.5, π/2)", "G", " and ".join(valid_by_pose(p1, i)[0]["name"] for i in (5, 8))],
        ["Problem 2, X_final", "Fig. 10 (not in the text); (0.055, 0.025, 0.1835) m valid in 3 orientations",
         f"{c2[3]} of {len(p2['start_poses'])} poses, at {len(by_pos)} of {len({tuple(s['position']) for s in p2['start_poses']})} "
         "positions; the paper's two named positions: none"],
        ["Problem 2, optimum", "(0.055, 0.02, 0.1835) m, −10° about z",
         f"{pos_str(bp2['position'])} m, rpy {rpy_str(bp2['rpy_deg'])}, P = {bp2['best_p']:.3f}"],
        ["Problem 3, optimum", "(−0.25, 1.7)", f"({bp3['position'][0]:.2f}, {bp3['position'][1]:.2f}), P = {bp3['best_p']:.3f}"],
        ["spatial Problem 3", "\"possible\", not solved", f"sphere: {set_counts(sph)[3]} of {len(sph['start_poses'])} positions "
         f"valid in {ts:.1f} s" + (f"; YCB ball: {set_counts(ycb)[3]} of {len(ycb['start_poses'])} in {ty:.1f} s" if ycb else "")],
        ["times", "65 / 80 / 60 min", f"{t1:.2f} s / {t2:.1f} s / {t3:.1f} s planning (+ maps)"],
    ]
    blocks["summary"] = table(["", "paper", "Dexplan"], summary)
    total = sum(os.path.getsize(os.path.join(IMAGES, f)) for f in os.listdir(IMAGES))
    blocks["images"] = f"docs/images holds {len(os.listdir(IMAGES))} files, {total / 1024:.0f} KiB in all."

    with open(DOC, encoding="utf-8") as f:
        doc = f.read()
    for name, text in blocks.items():
        pattern = re.compile(r"(<!-- generated: %s -->\n).*?(<!-- end: %s -->)" % (re.escape(name), re.escape(name)), re.S)
        if not pattern.search(doc):
            raise SystemExit(f"docs/paper-comparison.md: no block '{name}'")
        doc = pattern.sub(lambda m: m.group(1) + text.rstrip("\n") + "\n" + m.group(2), doc)
    with open(DOC, "w", encoding="utf-8") as f:
        f.write(doc)
    print(f"updated {os.path.relpath(DOC, ROOT)} ({len(blocks)} blocks) and {len(os.listdir(IMAGES))} images "
          f"({total / 1024:.0f} KiB)")
    failed = [f"{name}: a link overlaps the rectangle by {c['gap'] * 1000:.3f} mm" for name, c in
              (("Problem 1", chk1), ("Problem 3", chk3)) if c["gap"] > 1e-4]
    failed += [f"{name}: {c['ratio']:.3f} torque ratio" for name, c in (("Problem 1", chk1), ("Problem 3", chk3))
               if c["ratio"] > 1 + 1e-9]
    failed += [f"{name}: fingertip {c['tip']:.1e} m off its contact" for name, c in (("Problem 1", chk1), ("Problem 3", chk3))
               if c["tip"] > 1e-5]
    failed += [f"{name}: forces off balance by {c['balance']:.1e}" for name, c in (("Problem 1", chk1), ("Problem 3", chk3))
               if c["balance"] > 1e-9]
    failed += [f"{k}: {v} penalty-part violations" for k, v in bad.items() if v]
    for line in failed:
        print(f"paper-figures: check failed: {line}", file=sys.stderr)
    if failed:
        sys.exit(1)


main()
