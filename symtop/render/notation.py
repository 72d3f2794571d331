"""The paper's notation for every name a transcription uses (display only).

The transcriptions name their symbols in ASCII (``g1`` for γ₁, ``k2`` for k², ``phidd`` for
φ̈, ``M1,M2`` for the bracket {M₁, M₂}); this module gives each the LaTeX of the paper
(Borisov & Mamaev 2001, §1–§3) and a Unicode form for the terminal:

* :func:`symbol_latex` / :func:`symbol_unicode` — one name (explicit table, then rules for
  indices, dots, squares, brackets, partials and Appelrot class numerals);
* :func:`expr_latex` / :func:`expr_unicode` — a SymPy value in that notation;
* :func:`formula_rows` — a :class:`~symtop.claims.Formula` as displayed equations (an ``Eq`` is
  shown as itself, ``lhs``/``rhs`` as one equation, a residual as ``… = 0``, the keys of Def6 as
  time derivatives, the coefficients of g2p5f2 as its two differential relations);
* :func:`diff` — the formula-level difference of a printed and a corrected formula: the
  changed sub-terms of each, wrapped so that they print ``\\boxed{…}`` (never truncated).

Nothing here decides anything; it only prints.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Mapping

import sympy as sp
from sympy.printing.latex import LatexPrinter
from sympy.printing.pretty.pretty import PrettyPrinter

from symtop.claims import Formula
from symtop.render.tex import text

# --- symbols ----------------------------------------------------------------------------------

GREEK = {
    "alpha": r"\alpha",
    "beta": r"\beta",
    "gamma": r"\gamma",
    "delta": r"\delta",
    "epsilon": r"\varepsilon",
    "zeta": r"\zeta",
    "eta": r"\eta",
    "theta": r"\theta",
    "kappa": r"\varkappa",
    "lambda": r"\lambda",
    "mu": r"\mu",
    "nu": r"\nu",
    "xi": r"\xi",
    "rho": r"\rho",
    "sigma": r"\sigma",
    "tau": r"\tau",
    "phi": r"\varphi",
    "psi": r"\psi",
    "omega": r"\omega",
    "Phi": r"\Phi",
    "Psi": r"\Psi",
}
LETTER = {
    "g": r"\gamma",
    "w": r"\omega",
    "al": r"\alpha",
    "be": r"\beta",
    "lam": r"\lambda",
}  # g1 → γ₁ (Poisson vector), w1 → ω₁ (Def1)

# names whose LaTeX no rule gives (helper names of the transcriptions get the paper's object)
SYMBOLS: dict[str, str] = {
    "k2": "k^2",  # Kovalevskaya's constant, k² = F3 (Def8); g2p4f9's k_2 is an override below
    "G2": "G^2",
    "rho2": r"\rho^2",
    "phid2": r"\dot\varphi^2",
    "sumsq": "M_1^2 + M_2^2",  # Chaplygin's variables g2p5f1: M₁² + M₂² = 4uv
    "radicand": "W^2",  # g2p4f1: W = √(R₁R₂)
    "sh": r"\sinh u",
    "ch": r"\cosh u",  # sec2.2.BS.elementary (th u = sh u / ch u); g2p4f6: ch = cosh
    "ci": "c^{-1}",
    "c2": "c^2",
    "c4": "c^4",
    "L2_sq": "L_2^2",
    "L3_sq": "L_3^2",
    "s2_sq": "s_1^2 + s_2^2",  # g2p4f18: s₁² + s₂² − 1 = 0
    "dz1_sq": r"\dot z_1^2",
    "dz2_sq": r"\dot z_2^2",
    "dz1_dz2": r"\dot z_1\dot z_2",
    "M3dot_sq": r"\dot M_3^2",
    "energy_lhs": "h",  # sec2.2.III.theta: h = M₁² + M₃² − k₁
    "rho2_rhs": r"\rho^2",  # and ρ² = 2k cos²θ
    "arc_ends": r"\text{ends of the stable arc}",
    "ends": r"\text{ends}",
    "lam": r"\lambda",  # the spectral parameter of a Lax pair
    "gap_pos": r"\text{gap } (t > 0)",
    "gap_neg": r"\text{gap } (t < 0)",
    "range_pos": r"\text{range } (t > 0)",
    "range_neg": r"\text{range } (t < 0)",
    "integral": r"\text{first integral}",
    "multiplier": r"\text{multiplier}",
    "ode_lhs": r"\text{left side of (g2p4f11)}",
    "ode_rhs": r"\text{right side of (g2p4f11)}",
    "ode_power": r"\text{power of }\dot\zeta",
    "condition": r"\text{condition}",
    "component": r"\text{component}",
    "quadratic": r"\text{quadratic for } s_{1,2}",
    "quad": r"M_2M_3",
    "parabola": r"\text{parabola}",
    "branch": r"\text{branch}",
    "upper": r"h_{\max}",
    "lower": r"h_{\min}",
    "coef": r"\text{coefficient}",
    "scale": r"\text{scale}",
    "l_factor": r"\text{factor of } l",
    "power": r"\text{power}",
    "lhs": r"\text{left side}",
    "rhs": r"\text{right side}",
    "n": "n",
    "I_min": r"f_{\min}(\mathrm{I})",
    "Lp": "L'",
    "Gp": "G'",
    "m1": r"m_1",
    "m2": r"m_2",
    "I": r"\mathrm{I}",
    "II": r"\mathrm{II}",
    "III": r"\mathrm{III}",
    "IVa": r"\mathrm{IV}_a",
    "IVa2": r"\mathrm{IV}_{a'}",
    "IVb": r"\mathrm{IV}_b",
    "rho_II": r"\rho_{\mathrm{II}}",
    "rho_III": r"\rho_{\mathrm{III}}",
    "y_plus": "y_+",
    "y_minus": "y_-",
    "Iwdot1": r"(\mathbf{I}\dot{\boldsymbol\omega})_1",
    "Iwdot2": r"(\mathbf{I}\dot{\boldsymbol\omega})_2",
    "Iwdot3": r"(\mathbf{I}\dot{\boldsymbol\omega})_3",
}

# claims where a name means something else than elsewhere (the paper reuses letters)
OVERRIDES: dict[str, dict[str, str]] = {
    "g2p4f9": {"k1": "k_1", "k2": "k_2"},
    "g2p4f10": {"k1": "k_1", "k2": "k_2"},
    "sec2.2.III.theta": {"k1": "k_1", "k2": "k_2"},
    "g2p5f2": {"c1": "c_1", "c2": "c_2"},  # the dt-coefficients, not c²
    "g2p5f2.time": {"c1": "c_1", "c2": "c_2"},
}

# keys that are *names of the object* the value defines (shown on the left of "=")
KEYS: dict[str, str] = {
    "P": "P(s)",
    "P1": "P_1(u)",
    "P2": "P_2(v)",
    "R": "R(z_1, z_2)",
}

_ROMAN = re.compile(r"^(I{1,3}|IV|V)_(\w+?)(0?)$")
_INDEXED = re.compile(r"^([A-Za-z]+?)(\d+)$")
_TRIG = re.compile(r"^(sin|cos|tan)(\w+)$")


def _base(name: str) -> str:
    """A name with no dots, squares or brackets: γ₁, M₁, z, ξ₁, \\varkappa …"""
    if name in GREEK:
        return GREEK[name]
    m = _INDEXED.match(name)
    if m:
        stem, idx = m.groups()
        stem_tex = GREEK.get(stem) or LETTER.get(stem) or (stem if len(stem) == 1 else None)
        if stem_tex is None and len(stem) > 1 and stem[0].isupper() and stem.isalpha():
            stem_tex = stem  # e.g. "Iw" never reaches here; "G" "L" "S" do
        if stem_tex is not None:
            return f"{stem_tex}_{idx}" if len(idx) == 1 else f"{stem_tex}_{{{idx}}}"
    if len(name) == 1:
        return name
    return ""


def _rule(name: str) -> str:
    """The LaTeX of a name by rule, or '' when no rule applies."""
    if "," in name:  # a bracket of Def3: "M1,M2" → {M₁, M₂}
        parts = [symbol_latex(p) for p in name.split(",")]
        return r"\{" + ", ".join(parts) + r"\}"
    m = _TRIG.match(name)
    if m and (m.group(2) in GREEK or _base(m.group(2))):
        return f"\\{m.group(1)}{GREEK.get(m.group(2)) or _base(m.group(2))}"
    if name.startswith("H_"):  # symbolic partials of H (Def3, Def6)
        return rf"\partial H/\partial {symbol_latex(name[2:])}"
    m = _ROMAN.match(name)
    if m:  # Appelrot class quantities: III_f → f_III, II_h0 → h₀ (II)
        roman, what, zero = m.groups()
        sub = (zero + r",\mathrm{" + roman + "}") if zero else r"\mathrm{" + roman + "}"
        return f"{what}_{{{sub}}}"
    for suffix, acc in (("dd", r"\ddot"), ("dot", r"\dot"), ("d", r"\dot")):
        if name.endswith(suffix) and len(name) > len(suffix):
            b = _base(name[: -len(suffix)])
            if b:
                head, _, idx = b.partition("_")
                return f"{acc}{{{head}}}" + (f"_{idx}" if idx else "")
    if name.startswith("d") and len(name) > 1:  # dM3 → Ṁ₃, dg1 → γ̇₁
        b = _base(name[1:])
        if b and name[1:] not in GREEK:
            head, _, idx = b.partition("_")
            return rf"\dot{{{head}}}" + (f"_{idx}" if idx else "")
    if re.fullmatch(r"[a-z]{4,}", name) and name not in GREEK:  # curve, shift: a word as text
        return r"\text{" + name + "}"
    if re.fullmatch(r"[a-z]{2,}(?:_[a-z]{2,})+", name):  # elliptic_sign → "elliptic sign"
        return r"\text{" + name.replace("_", " ") + "}"
    m = re.match(r"^([A-Z]\d+)_([a-z])$", name)  # B1_h → h(B₁): a quantity at a named point
    if m:
        return f"{m.group(2)}({_base(m.group(1))})"
    m = re.match(r"^([A-Za-z])_([A-Za-z]+|\d+)$", name)  # p_phi → p_φ (canonical momenta)
    if m and (m.group(2) in GREEK or len(m.group(2)) == 1 or m.group(2).isdigit()):
        return f"{m.group(1)}_{{{GREEK.get(m.group(2), m.group(2))}}}"
    if name.endswith("sq") and len(name) > 2:  # M2sq → M₂²
        b = _base(name[:-2].rstrip("_"))
        if b:
            return b + "^2"
    return _base(name)


def symbol_latex(name: str, claim: str | None = None) -> str:
    """The paper's LaTeX for one name of a transcription (see the module docstring)."""
    if claim is not None and name in OVERRIDES.get(claim, {}):
        return OVERRIDES[claim][name]
    if name in SYMBOLS:
        return SYMBOLS[name]
    return _rule(name) or r"\mathit{" + name.replace("_", r"\_") + "}"


