// flexstress-beam-exact: closed-form (continuum) top-fibre stress of the beam example at the
// stress points, on the time grid of a trajectory; the independent reference of the beam demo.
//
// Sample run:
//   flexstress-beam-exact --model pipelines/beam/beam.toml --scene pipelines/beam/scenes/step.toml
//       --points pipelines/beam/points.toml --trajectory runs/beam/step/trajectory.h5 -o runs/beam/step/exact.csv
#include <cstdio>
#include <fstream>

#include <CLI/CLI.hpp>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/h5_file.h"
#include "common/toml_table.h"
#include "pipelines/beam/exact/simply_supported_beam.h"

namespace {

using flexstress::TomlTable;
namespace bx = flexstress::beam_exact;

int DoMain(int argc, char** argv) {
  CLI::App app{"flexstress-beam-exact: closed-form stress of the simply supported beam example"};
  std::string model_path, scene_path, points_path, trajectory_path, output_path;
  int n_terms = 4001;
  app.add_option("--model", model_path, "beam body model (line mesh, rectangle section)")->required();
  app.add_option("--scene", scene_path, "scene with one load on the beam")->required();
  app.add_option("--points", points_path, "stress points (fibre top or bottom)")->required();
  app.add_option("--trajectory", trajectory_path, "trajectory file whose time grid is used")->required();
  app.add_option("-o,--output", output_path, "CSV to write")->required();
  app.add_option("--terms", n_terms, "number of series terms")->check(CLI::Range(1, 10000000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  // Reads only the keys the closed form needs; the full checks are flexstress-fea's.
  TomlTable model = TomlTable::ParseFile(model_path);
  bx::BeamProperties b;
  TomlTable mat = model.GetTable("material");
  b.E_Pa = mat.GetPositive("E_Pa");
  b.rho_kg_m3 = mat.GetPositive("rho_kg_m3");
  TomlTable sec = model.GetTable("section");
  b.width_m = sec.GetPositive("b_m");
  b.height_m = sec.GetPositive("h_m");
  TomlTable line = model.GetTable("mesh").GetTable("line");
  const auto from = line.GetDoubles("from_m", 3), to = line.GetDoubles("to_m", 3);
  b.length_m = std::hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
  const long n_el = line.GetInt("elements");

  TomlTable scene = TomlTable::ParseFile(scene_path);
  auto loads = scene.GetTableArray("loads");
  if (loads.size() != 1) throw flexstress::InputError(scene_path + ": the closed form takes exactly one load");
  auto bodies = scene.GetTableArray("bodies");
  const double zeta = bodies.at(0).Has("damping_ratio") ? bodies[0].GetDouble("damping_ratio") : 0.0;
  bx::PointLoad load;
  load.amplitude_N = loads[0].GetDouble("amplitude_N");
  load.x_m = (loads[0].GetInt("node") - 1) * b.length_m / static_cast<double>(n_el);
  const std::string history = loads[0].GetString("history");
  load.harmonic = history == "harmonic";
  if (load.harmonic) {
    load.omega_rad_s = loads[0].Has("omega_rad_s") ? loads[0].GetDouble("omega_rad_s")
                                                   : loads[0].GetDouble("omega_ratio") * bx::FirstCircularFrequency(b);
  } else if (history != "step" || loads[0].GetDouble("t_start_s", 0.0) != 0.0) {
    throw flexstress::InputError(scene_path + ": the closed form covers a step at t = 0 or a harmonic load");
  }
  const Eigen::VectorXd t = flexstress::H5Reader(trajectory_path).Vector("/time_s");

  TomlTable pts = TomlTable::ParseFile(points_path);
  std::vector<std::string> names;
  std::vector<Eigen::VectorXd> columns;
  for (auto& p : pts.GetTableArray("points")) {
    const double x = (p.GetInt("element") - 1 + p.GetDouble("xi", 0.5)) * b.length_m / static_cast<double>(n_el);
    const double sign = p.GetString("fibre") == "bottom" ? -1.0 : 1.0;
    names.push_back(p.GetString("name"));
    columns.push_back(sign * bx::TopFibreStress(b, load, zeta, x, t, n_terms));
  }
  flexstress::AtomicOutput out(output_path);
  {
    std::ofstream f(out.temp_path());
    f << "t_s";
    for (const auto& n : names) f << "," << n << "/exact/sxx";
    f << "\n";
    char buf[40];
    for (long k = 0; k < t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.9g", t[k]);
      f << buf;
      for (const auto& c : columns) {
        std::snprintf(buf, sizeof buf, ",%.10g", c[k]);
        f << buf;
      }
      f << "\n";
    }
  }
  out.Commit();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return DoMain(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexstress-beam-exact: error: %s\n", e.what());
    return 1;
  }
}
