#!/usr/bin/env python3
"""Compare two capsize CSV outputs row by row (cfd_mpi.sh, cfd_resume.sh).

Usage: cfd_compare_csv.py A.csv B.csv TOL LABEL MIN_ROWS. Exit 0 when both have the same number
of rows (more than MIN_ROWS) and every value differs by less than TOL; prints the worst.
Imported (cfd_open_side_3d.sh, cfd_body_3d.sh): table(path) reads a CSV into its column names
and its rows of numbers."""
import csv
import sys


def table(path):
    """Column names and numeric rows of a capsize CSV (the '#' units line skipped)."""
    rows = [r for r in csv.reader(open(path)) if r and not r[0].startswith('#')]
    return rows[0], [list(map(float, r)) for r in rows[1:]]


def main():
    a, b = table(sys.argv[1])[1], table(sys.argv[2])[1]
    tol, label, min_rows = float(sys.argv[3]), sys.argv[4], int(sys.argv[5])
    assert len(a) == len(b) and len(a) > min_rows, f"{label}: row counts differ: {len(a)} vs {len(b)}"
    worst = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
    print(f"{label}: {len(a)} rows, max difference {worst:.3g}")
    sys.exit(0 if worst < tol else 1)


if __name__ == "__main__":
    main()