def has_notation(name: str, claim: str | None = None) -> bool:
    """True when a name gets its LaTeX from the table or a rule (not the italic fallback)."""
    return (
        name in SYMBOLS
        or bool(_rule(name))
        or (claim is not None and name in OVERRIDES.get(claim, {}))
    )


def key_latex(key: str, claim: str | None = None) -> str:
    """A Formula key shown on the left of ``=``: the object the value defines."""
    return KEYS.get(key) or symbol_latex(key, claim)


# --- Unicode (the terminal) ---------------------------------------------------------------------

_UNI_GREEK = {
    r"\alpha": "α",
    r"\beta": "β",
    r"\gamma": "γ",
    r"\delta": "δ",
    r"\varepsilon": "ε",
    r"\zeta": "ζ",
    r"\eta": "η",
    r"\theta": "θ",
    r"\varkappa": "ϰ",
    r"\lambda": "λ",
    r"\mu": "μ",
    r"\nu": "ν",
    r"\xi": "ξ",
    r"\rho": "ρ",
    r"\sigma": "σ",
    r"\tau": "τ",
    r"\varphi": "φ",
    r"\psi": "ψ",
    r"\omega": "ω",
    r"\Phi": "Φ",
    r"\Psi": "Ψ",
    r"\partial": "∂",
    r"\boldsymbol\omega": "ω",
    r"\mathbf{I}": "I",
    r"\sinh": "sinh",
    r"\cosh": "cosh",
    r"\sin": "sin",
    r"\cos": "cos",
    r"\tan": "tan",
    r"\max": "max",
    r"\min": "min",
}
_SUBS = dict(zip("0123456789+-,", "₀₁₂₃₄₅₆₇₈₉₊₋,"))
_SUPS = dict(zip("0123456789+-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻"))


