// rotorsim._rotorsim: pybind11 bindings of the public C++ API (docs/python.md). The Python package
// (python/rotorsim/__init__.py) wraps these in DataFrames; everything here is plain values and NumPy arrays.
//   Case        a read and resolved case (io/case_reader.hpp: readCase, readCaseText with --set overrides)
//   Analysis    RotorAnalysis over the case's model and settings: steady, march, periodic, trim, modes, run
//   Result      AnalysisResult: status, failure, statistics, channel tables as arrays, summaries
//   run_case    io/run_case.hpp: the CLI's `run`, into an output folder
// Solves release the GIL. A progress callable (optional) is called with the GIL held after every revolution
// and trim iteration (and every 1% of a march); Ctrl-C (a pending Python signal) stops the analysis at the
// end of the current step, which then raises KeyboardInterrupt.
#include <pybind11/complex.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/output_transaction.hpp"
#include "rotorsim/io/run_case.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

namespace py = pybind11;
using namespace rotorsim;

namespace {

/// A table's values as a rows × columns float64 array (a copy: the result may go away).
py::array_t<double> tableArray(const ChannelTable& t) {
  const auto rows = static_cast<py::ssize_t>(t.rows()), cols = static_cast<py::ssize_t>(t.columnCount());
  py::array_t<double> a({rows, cols});
  std::copy(t.data().begin(), t.data().end(), a.mutable_data());
  return a;
}

py::dict failureDict(const AnalysisResult& r) {
  py::dict d;
  if (!r.failure) return d;
  d["step"] = r.failure->step;
  d["time_s"] = r.failure->time_s;
  d["residual_norm"] = r.failure->residual_norm;
  return d;
}

py::dict statisticsDict(const RunStatistics& s) {
  py::dict d;
  d["unknowns"] = s.unknowns;
  d["jacobian_nonzeros"] = s.jacobian_nonzeros;
  d["linear_solver"] = s.linear_solver;
  d["modified_newton"] = s.modified_newton;
  d["steady_load_steps"] = s.steady_load_steps;
  d["steady_newton_iterations"] = s.steady_newton_iterations;
  d["steps"] = s.steps;
  d["newton_iterations"] = s.newton_iterations;
  d["factorizations"] = s.factorizations;
  d["max_newton_iterations_per_step"] = s.max_newton_iterations_per_step;
  d["revolutions"] = s.revolutions;
  d["assembly_s"] = s.assembly_s;
  d["factorization_s"] = s.factorization_s;
  d["solve_s"] = s.solve_s;
  d["airloads_s"] = s.airloads_s;
  d["inflow_s"] = s.inflow_s;
  return d;
}

py::object periodicDict(const AnalysisResult& r) {
  if (!r.periodic) return py::none();
  const PeriodicSummary& p = *r.periodic;
  py::dict d;
  d["converged"] = p.converged;
  d["revolutions"] = p.revolutions;
  d["method"] = p.method;
  d["steps_per_rev"] = p.steps_per_rev;
  d["CT_over_sigma"] = p.CT_over_sigma;
  d["beta0_deg"] = p.beta0_deg;
  d["beta1c_deg"] = p.beta1c_deg;
  d["beta1s_deg"] = p.beta1s_deg;
  d["change_state"] = p.change_state;
  if (p.have_pitch_link) {
    d["pitch_link_mean_N"] = p.pitch_link_mean_N;
    d["pitch_link_half_peak_to_peak_N"] = p.pitch_link_half_peak_to_peak_N;
  }
  py::dict hub;
  for (const auto& [name, v] : p.hub_loads_n_per_rev) hub[py::str(name)] = v;
  d["hub_loads_n_per_rev"] = hub;
  return d;
}

py::object trimDict(const AnalysisResult& r) {
  if (!r.trim) return py::none();
  const TrimSummary& t = *r.trim;
  py::dict d;
  d["converged"] = t.converged;
  d["iterations"] = t.iterations;
  d["revolutions"] = t.revolutions;
  d["residual_norm"] = t.residual_norm;
  py::dict controls;
  for (const auto& [name, v] : t.controls) controls[py::str(name)] = v;
  d["controls"] = controls;
  py::list targets;
  for (const auto& g : t.targets) {
    py::dict x;
    x["name"] = g.name;
    x["target"] = g.target;
    x["achieved"] = g.achieved;
    x["tol"] = g.tol;
    targets.append(x);
  }
  d["targets"] = targets;
  d["jacobian"] = t.jacobian;
  return d;
}

py::list modesList(const AnalysisResult& r) {
  py::list l;
  for (const auto& m : r.modes) {
    py::dict d;
    d["mode"] = m.mode;
    d["fan_plot"] = m.fan_plot;
    d["omega_rad_s"] = m.omega_rad_s;
    d["eigenvalue"] = m.eigenvalue;
    d["frequency_hz"] = m.frequency_hz;
    d["frequency_per_rev"] = m.frequency_per_rev;
    d["damping_ratio"] = m.damping_ratio;
    d["natural_frequency_hz"] = m.natural_frequency_hz;
    d["kind"] = m.kind;
    l.append(d);
  }
  return l;
}

py::list harmonicsList(const AnalysisResult& r) {
  py::list l;
  for (const auto& h : r.harmonics)
    l.append(py::make_tuple(h.quantity, h.blade, h.n, h.cos, h.sin, h.amplitude(), h.phaseDeg()));
  return l;
}

py::list floquetList(const AnalysisResult& r) {
  py::list l;
  for (const auto& f : r.floquet) {
    py::dict d;
    d["mode"] = f.mode;
    d["multiplier"] = f.multiplier;
    d["exponent"] = f.exponent;
    d["frequency_hz"] = f.frequency_hz;
    d["frequency_per_rev"] = f.frequency_per_rev;
    d["damping_ratio"] = f.damping_ratio;
    d["fixed_frequency_per_rev"] = f.fixed_frequency_per_rev;
    d["mbc"] = f.mbc;
    d["kind"] = f.kind;
    d["residual"] = f.residual;
    l.append(d);
  }
  return l;
}

/// The observer of a Python call: the user's progress callable (GIL taken for it), and Python's pending
/// signals checked after every step, so that Ctrl-C stops the solve at the end of a step.
struct PythonObserver {
  py::object progress;  // None or a callable taking a dict
  bool keyboard_interrupt = false;
  std::optional<py::error_already_set> callback_error;
  double last_fraction = -1.0;

