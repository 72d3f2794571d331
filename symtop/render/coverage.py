"""Coverage: every formula of the seed, and the claims that check it.

Nothing here is asserted by hand that can be derived.  The seed (the paper's
LaTeX source) is read and

* every ``\\label`` / ``\\eq[…]`` / ``\\eqc[…]`` / ``\\eqa[…]`` is extracted and
  classified (``equation``, ``figure`` or ``section``) by where it stands;
* every unlabelled display ``$$ … $$`` is extracted;
* the paper's section headings give the section number of each of them.

A labelled equation is covered by the registry's claims whose ``label`` is
that label.  The unlabelled displays have no label to key on, so the list
:data:`UNLABELLED` (the only hand-written part) names each display by a LaTeX
snippet that must occur in exactly one display, with a short description,
the claim ids that check it, or the reason it is not a checkable statement.
Claims without a label are also matched automatically to a display when
their ``printed_latex`` is (after normalisation) that display or a part of it.

The seed is located as package data (``symtop/data/seed.tex``) first, then as
``../shared/seed/*.txt`` next to the repository.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path

from symtop.claims import Claim

SEED_NAME = "000_bbc45825a33d3676.txt"


class SeedNotFound(FileNotFoundError):
    pass


def seed_path() -> Path:
    """The seed file: package data first, then ``<repo>/../shared/seed/``."""
    try:
        p = resources.files("symtop").joinpath("data", "seed.tex")
        if p.is_file():
            return Path(str(p))
    except (ModuleNotFoundError, FileNotFoundError):  # pragma: no cover - odd installs
        pass
    repo = Path(__file__).resolve().parents[2]
    for cand in (repo.parent / "shared" / "seed" / SEED_NAME, repo / "shared" / "seed" / SEED_NAME):
        if cand.is_file():
            return cand
    raise SeedNotFound(
        "the paper's LaTeX source (symtop/data/seed.tex or ../shared/seed/) is missing"
    )


@lru_cache(maxsize=4)
def seed_text(path: str | None = None) -> str:
    return Path(path or seed_path()).read_text(encoding="utf-8")


# --- the structure of the seed ----------------------------------------------------------------


@dataclass(frozen=True)
class Heading:
    number: str  # "1", "1.1", "2", …
    title: str  # as LaTeX (seed macros kept)
    offset: int
    label: str | None = None


@dataclass(frozen=True)
class SeedLabel:
    label: str
    kind: str  # "equation" | "figure" | "section"
    form: str  # "equation" (environment), "eq", "eqc", "eqa", or "label" (a \label elsewhere)
    line: int
    section: str  # the paper's section number at that point
    latex: str = ""  # the formula body for equations (label removed)


@dataclass(frozen=True)
class Display:
    """An unlabelled display ``$$ … $$`` of the seed."""

    line: int
    section: str
    latex: str


_HEAD = re.compile(r"\\(section|subsection)\s*\*?\s*\{")
_EQ = re.compile(r"\\(eqc|eqa|eq)\s*\[([^\]]*)\]\s*\{")
_LABEL = re.compile(r"\\label\s*\{([^}]*)\}")
_BEGIN_EQ = re.compile(r"\\begin\s*\{equation\}")
_END_EQ = re.compile(r"\\end\s*\{equation\}")
_FIG = re.compile(r"\\(fig|ffig|wfig)\b")
_DISPLAY = re.compile(r"\$\$(.*?)\$\$", re.DOTALL)


def _group(text: str, i: int) -> tuple[str, int]:
    """The brace group whose ``{`` is at ``text[i]``: (content, index after the ``}``)."""
    assert text[i] == "{"
    depth = 0
    for j in range(i, len(text)):
        ch = text[j]
        if ch == "{" and text[j - 1] != "\\":
            depth += 1
        elif ch == "}" and text[j - 1] != "\\":
            depth -= 1
            if depth == 0:
                return text[i + 1 : j], j + 1
    raise ValueError(f"unbalanced braces from offset {i}")


def _body(text: str) -> tuple[str, int]:
    """The text up to the bibliography (offsets kept), and where the body starts."""
    a = text.find(r"\maketitle")
    m = re.search(r"\\begin\s*\{thebibliography\}", text)
    return text[: m.start() if m else len(text)], (max(a, 0))


@lru_cache(maxsize=4)
def headings(text: str | None = None) -> tuple[Heading, ...]:
    text = text or seed_text()
    out, sec, sub = [], 0, 0
    for m in _HEAD.finditer(text):
        title, end = _group(text, m.end() - 1)
        if m.group(1) == "section":
            sec, sub = sec + 1, 0
            num = str(sec)
        else:
            sub += 1
            num = f"{sec}.{sub}"
        lab = _LABEL.match(text[end:].lstrip())
        out.append(Heading(num, " ".join(title.split()), m.start(), lab.group(1) if lab else None))
    return tuple(out)


def _section_at(heads: Sequence[Heading], offset: int) -> str:
    num = "0"
    for h in heads:
        if h.offset <= offset:
            num = h.number
    return num


def _line(text: str, offset: int) -> int:
    return text.count("\n", 0, offset) + 1


@lru_cache(maxsize=4)
def seed_labels(text: str | None = None) -> tuple[SeedLabel, ...]:
    """Every label of the seed, classified by where it stands."""
    text = text or seed_text()
    body, _ = _body(text)
    heads = headings(text)
    head_labels = {h.label for h in heads if h.label}
    found: list[tuple[int, SeedLabel]] = []
    for m in _EQ.finditer(body):
        content, _end = _group(body, m.end() - 1)
        found.append(
            (
                m.start(),
                SeedLabel(
                    m.group(2).strip(),
                    "equation",
                    m.group(1),
                    _line(text, m.start()),
                    _section_at(heads, m.start()),
                    content.strip(),
                ),
            )
        )
    envs = [(b.start(), e.end()) for b, e in zip(_BEGIN_EQ.finditer(body), _END_EQ.finditer(body))]
    for m in _LABEL.finditer(body):
        lab = m.group(1).strip()
        pos = m.start()
        env = next(((a, b) for a, b in envs if a < pos < b), None)
        if env is not None:
            inner = body[env[0] : env[1]]
            inner = _END_EQ.sub("", _BEGIN_EQ.sub("", _LABEL.sub("", inner))).strip()
            found.append(
                (
                    pos,
                    SeedLabel(
                        lab,
                        "equation",
                        "equation",
                        _line(text, pos),
                        _section_at(heads, pos),
                        inner,
                    ),
                )
            )
        elif lab in head_labels:
            found.append(
                (pos, SeedLabel(lab, "section", "label", _line(text, pos), _section_at(heads, pos)))
            )
        else:
            figs = [f.start() for f in _FIG.finditer(body, 0, pos)]
            kind = "figure" if figs else "unknown"
            found.append(
                (pos, SeedLabel(lab, kind, "label", _line(text, pos), _section_at(heads, pos)))
            )
    return tuple(s for _, s in sorted(found, key=lambda t: t[0]))


def equation_labels(text: str | None = None) -> tuple[str, ...]:
    """The labels of the seed's equations, in order, each once."""
    out: list[str] = []
    for s in seed_labels(text):
        if s.kind == "equation" and s.label not in out:
            out.append(s.label)
    return tuple(out)


