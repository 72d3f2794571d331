"""The ``symtop`` command line.

    symtop list
    symtop show ID
    symtop verify [ID …] [--json] [--latex FILE] [--no-witness]
    symtop bracket F G [--kappa K]
    symtop report [ID …] [--latex F] [--markdown F] [--json F] [--pdf] [--coverage] [--no-times]
    symtop diagram kovalevskaya --c C -o FILE.png  |  symtop diagram goryachev-chaplygin -o FILE.png

Exit codes: 0 when every claim has its expected status, 1 otherwise, 2 for usage errors.
Nothing is written when a command fails.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile

from . import registry
from .claims import run


class UsageError(Exception):
    pass


def _write_atomic(path: str, text: str) -> None:
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UsageError(f"directory does not exist: {d}")
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".symtop-")
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    os.replace(tmp, path)


def cmd_list(args) -> int:
    for c in registry.all_claims():
        print(f"{c.id:32s} {c.label or '-':10s} {c.expected:12s} {c.title}")
    return 0


def cmd_show(args) -> int:
    c = registry.get(args.id)
    print(f"{c.id}  ({'label ' + c.label if c.label else 'unlabelled display'}, section {c.section})")
    print(f"  {c.title}")
    print(f"  printed (LaTeX): {c.printed_latex}")
    print(f"  printed (SymPy): {c.printed.sympy_str()}")
    if c.corrected is not None:
        print(f"  corrected:       {c.corrected.sympy_str()}")
        print(f"  change:          {c.correction_note}")
    print(f"  statement:       {c.statement}")
    for k, v in (("conventions", c.conventions), ("hypotheses", c.hypotheses)):
        if v:
            print(f"  {k + ':':16s} {'; '.join(v)}")
    print(f"  method:          {c.method}")
    print(f"  expected:        {c.expected}")
    return 0


def cmd_verify(args) -> int:
    claims = registry.select(args.ids)
    results = []
    human = not args.json
    for i, c in enumerate(claims, 1):
        if human:
            print(f"[{i:3d}/{len(claims)}] {c.id:32s} ", end="", flush=True)
        r = run(c, with_witness=not args.no_witness)
        results.append(r)
        if human:
            mark = "ok " if r.ok else "!! "
            wit = ("-" if r.witness is None else ("agrees" if r.witness.agrees else "DISAGREES"))
            print(f"{mark}{r.status:13s} expected {r.expected:13s} witness {wit:10s} {r.seconds:7.3f}s")
            if r.error:
                print("      " + r.error.splitlines()[0])
    summary = {"total": len(results), "as_expected": sum(r.ok for r in results),
               "by_status": {s: sum(r.status == s for r in results)
                             for s in sorted({r.status for r in results})},
               "seconds": round(sum(r.seconds for r in results), 3)}
    if args.latex:
        from .latex import document
        _write_atomic(args.latex, document(claims, results))
    if args.json:
        print(json.dumps({"claims": [r.to_dict() for r in results], "summary": summary}, indent=1))
    else:
        bad = [r for r in results if not r.ok]
        print(f"\n{summary['as_expected']}/{summary['total']} claims have their expected status "
              f"({', '.join(f'{k}: {v}' for k, v in summary['by_status'].items())}) "
              f"in {summary['seconds']:.2f}s")
        for r in bad:
            print(f"  UNEXPECTED {r.id}: {r.status} (expected {r.expected})")
    return 0 if all(r.ok for r in results) else 1


def cmd_bracket(args) -> int:
    from .algebra.parse import FormulaError, parse_formula
    from .algebra.rings import PHASE, ring_for, to_poly
    from .brackets import LiePoisson

    try:
        f = parse_formula(args.f)
        g = parse_formula(args.g)
        kap = parse_formula(args.kappa) if args.kappa else 0
        R = ring_for(f, g, kap)
        LP = LiePoisson(R, to_poly(kap, R))
        b = LP.bracket(to_poly(f, R), to_poly(g, R))
    except (FormulaError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    del PHASE
    print(b.as_expr())
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="symtop", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="list the claims").set_defaults(fn=cmd_list)
    s = sub.add_parser("show", help="show one claim")
    s.add_argument("id")
    s.set_defaults(fn=cmd_show)
    v = sub.add_parser("verify", help="decide claims exactly (all by default)")
    v.add_argument("ids", nargs="*", metavar="ID")
    v.add_argument("--json", action="store_true", help="machine-readable output")
    v.add_argument("--latex", metavar="FILE", help="write the claims, results and certificates as a LaTeX document")
    v.add_argument("--no-witness", action="store_true",
                   help="skip the numeric witnesses of exactly decided claims")
    v.set_defaults(fn=cmd_verify)
    b = sub.add_parser("bracket", help="the e(3) (or κ-bundle) bracket of two polynomials")
    b.add_argument("f")
    b.add_argument("g")
    b.add_argument("--kappa", default=None)
    b.set_defaults(fn=cmd_bracket)
    _extend(sub)
    return p


def _extend(sub) -> None:
    """Sub-commands contributed by other modules (diagram, report), each optional."""
    for modname in ("symtop.bifurcation_cli", "symtop.report_cli"):
        try:
            mod = __import__(modname, fromlist=["register"])
        except ImportError:
            continue
        mod.register(sub)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0) if exc.code in (0, None) else 2
    try:
        return args.fn(args)
    except (UsageError, registry.UnknownClaim) as exc:
        print(f"symtop: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
