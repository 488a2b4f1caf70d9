#!/usr/bin/env python3
"""Turns attrblocks_bench JSON output into BENCHMARKS.md and gnuplot PNGs under docs/benchmarks/.

Used by scripts/bench; also `bench_report.py --probe-egl` lists the EGL devices and exits 0 when one of them
is an NVIDIA GPU (EGL_NV_device_cuda), 1 otherwise.

Benchmark names follow BM_<Case>/<impl>/<key>:<value>/.../real_time with impl `ours` or `occt`; with
--benchmark_repetitions the median aggregate is used.
"""
import argparse
import ctypes
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections import defaultdict

# Floating-point operations of one bicubic rational point on the scattered path, counted from
# geometry/nurbs/internal/nurbs_batch_kernels.inc (multiplications, additions, divisions and square roots, one each):
# basis functions with first and second derivatives 2 x 110, the control points relative to their block's first
# point 16 x 3 x 2 (w P - w o of a rational surface), tensor product 16 x 3 x 4 x 2 (u pass) + 4 x 6 x 4 x 2 (v
# pass), rational quotient rule 75 (and the origin added back, 3), attributes (lengths, normal, K, H, k1, k2) 100.
FLOPS_RANDOM_BICUBIC = 2 * 110 + 16 * 3 * 2 + 16 * 3 * 4 * 2 + 4 * 6 * 4 * 2 + 75 + 3 + 100
# Grid path, per point: v pass + quotient + attributes; the u pass and the basis are shared by a tile.
FLOPS_GRID_BICUBIC = 4 * 6 * 4 * 2 + 75 + 100


def parse_name(name):
    parts = name.split("/")
    case, impl = parts[0], parts[1] if len(parts) > 1 else ""
    params = {}
    for p in parts[2:]:
        if ":" in p:
            k, v = p.split(":", 1)
            params[k] = v
    return case, impl, params


def load(path):
    with open(path) as f:
        data = json.load(f)
    rows = []
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        if b.get("error_occurred"):
            continue
        case, impl, params = parse_name(b.get("run_name", b["name"]))
        rows.append({"case": case, "impl": impl, "params": params, "bench": b})
    return data.get("context", {}), rows


def fmt_rate(x):
    if x is None:
        return "-"
    for unit, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if x >= scale:
            return f"{x / scale:.3g} {unit}"
    return f"{x:.3g}"


def fmt_time(b):
    unit = b.get("time_unit", "ns")
    return f"{b['real_time']:.3g} {unit}"


