#!/usr/bin/env bash
# Runs ./scripts/demo (the README's first command) on an attrblocks already built in BUILD_DIR, pictures into
# a scratch directory, and checks what a newcomer reads: it ends with status 0, lists each example PNG
# exactly once, and every PNG it lists exists and is a PNG. Usage: demo_output_check.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
log="$out/demo.log"
if ! AB_DEMO_BUILD="$build" AB_OUT_DIR="$out/pictures" "$src/scripts/demo" >"$log" 2>"$out/demo.err"; then
  echo "scripts/demo failed:"; tail -20 "$out/demo.err"; exit 1
fi
status=0
scenes=0
for scene in "$src"/examples/*.scene.json; do
  name=$(basename "$scene" .scene.json)
  scenes=$((scenes + 1))
  listed=$(grep -c -x -F "$out/pictures/$name.png" "$log" || true)
  if [ "$listed" != 1 ]; then echo "$name.png is listed $listed times (expected once)"; status=1; fi
  if ! head -c 8 "$out/pictures/$name.png" 2>/dev/null | grep -q "PNG"; then
    echo "$name.png is listed but not written as a PNG"; status=1
  fi
done
pngs=$(grep -c '\.png' "$log" || true)
if [ "$pngs" != $((scenes + 1)) ]; then
  echo "the demo prints $pngs lines naming PNGs; expected $scenes scenes + 1 crawl line"; status=1
fi
[ "$status" = 0 ] && echo "demo: $scenes example PNGs listed once each, plus the crawl frames"
exit "$status"