@lru_cache(maxsize=4)
def displays(text: str | None = None) -> tuple[Display, ...]:
    """Every unlabelled display ``$$ … $$`` of the body."""
    text = text or seed_text()
    body, _ = _body(text)
    heads = headings(text)
    return tuple(
        Display(_line(text, m.start()), _section_at(heads, m.start()), m.group(1).strip())
        for m in _DISPLAY.finditer(body)
    )


# --- matching LaTeX ---------------------------------------------------------------------------

_SPACING = re.compile(
    r"\\(?:[,;:! ]|q?quad|qq|q(?![a-zA-Z])|left|right|[Bb]igg?[lr]?|displaystyle|ds)"
    r"(?![a-zA-Z])"
)
_ALIAS = {
    r"\gam": r"\gamma",
    r"\vfi": r"\varphi",
    r"\ta": r"\theta",
    r"\lm": r"\lambda",
    r"\bM": r"\bs M",
    r"\boldsymbol": r"\bs",
    r"\mathbf": r"\bf",
    r"\t": r"\text",
    r"\tfrac": r"\frac",
    r"\dfrac": r"\frac",
    r"\varkappa": r"\vk",
    r"\kappa": r"\vk",
}


def normalize_tex(s: str) -> str:
    """A canonical form of a LaTeX formula for matching: spacing and sizing dropped,
    the seed's aliases resolved, braces around one token removed, whitespace gone."""
    s = re.sub(r"\\label\s*\{[^}]*\}", "", s)
    s = re.sub(r"\\\\(\[[^\]]*\])?", " ", s)
    s = s.replace("&", " ")
    for a, b in sorted(_ALIAS.items(), key=lambda kv: -len(kv[0])):
        s = re.sub(re.escape(a) + r"(?![a-zA-Z])", lambda _m, b=b: b, s)
    s = _SPACING.sub(" ", s)
    s = re.sub(r"\s+", " ", s)
    s = re.sub(r"\s*([{}()\[\]^_=+\-,.;&|<>/*])\s*", r"\1", s)
    for _ in range(3):
        s = re.sub(r"\{(\\?[A-Za-z0-9]|\\[A-Za-z]+)\}", r"\1", s)
    s = re.sub(r"(?<![A-Za-z])\s+|\s+(?![A-Za-z])", "", s)
    return s.strip(" ,.;")


