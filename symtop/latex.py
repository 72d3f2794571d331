"""LaTeX for claims and results (expression trees are for display only)."""

from __future__ import annotations

from .claims import Claim, Result


def claim_identity(claim: Claim, result: Result | None = None) -> str:
    """One claim as a LaTeX block: the printed formula, its status, the corrected one."""
    lines = [f"% {claim.id}" + (f" (label {claim.label})" if claim.label else ""),
             r"\begin{equation*}", claim.printed.latex(), r"\end{equation*}"]
    if claim.corrected is not None and (result is None or result.status == "misprint"):
        lines += [r"% corrected:", r"\begin{equation*}", claim.corrected.latex(), r"\end{equation*}"]
    if result is not None:
        lines.insert(1, f"% status: {result.status} (expected {result.expected})")
    return "\n".join(lines)


def document(claims: list[Claim], results: list[Result]) -> str:
    by_id = {r.id: r for r in results}
    body = "\n\n".join(claim_identity(c, by_id.get(c.id)) for c in claims)
    return ("\\documentclass{article}\n\\usepackage{amsmath,amssymb}\n\\begin{document}\n"
            + body + "\n\\end{document}\n")
