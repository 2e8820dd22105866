# SPDX-License-Identifier: MIT
"""python3 -m lucerna render SCENE [-o OUT] [--depth 8|16] [--set KEY=VALUE]... [--threads N]
                         [--region X0 Y0 X1 Y1] [--stats FILE|-]
python3 -m lucerna falloff [SCENE --lamp NAME | --compat 2.49|2.79] [--set KEY=VALUE]... --at R[,R...]

The same options, output and exit status as the `lucerna` program's commands of those names
(docs/cli.md): 0 success, 1 a failure while rendering or writing, 2 a bad command line or
scene."""
import argparse
import json
import os
import sys

import lucerna


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write("lucerna %s: error: %s\n(see 'python3 -m lucerna %s --help')\n"
                         % (self.prog.split()[-1], message, self.prog.split()[-1]))
        sys.exit(2)


def _render(argv):
    p = _Parser(prog="lucerna render", description="Renders SCENE to an image.")
    p.add_argument("scene")
    p.add_argument("-o", dest="out")
    p.add_argument("--depth", type=int, choices=(8, 16), default=8)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--region", type=int, nargs=4, metavar=("X0", "Y0", "X1", "Y1"))
    p.add_argument("--stats", metavar="FILE|-")
    a = p.parse_args(argv)
    out = a.out or os.path.splitext(os.path.basename(a.scene))[0] + ".png"
    if not out.lower().endswith((".png", ".exr", ".pfm")):
        p.error('-o: expected a .png, .exr or .pfm file; got "%s"' % out)
    try:
        scene = lucerna.Scene.open(a.scene, a.set)
    except lucerna.Error as e:
        sys.stderr.write("%s\n" % e)
        return 2
    stats = {}
    try:
        image = scene.render_image(threads=a.threads, region=a.region, stats=stats)
        image.write(out, depth=a.depth)
    except lucerna.Error as e:
        sys.stderr.write("%s\n" % e)
        return 2 if e.status == 1 and a.region else 1
    if a.stats:
        text = json.dumps(stats)
        if a.stats == "-":
            print(text)
        else:
            with open(a.stats, "w") as f:
                f.write(text + "\n")
    return 0


def _falloff(argv):
    p = _Parser(prog="lucerna falloff", description="Prints a lamp's distance falloff.")
    p.add_argument("scene", nargs="?")
    p.add_argument("--lamp")
    p.add_argument("--compat")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--at", required=True, metavar="R[,R...]")
    a = p.parse_args(argv)
    try:
        dist = [float(t) for t in a.at.split(",")]
    except ValueError:
        p.error('--at: expected numbers separated by commas; got "%s"' % a.at)
    if any(r < 0 for r in dist):
        p.error("--at: a distance must be >= 0")
    try:
        if a.scene:
            if a.compat:
                p.error("--compat goes without a SCENE (the scene sets its compat)")
            scene = lucerna.Scene.open(a.scene)
            name = a.lamp or (scene.lamps[0] if scene.lamps else None)
            if name is None:
                sys.stderr.write("lucerna falloff: error: the scene has no lamp\n")
                return 2
            compat = scene.compat
            if a.set:
                scene.apply_sets(["objects.%s.lamp.%s" % (name, s) for s in a.set])
            lamp = scene.lamp(name)
        else:
            if a.lamp:
                p.error("--lamp needs a SCENE")
            compat = lucerna.parse_compat(a.compat) if a.compat else lucerna.COMPAT_249
            lamp = lucerna.default_lamp(compat, a.set)
    except ValueError as e:
        p.error("--compat: %s" % e)
    except lucerna.Error as e:
        sys.stderr.write("%s\n" % e)
        return 2
    energy = -lamp.energy if lamp.use_negative else lamp.energy
    print("distance\tvisibility\tintensity")
    for r in dist:
        v = lucerna.visibility(lamp, r, compat)
        print("%.9g\t%.9g\t%.9g" % (r, v, energy * v))
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        sys.stdout.write(__doc__ + "\n") if argv else sys.stderr.write(__doc__ + "\n")
        return 0 if argv else 2
    if argv[0] == "--version":
        print("lucerna %s" % lucerna.version())
        return 0
    cmd = {"render": _render, "falloff": _falloff}.get(argv[0])
    if cmd is None:
        sys.stderr.write('lucerna: error: unknown command "%s"; expected render or falloff\n' % argv[0])
        return 2
    return cmd(argv[1:])


if __name__ == "__main__":
    sys.exit(main())
