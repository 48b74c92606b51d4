//! fdyn._fdyn: the compiled part of the Python module (pybind11). The friendly layer (Result,
//! run_many's error handling, the environment class) is python/fdyn/*.py; this file binds the
//! C++ entry points the command line uses, so results are the CLI's bit for bit:
//!   run       = load_scenario + simulate + run_summary (apps/fdyn/run_output.cpp), as `fdyn run`;
//!   trim      = the vehicle type's trim specification, as `fdyn trim`;
//!   linearize = its trim and linearization chart, as `fdyn linearize`;
//!   Simulation = sim/stepper (the run loop advanced from outside).
//! Long computations release the GIL; batches run on a C++ thread pool.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "fdyn/analysis/modes.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/output/output.hpp"
#include "fdyn/analysis/trim_spec.hpp"
#include "fdyn/sim/scenario.hpp"
#include "fdyn/sim/stepper.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/sim/study.hpp"
#include "run_output.hpp"

namespace py = pybind11;
using namespace fdyn;

namespace {

// ---- overrides: Python values -> YAML nodes, set at dotted paths of a parsed file ----------

YAML::Node to_yaml(const py::handle& v, const std::string& where) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(std::to_string(v.cast<long long>()));
  const bool container = py::isinstance<py::str>(v) || py::isinstance<py::dict>(v) || py::isinstance<py::list>(v) ||
                         py::isinstance<py::tuple>(v) || py::isinstance<py::array>(v);
  if (py::isinstance<py::float_>(v) || (!container && py::hasattr(v, "__float__"))) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v.cast<double>());
    return YAML::Node(std::string(buf));
  }
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node m(YAML::NodeType::Map);
    for (auto [k, val] : v.cast<py::dict>()) m[py::str(k).cast<std::string>()] = to_yaml(val, where);
    return m;
  }
  if (py::isinstance<py::array>(v)) return to_yaml(v.attr("tolist")(), where);
  if (py::isinstance<py::sequence>(v)) {
    YAML::Node s(YAML::NodeType::Sequence);
    for (auto item : v.cast<py::sequence>()) s.push_back(to_yaml(item, where));
    return s;
  }
  throw InputError("overrides: field '" + where + "': expected a number, string, bool, list or dict, got " +
                   py::str(py::type::of(v)).cast<std::string>());
}

using Overrides = std::vector<std::pair<std::string, YAML::Node>>;

Overrides read_overrides(const py::object& o) {
  Overrides out;
  if (o.is_none()) return out;
  if (!py::isinstance<py::dict>(o)) throw InputError("overrides: expected a dict {\"field.path\": value}");
  for (auto [k, v] : o.cast<py::dict>()) {
    const std::string key = py::str(k).cast<std::string>();
    out.emplace_back(key, to_yaml(v, key));
  }
  return out;
}

// Sets `value` at the dotted `path` ("initial.position_g", "metrics.0.max") of a parsed file.
// YAML::Node has reference semantics: the copy shares the tree that ConfigNode holds.
void apply_override(const ConfigNode& root, const std::string& path, const YAML::Node& value) {
  YAML::Node cur = root.raw();
  std::size_t start = 0;
  std::string done;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw InputError(root.file().string() + ": overrides: '" + path + "' is not a dotted field path");
    const bool last = dot == std::string::npos;
    if (cur.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(key.c_str(), &end, 10);
      if (!end || *end != '\0' || idx < 0 || static_cast<std::size_t>(idx) >= cur.size())
        throw InputError(root.file().string() + ": overrides: field '" + done + "' is a list of " +
                         std::to_string(cur.size()) + " items; expected an index in 0.." +
                         std::to_string(static_cast<long>(cur.size()) - 1) + ", got '" + key + "'");
      if (last) {
        cur[static_cast<std::size_t>(idx)] = value;
        return;
      }
      YAML::Node next = cur[static_cast<std::size_t>(idx)];
      cur.reset(next);
    } else {
      if (!cur.IsMap() && !cur.IsNull())
        throw InputError(root.file().string() + ": overrides: field '" + done + "' is a value, not a mapping; cannot set '" +
                         path + "'");
      if (last) {
        cur[key] = value;
        return;
      }
      if (!cur[key] || cur[key].IsNull()) cur[key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[key];
      cur.reset(next);
    }
    done += (done.empty() ? "" : ".") + key;
    start = dot + 1;
  }
}

