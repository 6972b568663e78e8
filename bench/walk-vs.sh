#!/usr/bin/env bash
# Side-by-side `lintel bench walk`: this checkout against another commit (default: the one issue 12 measured from),
# in one run, on one world. Builds both -c Release (the other from a temporary git worktree), writes the sample world
# once with this checkout, then measures the two in pairs and prints each pair's ratio and the median ratio.
#
#   bench/walk-vs.sh [BASE_COMMIT] [PAIRS] [SECONDS] [MODE]
#
# MODE interleaved (the default): the two builds of a pair run at the same time, but never both at once — each is
# stopped (SIGSTOP) while the other runs, turn and turn about every 50 ms, until both have measured SECONDS of wall
# time. Each gets every other slice of the same stretch of machine, so a VM whose speed drifts by ±30 % within
# minutes slows both alike; the pair's ratio is the ratio of their transitions per second (each counts its stopped
# slices as time, so each measures half speed: only the ratio means anything). When one finishes first, the other
# still runs only every other slice. The first slice goes to the base in odd pairs, to this checkout in even ones.
#
# MODE alternate: one after the other, A B A B … (each at full speed; ratios are at the mercy of the drift between
# runs). Running both at once without stopping one is no measure on a 2-core VM: they slow each other down threefold.
set -euo pipefail
base=${1:-644e121}
pairs=${2:-9}
seconds=${3:-10}
mode=${4:-interleaved}
slice=0.05
case "$mode" in interleaved | alternate) ;; *) echo "walk-vs.sh: MODE must be interleaved or alternate, not '$mode'" >&2; exit 2 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/base-src" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT

echo "== building $base (worktree $work/base-src) and this checkout ($(git -C "$root" rev-parse --short HEAD)), Release"
git -C "$root" worktree add --detach "$work/base-src" "$base" >/dev/null 2>&1
dotnet build -c Release -f net10.0 "$work/base-src/src/Lintel.Cli" -o "$work/base" >"$work/build-base.log" 2>&1 || { tail -20 "$work/build-base.log"; exit 1; }
dotnet build -c Release -f net10.0 "$root/src/Lintel.Cli" -o "$work/head" >"$work/build-head.log" 2>&1 || { tail -20 "$work/build-head.log"; exit 1; }
dotnet build-server shutdown >/dev/null 2>&1 || true

"$work/head/lintel" world build --out "$work/world" >/dev/null

# "transitions/s bytes/transition" from a `bench walk --json` output file.
parse() {
  tr -d ' \n' <"$1" | sed -E 's/.*"transitionsPerSecond":([0-9.]+).*"bytesPerTransition":([0-9.]+).*/\1 \2/'
  echo
}

# exec: in the background, $! is then the walk itself, which SIGSTOP must reach (not a subshell waiting on it).
walk() { exec "$1/lintel" bench walk --world "$work/world" --seconds "$seconds" --json >"$2"; }

# A process that has exited but not been waited for is a zombie: kill -0 still finds it.
running() { [[ -r /proc/$1/stat ]] && [[ $(cut -d' ' -f3 "/proc/$1/stat") != Z ]]; }

# Runs the two builds interleaved, first slice to $1; their outputs go to $work/$1.json and $work/$2.json.
interleave() {
  local first=$1 second=$2 pids p
  (walk "$work/$first" "$work/$first.json") & pids=($!)
  kill -STOP "${pids[0]}" 2>/dev/null || true
  (walk "$work/$second" "$work/$second.json") & pids+=($!)
  kill -STOP "${pids[1]}" 2>/dev/null || true
  while running "${pids[0]}" || running "${pids[1]}"; do
    for p in "${pids[@]}"; do
      if running "$p"; then
        kill -CONT "$p" 2>/dev/null || true
        sleep "$slice"
        kill -STOP "$p" 2>/dev/null || true
      else
        sleep "$slice" # keep the survivor's share at one slice in two
      fi
    done
  done
  wait "${pids[0]}" || { echo "$first bench walk failed" >&2; return 1; }
  wait "${pids[1]}" || { echo "$second bench walk failed" >&2; return 1; }
}

printf '%-5s %14s %14s %8s %s\n' pair "base t/s" "head t/s" ratio "bytes/transition (base, head)"
ratios=()
for i in $(seq 1 "$pairs"); do
  if [[ $mode == interleaved ]]; then
    if ((i % 2)); then interleave base head; else interleave head base; fi
  else
    (walk "$work/base" "$work/base.json")
    (walk "$work/head" "$work/head.json")
  fi
  read -r b bb < <(parse "$work/base.json")
  read -r h hb < <(parse "$work/head.json")
  r=$(awk -v h="$h" -v b="$b" 'BEGIN { printf "%.3f", h / b }')
  ratios+=("$r")
  printf '%-5s %14s %14s %8s %s, %s\n' "$i" "$b" "$h" "$r" "$bb" "$hb"
done
median=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }')
echo "median ratio head/base: $median over $pairs $mode pairs of ${seconds} s (base $base)"
