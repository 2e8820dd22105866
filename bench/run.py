#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Lucerna's benchmark (docs/performance.md): fixed scenes through Lucerna, POV-Ray 3.7 and the
raw-Embree limit (bench/embree_limit), one JSON line per case and a table of ratios measured in
this same run.

    python3 bench/run.py --build build-bench [--reps 3] [--out /tmp/lucerna-bench] [--quick]

Every case runs --reps times (Lucerna's 1- and 2-thread runs of a case in turn, so a busy
moment falls on both sides of their ratio); its JSON line reports the median wall time (and
the minimum), with the CPU time, peak memory and load average of that median run. Nothing is written into
the source tree: generated scenes, images and ray dumps go to --out.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import struct
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPHERES = os.path.join(ROOT, "examples", "receding-spheres.yaml")
POV_SCENE = os.path.join(ROOT, "bench", "pov", "receding-spheres.pov")

SHADOWS = {
    "hard": [],
    "c16": ["objects.Lamp.lamp.shadow_ray_samples=16",
            "objects.Lamp.lamp.shadow_ray_sample_method=CONSTANT_QMC"],
    "a16": ["objects.Lamp.lamp.shadow_ray_samples=16",
            "objects.Lamp.lamp.shadow_ray_sample_method=ADAPTIVE_QMC"],
    # Halton with the exit rule off: all 256 rays of the Adaptive QMC sampler, the reference
    # its early exit is measured against (as POV's adaptive image against its 256-ray one)
    "a16t0": ["objects.Lamp.lamp.shadow_ray_samples=16",
              "objects.Lamp.lamp.shadow_ray_sample_method=ADAPTIVE_QMC",
              "objects.Lamp.lamp.shadow_adaptive_threshold=0"],
}
OSA = {"osa0": ["render.use_antialiasing=false"], "osa8": ["render.antialiasing_samples=8"]}
POV_LIGHT = {"hard": 0, "c16": 1, "a16": 2}
# OSA 8 against POV's non-adaptive supersampling: method 1, threshold 0, a 3 × 3 grid (9
# samples) wherever a pixel differs from its neighbours at all.
POV_AA = {"osa0": ["-A"], "osa8": ["+A0.0", "+AM1", "+R3"]}

# The converged references of the absolute error (OSA off only): Lucerna's 256-ray Constant
# QMC image averaged over REF_SEEDS seeds (4096 rays a pixel); POV's area light at 64 x 64.
REF_SEEDS = 16
POV_REF_GRID = 64

# The big scenes: the receding spheres with finer UV spheres (6 · 2·S·(R − 1) triangles + 2).
BIG = {"tri1m": (420, 200), "tri10m": (1250, 668)}


def run_measured(cmd):
    """Runs cmd; returns (wall, cpu, peak_rss_bytes, rc, stdout + stderr text, load1)."""
    import tempfile
    load1 = os.getloadavg()[0]
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        t0 = time.monotonic()
        p = subprocess.Popen(cmd, stdout=out, stderr=err)
        _, status, ru = os.wait4(p.pid, 0)
        wall = time.monotonic() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        so, se = out.read().decode(errors="replace"), err.read().decode(errors="replace")
    if p.returncode != 0:
        sys.stderr.write("FAILED (%d): %s\n%s\n" % (p.returncode, " ".join(cmd), se))
    return wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss * 1024, p.returncode, so + se, load1


def median_of(runs):
    """The run with the median wall time (the lower one of an even count), and the fastest wall."""
    walls = sorted(r[0] for r in runs)
    med = statistics.median_low(walls)
    return next(r for r in runs if r[0] == med), walls[0]


def median_run(cmd, reps):
    """reps runs, the median by wall time; a case slower than 20 s runs once."""
    runs = [run_measured(cmd)]
    while len(runs) < reps and runs[0][0] < 20.0:
        runs.append(run_measured(cmd))
    return median_of(runs)


