"""rotorsim: rotor aeroelastic analysis (geometrically exact intrinsic beams, articulated hubs, control
systems, lifting-line aerodynamics with dynamic inflow, periodic response and trim) from Python.

    import rotorsim
    case = rotorsim.Case.from_file("cases/seed_rotor_hover_trim.yaml", {"trim.targets.CT_over_sigma": 0.07})
    res = case.analysis().trim()                  # or steady(), march(), periodic(), modes(), run()
    link = res["pitch_link"]                      # a DataFrame, the columns of pitch_link.csv
    rotorsim.plots.pitch_link_load(rotorsim.read_output("out/case")).savefig("link.png")

Modules: the compiled core's API (Case, Analysis, Result, run_case, InputError, OutputFolderError) is
loaded on first use, so that `rotorsim.output` (output folders as DataFrames), `rotorsim.plots` and
`rotorsim.sweep` import without it. docs/python.md is the guide.
"""
from __future__ import annotations

import importlib

__all__ = [
    "Case",
    "Analysis",
    "Result",
    "InputError",
    "OutputFolderError",
    "run_case",
    "run",
    "load_case",
    "override_strings",
    "read_output",
    "plots",
    "sweep",
    "output",
]

_API = {"Case", "Analysis", "Result", "InputError", "OutputFolderError", "run_case", "run", "load_case",
        "override_strings"}
_MODULES = {"plots", "sweep", "output", "progress"}


def __getattr__(name: str):
    if name in _API:
        return getattr(importlib.import_module("._api", __name__), name)
    if name in _MODULES:
        return importlib.import_module("." + name, __name__)
    if name == "read_output":
        return importlib.import_module(".output", __name__).read_output
    if name == "__version__":
        return importlib.import_module("._rotorsim", __name__).__version__
    raise AttributeError(f"module 'rotorsim' has no attribute {name!r}")


def __dir__():
    return sorted(set(__all__) | {"__version__"})
