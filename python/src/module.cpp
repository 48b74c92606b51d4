//! fdyn._fdyn: the compiled part of the Python module (pybind11). The friendly layer (Result,
//! run_many's error handling, the environment class) is python/fdyn/*.py; this file binds the
//! C++ entry points the command line uses, so results are the CLI's bit for bit:
//!   run       = load_scenario + simulate + run_summary (apps/fdyn/run_output.cpp), as `fdyn run`;
//!   trim      = the vehicle type's trim specification, as `fdyn trim`;
//!   linearize = its trim and linearization chart, as `fdyn linearize`;
//!   Simulation = sim/stepper (the run loop advanced from outside).
//! Long computations release the GIL; batches run on a C++ thread pool. The parts: convert.cpp
//! (Python values to inputs), run.cpp, vehicle.cpp, stepping.cpp; bindings.hpp declares them.
#include "bindings.hpp"

using namespace fdyn;
using namespace fdyn::py_binding;

PYBIND11_MODULE(_fdyn, m) {
  m.doc() = "fdyn's compiled core (use the fdyn package, not this module directly).";
  m.attr("version") = FDYN_VERSION;

  auto& input_error = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  auto& numerical_error = py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  input_error.attr("__doc__") = "Bad input: a file, field or argument with a wrong value (exit code 2 at the command line).";
  numerical_error.attr("__doc__") = "A numerical failure: divergence, trim not found (exit code 3 at the command line).";

  bind_run(m);
  bind_vehicle(m);
  bind_stepping(m);
}
