#!/usr/bin/env bash
# CTest gpu_bundle.quick_run (label gpu_bundle): packs this build's binaries into the GPU bundle
# (scripts/gpu-bundle --reuse: no second build), unpacks it into an empty folder, checks with ldd that every
# library the bundled binaries load comes from the bundle's lib/ or is one the bundle leaves to the machine
# (its system-libs.regex), and runs `run-gpu.sh --quick` there with `env -i PATH=/usr/bin:/bin`, which must
# pass every step and write results.json and results.md with measured frames and an accuracy table.
#   tests/bundle/bundle_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$src/scripts/gpu-bundle" --reuse "$build" --fast "$work/out"
size=$(stat -c %s "$work/out/attrblocks-gpu.tar.xz")
[ "$size" -le $((48 * 1024 * 1024)) ] || { echo "bundle is $size bytes, over 48 MiB"; exit 1; }
mkdir "$work/unpacked"
tar -C "$work/unpacked" -xJf "$work/out/attrblocks-gpu.tar.xz"
[ "$(ls "$work/unpacked")" = attrblocks-gpu ] || { echo "the bundle does not unpack to one folder"; exit 1; }
root=$work/unpacked/attrblocks-gpu
system=$(cat "$root/system-libs.regex")
bad=0
for b in "$root"/bin/* "$root"/lib/*; do
  while read -r soname arrow path _; do
    [ "$arrow" = "=>" ] || continue
    [ "$path" = not ] || path=$(realpath -m "$path")
    case "$path" in
      "$root"/lib/*) ;;
      not) echo "$b: $soname not found"; bad=1 ;;
      *) echo "$soname" | grep -Eq "$system" || { echo "$b: $soname resolves outside the bundle: $path"; bad=1; } ;;
    esac
  done < <(env -i PATH=/usr/bin:/bin ldd "$b")
done
[ "$bad" = 0 ] || exit 1
[ -n "$(ls "$root/lib")" ] || { echo "the bundle's lib/ is empty"; exit 1; }
env -i PATH=/usr/bin:/bin "$root/run-gpu.sh" --quick "$work/results"
r=$work/results
for f in results.json results.md torus.png; do [ -s "$r/$f" ] || { echo "run-gpu.sh wrote no $f"; exit 1; }; done
grep -q '"renderer": "' "$r/results.json" || { echo "results.json has no GL renderer"; exit 1; }
# Every frame case of --quick measured (a number of ms and a ratio; all but the two exact 4K frames of the
# irregular subdivision surface), none failed; the accuracy table has both precisions.
rows=$(grep -cE '^\| BM_(RenderFrame|ViewerFrame) \| [a-z0-9_]+ \| [0-9]+x[0-9]+ \| .* \| [0-9.]+ \| [0-9.]+x? \|$' "$r/results.md")
[ "$rows" -eq 24 ] || { echo "results.md has $rows measured frame rows, want 24"; cat "$r/results.md"; exit 1; }
! grep -q FAILED "$r/results.md" || { echo "a case failed"; cat "$r/results.md"; exit 1; }
[ "$(grep -cE '^\| (torus|subdiv_irregular|cad_as1_pe_203) \| (float|double) \|' "$r/results.md")" -eq 6 ] ||
  { echo "results.md lacks accuracy rows"; cat "$r/results.md"; exit 1; }
echo "bundle ok: $((size / 1024 / 1024)) MiB, $(ls "$root/lib" | wc -l) libraries"