def latex_to_unicode(tex: str) -> str:
    """The small LaTeX of :func:`symbol_latex` as Unicode (γ₁, k², φ̇, {M₁, M₂}, ∂H/∂M₁)."""
    s = tex
    s = re.sub(r"\\text\{([^{}]*)\}", r"\1", s)
    s = re.sub(r"\\math(?:rm|it|bf)\{([^{}]*)\}", r"\1", s)
    for k in sorted(_UNI_GREEK, key=len, reverse=True):
        s = s.replace(k, _UNI_GREEK[k])

    def acc(m: re.Match) -> str:
        mark = "\u0308" if m.group(1) == "ddot" else "\u0307"
        return m.group(2) + mark

    s = re.sub(r"\\(ddot|dot)\{?([^{}\s\\_^]+?)\}?(?=[_^\s]|$|\\|\))", acc, s)
    s = re.sub(r"\\(ddot|dot)\s*([^{}\s])", acc, s)
    s = re.sub(
        r"_\{([0-9+-]+(?:,[0-9+-]+)*)\}|_([0-9+-])",
        lambda m: "".join(_SUBS[c] for c in (m.group(1) or m.group(2))),
        s,
    )
    s = re.sub(
        r"\^\{([0-9+-]+)\}|\^([0-9+-])",
        lambda m: "".join(_SUPS[c] for c in (m.group(1) or m.group(2))),
        s,
    )
    s = s.replace(r"\{", "{").replace(r"\}", "}").replace(r"\,", " ").replace("\\", "")
    return s.replace("{", "").replace("}", "") if "," not in s else s