def real_seconds(b):
    """A benchmark's real time in seconds, whatever its time unit."""
    return b["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]


def key_of(params, drop=()):
    return tuple((k, v) for k, v in params.items() if k not in drop)


def render_section(rows):
    """BM_RenderFrame frames beside the BM_RenderFrame/fill control of the same run (wall time and process
    CPU per frame, llvmpipe's threads included), and the issue-13 targets read off them."""
    fill = next((r["bench"] for r in rows if r["case"] == "BM_RenderFrame" and r["impl"] == "fill"), None)
    frames = [r for r in rows if r["case"] == "BM_RenderFrame" and r["impl"] == "ours"]
    if not fill or not frames:
        return []
    fw, fc = real_seconds(fill), fill.get("cpu_ms")
    out = ["## Frames against the fill reference (issue 13)", "",
           "1920 x 1080, torus (6720 triangles), read-back included; `fill` is two full-screen triangles with 16 "
           "varyings read back the same way, in the same run. cpu is the process CPU per frame (llvmpipe's "
           "rasterizer threads included), which load from other processes on the shared cores inflates less "
           "than the wall time.", "",
           "| mode | lens cells | wall | cpu | wall / fill | cpu / fill |", "|---|---|---|---|---|---|",
           f"| fill reference | - | {1e3 * fw:.1f} ms | {fc:.1f} ms | 1 | 1 |" if fc else f"| fill | - | {1e3 * fw:.1f} ms | - | 1 | - |"]
    worst = {}
    for r in sorted(frames, key=lambda r: (r["params"].get("exact"), r["params"].get("float"), int(r["params"].get("side", 0)))):
        p, b = r["params"], r["bench"]
        mode = "interpolated" if p.get("exact") == "0" else ("exact, float" if p.get("float") == "1" else "exact, double")
        cells = int(p.get("side", 1)) ** 2
        w, c = real_seconds(b), b.get("cpu_ms")
        rw, rc = w / fw, (c / fc if c and fc else None)
        worst.setdefault(mode, []).append((cells, rw, rc))
        out.append(f"| {mode} | {cells} | {1e3 * w:.1f} ms | {c:.1f} ms | {rw:.2f}x | " + (f"{rc:.2f}x |" if rc else "- |"))
    out += ["", "| target | measured | status |", "|---|---|---|"]
    for mode, limit in (("interpolated", 3.0), ("exact, float", 6.0), ("exact, double", 6.0)):
        if mode not in worst:
            continue
        w = max(x[1] for x in worst[mode])
        c = max((x[2] for x in worst[mode] if x[2]), default=None)
        out.append(f"| {mode} frame <= {limit:.0f}x fill | wall {w:.2f}x, cpu " + (f"{c:.2f}x" if c else "-") +
                   f" (worst of 1-16 cells) | {'met' if (c or w) <= limit else '**missed**'} (cpu) |")
        by = sorted(worst[mode])
        if len(by) > 1 and by[0][2] and by[-1][2]:
            spread = by[-1][2] / by[0][2] - 1.0
            out.append(f"| {mode}: 1 -> 16 cells within 10% | cpu {100 * spread:+.1f}% | "
                       f"{'met' if abs(spread) <= 0.10 else '**missed**'} |")
    return out + [""]


def tables(rows):
    """Markdown tables, one per case, pairing ours and occt rows with equal parameters."""
    by_case = defaultdict(dict)
    rows = [r for r in rows if r["impl"] != "fill"]  # the fill control has its own section
    for r in rows:
        by_case[r["case"]].setdefault(key_of(r["params"]), {})[r["impl"]] = r["bench"]
    out = []
    for case in sorted(by_case):
        entries = by_case[case]
        impls = sorted({i for e in entries.values() for i in e})
        has_peer = "occt" in impls
        keys = [k for k, _ in next(iter(entries))]
        head = keys + (["ours time", "ours items/s"] if "ours" in impls else ["time", "items/s"])
        if has_peer:
            head += ["occt time", "occt items/s", "ours/occt"]
        extra = sorted({c for e in entries.values() for b in e.values() for c in ("triangles", "faces")
                        if c in b})
        head += extra
        out.append(f"### {case}\n")
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        for k, e in entries.items():
            # Cases without a peer (subdivision, render, the control) have one implementation.
            o, c = e.get("ours") or next(iter(e.values())), e.get("occt")
            cells = [v for _, v in k]
            cells += [fmt_time(o) if o else "-", fmt_rate(o.get("items_per_second")) if o else "-"]
            if has_peer:
                ratio = (o["items_per_second"] / c["items_per_second"]) if o and c else None
                cells += [fmt_time(c) if c else "-", fmt_rate(c.get("items_per_second")) if c else "-",
                          f"**{ratio:.1f}x**" if ratio else "-"]
            for x in extra:
                vals = [str(int(b[x])) for b in (o, c) if b and x in b]
                cells.append(" / ".join(vals) if vals else "-")
            out.append("| " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out)


def rate(rows, case, impl, key="items_per_second", **want):
    for r in rows:
        if r["case"] == case and r["impl"] == impl and all(r["params"].get(k) == str(v) for k, v in want.items()):
            return r["bench"].get(key)
    return None


def gnuplot(script, png):
    if not shutil.which("gnuplot"):
        print("gnuplot not found: no plots", file=sys.stderr)
        return False
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return os.path.exists(png)


def write_dat(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def plots(rows, outdir):
    """PNGs under outdir (the gnuplot data files are temporary)."""
    os.makedirs(outdir, exist_ok=True)
    with tempfile.TemporaryDirectory() as datadir:
        return make_plots(rows, outdir, datadir)


def make_plots(rows, outdir, datadir):
    made = []
    term = "set terminal pngcairo size 900,560 font 'DejaVu Sans,11'\n"
    # Points per second vs degree (p = q), scattered points, one thread.
    degree_lines = []
    for d in range(1, 11):
        o = rate(rows, "BM_NurbsRandom", "ours", p=d, q=d, threads=1)
        c = rate(rows, "BM_NurbsRandom", "occt", p=d, q=d, threads=1)
        og = rate(rows, "BM_NurbsGrid", "ours", p=d, q=d, threads=1)
        cg = rate(rows, "BM_NurbsGrid", "occt", p=d, q=d, threads=1)
        if o or c:
            degree_lines.append(f"{d} {o or 'NaN'} {c or 'NaN'} {og or 'NaN'} {cg or 'NaN'}")
    if degree_lines:
        dat = os.path.join(datadir, "degree.dat")
        png = os.path.join(outdir, "points_per_second_vs_degree.png")
        write_dat(dat, degree_lines)
        if gnuplot(term + f"""set output '{png}'
set title 'Full attributes (P, D1, D2, normal, K, H, k1, k2), one thread'
set xlabel 'degree p = q (10 x 10 rational control net)'
set ylabel 'points / s'
set logscale y
set grid
set key outside right
plot '{dat}' u 1:2 w lp lw 2 pt 7 t 'ours, random points', \\
     '{dat}' u 1:4 w lp lw 2 pt 5 t 'ours, grid', \\
     '{dat}' u 1:3 w lp lw 2 pt 6 t 'OCCT, random points', \\
     '{dat}' u 1:5 w lp lw 2 pt 4 t 'OCCT, grid'
""", png):
            made.append(png)
    # Time vs problem size, log-log: random sweep (n points) and grid sweep (side^2 points).
    size_lines = defaultdict(list)
    for r in rows:
        if r["case"] in ("BM_NurbsRandomSize", "BM_NurbsGridSize"):
            b = r["bench"]
            n = int(r["params"].get("n") or int(r["params"]["side"]) ** 2)
            seconds = real_seconds(b)
            size_lines[(r["case"], r["impl"])].append((n, seconds))
    if size_lines:
        plot_cmds = []
        for (case, impl), pts in sorted(size_lines.items()):
            dat = os.path.join(datadir, f"size_{case[3:]}_{impl}.dat")
            write_dat(dat, [f"{n} {t}" for n, t in sorted(pts)])
            label = ("grid" if "Grid" in case else "random") + (", ours" if impl == "ours" else ", OCCT")
            plot_cmds.append(f"'{dat}' u 1:2 w lp lw 2 t '{label}'")
        png = os.path.join(outdir, "time_vs_problem_size.png")
        if gnuplot(term + f"""set output '{png}'
set title 'Bicubic rational 10 x 10, one thread: time per call vs points (slope 1 = linear cost)'
set xlabel 'points'
set ylabel 'seconds per call'
set logscale xy
set format x '10^{{%L}}'
set format y '10^{{%L}}'
set grid
set key left top
plot {', '.join(plot_cmds)}, 1e-7*x dt 2 lc rgb 'gray' t 'slope 1'
""", png):
            made.append(png)
    # Frame time vs attributes shown (only when render benchmarks ran).
    frame = defaultdict(list)
    for r in rows:
        if r["case"] == "BM_RenderFrame" and "side" in r["params"]:
            b = r["bench"]
            ms = 1e3 * real_seconds(b)
            mode = "exact" if r["params"].get("exact") == "1" else "interpolated"
            frame[mode].append((int(r["params"]["side"]) ** 2, ms))
    if frame:
        cmds = []
        for mode, pts in sorted(frame.items()):
            dat = os.path.join(datadir, f"frame_{mode}.dat")
            write_dat(dat, [f"{a} {t}" for a, t in sorted(pts)])
            cmds.append(f"'{dat}' u 1:2 w lp lw 2 t '{mode}'")
        png = os.path.join(outdir, "frame_time_vs_attributes.png")
        if gnuplot(term + f"""set output '{png}'
set title '1920 x 1080 frame of the torus, kr x kr lens array (llvmpipe unless run with --gpu)'
set xlabel 'lens cells (attributes shown; at most 10 distinct)'
set ylabel 'ms per frame'
set yrange [0:*]
set grid
plot {', '.join(cmds)}
""", png):
            made.append(png)
    return made


def machine():
    info = {}
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                key, _, value = line.partition(":")
                info.setdefault(key.strip(), value.strip())
    except OSError:
        pass
    model = info.get("model name", "unknown CPU")
    if "cpu family" in info:
        model += f" (family {info['cpu family']}, model {info.get('model', '?')})"
    mhz = float(info["cpu MHz"]) if "cpu MHz" in info else None
    try:
        nproc = int(subprocess.run(["nproc"], capture_output=True, text=True).stdout)
    except (OSError, ValueError):
        nproc = os.cpu_count()
    return model, mhz, nproc


def probe_egl():
    """(found_gpu, description lines) from EGL device enumeration."""
    try:
        egl = ctypes.CDLL("libEGL.so.1")
    except OSError as e:
        return False, [f"libEGL.so.1 not loadable: {e}"]
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    q = egl.eglGetProcAddress(b"eglQueryDevicesEXT")
    qs = egl.eglGetProcAddress(b"eglQueryDeviceStringEXT")
    if not q or not qs:
        return False, ["EGL has no EGL_EXT_device_enumeration"]
    query = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                             ctypes.POINTER(ctypes.c_int))(q)
    string = ctypes.CFUNCTYPE(ctypes.c_char_p, ctypes.c_void_p, ctypes.c_int)(qs)
    devices = (ctypes.c_void_p * 16)()
    count = ctypes.c_int(0)
    if not query(16, devices, ctypes.byref(count)):
        return False, ["eglQueryDevicesEXT failed"]
    found, lines = False, []
    for i in range(count.value):
        ext = (string(devices[i], 0x3055) or b"").decode()  # EGL_EXTENSIONS
        drm = string(devices[i], 0x3233) if "EGL_EXT_device_drm" in ext else None  # EGL_DRM_DEVICE_FILE_EXT
        nvidia = "EGL_NV_device_cuda" in ext
        software = "EGL_MESA_device_software" in ext
        found |= nvidia
        kind = "NVIDIA GPU" if nvidia else ("software (llvmpipe)" if software else "other")
        lines.append(f"device {i}: {kind}" + (f", {drm.decode()}" if drm else "") + f" [{ext}]")
    if count.value == 0:
        lines.append("no EGL devices")
    return found, lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json", nargs="?")
    ap.add_argument("--markdown", default="BENCHMARKS.md")
    ap.add_argument("--plots", default="docs/benchmarks")
    ap.add_argument("--compiler", default="")
    ap.add_argument("--load-before", default="")
    ap.add_argument("--load-after", default="")
    ap.add_argument("--command", default="")
    ap.add_argument("--notes", default="", help="file with extra Markdown appended at the end")
    ap.add_argument("--probe-egl", action="store_true")
    args = ap.parse_args()

    if args.probe_egl:
        found, lines = probe_egl()
        print("\n".join(lines))
        return 0 if found else 1

    context, rows = load(args.json)
    model, mhz, cpus = machine()
    made = plots(rows, args.plots)

    r1 = rate(rows, "BM_NurbsRandom", "ours", p=3, q=3, threads=1)
    r2 = rate(rows, "BM_NurbsRandom", "ours", p=3, q=3, threads=2)
    c1 = rate(rows, "BM_NurbsRandom", "occt", p=3, q=3, threads=1)
    g1 = rate(rows, "BM_NurbsGrid", "ours", p=3, q=3, threads=1)
    g2 = rate(rows, "BM_NurbsGrid", "ours", p=3, q=3, threads=2)
    gc1 = rate(rows, "BM_NurbsGrid", "occt", p=3, q=3, threads=1)
    s1 = rate(rows, "BM_ParallelControl", "spin", threads=1)
    s2 = rate(rows, "BM_ParallelControl", "spin", threads=2)
    # Work per CPU-second of the whole process: equal at 1 and 2 threads means the second thread did its
    # full share whenever it ran, i.e. the wall-clock scaling is bounded by free cores, not by the code.
    cpu = "items_per_cpu_second"
    o2 = rate(rows, "BM_NurbsRandom", "occt", p=3, q=3, threads=2)
    og1 = rate(rows, "BM_NurbsGrid", "occt", p=3, q=3, threads=1)
    og2 = rate(rows, "BM_NurbsGrid", "occt", p=3, q=3, threads=2)
    e1 = rate(rows, "BM_NurbsRandom", "ours", key=cpu, p=3, q=3, threads=1)
    e2 = rate(rows, "BM_NurbsRandom", "ours", key=cpu, p=3, q=3, threads=2)
    eg1 = rate(rows, "BM_NurbsGrid", "ours", key=cpu, p=3, q=3, threads=1)
    eg2 = rate(rows, "BM_NurbsGrid", "ours", key=cpu, p=3, q=3, threads=2)
    inv1 = rate(rows, "BM_PointInversion", "ours", n=4096, threads=1)
    invc1 = rate(rows, "BM_PointInversion", "occt", n=4096, threads=1)
    inv2 = rate(rows, "BM_PointInversion", "ours", n=4096, threads=2)
    invc2 = rate(rows, "BM_PointInversion", "occt", n=4096, threads=2)
    thr1 = rate(rows, "BM_PointInversionThroughput", "ours", n=1000000, threads=1)
    thr2 = rate(rows, "BM_PointInversionThroughput", "ours", n=1000000, threads=2)
    pick = next((r["bench"] for r in rows if r["case"] == "BM_Pick" and r["impl"] == "ours"), None)
    pick_s = real_seconds(pick) if pick else None
    ghz = (mhz or 0) / 1000
    # Peak: 2 FMA pipes of 8 doubles (AVX-512, Zen 5 class) = 32 double flops per cycle. The kernels
    # contract into FMA since issue 9 (the contract is 1e-14 relative agreement with the reference, not
    # its bits); without FMA the same 32 came from 2 multiply + 2 add pipes.
    peak = ghz * 32 * 1e9 if ghz else None

    def ratio(a, b):
        return f"{a / b:.2f}x" if a and b else "n/a"

    def met(value, target):
        return "met" if value is not None and value >= target else "**missed**"

    lines = ["# Benchmarks", "",
             "Generated by `scripts/bench` (do not edit by hand; notes live in docs/benchmarks/notes.md).", "",
             "## Machine and build", "",
             f"- CPU: {model}, {cpus} logical CPUs (nproc), {mhz:.0f} MHz nominal" if mhz else f"- CPU: {model}",
             f"- Date: {context.get('date', '?')}",
             f"- Compiler: {args.compiler or '?'}; Release (-O3), no -march (kernels dispatched at run time)",
             f"- Batch kernels in use: {context.get('batch_isa', '?')}; OpenCASCADE {context.get('occt_version', '?')}",
             f"- Google Benchmark library build: {context.get('library_build_type', '?')} (Debian package; the "
             "timing loop only)",
             f"- Load average before / after the run: {args.load_before} / {args.load_after}",
             f"- Command: `{args.command}`" if args.command else "", "",
             "## Targets (issue 6)", "",
             "| target | measured (bicubic rational 10 x 10) | status |", "|---|---|---|",
             f"| >= 5x OCCT points/s per core, random points | {ratio(r1, c1)} ({fmt_rate(r1)} vs {fmt_rate(c1)} "
             f"points/s, 1 thread) | {met(r1 / c1 if r1 and c1 else None, 5)} |",
             f"| >= 20x OCCT on grids | {ratio(g1, gc1)} ({fmt_rate(g1)} vs {fmt_rate(gc1)}, 1 thread) | "
             f"{met(g1 / gc1 if g1 and gc1 else None, 20)} |",
             f"| >= 1.8x from 1 to 2 threads (random) | {ratio(r2, r1)} | {met(r2 / r1 if r1 and r2 else None, 1.8)} |",
             f"| (same, grid) | {ratio(g2, g1)} | {met(g2 / g1 if g1 and g2 else None, 1.8)} |",
             f"| (control: a trivially parallel spin loop in the same run) | {ratio(s2, s1)} | what the machine "
             "allowed |",
             f"| (control: OCCT's own 1 -> 2 thread scaling, random, grid) | {ratio(o2, c1)}, {ratio(og2, og1)} | "
             "compute-bound peer |",
             f"| (points per process CPU-second, 2 threads / 1 thread: random, grid) | {ratio(e2, e1)}, "
             f"{ratio(eg2, eg1)} | 1.0x = no parallel overhead |", "",
             "## Targets (issue 10)", "",
             "| target | measured | status |", "|---|---|---|",
             f"| BM_Pick: one pick (ray, Embree hit, Newton, shading) on a 1M-triangle tessellation < 1 ms | "
             + (f"{pick_s * 1e6:.1f} us ({int(pick.get('triangles', 0))} triangles)" if pick_s else "-")
             + f" | {'met' if pick_s is not None and pick_s < 1e-3 else '**missed**'} |",
             f"| BM_PointInversion at 4096 points >= 30x OCCT GeomAPI_ProjectPointOnSurf per core | "
             f"{ratio(inv1, invc1)} ({fmt_rate(inv1)} vs {fmt_rate(invc1)} points/s, 1 thread) | "
             f"{met(inv1 / invc1 if inv1 and invc1 else None, 30)} |",
             f"| (same, 2 threads) | {ratio(inv2, invc2)} | - |",
             f"| throughput at 1M points (ours) | {fmt_rate(thr1)} points/s (1 thread), {fmt_rate(thr2)} "
             "(2 threads) | recorded |", ""]
    if r1:
        achieved = r1 * FLOPS_RANDOM_BICUBIC
        lines += ["## Distance from the flop floor", "",
                  f"A bicubic rational point costs about {FLOPS_RANDOM_BICUBIC} floating-point operations on the "
                  f"scattered path (count in scripts/bench_report.py) and {FLOPS_GRID_BICUBIC} per point on the grid "
                  "path, where the u pass and the basis functions are shared by a tile.",
                  "",
                  f"- Scattered, 1 thread: {fmt_rate(r1)} points/s x {FLOPS_RANDOM_BICUBIC} = "
                  f"{achieved / 1e9:.1f} GFlop/s" + (f" = {100 * achieved / peak:.0f}% of the estimated peak of "
                                                     f"{peak / 1e9:.0f} GFlop/s per core" if peak else ""),
                  (f"- Grid, 1 thread: {fmt_rate(g1)} points/s x {FLOPS_GRID_BICUBIC} = "
                   f"{g1 * FLOPS_GRID_BICUBIC / 1e9:.1f} GFlop/s" + (f" = {100 * g1 * FLOPS_GRID_BICUBIC / peak:.0f}% of "
                                                                      "peak" if peak else "")) if g1 else "",
                  f"- Peak estimate: {ghz:.2f} GHz (nominal, /proc/cpuinfo) x 32 double flops per cycle (two FMA "
                  "pipes of 8 doubles, an FMA counted as two flops; the kernels contract into FMA, and the flop "
                  "count above counts the algorithm's multiplications and additions, fused or not). The two FADD "
                  "pipes beside them could add 16 more per cycle for additions that do not fuse." if peak else "",
                  ""]
    lines += render_section(rows)
    lines += ["## Results", "",
              "Median of the repetitions. items/s are points/s (NURBS, subdivision, inversion), faces/s "
              "(tessellation), pixels/s (render: 1920 x 1080 per frame) or loop steps/s (control). `ours/occt` "
              "compares equal thread counts, so at threads:1 it is the per-core ratio.", "",
              tables(rows)]
    if made:
        lines += ["## Plots", ""] + [f"![{os.path.basename(p)}]({p})" for p in made] + [""]
    if args.notes and os.path.exists(args.notes):
        with open(args.notes) as f:
            lines += [f.read()]
    with open(args.markdown, "w") as f:
        f.write("\n".join(lines).replace("\n\n\n", "\n\n") + "\n")
    print(f"wrote {args.markdown} and {len(made)} plots under {args.plots}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
