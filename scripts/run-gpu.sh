#!/usr/bin/env bash
# The GPU measurement of the attrblocks bundle (scripts/gpu-bundle puts this file at its top):
#
#   ./run-gpu.sh [--quick] RESULTS_DIR
#
# Runs from the unpacked bundle with its own library path and a bare environment (only PATH, the library
# path and AB_EGL_DEVICE=1, so that an EGL GPU device wins over Mesa's llvmpipe; RUN_GPU_LIBS, when set, is
# put before the bundle's lib/ for GL loader libraries carried to a machine that lacks them). Prints and
# records the GL vendor, renderer and version, then measures (each step under its own time limit; a step
# that fails is recorded and the next one runs):
#   frames    BM_RenderFrame at 1920x1080 and 3840x2160, interpolated / exact float / exact double, on the
#             rational torus, an irregular Catmull-Clark surface and a CAD part, beside the bare fill, and
#             BM_ViewerFrame (the viewer's loop headless: orbiting camera, crawling lenses)
#   accuracy  compute-shader error of every attribute in float and double against the CPU, 1000 points per
#             surface kind
#   render    one PNG through the attrblocks CLI (the product binary works on this machine)
# and writes RESULTS_DIR/results.json and RESULTS_DIR/results.md. Whole run: at most 6 minutes; --quick
# (one short run per case, without the irregular subdivision surface's exact 4K frames): under 3 minutes
# on llvmpipe. Exit status 0 when every step passed, 1 when
# one failed (the results still hold the others).
set -u
here=$(cd "$(dirname "$0")" && pwd)
if [ "${AB_RUN_GPU_BARE:-}" != 1 ]; then
  libs=$here/lib
  [ -n "${RUN_GPU_LIBS:-}" ] && libs=$RUN_GPU_LIBS:$libs
  exec env -i PATH=/usr/bin:/bin LD_LIBRARY_PATH="$libs" AB_EGL_DEVICE=1 AB_RUN_GPU_BARE=1 \
    /bin/bash "$here/run-gpu.sh" "$@"
fi
quick=0
[ "${1:-}" = --quick ] && { quick=1; shift; }
[ $# -eq 1 ] || { echo "usage: run-gpu.sh [--quick] RESULTS_DIR" >&2; exit 2; }
mkdir -p "$1" || exit 2
results=$(cd "$1" && pwd)
bench=$here/bin/attrblocks_bench
failures=()
step() {  # step NAME SECONDS COMMAND...: runs it under a time limit, its output in RESULTS_DIR/NAME.log
  local name=$1 limit=$2 rc
  shift 2
  echo "== $name (limit ${limit}s)"
  timeout -k 5 "$limit" "$@" >"$results/$name.log" 2>&1
  rc=$?
  tail -n 40 "$results/$name.log"
  echo
  eval "status_$name=$rc"
  if [ "$rc" != 0 ]; then
    [ "$rc" = 124 ] && failures+=("$name: over its ${limit} s limit") || failures+=("$name: exit status $rc")
    echo "== $name FAILED (status $rc)"
  fi
}
start=$(date +%s)

step gl 15 "$bench" --gl-info "$results/gl.json"
if [ "$quick" = 1 ]; then
  # One short run per case, and not the two slowest (on llvmpipe: 10-20 s a frame, the patch table's
  # exact evaluation at 4K); the full run has them.
  timing=(--benchmark_min_time=0.01 --benchmark_filter=-subdiv_irregular/3840x2160/exact:1)
  frames_limit=150
else
  timing=(--benchmark_min_time=0.3 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true)
  frames_limit=290
fi
step frames "$frames_limit" "$bench" --gpu-suite --data "$here/data" --results-md "$results/frames.md" \
  --benchmark_out="$results/frames.json" --benchmark_out_format=json "${timing[@]}"
step accuracy 40 "$bench" --accuracy "$results" --data "$here/data"
step render 15 "$here/bin/attrblocks" render "$here/data/torus.obj" -o "$results/torus.png" --width 640 \
  --height 480 -v
elapsed=$(($(date +%s) - start))

# results.json: the GL strings, the frames (Google Benchmark's JSON), the accuracy table and the failures.
json_or_null() { if [ -s "$1" ]; then cat "$1"; else echo null; fi; }
{
  echo "{\"quick\": $([ "$quick" = 1 ] && echo true || echo false), \"seconds\": $elapsed,"
  echo " \"date\": \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\", \"host_cpus\": $(nproc),"
  echo " \"commit\": \"$(cat "$here/COMMIT" 2>/dev/null || echo unknown)\","
  echo " \"gl\": $(json_or_null "$results/gl.json"),"
  # Google Benchmark writes its JSON at the end: a frames step that was killed leaves a partial file.
  if [ "$status_frames" = 0 ]; then echo " \"frames\": $(json_or_null "$results/frames.json"),"; else echo ' "frames": null,'; fi
  echo " \"accuracy\": $(json_or_null "$results/accuracy.json"),"
  printf ' "failures": ['
  sep=""
  for f in "${failures[@]+"${failures[@]}"}"; do printf '%s"%s"' "$sep" "${f//\"/\'}"; sep=", "; done
  echo "]}"
} >"$results/results.json"

# results.md: ready for BENCHMARKS.md.
gl() { sed -n "s/.*\"$1\": \"\([^\"]*\)\".*/\1/p" "$results/gl.json" 2>/dev/null; }
{
  echo "### GPU bundle run, $(date -u +%Y-%m-%d), $(gl renderer)"
  echo
  echo "GL vendor: $(gl vendor); renderer: $(gl renderer); version: $(gl version). Commit $(cat "$here/COMMIT" 2>/dev/null)," \
    "$(nproc) CPU cores, $([ "$quick" = 1 ] && echo "--quick (one short run per case)" || echo "median of 3 runs of at least 0.3 s"), ${elapsed} s in all."
  echo
  if [ -s "$results/frames.md" ]; then cat "$results/frames.md"; else echo "(no frame results)"; fi
  echo
  echo "Compute-shader accuracy: max over 1000 random points per surface of |GPU - CPU| / the attribute's scale:"
  echo
  if [ -s "$results/accuracy.md" ]; then cat "$results/accuracy.md"; else echo "(no accuracy results)"; fi
  if [ ${#failures[@]} -gt 0 ]; then
    echo
    echo "Failed steps: $(printf '%s; ' "${failures[@]}")"
  fi
} >"$results/results.md"
echo "== results: $results/results.md, $results/results.json (${elapsed} s)"
[ ${#failures[@]} -eq 0 ]
