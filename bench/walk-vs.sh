#!/usr/bin/env bash
# Side-by-side `lintel bench walk`: this checkout against another commit (default: the one issue 12 measured from),
# in one run, on one world. Builds both -c Release (the other from a temporary git worktree), writes the sample world
# once with this checkout, then runs the two in turn, A B A B …, and prints each pair's ratio and the median ratio.
# Ratios pair by pair hold when the machine's speed drifts; quote the median.
#
#   bench/walk-vs.sh [BASE_COMMIT] [PAIRS] [SECONDS]
set -euo pipefail
base=${1:-644e121}
pairs=${2:-9}
seconds=${3:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/base-src" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT

echo "== building $base (worktree $work/base-src) and this checkout ($(git -C "$root" rev-parse --short HEAD)), Release"
git -C "$root" worktree add --detach "$work/base-src" "$base" >/dev/null 2>&1
dotnet build -c Release -f net10.0 "$work/base-src/src/Lintel.Cli" -o "$work/base" >"$work/build-base.log" 2>&1 || { tail -20 "$work/build-base.log"; exit 1; }
dotnet build -c Release -f net10.0 "$root/src/Lintel.Cli" -o "$work/head" >"$work/build-head.log" 2>&1 || { tail -20 "$work/build-head.log"; exit 1; }
dotnet build-server shutdown >/dev/null 2>&1 || true

"$work/head/lintel" world build --out "$work/world" >/dev/null
rate() {
  local out
  out=$("$1/lintel" bench walk --world "$work/world" --seconds "$seconds" --json) || { echo "$1/lintel bench walk failed" >&2; return 1; }
  tr -d ' \n' <<<"$out" | sed -E 's/.*"transitionsPerSecond":([0-9.]+).*"bytesPerTransition":([0-9.]+).*/\1 \2/'; echo
}

printf '%-5s %14s %14s %8s %s\n' pair "base t/s" "head t/s" ratio "bytes/transition (base, head)"
ratios=()
for i in $(seq 1 "$pairs"); do
  read -r b bb < <(rate "$work/base")
  read -r h hb < <(rate "$work/head")
  r=$(awk -v h="$h" -v b="$b" 'BEGIN { printf "%.3f", h / b }')
  ratios+=("$r")
  printf '%-5s %14s %14s %8s %s, %s\n' "$i" "$b" "$h" "$r" "$bb" "$hb"
done
median=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }')
echo "median ratio head/base: $median over $pairs pairs of ${seconds} s (base $base)"
