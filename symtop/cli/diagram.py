"""``symtop diagram``: draw the bifurcation diagrams (Figures k1 and gb1) from the exact branches.

    symtop diagram kovalevskaya --c 1.15 -o k1c.png
    symtop diagram goryachev-chaplygin -o gb1.png

Curves are sampled from the exact parametrisations (floating point only draws, never decides);
solid = elliptic (stable), dashed = hyperbolic (unstable), dotted = type not decided here;
grey = non-physical region.  The LaTeX of every branch equation is in the legend.
"""

from __future__ import annotations

import math

TOP_H = 4.0  # drawn energy range above the vertex


def iv_beta2(t: float, c: float) -> float:
    """β² on class IV (claim diagram.stab4): −4(1 + ct)(c + t³)/t⁵."""
    return -4 * (1 + c * t) * (c + t**3) / t**5


def _iv_physical_float(t: float, c: float) -> bool:
    """Float mirror of :func:`symtop.theory.bifurcation.iv_physical`, for drawing only."""
    if t == 0:
        return False
    if abs(c) <= abs(t):
        return True

    def q(a):
        return a * a + t * t * a - (1 + c * t)

    if q(-1) * q(1) <= 0:
        return True
    vert = -t * t / 2
    return -1 <= vert <= 1 and q(vert) <= 0 and (q(-1) >= 0 or q(1) >= 0)


def kovalevskaya_curves(c: float, hmax: float | None = None, n: int = 600) -> list[dict]:
    """Sampled branches: dicts with class, latex, stable (True/False/None), k2 list, h list."""
    hmax = hmax if hmax is not None else c * c + TOP_H
    out = []
    # I: k² = 0, h ≥ c² (Delone)
    out.append(
        {"cls": "I", "latex": r"$k^2=0$", "stable": True, "k2": [0.0, 0.0], "h": [c * c, hmax]}
    )
    # II: h = c² − k, 0 ≤ k ≤ c²/2 + 1
    ks = [i * (c * c / 2 + 1) / n for i in range(n + 1)]
    out.append(
        {
            "cls": "II",
            "latex": r"$h=c^2-k$",
            "stable": True,
            "k2": [k * k for k in ks],
            "h": [c * c - k for k in ks],
        }
    )
    # III: h = c² + k, 0 ≤ k ≤ 1/(2c²) (c ≠ 0), unbounded for c = 0
    kmax = 1 / (2 * c * c) if c * c > 0 else hmax  # c·c may underflow to 0
    kmax = min(kmax, hmax - c * c)
    ks = [i * kmax / n for i in range(n + 1)]
    out.append(
        {
            "cls": "III",
            "latex": r"$h=c^2+k$",
            "stable": False,
            "k2": [k * k for k in ks],
            "h": [c * c + k for k in ks],
        }
    )
    if c == 0:
        out.append(
            {"cls": "IV", "latex": r"$k^2=1$", "stable": None, "k2": [1.0, 1.0], "h": [-1.0, hmax]}
        )
        hs = [i * hmax / n for i in range(n + 1)]
        out.append(
            {
                "cls": "IV",
                "latex": r"$h^2=k^2-1$",
                "stable": True,
                "k2": [1 + x * x for x in hs],
                "h": hs,
                "t": [1.0] * len(hs),
            }
        )
        return out
    # IV: g2p4f*, split where β² changes sign or the point is not physical
    ts = [-8 + 16 * i / (20 * n) for i in range(20 * n + 1)]
    seg: dict | None = None
    for tv in ts:
        if tv == 0:
            continue
        hv = tv * tv / 2 - c / tv
        kv = 1 + tv * c + tv**4 / 4
        ok = _iv_physical_float(tv, c) and kv >= 0 and hv <= hmax and kv <= 40
        st = iv_beta2(tv, c) < 0
        if ok and seg is not None and seg["stable"] == st and abs(tv - seg["t"][-1]) < 0.01:
            seg["k2"].append(kv)
            seg["h"].append(hv)
            seg["t"].append(tv)
        else:
            if seg is not None and len(seg["h"]) > 1:
                out.append(seg)
            seg = (
                {
                    "cls": "IV",
                    "latex": r"$k^2=1+tc+\frac{t^4}{4},\ h=\frac{t^2}{2}-\frac{c}{t}$",
                    "stable": st,
                    "k2": [kv],
                    "h": [hv],
                    "t": [tv],
                }
                if ok
                else None
            )
    if seg is not None and len(seg["h"]) > 1:
        out.append(seg)
    return out


def chaplygin_curves(hmax: float = 4.0, n: int = 600) -> list[dict]:
    out = [
        {"cls": "I", "latex": r"$f=0,\ h>-1$", "stable": None, "f": [0.0, 0.0], "h": [-1.0, hmax]}
    ]
    for cls, sh, st in (("II", 1.0, False), ("III", -1.0, True)):
        tm = math.sqrt(max(hmax - sh, 0) * 2 / 3)
        ts = [-tm + 2 * tm * i / n for i in range(n + 1)]
        out.append(
            {
                "cls": cls,
                "latex": r"$h=\frac{3}{2}t^2" + ("+" if sh > 0 else "-") + r"1,\ f=t^3$",
                "stable": st,
                "f": [x**3 for x in ts],
                "h": [1.5 * x * x + sh for x in ts],
            }
        )
    return out


def _style(stable):
    return {True: "-", False: "--", None: ":"}[stable]


