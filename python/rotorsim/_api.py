"""Cases, analyses and results over the C++ core (rotorsim._rotorsim), with pandas DataFrames.

Column names are those of the CSV files of the output contract (docs/case-format.md), units in the names.
"""
from __future__ import annotations

import math
import os
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np
import pandas as pd

from . import _rotorsim as _core

InputError = _core.InputError
OutputFolderError = _core.OutputFolderError

Overrides = Union[None, Mapping[str, Any], Sequence[str]]


def _yaml_scalar(value: Any) -> str:
    """A value as the YAML text of a --set override (the reader parses it as a scalar or flow collection)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            raise ValueError(f"override value {v!r} is not finite")
        return repr(v)  # shortest text that reads back to the same double
    if isinstance(value, str):
        return value
    import yaml

    return yaml.safe_dump(_plain(value), default_flow_style=True, width=1 << 30).strip()


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def override_strings(overrides: Overrides) -> list[str]:
    """--set strings from a dict {key.path: value} or a list of 'key.path=value' strings."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return [f"{k}={_yaml_scalar(v)}" for k, v in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(s) for s in overrides]


class Case:
    """A read, validated and resolved rotor case.

    Build it from a case file (`Case.from_file`), from a dict with the layout of a case file
    (`Case.from_dict`), or from YAML text (`Case.from_yaml`); change it in code with `with_overrides`, which
    takes the same key paths as the CLI's --set. Invalid input raises InputError with the reader's one-line
    message ("FILE:LINE:COL: error: key.path: message (expected ...)") and its parts as attributes.
    """

    def __init__(self, core: "_core.Case", source: tuple, overrides: list[str]):
        self._core = core
        self._source = source  # ("file", path) or ("text", text, file)
        self._overrides = overrides

    @classmethod
    def from_file(cls, path: Union[str, os.PathLike], overrides: Overrides = None) -> "Case":
        o = override_strings(overrides)
        return cls(_core.Case.from_file(os.fspath(path), o), ("file", os.fspath(path)), o)

    @classmethod
    def from_yaml(cls, text: str, file: str = "<text>.yaml", overrides: Overrides = None) -> "Case":
        """`file` names the text in messages, gives the default case name (its stem) and the directory that
        relative table paths are resolved against; it need not exist."""
        o = override_strings(overrides)
        return cls(_core.Case.from_text(text, file, o), ("text", text, file), o)

    @classmethod
    def from_dict(cls, case: Mapping[str, Any], file: str = "<dict>.yaml", overrides: Overrides = None) -> "Case":
        """A case given as nested dicts and lists, with the keys and units of a case file. Messages name the
        key path; their line numbers count in the YAML text the dict is written as (`Case.yaml_of(case)`)."""
        return cls.from_yaml(cls.yaml_of(case), file, overrides)

    @staticmethod
    def yaml_of(case: Mapping[str, Any]) -> str:
        import yaml

        return yaml.safe_dump(_plain(case), sort_keys=False, default_flow_style=None, width=1 << 30)

    def with_overrides(self, overrides: Overrides) -> "Case":
        """The same case read again with more overrides (applied after this case's own)."""
        o = self._overrides + override_strings(overrides)
        if self._source[0] == "file":
            return Case(_core.Case.from_file(self._source[1], o), self._source, o)
        return Case(_core.Case.from_text(self._source[1], self._source[2], o), self._source, o)

    @property
    def overrides(self) -> list[str]:
        return list(self._overrides)

    name = property(lambda self: self._core.name, doc="The case's name (case key `name`, else the file stem).")
    file = property(lambda self: self._core.file)
    analysis_type = property(lambda self: self._core.analysis_type, doc="static | transient | modes | periodic | trim")
    blades = property(lambda self: self._core.blades)
    omega_rad_s = property(lambda self: self._core.omega_rad_s)
    radius_m = property(lambda self: self._core.radius_m)

    def analysis(self) -> "Analysis":
        return Analysis(self)

    def run(self, outdir: Union[str, os.PathLike], previous: str = "keep", progress: Optional[bool] = None) -> dict:
        """The CLI's `run` into outdir (see run_case)."""
        return run_case(self, outdir, previous, progress)

    def __repr__(self) -> str:
        return f"<rotorsim.Case {self.name!r} ({self.analysis_type}) from {self.file}>"


ProgressCallback = Union[None, bool, Callable[[dict], Optional[bool]]]


class Analysis:
    """The analyses of a case's rotor model. Each solve releases the GIL; `progress`, if given, is called
    with a dict (kind: step | revolution | trim_iteration, step, time_s, fraction, revolution, solution,
    CT_over_sigma, beta1c_deg, beta1s_deg, state_change, tol_state; a trim iteration adds trim_iteration,
    trim_residual and trim_errors {target: achieved - target}) and stops the analysis by returning False;
    progress=True shows it on the terminal (rotorsim.progress.TerminalProgress, quiet when stderr is not a
    terminal). Ctrl-C stops the solve at the end of the current step and raises KeyboardInterrupt."""

    def __init__(self, case: Union[Case, str, os.PathLike]):
        if not isinstance(case, Case):
            case = Case.from_file(case)
        self.case = case
        self._core = _core.Analysis(case._core)

    def _progress(self, progress):
        if progress is True:
            from .progress import TerminalProgress

            return TerminalProgress(self.case.name)
        return progress or None

    def _call(self, method, *args, progress=None) -> "Result":
        cb = self._progress(progress)
        try:
            return Result(method(*args, cb), self.case)
        finally:
            if hasattr(cb, "close"):
                cb.close()

    def steady(self) -> "Result":
        return Result(self._core.steady(), self.case)

    def march(self, t_end_s: Optional[float] = None, progress: ProgressCallback = None) -> "Result":
        return self._call(self._core.march, t_end_s, progress=progress)

    def march_revolutions(self, revolutions: float, progress: ProgressCallback = None) -> "Result":
        return self._call(self._core.march_revolutions, revolutions, progress=progress)

    def periodic(self, progress: ProgressCallback = None) -> "Result":
        return self._call(self._core.periodic, progress=progress)

    def trim(self, progress: ProgressCallback = None) -> "Result":
        return self._call(self._core.trim, progress=progress)

    def modes(self) -> "Result":
        return Result(self._core.modes(), self.case)

    def run(self, progress: ProgressCallback = None) -> "Result":
        """The analysis the case names (analysis.type)."""
        return self._call(self._core.run, progress=progress)