ConfigNode load_with_overrides(const std::filesystem::path& file, const Overrides& ov) {
  ConfigNode root = ConfigNode::load_file(file);
  for (const auto& [k, v] : ov) apply_override(root, k, v);
  return root;
}

Scenario load_scenario_file(const std::filesystem::path& file, const Overrides& ov) {
  const ConfigNode root = load_with_overrides(file, ov);
  if (root.has("study"))
    throw InputError(file.string() + ": a study file ('" + root["study"].string() +
                     "'); fdyn.run runs scenario files, run studies with the command line (fdyn run)");
  return load_scenario(root, model_registry());
}

// ---- one run: what `fdyn run` computes (the files only when asked) ----------------------

struct RunOut {
  History history;
  std::string summary_json;
};

struct Cancel {
  std::atomic<bool> flag{false};
};

RunOut run_one(const std::filesystem::path& file, const Overrides& ov, const std::string& out_dir,
               const std::atomic<bool>* cancel) {
  const Scenario s = load_scenario_file(file, ov);
  RunHooks hooks;
  hooks.cancel = cancel;
  RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run, hooks);
  if (r.interrupted) throw std::runtime_error("interrupted");
  const nlohmann::json summary = cli::run_summary(s, r);
  if (!out_dir.empty()) {
    OutputDir out{std::filesystem::path(out_dir)};
    cli::write_run_files(out, s, r, summary);
    out.commit();
  }
  return {std::move(r.history), summary.dump()};
}

py::tuple to_python(RunOut&& r) {
  const History& h = r.history;
  py::list names, units, descriptions;
  for (const auto& c : h.columns) {
    names.append(c.name);
    units.append(c.unit);
    descriptions.append(c.description);
  }
  const auto rows = static_cast<py::ssize_t>(h.rows()), cols = static_cast<py::ssize_t>(h.cols());
  auto* data = new std::vector<double>(std::move(r.history.data));  // owned by the array, no copy
  py::capsule owner(data, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  py::array_t<double> arr({rows, cols}, {cols * static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                          data->data(), owner);
  return py::make_tuple(names, units, descriptions, arr, r.summary_json);
}

// Waits for `done()` while checking for Ctrl-C every 100 ms (the GIL is released meanwhile).
template <class Done>
bool wait_interruptible(Done done, std::atomic<bool>& cancel, std::mutex& m, std::condition_variable& cv) {
  bool interrupted = false;
  std::unique_lock lk(m);
  while (!done()) {
    cv.wait_for(lk, std::chrono::milliseconds(100));
    lk.unlock();
    {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        cancel = true;
        interrupted = true;
      }
    }
    lk.lock();
  }
  return interrupted;
}

// A fixed pool of worker threads running index ranges (dynamic: each worker takes the next index).
class ThreadPool {
 public:
  explicit ThreadPool(unsigned n) {
    for (unsigned i = 0; i < n; ++i) workers_.emplace_back([this] { loop(); });
  }
  ~ThreadPool() {
    {
      std::lock_guard lk(m_);
      quit_ = true;
    }
    cv_.notify_all();
    for (auto& w : workers_) w.join();
  }
  unsigned size() const { return static_cast<unsigned>(workers_.size()); }
  //! Runs fn(i) for i in [0, n) on the workers and the calling thread; returns when all are done.
  void parallel_for(std::size_t n, const std::function<void(std::size_t)>& fn) {
    {
      std::lock_guard lk(m_);
      fn_ = &fn;
      n_ = n;
      next_ = 0;
      active_ = static_cast<unsigned>(workers_.size());
      ++generation_;
    }
    cv_.notify_all();
    work();
    std::unique_lock lk(m_);
    done_cv_.wait(lk, [this] { return active_ == 0; });
    fn_ = nullptr;
  }

 private:
  void work() {
    for (std::size_t i; (i = next_.fetch_add(1)) < n_;) (*fn_)(i);
  }
  void loop() {
    unsigned long seen = 0;
    while (true) {
      {
        std::unique_lock lk(m_);
        cv_.wait(lk, [&] { return quit_ || generation_ != seen; });
        if (quit_) return;
        seen = generation_;
      }
      work();
      std::lock_guard lk(m_);
      if (--active_ == 0) done_cv_.notify_all();
    }
  }
  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable cv_, done_cv_;
  const std::function<void(std::size_t)>* fn_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  unsigned active_ = 0;
  unsigned long generation_ = 0;
  bool quit_ = false;
};

unsigned thread_count(int threads, std::size_t jobs) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned n = threads > 0 ? static_cast<unsigned>(threads) : hw;
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(n, jobs)));
}