def loose_tex(s: str) -> str:
    """:func:`normalize_tex` without layout: environments, ``\\alig``/``\\arr`` wrappers and
    all braces dropped (for "this claim quotes that display" tests)."""
    s = normalize_tex(s)
    s = re.sub(r"\\(?:begin|end)\{[^}]*\}(?:\{[^}]*\})?|\\arr\[[^\]]*\]|\\alig(?![a-zA-Z])", "", s)
    return s.replace("{", "").replace("}", "").strip(",.; ")


def quotes(claim_latex: str, display_latex: str) -> bool:
    """The claim's printed LaTeX contains the display, or quotes most of it: every
    comma-separated piece of the claim occurs in the display and together they make at least
    half of it (compared without layout, see :func:`loose_tex`).  A changed coefficient or
    sign makes a piece differ, so a different formula is not taken for a quote."""
    a, b = loose_tex(claim_latex), loose_tex(display_latex)
    if not a or not b:
        return False
    if b in a:
        return True
    pieces = [p for p in re.split(r"[,;]", a) if p]
    return bool(pieces) and all(p in b for p in pieces) and sum(map(len, pieces)) >= 0.5 * len(b)


def tex_matches(part: str, whole: str, ratio: float = 0.85) -> bool:
    """``part`` is (after normalisation) contained in ``whole``, or nearly equal to it."""
    a, b = normalize_tex(part), normalize_tex(whole)
    if not a or not b:
        return False
    if a in b or (len(a) > 0.6 * len(b) and b in a):
        return True
    return difflib.SequenceMatcher(None, a, b, autojunk=False).ratio() >= ratio


# --- the unlabelled displays (the one hand-written list) --------------------------------------


@dataclass(frozen=True)
class Unlabelled:
    """An unlabelled display: a key, what it is, a snippet that identifies it, its claims
    (or why it is not checkable)."""

    key: str
    description: str
    snippet: str
    claims: tuple[str, ...] = ()
    reason: str = ""


