#!/usr/bin/env bash
# Coverage-guided fuzzing of one Lintel reader with SharpFuzz + AFL++ (see README.md).
#   fuzz/run.sh TARGET [SECONDS] [OUT]      e.g. fuzz/run.sh record 3600
# Needs afl-fuzz (Debian: apt-get install afl++) and the SharpFuzz.CommandLine tool (installed here on first use).
set -euo pipefail
target=${1:?usage: fuzz/run.sh TARGET [SECONDS] [OUT]}
seconds=${2:-600}
here=$(cd "$(dirname "$0")" && pwd)
out=${3:-/tmp/lintel-fuzz/$target}
build=${LINTEL_FUZZ_BUILD:-/tmp/lintel-fuzz/build}
tool=${SHARPFUZZ_TOOL:-/tmp/lintel-fuzz/sharpfuzz-tool}

command -v afl-fuzz >/dev/null || { echo "fuzz/run.sh: afl-fuzz not found (apt-get install afl++)"; exit 1; }
[ -x "$tool/sharpfuzz" ] || dotnet tool install --tool-path "$tool" SharpFuzz.CommandLine --version 2.3.0
# The assemblies whose branches the fuzzer should see (not the harness, not the BCL). The build is reused until this
# list changes; delete $build after changing Lintel's code.
instrument="Lintel.Dat Lintel.World Lintel.Physics Lintel.Scenarios Lintel.Authoring Lintel.Viewer lintel"
if [ "$(cat "$build/.instrumented" 2>/dev/null)" != "$instrument" ]; then
  # A fresh folder: publishing over instrumented assemblies would keep them, and instrumenting twice fails.
  rm -rf "$build.new"
  dotnet publish "$here/Lintel.Fuzz" -c Release -o "$build.new" --nologo -v q
  for dll in $instrument; do
    "$tool/sharpfuzz" "$build.new/$dll.dll"
  done
  echo "$instrument" > "$build.new/.instrumented"
  rm -rf "$build" && mv "$build.new" "$build"
fi
mkdir -p "$out"
# Resume if the output folder has a queue, else start from the committed corpus.
input="$here/corpus/$target"
[ -d "$out/default/queue" ] && input=-
export AFL_NO_AFFINITY=1 AFL_SKIP_BIN_CHECK=1 AFL_NO_UI=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_SKIP_CPUFREQ=1
dict=()
[ -f "$here/dict/$target.dict" ] && dict=(-x "$here/dict/$target.dict")
exec afl-fuzz -i "$input" -o "$out" -m none -t 2000 -V "$seconds" "${dict[@]}" -- dotnet "$build/lintel-fuzz.dll" "$target"
