// flexstress-fea: normal modes and stress influence coefficients of a body model.
//
// Sample runs (from the repository root, after `make -f Makefile.pipeline build`):
//   build/bin/flexstress-fea modes     --model pipelines/beam/beam.toml -o runs/beam/modes.h5
//   build/bin/flexstress-fea influence --model pipelines/beam/beam.toml --modes runs/beam/modes.h5 -o runs/beam/influence.h5
//   build/bin/flexstress-fea model     --model pipelines/fourbar/coupler.toml --set mesh.line.elements=40 -o coupler40.toml
#include <cstdio>

#include <CLI/CLI.hpp>

#include "common/error.h"
#include "common/tool_main.h"
#include "fea/fea_run.h"

namespace {

int DoMain(int argc, char** argv) {
  CLI::App app{"flexstress-fea: modes and stress influence coefficients of a body model"};
  app.set_version_flag("--version", std::string("flexstress-fea ") + FLEXSTRESS_VERSION);
  app.require_subcommand(1);
  const char* set_help = "PATH=VALUE: override a key of the body model (docs/input-formats.md §1)";
  flexstress::fea::ModesOptions mo;
  auto* modes = app.add_subcommand("modes", "lowest normal modes, mass-normalised");
  modes->add_option("--model", mo.model_path, "body-model TOML file")->required();
  modes->add_option("--set", mo.overrides, set_help);
  modes->add_option("-o,--output", mo.output_path, "modes file to write (HDF5)")->required();
  modes->add_option("-m,--modes", mo.n_modes, "number of modes (default: [modes] count)")->check(CLI::Range(1, 100000));
  modes->add_option("--influence", mo.influence_path,
                    "also write the influence file (HDF5) in this run, sharing the factorisation when it can");
  modes->add_flag("-q,--quiet", mo.quiet, "no progress on stderr");
  flexstress::fea::InfluenceOptions io;
  auto* infl = app.add_subcommand("influence", "stress influence coefficients of the load cases");
  infl->add_option("--model", io.model_path, "body-model TOML file")->required();
  infl->add_option("--set", io.overrides, set_help);
  infl->add_option("--modes", io.modes_path, "modes file of this body model")->required();
  infl->add_option("-o,--output", io.output_path, "influence file to write (HDF5)")->required();
  infl->add_flag("-q,--quiet", io.quiet, "no progress on stderr");
  flexstress::fea::ModelOptions mdo;
  auto* model = app.add_subcommand("model", "check a body model with its overrides and write the result (TOML)");
  model->add_option("--model", mdo.model_path, "body-model TOML file")->required();
  model->add_option("--set", mdo.overrides, set_help);
  model->add_option("-o,--output", mdo.output_path, "effective body model to write (TOML)")->required();
  model->add_flag("-q,--quiet", mdo.quiet, "no progress on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (modes->parsed()) {
    if (!mo.quiet) std::fprintf(stderr, "flexstress-fea modes: options\n%s", mo.Describe().c_str());
    flexstress::fea::RunModes(mo);
  } else if (infl->parsed()) {
    if (!io.quiet) std::fprintf(stderr, "flexstress-fea influence: options\n%s", io.Describe().c_str());
    flexstress::fea::RunInfluence(io);
  } else {
    if (!mdo.quiet) std::fprintf(stderr, "flexstress-fea model: options\n%s", mdo.Describe().c_str());
    flexstress::fea::RunModel(mdo);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  flexstress::RequestHugePages(argv);
  return flexstress::GuardedMain("flexstress-fea", [&] { return DoMain(argc, argv); });
}
