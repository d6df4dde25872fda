// afsmc._afsmc: the C++ side of `import afsmc` (pybind11). Scenarios are read and validated by
// the same reader as the CLI (afsmc_io/scenario_file.hpp), runs are the same sim::Run the CLI
// flies (io::assemble), and the trajectory is the run's own in-memory log (sim::Run::record),
// handed to numpy without a copy. The Pythonic layer is python/afsmc/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace py = pybind11;

namespace {

using afsmc::io::ReadScenario;
using afsmc::io::ScenarioError;

//! A scenario as read and validated, with what it was read from.
struct ScenarioHandle {
  ReadScenario read;
};

//! A flown run: the run (its log, metrics, acceptance) and the scenario it flew.
struct RunHandle {
  std::shared_ptr<const ScenarioHandle> scenario;
  std::unique_ptr<afsmc::sim::Run> run;
};

std::shared_ptr<ScenarioHandle> read_text(const std::string& text, const std::string& source,
                                          const std::vector<std::string>& overrides) {
  auto s = std::make_shared<ScenarioHandle>();
  s->read = afsmc::io::read_scenario(text, source, overrides);
  return s;
}

std::shared_ptr<ScenarioHandle> read_path(const std::string& path,
                                          const std::vector<std::string>& overrides) {
  auto s = std::make_shared<ScenarioHandle>();
  s->read = afsmc::io::read_scenario_file(path, overrides);
  return s;
}

//! Assembles and flies the scenario's run with the GIL released (the run touches no Python
//! object), keeping its whole log.
std::shared_ptr<RunHandle> fly(const std::shared_ptr<const ScenarioHandle>& scenario) {
  auto r = std::make_shared<RunHandle>();
  r->scenario = scenario;
  {
    const py::gil_scoped_release release;
    r->run = afsmc::io::assemble(scenario->read);
    (void)r->run->record();
    r->run->run();
  }
  return r;
}

//! Column `name` of the run's log as a read-only numpy array over the run's own memory (no
//! copy); the array keeps the run alive.
py::array column(const py::object& owner, const RunHandle& r, const std::string& name) {
  const afsmc::Trajectory& t = r.run->trajectory();
  if (!t.has(name)) throw py::key_error("the trajectory has no column '" + name + "'");
  const std::span<const double> values = t.column(name);
  py::array_t<double> a({static_cast<py::ssize_t>(values.size())},
                        {static_cast<py::ssize_t>(sizeof(double))}, values.data(), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

}  // namespace

PYBIND11_MODULE(_afsmc, m) {
  m.doc() = "The C++ core of afsmc (pybind11); use the afsmc package, not this module.";

  // ScenarioError, with the reader's position and key path as attributes.
  static py::exception<ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  // pybind11's translator is a void(*)(std::exception_ptr): by value.
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      // An instance of the type (py::exception's own call operator would only raise it).
      const py::object error = static_cast<const py::object&>(scenario_error)(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("key") = e.key();
      error.attr("message") = e.message();
      PyErr_SetObject(scenario_error.ptr(), error.ptr());
    }
  });

  py::class_<ScenarioHandle, std::shared_ptr<ScenarioHandle>>(m, "ScenarioHandle")
      .def("to_toml", [](const ScenarioHandle& s) { return afsmc::io::to_toml(s.read.scenario); })
      .def_property_readonly("name", [](const ScenarioHandle& s) { return s.read.scenario.name; })
      .def_property_readonly("file", [](const ScenarioHandle& s) { return s.read.sources.file; });
  m.def("read_scenario", &read_text, py::arg("text"), py::arg("source"), py::arg("overrides"));
  m.def("read_scenario_file", &read_path, py::arg("path"), py::arg("overrides"));

  py::class_<RunHandle, std::shared_ptr<RunHandle>>(m, "RunHandle")
      .def_property_readonly("columns",
                             [](const RunHandle& r) {
                               const auto c = r.run->columns();
                               return std::vector<std::string>(c.begin(), c.end());
                             })
      .def("column",
           [](const py::object& self, const std::string& name) {
             return column(self, self.cast<const RunHandle&>(), name);
           })
      .def_property_readonly("rows", [](const RunHandle& r) { return r.run->rows(); })
      .def_property_readonly(
          "status", [](const RunHandle& r) { return afsmc::sim::to_string(r.run->status().code); })
      .def_property_readonly("t_end", [](const RunHandle& r) { return r.run->status().t; })
      .def_property_readonly("reason", [](const RunHandle& r) { return r.run->status().reason; })
      .def_property_readonly("acceptance_passed",
                             [](const RunHandle& r) { return r.run->acceptance().passed(); })
      .def("metrics_json", [](const RunHandle& r) {
        return afsmc::io::metrics_json(*r.run, r.scenario->read.scenario);
      });
  m.def("run", &fly, py::arg("scenario"));
  m.attr("__version__") = AFSMC_VERSION;
}