UNLABELLED: tuple[Unlabelled, ...] = (
    Unlabelled(
        "quintic",
        "the quintic P(s) of the Kovalevskaya quadrature g2p4f2",
        r"P(s)=\Bigl(\Bigl(2s+\frac{h}{2}\Bigr)^2",
    ),
    Unlabelled(
        "III.first-integral",
        "class III, c = 0: first integral of g2p4f11",
        r"\frac{\dot\vfi^2}{\cos\vfi}+2h\cos\vfi=c_1",
    ),
    Unlabelled(
        "III.remark-c",
        "class III, remark: the equation for c ≠ 0",
        r"\dot\vfi^2=2 (x- (k+c^2) \cos\vfi) \cos\vfi",
    ),
    Unlabelled(
        "III.theta-dot",
        "class III: the equation for the angle θ",
        r"\dot\ta=-M_3=-\sqrt{M_1^2+M_3^2}\cos\vfi",
    ),
    Unlabelled(
        "III.theta-dot-reduced",
        "class III: the θ equation on h = k",
        r"\dot\ta =\sqrt {2k} \cos\vfi\cos\ta",
    ),
    Unlabelled(
        "III.u-dot",
        "class III: the u equation after cos θ = 1/ch u",
        r"\dot u =\sqrt {2k} \cos\vfi.",
    ),
    Unlabelled(
        "III.solutions",
        "class III, c = 0, h = k: the table of solutions (cn, dn, 1/ch)",
        r"\zeta =\t {cn} (\sqrt x t, \, k_0)",
    ),
    Unlabelled(
        "IV.t-range",
        "class IV: the range of the parameter t of g2p4f*",
        r"t\in (-\infty,\,0) \cup (c,\,+\infty)",
    ),
    Unlabelled(
        "IV.c0", "class IV, c = 0: the branches IVa, IVb", r"h^2=k^2+x^2 &\t {(branch IVa)}"
    ),
    Unlabelled(
        "BS.relations",
        "Bobylev–Steklov: the invariant relations M2 = 0, M1 = m",
        r"M_2=0, \q M_1=m =\const",
    ),
    Unlabelled("BS.gamma", "Bobylev–Steklov: γ as a function of M3", r"\gam_1 =\frac cm-M_3^2"),
    Unlabelled(
        "BS.hk",
        "Bobylev–Steklov: h and k² in terms of m",
        r"h = \frac 12 m^2-\frac cm, \q k^2=1 +\frac 12 m^4+cm",
    ),
    Unlabelled(
        "BS.c0",
        "Bobylev–Steklov, c = 0: the pendulum in the equatorial plane",
        r"M_1=m=0, \q \gam_3=0",
    ),
    Unlabelled(
        "IV.asymptotic-h=x",
        "class IV, h = x: the solution asymptotic to the equilibrium",
        r"s_1=1-2\th u",
    ),
    Unlabelled(
        "rem.S",
        "remark: the projections S1, S3 on the semimoving axes",
        r"S_1=M_1\gam_1+M_2\gam_2, \q S_3=M_1\gam_2-M_2\gam_1",
    ),
    Unlabelled(
        "rem.F-S",
        "remark: the Kovalevskaya integral as a sum of squares in S",
        r"x(M_1S_1+M_2S_2)+x^2(\gam_1^2+",
    ),
    Unlabelled(
        "rem.F-angles", "remark: the Kovalevskaya integral in G, λ, θ", r"F = \frac 14 G^4\sin^2\lm"
    ),
    Unlabelled(
        "rem.so3",
        "remark: the nonlinear transformation preserving so(3)",
        r"K_1=\frac{M_1^2-M_2^2}{2\sqrt{M_1^2+M_2^2}}",
    ),
    Unlabelled(
        "GC.HF",
        "Goryachev–Chaplygin: the Hamiltonian H and the integral F",
        r"F&=M_3(M_1^2+M_2^2)+xM_1\gamma_3",
        claims=("sec3.HF",),
    ),
    Unlabelled(
        "GC.P1P2",
        "Goryachev–Chaplygin: the polynomials P1(u), P2(v) of g2p5f2",
        r"P_1 (u) & = -\Bigl (u^3-\frac 12 (h-x) u-\frac 14 f\Bigr)",
    ),
    Unlabelled(
        "GC.branches",
        "Goryachev–Chaplygin: the branches I, II, III of the diagram",
        r"h =\frac 32 t^2+1, & f=t^3",
    ),
)

# Labelled equations that are definitions rather than statements: the reason, and the
# claims through which their content is checked.  Kept minimal on purpose.
LABEL_NOTES: dict[str, tuple[str, tuple[str, ...]]] = {
    "Def2": (
        ("a definition (the Hamiltonian form ẋ = {x, H}); its content is checked where it is used"),
        ("Def1", "Def6"),
    ),
}


# --- the coverage table ----------------------------------------------------------------------


