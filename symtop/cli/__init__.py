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
import sys

from symtop import registry
from symtop.cli import bracket, check, claims, diagram, integrals, report
from symtop.cli.io import UsageError

# the sub-commands, imported explicitly: a broken one fails loudly, never vanishes
COMMANDS = (claims, bracket, report, diagram, check, integrals)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="symtop", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    for mod in COMMANDS:
        mod.register(sub)
    return p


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
