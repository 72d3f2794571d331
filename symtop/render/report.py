"""The verification report: the paper back as checked mathematics.

:func:`build` turns claims and their results into one plain, JSON-ready value
(a dict): the sections of the paper (numbers and titles read from the seed),
for each claim the printed formula, its transcription, the status, the
corrected formula, what the certificate shows, the numeric witness and the
time; the misprint table (generated from the results, never by hand: a row
exists exactly when a claim's computed status is ``misprint``); and the
coverage table of :mod:`symtop.render.coverage`.

:func:`to_markdown`, :func:`to_latex` and :func:`to_json` render the same
value.  Nothing here prints.
"""

from __future__ import annotations

import difflib
import json
import platform
import re
import time
from collections.abc import Sequence

import mpmath
import sympy as sp

from symtop.render import latex as L
from symtop.algebra.certificates import RECHECKABLE, Certificate
from symtop.claims import Claim, Formula, Result
from symtop.render.coverage import Coverage, headings, seed_labels, seed_text

TITLE = (
    "A. V. Borisov, I. S. Mamaev, Euler--Poisson equations and integrable cases "
    "(Regul. Chaotic Dyn. 6(3), 2001): the checked paper"
)
TITLE_MD = TITLE.replace("--", "–")
STATUS_MARK = {True: "as expected", False: "UNEXPECTED"}
_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|\d+|\*\*|\S")


# --- pieces ----------------------------------------------------------------------------------


def smallest_change(printed: str, corrected: str, context: int = 2) -> list[str]:
    """The token-level differences of two SymPy strings, each with a little context:
    ``'x*[gamma → g1]'`` (replaced), ``'a**2 - [+ 2*]a*b'`` (inserted), ``'[− 2*]a'`` (deleted)."""
    ta = [(m.group(), m.start(), m.end()) for m in _TOKEN.finditer(printed)]
    tb = [(m.group(), m.start(), m.end()) for m in _TOKEN.finditer(corrected)]
    out = []
    sm = difflib.SequenceMatcher(None, [t[0] for t in ta], [t[0] for t in tb], autojunk=False)
    for op, i1, i2, j1, j2 in sm.get_opcodes():
        if op == "equal":
            continue
        at = ta[i1][1] if i1 < len(ta) else len(printed)
        end = ta[i2 - 1][2] if i2 > i1 else at
        lo = at
        for _ in range(context):  # a few words of context on each side
            lo = max(0, printed.rfind(" ", 0, max(0, lo - 1)))
        hi = end
        for _ in range(context):
            k = printed.find(" ", hi + 1)
            hi = len(printed) if k < 0 else k
        old = printed[ta[i1][1] : ta[i2 - 1][2]] if i2 > i1 else ""
        new = corrected[tb[j1][1] : tb[j2 - 1][2]] if j2 > j1 else ""
        mid = f"[{old} → {new}]" if old and new else (f"[+ {new}]" if new else f"[− {old}]")
        out.append((printed[lo:at] + mid + printed[end:hi]).strip())
    return out


def formula_changes(printed: Formula, corrected: Formula) -> list[dict]:
    """Per key of the transcription: what changed from the printed to the corrected formula."""
    rows = []
    keys = list(printed) + [k for k in corrected if k not in printed]
    for k in keys:
        p = sp.sstr(printed[k]) if k in printed else None
        c = sp.sstr(corrected[k]) if k in corrected else None
        if p == c:
            continue
        rows.append(
            {
                "key": k,
                "printed": p,
                "corrected": c,
                "diff": smallest_change(p or "", c or "")
                if p and c
                else [f"[{p or '∅'} → {c or '∅'}]"],
            }
        )
    return rows


