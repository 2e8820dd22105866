"""The shadow-culling part of the benchmark (docs/performance.md § Shadow culling), run by
`python3 bench/run.py --culling`: in one run, side by side,

- the example frame (receding spheres, 16 x 16 samples, Constant and Adaptive QMC, OSA off
  and 8, 2 threads) with --shadow-culling on and off, interleaved, and POV-Ray's 256-ray and
  `adaptive 1` area light on the same triangles;
- a scene where culling cannot help (a lamp behind a grating: every point in penumbra), on
  against off;
- the culling structure's bytes per triangle and load + build of 1 M triangles with it;
- the calls traced, culled and unused, and the throughput of the rays that remain;
- the render phase's 1- to 2-thread speed-up (seconds.render) as the median of interleaved
  pairs with its spread, and the serial part of a frame (wall time minus the render phase).
"""
import json
import os
import statistics


def grating_scene(out):
    """A floor lit by a soft lamp through a grating of thin bars: every floor point sees the
    disc (radius 1, 5 above the floor) through several bars 0.1 wide every 0.25, 2 up."""
    verts, faces = [], []
    x = -12.0
    while x < 12.0:
        i = len(verts)
        verts += [[x, -12, 3], [x + 0.1, -12, 3], [x + 0.1, 12, 3], [x, 12, 3]]
        faces.append([i, i + 1, i + 2, i + 3])
        x += 0.25
    text = """format: lucerna/1
compat: "2.49"
render: {resolution_x: 320, resolution_y: 180, use_antialiasing: false}
camera: {location: [0, -9, 6], look_at: [0, 0, 0]}
objects:
  - {name: Floor, type: MESH, mesh: {primitive: PLANE, radius: 30}}
  - name: Grating
    type: MESH
    mesh:
      vertices: %s
      faces: %s
  - name: Lamp
    type: LAMP
    location: [0, 0, 5]
    lamp: {distance: 20, shadow_method: RAY_SHADOW, shadow_ray_samples: 16,
           shadow_ray_sample_method: CONSTANT_QMC, shadow_soft_size: 2}
""" % (json.dumps(verts), json.dumps(faces))
    path = os.path.join(out, "grating.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def stats_of(run):
    wall, cpu, rss, rc, text, load1 = run
    return json.loads(text.strip().splitlines()[0]) if rc == 0 else {}


def run_culling(args, ctx):
    """ctx: the helpers and constants of run.py (a dict)."""
    lucerna, povray, emit, results, log = ctx["lucerna"], ctx["povray"], ctx["emit"], ctx["results"], ctx["log"]
    run_measured, median_of, sets_args = ctx["run_measured"], ctx["median_of"], ctx["sets_args"]
    SPHERES, SHADOWS, OSA = ctx["SPHERES"], ctx["SHADOWS"], ctx["OSA"]
    reps = args.reps
    rows = []

    def row(what, value, target, ok):
        rows.append((what, value, target, "met" if ok else ("NOT met" if ok is not None else "-")))

    def lucerna_cmd(scene, sets, mode, threads, img, extra=()):
        return [lucerna, "render", scene, "-o", img, "--threads", str(threads), "--stats", "-",
                "--shadow-culling", mode] + list(extra) + sets_args(sets)

    # 1. The example frame, culling on and off (interleaved), 2 threads; POV-Ray.
    frames = {}
    for sh in ("c16", "a16"):
        for osa in OSA:
            sets = SHADOWS[sh] + OSA[osa]
            cmds = [lucerna_cmd(SPHERES, sets, m, 2, os.path.join(args.out, "cull-%s-%s-%s.pfm" % (sh, osa, m)))
                    for m in ("on", "off")]
            runs = [[] for _ in cmds]
            for _ in range(reps):
                for i, c in enumerate(cmds):
                    runs[i].append(run_measured(c))
            same = open(cmds[0][4], "rb").read() == open(cmds[1][4], "rb").read()
            for m, rr in zip(("on", "off"), runs):
                (med, wmin) = median_of(rr)
                st = stats_of(med)
                rec = {"case": "cull-spheres-%s-%s" % (sh, osa), "tool": "lucerna", "culling": m, "threads": 2,
                       "wall": round(med[0], 4), "wall_min": round(wmin, 4), "render_s": st.get("seconds", {}).get("render"),
                       "shadow_rays": st.get("shadow_rays"), "shadow_calls": st.get("shadow_calls"),
                       "culled": st.get("shadow_calls_culled"), "unused": st.get("shadow_calls_unused"),
                       "shading_points": st.get("shading_points"), "load1": med[5], "same_image": same}
                frames[(sh, osa, m)] = rec
                emit(results, rec, log)
    pov = {}
    if povray:
        incdir = os.path.join(args.out, "pov-spheres")
        os.makedirs(incdir, exist_ok=True)
        import subprocess
        subprocess.run([ctx["limit"], "pov-mesh", SPHERES, os.path.join(incdir, "lc_mesh.inc")], check=True,
                       capture_output=True)
        for sh, light in (("c16", 1), ("a16", 2)):
            for osa in OSA:
                img = os.path.join(args.out, "cull-pov-%s-%s.ppm" % (sh, osa))
                cmd = [povray, "+I" + ctx["POV_SCENE"], "+O" + img, "+W640", "+H360", "-D", "-V", "+FP16",
                       "File_Gamma=1.0", "+WT2", "+L" + incdir, "Declare=LIGHT=%d" % light] + ctx["POV_AA"][osa]
                rr = [run_measured(cmd) for _ in range(max(1, reps))]
                med, wmin = median_of(rr)
                pov[(sh, osa)] = {"case": "cull-spheres-%s-%s" % (sh, osa), "tool": "povray", "threads": 2,
                                  "wall": round(med[0], 4), "wall_min": round(wmin, 4), "load1": med[5]}
                emit(results, pov[(sh, osa)], log)
    for sh, target in (("c16", 0.05), ("a16", 0.2)):
        for osa in OSA:
            on, off = frames[(sh, osa, "on")], frames[(sh, osa, "off")]
            p = pov.get((sh, osa))
            if p:
                q = on["wall"] / p["wall"]
                row("%s %s 2t: Lucerna (culling on) / POV %s" % (sh, osa, "256 rays" if sh == "c16" else "adaptive 1"),
                    "%.3f (%.3f s / %.2f s; culling off %.3f, %.3f s)" % (q, on["wall"], p["wall"], off["wall"] / p["wall"], off["wall"]),
                    "<= %g" % target, q <= target)
            row("%s %s 2t: culling on / off wall" % (sh, osa),
                "%.3f (%.3f s / %.3f s), image identical: %s" % (on["wall"] / off["wall"], on["wall"], off["wall"], on["same_image"]),
                "-", on["same_image"])
            c = on["culled"] or {}
            traced_rays = on["shadow_rays"] or 0
            rs = on["render_s"] or 0
            row("%s %s: calls traced / culled lit / unused (of %d points)" % (sh, osa, on["shading_points"] or 0),
                "%d / %d / %d; rays %d of %d (%.1f %%); remaining rays %.1fM/s of the render phase" %
                (on["shadow_calls"] or 0, c.get("lit", 0), on["unused"] or 0, traced_rays, off["shadow_rays"] or 0,
                 100.0 * traced_rays / max(1, off["shadow_rays"] or 1), traced_rays / rs / 1e6 if rs else 0),
                "-", None)

    # 2. Where culling cannot help: the grating.
    grating = grating_scene(args.out)
    cmds = [lucerna_cmd(grating, [], m, 2, os.path.join(args.out, "grating-%s.pfm" % m)) for m in ("on", "off")]
    runs = [[] for _ in cmds]
    for _ in range(max(reps, 5)):
        for i, c in enumerate(cmds):
            runs[i].append(run_measured(c))
    same = open(cmds[0][4], "rb").read() == open(cmds[1][4], "rb").read()
    ratios = sorted(a[0] / b[0] for a, b in zip(runs[0], runs[1]))
    (med_on, _), (med_off, _) = median_of(runs[0]), median_of(runs[1])
    st = stats_of(med_on)
    rec = {"case": "cull-grating", "tool": "lucerna", "threads": 2, "wall_on": round(med_on[0], 4),
           "wall_off": round(med_off[0], 4), "pair_ratios": [round(r, 3) for r in ratios],
           "culled": st.get("shadow_calls_culled"), "shadow_calls": st.get("shadow_calls"),
           "same_image": same, "load1": med_on[5]}
    emit(results, rec, log)
    r = statistics.median(ratios)
    row("grating 2t: culling on / off wall (median of %d pairs, range)" % len(ratios),
        "%.3f (%.3f-%.3f; %.3f s / %.3f s; %d calls traced, %d culled)" %
        (r, ratios[0], ratios[-1], med_on[0], med_off[0], st.get("shadow_calls", 0), (st.get("shadow_calls_culled") or {}).get("lit", 0)),
        "<= 1.05", r <= 1.05)

    # 3. Memory and load + build of 1 M triangles with culling on (a few pixels rendered).
    big = ctx["big_scene"](args.out, "tri1m", *ctx["BIG"]["tri1m"])
    rr = [run_measured(lucerna_cmd(big, SHADOWS["c16"], "on", 2, os.path.join(args.out, "tri1m.pfm"),
                                   ["--region", "0", "0", "8", "8"])) for _ in range(reps)]
    med, _ = median_of(rr)
    st = stats_of(med)
    sec = st.get("seconds", {})
    tris = st.get("triangles", 0)
    lb = sec.get("load", 0) + sec.get("build", 0)
    emit(results, {"case": "cull-tri1m", "tool": "lucerna", "triangles": tris, "load_build_s": round(lb, 4),
                   "shadow_cull_bytes": st.get("shadow_cull_bytes"), "peak_rss_bytes": med[2], "load1": med[5]}, log)
    bpt = (st.get("shadow_cull_bytes") or 0) / tris if tris else 0
    row("tri1m 2t: load + build with culling on", "%.3f s (%d triangles)" % (lb, tris), "< 1 s", lb < 1.0)
    row("tri1m: culling structure / triangle", "%.1f B (%.1f MB)" % (bpt, (st.get("shadow_cull_bytes") or 0) / 1e6),
        "<= 16 B", bpt <= 16)

    # 4. The render phase's 1- to 2-thread speed-up, median of interleaved pairs, and the
    # serial part of a frame (wall minus render phase).
    pairs = max(7, reps)
    for name, sets in (("hard-osa8", SHADOWS["hard"] + OSA["osa8"]), ("c16-osa0", SHADOWS["c16"] + OSA["osa0"])):
        sp, serial = [], []
        for _ in range(pairs):
            one = run_measured(lucerna_cmd(SPHERES, sets, "on", 1, os.path.join(args.out, "scal.png")))
            two = run_measured(lucerna_cmd(SPHERES, sets, "on", 2, os.path.join(args.out, "scal.png")))
            s1, s2 = stats_of(one), stats_of(two)
            r1, r2 = s1.get("seconds", {}).get("render"), s2.get("seconds", {}).get("render")
            if r1 and r2:
                sp.append(r1 / r2)
                serial.append(1000 * (two[0] - r2))
        sp.sort()
        serial.sort()
        emit(results, {"case": "cull-scaling-%s" % name, "tool": "lucerna", "speedups": [round(x, 3) for x in sp],
                       "serial_ms": [round(x, 1) for x in serial]}, log)
        if sp:
            row("%s: render phase 1t / 2t, median of %d pairs (range)" % (name, len(sp)),
                "%.2fx (%.2f-%.2f)" % (statistics.median(sp), sp[0], sp[-1]), "-", None)
            row("%s 2t: serial part (wall - render phase), median (range)" % name,
                "%.1f ms (%.1f-%.1f)" % (statistics.median(serial), serial[0], serial[-1]), "<= 12 ms",
                statistics.median(serial) <= 12)

    ctx["print_rows"](rows, "shadow culling (same run)")
