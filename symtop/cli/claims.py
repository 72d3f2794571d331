"""``symtop list``, ``symtop show ID``, ``symtop verify [ID …]``: the claims and their statuses."""

from __future__ import annotations

import json

from symtop import registry
from symtop.claims import run
from symtop.cli.check import add_claims_option, pool
from symtop.cli.io import UsageError, doing, raise_limit, write_atomic
from symtop.render import report, report_latex


def register(sub) -> None:
    """Add ``list``, ``show`` and ``verify`` to the ``symtop`` sub-commands."""
    ls = sub.add_parser("list", help="list the claims")
    add_claims_option(ls)
    ls.set_defaults(fn=cmd_list)
    s = sub.add_parser("show", help="show one claim")
    s.add_argument("id")
    add_claims_option(s)
    s.set_defaults(fn=cmd_show)
    v = sub.add_parser("verify", help="decide claims exactly (all by default)")
    v.add_argument("ids", nargs="*", metavar="ID")
    v.add_argument("--json", action="store_true", help="machine-readable output")
    add_claims_option(v)
    v.add_argument(
        "--latex",
        metavar="FILE",
        help="write the claims, results and certificates as a LaTeX document",
    )
    v.add_argument(
        "--no-witness",
        action="store_true",
        help="skip the numeric witnesses of exactly decided claims",
    )
    v.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="decide the claims in N worker processes (same results and order as --jobs 1)",
    )
    v.set_defaults(fn=cmd_verify)


_WORK: list = []  # the claims of the current verify, inherited by forked workers


def _run_one(args: tuple[int, bool]):
    i, with_witness = args
    return run(_WORK[i], with_witness=with_witness)


def _results(claims, with_witness: bool, jobs: int):
    """Results in the order of ``claims``; with jobs > 1 from a pool of forked processes (each
    claim is decided independently, so the results are those of jobs = 1)."""
    if jobs <= 1 or len(claims) < 2:
        for c in claims:
            yield run(c, with_witness=with_witness)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    _WORK[:] = list(claims)
    ctx = multiprocessing.get_context("fork")
    try:
        with ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as ex:
            yield from ex.map(_run_one, [(i, with_witness) for i in range(len(claims))])
    finally:
        _WORK.clear()


def cmd_list(args) -> int:
    for c in pool(args) or registry.all_claims():
        print(f"{c.id:32s} {c.label or '-':10s} {c.expected:12s} {c.title}")
    return 0


def cmd_show(args) -> int:
    c = registry.get(args.id, pool(args))
    if c.source:
        print(f"source: {c.source}")
    print(
        f"{c.id}  ({'label ' + c.label if c.label else 'unlabelled display'}, section {c.section})"
    )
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
    claims = registry.select(args.ids, pool(args))
    results = []
    human = not args.json
    if not 1 <= args.jobs <= 256:
        raise UsageError("--jobs must be between 1 and 256")
    stream = _results(claims, not args.no_witness, args.jobs)
    for i, c in enumerate(claims, 1):
        if human:
            print(f"[{i:3d}/{len(claims)}] {c.id:32s} ", end="", flush=True)
        doing(f"claim {c.id}")
        r = next(stream)
        raise_limit(r)  # a memory-limit hit is exit 2, not a claim's error
        if args.json:  # every misprint carries its computed kind (symtop.theory.taxonomy)
            from symtop.theory.taxonomy import with_kind

            r = with_kind(c, r)
        results.append(r)
        if human:
            mark = "ok " if r.ok else "!! "
            wit = "-" if r.witness is None else ("agrees" if r.witness.agrees else "DISAGREES")
            print(
                f"{mark}{r.status:13s} expected {r.expected:13s} witness {wit:10s} {r.seconds:7.3f}s"
            )
            if r.error:
                print("      " + r.error.splitlines()[0])
    summary = {
        "total": len(results),
        "as_expected": sum(r.ok for r in results),
        "by_status": {
            s: sum(r.status == s for r in results) for s in sorted({r.status for r in results})
        },
        "seconds": round(sum(r.seconds for r in results), 3),
    }
    if args.latex:
        write_atomic(args.latex, report_latex.to_latex(report.build(claims, results)))
    if args.json:
        print(json.dumps({"claims": [r.to_dict() for r in results], "summary": summary}, indent=1))
    else:
        bad = [r for r in results if not r.ok]
        print(
            f"\n{summary['as_expected']}/{summary['total']} claims have their expected status "
            f"({', '.join(f'{k}: {v}' for k, v in summary['by_status'].items())}) "
            f"in {summary['seconds']:.2f}s"
        )
        for r in bad:
            print(f"  UNEXPECTED {r.id}: {r.status} (expected {r.expected})")
    return 0 if all(r.ok for r in results) else 1