def symbol_unicode(name: str, claim: str | None = None) -> str:
    return latex_to_unicode(symbol_latex(name, claim))


# --- highlighted sub-terms ----------------------------------------------------------------------


class Changed(sp.Function):
    """A changed sub-term of a formula (prints boxed); never evaluated, only displayed."""

    nargs = 1

    @classmethod
    def eval(cls, arg):  # keep the wrapper, whatever the argument
        return None


class NotationPrinter(LatexPrinter):
    """SymPy's LaTeX printer with the paper's names and boxed :class:`Changed` terms."""

    def __init__(self, claim: str | None = None, **settings):
        settings.setdefault("symbol_names", {})
        super().__init__(settings)
        self.claim = claim

    def _print_Symbol(self, expr, style="plain"):
        return symbol_latex(expr.name, self.claim)

    _FUNC = re.compile(r"^(\\(?:sin|cos|tan|sinh|cosh))(?![a-z])\s*(.*)$")

    def _print_Pow(self, expr, **kw):
        b, e = expr.base, expr.exp
        if isinstance(b, sp.Symbol) and e.is_Integer and e > 1:
            m = self._FUNC.match(symbol_latex(b.name, self.claim))
            if m:  # cos φ squared is cos²φ, not cos φ²
                return f"{m.group(1)}^{{{e}}}{m.group(2) if m.group(2).startswith(chr(92)) else ' ' + m.group(2)}"
        return super()._print_Pow(expr, **kw)

    def _print_Changed(self, expr):
        return r"\boxed{" + self._print(expr.args[0]) + "}"

    def _print_Add(self, expr, order=None):
        terms = self._as_ordered_terms(expr, order=order)
        tex = ""
        for i, term in enumerate(terms):
            if isinstance(term, Changed) and i > 0:  # the sign goes inside the box
                inner = term.args[0]
                if inner.could_extract_minus_sign():
                    tex += r" \allowbreak\boxed{- " + self._print_term(-inner) + "}"
                else:
                    tex += r" \allowbreak\boxed{+ " + self._print_term(inner) + "}"
                continue
            if i == 0:
                pass
            elif term.could_extract_minus_sign():
                tex += " - "
                term = -term
            else:
                tex += " + "
            tex += self._print_term(term)
        return tex

    def _print_term(self, term) -> str:
        t = self._print(term)
        return rf"\left({t}\right)" if self._needs_add_brackets(term) else t


