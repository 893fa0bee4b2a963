#!/usr/bin/env python3
"""Whether two builds of the lattice's row kernels are the same machine code, function by function.

A bench A/B on a shared VM swings by 10-30% between runs; when a change must leave the periodic
box's hot loop alone (issue 23: walls and the Smagorinsky model are off there), the instructions
say so exactly. Compares every `collide*` and `planes_*` function of two object files (addresses,
immediates and call targets masked; the Smagorinsky flag `, false>` of the new template dropped
from names, `collide<...>` and `collide_row_aligned<...>`, so that the plain instantiations pair up).

Build an old object with the same flags as the build's (build/compile_commands.json), e.g.
  git archive REV solver | tar -x -C /tmp/old && (cd build && <the command of
  lattice/lattice_avx512.cpp with -I/tmp/old/solver, -c /tmp/old/solver/..., -o /tmp/old.o>)
Run: python3 reports/analysis/kernel_code_diff.py /tmp/old.o build/solver/CMakeFiles/slurry_core.dir/lattice/lattice_avx512.cpp.o
"""
import re
import subprocess
import sys


def functions(path):
    txt = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", path], capture_output=True, text=True, check=True).stdout
    out, cur = {}, None
    for line in txt.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            name = re.sub(r"collide<(\w+), (\w+), false>", r"collide<\1, \2>", m.group(1))
            name = re.sub(r"collide_row_aligned<(\w+), (\w+), (\w+), false>", r"collide_row_aligned<\1, \2, \3>", name)
            cur = name if ("collide" in name or "planes" in name) else None
            if cur:
                out[cur] = []
        elif cur and line.strip():
            ins = line.split(":", 1)[-1].strip()
            out[cur].append(re.sub(r"0x[0-9a-f]+|<[^>]*>|\b[0-9a-f]{3,}\b", "X", ins))
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    old, new = functions(sys.argv[1]), functions(sys.argv[2])
    for name, ins in old.items():
        verdict = "missing" if name not in new else ("same" if new[name] == ins else "DIFFERENT")
        print(f"{verdict:9s} {len(ins):5d} -> {len(new.get(name, [])):5d} instructions  {name[:90]}")
    for name, ins in new.items():  # functions only the new object has ("missing" ones may be inlined into these)
        if name not in old:
            print(f"{'new':9s} {0:5d} -> {len(ins):5d} instructions  {name[:90]}")


if __name__ == "__main__":
    main()