// ---- error kinds carried out of worker threads --------------------------------------------
// (kind, message): "input" -> fdyn.InputError, "numerical" -> fdyn.NumericalError, "io" -> OSError-like fdyn.Error
py::tuple error_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    return py::make_tuple("input", x.what());
  } catch (const NumericalError& x) {
    return py::make_tuple("numerical", x.what());
  } catch (const std::exception& x) {
    return py::make_tuple("error", x.what());
  }
}

// ---- vehicles ---------------------------------------------------------------------------

py::list signals(const std::vector<Signal>& s) {
  py::list l;
  for (const auto& x : s) l.append(py::make_tuple(x.name, x.unit, x.description));
  return l;
}

struct PyVehicle {
  std::string file;
  VehiclePtr v;
};

//! The keyword conditions of `Vehicle.trim(**conditions)` as a trim-condition mapping (the keys,
//! rules and units of `fdyn trim` and of a scenario's `initial: {trim: ...}`).
ConfigNode condition_node(const py::dict& conditions) {
  YAML::Node m(YAML::NodeType::Map);
  for (auto [k, v] : conditions) {
    const std::string key = py::str(k).cast<std::string>();
    m[key] = to_yaml(v, key);
  }
  YAML::Emitter e;
  e << YAML::Flow << m;
  return ConfigNode::parse_string(conditions.empty() ? std::string("{}") : std::string(e.c_str()), "trim conditions");
}

py::dict trim_dict(const VehicleTrim& r) {
  py::dict d;
  d["x"] = r.x;
  d["u"] = r.u;
  d["converged"] = r.converged;
  d["within_limits"] = r.within_limits;
  d["status"] = r.status;
  d["message"] = r.message;
  d["residual"] = r.residual_norm;
  d["iterations"] = r.iterations;
  d["json"] = r.json.dump();
  return d;
}

// ---- the stepping API ----------------------------------------------------------------------

struct PySimulation {
  std::unique_ptr<Stepper> stepper;
  double t0 = 0.0, duration = 0.0, output_period = 0.0;
  Vec x0, u0;
  std::string name;
};

PySimulation sim_from_scenario(const std::filesystem::path& file, const Overrides& ov, bool controllers) {
  Scenario s = load_scenario_file(file, ov);
  PySimulation p;
  p.stepper = std::make_unique<Stepper>(s.vehicle, s.environment,
                                        controllers ? s.controllers : std::vector<std::shared_ptr<const Controller>>{},
                                        s.run.integrator, s.run.stop_below_height);
  p.stepper->use_run_settings(s.run);
  p.t0 = s.run.t0;
  p.duration = s.run.duration;
  p.output_period = s.run.output_period;
  p.x0 = s.x0;
  p.u0 = s.u0;
  p.name = s.name;
  p.stepper->reset(p.t0, p.x0, p.u0);
  return p;
}