def median_runs_interleaved(cmds, reps):
    """reps rounds of every command in turn (1 thread, 2 threads, 1, 2, ...), so that a busy
    moment of this shared machine falls on both sides of a ratio; the median of each."""
    runs = [[] for _ in cmds]
    for _ in range(reps):
        for i, cmd in enumerate(cmds):
            runs[i].append(run_measured(cmd))
    return [median_of(r) for r in runs]


def emit(results, rec, log):
    results.append(rec)
    line = json.dumps(rec)
    print(line, flush=True)
    log.write(line + "\n")
    log.flush()


def read_pfm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(b"\n", 3)
    w, h = map(int, parts[1].split())
    scale = float(parts[2])
    fmt = "<" if scale < 0 else ">"
    return w, h, struct.unpack(fmt + "%df" % (3 * w * h), parts[3][: 12 * w * h])


def read_ppm16(path):
    """A binary PPM (P6) with '#' comments in its header, as POV-Ray writes it."""
    with open(path, "rb") as f:
        data = f.read()
    fields, at = [], 0
    while len(fields) < 4:
        while data[at:at + 1].isspace():
            at += 1
        if data[at:at + 1] == b"#":
            at = data.index(b"\n", at) + 1
            continue
        start = at
        while not data[at:at + 1].isspace():
            at += 1
        fields.append(data[start:at])
    at += 1
    w, h, maxval = int(fields[1]), int(fields[2]), int(fields[3])
    body = data[at:]
    if maxval > 255:
        vals = struct.unpack(">%dH" % (3 * w * h), body[: 6 * w * h])
    else:
        vals = body[: 3 * w * h]
    return w, h, [v / maxval for v in vals]


def mean_abs_error(a, b):
    """Mean |a − b| over all pixels and channels, values clamped to [0, 1] first."""
    n = min(len(a), len(b))
    s = 0.0
    for x, y in zip(a[:n], b[:n]):
        x = 0.0 if x < 0 else 1.0 if x > 1 else x
        y = 0.0 if y < 0 else 1.0 if y > 1 else y
        s += abs(x - y)
    return s / n


def sets_args(sets):
    out = []
    for s in sets:
        out += ["--set", s]
    return out