def describe_certificate(
    c: Certificate | None, recheck: bool = True, times: bool = True
) -> dict | None:
    """What a certificate shows, in words, plus an independent re-check of it."""
    if c is None:
        return None
    ring = f"Q[{', '.join(c.variables)}]" if c.variables else "Q"
    if c.kind == "identity":
        shows = f"the decisive polynomial expands to 0 in {ring}"
    elif c.kind == "ideal":
        n = len(c.generators)
        mem = "ideal membership" if c.power == 1 else f"radical membership (power {c.power})"
        shows = (
            f"{mem}: target{'^' + str(c.power) if c.power != 1 else ''} = "
            f"Σ cofactor_i · generator_i over {n} generator{'s' * (n != 1)} in {ring}"
        )
    elif c.kind == "sign":
        rel = ">" if c.power == 1 else "≥"
        shows = (
            f"each rational function stored is {rel} 0 wherever {', '.join(c.variables)} ≥ 0 "
            "(numerator and denominator have coefficients of one sign)"
        )
    elif c.kind == "nonzero":
        shows = f"the decisive polynomial is not zero in {ring}"
        if c.point:
            shows += " (nonzero at " + ", ".join(f"{k} = {v}" for k, v in c.point) + ")"
    else:
        shows = "no exact decision"
    if c.parts:
        shows += (
            f"; with {len(c.parts)} further certificate{'s' * (len(c.parts) != 1)} "
            f"({', '.join(sorted({p.kind for p in c.parts}))}), all re-checked"
        )
    d = {
        "kind": c.kind,
        "summary": c.summary,
        "shows": shows,
        "power": c.power,
        "generators": len(c.generators),
        "residue": c.residue if c.kind == "nonzero" else None,
        "extra": dict(c.extra),
        "parts": len(c.parts),
        "rechecked": None,
        "recheck_seconds": None,
    }
    if recheck and c.kind in RECHECKABLE:
        t0 = time.perf_counter()
        try:
            d["rechecked"] = bool(c.recheck())
        except Exception as exc:  # noqa: BLE001 - a failed re-check is reported, never hidden
            d["rechecked"] = False
            d["recheck_error"] = f"{type(exc).__name__}: {exc}"
        d["recheck_seconds"] = round(time.perf_counter() - t0, 4) if times else None
    return d


def _safe_latex(f: Formula | None) -> str | None:
    if f is None:
        return None
    try:
        return L.formula(f)
    except Exception as exc:  # noqa: BLE001 - a printing failure must not lose the report
        return r"\text{[not printable: " + L.text(type(exc).__name__) + "]}"


def claim_entry(c: Claim, r: Result, recheck: bool = True, times: bool = True) -> dict:
    """Everything the report says about one claim (JSON-ready)."""
    cert = r.check.certificate if r.check else None
    ccert = r.corrected_check.certificate if r.corrected_check else None
    w = r.witness.to_dict() if r.witness else None
    return {
        "id": c.id,
        "label": c.label,
        "section": c.section,
        "title": c.title,
        "statement": c.statement,
        "conventions": list(c.conventions),
        "hypotheses": list(c.hypotheses),
        "method": c.method,
        "printed_latex": c.printed_latex,
        "printed": r.printed,
        "printed_tex": _safe_latex(c.printed),
        "corrected": r.corrected,
        "corrected_tex": _safe_latex(c.corrected),
        "correction_note": c.correction_note,
        "changes": formula_changes(c.printed, c.corrected) if c.corrected is not None else [],
        "status": r.status,
        "expected": r.expected,
        "ok": r.ok,
        "certificate": describe_certificate(cert, recheck, times),
        "corrected_certificate": describe_certificate(ccert, recheck, times),
        "witness": w,
        "seconds": round(r.seconds, 3) if times else None,
        "error": r.error,
    }


def misprint_rows(entries: Sequence[dict]) -> list[dict]:
    """The misprint table: one row per claim whose *computed* status is ``misprint``."""
    rows = []
    for e in entries:
        if e["status"] != "misprint":
            continue
        rows.append(
            {
                "label": e["label"],
                "claim": e["id"],
                "section": e["section"],
                "printed_latex": e["printed_latex"],
                "printed": e["printed"],
                "corrected": e["corrected"],
                "printed_tex": e["printed_tex"],
                "corrected_tex": e["corrected_tex"],
                "changes": e["changes"],
                "note": e["correction_note"],
                "proof": (e["corrected_certificate"] or {}).get("shows"),
                "refutation": (e["certificate"] or {}).get("shows"),
            }
        )
    return rows


