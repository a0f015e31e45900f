// flexstress-fea commands: modes and influence.
#include "fea/fea_run.h"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "common/format.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/influence_file.h"
#include "common/modes_file.h"
#include "common/progress.h"
#include "fea/assembly.h"
#include "fea/beam_model.h"
#include "fea/load_vectors.h"
#include "fea/modal_analysis.h"
#include "fea/static_solution.h"

namespace flexstress::fea {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string Fmt(double v) { return FormatNumber(v); }

}  // namespace

void ModesOptions::Validate() const {
  if (model_path.empty()) throw InputError("--model: a body-model file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  RequireDistinctOutput(output_path, {model_path});
}

std::string ModesOptions::Describe() const {
  return "model = " + model_path + "\noutput = " + output_path + "\nmodes = " +
         (n_modes > 0 ? std::to_string(n_modes) : std::string("from model")) + "\n";
}

ModesSummary RunModes(const ModesOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.Validate();
  RemoveStaleOutput(options.output_path);
  Progress progress(options.quiet, "flexstress-fea modes");
  const BeamModel model = LoadBeamModel(options.model_path);
  const int n_modes = options.n_modes > 0 ? options.n_modes : model.n_modes;
  const DofMap map = BuildDofMap(model);
  progress.Line("body '" + model.name + "': " + (model.planar ? "planar" : "spatial") + " frame, " +
                std::to_string(model.elements.size()) + " elements, " + std::to_string(model.n_dofs()) + " dofs (" +
                std::to_string(map.n_free()) + " free), " + model.mass_kind + " mass");
  const ModalResult modes = ComputeModes(model, map, AssembleStiffness(model), AssembleMass(model), n_modes);

  ModesData d;
  d.body = model.name;
  d.model_hash = ModelHash(model);
  d.mass_kind = model.mass_kind;
  d.dofs_per_node = model.dofs_per_node();
  d.node_ids = model.node_ids;
  d.node_xyz_m = model.node_xyz_m;
  d.node_mass_kg = LumpedNodeMass(model);
  d.omega_rad_s = modes.omega_rad_s;
  d.shapes = modes.shapes;
  d.fingerprint = ModalFingerprint(d);

  ModesSummary s;
  s.n_dofs = model.n_dofs();
  s.n_free = map.n_free();
  s.n_modes = n_modes;
  s.omega_1_rad_s = modes.omega_rad_s[0];
  std::string freqs;
  for (int i = 0; i < n_modes; ++i) freqs += (i ? ", " : "") + Fmt(modes.omega_rad_s[i] / (2 * M_PI));
  progress.Line(std::to_string(n_modes) + " modes, f [Hz] = " + freqs);
  s.seconds = Seconds(t0);
  Provenance p{"flexstress-fea modes", options.Describe(),
               {{"n_dofs", std::to_string(s.n_dofs)},
                {"n_free_dofs", std::to_string(s.n_free)},
                {"n_modes", std::to_string(n_modes)},
                {"omega_1_rad_s", Fmt(s.omega_1_rad_s)},
                {"seconds", Fmt(s.seconds)}}};
  WriteModesFile(options.output_path, d, p);
  progress.Line("wrote " + options.output_path + " (fingerprint " + d.fingerprint + ") in " + Fmt(s.seconds) + " s");
  return s;
}

void InfluenceOptions::Validate() const {
  if (model_path.empty()) throw InputError("--model: a body-model file is required");
  if (modes_path.empty()) throw InputError("--modes: a modes file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  RequireDistinctOutput(output_path, {model_path, modes_path});
}

std::string InfluenceOptions::Describe() const {
  return "model = " + model_path + "\nmodes = " + modes_path + "\noutput = " + output_path + "\n";
}

InfluenceSummary RunInfluence(const InfluenceOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.Validate();
  RemoveStaleOutput(options.output_path);
  Progress progress(options.quiet, "flexstress-fea influence");
  const BeamModel model = LoadBeamModel(options.model_path);
  const ModesData modes = ReadModesFile(options.modes_path);
  if (modes.model_hash != ModelHash(model)) {
    throw InputError(options.modes_path + ": was computed from a different body model than " + options.model_path +
                     " (model hash " + modes.model_hash + " vs " + ModelHash(model) + "): rerun 'flexstress-fea modes'");
  }
  const std::vector<LoadCase> cases =
      BuildCaseSet(model.case_set, modes.n_modes(), model.gravity, model.load_nodes, model.moments, model.planar);
  progress.Line("body '" + model.name + "': case set '" + model.case_set + "', " + std::to_string(cases.size()) +
                " static cases (" + std::to_string(modes.n_modes()) + " modes, " +
                std::to_string(model.load_nodes.size()) + " load nodes)");

  BeamModel static_model = model;
  if (!model.static_supports.empty()) static_model.supports = model.static_supports;
  const StaticSolver solver(static_model);
  const Eigen::MatrixXd F = CaseLoadVectors(model, modes.node_mass_kg, modes, cases);
  const Eigen::MatrixXd U = solver.Displacements(F);
  progress.Line("solved " + std::to_string(cases.size()) + " cases with one factorisation (" +
                std::to_string(solver.dof_map().n_free()) + " free dofs)");

  InfluenceData d;
  d.body = model.name;
  d.fingerprint = modes.fingerprint;
  d.model_hash = modes.model_hash;
  d.case_set = model.case_set;
  d.supports_are_real = model.case_set == "fixed";
  d.cases = cases;
  for (const auto& e : model.elements) d.element_ids.push_back(e.id);
  d.section.resize(static_cast<long>(model.elements.size()), kNumSectionColumns);
  d.element_length_m.resize(d.section.rows());
  for (long e = 0; e < d.section.rows(); ++e) {
    d.element_length_m[e] = model.ElementLength(static_cast<int>(e));
    const Section& s = model.section;
    d.section.row(e) << model.material.E_Pa, s.A_m2, s.Iy_m4, s.Iz_m4, s.y_extreme_m, s.z_extreme_m;
  }
  d.case_resultants = EndResultants(model, U);
  d.modal_resultants = EndResultants(model, modes.shapes);
  d.omega_rad_s = modes.omega_rad_s;
  d.case_reactions = solver.Reactions(U, F);
  d.case_net_force = NetForce(model, F);

  InfluenceSummary s;
  s.n_cases = static_cast<int>(cases.size());
  s.n_elements = d.n_elements();
  s.case_set = model.case_set;
  s.seconds = Seconds(t0);
  Provenance p{"flexstress-fea influence", options.Describe(),
               {{"case_set", model.case_set},
                {"n_cases", std::to_string(s.n_cases)},
                {"n_elements", std::to_string(s.n_elements)},
                {"seconds", Fmt(s.seconds)}}};
  WriteInfluenceFile(options.output_path, d, p);
  progress.Line("wrote " + options.output_path + " in " + Fmt(s.seconds) + " s");
  return s;
}

}  // namespace flexstress::fea
