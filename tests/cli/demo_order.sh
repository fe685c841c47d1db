#!/usr/bin/env bash
# capsize demo --quick with stdout and stderr in one file that is not a terminal (issue 7, item 4:
# progress lines must not interleave badly with the report lines). Usage: demo_order.sh CAPSIZE
# OUTDIR. Criteria: each analysis's final progress line ("capsize: NAME: N of N done in ...")
# comes after its own "capsize: report: NAME (" line and before the next analysis's; the last
# stdout lines (the outputs and "Report: ... (open it in a browser)") come after every stderr line.
set -euo pipefail
capsize=$1; out=$2
rm -rf "$out"
CAPSIZE_PROGRESS=lines CAPSIZE_PROGRESS_INTERVAL=0 "$capsize" demo --quick --out "$out" > "$out.log" 2>&1
python3 - "$out.log" <<'PY'
import re, sys
lines = open(sys.argv[1], encoding='utf-8').read().splitlines()
starts = [(i, m.group(1)) for i, l in enumerate(lines) if (m := re.match(r'capsize: report: ([a-z-]+) \(', l))]
assert len(starts) == 6, starts
done = {m.group(1): i for i, l in enumerate(lines) if (m := re.match(r'capsize: ([a-z-]+): \d+ of \d+ done in', l))}
assert 'broaching-map' in done and 'gz' in done, done
bounds = [i for i, _ in starts[1:]] + [next(i for i, l in enumerate(lines) if l.startswith('capsize: report: wrote'))]
for (start, name), end in zip(starts, bounds):
    if name in done:
        assert start < done[name] < end, f"{name}: done line {done[name]} outside its analysis [{start}, {end}]"
last_err = max(i for i, l in enumerate(lines) if l.startswith('capsize: '))
first_out = next(i for i, l in enumerate(lines) if l.startswith('capsize demo finished'))
assert last_err < first_out, f"stderr line {last_err} after the stdout report lines ({first_out})"
assert re.match(r'Report: .*report\.html \(open it in a browser\)$', lines[-1]), lines[-1]
print(f"demo order ok: {len(lines)} lines, {len(done)} progress endings in place")
PY
