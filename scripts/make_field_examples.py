#!/usr/bin/env python3
"""Writes the example data for the non-geometric attributes under examples/ (run once; outputs committed).

heated_plate.obj          - a cambered, slightly twisted bicubic plate (blade-like), u in [0,2], v in [0,1].
heated_plate_samples.csv  - 300 scattered points on the plate (x,y,z) with a temperature T from the heat
                            kernel of two hot spots after diffusion (plus seeded noise, sd 0.5 K) and a
                            strain field concentrated at the corner (u,v) = (2,0), for IDW.
bent_sheet.obj            - a bicubic sheet bent upwards along x.
sheet_rest.obj            - its flat rest shape (z = 0); the scene's `gap` is the signed distance to it.
heated_plate.scene.json, bent_sheet.scene.json - scenes that name them (probe reports T, strain, gap).
"""
import json
import math
import os
import random

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples")
KNOTS = [0, 0, 0, 0, 0.5, 1, 1, 1, 1]  # cubic, 5 control points, two spans on [0,1]


def fmt(x):
    return repr(float(x))


def basis(knots, p, t):
    """Cox-de Boor: the values of all degree-p B-spline basis functions at t (t clamped inside)."""
    n = len(knots) - p - 1
    t = min(max(t, knots[p]), knots[n] - 1e-14)
    N = [1.0 if knots[i] <= t < knots[i + 1] else 0.0 for i in range(len(knots) - 1)]
    for d in range(1, p + 1):
        for i in range(len(knots) - d - 1):
            a = (t - knots[i]) / (knots[i + d] - knots[i]) * N[i] if knots[i + d] > knots[i] else 0.0
            b = (knots[i + d + 1] - t) / (knots[i + d + 1] - knots[i + 1]) * N[i + 1] if knots[i + d + 1] > knots[i + 1] else 0.0
            N[i] = a + b
    return N[:n]


def evaluate(ctrl, ku, kv, u, v):
    bu, bv = basis(ku, 3, u), basis(kv, 3, v)
    return [sum(bu[i] * bv[j] * ctrl[j][i][c] for i in range(len(bu)) for j in range(len(bv))) for c in range(3)]


def write_obj(path, header, ctrl, umax, vmax):
    ku = [k * umax for k in KNOTS]
    kv = [k * vmax for k in KNOTS]
    lines = [f"# {l}" for l in header]
    for row in ctrl:
        for p in row:
            lines.append("v " + " ".join(fmt(round(c, 9)) for c in p))
    lines += ["cstype bspline", "deg 3 3", f"surf 0 {fmt(umax)} 0 {fmt(vmax)} " + " ".join(str(i + 1) for i in range(25)),
              "parm u " + " ".join(fmt(k) for k in ku), "parm v " + " ".join(fmt(k) for k in kv), "end", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return ku, kv


def plate_control():
    ctrl = []
    for j in range(5):
        row = []
        for i in range(5):
            x, y = 2.0 * i / 4, 1.0 * j / 4
            camber = 0.25 * math.sin(math.pi * y)        # chordwise camber
            twist = 0.15 * (x - 1.0) * (y - 0.5)          # spanwise twist
            row.append((x, y, camber + twist))
        ctrl.append(row)
    return ctrl


def temperature(x, y):
    """Two hot spots diffused for time t (2D heat kernel, diffusivity 1): K."""
    t = 0.04
    spots = [((0.5, 0.6), 120.0), ((1.5, 0.3), 60.0)]
    return 300.0 + sum(a * math.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (4 * t)) for (cx, cy), a in spots)


def main():
    rng = random.Random(11)
    ctrl = plate_control()
    ku, kv = write_obj(os.path.join(HERE, "heated_plate.obj"), [
        "Cambered, slightly twisted bicubic plate (a turbine-blade-like patch), u in [0,2] (span), v in [0,1]",
        "(chord), 5 x 5 control points, 2 x 2 knot spans. Written by scripts/make_field_examples.py.",
    ], ctrl, 2.0, 1.0)
    rows = ["x,y,z,T,strain"]
    for _ in range(300):
        u, v = rng.uniform(0, 2), rng.uniform(0, 1)
        p = evaluate(ctrl, ku, kv, u, v)
        T = temperature(p[0], p[1]) + rng.gauss(0.0, 0.5)
        corner = math.hypot(u - 2.0, v - 0.0)
        strain = 0.004 * math.exp(-(corner / 0.25) ** 2) + 0.0002 + rng.gauss(0.0, 0.00002)
        rows.append(",".join(f"{c:.6f}" for c in p) + f",{T:.3f},{strain:.6f}")
    with open(os.path.join(HERE, "heated_plate_samples.csv"), "w") as f:
        f.write("# 300 scattered samples on heated_plate.obj: temperature T in K (two diffused hot spots plus\n"
                "# noise) and strain concentrated at the corner (u,v) = (2,0). scripts/make_field_examples.py\n")
        f.write("\n".join(rows) + "\n")

    def sheet(bend):
        return [[(2.0 * i / 4 - 1.0, 2.0 * j / 4 - 1.0, bend * (2.0 * i / 4 - 1.0) ** 2) for i in range(5)]
                for j in range(5)]
    write_obj(os.path.join(HERE, "bent_sheet.obj"), [
        "Sheet over [-1,1]^2 bent upwards along x (z = 0.4 x^2 in the control net), bicubic, 2 x 2 spans.",
        "Its rest shape is sheet_rest.obj (flat, z = 0). Written by scripts/make_field_examples.py.",
    ], sheet(0.4), 1.0, 1.0)
    write_obj(os.path.join(HERE, "sheet_rest.obj"), [
        "Flat rest shape of bent_sheet.obj (z = 0, normal +z). Written by scripts/make_field_examples.py.",
    ], sheet(0.0), 1.0, 1.0)

    scenes = {
        "heated_plate.scene.json": {
            "surface": "heated_plate.obj",
            "attributes": [{"name": "K", "ramp": "BuRd"}, {"name": "H", "ramp": "BuRd"},
                           {"name": "T", "samples": "heated_plate_samples.csv", "column": "T", "power": 2,
                            "ramp": "magma"},
                           {"name": "strain", "samples": "heated_plate_samples.csv", "neighbours": 16,
                            "ramp": "viridis"}],
            # Geometric and measured attributes in one lens array.
            "layout": {"cells": [["K", "T"], ["strain", "H"]]},
            "tiling": {"space": "parameter", "blocks": [8, 4]},
        },
        "bent_sheet.scene.json": {
            "surface": "bent_sheet.obj",
            # The paper's Figure 16 set-up: an Attribute Column layout (one attribute per column) with the
            # gap to the rest shape and the spring force k * gap (k = 40) next to the mean curvature.
            "attributes": [{"name": "H", "ramp": "BuRd", "center": 0},
                           {"name": "gap", "reference": "sheet_rest.obj", "scale": 1.0, "ramp": "viridis"},
                           {"name": "force", "reference": "sheet_rest.obj", "scale": 40.0, "ramp": "reds",
                            "range": "minmax"}],
            "layout": {"cells": [["H", "gap", "force"]]},
            "tiling": {"space": "parameter", "blocks": [2, 6]},
            "camera": {"azimuth": -60, "elevation": 30},
        },
    }
    for name, scene in scenes.items():
        with open(os.path.join(HERE, name), "w") as f:
            json.dump(scene, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
