//! fdyn.run and fdyn.run_many: what `fdyn run` computes (the files only when asked), on a
//! worker thread or a pool of them with the GIL released; Ctrl-C stops them.
#include "bindings.hpp"
#include "run_output.hpp"

namespace fdyn::py_binding {

namespace {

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
}  // namespace

void bind_run(py::module_& m) {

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

}

}  // namespace fdyn::py_binding