def _sec_key(s: str) -> tuple:
    return tuple(int(p) if p.isdigit() else 99 for p in s.split("."))


def build(
    claims: Sequence[Claim],
    results: Sequence[Result],
    coverage: Coverage | None = None,
    recheck: bool = True,
    times: bool = True,
) -> dict:
    """The report as one JSON-ready value (see the module docstring)."""
    by_id = {r.id: r for r in results}
    entries = [claim_entry(c, by_id[c.id], recheck, times) for c in claims if c.id in by_id]
    # claims from files (symtop.sources): titled after their sources, no paper headings
    sources = list(dict.fromkeys(c.source for c in claims if c.source))
    from_files = bool(claims) and all(c.source for c in claims)
    try:
        heads = [
            (h.number, " ".join(re.sub(r"\\f\s*", "--", h.title).split()))
            for h in headings(seed_text())
        ]
    except FileNotFoundError:
        heads = []
    heads = [] if from_files else heads
    known = {n for n, _ in heads}

    def home(sec: str) -> str:
        """The paper's (sub)section a claim belongs to: its own, or the longest known prefix."""
        parts = sec.split(".")
        for k in range(len(parts), 0, -1):
            if ".".join(parts[:k]) in known:
                return ".".join(parts[:k])
        return sec

    # paper order: a claim sits at the line of its label (or of the display it checks) in the
    # seed; a claim on running text stays after the claim that precedes it in the registry
    lines: dict[str, int] = {}
    if coverage is not None:
        for ce in coverage.entries:
            if ce.kind in ("equation", "display"):
                for cid in ce.claims:
                    lines.setdefault(cid, ce.line)
    else:
        try:
            first = {}
            for sl in seed_labels(seed_text()):
                first.setdefault(sl.label, sl.line)
        except FileNotFoundError:
            first = {}
        lines = {e["id"]: first[e["label"]] for e in entries if e["label"] in first}
    pos, last = {}, 0
    for i, e in enumerate(entries):
        last = lines.get(e["id"], last)
        pos[e["id"]] = (last, i)
    entries.sort(key=lambda e: pos[e["id"]])
    uncovered: dict[str, list[dict]] = {}
    if coverage is not None:
        for ce in coverage.entries:
            if ce.kind in ("equation", "display") and not ce.covered:
                uncovered.setdefault(home(ce.section), []).append(
                    {"key": ce.key, "kind": ce.kind, "line": ce.line, "description": ce.description}
                )

    def section(n: str, t: str) -> dict:
        return {
            "number": n,
            "title": t,
            "claims": [e for e in entries if home(e["section"]) == n],
            "uncovered": uncovered.get(n, []),
        }

    sections = [section(n, t) for n, t in heads]
    other = sorted({home(e["section"]) for e in entries} - known, key=_sec_key)
    sections += [section(n, f"Section {n}") for n in other]
    if from_files:
        src = {c.id: c.source for c in claims}
        sections = [
            {"number": "", "title": s, "claims": [e for e in entries if src[e["id"]] == s]}
            for s in sources
        ]
    entries = [e for sec in sections for e in sec["claims"]]
    statuses = sorted({e["status"] for e in entries})
    summary = {
        "total": len(entries),
        "as_expected": sum(e["ok"] for e in entries),
        "by_status": {s: sum(e["status"] == s for e in entries) for s in statuses},
        "unexpected": [e["id"] for e in entries if not e["ok"]],
        "seconds": round(sum(by_id[e["id"]].seconds for e in entries), 3) if times else None,
    }
    summary["all_as_expected"] = summary["as_expected"] == summary["total"]
    from importlib.metadata import PackageNotFoundError, version

    try:
        symtop_version = version("symtop")
    except PackageNotFoundError:  # not installed: running from a clone
        symtop_version = "unknown"
    misprints = misprint_rows(entries)
    if coverage is not None:  # an unlabelled misprint is named by its display
        where = {cid: e.key for e in coverage.entries if e.kind == "display" for cid in e.claims}
        for m in misprints:
            if not m["label"] and m["claim"] in where:
                m["display"] = f"display {where[m['claim']]}"
    generator = {
        "symtop": symtop_version,
        "sympy": sp.__version__,
        "mpmath": mpmath.__version__,
        "python": platform.python_version(),
    }
    return {
        "title": " · ".join(sources) if from_files else TITLE_MD,
        "generator": generator,
        "summary": summary,
        "sections": sections,
        "misprints": misprints,
        "coverage": coverage.to_dict() if coverage is not None else None,
    }


