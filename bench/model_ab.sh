#!/usr/bin/env bash
# Issue 21's before/after table: the base case (phi 0.35, d = Delta) at lambda/d {1, 1.5, 2, 3, inf}
# over several seeds, 150 d/u_inf each, averages over the second half (t >= 75 d/u_inf), with the
# liquid mass drift and the largest overlap. Usage: bench/model_ab.sh SLURRY_BINARY OUT_DIR [--set ...]
# Prints one CSV line per run: lambda_over_d,seed,us,us_seen,ux,uy,uz,upx,upy,upz (all over u_inf),
# mass_drift (dimensionless, end/start - 1), max_overlap_d (over d), u_inf_lattice, wall_s.
set -euo pipefail
bin=$1; out=$2; shift 2
spec="$(dirname "$0")/../campaigns/specs/base_case_run.yaml"
mkdir -p "$out"
echo "lambda_over_d,seed,us,us_seen,ux,uy,uz,upx,upy,upz,mass_drift,max_overlap_d,u_inf_lattice,wall_s"
for lam in ${LAMBDAS:-1.0 1.5 2.0 3.0 inf}; do
  for seed in ${SEEDS:-1 2 3}; do
    d="$out/l${lam}_s${seed}"; rm -rf "$d"
    t0=$(date +%s.%N)
    "$bin" run "$spec" --out "$d" --set numerics.lambda_over_d=$lam --set run.seed=$seed \
      --set run.duration=${DURATION:-150} --set run.restart_every=50 "$@" > "$d.log" 2>&1
    t1=$(date +%s.%N)
    u=$(grep -o 'derived:.*' "$d/spec.yaml" | grep -o 'u_inf_lattice: [0-9.e-]*' | awk '{print $2}')  # the velocity it ran at
    "$bin" series "$d" --csv | python3 -c "
import sys, csv
rows = list(csv.DictReader(sys.stdin)); T = float(rows[-1]['t'])
w = [r for r in rows if float(r['t']) >= T / 2]
m = lambda k: sum(float(r[k]) for r in w) / len(w)
keys = ['us','us_seen','ux','uy','uz','upx','upy','upz']
drift = float(rows[-1]['liquid_mass']) - 1.0
ov = max(float(r['max_overlap_d']) for r in rows)
print('$lam,$seed,' + ','.join(f'{m(k):.4f}' for k in keys) + f',{drift:.2e},{ov:.4f},$u,{$t1-$t0:.1f}')"
  done
done