class UnicodePrinter(PrettyPrinter):
    """SymPy's pretty printer with the paper's names (γ₁, k², φ̇)."""

    def __init__(self, claim: str | None = None):
        super().__init__({"use_unicode": True, "wrap_line": False})
        self.claim = claim

    def _print_Symbol(self, e, bold_name=False):
        from sympy.printing.pretty.stringpict import prettyForm

        if e.name.startswith("§"):  # a label already in Unicode (a key of a Formula)
            return prettyForm(e.name[1:])
        return prettyForm(symbol_unicode(e.name, self.claim))

    def _print_Changed(self, e):
        return self._print(e.args[0])


def expr_latex(v, claim: str | None = None) -> str:
    """One value of a Formula (an expression, an equation, a set, a number, a string) as LaTeX."""
    if isinstance(v, str):
        return r"\text{" + text(v) + "}"
    return NotationPrinter(claim).doprint(v)


def expr_unicode(v, claim: str | None = None) -> str:
    if isinstance(v, str):
        return v
    return UnicodePrinter(claim).doprint(v)


def formula_unicode(f: Formula, claim: str | None = None) -> list[str]:
    """A Formula as Unicode equations for the terminal (SymPy's pretty printer, the paper's
    names): one multi-line string per equation."""
    pr = UnicodePrinter(claim)
    keys = list(f)
    out = []
    if {"lhs", "rhs"} <= set(keys):
        out.append(pr.doprint(sp.Eq(f["lhs"], f["rhs"], evaluate=False)))
        keys = [k for k in keys if k not in ("lhs", "rhs")]
    for k in keys:
        v = f[k]
        if isinstance(v, str):
            out.append(f"{latex_to_unicode(key_latex(k, claim))} = {v}")
        elif isinstance(v, sp.Equality):
            out.append(pr.doprint(v))
        elif isinstance(v, sp.Expr) and _is_residual(k, v):
            out.append(pr.doprint(sp.Eq(v, 0, evaluate=False)))
        else:
            name = sp.Symbol("§" + latex_to_unicode(key_latex(k, claim)))
            try:
                out.append(pr.doprint(sp.Eq(name, v, evaluate=False)))
            except (TypeError, ValueError, AttributeError):
                out.append(f"{name.name[1:]} = {pr.doprint(v)}")
    return out


# --- a Formula as equations ------------------------------------------------------------------


DOT_KEYS = {"Def6"}  # Def6 lists the flow: the key M1 stands for Ṁ₁
COEFFS = ("a1", "b1", "c1", "a2", "b2", "c2")  # g2p5f2: a du/√P₁ + b dv/√P₂ = c dt


def _is_residual(key: str, v) -> bool:
    """A value that is an expression equal to zero (g2p4f15, g2p4f18, g2p4f19): its key names the
    unknown, which the value contains (``s3dd = s3dd + …``, ``L3_sq = L3**2 − …``)."""
    if not isinstance(v, sp.Expr):
        return False
    names = {s.name for s in v.free_symbols}
    stem = key.removesuffix("_sq")
    return bool(names & {key, stem, key + "dot", key + "dd"})