@dataclass(frozen=True)
class Entry:
    """One row of the coverage table."""

    key: str  # the label, or the key of an unlabelled display, or a claim id for text claims
    kind: str  # "equation" | "display" | "text" | "figure" | "section"
    section: str
    line: int
    description: str
    claims: tuple[str, ...] = ()
    via: tuple[str, ...] = ()  # claims checking its content elsewhere (definitions)
    reason: str = ""

    @property
    def covered(self) -> bool:
        return bool(self.claims) or bool(self.reason)

    @property
    def status(self) -> str:
        if self.claims:
            return "claims"
        if self.reason:
            return (
                "not checkable"
                if self.kind in ("figure", "section") or not self.via
                else "definition"
            )
        return "MISSING"

    def to_dict(self) -> dict:
        return {
            "key": self.key,
            "kind": self.kind,
            "section": self.section,
            "line": self.line,
            "description": self.description,
            "claims": list(self.claims),
            "via": list(self.via),
            "reason": self.reason,
            "status": self.status,
        }


@dataclass(frozen=True)
class Coverage:
    """The table; ``problems`` are faults of the coverage data (a test fails on them);
    ``seed_notes`` are facts about the seed itself (a label defined twice, a dangling ``\\ref``)."""

    entries: tuple[Entry, ...]
    problems: tuple[str, ...] = field(default=())
    seed_notes: tuple[str, ...] = field(default=())
    not_verbatim: tuple[str, ...] = field(
        default=()
    )  # claims whose printed LaTeX is not in the seed

    def missing(self, kinds: Iterable[str] = ("equation", "display")) -> list[Entry]:
        kinds = tuple(kinds)
        return [e for e in self.entries if e.kind in kinds and not e.covered]

    def to_dict(self) -> dict:
        return {
            "entries": [e.to_dict() for e in self.entries],
            "problems": list(self.problems),
            "seed_notes": list(self.seed_notes),
            "not_verbatim": list(self.not_verbatim),
            "missing": [e.key for e in self.missing()],
        }


def display_of(u: Unlabelled, ds: Sequence[Display]) -> list[Display]:
    snip = normalize_tex(u.snippet)
    return [d for d in ds if snip and snip in normalize_tex(d.latex)]