def to_json(report: dict) -> str:
    return json.dumps(report, indent=1, ensure_ascii=False) + "\n"


# --- Markdown ---------------------------------------------------------------------------------


def _md_inline(s: str) -> str:
    return s.replace("|", "\\|").replace("\n", " ")


def _md_code(s: str) -> str:
    s = s.replace("\n", " ")
    ticks = "``" if "`" in s else "`"
    return f"{ticks}{s}{ticks}" if ticks == "`" else f"`` {s} ``"


def _md_tex(tex: str | None) -> str:
    """A transcription (``gather*``) for Markdown/MathJax: ``$$ … $$``."""
    if not tex:
        return ""
    inner = tex.replace("\\begin{gather*}\n", "").replace("\n\\end{gather*}", "")
    inner = inner.replace(" \\\\\n", r",\quad ")
    return "$$" + inner + "$$"


def _md_cert(title: str, d: dict | None) -> list[str]:
    if not d:
        return []
    re_ = {True: " Re-checked independently: yes.", False: " Re-check: **FAILED**.", None: ""}
    lines = [
        f"- **{title}** ({d['kind']}): {_md_inline(d['summary'])} — *{_md_inline(d['shows'])}*."
        + re_[d["rechecked"]]
    ]
    if d.get("residue") and d["residue"] != "0":
        r = d["residue"]
        lines.append(f"  Residue: {_md_code(r[:300] + ('…' if len(r) > 300 else ''))}")
    return lines


def _md_witness(w: dict | None) -> str:
    if not w:
        return "- **Witness:** none."
    ok = "agrees" if w["agrees"] else "**DISAGREES**"
    return (
        f"- **Witness** ({_md_inline(w['method'])}, {w['digits']} digits): max residual "
        f"{w['max_residual']} ≤ tolerance {w['tolerance']}: {ok}"
        + (f". {_md_inline(w['detail'])}" if w.get("detail") else "")
        + "."
    )


def _md_claim(e: dict) -> list[str]:
    mark = "✓" if e["ok"] else "✗ UNEXPECTED"
    lab = f"({e['label']})" if e["label"] else "unlabelled"
    t = f" · {e['seconds']:.3f} s" if e["seconds"] is not None else ""
    out = [
        f"#### `{e['id']}` — {_md_inline(e['title'])}",
        "",
        f"- **{lab}** · status **{e['status']}** (expected {e['expected']}) {mark}{t}",
    ]
    if e["statement"]:
        out.append(f"- **Statement.** {_md_inline(e['statement'])}")
    out.append(f"- **Printed** (seed): {_md_code(e['printed_latex'])}")
    out.append(f"- **Transcription:** {_md_tex(e['printed_tex'])}")
    if e["corrected"] is not None:
        out.append(f"- **Corrected:** {_md_tex(e['corrected_tex'])}")
        if e["correction_note"]:
            out.append(f"- **Change** (printed text): {_md_inline(e['correction_note'])}")
        for ch in e["changes"]:
            out.append(
                f"- **Change** (computed, `{ch['key']}`): "
                + "; ".join(_md_code(d) for d in ch["diff"])
            )
    for k in ("conventions", "hypotheses"):
        if e[k]:
            out.append(f"- **{k.capitalize()}:** " + "; ".join(_md_inline(v) for v in e[k]))
    out.append(f"- **Method:** {_md_inline(e['method'])}")
    if e["status"] == "misprint":
        out += _md_cert("Printed formula refuted", e["certificate"])
        out += _md_cert("Corrected formula proved", e["corrected_certificate"])
    else:
        out += _md_cert("Certificate", e["certificate"])
    out.append(_md_witness(e["witness"]))
    if e["error"]:
        out.append(f"- **Error:** {_md_code(e['error'].splitlines()[0])}")
    return out + [""]


