"""Re-check every certificate of a symtop JSON file from the JSON alone.

``python -m symtop.recheck [--strict] report.json`` reads the output of ``symtop verify --json``
(or ``symtop report --json``) and, for every certificate and every one of its parts, recomputes
the target from the statement stored with it (its ``inputs`` and ``construction``) and redoes the
relation of its kind (see :mod:`symtop.algebra.recompute`, the kernel: it imports nothing of
symtop and never calls ``eval``/``sympify``/``parse_expr``).  Nothing of the code that decides
the claims is imported here.  A literal-zero target is a failure; ``--strict`` also fails a
proving or refuting certificate that carries no construction (one not bound to its statement).

Prints the counts per kind (with how many are unbound) and every failure.  Exit status: 0 all
certificates re-check, 1 one fails, 2 bad input (unreadable JSON, a formula string the reader
refuses).
"""

from __future__ import annotations

import json
import sys
from collections import Counter
from collections.abc import Iterator

from symtop.algebra.recompute import UNREADABLE, RecheckError, check

__all__ = ["certificates", "check_file", "main"]


# --- files -----------------------------------------------------------------------------------------


def certificates(doc) -> Iterator[tuple[str, dict]]:
    """(claim id, certificate dict) for every top-level certificate of a verify or report JSON.

    ``symtop verify --json`` lists the claims under ``claims``; ``symtop report --json`` under
    ``sections[].claims``.  A certificate stored without its strings (a summary only) cannot be
    re-checked: that is bad input, not a failed proof."""
    if isinstance(doc, dict) and isinstance(doc.get("sections"), list) and "claims" not in doc:
        claims = [c for s in doc["sections"] if isinstance(s, dict) for c in s.get("claims") or ()]
    else:
        claims = doc.get("claims") if isinstance(doc, dict) else doc
    if not isinstance(claims, list):
        raise RecheckError("expected a JSON object with a 'claims' list (or 'sections')")
    for cl in claims:
        if not isinstance(cl, dict):
            raise RecheckError("a claim entry is not an object")
        for key in ("certificate", "corrected_certificate"):
            c = cl.get(key)
            if isinstance(c, dict) and "kind" in c and "summary" in c:
                full = c.get("full", c)  # a report may nest the stored certificate
                if full.get("kind") != "none" and not isinstance(full.get("target"), str):
                    raise RecheckError(
                        f"{cl.get('id')}: the {key} is stored without its strings (target, "
                        "generators, cofactors): it cannot be re-checked from this JSON"
                    )
                yield f"{cl.get('id')}:{key}", full


def _walk(c: dict) -> Iterator[dict]:
    yield c
    for p in c.get("parts", ()):
        yield from _walk(p)


def check_file(doc, require_construction: bool = False) -> tuple[Counter, Counter, list[str]]:
    """Re-check every certificate: (counts per kind, unbound counts per kind, failures)."""
    kinds, unbound, failures = Counter(), Counter(), []
    for cid, c in certificates(doc):
        for sub in _walk(c):
            kinds[sub.get("kind")] += 1
            if sub.get("kind") in ("identity", "ideal", "nonzero") and not sub.get("construction"):
                unbound[sub.get("kind")] += 1
        failures += [f"{cid}: {f}" for f in check(c, require_construction)]
    return kinds, unbound, failures


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    strict = "--strict" in argv
    argv = [a for a in argv if a != "--strict"]
    if len(argv) != 1:
        print("usage: python -m symtop.recheck [--strict] REPORT.json", file=sys.stderr)
        return 2
    try:
        with open(argv[0], encoding="utf-8") as fh:
            doc = json.load(fh)
        kinds, unbound, failures = check_file(doc, strict)
    except (OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"{'kind':10} {'certificates':>12} {'unbound':>8}")
    for k in ("identity", "ideal", "sign", "nonzero", "none"):
        print(f"{k:10} {kinds.get(k, 0):12d} {unbound.get(k, 0):8d}")
    print(f"{'total':10} {sum(kinds.values()):12d} {sum(unbound.values()):8d}")
    bad_input = [f for f in failures if UNREADABLE in f]
    for f in failures:
        print("FAIL", f)
    if bad_input:
        return 2
    return 1 if failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
