// flexstress-sim: simulates a scene and writes the trajectory file (body-frame terms of METHOD.md §2).
//
// Sample runs (from the repository root, after `make -f Makefile.pipeline build fourbar-trajectory`):
//   build/bin/flexstress-sim --scene pipelines/beam/scenes/step.toml --modes beam=runs/beam/modes.h5 -o step.h5
//   build/bin/flexstress-sim --scene pipelines/fourbar/scene.toml --set bodies.coupler.type=rigid -o rigid.h5
//   build/bin/flexstress-sim --scene pipelines/fourbar/scene.toml -o traj.h5 --csv coupler=coupler.csv --rtol 1e-10
#include <cstdio>

#include <CLI/CLI.hpp>

#include "common/error.h"
#include "common/tool_main.h"
#include "sim/run/sim_run.h"

namespace {

int DoMain(int argc, char** argv) {
  CLI::App app{"flexstress-sim: flexible multibody simulation -> trajectory file"};
  app.set_version_flag("--version", std::string("flexstress-sim ") + FLEXSTRESS_VERSION);
  flexstress::sim::SimOptions o;
  std::vector<std::string> modes, csv;
  double rtol = 0, atol = 0;
  app.add_option("--scene", o.scene_path, "scene TOML file")->required();
  app.add_option("--set", o.overrides, "PATH=VALUE: override a key of the scene (docs/input-formats.md §1)");
  app.add_option("-o,--output", o.output_path, "trajectory file to write (HDF5)")->required();
  app.add_option("--modes", modes, "BODY=PATH: modes file of a body (overrides the scene)");
  app.add_option("--csv", csv, "BODY=PATH: also write this body's trajectory as CSV")->expected(0, 1);
  auto* rtol_option = app.add_option("--rtol", rtol, "relative tolerance (overrides the scene)");
  auto* atol_option = app.add_option("--atol", atol, "absolute tolerance (overrides the scene)");
  app.add_option("--formulation", o.formulation, "auto, planar or spatial (overrides the scene)");
  app.add_flag("-q,--quiet", o.quiet, "no progress on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  auto split = [](const std::string& s, const char* option) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) {
      throw flexstress::InputError(std::string(option) + ": expected BODY=PATH, got '" + s + "'");
    }
    return std::pair{s.substr(0, eq), s.substr(eq + 1)};
  };
  if (rtol_option->count()) o.rtol = rtol;
  if (atol_option->count()) o.atol = atol;
  for (const auto& m : modes) o.modes_overrides.insert(split(m, "--modes"));
  if (!csv.empty()) std::tie(o.csv_body, o.csv_path) = split(csv[0], "--csv");
  if (!o.quiet) std::fprintf(stderr, "flexstress-sim: options\n%s", o.Describe().c_str());
  flexstress::sim::RunSim(o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  flexstress::RequestHugePages(argv);
  return flexstress::GuardedMain("flexstress-sim", [&] { return DoMain(argc, argv); });
}