def coverage_markdown(cov: dict) -> list[str]:
    """The coverage table (``Coverage.to_dict()``) as Markdown lines."""
    out: list[str] = []
    out += [
        "## Coverage of the seed",
        "",
        "| formula | kind | section | line | claims / reason |",
        "|---|---|---|---|---|",
    ]
    for e in cov["entries"]:
        if e["kind"] in ("figure", "section"):
            continue
        what = (
            ", ".join(f"`{c}`" for c in e["claims"])
            if e["claims"]
            else (
                e["reason"]
                + (" (via " + ", ".join(f"`{v}`" for v in e["via"]) + ")" if e["via"] else "")
            )
            if e["reason"]
            else "**no claim yet**"
        )
        desc = f" — {_md_inline(e['description'])}" if e["kind"] in ("display", "text") else ""
        out.append(
            f"| {_md_code(e['key'])}{desc} | {e['kind']} | {e['section']} | {e['line'] or ''} "
            f"| {_md_inline(what)} |"
        )
    figs = [e["key"] for e in cov["entries"] if e["kind"] == "figure"]
    secs = [e["key"] for e in cov["entries"] if e["kind"] == "section"]
    out += [
        "",
        (
            f"Not checkable: figure captions ({', '.join(figs)}); section labels "
            f"({', '.join(secs)})."
        ),
    ]
    if cov["missing"]:
        out += ["", "**Formulas without a claim:** " + ", ".join(f"`{k}`" for k in cov["missing"])]
    if cov.get("not_verbatim"):
        out += [
            "",
            "Claims whose printed LaTeX is not found verbatim in the seed (a formula the "
            "paper does not print, or a transcription to review): "
            + ", ".join(f"`{i}`" for i in cov["not_verbatim"])
            + ".",
        ]
    for k, title in (("problems", "Coverage problems"), ("seed_notes", "Notes on the seed")):
        if cov.get(k):
            out += ["", f"**{title}:**", ""] + [f"- {_md_inline(p)}" for p in cov[k]]
    return out


def to_markdown(report: dict) -> str:
    s = report["summary"]
    g = report["generator"]
    out = [
        f"# {report['title']}",
        "",
        (
            f"Generated by symtop {g['symtop']} (SymPy {g['sympy']}, mpmath {g['mpmath']}, "
            f"Python {g['python']})."
        ),
        "",
        "## Summary",
        "",
        f"{s['as_expected']}/{s['total']} claims have their expected status"
        + (f"; total time {s['seconds']:.2f} s." if s["seconds"] is not None else "."),
        "",
        "| status | claims |",
        "|---|---|",
    ]
    out += [f"| {k} | {v} |" for k, v in s["by_status"].items()]
    if s["unexpected"]:
        out += ["", "**Unexpected status:** " + ", ".join(f"`{i}`" for i in s["unexpected"])]
    out += ["", "## Misprints", ""]
    if report["misprints"]:
        out += [
            "| label | printed | corrected | smallest change | proved by |",
            "|---|---|---|---|---|",
        ]
        for m in report["misprints"]:
            ch = "; ".join(d for c in m["changes"] for d in c["diff"])
            note = (
                _md_code(m["note"]) + (f" (computed: {_md_code(ch)})" if ch else "")
                if m["note"]
                else _md_code(ch)
            )
            out.append(
                f"| {m['label'] or m.get('display') or '—'} | {_md_code(m['printed_latex'])} "
                f"| {_md_code(m['corrected'])} | {note} | `{m['claim']}` |"
            )
    else:
        out.append("No claim has the status misprint.")
    out.append("")
    shown = _shown_sections(report["sections"])
    for sec in report["sections"]:
        if sec["number"] not in shown:
            continue
        hashes = "##" if "." not in sec["number"] else "###"
        out += [f"{hashes} {sec['number']} {sec['title'].replace('--', '–')}", ""]
        for e in sec["claims"]:
            out += _md_claim(e)
        if sec.get("uncovered"):
            out += [
                "**Formulas of this section without a claim yet:** "
                + ", ".join(
                    f"`{u['key']}` ({u['kind']}, line {u['line']})" for u in sec["uncovered"]
                ),
                "",
            ]
    if report.get("coverage"):
        out += coverage_markdown(report["coverage"])
    return "\n".join(out).rstrip() + "\n"


