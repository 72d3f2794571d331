"""``symtop motion``: a special solution on the Poisson sphere and in the fixed frame.

    symtop motion delone --c 0 --h 0.5,1,2 -o d1.png
    symtop motion bobylev-steklov --c 1.15 --h 1,2,3 --axes 1 -o b4.png
    symtop motion goryachev --h -0.7 --phi 0.1,0.4,0.7 -o gv3.png
    symtop motion gc-III --h 0.5,2 -o ga2.svg --json ga2.json

The format follows the extension (.png, .pdf, .svg); outputs are validated before any work,
a bad value is a usage error (exit 2) and nothing is written.
"""

from __future__ import annotations

import json
import os

from symtop.cli.io import UsageError, check_output, write_all
from symtop.cli.portrait import parse_number


def _list(text: str, what: str) -> tuple[float, ...]:
    parts = [p for p in (text or "").split(",") if p.strip()]
    if not parts or len(parts) > 12:
        raise UsageError(f"{what}: give 1 to 12 comma-separated numbers, got {text!r}")
    return tuple(parse_number(p, what) for p in parts)


def register(sub) -> None:
    from symtop.render.motion import SOLUTIONS

    p = sub.add_parser("motion", help="a special solution: Poisson sphere and fixed-frame apexes")
    p.add_argument("solution", choices=SOLUTIONS)
    p.add_argument("--h", required=True, help="energies, comma-separated (e.g. 0.5,1,2)")
    p.add_argument("--c", default="0", help="area constant c = (M, γ) (default 0)")
    p.add_argument("--m3", help="goryachev: start at M2 = 0 with these M3 (at the first h)")
    p.add_argument(
        "--phi", help="goryachev: start on M3 = γ3 = 0 at these angles φ (at the first h)"
    )
    p.add_argument("--t", default="30", help="time span (default 30)")
    p.add_argument("--axes", default="1,2,3", help="apexes of body axes drawn (default 1,2,3)")
    p.add_argument("--view", default="25,35", help="elevation,azimuth in degrees")
    p.add_argument("--method", choices=("heyoka", "dop853"))
    p.add_argument("-o", "--output", required=True, help="the figure (.png, .pdf or .svg)")
    p.add_argument("--json", metavar="FILE", help="also write the sampled states as JSON")
    p.set_defaults(fn=cmd_motion)


def cmd_motion(args) -> int:
    from symtop.render import motion as mo

    ext = os.path.splitext(args.output)[1].lower().lstrip(".")
    if ext not in ("png", "pdf", "svg"):
        raise UsageError(f"-o: the figure must end in .png, .pdf or .svg: {args.output!r}")
    out = check_output(args.output, "-o")
    js = check_output(args.json, "--json") if args.json else None
    if js is not None and os.path.realpath(js) == os.path.realpath(out):
        raise UsageError("--json and -o name the same file")
    hs = _list(args.h, "--h")
    c = parse_number(args.c, "--c")
    m3s = _list(args.m3, "--m3") if args.m3 else ()
    phis = _list(args.phi, "--phi") if args.phi else ()
    if (m3s or phis) and args.solution != "goryachev":
        raise UsageError("--m3 and --phi apply to the goryachev solution")
    if m3s and phis:
        raise UsageError("give --m3 or --phi, not both")
    t_end = parse_number(args.t, "--t")
    if not 0 < t_end <= 5000:
        raise UsageError("--t must be in (0, 5000]")
    axes = tuple(int(v) for v in _list(args.axes, "--axes"))
    if not axes or any(a not in (1, 2, 3) for a in axes):
        raise UsageError("--axes: body axes are 1, 2, 3")
    view = _list(args.view, "--view")
    if len(view) != 2:
        raise UsageError("--view: elevation,azimuth")
    spec = mo.Spec(
        args.solution, c, hs, m3s, phis, t_end, 3000, axes, (view[0], view[1]), args.method
    )
    try:
        for h, m3, phi, _label in mo.runs(spec):
            mo.start_state(spec.solution, h, c, m3, phi)
    except ValueError as exc:
        raise UsageError(str(exc)) from exc
    curves, secs = mo.compute(spec)
    data = mo.figure_bytes(spec, curves, ext)
    # all or nothing: both files renamed into place only when both are complete
    write_all(
        [(out, data), (js, json.dumps(mo.to_json(spec, curves, secs)) + "\n" if js else None)]
    )
    return 0
