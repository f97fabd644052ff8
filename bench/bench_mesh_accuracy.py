#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Mesh accuracy benchmark, the solver half: k_eff by dolfinx on the meshes bench_mesh_accuracy wrote.

For each FOLDER (written by `bench_mesh_accuracy sc|rsa ...`): dolfinx P1 conduction with a DG0
conductivity per cell tag, T = 1 / 0 on x_min / x_max (tests/python/mesh_keff_compare.py), and
for the simple cubic array the relative error against the reference of
tests/python/sc_array_reference.py (1.531693 +/- 4.5e-5 at volume fraction 0.2, contrast 10).
Prints one markdown row per folder and, with --csv FILE, appends a CSV row.

Usage: bench_mesh_accuracy.py [--csv FILE] [--label TEXT] FOLDER...
"""
import argparse
import os
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tests" / "python"))
from mesh_keff_compare import dolfinx_keff, expected  # noqa: E402

# tests/python/sc_array_reference.py --fraction 0.2 --contrast 10 --size 0.08 (P2, curved, Richardson).
SC_REFERENCE = 1.531693


def run_figures(folder):
    return dict(line.split() for line in (folder / "run.txt").read_text().split("\n") if line)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--csv")
    parser.add_argument("--label", default="")
    parser.add_argument("folders", nargs="+")
    args = parser.parse_args()
    print("| label | case | h | el./circle | tets | CPU (s) | k_eff | k_eff error | particle vol. err | interface area err | min dihedral (deg) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name in args.folders:
        folder = pathlib.Path(name)
        run = run_figures(folder)
        exp = expected(folder)
        conductivity = {int(k): v for k, v in exp["conductivity"].items()}
        k = dolfinx_keff(folder, conductivity, exp)
        error = k / SC_REFERENCE - 1 if run["kind"] == "sc" else float("nan")
        volume_error = float(run["volume_error_1"])
        row = [args.label or f"grading {run.get('interface_grading', '?')} conserve {run.get('conserve_particle_volume', '0')}", run["kind"], f"{float(run['h']):.4f}", run["elements_per_circle"], run["tets"],
               f"{float(run['cpu_s']):.1f}", f"{k:.6f}", f"{error:+.4e}", f"{volume_error:+.4e}",
               f"{float(run['interface_area_error']):+.4e}", f"{float(run['min_dihedral_deg']):.2f}"]
        print("| " + " | ".join(row) + " |", flush=True)
        if args.csv:
            new = not os.path.exists(args.csv) or os.path.getsize(args.csv) == 0
            with open(args.csv, "a") as f:
                if new:
                    f.write("label,case,h,elements_per_circle,tets,cpu_s,k_eff,k_eff_error,particle_volume_error,"
                            "interface_area_error,min_dihedral_deg,load_average_1min\n")
                f.write(",".join(row + [f"{os.getloadavg()[0]:.1f}"]) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
