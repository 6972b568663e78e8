#!/usr/bin/env bash
# Side-by-side `lintel bench pview`: this checkout (its working tree) against another commit (default: main), view by
# view, on one world (the sample world with the 32×32 grid). Builds both -c Release -f net10.0 into separate folders
# (the other from `git archive`, so no git worktree is made), then runs ROUNDS rounds; in each round every view is
# measured by the base and by this checkout one right after the other, the order swapped every round, so a shared VM's
# drift reaches both alike. Prints every run, then per view the median over the rounds of each build's median and
# p99 (µs), its bytes per traversal, head/base of those medians, and the median of the rounds' own head/base ratios
# (each round's two runs are seconds apart, so that one is the steadier). Reports the load average before and after.
#
#   bench/pview-vs.sh [BASE_COMMIT] [ROUNDS]
#
# BASE_BIN=DIR / HEAD_BIN=DIR use builds already made (folders holding `lintel`); WORLD=DIR a world already built.
set -euo pipefail
base=${1:-main}
rounds=${2:-5}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [[ -z ${BASE_BIN:-} ]]; then
  echo "== building $base (git archive) Release"
  mkdir -p "$work/base-src"
  git -C "$root" archive "$base" | tar -x -C "$work/base-src"
  dotnet build -c Release -f net10.0 "$work/base-src/src/Lintel.Cli" -o "$work/base" >"$work/build-base.log" 2>&1 || { tail -20 "$work/build-base.log"; exit 1; }
  BASE_BIN=$work/base
fi
if [[ -z ${HEAD_BIN:-} ]]; then
  echo "== building this checkout ($(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ', with uncommitted changes')) Release"
  dotnet build -c Release -f net10.0 "$root/src/Lintel.Cli" -o "$work/head" >"$work/build-head.log" 2>&1 || { tail -20 "$work/build-head.log"; exit 1; }
  HEAD_BIN=$work/head
fi
if [[ -z ${WORLD:-} ]]; then
  "$HEAD_BIN/lintel" world build --grid 32 --out "$work/world" >/dev/null
  WORLD=$work/world
fi
views=${VIEWS:-"cottage-door-from-inside inn-two-doorways cellar-up-stairs mansion-basement dungeon-hall grid-middle cottage-door-from-street grove-from-street"}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
# "median p99 bytes" from a `bench pview --json` answer.
measure() {
  "$1/lintel" bench pview --world "$WORLD" --view "$2" --json | tr -d ' \n' |
    sed -E 's/.*"medianMicroseconds":([0-9.]+).*"p99Microseconds":([0-9.]+).*"bytesPerTraversal":([0-9.]+).*/\1 \2 \3/'
  echo
}
printf '%-5s %-26s %-4s %9s %9s %6s\n' round view who "median" "p99" bytes >"$work/runs"
for r in $(seq 1 "$rounds"); do
  for v in $views; do
    if ((r % 2)); then order="base head"; else order="head base"; fi
    for who in $order; do
      if [[ $who == base ]]; then bin=$BASE_BIN; else bin=$HEAD_BIN; fi
      read -r med p99 bytes < <(measure "$bin" "$v")
      printf '%-5s %-26s %-4s %9s %9s %6s\n' "$r" "$v" "$who" "$med" "$p99" "$bytes" >>"$work/runs"
    done
  done
done
cat "$work/runs"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
printf '%-26s %12s %12s %12s %12s %10s %7s %11s\n' view "base median" "head median" "base p99" "head p99" "bytes b/h" "ratio" "pair ratio"
for v in $views; do
  awk -v v="$v" '
    function med(a, n,   i, j, t) { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      return (n % 2) ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
    NR > 1 && $2 == v { if ($3 == "base") { bm[++nb] = $4; bp[nb] = $5; bb = $6; br[$1] = $4 } else { hm[++nh] = $4; hp[nh] = $5; hb = $6; hr[$1] = $4 } }
    END { for (r in br) pr[++np] = hr[r] / br[r]
      b = med(bm, nb); h = med(hm, nh); printf "%-26s %12.2f %12.2f %12.2f %12.2f %5s/%-4s %7.2f %11.2f\n", v, b, h, med(bp, nb), med(hp, nh), bb, hb, h / b, med(pr, np) }' "$work/runs"
done
