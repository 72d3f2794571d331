"""Text to compile-safe LaTeX: specials escaped, Unicode (γ, ², →, φ̇) mapped to LaTeX.

The lowest piece of the rendering layer: :mod:`symtop.render.notation` and
:mod:`symtop.render.latex` both use it, and it imports neither.
"""

from __future__ import annotations

import re
import unicodedata

__all__ = ["text", "tt", "unicode_to_latex"]

# --- Unicode -----------------------------------------------------------------------------------

_GREEK = {
    "α": "alpha",
    "β": "beta",
    "γ": "gamma",
    "δ": "delta",
    "ε": "varepsilon",
    "ζ": "zeta",
    "η": "eta",
    "θ": "theta",
    "ϑ": "vartheta",
    "ι": "iota",
    "κ": "kappa",
    "ϰ": "varkappa",
    "λ": "lambda",
    "μ": "mu",
    "ν": "nu",
    "ξ": "xi",
    "π": "pi",
    "ρ": "rho",
    "ϱ": "varrho",
    "σ": "sigma",
    "ς": "varsigma",
    "τ": "tau",
    "υ": "upsilon",
    "φ": "varphi",
    "ϕ": "phi",
    "χ": "chi",
    "ψ": "psi",
    "ω": "omega",
    "Γ": "Gamma",
    "Δ": "Delta",
    "Θ": "Theta",
    "Λ": "Lambda",
    "Ξ": "Xi",
    "Π": "Pi",
    "Σ": "Sigma",
    "Υ": "Upsilon",
    "Φ": "Phi",
    "Ψ": "Psi",
    "Ω": "Omega",
    "ϵ": "epsilon",
}
_MATH = {
    "→": r"\to",
    "←": r"\leftarrow",
    "↦": r"\mapsto",
    "⇒": r"\Rightarrow",
    "⇐": r"\Leftarrow",
    "⇔": r"\Leftrightarrow",
    "↔": r"\leftrightarrow",
    "≤": r"\le",
    "≥": r"\ge",
    "≠": r"\ne",
    "≈": r"\approx",
    "≡": r"\equiv",
    "∈": r"\in",
    "∉": r"\notin",
    "×": r"\times",
    "·": r"\cdot",
    "⋅": r"\cdot",
    "∘": r"\circ",
    "±": r"\pm",
    "∓": r"\mp",
    "√": r"\surd",
    "∂": r"\partial",
    "∞": r"\infty",
    "∑": r"\sum",
    "∏": r"\prod",
    "∫": r"\int",
    "⊂": r"\subset",
    "⊆": r"\subseteq",
    "⊃": r"\supset",
    "∪": r"\cup",
    "∩": r"\cap",
    "∖": r"\setminus",
    "∅": r"\emptyset",
    "∀": r"\forall",
    "∃": r"\exists",
    "¬": r"\neg",
    "∧": r"\wedge",
    "∨": r"\vee",
    "⊗": r"\otimes",
    "⊕": r"\oplus",
    "∇": r"\nabla",
    "ℝ": r"\mathbb{R}",
    "ℂ": r"\mathbb{C}",
    "ℚ": r"\mathbb{Q}",
    "ℤ": r"\mathbb{Z}",
    "ℕ": r"\mathbb{N}",
    "∼": r"\sim",
    "≪": r"\ll",
    "≫": r"\gg",
    "⟨": r"\langle",
    "⟩": r"\rangle",
    "‖": r"\|",
    "∥": r"\parallel",
    "⊥": r"\perp",
    "°": r"^\circ",
    "∠": r"\angle",
    "⊙": r"\odot",
    "≔": r":=",
    "∮": r"\oint",
    "≃": r"\simeq",
    "≅": r"\cong",
    "⋯": r"\cdots",
    "⋮": r"\vdots",
    "∗": r"\ast",
    "∣": r"\mid",
    "⟶": r"\longrightarrow",
    "⟹": r"\Longrightarrow",
    "⟺": r"\Longleftrightarrow",
    "↑": r"\uparrow",
    "↓": r"\downarrow",
    "⌊": r"\lfloor",
    "⌋": r"\rfloor",
    "⌈": r"\lceil",
    "⌉": r"\rceil",
    "∙": r"\bullet",
    "⁄": "/",
    "‑": "-",
    "≲": r"\lesssim",
    "≳": r"\gtrsim",
    "∤": r"\nmid",
    "½": r"\tfrac{1}{2}",
    "⅓": r"\tfrac{1}{3}",
    "¼": r"\tfrac{1}{4}",
    "¾": r"\tfrac{3}{4}",
    "⅔": r"\tfrac{2}{3}",
    "∝": r"\propto",
    "ℓ": r"\ell",
    "ħ": r"\hbar",
    "′": r"'",
    "″": r"''",
    "−": "-",
}
_SUP = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿⁱᵀ", "0123456789+-=()niT"))
_SUB = dict(zip("₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₒₓₖₗₘₙₚₛₜ", "0123456789+-=()aeoxklmnpst"))
_TEXT = {
    "–": "--",
    "—": "---",
    "‘": "`",
    "’": "'",
    "“": "``",
    "”": "''",
    "…": r"\ldots{}",
    "\u00a0": "~",
    "\u2009": r"\,",
    "\u202f": r"\,",
    "•": r"\textbullet{}",
    "§": r"\S{}",
    "✓": r"\ensuremath{\checkmark}",
    "✗": r"\ensuremath{\times}",
}
# Latin letters with accents are left to inputenc (utf8) and T1 fonts.
_LATIN1_OK = set("àáâãäåæçèéêëìíîïñòóôõöøùúûüýÿÀÁÂÃÄÅÆÇÈÉÊËÌÍÎÏÑÒÓÔÕÖØÙÚÛÜÝßšŠžŽčČřŘ")


