// afsmc._afsmc: the C++ side of `import afsmc` (pybind11). Scenarios are read and validated by
// the same reader as the CLI (afsmc_io/scenario_file.hpp), runs are the same sim::Run the CLI
// flies (io::assemble), and the trajectory is the run's own in-memory log (sim::Run::record),
// handed to numpy without a copy. The Pythonic layer is python/afsmc/__init__.py.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "afsmc/control/afsmc_channel.hpp"
#include "afsmc/disturbance/ocean_current.hpp"
#include "afsmc/fuzzy/gaussian_partition.hpp"
#include "afsmc/laws/builtin_laws.hpp"
#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_outputs.hpp"
#include "afsmc_io/campaign_runner.hpp"
#include "afsmc_io/campaign_summary.hpp"
#include "afsmc_io/column_digest.hpp"
#include "afsmc_io/compare.hpp"
#include "afsmc_io/comparison_plan.hpp"
#include "afsmc_io/figures.hpp"
#include "afsmc_io/margins.hpp"
#include "afsmc_io/output_folder.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "plants/remus100/remus100.hpp"
#include "plants/remus100/surfaces.hpp"
#include "plants/remus100/trim.hpp"

namespace py = pybind11;

namespace {

using afsmc::io::ReadScenario;
using afsmc::io::ScenarioError;

//! A scenario as read and validated, with what it was read from.
struct ScenarioHandle {
  ReadScenario read;
};

// --- A law written in Python ------------------------------------------------------------------

//! A Python callable the "python" law calls, registered under the name its `function` key gives
//! by the runs that fly it (afsmc.run(..., controllers=...)): registered before the run, released
//! after it, so that the callable (and all it holds) lives no longer than the runs that use it.
struct RegisteredLaw {
  PyObject* function = nullptr;  //!< a strong reference while count > 0
  std::string label;             //!< "the depth law my_law", for messages
  int count = 0;                 //!< the runs that registered it and have not released it yet
};

//! The registered laws by name. Never destroyed (no Py_DECREF after the interpreter is gone);
//! every entry is erased, and its reference dropped, by its last release_law().
std::map<std::string, RegisteredLaw>& python_laws() {
  static auto* laws = new std::map<std::string, RegisteredLaw>();
  return *laws;
}
std::mutex python_laws_mutex;

//! Registers `f` under `name` for one run (with the GIL): a second registration of the same
//! callable under the same name (another run of it, in another thread) counts, and the
//! callable is released when the last of them is.
void acquire_law(const std::string& name, const py::object& f, const std::string& label) {
  if (!PyCallable_Check(f.ptr())) throw py::type_error(label + ": a law must be callable");
  const std::lock_guard<std::mutex> lock(python_laws_mutex);
  RegisteredLaw& law = python_laws()[name];
  if (law.count == 0) {
    law = {f.inc_ref().ptr(), label, 1};
  } else if (law.function != f.ptr()) {
    throw py::value_error("a Python law named '" + name + "' is registered to another callable");
  } else {
    ++law.count;
  }
}

//! Ends one registration of `name` (with the GIL); the last one drops the callable.
void release_law(const std::string& name) {
  PyObject* released = nullptr;
  {
    const std::lock_guard<std::mutex> lock(python_laws_mutex);
    const auto it = python_laws().find(name);
    if (it == python_laws().end()) return;
    if (--it->second.count == 0) {
      released = it->second.function;
      python_laws().erase(it);
    }
  }
  Py_XDECREF(released);  // outside the lock: a __del__ may register a law of its own
}

//! What one run's Python laws and Ctrl-C leave for the end of the run (fly()): the first
//! exception a law raised, a pending signal's exception.
struct Flight {
  std::optional<py::error_already_set> law_error;  //!< the first exception a law raised
  std::optional<py::error_already_set> interrupt;  //!< KeyboardInterrupt (or a handler's error)
  std::string missing_law;     //!< a law the scenario names that is not registered
  bool never_flown = false;    //!< assembled only to be inspected: a missing law is no error
  bool check_signals = false;  //!< on Python's main thread: its signal handlers run here
  std::chrono::steady_clock::time_point last_check{};
};

//! The flight being assembled on this thread (fly()); its laws keep a pointer to it.
thread_local Flight* current_flight = nullptr;

//! Thrown out of the run's progress callback to stop a flight on Ctrl-C (caught in fly()).
struct Interrupted {};

struct PythonLawConfig {
  std::string function;  //!< a name given by afsmc.run(..., controllers=...)
  bool operator==(const PythonLawConfig&) const = default;
};

void describe(afsmc::schema::Visitor& v, PythonLawConfig& c) {
  v.text("function", c.function,
         {"", {}, "the Python callable, by the name afsmc.run(..., controllers=...) gave it"});
}

//! u = f(s, e, ė, ẍ_d, Ts) in Python, every control period, saturated at the actuator limit.
//! The GIL is taken for the call. An exception holds the last command and is raised again when
//! the run ends (a KeyboardInterrupt stops the run instead); a result that is not a number is
//! a TypeError naming the law; a non-finite u ends the run as diverged (a NaN command).
class PythonLaw {
 public:
  using Config = PythonLawConfig;
  static constexpr afsmc::LawInfo info{
      "python", afsmc::LawKind::sliding,
      "a law written in Python, u = f(s, e, e_rate, desired_acceleration, Ts) (afsmc.run)"};