# --- LaTeX ------------------------------------------------------------------------------------


def _tex_time(sec: float | None) -> str:
    return "" if sec is None else f"\\quad\\textbf{{Time:}} {sec:.3f}\\,s"


def _tex_cert(title: str, d: dict | None) -> list[str]:
    if not d:
        return []
    re_ = {True: " Re-checked independently: yes.", False: r" Re-check: \textbf{failed}.", None: ""}
    out = [
        f"\\item[{title}] ({L.text(d['kind'])}) {L.text(d['summary'])} \\emph{{{L.text(d['shows'])}}}."
        + re_[d["rechecked"]]
    ]
    if d.get("residue") and d["residue"] != "0":
        out.append(r"Residue: " + L.tt(d["residue"], limit=400))
    return out


def _tex_claim(e: dict) -> list[str]:
    mark = "as expected" if e["ok"] else r"\textbf{UNEXPECTED}"
    lab = f"label \\texttt{{{L.text(e['label'])}}}" if e["label"] else "unlabelled"
    out = [
        f"\\subsubsection*{{\\texttt{{{L.text(e['id'])}}} --- {L.text(e['title'])}}}",
        (
            f"\\noindent {lab}\\quad\\textbf{{Status:}} {L.text(e['status'])} (expected "
            f"{L.text(e['expected'])}, {mark}){_tex_time(e['seconds'])}"
        ),
        "",
    ]
    if e["statement"]:
        out += [r"\noindent\textbf{Statement.} " + L.text(e["statement"]), ""]
    out += [
        r"\noindent\textbf{Printed} (the seed's \LaTeX):",
        L.printed(e["printed_latex"]),
        r"\noindent\textbf{Transcription} (SymPy):",
        e["printed_tex"] or "",
    ]
    if e["corrected"] is not None:
        out += [r"\noindent\textbf{Corrected:}", e["corrected_tex"] or ""]
        if e["correction_note"]:
            out += [
                r"\noindent\textbf{Change} (printed text): "
                + L.tt(e["correction_note"], limit=600),
                "",
            ]
        for ch in e["changes"]:
            out += [
                r"\noindent\textbf{Change} (computed, "
                + L.tt(ch["key"])
                + "): "
                + "; ".join(L.tt(d, limit=300) for d in ch["diff"]),
                "",
            ]
    out.append(r"\begin{description}")
    for k in ("conventions", "hypotheses"):
        if e[k]:
            out.append(f"\\item[{k.capitalize()}] " + "; ".join(L.text(v) for v in e[k]))
    out.append(r"\item[Method] " + L.text(e["method"]))
    if e["status"] == "misprint":
        out += _tex_cert("Printed formula refuted", e["certificate"])
        out += _tex_cert("Corrected formula proved", e["corrected_certificate"])
    else:
        out += _tex_cert("Certificate", e["certificate"])
    w = e["witness"]
    if w:
        ok = "agrees" if w["agrees"] else r"\textbf{disagrees}"
        out.append(
            f"\\item[Witness] {L.text(w['method'])}, {w['digits']} digits: max residual "
            f"{L.text(w['max_residual'])} (tolerance {L.text(w['tolerance'])}), {ok}."
            + (" " + L.text(w["detail"]) + "." if w.get("detail") else "")
        )
    else:
        out.append(r"\item[Witness] none.")
    if e["error"]:
        out.append(r"\item[Error] " + L.tt(e["error"].splitlines()[0], limit=300))
    out.append(r"\end{description}")
    return out + [""]


