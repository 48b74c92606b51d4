//! `fdyn rotor ROTOR_FILE`: isolated-rotor performance sweeps (hover: collective; forward flight:
//! advance ratio and shaft angle), table to stdout, optional JSON with every point.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "fdyn/io/config.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/output/output.hpp"
#include "run_output.hpp"
#include "fdyn/rotor/rotor.hpp"

namespace fdyn::cli {

namespace {
struct RotorArgs {
  std::string file, json, inflow, form;
  // Every number is text here and read by parse_option_number (finite, in range, like a file value).
  std::vector<std::string> collective{"0", "16", "2"};  // deg: from, to, step
  std::vector<std::string> mu;                          // from, to, step (forward flight)
  std::vector<std::string> shaft{"0", "0", "1"};        // deg (disk angle of attack, > 0 tilted forward into the flow)
  std::string rpm, density = "1.225";
};

int run(const RotorArgs& a) {
  // Every option is checked before the file is read and before any table line is printed.
  const auto colls = parse_option_range("--collective", a.collective, Dim::none, -90.0, 90.0);
  const auto mus = a.mu.empty() ? std::vector<double>{0.0} : parse_option_range("--mu", a.mu, Dim::none, 0.0, 1.0);
  const auto shafts = parse_option_range("--shaft-angle", a.shaft, Dim::none, -89.9, 89.9);
  const double density = parse_option_number("--density", a.density, Dim::density, 1e-6, 5.0);
  double rpm_omega = 0.0;  // rad/s; 0 = the file's speed
  if (!a.rpm.empty()) {
    char* end = nullptr;
    (void)std::strtod(a.rpm.c_str(), &end);
    const bool bare = end != a.rpm.c_str() && end && *end == '\0';  // a bare number is in rpm
    rpm_omega = parse_option_number("--rpm", bare ? a.rpm + " rpm" : a.rpm, Dim::rotor_speed, 1.0 * 2.0 * kPi / 60.0, 1e4);
  }
  if (colls.size() * mus.size() * shafts.size() > 100000)
    throw InputError("--collective x --mu x --shaft-angle: more than 100000 points in the sweep");
  check_output_files({{"--json", a.json}}, {a.file});
  std::optional<InflowModel> inflow;
  std::optional<LoadForm> form;
  try {
    if (!a.inflow.empty()) inflow = inflow_model_from_string(a.inflow);
    if (!a.form.empty()) form = load_form_from_string(a.form);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  RotorModel m0 = RotorModel::load(a.file);
  RotorOptions o = m0.params().options;
  if (inflow) o.inflow = *inflow;
  if (form) o.load_form = *form;
  const RotorModel m = m0.with_options(o);
  const double omega = rpm_omega > 0.0 ? rpm_omega : m.params().omega_nominal;
  const double R = m.params().radius, vt = omega * R, sigma = m.solidity();
  std::printf("# rotor %s: R = %.3f m, N = %d, sigma = %.4f, Omega = %.2f rad/s (%.0f rpm), rho = %.4f kg/m^3\n",
              m.params().name.c_str(), R, m.params().n_blades, sigma, omega, omega * 60 / (2 * kPi), density);
  std::printf("# inflow %s, load form %s, Lock number %.2f, nu_beta^2 = %.4f\n", to_string(o.inflow),
              to_string(o.load_form), m.inertia().lock_number, m.flap_nu2(omega));
  std::printf("%8s %8s %8s %9s %10s %8s %7s %8s %7s %7s %7s %10s %9s\n", "mu", "shaft", "coll", "CT", "CQ",
              "CT/sig", "FM", "lambda", "a0", "a1", "b1", "T[N]", "P[kW]");
  nlohmann::json pts = nlohmann::json::array();
  int failures = 0;
  for (double mu : mus)
    for (double sh : shafts)
      for (double c : colls) {
        RotorInput in;
        in.omega = omega;
        in.density = density;
        if (interrupted()) {
          std::fflush(stdout);
          std::cerr << "fdyn rotor: interrupted; nothing written\n";
          return kInterrupted;
        }
        in.collective = deg2rad(c);
        in.specific_force_s = Vec3(0.0, kStandardGravity, 0.0);
        const double al = deg2rad(sh), V = mu * vt;
        // Disk angle of attack alpha > 0 (tilted forward): the hub moves up along the shaft, eq. 10.
        in.v_air_s = Vec3(V, V * std::tan(al), 0.0);
        RotorSteadyResult r;
        try {
          r = solve_steady(m, in);
        } catch (const NumericalError& e) {
          ++failures;
          std::printf("%8.3f %8.2f %8.2f  (no steady solution: %s)\n", mu, sh, c, e.what());
          continue;
        }
        const auto& L = r.loads;
        const double fm = (mu == 0.0 && L.ct > 0 && L.cq > 0) ? std::pow(L.ct, 1.5) / std::sqrt(2.0) / L.cq : NAN;
        std::printf("%8.3f %8.2f %8.2f %9.6f %10.7f %8.4f %7.3f %8.5f %7.3f %7.3f %7.3f %10.1f %9.2f\n", mu, sh, c,
                    L.ct, L.cq, L.ct / sigma, fm, L.lambda, rad2deg(L.a0), rad2deg(L.a1), rad2deg(L.b1), L.thrust,
                    L.power / 1000.0);
        pts.push_back({{"mu", mu}, {"shaft_angle_deg", sh}, {"collective_deg", c}, {"CT", L.ct}, {"CQ", L.cq},
                       {"CP", L.cq}, {"CT_over_sigma", L.ct / sigma}, {"FM", std::isnan(fm) ? nlohmann::json() : nlohmann::json(fm)},
                       {"lambda", L.lambda}, {"lambda_i", L.lambda_i}, {"a0_deg", rad2deg(L.a0)},
                       {"a1_deg", rad2deg(L.a1)}, {"b1_deg", rad2deg(L.b1)}, {"thrust_N", L.thrust},
                       {"torque_Nm", L.torque}, {"power_W", L.power}, {"H_N", L.h_force}, {"S_N", L.side_force},
                       {"force_shaft_N", {L.force_s.x(), L.force_s.y(), L.force_s.z()}},
                       {"moment_shaft_Nm", {L.moment_s.x(), L.moment_s.y(), L.moment_s.z()}}});
      }
  // A sweep with a point that did not converge is a failed result: nothing is written (exit 3),
  // the same rule as every other command (docs/testing.md, "Failed results").
  if (!a.json.empty() && failures == 0) {
    nlohmann::json j = {{"rotor", m.params().name}, {"file", a.file}, {"radius_m", R}, {"blades", m.params().n_blades},
                        {"solidity", sigma}, {"omega_rad_s", omega}, {"density_kg_m3", density},
                        {"inflow", to_string(o.inflow)}, {"load_form", to_string(o.load_form)},
                        {"axes", "shaft axes: Y along the shaft (thrust), X forward, Z right; SI"}, {"points", pts}};
    write_file_atomic(a.json, j.dump(2) + "\n");
  }
  if (failures && !a.json.empty()) std::cerr << "fdyn rotor: " << failures << " point(s) without a steady solution; " << a.json << " not written\n";
  return failures ? kNumerical : kOk;
}
}  // namespace

void register_rotor(CLI::App& app, Action& action) {
  auto args = std::make_shared<RotorArgs>();
  auto* cmd = app.add_subcommand("rotor", "Isolated-rotor performance: hover and forward-flight sweeps of a rotor file");
  cmd->footer(
      "Prints one row per point (CT, CQ, CT/sigma, figure of merit, inflow, flapping a0/a1/b1, thrust, power),\n"
      "trimmed in flapping and inflow; exit 3 if a point does not converge.\n\n"
      "Examples:\n"
      "  fdyn rotor data/rotors/paper000_rotor.yaml --collective 0 16 2\n"
      "  fdyn rotor data/rotors/paper000_rotor.yaml --collective 8 --mu 0.05 0.3 0.05 --shaft-angle 5\n"
      "  fdyn rotor data/rotors/paper000_rotor.yaml --inflow bemt --json out/rotor_hover.json");
  cmd->add_option("ROTOR_FILE", args->file, "rotor file (data/rotors/*.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--collective", args->collective, "collective at 0.7 R [deg]: FROM TO STEP, or one value")->expected(1, 3);
  cmd->add_option("--mu", args->mu, "advance ratio: FROM TO STEP, or one value (default: hover)")->expected(1, 3);
  cmd->add_option("--shaft-angle", args->shaft, "disk angle of attack [deg] (>0 tilted forward): FROM TO STEP or one value")->expected(1, 3);
  cmd->add_option("--rpm", args->rpm, "rotor speed [rpm] (default: the file's)");
  cmd->add_option("--density", args->density, "air density [kg/m^3] (default 1.225)");
  cmd->add_option("--inflow", args->inflow, "uniform | drees | bemt | pitt_peters (default: the file's)");
  cmd->add_option("--load-form", args->form, "individual_blades | revolution_average (default: the file's)");
  cmd->add_option("--json", args->json, "write every point to this JSON file")->check(kNonEmptyPath);
  cmd->callback([&action, args] { action = [args] { return run(*args); }; });
}

}  // namespace fdyn::cli