def big_scene(out, name, segments, rings):
    text = open(SPHERES).read()
    text = text.replace("mesh: {primitive: UV_SPHERE}",
                        "mesh: {primitive: UV_SPHERE, segments: %d, ring_count: %d}" % (segments, rings))
    path = os.path.join(out, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build-bench"))
    ap.add_argument("--out", default="/tmp/lucerna-bench")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="skip the 10 M scene and POV-Ray AA at 1 thread")
    ap.add_argument("--no-pov", action="store_true")
    ap.add_argument("--table", metavar="RESULTS.jsonl", help="only print the table of an earlier run's results")
    ap.add_argument("--culling", action="store_true", help="only the shadow-culling cases (bench/culling.py)")
    args = ap.parse_args()
    if args.table:
        results = [json.loads(line) for line in open(args.table)]
        errors = {(r["tool"], r["case"].rsplit("-", 1)[1]): r["mean_abs_error"] for r in results
                  if r.get("reference", "").startswith("256 rays")}
        absolute = {(r["tool"], r["case"].split("-")[1]): r["mean_abs_error"] for r in results
                    if r.get("reference", "").startswith("converged")}
        table(results, errors, absolute)
        return

    lucerna = os.path.join(args.build, "lucerna")
    limit = os.path.join(args.build, "bench", "embree_limit")
    for exe in (lucerna, limit):
        if not os.access(exe, os.X_OK):
            sys.exit("bench: %s is missing; build with\n  cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release "
                     "-DLC_BENCH=ON && cmake --build build-bench --target lucerna_cli embree_limit -j2\n"
                     "(or `make bench`)" % exe)
    povray = shutil.which("povray")
    if not povray and not args.no_pov:
        sys.exit("bench: POV-Ray 3.7 is not installed: apt-get install povray (Debian), or pass --no-pov")
    os.makedirs(args.out, exist_ok=True)
    log = open(os.path.join(args.out, "results.jsonl"), "w")
    results = []

    def uptime():
        return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()

    cpu_model = ""
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu_model = line.split(":", 1)[1].strip()
            break
    emit(results, {"case": "machine", "cpu": cpu_model, "cores": os.cpu_count(),
                   "uptime_start": uptime(), "reps": args.reps,
                   "povray": subprocess.run([povray, "--version"], capture_output=True, text=True)
                   .stderr.split("\n")[1].strip() if povray else None}, log)

    if args.culling:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import culling
        culling.run_culling(args, {
            "lucerna": lucerna, "limit": limit, "povray": None if args.no_pov else povray, "emit": emit,
            "results": results, "log": log, "run_measured": run_measured, "median_of": median_of,
            "sets_args": sets_args, "SPHERES": SPHERES, "SHADOWS": SHADOWS, "OSA": OSA, "POV_SCENE": POV_SCENE,
            "POV_AA": POV_AA, "big_scene": big_scene, "BIG": BIG, "print_rows": print_rows})
        emit(results, {"case": "machine", "uptime_end": uptime()}, log)
        return

    # Lucerna on the receding spheres.
    images = {}
    for sh, shs in SHADOWS.items():
        for osa, osas in OSA.items():
            name = "spheres-%s-%s" % (sh, osa)
            img = os.path.join(args.out, "lucerna-%s-%s.pfm" % (sh, osa))
            images[(sh, osa)] = img
            threads = (2,) if sh == "a16t0" else (1, 2)
            cmds = [[lucerna, "render", SPHERES, "-o", img, "--threads", str(th), "--stats", "-"] + sets_args(shs + osas)
                    for th in threads]
            for th, ((wall, cpu, rss, rc, text, load1), wmin) in zip(threads, median_runs_interleaved(cmds, args.reps)):
                st = json.loads(text.strip().splitlines()[0]) if rc == 0 else {}
                emit(results, {"case": name, "tool": "lucerna", "threads": th, "wall": round(wall, 4),
                               "wall_min": round(wmin, 4), "cpu": round(cpu, 4),
                               "render_s": st.get("seconds", {}).get("render"),
                               "rays": st.get("shadow_rays"), "camera_rays": st.get("camera_rays"),
                               "rays_per_s": round(st.get("shadow_rays", 0) / wall) if wall else None,
                               "peak_rss_bytes": rss, "load1": load1}, log)

    # The limit: the traced rays of the 16 × 16 Constant QMC frames through raw Embree.
    for osa in OSA:
        shs = SHADOWS["c16"] + OSA[osa]
        rays = os.path.join(args.out, "c16-%s.rays" % osa)
        r = subprocess.run([limit, "record", SPHERES, rays] + sets_args(shs), capture_output=True, text=True)
        rec = json.loads(r.stdout)
        emit(results, {"case": "spheres-c16-%s" % osa, "tool": "record", "traced_rays": rec["recorded_rays"],
                       "batches": rec["recorded_batches"]}, log)
        for mode in (16, 1):
            for th in (1, 2):
                best, paired = None, []
                for _ in range(args.reps):
                    load1 = os.getloadavg()[0]
                    r = subprocess.run([limit, "trace", SPHERES, rays, "--threads", str(th), "--mode", str(mode),
                                        "--label", "spheres-c16-%s" % osa] + sets_args(shs),
                                       capture_output=True, text=True)
                    j = json.loads(r.stdout)
                    j["load1"] = load1
                    j["returncode"] = r.returncode
                    if best is None or j["wall"] < best["wall"]:
                        best = j
                    if mode == 16:
                        # The render of the same rays right after each limit run: the
                        # throughput ratio pairs runs of the same minutes (this machine's
                        # speed drifts by tens of percent between the phases of a run).
                        paired.append(run_measured([lucerna, "render", SPHERES, "-o",
                                                    os.path.join(args.out, "paired.pfm"), "--threads", str(th),
                                                    "--stats", "-"] + sets_args(shs)))
                emit(results, best, log)
                if paired:
                    (wall, cpu, rss, rc, text, load1), wmin = median_of(paired)
                    st = json.loads(text.strip().splitlines()[0]) if rc == 0 else {}
                    emit(results, {"case": "spheres-c16-%s" % osa, "tool": "lucerna-paired", "threads": th,
                                   "wall": round(wall, 4), "wall_min": round(wmin, 4), "cpu": round(cpu, 4),
                                   "render_s": st.get("seconds", {}).get("render"), "load1": load1}, log)
        os.unlink(rays)

    # POV-Ray on the same triangles.
    if povray and not args.no_pov:
        incdir = os.path.join(args.out, "pov-spheres")
        os.makedirs(incdir, exist_ok=True)
        subprocess.run([limit, "pov-mesh", SPHERES, os.path.join(incdir, "lc_mesh.inc")], check=True,
                       capture_output=True)
        for sh, light in POV_LIGHT.items():
            for osa, aa in POV_AA.items():
                for th in (1, 2):
                    if args.quick and th == 1 and osa == "osa8":
                        continue
                    img = os.path.join(args.out, "pov-%s-%s.ppm" % (sh, osa))
                    cmd = [povray, "+I" + POV_SCENE, "+O" + img, "+W640", "+H360", "-D", "-V", "+FP16",
                           "File_Gamma=1.0", "+WT%d" % th, "+L" + incdir, "Declare=LIGHT=%d" % light] + aa
                    (wall, cpu, rss, rc, text, load1), wmin = median_run(cmd, args.reps)
                    m = re.search(r"Shadow Ray Tests:\s+(\d+)", text)
                    rays = int(m.group(1)) if m else None
                    images[("pov", sh, osa)] = img
                    emit(results, {"case": "spheres-%s-%s" % (sh, osa), "tool": "povray", "threads": th,
                                   "wall": round(wall, 4), "wall_min": round(wmin, 4), "cpu": round(cpu, 4),
                                   "rays": rays, "rays_per_s": round(rays / wall) if rays and wall else None,
                                   "peak_rss_bytes": rss, "load1": load1}, log)

    # Big scenes: load + build (and a hard-shadow OSA 8 frame) at 1 and 2 threads.
    for name, (seg, rings) in BIG.items():
        if args.quick and name == "tri10m":
            continue
        path = big_scene(args.out, name, seg, rings)
        for th in (1, 2):
            cmd = [lucerna, "render", path, "-o", os.path.join(args.out, name + ".pfm"), "--threads", str(th),
                   "--stats", "-"]
            (wall, cpu, rss, rc, text, load1), wmin = median_run(cmd, 1 if name == "tri10m" else args.reps)
            st = json.loads(text.strip().splitlines()[0]) if rc == 0 else {}
            sec = st.get("seconds", {})
            tris = st.get("triangles", 0)
            emit(results, {"case": name, "tool": "lucerna", "threads": th, "triangles": tris,
                           "wall": round(wall, 4), "wall_min": round(wmin, 4), "cpu": round(cpu, 4),
                           "load_build_s": round(sec.get("load", 0) + sec.get("build", 0), 4),
                           "render_s": sec.get("render"), "rays": st.get("shadow_rays"),
                           "peak_rss_bytes": rss, "bytes_per_triangle": round(rss / tris, 1) if tris else None,
                           "load1": load1}, log)

    # Errors of the adaptive images against the 256-ray ones of the same sampler: Lucerna's
    # Adaptive QMC with the exit rule off (threshold 0), POV's area light without adaptive.
    errors = {}
    for osa in OSA:
        _, _, ada = read_pfm(images[("a16", osa)])
        _, _, t0 = read_pfm(images[("a16t0", osa)])
        errors[("lucerna", osa)] = mean_abs_error(ada, t0)
        if ("pov", "c16", osa) in images and os.path.exists(images[("pov", "c16", osa)]):
            _, _, pref = read_ppm16(images[("pov", "c16", osa)])
            _, _, pada = read_ppm16(images[("pov", "a16", osa)])
            errors[("povray", osa)] = mean_abs_error(pada, pref)
    for (tool, osa), e in errors.items():
        emit(results, {"case": "spheres-a16-%s" % osa, "tool": tool, "reference": "256 rays, same sampler",
                       "mean_abs_error": float("%.4g" % e)}, log)

    # Absolute errors against converged references (OSA off).
    absolute = {}
    acc = None
    for seed in range(REF_SEEDS):
        img = os.path.join(args.out, "lucerna-ref-%d.pfm" % seed)
        subprocess.run([lucerna, "render", SPHERES, "-o", img, "--threads", "2"] +
                       sets_args(SHADOWS["c16"] + OSA["osa0"] + ["render.seed=%d" % (seed + 1)]),
                       check=True, capture_output=True)
        _, _, px = read_pfm(img)
        acc = list(px) if acc is None else [a + b for a, b in zip(acc, px)]
        os.unlink(img)
    ref = [a / REF_SEEDS for a in acc]
    for sh in ("c16", "a16", "a16t0"):
        _, _, px = read_pfm(images[(sh, "osa0")])
        absolute[("lucerna", sh)] = mean_abs_error(px, ref)
    if povray and not args.no_pov:
        img = os.path.join(args.out, "pov-ref-osa0.ppm")
        subprocess.run([povray, "+I" + POV_SCENE, "+O" + img, "+W640", "+H360", "-D", "-V", "+FP16",
                        "File_Gamma=1.0", "+WT2", "+L" + os.path.join(args.out, "pov-spheres"),
                        "Declare=LIGHT=1", "Declare=GRID=%d" % POV_REF_GRID] + POV_AA["osa0"],
                       check=True, capture_output=True)
        _, _, pref = read_ppm16(img)
        for sh in ("c16", "a16"):
            _, _, px = read_ppm16(images[("pov", sh, "osa0")])
            absolute[("povray", sh)] = mean_abs_error(px, pref)
    for (tool, sh), e in absolute.items():
        emit(results, {"case": "spheres-%s-osa0" % sh, "tool": tool,
                       "reference": "converged (Lucerna: %d seeds x 256 rays; POV: %d x %d)"
                       % (REF_SEEDS, POV_REF_GRID, POV_REF_GRID), "mean_abs_error": float("%.4g" % e)}, log)

    emit(results, {"case": "machine", "uptime_end": uptime()}, log)
    table(results, errors, absolute)