  PythonLaw(const Config& c, const afsmc::LawContext& context)
      : name_(c.function), u_max_(context.u_max), flight_(current_flight) {
    const std::lock_guard<std::mutex> lock(python_laws_mutex);
    const auto it = python_laws().find(name_);
    if (it == python_laws().end()) {
      if (flight_ != nullptr && flight_->never_flown) return;  // step() is never called
      if (flight_ != nullptr) flight_->missing_law = name_;
      throw afsmc::ParameterError(
          "function",
          "no Python law named '" + name_ +
              "' is registered: a law given by afsmc.run(..., controllers=...) lives only as "
              "long as its run; give it again (controllers=...) to fly this scenario");
    }
    f_ = it->second.function;  // borrowed: the registration outlives the run (afsmc.run)
    label_ = it->second.label;
  }

  afsmc::LawOutput step(const afsmc::LawInput& in, double Ts) noexcept {
    if (non_finite_) return {u_raw_, u_raw_};
    if (!failed_) {
      try {
        call(in, Ts);
      } catch (...) {  // call() keeps what it can report for after the run
        failed_ = true;
      }
    }
    if (non_finite_) return {u_raw_, u_raw_};  // not saturated: the loop ends the run as diverged
    u_ = std::clamp(u_raw_, -u_max_, u_max_);
    return {u_, u_raw_};
  }
  void columns(std::vector<std::string>& /*names*/, std::string_view /*suffix*/) const {}
  void log(double*& /*row*/) const noexcept {}
  void report(afsmc::ReportSink& r) const { r.text("function", name_); }

 private:
  //! u = f(...) with the GIL: the arguments and the call are all it allocates.
  void call(const afsmc::LawInput& in, double Ts) {
    const py::gil_scoped_acquire gil;
    try {
      const py::float_ s(in.s), e(in.error), e_rate(in.error_rate), a(in.desired_acceleration),
          ts(Ts);
      PyObject* const args[] = {s.ptr(), e.ptr(), e_rate.ptr(), a.ptr(), ts.ptr()};
      const auto result =
          py::reinterpret_steal<py::object>(PyObject_Vectorcall(f_, args, 5, nullptr));
      if (!result) throw py::error_already_set();
      const double u = PyFloat_AsDouble(result.ptr());
      if (u == -1.0 && PyErr_Occurred() != nullptr) not_a_number(result);
      if (std::isfinite(u)) {
        u_raw_ = u;
      } else {  // the loop ends the run as diverged: "the depth command is +inf"
        non_finite_ = true;
        u_raw_ = u;
      }
    } catch (py::error_already_set& error) {
      if (error.matches(PyExc_KeyboardInterrupt)) {  // Ctrl-C inside the law: stop the run
        if (flight_ != nullptr && !flight_->interrupt) flight_->interrupt = std::move(error);
        return;
      }
      failed_ = true;
      if (flight_ != nullptr && !flight_->law_error) flight_->law_error = std::move(error);
    }
  }

  //! Raises the TypeError of a result that is not a number (the GIL held, the conversion's
  //! error set: it becomes the TypeError's cause).
  [[noreturn]] void not_a_number(const py::object& result) const {
    py::error_already_set cause;  // fetched: repr() runs with no error pending
    std::string value;
    try {
      py::str r = py::repr(result);
      if (py::len(r) > 80) r = py::str(r[py::slice(0, 77, 1)]) + py::str("...");
      value = r.cast<std::string>();
    } catch (py::error_already_set&) {
      value = "?";
    }
    const std::string message =
        label_ + " returned " + value + " (" + Py_TYPE(result.ptr())->tp_name + "), not a number";
    py::raise_from(cause, PyExc_TypeError, message.c_str());
    throw py::error_already_set();
  }

  std::string name_, label_;
  double u_max_;
  Flight* flight_;
  PyObject* f_ = nullptr;
  double u_ = 0, u_raw_ = 0;
  bool failed_ = false, non_finite_ = false;
};

//! A flown run: the run (its log, metrics, acceptance) and the scenario it flew.
struct RunHandle {
  std::shared_ptr<const ScenarioHandle> scenario;
  //! What a comparison attached to the run (its disturbance digest): kept as long as the run.
  std::unique_ptr<afsmc::io::ColumnDigest> digest;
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

//! Makes `flight` the one the laws assembled on this thread report to, until destroyed (a law
//! may fly a run of its own: the previous flight is restored).
class FlightScope {
 public:
  explicit FlightScope(Flight& flight) noexcept : previous_(current_flight) {
    current_flight = &flight;
  }
  FlightScope(const FlightScope&) = delete;
  FlightScope& operator=(const FlightScope&) = delete;
  ~FlightScope() { current_flight = previous_; }