  AnalysisObserver make() {
    return [this](const AnalysisProgress& p) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        keyboard_interrupt = true;
        PyErr_Clear();
        return false;
      }
      if (progress.is_none()) return true;
      const bool step = p.kind == AnalysisProgress::Kind::Step;
      if (step && p.fraction - last_fraction < 0.01 && p.fraction < 1.0) return true;
      if (step) last_fraction = p.fraction;
      py::dict d;
      d["kind"] = step                                           ? "step"
                  : p.kind == AnalysisProgress::Kind::Revolution ? "revolution"
                                                                 : "trim_iteration";
      d["step"] = p.step;
      d["time_s"] = p.time_s;
      d["fraction"] = p.fraction;
      d["revolution"] = p.revolution;
      d["solution"] = p.solution;
      d["CT_over_sigma"] = p.CT_over_sigma;
      d["beta1c_deg"] = p.beta1c_deg;
      d["beta1s_deg"] = p.beta1s_deg;
      d["state_change"] = p.state_change;
      d["tol_state"] = p.tol_state;
      if (p.kind == AnalysisProgress::Kind::TrimIteration) {
        d["trim_iteration"] = p.trim_iteration;
        d["trim_residual"] = p.trim_residual;
        py::dict errors;
        for (std::size_t i = 0; i < p.trim_targets.size() && i < p.trim_errors.size(); ++i)
          errors[py::str(p.trim_targets[i])] = p.trim_errors[i];
        d["trim_errors"] = errors;
      }
      try {
        py::object keep = progress(d);
        return keep.is_none() || keep.cast<bool>();
      } catch (py::error_already_set& e) {
        callback_error.emplace(std::move(e));
        return false;
      }
    };
  }
  /// After the solve (GIL held): re-raise what stopped it from Python.
  void raiseIfStopped() {
    if (callback_error) throw *callback_error;
    if (keyboard_interrupt) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  }
};

class PyAnalysis {
public:
  PyAnalysis(const CaseSpec& spec)
      : spec_(spec), analysis_(RotorModel::fromCase(spec), AnalysisSettings::fromCase(spec)) {}