def formula_rows(f: Formula, claim: str | None = None, values: Mapping | None = None) -> list[str]:
    """The Formula as a list of LaTeX equations in the paper's notation.

    ``values`` (key → value) replaces the Formula's values (the highlighted ones of :func:`diff`).
    """
    vals = {k: (values[k] if values is not None and k in values else f[k]) for k in f}
    keys = list(vals)
    rows: list[str] = []

    def tex(k):
        return expr_latex(vals[k], claim)

    if set(COEFFS) <= set(keys):  # g2p5f2: a_j du/√P₁(u) + b_j dv/√P₂(v) = c_j dt
        for j in ("1", "2"):
            rows.append(
                _coef_term(vals["a" + j], "du", "P_1(u)", claim, first=True)
                + _coef_term(vals["b" + j], "dv", "P_2(v)", claim)
                + " = "
                + _coef_term(vals["c" + j], "dt", None, claim, first=True)
            )
        keys = [k for k in keys if k not in COEFFS]
    if keys[:2] == ["lhs", "rhs"] or set(keys) == {"lhs", "rhs"}:
        rows.append(tex("lhs") + " = " + tex("rhs"))
        keys = [k for k in keys if k not in ("lhs", "rhs")]
    if set(keys) == {"component", "rhs"}:  # g2p4f17: the line for one component's derivative
        comp = vals["component"]
        name = comp if isinstance(comp, str) else getattr(comp, "name", None)
        if name:
            head, _, idx = symbol_latex(name, claim).partition("_")
            rows.append(rf"\dot{{{head}}}" + (f"_{idx}" if idx else "") + " = " + tex("rhs"))
        else:
            rows.append(tex("component") + r"^{\boldsymbol\cdot} = " + tex("rhs"))
        keys = []
    if set(keys) == {"phid2", "rhs"}:
        rows.append(tex("phid2") + " = " + tex("rhs"))
        keys = []
    for k in keys:
        v = vals[k]
        if isinstance(v, sp.Equality) or (
            isinstance(v, Changed) and isinstance(v.args[0], sp.Equality)
        ):
            rows.append(tex(k))
        elif claim in DOT_KEYS:
            head, _, idx = symbol_latex(k, claim).partition("_")
            rows.append(rf"\dot{{{head}}}" + (f"_{idx}" if idx else "") + " = " + tex(k))
        elif _is_residual(k, _unwrap(v)):
            rows.append(tex(k) + " = 0")
        else:
            rows.append(key_latex(k, claim) + " = " + tex(k))
    return rows


def _coef_term(v, d: str, root: str | None, claim: str | None, first: bool = False) -> str:
    """``a du/√P₁(u)`` with the coefficient printed as the paper would (1 and −1 silent)."""
    inner = v.args[0] if isinstance(v, Changed) else v
    if inner == 0 and not isinstance(v, Changed):
        return "0" if first else ""
    sign, c = "", v
    if not isinstance(v, Changed) and isinstance(v, sp.Expr) and v.could_extract_minus_sign():
        sign, c = "-", -v
    ctex = expr_latex(c, claim)
    if isinstance(c, sp.Add):
        ctex = r"\left(" + ctex + r"\right)"
    if c == 1 and not isinstance(c, Changed):
        ctex = ""
    num = (ctex + r"\," + d) if ctex else d
    body = rf"\frac{{{num}}}{{\sqrt{{{root}}}}}" if root else num
    if first:
        return ("- " if sign else "") + body
    return (" - " if sign else " + ") + body


def _unwrap(v):
    return (
        v.replace(lambda e: isinstance(e, Changed), lambda e: e.args[0])
        if isinstance(v, sp.Basic)
        else v
    )


# --- the formula-level difference ------------------------------------------------------------


def _mark(e):
    return Changed(e) if isinstance(e, sp.Basic) else e


def _multiset_split(pa, qa):
    ca, cb = Counter(pa), Counter(qa)
    common = ca & cb
    return list((ca - common).elements()), list((cb - common).elements()), list(common.elements())


