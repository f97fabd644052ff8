#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The mesh path on the simple cubic array converges to the independent reference (issue 6).

packforge meshes eight cells of the array (spheres of volume fraction 0.2 and conductivity 10 in
a matrix of conductivity 1, a periodic 2 x 2 x 2 box) at several element sizes h
(tests/unit/test_mesh_samples.cpp, ScArraySamples); dolfinx solves conduction on each (P1, DG0
conductivity per cell tag, T = 1 / 0 on x_min / x_max, insulated elsewhere: by the cells' mirror
symmetries the same problem as the periodic cell with a unit mean gradient); k_eff is compared
with tests/python/sc_array_reference.py, the fine P2 reference the voxel path is judged by.

The mesh's volume-conserving step (mesh/volume_conserving_surfaces.hpp) makes each sphere's
polyhedron hold the sphere's exact volume, so what is left is the P1 energy, high by O(h^2) (and
the polyhedron's shape, O(h^2) too): the error must fall at each refinement with an observed
order near 2. (Without the step the inscribed polyhedra were short of volume by O(h^2), which
lowered k_eff and cancelled part of the P1 error: +2.9e-2 .. +5.4e-3 at h = 0.2 .. 0.07.)

Usage: mesh_sc_convergence.py SC_SAMPLES_ROOT   (folders h_<h> with pack.xdmf, expected.txt, sc.txt)
Prints one line per size and a JSON summary; exit 1 when a check fails."""
import json
import math
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from mesh_keff_compare import dolfinx_keff, expected  # noqa: E402


def main():
    root = pathlib.Path(sys.argv[1])
    folders = sorted((p for p in root.iterdir() if (p / "sc.txt").exists()),
                     key=lambda p: -float(p.name[2:]))
    if len(folders) < 3:
        raise SystemExit(f"need three mesh sizes under {root}, found {len(folders)}")
    info = [dict(line.split() for line in (f / "sc.txt").read_text().split("\n") if line) for f in folders]
    fraction, contrast = float(info[0]["fraction"]), float(info[0]["contrast"])
    script = pathlib.Path(__file__).resolve().parent / "sc_array_reference.py"
    ref = json.loads(subprocess.run(["/usr/bin/python3", str(script), "--fraction", str(fraction), "--contrast",
                                     str(contrast), "--size", "0.08"], check=True, capture_output=True,
                                    text=True).stdout)
    k_ref = ref["k_eff"]
    rows = []
    for folder, meta in zip(folders, info):
        exp = expected(folder)
        conductivity = {int(k): v for k, v in exp["conductivity"].items()}
        k = dolfinx_keff(folder, conductivity, exp)
        rows.append({"h": float(meta["h"]), "tets": int(meta["tets"]), "k_eff": k, "error": (k - k_ref) / k_ref,
                     "volume_error": float(meta["mesh_particle_volume"]) / float(meta["exact_particle_volume"]) - 1,
                     "mesh_seconds": float(meta["seconds"])})
        print(f"h {rows[-1]['h']}: {rows[-1]['tets']} tets, k_eff {k:.6f}, relative error {rows[-1]['error']:+.3e}, "
              f"sphere volume error {rows[-1]['volume_error']:+.3e}")
    # Measured with the volume-conserving step (h = 0.2, 0.14, 0.1, 0.07): errors +7.1e-2, +3.8e-2,
    # +2.1e-2, +1.07e-2; observed orders 1.78, 1.73, 1.91; Richardson from 0.1 and 0.07: 6.7e-4
    # off. (Without it, inscribed: +2.9e-2, +1.8e-2, +1.05e-2, +5.4e-3, orders 1.35, 1.61, 1.86,
    # the energy and volume errors of opposite signs; Richardson 5e-4 off.)
    failures = []
    for coarse, fine in zip(rows, rows[1:]):
        order = math.log(abs(coarse["error"]) / abs(fine["error"])) / math.log(coarse["h"] / fine["h"])
        fine["observed_order"] = order
        # One-signed now (the P1 energy's): second order from the coarsest pair on.
        if not 1.5 <= order <= 2.5:
            failures.append(f"observed order {order:.2f} between h = {coarse['h']} and {fine['h']}, expected 1.5 to 2.5")
    if rows[-1]["observed_order"] < 1.5:
        failures.append(f"observed order {rows[-1]['observed_order']:.2f} on the finest pair, expected about 2")
    if abs(rows[-1]["error"]) > 1.4e-2:
        failures.append(f"finest k_eff error {rows[-1]['error']:.2e}, expected below 1.4e-2 (measured 1.07e-2 at h = 0.07)")
    # The step makes the volumes exact: the sample's sphere volume error must be round-off.
    for row in rows:
        if abs(row["volume_error"]) > 1e-6:
            failures.append(f"sphere volume error {row['volume_error']:.2e} at h = {row['h']}, expected below 1e-6")
    # Richardson with the order 2 of the asymptotic regime, from the two finest meshes.
    a, b = rows[-2], rows[-1]
    r = (a["h"] / b["h"]) ** 2
    extrapolated = b["k_eff"] + (b["k_eff"] - a["k_eff"]) / (r - 1)
    if abs(extrapolated - k_ref) > 2e-3 * k_ref:
        failures.append(f"Richardson-extrapolated k_eff {extrapolated:.6f} is not within 0.2 % of {k_ref:.6f}")
    print(json.dumps({"k_ref": k_ref, "k_ref_error_estimate": ref["error_estimate"], "extrapolated": extrapolated,
                      "rows": rows}, indent=1))
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