def draw_kovalevskaya(c: float, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves = kovalevskaya_curves(c)
    fig, ax = plt.subplots(figsize=(6, 5))
    hmax = c * c + TOP_H
    kmax = max(max(cv["k2"]) for cv in curves)
    hmin = min(min(cv["h"]) for cv in curves)
    ax.axvspan(-0.05 * kmax - 0.1, 0, color="0.85", zorder=0)  # k² = F3 ≥ 0
    # below the lower envelope (class II, then IV's t > c branch): no motion
    low = sorted(
        ((k, hh) for cv in curves if cv["cls"] in ("II",) for k, hh in zip(cv["k2"], cv["h"]))
    )
    iv_low = sorted(
        (k, hh)
        for cv in curves
        if cv["cls"] == "IV" and cv.get("t") and cv["t"][0] > 0
        for k, hh in zip(cv["k2"], cv["h"])
    )
    env = low + [p for p in iv_low if p[0] > (low[-1][0] if low else 0)]
    if env:
        ax.fill_between(
            [p[0] for p in env], [hmin - 1] * len(env), [p[1] for p in env], color="0.85", zorder=0
        )
    colors = {"I": "C0", "II": "C1", "III": "C2", "IV": "C3"}
    seen = set()
    for cv in curves:
        lab = None
        key = (cv["cls"], cv["latex"], cv["stable"])
        if key not in seen:
            seen.add(key)
            kind = {True: "stable", False: "unstable", None: "type not decided"}[cv["stable"]]
            lab = f"{cv['cls']}: {cv['latex']} ({kind})"
        ax.plot(cv["k2"], cv["h"], _style(cv["stable"]), color=colors[cv["cls"]], label=lab, lw=1.5)
        i = len(cv["h"]) // 2
        ax.annotate(cv["cls"], (cv["k2"][i], cv["h"][i]), color=colors[cv["cls"]], fontsize=9)
    ax.set_xlim(-0.05 * kmax - 0.1, min(kmax, 12))
    ax.set_ylim(hmin - 0.5, hmax)
    ax.set_xlabel(r"$k^2$")
    ax.set_ylabel(r"$h$")
    ax.set_title(f"Kovalevskaya, c = {c:g} (x = 1)")
    ax.legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=120, format="png")
    plt.close(fig)


def draw_chaplygin(path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves = chaplygin_curves()
    fig, ax = plt.subplots(figsize=(6, 5))
    fs = [i / 200 * 8 - 4 for i in range(201)]
    ax.fill_between(
        fs, [-3] * len(fs), [1.5 * abs(x) ** (2 / 3) - 1 for x in fs], color="0.85", zorder=0
    )
    colors = {"I": "C0", "II": "C1", "III": "C2"}
    for cv in curves:
        kind = {True: "stable", False: "unstable", None: "type not decided"}[cv["stable"]]
        ax.plot(
            cv["f"],
            cv["h"],
            _style(cv["stable"]),
            color=colors[cv["cls"]],
            label=f"{cv['cls']}: {cv['latex']} ({kind})",
        )
        i = len(cv["h"]) // 3
        ax.annotate(cv["cls"], (cv["f"][i], cv["h"][i]), color=colors[cv["cls"]])
    ax.set_xlim(-4, 4)
    ax.set_ylim(-2, 4)
    ax.set_xlabel(r"$f$")
    ax.set_ylabel(r"$h$")
    ax.set_title("Goryachev–Chaplygin, (M, γ) = 0 (x = 1)")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=120, format="png")
    plt.close(fig)


def cmd_diagram(args) -> int:
    import io

    from symtop.cli.io import check_output, write_bytes_atomic

    out = args.output
    check_output(out, "-o", suffix=".png")  # before any work
    c = _c_value(args)
    buf = io.BytesIO()
    if args.top == "kovalevskaya":
        draw_kovalevskaya(abs(c), buf)  # the diagram depends on c² only
    else:
        draw_chaplygin(buf)
    write_bytes_atomic(out, buf.getvalue())  # own mkstemp temporary, atomic rename
    print(f"wrote {out}")
    from symtop.theory import bifurcation as B

    loc = B.kovalevskaya_route1() if args.top == "kovalevskaya" else B.chaplygin_route1()
    for name, tex in B.branch_latex(loc).items():
        print(f"  {name}: ${tex}$")
    return 0


def _c_value(args) -> float | None:
    """The validated ``--c`` (a finite number with |c| ≤ 10; none for Goryachev–Chaplygin)."""
    from symtop.cli.io import UsageError

    if args.top != "kovalevskaya":
        if args.c is not None:
            raise UsageError("goryachev-chaplygin lives on (M, γ) = 0: no --c")
        return None
    if args.c is None:
        raise UsageError("kovalevskaya needs --c")
    try:
        c = float(args.c.strip())
    except ValueError:
        raise UsageError(f"--c must be a number, got {args.c!r}") from None
    if not math.isfinite(c) or abs(c) > 10:
        raise UsageError(f"--c must be a finite number with |c| ≤ 10, got {args.c!r}")
    return c


def register(sub) -> None:
    p = sub.add_parser("diagram", help="draw a bifurcation diagram (Figures k1, gb1)")
    p.add_argument("top", choices=["kovalevskaya", "goryachev-chaplygin"])
    p.add_argument("--c", default=None, help="the area constant (M, γ) (Kovalevskaya)")
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    p.set_defaults(fn=cmd_diagram)