 private:
  Flight* previous_;
};

//! Whether this thread is Python's main thread (the one its signal handlers run in); the GIL
//! held.
bool on_main_thread() {
  const py::object main = py::module_::import("threading").attr("main_thread")();
  return main.attr("ident").cast<unsigned long>() == PyThread_get_thread_ident();
}

//! Called by the run about every 1 % of it (the GIL released): on Python's main thread, at most
//! every 10 ms, takes the GIL and runs the signal handlers (Ctrl-C); a pending exception of
//! theirs, or a KeyboardInterrupt a law raised, stops the flight (Interrupted, caught in fly()).
void check_signals(Flight& flight) {
  if (!flight.interrupt && flight.check_signals) {
    const auto now = std::chrono::steady_clock::now();
    if (now - flight.last_check >= std::chrono::milliseconds(10)) {
      flight.last_check = now;
      const py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) flight.interrupt.emplace();  // fetches the error
    }
  }
  if (flight.interrupt) throw Interrupted{};
}

//! Flies an assembled run, the GIL released, keeping its whole log; whether Ctrl-C stopped it
//! (check_signals).
bool fly_recorded(afsmc::sim::Run& run, Flight& flight) {
  (void)run.record();
  try {
    run.run([&flight](double /*fraction*/) { check_signals(flight); });
  } catch (const Interrupted&) {
    return true;
  }
  return false;
}

//! Assembles and flies the scenario's run with the GIL released (the run touches no Python
//! object but through its Python laws, which take the GIL), keeping its whole log. A law's
//! exception is raised after the run; Ctrl-C stops the run and raises KeyboardInterrupt (or a
//! signal handler's exception) with the partial run in its `_afsmc_run` attribute.
std::shared_ptr<RunHandle> fly(const std::shared_ptr<const ScenarioHandle>& scenario) {
  auto r = std::make_shared<RunHandle>();
  r->scenario = scenario;
  Flight flight;
  flight.check_signals = on_main_thread();
  bool interrupted = false;
  {
    const py::gil_scoped_release release;
    const FlightScope scope(flight);
    try {
      r->run = afsmc::io::assemble(scenario->read);
    } catch (const ScenarioError& e) {  // a Python law no longer registered: ParameterError
      if (flight.missing_law.empty()) throw;
      throw afsmc::ParameterError(e.key(), e.message());
    }
    interrupted = fly_recorded(*r->run, flight);
  }
  if (interrupted) {  // the rows flown so far go with the exception
    flight.interrupt->value().attr("_afsmc_run") = py::cast(r);
    throw *flight.interrupt;
  }
  if (flight.law_error) throw *flight.law_error;  // a Python law raised: raise it here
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

//! The run's channels (sim::ChannelSpec) as dicts: name, output, reference, actuator, unit,
//! actuator_unit, actuator_limit (SI), angle.
py::list channel_dicts(const RunHandle& r) {
  py::list out;
  for (std::size_t c = 0; c < r.run->channel_count(); ++c) {
    const afsmc::sim::ChannelSpec& s = r.run->channel(c);
    py::dict d;
    d["name"] = s.name;
    d["output"] = s.output;
    d["reference"] = s.reference;
    d["actuator"] = s.actuator;
    d["unit"] = s.unit;
    d["actuator_unit"] = s.actuator_unit;
    d["actuator_limit"] = s.actuator_limit;
    d["angle"] = s.angle;
    out.append(d);
  }
  return out;
}

//! The unit of every column the run describes: t, the plant's columns (sim::ColumnInfo), each
//! channel's output and reference (its unit) and actuator.
std::map<std::string, std::string> column_units(const RunHandle& r) {
  std::map<std::string, std::string> units{{"t", "s"}};
  for (const afsmc::sim::ColumnInfo& i : r.run->column_info())
    if (!i.unit.empty()) units[i.name] = i.unit;
  for (std::size_t c = 0; c < r.run->channel_count(); ++c) {
    const afsmc::sim::ChannelSpec& s = r.run->channel(c);
    units[s.output] = s.unit;
    units[s.reference] = s.unit;
    units[s.actuator] = s.actuator_unit;
  }
  return units;
}

//! The plant's columns in words (sim::ColumnInfo: "beam angle"), for the figures.
std::map<std::string, std::string> column_words(const RunHandle& r) {
  std::map<std::string, std::string> words;
  for (const afsmc::sim::ColumnInfo& i : r.run->column_info())
    if (!i.words.empty()) words[i.name] = i.words;
  return words;
}

//! Result.save: the folder `afsmc run --out` writes, from the run kept in memory, published
//! whole or not at all (io::OutputFolder: a foreign folder only with `force`). The names of the
//! figures that were asked for and not drawn (the folder holds their scripts).
std::vector<std::string> save_run(const RunHandle& r, const std::string& out, bool force,
                                  bool figures) {
  const py::gil_scoped_release release;
  const std::filesystem::path target(out);
  afsmc::io::OutputFolder folder(target, {"Result.save", force});
  const afsmc::Scenario& s = r.scenario->read.scenario;
  afsmc::io::write_run_files(folder.path(), *r.run, s);
  std::vector<std::string> failed;
  if (figures) {
    const auto columns = r.run->columns();
    afsmc::io::FigureSet set = afsmc::io::run_figure_set(
        folder.path(), std::vector<std::string>(columns.begin(), columns.end()),
        afsmc::io::figure_options(s, *r.run));
    set.shown = target / "figures";
    afsmc::io::FigureRenderer renderer;
    renderer.add(std::move(set));
    for (const afsmc::io::FigureReport& report : renderer.wait())
      failed.insert(failed.end(), report.failed.begin(), report.failed.end());
  }
  folder.publish();
  return failed;
}

//! A campaign and what it flew (the runs completed; all of them unless interrupted).
struct CampaignHandle {
  std::unique_ptr<afsmc::io::Campaign> campaign;
  afsmc::io::CampaignResults results;
  bool interrupted = false;
  int threads = 1;
  double wall_time_s = 0;
};

//! Flies a campaign on `threads` threads with the GIL released. The calling thread waits and
//! checks for Ctrl-C every 50 ms: on SIGINT no new run starts, the runs in flight finish, and
//! the handle says it was interrupted (the Python layer raises KeyboardInterrupt with it).
std::shared_ptr<CampaignHandle> fly_campaign(afsmc::io::CampaignOptions options, int threads) {
  auto h = std::make_shared<CampaignHandle>();
  h->campaign = std::make_unique<afsmc::io::Campaign>(std::move(options));
  h->threads = threads;
  std::atomic<bool> stop{false}, done{false};
  std::exception_ptr failure;
  const auto start = std::chrono::steady_clock::now();
  {
    const py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        h->results = afsmc::io::run_campaign(*h->campaign, {0, h->campaign->runs()},
                                             {h->threads, &stop, nullptr});
      } catch (...) {
        failure = std::current_exception();
      }
      done = true;
    });
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {  // a KeyboardInterrupt (or another handler's error)
        PyErr_Clear();
        stop = true;
        h->interrupted = true;
      }
    }
    worker.join();
  }
  h->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failure) std::rethrow_exception(failure);
  return h;
}