_HARMONIC_COLUMNS = ["quantity", "blade", "n", "cos", "sin", "amplitude", "phase_deg"]


class Result:
    """What an analysis returns, in memory: status, failure, statistics, the channel tables (one per CSV
    file of the output contract, `result["pitch_link"]` a DataFrame with the CSV's columns) and the
    periodic, trim and modal summaries."""

    def __init__(self, core: "_core.Result", case: Optional[Case] = None):
        self._core = core
        self.case = case

    analysis = property(lambda self: self._core.analysis)
    ok = property(lambda self: self._core.ok)
    status = property(lambda self: self._core.status, doc="complete | failed | interrupted")
    reason = property(lambda self: self._core.reason)
    interrupted = property(lambda self: self._core.interrupted)
    failure = property(lambda self: self._core.failure or None, doc="step, time_s, residual_norm of a failed solve")
    statistics = property(lambda self: self._core.statistics)
    warnings = property(lambda self: list(self._core.warnings))
    wall_time_s = property(lambda self: self._core.wall_time_s)
    periodic = property(lambda self: self._core.periodic)
    trim = property(lambda self: self._core.trim)

    @property
    def tables(self) -> list[str]:
        """Names of the channel tables, as the stems of the CSV files (tip, root_loads, pitch_link ...)."""
        return list(self._core.table_names)

    def array(self, table: str) -> np.ndarray:
        """The table as a rows x columns float64 array (integer key columns hold whole numbers)."""
        return self._core.array(table)

    def columns(self, table: str) -> list[str]:
        return list(self._core.columns(table))

    def frame(self, table: str) -> pd.DataFrame:
        """The table as a DataFrame: the CSV's column names, integer key columns as int64."""
        df = pd.DataFrame(self._core.array(table), columns=self._core.columns(table))
        for c in self._core.integer_columns(table):
            df[c] = np.rint(df[c].to_numpy()).astype(np.int64)
        return df

    def csv_values(self, table: str) -> pd.DataFrame:
        """The table as the CSV file holds it: every value rounded to the digits the writer prints (%.12g
        unless the table carries fewer), so that it equals pandas.read_csv(..., float_precision=
        "round_trip") of the CLI's file bit for bit."""
        df = self.frame(table)
        digits = self._core.digits(table)
        ints = set(self._core.integer_columns(table))
        for c in df.columns:
            if c not in ints:
                df[c] = [float("%.*g" % (digits, v)) + 0.0 for v in df[c].to_numpy()]
        return df

    def __getitem__(self, table: str) -> pd.DataFrame:
        return self.frame(table)

    def __contains__(self, table: str) -> bool:
        return table in self._core.table_names

    @property
    def harmonics(self) -> pd.DataFrame:
        """harmonics.csv's rows: quantity, blade, n, cos, sin, amplitude, phase_deg."""
        return pd.DataFrame(self._core.harmonics, columns=_HARMONIC_COLUMNS)

    @property
    def modes(self) -> pd.DataFrame:
        """The modes (nominal spin rate, then the fan plot's), one row each."""
        rows = self._core.modes
        df = pd.DataFrame(rows)
        if rows:
            ev = df.pop("eigenvalue")
            df.insert(3, "real_per_s", [z.real for z in ev])
            df.insert(4, "imag_rad_s", [z.imag for z in ev])
        return df

    @property
    def floquet(self) -> pd.DataFrame:
        return pd.DataFrame(self._core.floquet)

    def __repr__(self) -> str:
        return f"<rotorsim.Result {self.analysis} {self.status}: tables {', '.join(self.tables)}>"


def load_case(path: Union[str, os.PathLike], overrides: Overrides = None) -> Case:
    return Case.from_file(path, overrides)


def run_case(case: Union[Case, str, os.PathLike], outdir: Union[str, os.PathLike], previous: str = "keep",
             progress: Optional[bool] = None) -> dict:
    """The CLI's `run`: the case's analysis, its results written to outdir as one transaction (run.yaml
    `running`, then complete, failed or interrupted; the folder renamed into place). previous: keep (a
    complete earlier result is moved to OUTDIR.previous), replace or refuse. Returns the run's summary (ok,
    status, exit_code, reason, results_dir, warnings, wall_time_s ...). Raises OutputFolderError before any
    work if the folder cannot be used; a failed solve is ok False, never an exception. progress: shown on
    stderr as the CLI shows it (default: when stderr is a terminal)."""
    if not isinstance(case, Case):
        case = Case.from_file(case)
    if progress is None:
        import sys

        progress = sys.stderr.isatty()
    return _core.run_case(case._core, os.fspath(outdir), previous, progress)


def run(case: Union[Case, str, os.PathLike], overrides: Overrides = None, progress: ProgressCallback = None) -> Result:
    """Read (if a path) and run the analysis a case names, in memory."""
    if not isinstance(case, Case):
        case = Case.from_file(case, overrides)
    elif overrides:
        case = case.with_overrides(overrides)
    return Analysis(case).run(progress)
