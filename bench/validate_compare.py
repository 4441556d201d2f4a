#!/usr/bin/env python3
"""Compares two pooled ensembles of the same cell (shear3d pool output), from bench/validate-lammps.

Per bin of omega(r, h)/Omega that both codes populate in every realisation they have, and per headline
number (R_c, W, omega_0, a, sigma), z = (ours - LAMMPS) / sqrt(e_ours^2 + e_LAMMPS^2), with e the standard
error over realisations where a code has >= 2 of them and its mean within-run error otherwise.
Prints a table, then one JSON line: frac_within_2 (bins with |z| <= 2), max_abs_z (headline numbers).
"""
import argparse
import json
import math
import os
import sys

HEADLINE = [("R_c_over_Rs", "R_c / R_s"), ("W_over_Rs", "W / R_s"), ("omega0_over_Omega", "omega_0 / Omega"),
            ("a", "a"), ("sigma_over_Rs", "sigma / R_s")]


def error_of(mean, sem, n, within):
    if mean is None:
        return None
    if n is not None and n >= 2 and sem is not None:
        return sem
    return within


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ours")
    ap.add_argument("lammps_file")
    ap.add_argument("--rs", type=float, required=True)
    ap.add_argument("--h", type=float, required=True)
    ap.add_argument("--bottom", required=True)
    ap.add_argument("--realisations", type=int, required=True)
    ap.add_argument("--lammps-version", default="")
    ap.add_argument("--failures", default="")
    a = ap.parse_args()
    failures = [f for f in a.failures.split("\n") if f.strip()]
    out = {"split_radius": a.rs, "H_over_Rs": a.h, "bottom": a.bottom, "realisations": a.realisations,
           "lammps_version": a.lammps_version, "failures": failures}
    for f in failures:
        print(f"# FAILED: {f}")
    if not (os.path.exists(a.ours) and os.path.exists(a.lammps_file)):
        missing = [p for p in (a.ours, a.lammps_file) if not os.path.exists(p)]
        print(f"# nothing to compare: no pooled runs in {', '.join(missing)}")
        out.update({"frac_within_2": None, "max_abs_z": None, "compared": False})
        print(json.dumps(out))
        return 1
    ours, lmp = json.load(open(a.ours)), json.load(open(a.lammps_file))
    n_ours, n_lmp = len(ours["runs"]), len(lmp["runs"])
    out.update({"n_ours": n_ours, "n_lammps": n_lmp, "compared": True})

    # Bin by bin.
    fo, fl = ours["field"], lmp["field"]
    nr = min(fo["n_r"], fl["n_r"])
    nh = min(fo["n_h"], fl["n_h"])
    zs = []
    for ih in range(nh):
        for ir in range(nr):
            bo, bl = ih * fo["n_r"] + ir, ih * fl["n_r"] + ir
            if fo["n"][bo] < n_ours or fl["n"][bl] < n_lmp or fo["n"][bo] == 0:
                continue
            eo = error_of(fo["mean"][bo], fo["sem"][bo], fo["n"][bo], fo["within"][bo])
            el = error_of(fl["mean"][bl], fl["sem"][bl], fl["n"][bl], fl["within"][bl])
            if eo is None or el is None or not (eo > 0 or el > 0):
                continue
            zs.append((fo["mean"][bo] - fl["mean"][bl]) / math.hypot(eo, el))
    within2 = sum(1 for z in zs if abs(z) <= 2.0)
    out["bins"] = len(zs)
    out["frac_within_2"] = within2 / len(zs) if zs else None
    out["rms_z_bins"] = math.sqrt(sum(z * z for z in zs) / len(zs)) if zs else None

    print(f"# {len(zs)} bins populated in every realisation of both codes; |z| <= 2 in {within2} "
          f"({100.0 * within2 / max(1, len(zs)):.1f}%), rms z {out['rms_z_bins'] or float('nan'):.2f}")
    print(f"# {'quantity':<16} {'shear3d':>18} {'LAMMPS':>18} {'z':>7}   (n = {n_ours} / {n_lmp}; errors: "
          f"{'sem over realisations' if min(n_ours, n_lmp) >= 2 else 'within-run where n = 1'})")
    headline = {}
    max_z = None
    for key, name in HEADLINE:
        qo, ql = ours["numbers"][key], lmp["numbers"][key]
        mo, ml = qo["mean"], ql["mean"]
        eo = error_of(mo, qo["sem"], qo["n"], qo["within"])
        el = error_of(ml, ql["sem"], ql["n"], ql["within"])
        z = None
        if None not in (mo, ml, eo, el) and math.hypot(eo, el) > 0:
            z = (mo - ml) / math.hypot(eo, el)
            max_z = abs(z) if max_z is None else max(max_z, abs(z))
        headline[key] = {"ours": mo, "ours_err": eo, "lammps": ml, "lammps_err": el, "z": z}
        fmt = lambda m, e: "—" if m is None else (f"{m:.4f} ± {e:.4f}" if e is not None else f"{m:.4f}")
        print(f"  {name:<16} {fmt(mo, eo):>18} {fmt(ml, el):>18} {('—' if z is None else f'{z:+.2f}'):>7}")
    out["headline"] = headline
    out["max_abs_z"] = max_z
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