def _tex_misprints(rows: list[dict]) -> list[str]:
    out = [r"\section*{Misprints}", r"\addcontentsline{toc}{section}{Misprints}"]
    if not rows:
        return out + ["No claim has the status misprint.", ""]
    out += [
        (
            "Generated from the results: an entry exists exactly when the printed formula is refuted "
            "exactly and the corrected one is proved.  The change is given as the claim states it "
            "(in the seed's \\LaTeX) and as computed from the two transcriptions."
        ),
        "",
        (
            r"{\small\begin{longtable}{>{\raggedright}p{0.16\linewidth}>{\raggedright}p{0.2\linewidth}"
            r">{\raggedright\arraybackslash}p{0.56\linewidth}}"
        ),
        r"label & claim & smallest change \\ \hline\endhead",
    ]
    for m in rows:
        note = L.tt(m["note"], limit=300) if m["note"] else ""
        out.append(
            f"{L.text(m['label'] or m.get('display') or '--')} & \\texttt{{{L.text(m['claim'])}}} "
            f"& {note} \\\\"
        )
    out += [r"\end{longtable}}", r"\begin{description}"]
    for m in rows:
        ch = "; ".join(L.tt(d, limit=300) for c in m["changes"] for d in c["diff"])
        out += [
            (
                f"\\item[{L.text(m['label'] or m.get('display') or '--')}] (claim "
                f"\\texttt{{{L.text(m['claim'])}}}) printed:"
            ),
            L.printed(m["printed_latex"]),
            "corrected (transcription):",
            m["corrected_tex"] or "",
            "change: "
            + (L.tt(m["note"], limit=300) + "; " if m["note"] else "")
            + "computed: "
            + ch
            + ".",
            "",
        ]
    out += [r"\end{description}", ""]
    return out


def _tex_coverage(cov: dict) -> list[str]:
    out = [
        r"\section*{Coverage of the seed}",
        r"\addcontentsline{toc}{section}{Coverage of the seed}",
        (
            "Every labelled equation and every unlabelled display of the seed, and the claims that "
            "check it (derived from the registry and the seed)."
        ),
        "",
        (
            r"\begin{longtable}{>{\raggedright}p{0.34\linewidth}p{0.08\linewidth}p{0.06\linewidth}"
            r">{\raggedright\arraybackslash}p{0.42\linewidth}}"
        ),
        r"formula & kind & section & claims / reason \\ \hline\endhead",
    ]
    for e in cov["entries"]:
        if e["kind"] in ("figure", "section"):
            continue
        what = (
            ", ".join(r"\texttt{" + L.text(c) + "}" for c in e["claims"])
            if e["claims"]
            else L.text(e["reason"])
            + (
                " (via " + ", ".join(r"\texttt{" + L.text(v) + "}" for v in e["via"]) + ")"
                if e["via"]
                else ""
            )
            if e["reason"]
            else r"\textbf{no claim yet}"
        )
        desc = f" {L.text(e['description'])}" if e["kind"] in ("display", "text") else ""
        out.append(
            f"\\texttt{{{L.text(e['key'])}}}{desc} & {e['kind']} & {L.text(e['section'])} & {what} \\\\"
        )
    out += [r"\end{longtable}", ""]
    figs = [L.text(e["key"]) for e in cov["entries"] if e["kind"] == "figure"]
    secs = [L.text(e["key"]) for e in cov["entries"] if e["kind"] == "section"]
    out += [
        f"Not checkable: figure captions ({', '.join(figs)}); section labels ({', '.join(secs)}).",
        "",
    ]
    if cov["missing"]:
        out += [
            r"\noindent\textbf{Formulas without a claim:} "
            + ", ".join(r"\texttt{" + L.text(k) + "}" for k in cov["missing"])
            + ".",
            "",
        ]
    if cov.get("not_verbatim"):
        out += [
            "Claims whose printed \\LaTeX{} is not found verbatim in the seed (a formula the paper "
            "does not print, or a transcription to review): "
            + ", ".join(r"\texttt{" + L.text(i) + "}" for i in cov["not_verbatim"])
            + ".",
            "",
        ]
    for k, title in (("problems", "Coverage problems"), ("seed_notes", "Notes on the seed")):
        if cov.get(k):
            out += [r"\paragraph{" + title + r".}", r"\begin{itemize}"]
            out += [r"\item " + L.text(p) for p in cov[k]]
            out += [r"\end{itemize}", ""]
    return out