//! The completed runs as runs.csv's columns: index, seed, the drawn values, status,
//! failure_reason, acceptance_passed, the metrics (numpy arrays; strings as lists).
py::dict campaign_columns(const CampaignHandle& h) {
  const afsmc::io::Campaign& c = *h.campaign;
  std::vector<std::int64_t> index, seed;
  std::vector<std::uint8_t> passed;
  std::vector<std::string> status, reason;
  std::vector<std::vector<double>> drawn(c.vary().size()), metrics(c.metrics().size());
  h.results.for_each([&](const afsmc::io::RunRecord& r) {
    index.push_back(r.index);
    seed.push_back(r.seed);
    passed.push_back(r.acceptance_passed ? 1 : 0);
    status.emplace_back(afsmc::io::to_string(r.outcome));
    reason.push_back(r.reason);
    for (std::size_t v = 0; v < drawn.size(); ++v)
      drawn[v].push_back(r.drawn[v]);
    for (std::size_t m = 0; m < metrics.size(); ++m)
      metrics[m].push_back(r.metrics[m]);
  });
  py::dict out;
  out["index"] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(index.size()), index.data());
  out["seed"] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(seed.size()), seed.data());
  for (std::size_t v = 0; v < drawn.size(); ++v)
    out[py::str(c.vary()[v].key)] =
        py::array_t<double>(static_cast<py::ssize_t>(drawn[v].size()), drawn[v].data());
  out["status"] = status;
  out["failure_reason"] = reason;
  out["acceptance_passed"] =
      py::array_t<std::uint8_t>(static_cast<py::ssize_t>(passed.size()), passed.data())
          .attr("astype")("bool");
  for (std::size_t m = 0; m < metrics.size(); ++m)
    out[py::str(c.metrics()[m].name)] =
        py::array_t<double>(static_cast<py::ssize_t>(metrics[m].size()), metrics[m].data());
  return out;
}

// --- The control core, for loops written in Python ---------------------------------------------