PySimulation sim_from_vehicle(const PyVehicle& pv, const py::object& x0, const py::object& u0, const py::object& initial,
                              const py::object& environment, const py::object& integrator, double t0) {
  auto node = [](const py::object& o, const char* what) {
    YAML::Emitter e;
    e << YAML::Flow << to_yaml(o, what);
    return ConfigNode::parse_string(e.c_str(), what);
  };
  Environment env = environment.is_none() ? Environment{} : read_environment(node(environment, "environment"));
  IntegratorSettings is = integrator.is_none() ? IntegratorSettings{} : read_integrator(node(integrator, "integrator"));
  PySimulation p;
  p.t0 = t0;
  p.output_period = 0.02;  // the scenario default (50 Hz)
  p.name = pv.v->name();
  if (!x0.is_none()) p.x0 = x0.cast<Vec>();
  else {
    InitialCondition ic;
    if (!initial.is_none()) ic = read_initial_condition(node(initial, "initial"));
    p.x0 = pv.v->initial_state(ic, env);
  }
  p.u0 = u0.is_none() ? pv.v->default_input() : u0.cast<Vec>();
  p.stepper = std::make_unique<Stepper>(pv.v, std::move(env), std::vector<std::shared_ptr<const Controller>>{}, is);
  p.stepper->reset(p.t0, p.x0, p.u0);
  return p;
}

Vec inputs_from(const Stepper& st, const py::object& inputs) {
  if (py::isinstance<py::dict>(inputs)) {
    Vec u = st.inputs();
    for (auto [k, v] : inputs.cast<py::dict>()) {
      const std::string n = py::str(k).cast<std::string>();
      const int i = st.vehicle().input_index(n);
      if (i < 0) {
        std::string list;
        for (const auto& s : st.vehicle().inputs()) list += (list.empty() ? "" : ", ") + s.name;
        throw InputError("inputs: unknown input '" + n + "' of vehicle '" + st.vehicle().name() + "' (inputs: " + list + ")");
      }
      u[i] = v.cast<double>();
    }
    return u;
  }
  return inputs.cast<Vec>();
}

struct PyBatch {
  std::vector<std::shared_ptr<PySimulation>> sims;
  std::unique_ptr<ThreadPool> pool;
};

// Runs fn(i) for each simulation with the GIL released; raises the first failure (lowest index).
void batch_for(PyBatch& b, const std::function<void(std::size_t)>& fn) {
  std::vector<std::exception_ptr> err(b.sims.size());
  {
    py::gil_scoped_release nogil;
    b.pool->parallel_for(b.sims.size(), [&](std::size_t i) {
      try {
        fn(i);
      } catch (...) {
        err[i] = std::current_exception();
      }
    });
  }
  for (std::size_t i = 0; i < err.size(); ++i)
    if (err[i]) {
      try {
        std::rethrow_exception(err[i]);
      } catch (const InputError& e) {
        throw InputError("simulation " + std::to_string(i) + ": " + e.what());
      } catch (const NumericalError& e) {
        throw NumericalError("simulation " + std::to_string(i) + ": " + e.what());
      }
    }
}

template <class Get>
py::array_t<double> stack(const PyBatch& b, std::size_t width, Get get) {
  py::array_t<double> a({static_cast<py::ssize_t>(b.sims.size()), static_cast<py::ssize_t>(width)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < b.sims.size(); ++i) {
    const Vec& v = get(*b.sims[i]->stepper);
    for (std::size_t j = 0; j < width; ++j) m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = v[static_cast<Eigen::Index>(j)];
  }
  return a;
}

}  // namespace

