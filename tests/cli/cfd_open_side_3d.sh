#!/usr/bin/env bash
# MPI and --resume with a side pressure outlet in 3D (issue 8): tests/data/cfd/open-side-3d-mpi.yaml
# (a 3D dam break towards an open x+ side) run on 2 ranks, and stopped at 0.15 s and resumed to
# 0.3 s, gives the 1-rank uninterrupted run's history.csv. Usage:
# cfd_open_side_3d.sh MPIEXEC CAPSIZE CASE WORKDIR. Criteria: every column of every row (time,
# step, front, water volume, outflow_volume, max speed) within 1e-8 (2 ranks: the pressure CG
# stops at a relative residual of 1e-9 and the AMG preconditioner differs with the
# decomposition; measured 1.1e-10 with max_dt 0.0015 s) or 1e-9 (resumed:
# the fields, the x+ face velocities and the outflow sum are restored bit for bit) of the column's
# largest magnitude; the pressure-iteration counts are left out (they differ with the
# decomposition). A missing MPI sum of the x+ face velocities or of the outflow, or a side state
# left out of the checkpoint, differs by the order of the outflow itself.
set -euo pipefail
mpiexec=$1; capsize=$2; case_file=$3; work=$4
"$(dirname "$0")/cfd_mpi_resume_runs.sh" "$mpiexec" "$capsize" "$case_file" "$work" 0.3 0.15
PYTHONPATH="$(dirname "$0")" python3 - "$work" <<'PY'
import sys
from cfd_compare_csv import table
work = sys.argv[1]
names, a = table(f"{work}/one/history.csv")
assert "outflow_volume" in names, names
out = names.index("outflow_volume"), names.index("water_volume")
assert a[-1][out[0]] > 0.05 * a[0][out[1]], f"too little water left: {a[-1][out[0]]} of {a[0][out[1]]}"
ok = True
for other, rel in (("two", 1e-8), ("split", 1e-9)):
    names_b, b = table(f"{work}/{other}/history.csv")
    assert names == names_b and len(a) == len(b) and len(a) > 50, f"{other}: {len(a)} vs {len(b)} rows"
    for c, name in enumerate(names):
        if name == "pressure_iterations": continue
        scale = max(max(abs(r[c]) for r in a), 1e-300)
        worst = max(abs(ra[c] - rb[c]) for ra, rb in zip(a, b))
        if worst > rel * scale:
            ok = False
            print(f"{other}: {name} differs by {worst:.3g} (tolerance {rel * scale:.3g})")
    worst_rel = max(max(abs(ra[c] - rb[c]) for ra, rb in zip(a, b)) / max(max(abs(r[c]) for r in a), 1e-300)
                    for c, name in enumerate(names) if name != "pressure_iterations")
    worst_out = max(abs(ra[out[0]] - rb[out[0]]) for ra, rb in zip(a, b))
    print(f"1 rank vs {other}: {len(a)} rows, outflow_volume differs by {worst_out:.3g} m^3 (up to {a[-1][out[0]]:.3g} m^3), "
          f"worst column {worst_rel:.3g} of its largest magnitude")
sys.exit(0 if ok else 1)
PY