std::vector<double> to_vector(const afsmc::RuleVector& v) {
  return {v.data(), v.data() + v.size()};
}
afsmc::RuleVector to_rules(const std::vector<double>& v, const char* what) {
  if (v.empty() || v.size() > static_cast<std::size_t>(afsmc::kMaxRules))
    throw py::value_error(std::string(what) + ": needs 1 to " + std::to_string(afsmc::kMaxRules) +
                          " values, got " + std::to_string(v.size()));
  afsmc::RuleVector r(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    r[static_cast<Eigen::Index>(i)] = v[i];
  return r;
}

//! One AFSMC channel (Eqs. (40)–(56)): its parameters, checked once, and its adaptive state.
struct AfsmcChannel {
  afsmc::AfsmcParameters parameters;
  afsmc::AfsmcState state;
};

void bind_core(py::module_& core) {
  core.doc() =
      "The control core for loops written in Python: the fuzzy partition and the AFSMC law.";
  py::class_<afsmc::GaussianPartition>(core, "GaussianPartition",
                                       "Gaussian fuzzy sets on s, Eq. (40)")
      .def(py::init([](const std::vector<double>& centres, const std::vector<double>& widths) {
             afsmc::GaussianPartition p{to_rules(centres, "centres"), to_rules(widths, "widths")};
             p.validate();
             return p;
           }),
           py::arg("centres"), py::arg("widths"))
      .def_static("evenly_spaced", &afsmc::GaussianPartition::evenly_spaced, py::arg("rules"),
                  py::arg("s_max"), "n sets evenly over [-s_max, s_max], widths the spacing")
      .def_property_readonly("centres",
                             [](const afsmc::GaussianPartition& p) { return to_vector(p.centres); })
      .def_property_readonly("widths",
                             [](const afsmc::GaussianPartition& p) { return to_vector(p.widths); })
      .def("__len__", &afsmc::GaussianPartition::size)
      .def(
          "membership",
          [](const afsmc::GaussianPartition& p, int r, double s) {
            if (r < 0 || r >= p.size()) throw py::index_error("no rule " + std::to_string(r));
            return p.membership(r, s);
          },
          py::arg("rule"), py::arg("s"), "mu_r(s) = exp(-((s - c_r)/sigma_r)^2), Eq. (40)")
      .def(
          "firing_strengths",
          [](const afsmc::GaussianPartition& p, double s) {
            const afsmc::RuleVector w = p.firing_strengths(s);
            return py::array_t<double>(w.size(), w.data());
          },
          py::arg("s"), "normalized firing strengths w_r = mu_r / sum mu, Eq. (42)");

  py::class_<AfsmcChannel>(core, "AfsmcChannel",
                           "the AFSMC law of one channel: u = B^T w(s) - d kappa sgn(s), "
                           "Eqs. (48)-(56), with its adaptive state")
      .def(py::init([](const afsmc::GaussianPartition& partition, const std::vector<double>& b0,
                       double alpha1, double alpha2, double kappa0, double direction, double u_max,
                       double boundary_layer, double b_min, double b_max,
                       bool freeze_on_saturation) {
             AfsmcChannel c;
             afsmc::AfsmcParameters& p = c.parameters;
             p.partition = partition;
             p.b0 = to_rules(b0, "b0");
             p.alpha1 = alpha1;
             p.alpha2 = alpha2;
             p.kappa0 = kappa0;
             p.direction = direction;
             p.u_max = u_max;
             p.boundary_layer = boundary_layer;
             p.b_min = b_min;
             p.b_max = b_max;
             p.freeze_on_saturation = freeze_on_saturation;
             p.validate();
             c.state = afsmc::initial_state(p);
             return c;
           }),
           py::arg("partition"), py::arg("b0"), py::arg("alpha1") = 10.0, py::arg("alpha2") = 8.0,
           py::arg("kappa0") = 0.0, py::arg("direction") = 1.0,
           py::arg("u_max") = afsmc::AfsmcParameters::kInf, py::arg("boundary_layer") = 0.0,
           py::arg("b_min") = -afsmc::AfsmcParameters::kInf,
           py::arg("b_max") = afsmc::AfsmcParameters::kInf, py::arg("freeze_on_saturation") = false)
      .def(
          "step",
          [](AfsmcChannel& c, double s, double Ts) {
            const afsmc::AfsmcOutput o = afsmc::step(c.parameters, c.state, s, Ts);
            py::dict out;
            out["u"] = o.u;
            out["u_unsaturated"] = o.u_unsaturated;
            out["u_fuzzy"] = o.u_fuzzy;
            out["u_switching"] = o.u_switching;
            out["adapted"] = o.adapted;
            out["valid"] = o.valid;
            return out;
          },
          py::arg("s"), py::arg("Ts"),
          "one control period: the command for [t, t + Ts) and B, kappa advanced over it")
      .def_property_readonly("b_hat",
                             [](const AfsmcChannel& c) { return to_vector(c.state.b_hat); })
      .def_property_readonly("kappa_hat", [](const AfsmcChannel& c) { return c.state.kappa_hat; })
      .def_property_readonly("u", [](const AfsmcChannel& c) { return c.state.u; });

  py::class_<afsmc::plants::remus100::Remus100>(
      core, "Remus100",
      "the REMUS 100's 6-DOF model (Prestero 2001's coefficients): state x = [u v w p q r x y z "
      "phi theta psi] (body velocities [m/s, rad/s], NED position [m], Euler angles [rad]), "
      "fins [delta_s, delta_r] [rad]")
      .def(py::init([](double fin_coefficient_factor) {
             return afsmc::plants::remus100::Remus100({}, fin_coefficient_factor);
           }),
           py::arg("fin_coefficient_factor") = 1.0)
      .def(
          "derivative",
          [](const afsmc::plants::remus100::Remus100& plant,
             const afsmc::plants::remus100::State& x,
             const afsmc::plants::remus100::FinVector& fins, const Eigen::Vector3d& current_ned) {
            return afsmc::plants::remus100::State(plant.derivative(x, fins, current_ned));
          },
          py::arg("x"), py::arg("fins"), py::arg("current_ned") = Eigen::Vector3d::Zero(),
          "dx/dt at x with the fins at `fins` in an ocean current current_ned [m/s, NED]")
      .def(
          "trim",
          [](const afsmc::plants::remus100::Remus100& plant, double heading) {
            afsmc::plants::remus100::TrimOptions o;
            o.heading = heading;
            const afsmc::plants::remus100::TrimResult t =
                afsmc::plants::remus100::solve_trim(plant, o);
            py::dict out;
            out["state"] = afsmc::plants::remus100::State(t.state);
            out["fins"] = afsmc::plants::remus100::FinVector(t.fins);
            out["residual"] = t.residual;
            out["iterations"] = t.iterations;
            out["converged"] = t.converged;
            return out;
          },
          py::arg("heading") = 0.0,
          "straight-and-level trim at the constant thrust (afsmc trim): state, fins, residual")
      .def_property_readonly("mass_matrix", &afsmc::plants::remus100::Remus100::mass_matrix);

  const auto coefficients = [](const afsmc::LinearSurface& surface) {
    return Eigen::VectorXd(surface.coefficients);
  };
  core.def(
      "pitch_surface",
      [=](double k1, double k2, double u0) {
        return coefficients(afsmc::plants::remus100::pitch_surface(k1, k2, u0));
      },
      py::arg("k1"), py::arg("k2"), py::arg("u0"),
      "Eq. (80)'s coefficients a: s_p = a . [z_d - z, theta_d - theta, q_d - q]");
  core.def(
      "yaw_surface",
      [=](double lambda) { return coefficients(afsmc::plants::remus100::yaw_surface(lambda)); },
      py::arg("lam"), "Eq. (86)'s coefficients a: s_y = a . [ssa(psi_d - psi), r_d - r]");

  py::class_<afsmc::OceanCurrent>(core, "OceanCurrent",
                                  "the ocean current: constant, or the paper's Gauss-Markov "
                                  "speed (Eq. (87)) with fixed or random direction angles")
      .def_static(
          "constant",
          [](double speed, double horizontal_angle, double vertical_angle) {
            return afsmc::OceanCurrent(
                afsmc::ConstantCurrent{speed, horizontal_angle, vertical_angle});
          },
          py::arg("speed"), py::arg("horizontal_angle") = 0.0, py::arg("vertical_angle") = 0.0)
      .def_static(
          "gauss_markov",
          [](double mu0, double noise_intensity, double mean, double initial, double minimum,
             double maximum, double horizontal_angle, double vertical_angle, std::uint64_t seed) {
            afsmc::GaussMarkovCurrent m;
            m.speed = {mu0, noise_intensity, mean, initial, minimum, maximum};
            m.horizontal_angle = horizontal_angle;
            m.vertical_angle = vertical_angle;
            return afsmc::OceanCurrent(m, seed);
          },
          py::arg("mu0"), py::arg("noise_intensity"), py::arg("mean") = 0.0,
          py::arg("initial") = 0.0, py::arg("minimum") = -afsmc::GaussMarkovParameters::kInf,
          py::arg("maximum") = afsmc::GaussMarkovParameters::kInf,
          py::arg("horizontal_angle") = 0.0, py::arg("vertical_angle") = 0.0, py::arg("seed") = 0)
      .def("advance", &afsmc::OceanCurrent::advance, py::arg("h"),
           "advances the random processes by h [s]")
      .def_property_readonly("velocity_ned",
                             [](const afsmc::OceanCurrent& c) { return c.velocity_ned(); })
      .def_property_readonly("speed", &afsmc::OceanCurrent::speed)
      .def_property_readonly("horizontal_angle", &afsmc::OceanCurrent::horizontal_angle)
      .def_property_readonly("vertical_angle", &afsmc::OceanCurrent::vertical_angle);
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

  py::register_exception<afsmc::ParameterError>(m, "ParameterError", PyExc_ValueError);
  py::module_ core = m.def_submodule("core");
  bind_core(core);

  py::class_<ScenarioHandle, std::shared_ptr<ScenarioHandle>>(m, "ScenarioHandle")
      .def("to_toml", [](const ScenarioHandle& s) { return afsmc::io::to_toml(s.read.scenario); })
      .def_property_readonly("name", [](const ScenarioHandle& s) { return s.read.scenario.name; })
      .def_property_readonly("file", [](const ScenarioHandle& s) { return s.read.sources.file; });
  m.def("read_scenario", &read_text, py::arg("text"), py::arg("source"), py::arg("overrides"));
  // compare: the CLI's checks (io/comparison_plan.hpp), one implementation.
  m.def(
      "controller_specs",
      [](const py::object& controllers) {
        if (py::isinstance<py::str>(controllers))
          return afsmc::io::controller_specs(controllers.cast<std::string>());
        const auto specs = controllers.cast<std::vector<std::string>>();
        std::string shown;
        for (const std::string& spec : specs)
          shown += (shown.empty() ? "" : ",") + spec;
        return afsmc::io::controller_specs(specs, shown);
      },
      py::arg("controllers"));
  m.def(
      "compare",
      [](const std::string& text, const std::string& source,
         const std::vector<std::string>& overrides, const std::vector<std::string>& specs) {
        // io::plan_comparison and io::fly_comparison, as `afsmc compare` flies them (the same
        // checks: the specs, the same disturbance after each run), each run recorded.
        afsmc::io::Comparison c;
        Flight flight;
        flight.check_signals = on_main_thread();
        bool interrupted = false;
        {
          const py::gil_scoped_release release;
          const FlightScope scope(flight);
          c = afsmc::io::plan_comparison(
              [&](const std::vector<std::string>& o) {
                return afsmc::io::read_scenario(text, source, o);
              },
              overrides, specs, source,
              [](const afsmc::io::ReadScenario& s) {
                Flight inspection;  // its channels' names need no Python law
                inspection.never_flown = true;
                const FlightScope inspecting(inspection);
                return afsmc::io::assemble(s);
              });
          try {
            afsmc::io::fly_comparison(c, [&](afsmc::io::ComparedRun& r) {
              if (fly_recorded(*r.run, flight)) throw Interrupted{};
            });
          } catch (const Interrupted&) {
            interrupted = true;
          }
        }
        if (interrupted) throw *flight.interrupt;
        if (flight.law_error) throw *flight.law_error;
        py::list flown;
        for (afsmc::io::ComparedRun& r : c.runs) {
          auto scenario = std::make_shared<ScenarioHandle>();
          scenario->read = std::move(r.scenario);
          auto run = std::make_shared<RunHandle>();
          run->scenario = scenario;
          run->digest = std::move(r.digest);
          run->run = std::move(r.run);
          flown.append(py::make_tuple(r.spec, r.overrides, scenario, run));
        }
        return py::make_tuple(c.channels, flown);
      },
      py::arg("text"), py::arg("source"), py::arg("overrides"), py::arg("specs"));
  m.def(
      "check_same_disturbance",
      [](const std::vector<std::tuple<std::string, std::int64_t, std::uint64_t>>& runs) {
        std::vector<afsmc::io::DisturbanceRecord> records;
        records.reserve(runs.size());
        for (const auto& [spec, rows, digest] : runs)
          records.push_back({spec, rows, digest});
        afsmc::io::check_same_disturbance(records);
      },
      py::arg("runs"));
  m.def("read_scenario_file", &read_path, py::arg("path"), py::arg("overrides"));

  py::class_<RunHandle, std::shared_ptr<RunHandle>>(m, "RunHandle")
      .def_property_readonly("columns",
                             [](const RunHandle& r) {
                               const auto c = r.run->columns();
                               return std::vector<std::string>(c.begin(), c.end());
                             })
      .def_property_readonly("disturbance_digest",
                             [](const RunHandle& r) {
                               // io::ColumnDigest over the recorded rows, as the CLI's run
                               // computes it while it flies.
                               const auto c = r.run->disturbance_columns();
                               afsmc::io::ColumnDigest digest({c.begin(), c.end()});
                               const afsmc::Trajectory& t = r.run->trajectory();
                               const auto names = r.run->columns();
                               digest.header(names);
                               std::vector<std::span<const double>> columns;
                               for (const std::string& name : names)
                                 columns.push_back(t.column(name));
                               std::vector<double> row(names.size());
                               for (std::size_t k = 0; k < t.rows(); ++k) {
                                 for (std::size_t i = 0; i < names.size(); ++i)
                                   row[i] = columns[i][k];
                                 digest.row(row);
                               }
                               return std::pair{digest.rows(), digest.hash()};
                             })
      .def_property_readonly("disturbance_columns",
                             [](const RunHandle& r) {
                               const auto c = r.run->disturbance_columns();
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
      .def("metrics_json",
           [](const RunHandle& r) {
             return afsmc::io::metrics_json(*r.run, r.scenario->read.scenario);
           })
      .def("save", &save_run, py::arg("out"), py::arg("force"), py::arg("figures"))
      .def_property_readonly("channels", &channel_dicts)
      .def_property_readonly("column_units", &column_units)
      .def_property_readonly("column_words", &column_words);
  m.def("run", &fly, py::arg("scenario").none(false));

  afsmc::register_law<PythonLaw>();  // before any scenario is read: controller = "python"
  m.def("acquire_law", &acquire_law, py::arg("name"), py::arg("function"), py::arg("label"));
  m.def("release_law", &release_law, py::arg("name"));
  m.def("registered_laws", [] {
    const std::lock_guard<std::mutex> lock(python_laws_mutex);
    std::map<std::string, int> counts;
    for (const auto& [name, law] : python_laws())
      counts[name] = law.count;
    return counts;
  });

  py::register_exception<afsmc::io::CampaignError>(m, "CampaignError", PyExc_ValueError);
  py::register_exception<afsmc::io::OutputFolderRefused>(m, "OutputFolderRefused",
                                                         PyExc_FileExistsError);
  py::class_<CampaignHandle, std::shared_ptr<CampaignHandle>>(m, "CampaignHandle")
      .def_property_readonly("runs", [](const CampaignHandle& h) { return h.campaign->runs(); })
      .def_property_readonly("seed", [](const CampaignHandle& h) { return h.campaign->seed(); })
      .def_property_readonly("interrupted", [](const CampaignHandle& h) { return h.interrupted; })
      .def_property_readonly("wall_time_s", [](const CampaignHandle& h) { return h.wall_time_s; })
      .def("columns", &campaign_columns)
      .def("runs_csv",
           [](const CampaignHandle& h) { return afsmc::io::runs_csv(*h.campaign, h.results); })
      .def("summary_json", [](const CampaignHandle& h) {
        const afsmc::io::CampaignSummary summary =
            afsmc::io::summarize_campaign(h.results, h.campaign->vary());
        return afsmc::io::summary_json(*h.campaign, h.results, summary,
                                       {h.threads, 1, h.wall_time_s, h.interrupted});
      });
  m.def(
      "campaign",
      [](const std::string& file, std::int64_t runs, const std::vector<std::string>& vary,
         const std::vector<std::string>& sets, std::optional<std::uint64_t> seed, int threads,
         const std::vector<std::string>& grid, std::int64_t realizations) {
        if (threads < 1)
          throw py::value_error("threads must be ≥ 1, got " + std::to_string(threads));
        afsmc::io::CampaignOptions o;
        o.scenario_file = file;
        o.runs = runs;
        o.vary = vary;
        o.sets = sets;
        o.seed = seed;
        o.grid = grid;
        o.realizations = realizations;
        return fly_campaign(std::move(o), threads);
      },
      py::arg("file"), py::arg("runs"), py::arg("vary"), py::arg("sets"), py::arg("seed"),
      py::arg("threads"), py::arg("grid"), py::arg("realizations"));
  // afsmc margins: the measured loops and their margins (docs/margins.md); the GIL released.
  py::register_exception<afsmc::io::MarginsError>(m, "MarginsError", PyExc_ValueError);
  m.def(
      "margins",
      [](const std::string& file, const std::vector<std::string>& sets, double record_s,
         int frequencies, double amplitude) {
        const afsmc::io::MarginsOptions o{file, sets, record_s, frequencies, amplitude};
        afsmc::io::MarginsResult r;
        {
          py::gil_scoped_release release;
          r = afsmc::io::measure_margins(o);
        }
        // The numbers as margins.json has them (one writer), the response as arrays.
        py::dict response;
        for (const afsmc::io::ChannelLoop& c : r.channels)
          response[py::str(c.channel)] = py::make_tuple(
              py::array_t<double>(static_cast<py::ssize_t>(c.omega.size()), c.omega.data()),
              py::array_t<std::complex<double>>(static_cast<py::ssize_t>(c.loop.size()),
                                                c.loop.data()));
        return py::make_tuple(afsmc::io::margins_json(r), response);
      },
      py::arg("file"), py::arg("sets"), py::arg("record_s"), py::arg("frequencies"),
      py::arg("amplitude"));
  m.attr("__version__") = AFSMC_VERSION;
}