PYBIND11_MODULE(_fdyn, m) {
  m.doc() = "fdyn's compiled core (use the fdyn package, not this module directly).";
  m.attr("version") = FDYN_VERSION;

  auto& input_error = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  auto& numerical_error = py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  input_error.attr("__doc__") = "Bad input: a file, field or argument with a wrong value (exit code 2 at the command line).";
  numerical_error.attr("__doc__") = "A numerical failure: divergence, trim not found (exit code 3 at the command line).";

  m.def(
      "run",
      [](const std::filesystem::path& file, const py::object& overrides, const std::string& out) {
        const Overrides ov = read_overrides(overrides);
        Cancel cancel;
        std::exception_ptr err;
        std::optional<RunOut> r;
        std::mutex mx;
        std::condition_variable cv;
        bool done = false;
        bool interrupted = false;
        {
          py::gil_scoped_release nogil;
          std::thread worker([&] {
            try {
              r = run_one(file, ov, out, &cancel.flag);
            } catch (...) {
              err = std::current_exception();
            }
            std::lock_guard lk(mx);
            done = true;
            cv.notify_all();
          });
          interrupted = wait_interruptible([&] { return done; }, cancel.flag, mx, cv);
          worker.join();
        }
        if (interrupted) throw py::error_already_set();
        if (err) std::rethrow_exception(err);
        return to_python(std::move(*r));
      },
      py::arg("file"), py::arg("overrides") = py::none(), py::arg("out") = "");

  m.def(
      "run_many",
      [](const std::vector<std::filesystem::path>& files, const std::vector<py::object>& overrides, int threads,
         const std::vector<std::string>& outs) {
        std::vector<Overrides> ov;
        for (const auto& o : overrides) ov.push_back(read_overrides(o));
        const std::size_t n = files.size();
        std::vector<std::optional<RunOut>> res(n);
        std::vector<std::exception_ptr> err(n);
        Cancel cancel;
        std::mutex mx;
        std::condition_variable cv;
        std::atomic<std::size_t> next{0};
        std::size_t finished = 0;
        bool interrupted = false;
        {
          py::gil_scoped_release nogil;
          const unsigned nt = thread_count(threads, n);
          std::vector<std::thread> pool;
          for (unsigned k = 0; k < nt; ++k)
            pool.emplace_back([&] {
              for (std::size_t i; (i = next.fetch_add(1)) < n;) {
                if (!cancel.flag.load()) {
                  try {
                    res[i] = run_one(files[i], ov[i], outs.empty() ? std::string() : outs[i], &cancel.flag);
                  } catch (...) {
                    err[i] = std::current_exception();
                  }
                }
                std::lock_guard lk(mx);
                ++finished;
                cv.notify_all();
              }
            });
          interrupted = wait_interruptible([&] { return finished == n; }, cancel.flag, mx, cv);
          for (auto& t : pool) t.join();
        }
        if (interrupted) throw py::error_already_set();
        py::list out;
        for (std::size_t i = 0; i < n; ++i) out.append(err[i] ? py::object(error_of(err[i])) : py::object(to_python(std::move(*res[i]))));
        return out;
      },
      py::arg("files"), py::arg("overrides"), py::arg("threads") = 0, py::arg("outs") = std::vector<std::string>{});

  // ---- vehicles ----
  py::class_<PyVehicle, std::shared_ptr<PyVehicle>>(m, "Vehicle")
      .def_readonly("file", &PyVehicle::file)
      .def_property_readonly("name", [](const PyVehicle& v) { return v.v->name(); })
      .def_property_readonly("type", [](const PyVehicle& v) { return v.v->type(); })
      .def_property_readonly("states", [](const PyVehicle& v) { return signals(v.v->states()); })
      .def_property_readonly("inputs", [](const PyVehicle& v) { return signals(v.v->inputs()); })
      .def_property_readonly("outputs", [](const PyVehicle& v) { return signals(v.v->outputs()); })
      .def("default_input", [](const PyVehicle& v) { return v.v->default_input(); })
      .def(
          "derivatives",
          [](const PyVehicle& v, const Vec& x, const Vec& u, double t) {
            if (x.size() != static_cast<Eigen::Index>(v.v->states().size()) || u.size() != static_cast<Eigen::Index>(v.v->inputs().size()))
              throw InputError("derivatives: expected " + std::to_string(v.v->states().size()) + " states and " +
                               std::to_string(v.v->inputs().size()) + " inputs");
            Vec xd(x.size());
            v.v->derivatives(t, x, u, Environment{}, xd);
            return xd;
          },
          py::arg("x"), py::arg("u"), py::arg("t") = 0.0)
      .def(
          "output",
          [](const PyVehicle& v, const Vec& x, const Vec& u, double t) {
            if (x.size() != static_cast<Eigen::Index>(v.v->states().size()) || u.size() != static_cast<Eigen::Index>(v.v->inputs().size()))
              throw InputError("output: expected " + std::to_string(v.v->states().size()) + " states and " +
                               std::to_string(v.v->inputs().size()) + " inputs");
            Vec y(static_cast<Eigen::Index>(v.v->outputs().size()));
            v.v->output(t, x, u, Environment{}, y);
            return y;
          },
          py::arg("x"), py::arg("u"), py::arg("t") = 0.0)
      .def(
          "trim",
          [](const PyVehicle& pv, const std::string& load_form, const py::dict& conditions) {
            const TrimSpecification& spec = trim_specification(*pv.v);  // InputError as `fdyn trim`
            const ConfigNode cond = condition_node(conditions);
            TrimRequest req;
            req.load_form = load_form;
            VehicleTrim r;
            {
              py::gil_scoped_release nogil;
              r = spec.trim(*pv.v, Environment{}, cond, req);
            }
            return trim_dict(r);
          },
          py::arg("load_form"), py::arg("conditions"))
      .def(
          "linearize",
          [](const PyVehicle& pv, const py::dict& conditions, const std::vector<std::string>& outputs, bool rigid, double step) {
            const TrimSpecification& spec = trim_specification(*pv.v);
            const ConfigNode cond = condition_node(conditions);
            if (!(step > 1e-12 && step < 1e-1)) throw InputError("step: expected a relative step in (1e-12, 0.1)");
            LinearizeRequest o;
            o.relative_step = step;
            o.rigid = rigid;
            o.outputs = outputs;
            for (const auto& name : o.outputs)
              if (pv.v->output_index(name) < 0) throw InputError("outputs: unknown output '" + name + "'");
            TrimRequest req;
            req.load_form = spec.linearization_load_form();
            LinearModel lm;
            VehicleTrim r;
            std::vector<Mode> md;
            std::vector<std::string> names;
            {
              py::gil_scoped_release nogil;
              r = spec.trim(*pv.v, Environment{}, cond, req);
              if (!r.converged) throw NumericalError(r.message);
              const Vehicle& v = r.vehicle ? *r.vehicle : *pv.v;
              lm = spec.linearize(v, r, o);
              md = modes(lm.A, lm.states, spec.modal_scales(v, lm));
              names = airplane_mode_names(md, lm.states);
            }
            py::dict d;
            d["A"] = lm.A;
            d["B"] = lm.B;
            d["C"] = lm.C;
            d["D"] = lm.D;
            d["states"] = signals(lm.states);
            d["inputs"] = signals(lm.inputs);
            d["outputs"] = signals(lm.outputs);
            d["x"] = lm.x;
            d["u"] = lm.u;
            d["trim"] = trim_dict(r);
            nlohmann::json j = to_json(lm);
            j["modes"] = to_json(md);
            for (std::size_t k = 0; k < md.size(); ++k)
              if (!names[k].empty()) j["modes"][k]["mode"] = names[k];
            d["json"] = j.dump();
            return d;
          },
          py::arg("conditions"), py::arg("outputs"), py::arg("rigid"), py::arg("step"));

  m.def(
      "load_vehicle",
      [](const std::string& file) {
        auto v = std::make_shared<PyVehicle>();
        v->file = file;
        v->v = load_vehicle(std::filesystem::path(file));
        return v;
      },
      py::arg("file"));

  // ---- stepping ----
  py::class_<PySimulation, std::shared_ptr<PySimulation>>(m, "Simulation")
      .def_readonly("t0", &PySimulation::t0)
      .def_readonly("duration", &PySimulation::duration)
      .def_readonly("output_period", &PySimulation::output_period)
      .def_readonly("name", &PySimulation::name)
      .def_readonly("x0", &PySimulation::x0)
      .def_readonly("u0", &PySimulation::u0)
      .def_property_readonly("t", [](const PySimulation& s) { return s.stepper->t(); })
      .def_property_readonly("state", [](const PySimulation& s) { return s.stepper->state(); })
      .def_property_readonly("inputs", [](const PySimulation& s) { return s.stepper->inputs(); })
      .def_property_readonly("outputs", [](PySimulation& s) { return Vec(s.stepper->outputs()); })
      .def_property_readonly("controller_outputs",
                             [](const PySimulation& s) {
                               py::dict d;
                               for (std::size_t c = 0; c < s.stepper->controllers().size(); ++c) {
                                 const Vec y = s.stepper->controller_outputs(c);
                                 const auto& sig = s.stepper->controllers()[c]->outputs();
                                 for (std::size_t i = 0; i < sig.size(); ++i) d[py::str(sig[i].name)] = y[static_cast<Eigen::Index>(i)];
                               }
                               return d;
                             })
      .def_property_readonly("stopped", [](const PySimulation& s) { return s.stepper->stopped(); })
      .def_property_readonly("stop_reason", [](const PySimulation& s) { return s.stepper->stop_reason(); })
      .def_property_readonly("state_signals", [](const PySimulation& s) { return signals(s.stepper->vehicle().states()); })
      .def_property_readonly("input_signals", [](const PySimulation& s) { return signals(s.stepper->vehicle().inputs()); })
      .def_property_readonly("output_signals", [](const PySimulation& s) { return signals(s.stepper->vehicle().outputs()); })
      .def_property_readonly("steps", [](const PySimulation& s) { return s.stepper->stats().steps; })
      .def(
          "reset",
          [](PySimulation& s, const py::object& x0, const py::object& u0, const py::object& t0) {
            const Vec x = x0.is_none() ? s.x0 : x0.cast<Vec>();
            const Vec u = u0.is_none() ? s.u0 : u0.cast<Vec>();
            s.stepper->reset(t0.is_none() ? s.t0 : t0.cast<double>(), x, u);
          },
          py::arg("x0") = py::none(), py::arg("u0") = py::none(), py::arg("t0") = py::none())
      .def("set_inputs", [](PySimulation& s, const py::object& u) { s.stepper->set_inputs(inputs_from(*s.stepper, u)); })
      .def(
          "advance_to",
          [](PySimulation& s, double t1) {
            py::gil_scoped_release nogil;
            return s.stepper->advance_to(t1);
          },
          py::arg("t"));

  m.def(
      "simulation_from_scenario",
      [](const std::filesystem::path& file, const py::object& overrides, bool controllers) {
        const Overrides ov = read_overrides(overrides);
        py::gil_scoped_release nogil;
        return std::make_shared<PySimulation>(sim_from_scenario(file, ov, controllers));
      },
      py::arg("file"), py::arg("overrides") = py::none(), py::arg("controllers") = true);
  m.def(
      "simulation_from_vehicle",
      [](const PyVehicle& v, const py::object& x0, const py::object& u0, const py::object& initial,
         const py::object& environment, const py::object& integrator, double t0) {
        return std::make_shared<PySimulation>(sim_from_vehicle(v, x0, u0, initial, environment, integrator, t0));
      },
      py::arg("vehicle"), py::arg("x0") = py::none(), py::arg("u0") = py::none(), py::arg("initial") = py::none(),
      py::arg("environment") = py::none(), py::arg("integrator") = py::none(), py::arg("t0") = 0.0);

  py::class_<PyBatch, std::shared_ptr<PyBatch>>(m, "Batch")
      .def(py::init([](std::vector<std::shared_ptr<PySimulation>> sims, int threads) {
             if (sims.empty()) throw InputError("BatchSimulation: expected at least one simulation");
             for (const auto& s : sims) {
               const Vehicle& a = sims[0]->stepper->vehicle();
               const Vehicle& v = s->stepper->vehicle();
               if (v.states().size() != a.states().size() || v.inputs().size() != a.inputs().size() ||
                   v.outputs().size() != a.outputs().size())
                 throw InputError("BatchSimulation: every simulation needs the same number of states, inputs and outputs ('" +
                                  v.name() + "' differs from '" + a.name() + "')");
             }
             auto b = std::make_shared<PyBatch>();
             b->sims = std::move(sims);
             const unsigned nt = thread_count(threads, b->sims.size());
             b->pool = std::make_unique<ThreadPool>(nt - 1);  // the calling thread works too
             return b;
           }),
           py::arg("sims"), py::arg("threads") = 0)
      .def_property_readonly("threads", [](const PyBatch& b) { return b.pool->size() + 1; })
      .def("__len__", [](const PyBatch& b) { return b.sims.size(); })
      .def_readonly("simulations", &PyBatch::sims)
      .def(
          "step",
          [](PyBatch& b, const py::object& inputs, double dt) {
            const std::size_t n = b.sims.size();
            std::vector<Vec> u;
            if (!inputs.is_none()) {
              const auto a = inputs.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
              const std::size_t nu = b.sims[0]->stepper->inputs().size();
              if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != n || static_cast<std::size_t>(a.shape(1)) != nu)
                throw InputError("BatchSimulation.step: inputs: expected an array of shape (" + std::to_string(n) + ", " +
                                 std::to_string(nu) + ")");
              const auto r = a.unchecked<2>();
              for (std::size_t i = 0; i < n; ++i) {
                Vec ui(static_cast<Eigen::Index>(nu));
                for (std::size_t j = 0; j < nu; ++j) ui[static_cast<Eigen::Index>(j)] = r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j));
                u.push_back(std::move(ui));
              }
            }
            if (!(dt >= 0)) throw InputError("BatchSimulation.step: dt: expected a time step >= 0 s");
            std::vector<char> running(n);
            batch_for(b, [&](std::size_t i) {
              Stepper& st = *b.sims[i]->stepper;
              if (!u.empty()) st.set_inputs(u[i]);
              running[i] = st.advance_to(st.t() + dt);
            });
            py::array_t<bool> out(static_cast<py::ssize_t>(n));
            for (std::size_t i = 0; i < n; ++i) out.mutable_at(static_cast<py::ssize_t>(i)) = running[i] != 0;
            return out;
          },
          py::arg("inputs"), py::arg("dt"))
      .def("reset",
           [](PyBatch& b) {
             batch_for(b, [&](std::size_t i) {
               PySimulation& s = *b.sims[i];
               s.stepper->reset(s.t0, s.x0, s.u0);
             });
           })
      .def_property_readonly("t",
                             [](const PyBatch& b) {
                               py::array_t<double> a(static_cast<py::ssize_t>(b.sims.size()));
                               for (std::size_t i = 0; i < b.sims.size(); ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = b.sims[i]->stepper->t();
                               return a;
                             })
      .def_property_readonly("states",
                             [](const PyBatch& b) {
                               return stack(b, b.sims[0]->stepper->state().size(), [](const Stepper& s) -> const Vec& { return s.state(); });
                             })
      .def_property_readonly("outputs", [](PyBatch& b) {
        std::vector<Vec> ys(b.sims.size());
        batch_for(b, [&](std::size_t i) { ys[i] = b.sims[i]->stepper->outputs(); });
        std::size_t k = 0;
        return stack(b, ys[0].size(), [&](const Stepper&) -> const Vec& { return ys[k++]; });
      });
}