  template <class F>
  AnalysisResult call(py::object progress, F&& f) {
    PythonObserver obs;
    obs.progress = std::move(progress);
    const AnalysisObserver observe = obs.make();
    AnalysisResult r;
    {
      py::gil_scoped_release release;
      r = f(observe);
    }
    obs.raiseIfStopped();
    return r;
  }

  RotorAnalysis& analysis() { return analysis_; }
  const CaseSpec& spec() const { return spec_; }

private:
  CaseSpec spec_;
  RotorAnalysis analysis_;
};

}  // namespace

PYBIND11_MODULE(_rotorsim, m) {
  m.doc() = "rotorsim's C++ core (the package rotorsim wraps it; see docs/python.md)";
  m.attr("__version__") = ROTORSIM_VERSION;

  // Exceptions: the reader's message, one line, FILE:LINE:COL: error: key: message (expected ...).
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<OutputFolderError> folder_error(m, "OutputFolderError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyObject* type = input_error.ptr();
      py::object inst = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", e.what()));
      if (!inst) throw py::error_already_set();
      inst.attr("file") = e.file();
      inst.attr("line") = e.line();
      inst.attr("column") = e.column();
      inst.attr("key") = e.key();
      inst.attr("expected") = e.expected();
      PyErr_SetObject(type, inst.ptr());
    } catch (const OutputFolderError& e) {
      folder_error(e.what());
    }
  });

  py::class_<CaseSpec>(m, "Case", "A read, validated and resolved case (SI units inside).")
      .def_static(
          "from_file",
          [](const std::string& path, const std::vector<std::string>& overrides) {
            return readCase(path, overrides);
          },
          py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
          "Read a case file; overrides are the CLI's --set strings 'key.path=value'. Raises InputError.")
      .def_static(
          "from_text",
          [](const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
            return readCaseText(text, file, overrides);
          },
          py::arg("text"), py::arg("file") = "<text>.yaml", py::arg("overrides") = std::vector<std::string>{},
          "Read a case from YAML text; `file` names it in messages, gives the default case name and the\n"
          "directory relative table paths are resolved against.")
      .def_property_readonly("name", [](const CaseSpec& c) { return c.name; })
      .def_property_readonly("file", [](const CaseSpec& c) { return c.file; })
      .def_property_readonly("analysis_type",
                             [](const CaseSpec& c) { return analysisTypeName(c.analysis.type); })
      .def_property_readonly("blades", [](const CaseSpec& c) { return c.rotor.blades; })
      .def_property_readonly("omega_rad_s", [](const CaseSpec& c) { return c.rotor.omega_rad_s; })
      .def_property_readonly("radius_m", [](const CaseSpec& c) { return c.rotor.radius_m; })
      .def("__repr__", [](const CaseSpec& c) {
        return "<rotorsim.Case " + c.name + " (" + analysisTypeName(c.analysis.type) + ") from " + c.file +
               ">";
      });

  py::class_<AnalysisResult>(m, "Result", "What an analysis returns: status, tables, summaries.")
      .def_readonly("analysis", &AnalysisResult::analysis)
      .def_readonly("ok", &AnalysisResult::ok)
      .def_readonly("reason", &AnalysisResult::reason)
      .def_readonly("interrupted", &AnalysisResult::interrupted)
      .def_readonly("wall_time_s", &AnalysisResult::wall_time_s)
      .def_readonly("warnings", &AnalysisResult::warnings)
      .def_readonly("airfoil_tables", &AnalysisResult::airfoil_tables)
      .def_property_readonly("status",
                             [](const AnalysisResult& r) {
                               return r.ok ? "complete" : r.interrupted ? "interrupted" : "failed";
                             })
      .def_property_readonly("failure", &failureDict)
      .def_property_readonly("statistics",
                             [](const AnalysisResult& r) { return statisticsDict(r.statistics); })
      .def_property_readonly("table_names",
                             [](const AnalysisResult& r) {
                               std::vector<std::string> names;
                               for (const auto& t : r.channels.tables()) names.push_back(t.name());
                               return names;
                             })
      .def(
          "columns", [](const AnalysisResult& r, const std::string& t) { return r.channels[t].columns(); },
          py::arg("table"))
      .def(
          "integer_columns",
          [](const AnalysisResult& r, const std::string& t) {
            const ChannelTable& tab = r.channels[t];
            std::vector<std::string> c;
            for (std::size_t i = 0; i < tab.columnCount(); ++i)
              if (tab.isInteger(i)) c.push_back(tab.columns()[i]);
            return c;
          },
          py::arg("table"))
      .def(
          "digits", [](const AnalysisResult& r, const std::string& t) { return r.channels[t].digits(); },
          py::arg("table"), "Significant digits the CSV writer prints for this table.")
      .def(
          "array", [](const AnalysisResult& r, const std::string& t) { return tableArray(r.channels[t]); },
          py::arg("table"), "The table as a rows x columns float64 array (a copy).")
      .def_property_readonly("periodic", &periodicDict)
      .def_property_readonly("trim", &trimDict)
      .def_property_readonly("modes", &modesList)
      .def_property_readonly("harmonics", &harmonicsList)
      .def_property_readonly("floquet", &floquetList);

  py::class_<PyAnalysis>(m, "Analysis",
                         "The analyses of a case's rotor model (simulation/rotor_analysis.hpp).")
      .def(py::init<const CaseSpec&>(), py::arg("case"))
      .def(
          "steady",
          [](PyAnalysis& a) {
            return a.call(py::none(), [&](const AnalysisObserver&) { return a.analysis().steady(); });
          },
          "The static solution in frame a (load stepping; coupled with the airloads).")
      .def(
          "march",
          [](PyAnalysis& a, std::optional<double> t_end, py::object progress) {
            return a.call(progress, [&](const AnalysisObserver& o) {
              return t_end ? a.analysis().march(*t_end, o) : a.analysis().march(o);
            });
          },
          py::arg("t_end_s") = py::none(), py::arg("progress") = py::none(),
          "The time march from the initial state to t_end_s (default: the case's).")
      .def(
          "march_revolutions",
          [](PyAnalysis& a, double revs, py::object progress) {
            return a.call(progress,
                          [&](const AnalysisObserver& o) { return a.analysis().marchRevolutions(revs, o); });
          },
          py::arg("revolutions"), py::arg("progress") = py::none(),
          "The time march over a number of revolutions.")
      .def(
          "periodic",
          [](PyAnalysis& a, py::object progress) {
            return a.call(progress, [&](const AnalysisObserver& o) { return a.analysis().periodic(o); });
          },
          py::arg("progress") = py::none(), "Revolutions until the response repeats; harmonics of the last.")
      .def(
          "trim",
          [](PyAnalysis& a, py::object progress) {
            return a.call(progress, [&](const AnalysisObserver& o) { return a.analysis().trim(o); });
          },
          py::arg("progress") = py::none(),
          "Jacobian wind-tunnel trim of the controls to the case's targets.")
      .def(
          "modes",
          [](PyAnalysis& a) {
            return a.call(py::none(), [&](const AnalysisObserver&) { return a.analysis().modes(); });
          },
          "Modes about the steady state, and the fan plot over the settings' spin rates.")
      .def(
          "run",
          [](PyAnalysis& a, py::object progress) {
            return a.call(progress, [&](const AnalysisObserver& o) { return a.analysis().run(o); });
          },
          py::arg("progress") = py::none(), "The analysis the case names (analysis.type).")
      .def_property_readonly("case", &PyAnalysis::spec);

  m.def(
      "run_case",
      [](const CaseSpec& spec, const std::string& outdir, const std::string& previous, bool progress) {
        RunOptions o;
        o.previous = parsePreviousResults(previous);
        o.show_progress = progress;
        RunSummary s;
        {
          py::gil_scoped_release release;
          s = runCase(spec, outdir, o);
        }
        py::dict d;
        d["ok"] = s.ok;
        d["status"] = s.status;
        d["exit_code"] = s.exit_code;
        d["reason"] = s.reason;
        d["results_dir"] = s.results_dir;
        d["previous_moved_to"] = s.previous_moved_to;
        d["warnings"] = s.warnings;
        d["notes"] = s.notes;
        d["steps"] = s.steps;
        d["newton_iterations"] = s.newton_iterations;
        d["wall_time_s"] = s.wall_time_s;
        d["revolutions"] = s.revolutions;
        d["trim_iterations"] = s.trim_iterations;
        return d;
      },
      py::arg("case"), py::arg("outdir"), py::arg("previous") = "keep", py::arg("progress") = false,
      "The CLI's `run`: the case's analysis, its results written to outdir as one transaction. Raises\n"
      "OutputFolderError before any work if the folder cannot be used; a failed solve is a summary with\n"
      "ok False and exit_code 3, never an exception.");
}
