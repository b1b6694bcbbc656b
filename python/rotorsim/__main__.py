"""python -m rotorsim plot|sweep ... : the Python commands (the C++ CLI's `rotorsim plot` and
`rotorsim sweep` run this)."""
import sys

USAGE = ("usage:\n"
         "  python -m rotorsim plot OUTDIR [--format png|svg] [--dest DIR]   standard plots of an output folder\n"
         "  python -m rotorsim sweep SWEEP.yaml [-o OUTDIR] [--scheduler ADDRESS] [--workers N] [--serial]\n")


def main(argv: list) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        sys.stdout.write(USAGE) if argv else sys.stderr.write(USAGE)
        return 0 if argv else 2
    cmd, rest = argv[0], argv[1:]
    if cmd == "plot":
        from . import plots

        return plots.main(rest)
    if cmd == "sweep":
        from . import sweep

        return sweep.main(rest)
    sys.stderr.write(f"rotorsim: error: unknown command '{cmd}'\n{USAGE}")
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
