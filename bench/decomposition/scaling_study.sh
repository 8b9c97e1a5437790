#!/usr/bin/env bash
# Scaling of the resolved fluid's step on this machine (issue 11 item 6): 1 rank x 1 thread,
# 1 rank x 2 threads and 2 ranks x 1 thread, interleaved round after round so that a change of
# the machine's load falls on every configuration alike. Prints one JSON line per run
# (decomposed_step_bench's, with the load average before it) and a summary table on stderr:
# the median and least time per step and the speed-up of each configuration against 1 x 1.
#   bench/decomposition/scaling_study.sh --mesh-dir DIR [--rounds 3] [--steps 2]
#       [--iterations 20] [--explicit] [--cfl 100] [-- more decomposed_step_bench options]
# Default: LU-SGS at CFL 100, 20 pseudo-time iterations a step, the fluid's converged settings.
# The bench checks that every configuration ends on the same residual, bit for bit. --bind-to none:
# Open MPI binds each of up to two ranks to one core by default, which would pin the 1 x 2 run
# to a single core (ranks.cpp launches the fluid the same way).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:-$here/build}"
mesh_dir="" rounds=3 steps=2 iterations=20 implicit=(--implicit) cfl=100 extra=()
while (($#)); do
  case "$1" in
    --mesh-dir) mesh_dir="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --iterations) iterations="$2"; shift 2 ;;
    --cfl) cfl="$2"; shift 2 ;;
    --explicit) implicit=(); cfl=1; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "scaling_study.sh: unknown option '$1' (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
[[ -f "$mesh_dir/zones.json" ]] || { echo "scaling_study.sh: --mesh-dir '$mesh_dir' has no zones.json (make it with flight_mesh --output DIR)" >&2; exit 2; }
bench="$build/bench/decomposition/decomposed_step_bench"
[[ -x "$bench" ]] || { echo "scaling_study.sh: $bench is not built (ninja -C $build decomposed_step_bench)" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "scaling_study.sh: no mpirun in PATH (apt-get install openmpi-bin)" >&2; exit 2; }
root_flag=(); [[ $(id -u) == 0 ]] && root_flag=(--allow-run-as-root)
results="$(mktemp)"; trap 'rm -f "$results"' EXIT

for ((round = 1; round <= rounds; ++round)); do
  for config in "1 1" "1 2" "2 1"; do
    read -r ranks threads <<<"$config"
    load="$(cut -d' ' -f1 /proc/loadavg)"
    echo "scaling_study.sh: round $round/$rounds, $ranks rank(s) x $threads thread(s), load $load" >&2
    line="$(OMP_NUM_THREADS=$threads mpirun --oversubscribe "${root_flag[@]}" --bind-to none --mca btl self,vader -np "$ranks" \
      "$bench" --mesh-dir "$mesh_dir" --steps "$steps" --iterations "$iterations" --cfl "$cfl" "${implicit[@]}" "${extra[@]}" \
      2>/dev/null | grep '^{')"
    line="${line%\}}, \"load_before\": $load, \"round\": $round}"
    echo "$line" | tee -a "$results"
  done
done

python3 - "$results" >&2 <<'EOF'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
bits = {r["last_residual_bits"] for r in runs}
print(f"cells {runs[0]['cells']}, {runs[0]['iterations']} iterations a step"
      f" ({'LU-SGS' if runs[0]['implicit'] else 'explicit'}), loads {min(r['load_before'] for r in runs)}"
      f"-{max(r['load_before'] for r in runs)}; last residual {'the same in every run: ' + bits.pop() if len(bits) == 1 else 'DIFFERS: ' + str(bits)}")
by = {}
for r in runs:
    by.setdefault((r["ranks"], r["threads"]), []).append(r)
base = statistics.median(r["step_s"] for r in by[(1, 1)])
print("| ranks x threads | median step [s] | least [s] | interface update, median [s] | speed-up (median) | peak memory per rank [MB] |")
print("| --- | --- | --- | --- | --- | --- |")
for (n, t), rs in sorted(by.items()):
    med = statistics.median(r["step_s"] for r in rs)
    print(f"| {n} x {t} | {med:.3f} | {min(r['step_s'] for r in rs):.3f} |"
          f" {statistics.median(r['interface_update_s'] for r in rs):.3f} | {base / med:.2f} |"
          f" {max(r['max_rank_memory_MB'] for r in rs)} |")
EOF
