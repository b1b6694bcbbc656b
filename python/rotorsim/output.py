"""Read a rotorsim output folder: run.yaml and its CSV files (docs/case-format.md, "Output folder").

    from rotorsim.output import read_output
    out = read_output("out/seed_rotor_hover_trim")
    out.case_name, out.analysis, out.status      # from run.yaml
    out["pitch_link"]                            # pitch_link.csv as a pandas DataFrame
    "trim" in out                                # is there a trim.csv?

Pure Python (PyYAML, pandas); it does not need the compiled extension.
"""
from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Dict, Iterator, Optional

import pandas as pd
import yaml

__all__ = ["Output", "read_output", "load_run_yaml", "NotAnOutputFolder"]


class _RunYamlLoader(yaml.SafeLoader):
    """yaml.SafeLoader that also reads 1e-05 (an exponent without a decimal point, as YAML 1.2) as a float.

    run.yaml's summaries (e.g. `trim.targets.*.tol`) are written with C++ stream formatting, which can give
    such numbers; YAML 1.1 would read them as strings. Strings in run.yaml are always quoted.
    """


_RunYamlLoader.add_implicit_resolver("tag:yaml.org,2002:float",
                                     re.compile(r"^[-+]?[0-9]+(?:\.[0-9]*)?[eE][-+]?[0-9]+$"),
                                     list("-+0123456789"))


def load_run_yaml(path: "str | os.PathLike") -> dict:
    """run.yaml (or any YAML file rotorsim writes) as a dict, its numbers as numbers (_RunYamlLoader)."""
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=_RunYamlLoader) or {}


class NotAnOutputFolder(FileNotFoundError):
    """The folder has no run.yaml, so it is not a rotorsim output folder."""


class Output:
    """One output folder: `run` is run.yaml as a dict, `tables` maps each CSV file's stem to a DataFrame."""

    def __init__(self, path: Path, run: dict, tables: Dict[str, pd.DataFrame]):
        self.path = Path(path)
        self.run = run
        self.tables = tables

    def __getitem__(self, name: str) -> pd.DataFrame:
        try:
            return self.tables[name]
        except KeyError:
            raise KeyError(f"{self.path}: no {name}.csv (files: {', '.join(sorted(self.tables)) or 'none'})") \
                from None

    def __contains__(self, name: object) -> bool:
        return name in self.tables

    def __iter__(self) -> Iterator[str]:
        return iter(self.tables)

    def get(self, name: str, default: Optional[pd.DataFrame] = None) -> Optional[pd.DataFrame]:
        return self.tables.get(name, default)

    @property
    def input(self) -> dict:
        """The resolved input echoed under `input:` (SI)."""
        return self.run.get("input") or {}

    @property
    def case_name(self) -> str:
        """`input.name` of run.yaml (the folder's name if absent)."""
        return str(self.input.get("name") or self.path.name)

    @property
    def analysis(self) -> str:
        """`input.analysis.type`: static, transient, modes, periodic or trim ("" if absent)."""
        return str((self.input.get("analysis") or {}).get("type", ""))

    @property
    def status(self) -> str:
        """`status` of run.yaml: running, complete, failed or interrupted."""
        return str(self.run.get("status", ""))

    @property
    def blades(self) -> int:
        return int((self.input.get("rotor") or {}).get("blades", 1))

    @property
    def omega_rad_s(self) -> float:
        return float((self.input.get("rotor") or {}).get("omega_rad_s", 0.0))

    def __repr__(self) -> str:
        return (f"Output({str(self.path)!r}, case={self.case_name!r}, analysis={self.analysis!r}, "
                f"status={self.status!r}, tables={sorted(self.tables)})")


def _read_csv(path: Path) -> pd.DataFrame:
    # rotorsim writes one header row; reference subsets of the regression data start with '#' comment lines.
    skip = 0
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("#"):
                break
            skip += 1
    try:
        return pd.read_csv(path, skiprows=skip, float_precision="round_trip")
    except pd.errors.EmptyDataError:  # a file still empty (a run in progress)
        return pd.DataFrame()


def read_output(outdir: "str | os.PathLike | Output") -> Output:
    """Read OUTDIR/run.yaml (yaml.safe_load, with 1e-05 read as a float) and every OUTDIR/*.csv, keyed by file stem.

    Raises NotAnOutputFolder (a FileNotFoundError) when OUTDIR has no run.yaml. An Output is returned as is.
    """
    if isinstance(outdir, Output):
        return outdir
    path = Path(outdir)
    run_yaml = path / "run.yaml"
    if not run_yaml.is_file():
        raise NotAnOutputFolder(f"{path}: not a rotorsim output folder (no run.yaml)")
    with open(run_yaml, encoding="utf-8") as f:
        run = yaml.load(f, Loader=_RunYamlLoader) or {}  # safe_load, plus 1e-05 as a float
    if not isinstance(run, dict):
        raise ValueError(f"{run_yaml}: not a mapping")
    tables = {p.stem: _read_csv(p) for p in sorted(path.glob("*.csv")) if p.is_file()}
    return Output(path, run, tables)
