#!/usr/bin/env python3
"""Side-by-side reference for benches/dlm.rs: the same wing and modes through PanelAero.

PanelAero (pip install panelaero; never a dependency of asefin) is a numpy DLM. This script
builds the bench wing (trapezoid, root chord 1 m, tip chord 0.5 m, span 2 m, LE sweep 30 deg,
NC x NS boxes, no reflection), computes Qjj = -Ajj^-1 per reduced frequency (PanelAero's k is
omega/U = k_red / b_ref), the rigid plunge (h = b_ref) / pitch (hinge at x = 0.25 m) pressures
and the coefficients CL = sum(dCp A)/S, CM = sum(-(x - x_h) dCp A)/(S 2 b_ref), and prints
the wall time and the coefficients as JSON.

usage: python3 panelaero_compare.py [NC NS METHOD [DIHEDRAL_DEG]]   (METHOD parabolic | quartic)
With DIHEDRAL_DEG: a V pair (right panel with that dihedral and its explicit mirror image),
which exercises the non-planar kernel; compare with `--json-v NC NS DIHEDRAL_DEG` of the bench.
"""
import json
import sys
import time

import numpy as np
from panelaero import DLM


def wing(nc, ns, root=1.0, tip=0.5, span=2.0, sweep_deg=30.0, dihedral_deg=None):
    """The bench wing; with dihedral_deg a V pair: the right panel rotated up by the dihedral
    about x, and its mirror image in y = 0 as a second surface (defined tip -> root, left to
    right, so its normal also points up)."""
    if dihedral_deg is not None:
        g = np.radians(dihedral_deg)
        right = wing(nc, ns, root, tip, span, sweep_deg)
        out = {}
        for key in ("offset_j", "offset_P1", "offset_P3", "offset_l"):
            p = right[key].copy()
            rot = np.column_stack([p[:, 0], p[:, 1] * np.cos(g), p[:, 1] * np.sin(g)])
            out[key] = rot
        n_r = np.tile([0.0, -np.sin(g), np.cos(g)], (right["n"], 1))
        left = {k: v.copy() for k, v in out.items()}
        for key in left:
            left[key][:, 1] *= -1.0
        # left panel from left to right: P1 is the mirrored outboard end
        left["offset_P1"], left["offset_P3"] = left["offset_P3"].copy(), left["offset_P1"].copy()
        n_l = n_r.copy()
        n_l[:, 1] *= -1.0
        grid = {k: np.vstack([out[k], left[k]]) for k in out}
        grid["N"] = np.vstack([n_r, n_l])
        grid["A"] = np.concatenate([right["A"], right["A"]])
        grid["l"] = np.concatenate([right["l"], right["l"]])
        grid["n"] = 2 * right["n"]
        grid["offset_k"] = grid["offset_l"]
        return grid
    tan_l = np.tan(np.radians(sweep_deg))
    rows = {k: [] for k in ("offset_j", "offset_P1", "offset_P3", "offset_l", "N", "l", "A")}
    for js in range(ns):
        s0, s1 = js / ns, (js + 1) / ns
        sm = 0.5 * (s0 + s1)
        for ic in range(nc):
            c0, c1 = ic / nc, (ic + 1) / nc
            q = c0 + 0.25 * (c1 - c0)

            def point(s, c):
                chord = root + s * (tip - root)
                return [s * span * tan_l + c * chord, s * span, 0.0]

            area = 0.5 * ((root + s0 * (tip - root)) + (root + s1 * (tip - root))) * (c1 - c0) * (s1 - s0) * span
            rows["offset_P1"].append(point(s0, q))
            rows["offset_P3"].append(point(s1, q))
            rows["offset_l"].append(point(sm, q))
            rows["offset_j"].append(point(sm, c0 + 0.75 * (c1 - c0)))
            rows["N"].append([0.0, 0.0, 1.0])
            rows["A"].append(area)
            rows["l"].append(area / ((s1 - s0) * span))
    grid = {k: np.array(v) for k, v in rows.items()}
    grid["n"] = nc * ns
    grid["offset_k"] = grid["offset_l"]
    return grid


def main():
    nc = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    ns = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    method = sys.argv[3] if len(sys.argv) > 3 else "parabolic"
    dihedral = float(sys.argv[4]) if len(sys.argv) > 4 else None
    mach, b_ref, hinge_x = 0.75, 0.5, 0.25
    ks = [0.1 * (i + 1) for i in range(10)]
    g = wing(nc, ns, dihedral_deg=dihedral)
    area = g["A"].sum()
    xf = g["offset_l"][:, 0]
    xc = g["offset_j"][:, 0]
    t0 = time.perf_counter()
    points = []
    for k in ks:
        qjj = DLM.calc_Qjj(g, mach, k / b_ref, method=method)
        # asefin's downwash w/U = dphi/dx + i (k/b) phi; PanelAero's Qjj maps the same angle of
        # attack convention with the opposite sign (Qjj = -Ajj^-1 of its normalwash): the sign
        # is fixed below by requiring a positive steady lift slope.
        w_plunge = 1j * (k / b_ref) * b_ref * np.ones(g["n"])
        w_pitch = -1.0 + 1j * (k / b_ref) * (-(xc - hinge_x))
        cp = np.column_stack([qjj @ w_plunge, qjj @ w_pitch])
        lift = (g["A"][:, None] * cp).sum(axis=0) / area
        moment = ((-(xf - hinge_x) * g["A"])[:, None] * cp).sum(axis=0) / (area * 2 * b_ref)
        points.append({"k": k, "cl_plunge": [lift[0].real, lift[0].imag], "cm_plunge": [moment[0].real, moment[0].imag],
                       "cl_pitch": [lift[1].real, lift[1].imag], "cm_pitch": [moment[1].real, moment[1].imag]})
    elapsed = time.perf_counter() - t0
    sign = 1.0 if points[0]["cl_pitch"][0] > 0 else -1.0
    for p in points:
        for key in ("cl_plunge", "cm_plunge", "cl_pitch", "cm_pitch"):
            p[key] = [sign * v for v in p[key]]
    print(json.dumps({"boxes": g["n"], "method": method, "seconds": elapsed, "sign": sign, "points": points}, indent=1))


if __name__ == "__main__":
    main()