_ACCENT = {
    "\u0307": "dot",
    "\u0308": "ddot",
    "\u0302": "hat",
    "\u0303": "tilde",
    "\u0304": "bar",
    "\u0301": "acute",
    "\u0300": "grave",
    "\u0306": "breve",
    "\u030c": "check",
    "\u20d7": "vec",
}


def _accented(base: str, marks: str) -> str | None:
    """``\\dot{M}`` for M + U+0307 etc. (math), or None if a mark is unknown."""
    b = base if ord(base) < 128 else _unicode_math(base)
    if b is None or any(m not in _ACCENT for m in marks):
        return None
    for m in marks:
        b = "\\" + _ACCENT[m] + "{" + b + "}"
    return b


def _unicode_math(ch: str) -> str | None:
    """The LaTeX (math) for one non-ASCII character, or None."""
    if ch in _GREEK:
        return "\\" + _GREEK[ch]
    if ch in _MATH:
        return _MATH[ch]
    if ch in _SUP:
        return "^{" + _SUP[ch] + "}"
    if ch in _SUB:
        return "_{" + _SUB[ch] + "}"
    return None


def unicode_to_latex(s: str, math: bool = False, unknown: list[str] | None = None) -> str:
    """Map every non-ASCII character of ``s`` to LaTeX (text mode unless ``math``).

    A character with no mapping becomes ``[U+XXXX]`` (and is appended to ``unknown``),
    so the output always compiles.
    """
    out: list[str] = []
    i = 0
    while i < len(s):
        ch = s[i]
        # a letter with dots or other accents (ẋ, Ṁ, φ̇, ω̈): \dot{…}, \ddot{…}
        j = i + 1
        while j < len(s) and s[j] in _ACCENT:
            j += 1
        base, marks = ch, s[i + 1 : j]
        if not marks and ord(ch) >= 128 and ch not in _LATIN1_OK:
            d = unicodedata.normalize("NFD", ch)
            if len(d) > 1 and all(m in _ACCENT for m in d[1:]):
                base, marks = d[0], d[1:]
        if marks:
            acc = _accented(base, marks)
            if acc is not None:
                out.append(acc if math else r"\ensuremath{" + acc + "}")
                i = j
                continue
        if ord(ch) < 128:
            out.append(ch)
            i += 1
            continue
        # runs of superscripts/subscripts become one group: M² → M^{2}, x₁₂ → x_{12}
        for table, mark in ((_SUP, "^"), (_SUB, "_")):
            if ch in table:
                j = i
                while j < len(s) and s[j] in table:
                    j += 1
                grp = mark + "{" + "".join(table[c] for c in s[i:j]) + "}"
                out.append(grp if math else r"\ensuremath{" + grp + "}")
                i = j
                break
        else:
            m = _unicode_math(ch)
            if m is not None:
                out.append(
                    m + ("" if not m[-1].isalpha() else " ") if math else r"\ensuremath{" + m + "}"
                )
            elif not math and ch in _TEXT:
                out.append(_TEXT[ch])
            elif not math and ch in _LATIN1_OK:
                out.append(ch)
            elif math and ch in _TEXT:
                out.append(r"\text{" + _TEXT[ch] + "}")
            else:
                if unknown is not None:
                    unknown.append(ch)
                out.append(f"[U+{ord(ch):04X}]")
            i += 1
    return "".join(out)


_SPECIAL = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
    "<": r"\textless{}",
    ">": r"\textgreater{}",
    "|": r"\textbar{}",
}


def text(s: str, unknown: list[str] | None = None) -> str:
    """Plain text → compile-safe LaTeX (specials escaped, Unicode mapped); dotted and
    snake-case names (``symtop.theory.bifurcation``, ``find_line_correction``) may break."""
    s = "".join(_SPECIAL.get(ch, ch) for ch in s)
    s = re.sub(r"(?<=[A-Za-z0-9])\.(?=[A-Za-z])", r".\\allowbreak{}", s)
    s = re.sub(r"\\_(?=[A-Za-z0-9])", r"\\_\\allowbreak{}", s)
    return unicode_to_latex(s, math=False, unknown=unknown)


def tt(s: str, limit: int | None = None) -> str:
    """A machine string (SymPy syntax) in typewriter type, breakable after operators."""
    if limit is not None and len(s) > limit:
        s = s[:limit] + f" … [{len(s) - limit} more characters]"
    body = text(s)
    body = re.sub(r"([+*,=/-]|\\textasciicircum\{\}|\\\}|\\\{)", r"\1\\allowbreak{}", body)
    body = body.replace(r"\textbackslash{}", r"\allowbreak{}\textbackslash{}")
    return r"\texttt{" + body + "}"
