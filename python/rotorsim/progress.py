"""Progress of periodic, trim and march analyses on a terminal (stderr), quiet when stderr is not one.

    rotorsim.Case.from_file(path).analysis().trim(progress=True)          # or progress=TerminalProgress(name)

A revolution rewrites one line (its residual against the periodic tolerance, C_T/sigma, flapping); a trim
iteration gets a line of its own with the target errors that remain; a march shows its time and percent.
"""
from __future__ import annotations

import sys
from typing import Optional, TextIO


class TerminalProgress:
    def __init__(self, name: str, stream: Optional[TextIO] = None, enabled: Optional[bool] = None):
        self.name = name
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self._open = False

    def __call__(self, p: dict) -> bool:
        if not self.enabled:
            return True
        w = self.stream.write
        kind = p["kind"]
        if kind == "step":
            w(f"\r{self.name}: t = {p['time_s']:.4f} s ({100 * p['fraction']:.0f}%)")
            self._open = True
        elif kind == "revolution":
            w(f"\r{self.name}: revolution {p['revolution']} (periodic solution {p['solution']}): state change "
              f"{p['state_change']:.2e} (tol {p['tol_state']:.1e}), CT/sigma {p['CT_over_sigma']:.6f}, "
              f"beta1c {p['beta1c_deg']:.4f}, beta1s {p['beta1s_deg']:.4f} deg  ")
            self._open = True
        else:
            errs = " ".join(f"{k} {v:+.3g}" for k, v in p.get("trim_errors", {}).items())
            w(f"\r{self.name}: trim iteration {p['trim_iteration']} after {p['revolution']} revolutions: "
              f"max |error|/tol {p['trim_residual']:.3g} (errors {errs}){' ' * 40}\n")
            self._open = False
        self.stream.flush()
        return True

    def close(self) -> None:
        if self.enabled and self._open:
            self.stream.write("\n")
            self.stream.flush()
        self._open = False