def table(results, errors, absolute):
    def find(case, tool, threads=None, mode=None):
        for r in results:
            if r.get("case") == case and r.get("tool") == tool and \
                    (threads is None or r.get("threads") == threads) and (mode is None or r.get("mode") == mode):
                return r
        return None

    rows = []

    def row(what, value, target, ok):
        rows.append((what, value, target, "met" if ok else ("NOT met" if ok is not None else "-")))

    for osa in OSA:
        luc = find("spheres-c16-%s" % osa, "lucerna", 2)
        pov = find("spheres-c16-%s" % osa, "povray", 2)
        if luc and pov:
            q = luc["wall"] / pov["wall"]
            row("c16 %s 2t: Lucerna wall / POV 256-ray wall" % osa, "%.3f (%.2f s / %.2f s)" % (q, luc["wall"], pov["wall"]),
                "<= 0.2", q <= 0.2)
    for osa in OSA:
        traced = find("spheres-c16-%s" % osa, "record")
        for th in (1, 2):
            luc = find("spheres-c16-%s" % osa, "lucerna-paired", th)
            how = "paired runs"
            if not luc:  # results of a run before the pairing
                luc, how = find("spheres-c16-%s" % osa, "lucerna", th), "the case's runs"
            lim = find("spheres-c16-%s" % osa, "embree_limit", th, "rtcOccluded16")
            lim1 = find("spheres-c16-%s" % osa, "embree_limit", th, "rtcOccluded1")
            if luc and lim and traced:
                whole = traced["traced_rays"] / luc["wall"]
                phase = traced["traced_rays"] / luc["render_s"]
                row("c16 %s %dt: render rays/s / rtcOccluded16 rays/s (%s)" % (osa, th, how),
                    "%.2f whole run, %.2f render phase (%.1fM/s, %.1fM/s vs %.1fM/s; rtcOccluded1 %.1fM/s)"
                    % (whole / lim["rays_per_s"], phase / lim["rays_per_s"], whole / 1e6, phase / 1e6,
                       lim["rays_per_s"] / 1e6, lim1["rays_per_s"] / 1e6 if lim1 else float("nan")),
                    ">= 0.60", whole / lim["rays_per_s"] >= 0.6)
                cpu_ratio = lim["cpu"] / luc["cpu"]
                row("c16 %s %dt: same, by CPU time (limit CPU / render CPU)" % (osa, th),
                    "%.2f (%.2f s / %.2f s)" % (cpu_ratio, lim["cpu"], luc["cpu"]), ">= 0.60", None)
    for osa in OSA:
        luc = find("spheres-a16-%s" % osa, "lucerna", 2)
        pov = find("spheres-a16-%s" % osa, "povray", 2)
        el, ep = errors.get(("lucerna", osa)), errors.get(("povray", osa))
        if luc and pov and el is not None and ep is not None:
            row("a16 %s 2t: Lucerna Adaptive QMC vs POV adaptive 1" % osa,
                "wall %.2f s vs %.2f s; mean |err| vs own 256 rays %.3g vs %.3g" % (luc["wall"], pov["wall"], el, ep),
                "faster and lower error", luc["wall"] < pov["wall"] and el < ep)
    for sh, what in (("a16", "adaptive"), ("c16", "256 rays")):
        al, ap = absolute.get(("lucerna", sh)), absolute.get(("povray", sh))
        if al is not None and ap is not None:
            row("%s osa0: mean |err| vs converged, Lucerna vs POV (%s)" % (sh, what), "%.3g vs %.3g" % (al, ap),
                "-", None)
    for sh in ("hard", "c16", "a16"):
        for osa in OSA:
            a, b = find("spheres-%s-%s" % (sh, osa), "lucerna", 1), find("spheres-%s-%s" % (sh, osa), "lucerna", 2)
            if a and b:
                s = a["wall"] / b["wall"]
                row("%s %s: Lucerna 1t / 2t wall" % (sh, osa), "%.2fx (%.3f s / %.3f s)" % (s, a["wall"], b["wall"]),
                    ">= 1.8", s >= 1.8)
                if a.get("render_s") and b.get("render_s"):
                    r = a["render_s"] / b["render_s"]
                    row("%s %s: same, render phase (--stats)" % (sh, osa),
                        "%.2fx (%.3f s / %.3f s)" % (r, a["render_s"], b["render_s"]), ">= 1.8", None)
    for name in BIG:
        for th in (1, 2):
            r = find(name, "lucerna", th)
            if r:
                row("%s %dt: load + build" % (name, th), "%.3f s (%d triangles)" % (r["load_build_s"], r["triangles"]),
                    "< 1 s" if name == "tri1m" else "-", r["load_build_s"] < 1.0 if name == "tri1m" else None)
                row("%s %dt: peak RSS / triangle" % (name, th), "%.0f B (%.0f MB)" % (r["bytes_per_triangle"], r["peak_rss_bytes"] / 1e6),
                    "<= 200 B", r["bytes_per_triangle"] <= 200)
    print_rows(rows, "ratio (same run)")


def print_rows(rows, title):
    """A Markdown table of (what, value, target, verdict) rows."""
    w = max(len(r[0]) for r in rows)
    print()
    print("| %-*s | %s | %s | %s |" % (w, title, "value", "target", ""))
    print("|%s|---|---|---|" % ("-" * (w + 2)))
    for r in rows:
        print("| %-*s | %s | %s | %s |" % (w, r[0], r[1], r[2], r[3]))


if __name__ == "__main__":
    main()