def coverage(
    claims: Sequence[Claim],
    text: str | None = None,
    unlabelled: Sequence[Unlabelled] = UNLABELLED,
    notes: dict[str, tuple[str, tuple[str, ...]]] | None = None,
) -> Coverage:
    """The coverage table of ``claims`` against the seed."""
    notes = LABEL_NOTES if notes is None else notes
    text = text or seed_text()
    labs = seed_labels(text)
    ds = displays(text)
    ids = {c.id for c in claims}
    by_label: dict[str, list[str]] = {}
    for c in claims:
        if c.label:
            by_label.setdefault(c.label, []).append(c.id)
    problems: list[str] = []
    notes_seed: list[str] = []
    entries: list[Entry] = []
    seen: set[str] = set()
    all_labels = {s.label for s in labs}
    for s in labs:
        if s.label in seen:
            notes_seed.append(
                f"label {s.label!r} is defined twice in the seed (lines "
                f"{', '.join(str(t.line) for t in labs if t.label == s.label)})"
            )
            continue
        seen.add(s.label)
        if s.kind == "equation":
            reason, via = notes.get(s.label, ("", ()))
            entries.append(
                Entry(
                    s.label,
                    "equation",
                    s.section,
                    s.line,
                    f"\\{s.form}[{s.label}]",
                    tuple(by_label.get(s.label, ())),
                    via,
                    reason,
                )
            )
        else:
            why = {"figure": "a figure caption", "section": "a section heading"}.get(
                s.kind, "a label outside equations and figures"
            )
            entries.append(
                Entry(
                    s.label,
                    s.kind,
                    s.section,
                    s.line,
                    why,
                    tuple(by_label.get(s.label, ())),
                    reason=why,
                )
            )
    # unlabelled displays: hand-written keys and claims, plus claims matched by their LaTeX
    matched: set[str] = set()
    used: dict[int, str] = {}
    for u in unlabelled:
        hits = display_of(u, ds)
        if len(hits) != 1:
            problems.append(
                f"UNLABELLED {u.key!r}: its snippet occurs in {len(hits)} displays "
                "(must be exactly one)"
            )
        for cid in u.claims:
            if cid not in ids:
                problems.append(f"UNLABELLED {u.key!r} names claim {cid!r}, which does not exist")
        d = hits[0] if hits else None
        if d is not None:
            if d.line in used:
                problems.append(
                    f"display at line {d.line} is named by both {used[d.line]!r} and {u.key!r}"
                )
            used[d.line] = u.key
        # claims whose printed LaTeX is this display, most of it, or contains it (a labelled
        # claim may quote the display that follows its equation, e.g. g2p4f2 the quintic P(s))
        auto = [
            c.id
            for c in claims
            if d is not None
            and c.id not in u.claims
            and (
                (not c.label and tex_matches(c.printed_latex, d.latex))
                or quotes(c.printed_latex, d.latex)
            )
        ]
        cl = tuple(cid for cid in u.claims if cid in ids) + tuple(auto)
        matched.update(cl)
        entries.append(
            Entry(
                u.key,
                "display",
                d.section if d else "?",
                d.line if d else 0,
                u.description,
                cl,
                reason=u.reason,
            )
        )
    for d in ds:
        if d.line not in used:
            problems.append(f"display at line {d.line} ({d.latex[:40]!r}…) has no UNLABELLED entry")
    for c in claims:
        if c.label and c.label not in all_labels:
            problems.append(f"claim {c.id!r} carries label {c.label!r}, which is not in the seed")
        if not c.label and c.id not in matched:
            entries.append(Entry(c.id, "text", c.section, 0, c.title, (c.id,)))
    body, _ = _body(text)
    for ref in sorted(set(re.findall(r"\\(?:eq)?ref\s*\{([^}]*)\}", body)) - all_labels):
        notes_seed.append(f"\\ref{{{ref}}} refers to a label the seed does not define")
    order = {"equation": 0, "display": 0, "text": 1, "figure": 2, "section": 3, "unknown": 3}
    entries.sort(key=lambda e: (order.get(e.kind, 4), _sec_key(e.section), e.line))
    return Coverage(
        tuple(entries), tuple(problems), tuple(notes_seed), tuple(not_verbatim(claims, text))
    )


def not_verbatim(claims: Sequence[Claim], text: str | None = None) -> list[str]:
    """Ids of claims whose ``printed_latex`` is not (after normalisation) found in the seed:
    at their label's equation, or for unlabelled claims in a display or anywhere in the text.
    A claim stating a formula the paper does not print (e.g. a generalisation) lands here."""
    text = text or seed_text()
    eqs = {s.label: s.latex for s in seed_labels(text) if s.kind == "equation"}
    ds = displays(text)
    body, start = _body(text)
    flat = " ".join(re.sub(r"\\(?:eq)?ref\s*\{([^}]*)\}", r"\1", body[start:]).split())
    flat_tex = normalize_tex(body[start:])
    out = []
    for c in claims:
        p = c.printed_latex
        m = re.fullmatch(r"\\text\s*\{(.*)\}\.?", p.strip(), re.DOTALL)
        if m:
            ok = " ".join(m.group(1).split()).lower() in flat.lower()
        elif c.label in eqs:
            ok = tex_matches(p, eqs[c.label])
        else:
            ok = any(tex_matches(p, d.latex) for d in ds) or normalize_tex(p) in flat_tex
        if not ok:
            out.append(c.id)
    return out


def _sec_key(s: str) -> tuple:
    return tuple(int(p) if p.isdigit() else 99 for p in s.split("."))


__all__ = [
    "LABEL_NOTES",
    "UNLABELLED",
    "Coverage",
    "Display",
    "Entry",
    "Heading",
    "SeedLabel",
    "SeedNotFound",
    "Unlabelled",
    "coverage",
    "displays",
    "equation_labels",
    "headings",
    "loose_tex",
    "normalize_tex",
    "quotes",
    "seed_labels",
    "seed_path",
    "seed_text",
    "tex_matches",
]
