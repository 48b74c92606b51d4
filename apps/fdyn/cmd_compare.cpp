//! `fdyn compare RUN_DIR REFERENCE...`: an fdyn run against reference trajectories in NASA's NESC
//! check-case format (analysis/nesc_compare.hpp). Prints the table; writes compare.md,
//! compare.csv and compare.svg (overlay figure) to --out (default RUN_DIR).
#include <iostream>

#include "commands.hpp"
#include "fdyn/analysis/nesc_compare.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/output/output.hpp"

namespace fdyn::cli {

namespace {
struct CompareArgs {
  std::string run_dir, out, title;
  std::vector<std::string> refs;
  double dt = 0.1;
};
}  // namespace

void register_compare(CLI::App& app, Action& action) {
  auto a = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Compare a run with reference trajectories (NASA NESC check-case CSV)");
  cmd->footer(
      "Maps the NESC names and US units (gePosition_ft_X, eulerAngle_deg_Yaw, ...) onto the\n"
      "round-Earth columns of the run's history.csv, interpolates to common times and reports per\n"
      "variable the largest difference to each reference, the references' spread, and how far the\n"
      "run lies outside their envelope (docs/nesc.md).\n\n"
      "Examples:\n"
      "  fdyn run data/scenarios/nesc/nesc_case06_sphere_ellipsoid.yaml --out out/nesc06\n"
      "  fdyn compare out/nesc06 ../shared/data/nesc/reference/Atmos_06_DroppedSphereEllipsoidalNoWind");
  cmd->add_option("RUN_DIR", a->run_dir, "output folder of `fdyn run` (holds history.csv)")->required();
  cmd->add_option("REFERENCE", a->refs, "reference CSV files or folders of them")->required();
  cmd->add_option("--out", a->out, "folder for compare.md/.csv/.svg (default RUN_DIR)");
  cmd->add_option("--dt", a->dt, "step of the common times [s]")->capture_default_str();
  cmd->add_option("--title", a->title, "figure title (default: the run folder's name)");
  cmd->callback([a, &action] {
    action = [a] {
      if (!(a->dt > 0.0 && a->dt < 1e3)) throw InputError("--dt: expected a step between 0 and 1000 s");
      const std::filesystem::path hist = std::filesystem::path(a->run_dir) / "history.csv";
      if (!std::filesystem::is_regular_file(hist)) throw InputError(hist.string() + ": no such file (RUN_DIR of `fdyn run`)");
      const History h = read_history_csv(hist);
      std::vector<std::filesystem::path> refs(a->refs.begin(), a->refs.end());
      const NescComparison c = compare_with_nesc(h, read_nesc_references(refs), a->dt);
      if (c.rows.empty())
        throw InputError(hist.string() + ": no column maps onto the references (run with environment: earth: ...)");
      const std::string md = nesc_table_markdown(c);
      std::cout << md;
      OutputDir out(a->out.empty() ? a->run_dir : a->out);
      out.write_text("compare.md", md);
      out.write_text("compare.csv", nesc_table_csv(c));
      out.write_text("compare.svg",
                     nesc_overlay_svg(c, a->title.empty() ? std::filesystem::path(a->run_dir).filename().string() : a->title));
      out.commit();
      return static_cast<int>(kOk);
    };
  });
}

}  // namespace fdyn::cli