def diff_expr(p, q, budget: int = 200):
    """``(p', q')``: p and q with their differing sub-terms wrapped in :class:`Changed`.

    Sums and products are compared as multisets of terms/factors; a single differing term or
    factor on each side is compared recursively; anything else is marked whole.
    """
    if p == q:
        return p, q
    if not isinstance(p, sp.Basic) or not isinstance(q, sp.Basic) or budget <= 0:
        return _mark(p), _mark(q)
    if isinstance(p, sp.Equality) and isinstance(q, sp.Equality):
        l1, l2 = diff_expr(p.lhs, q.lhs, budget - 1)
        r1, r2 = diff_expr(p.rhs, q.rhs, budget - 1)
        return sp.Eq(l1, r1, evaluate=False), sp.Eq(l2, r2, evaluate=False)
    for cls in (sp.Add, sp.Mul):
        if isinstance(p, cls) or isinstance(q, cls):
            pa, qa = cls.make_args(p), cls.make_args(q)
            dp, dq, common = _multiset_split(pa, qa)
            if not common:
                break
            if cls is sp.Mul and (
                any(t.is_Number for t in dp + dq) or not dp or not dq
            ):  # a changed coefficient, or a factor dropped/added: mark the whole product
                return _mark(p), _mark(q)
            if len(dp) == 1 and len(dq) == 1:
                a, b = diff_expr(dp[0], dq[0], budget - 1)
                na, nb = [a], [b]
            elif cls is sp.Mul:  # several changed factors: one box for their product
                na, nb = [_mark(sp.Mul(*dp))], [_mark(sp.Mul(*dq))]
            else:
                na, nb = [_mark(t) for t in dp], [_mark(t) for t in dq]
            return (
                cls(*common, *na, evaluate=False),
                cls(*common, *nb, evaluate=False),
            )
    if isinstance(p, sp.Pow) and isinstance(q, sp.Pow):
        if p.exp == q.exp:
            a, b = diff_expr(p.base, q.base, budget - 1)
            return sp.Pow(a, p.exp, evaluate=False), sp.Pow(b, q.exp, evaluate=False)
        if p.base == q.base:
            return _mark(p), _mark(q)
    if (
        type(p) is type(q)
        and not p.is_Atom
        and len(p.args) == len(q.args)
        and not isinstance(p, sp.Set)
    ):
        pairs = [diff_expr(a, b, budget - 1) for a, b in zip(p.args, q.args, strict=True)]
        try:
            return p.func(*(a for a, _ in pairs), evaluate=False), q.func(
                *(b for _, b in pairs), evaluate=False
            )
        except TypeError:
            return p.func(*(a for a, _ in pairs)), q.func(*(b for _, b in pairs))
    return _mark(p), _mark(q)


def diff(printed: Formula, corrected: Formula, claim: str | None = None) -> list[dict]:
    """The changed entries of two Formulas, each as highlighted LaTeX rows:
    ``[{"key", "printed", "corrected"}]`` (``printed``/``corrected``: LaTeX equations with the
    changed terms boxed; a key present on one side only is boxed whole)."""
    out = []
    keys = list(printed) + [k for k in corrected if k not in printed]
    hp: dict = {}
    hq: dict = {}
    changed = []
    for k in keys:
        a = printed.get(k, None)
        b = corrected.get(k, None)
        if a == b:
            continue
        changed.append(k)
        if a is None or b is None:
            hp[k], hq[k] = (
                (_mark(a) if a is not None else None),
                (_mark(b) if b is not None else None),
            )
        else:
            hp[k], hq[k] = diff_expr(a, b)
    if not changed:
        return out
    # show the whole related group for g2p5f2's coefficients, else only the changed keys
    group = lambda f: Formula([(k, f[k]) for k in f if k in changed or _joint(f, k, changed)])
    fp, fq = group(printed), group(corrected)
    rp = formula_rows(fp, claim, {k: v for k, v in hp.items() if v is not None})
    rq = formula_rows(fq, claim, {k: v for k, v in hq.items() if v is not None})
    out.append({"keys": changed, "printed": rp, "corrected": rq})
    return out


def _joint(f: Formula, k: str, changed: list[str]) -> bool:
    """Keys displayed together with a changed one (the coefficient group of g2p5f2, lhs/rhs)."""
    if k in COEFFS and any(c in COEFFS for c in changed):
        return True
    return k in ("lhs", "rhs", "component", "phid2") and any(
        c in ("lhs", "rhs", "component", "phid2") for c in changed
    )


__all__ = [
    "Changed",
    "NotationPrinter",
    "UnicodePrinter",
    "diff",
    "diff_expr",
    "expr_latex",
    "expr_unicode",
    "formula_rows",
    "formula_unicode",
    "has_notation",
    "key_latex",
    "latex_to_unicode",
    "symbol_latex",
    "symbol_unicode",
]