def to_latex(report: dict, seed: str | None = None) -> str:
    """A standalone amsmath document, section by section like the paper."""
    entries = [e for sec in report["sections"] for e in sec["claims"]]
    formulas = [e["printed_latex"] for e in entries]
    s = report["summary"]
    g = report["generator"]
    out = [
        L.preamble(L.text(report["title"]), formulas, seed=seed),
        r"\begin{document}",
        r"\maketitle",
        (
            f"\\noindent Generated by symtop {L.text(g['symtop'])} (SymPy {L.text(g['sympy'])}, "
            f"mpmath {L.text(g['mpmath'])}, Python {L.text(g['python'])})."
        ),
        "",
        r"\section*{Summary}",
        r"\addcontentsline{toc}{section}{Summary}",
        f"{s['as_expected']} of {s['total']} claims have their expected status"
        + (f"; total time {s['seconds']:.2f}\\,s." if s["seconds"] is not None else "."),
        "",
        r"\begin{tabular}{lr}",
        r"status & claims \\ \hline",
    ]
    out += [f"{L.text(k)} & {v} \\\\" for k, v in s["by_status"].items()]
    out += [r"\end{tabular}", ""]
    if s["unexpected"]:
        out += [
            r"\noindent\textbf{Unexpected status:} "
            + ", ".join(r"\texttt{" + L.text(i) + "}" for i in s["unexpected"]),
            "",
        ]
    out += [r"\tableofcontents", ""]
    out += _tex_misprints(report["misprints"])
    shown = _shown_sections(report["sections"])
    for sec in report["sections"]:
        if sec["number"] not in shown:
            continue
        cmd = "section" if "." not in sec["number"] else "subsection"
        out += [
            f"\\{cmd}*{{{L.text(sec['number'])}\\quad {_title_tex(sec['title'])}}}",
            f"\\addcontentsline{{toc}}{{{cmd}}}{{{L.text(sec['number'])} {_title_tex(sec['title'])}}}",
            "",
        ]
        for e in sec["claims"]:
            out += _tex_claim(e)
        if sec.get("uncovered"):
            out += [
                r"\noindent\textbf{Formulas of this section without a claim yet:} "
                + ", ".join(
                    f"\\texttt{{{L.text(u['key'])}}} ({u['kind']}, line {u['line']})"
                    for u in sec["uncovered"]
                )
                + ".",
                "",
            ]
    if report.get("coverage"):
        out += _tex_coverage(report["coverage"])
    out.append(r"\end{document}")
    return "\n".join(out) + "\n"


def _shown_sections(sections: list[dict]) -> set[str]:
    """Sections with claims (or formulas lacking one), and the parents of such subsections."""
    out = {s["number"] for s in sections if s["claims"] or s.get("uncovered")}
    return out | {n.split(".")[0] for n in out}


def _title_tex(t: str) -> str:
    # titles come from the seed: keep its dashes, escape everything else
    return "--".join(L.text(p) for p in t.split("--"))


__all__ = [
    "build",
    "claim_entry",
    "describe_certificate",
    "formula_changes",
    "misprint_rows",
    "smallest_change",
    "to_json",
    "to_latex",
    "to_markdown",
]
