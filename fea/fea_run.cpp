// flexstress-fea commands: modes, influence and model.
#include "fea/fea_run.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/format.h"
#include "common/influence_file.h"
#include "common/modes_file.h"
#include "common/progress.h"
#include "common/toml_table.h"
#include "fea/load_vectors.h"
#include "fea/stiffened_recovery.h"
#include "fea/stiffening.h"
#include "fem/assembly.h"
#include "fem/body_model.h"
#include "fem/modal_analysis.h"
#include "fem/solid_stress.h"
#include "fem/static_solver.h"
#include "fem/static_supports.h"

namespace flexstress::fea {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string Fmt(double v) { return FormatNumber(v); }

// Seconds since the previous call (the first: since construction), for the phases of a run.
class Lap {
 public:
  double operator()() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

std::string InSeconds(double s) { return " in " + FormatNumber(s, "%.2f") + " s"; }

InfluenceSummary WriteInfluence(const fem::BodyModel& model, const ModesData& modes, const fem::StaticSolver& solver,
                                const std::string& support_text, double solver_seconds, const Progress& progress,
                                const std::string& output_path, std::chrono::steady_clock::time_point t0,
                                const std::function<Provenance(const SummaryRecord&)>& provenance_of);

bool SameSupports(const std::vector<fem::Support>& a, const std::vector<fem::Support>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k].node != b[k].node || a[k].dofs != b[k].dofs) return false;
  }
  return true;
}

std::string DescribeOverrides(const std::vector<std::string>& overrides) {
  std::string s;
  for (const auto& o : overrides) s += "set = " + o + "\n";
  return s;
}

}  // namespace

void ModesOptions::Validate() const {
  if (model_path.empty()) throw InputError("--model: a body-model file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  RequireDistinctOutput(output_path, {model_path});
  if (!influence_path.empty()) {
    RequireDistinctOutput(influence_path, {model_path});
    try {
      RequireDistinctOutput(influence_path, {output_path});
    } catch (const InputError&) {
      throw InputError("--influence: '" + influence_path + "' is also the modes file (-o); give two files");
    }
  }
  ParseOverrides(overrides);
}

std::string ModesOptions::Describe() const {
  return "model = " + model_path + "\n" + DescribeOverrides(overrides) + "output = " + output_path + "\nmodes = " +
         (n_modes > 0 ? std::to_string(n_modes) : std::string("from model")) + "\n" +
         (influence_path.empty() ? "" : "influence = " + influence_path + "\n");
}

SummaryRecord ModesSummary::Record() const {
  return {{"n_dofs", std::to_string(n_dofs)},
          {"n_free_dofs", std::to_string(n_free)},
          {"n_modes", std::to_string(n_modes)},
          {"omega_1_rad_s", Fmt(omega_1_rad_s)},
          {"n_stiffening_cases", std::to_string(n_stiffening_cases)},
          {"eigensolver", solver},
          {"stiffness_nonzeros", Fmt(stiffness_nonzeros)},
          {"factor_nonzeros", Fmt(factor_nonzeros)},
          {"mass_kg", Fmt(mass_kg)},
          {"peak_memory_MiB", Fmt(peak_memory_MiB)},
          {"assembly_seconds", Fmt(assembly_seconds)},
          {"eigen_seconds", Fmt(eigen_seconds)},
          {"stress_seconds", Fmt(stress_seconds)},
          {"seconds", Fmt(seconds)}};
}

ModesSummary RunModes(const ModesOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.Validate();
  RemoveStaleOutput(options.output_path);
  if (!options.influence_path.empty()) RemoveStaleOutput(options.influence_path);
  Progress progress(options.quiet, "flexstress-fea modes");
  const fem::BodyModel model = fem::LoadBodyModel(options.model_path, ParseOverrides(options.overrides));
  const int n_modes = options.n_modes > 0 ? options.n_modes : model.n_modes;
  const fem::DofMap map = fem::BuildDofMap(model);
  progress.Line("body '" + model.name + "': " + LayoutName(model.layout) + ", " + std::to_string(model.mesh.n_elements()) +
                " elements, " + std::to_string(model.n_dofs()) + " dofs (" + std::to_string(map.n_free()) + " free), " +
                MassKindName(model.mass_kind) + " mass");
  if (model.free_modes) progress.Line("free-free modes: the rigid-body modes are found and removed");
  for (const auto& it : model.interfaces) {
    progress.Line("interface '" + it.name + "' (node " + std::to_string(it.id) + "): " + fem::CouplingName(it.coupling) +
                  " coupling to the " + std::to_string(it.nodes.size()) + " nodes of set '" + it.set + "'");
  }
  ModesSummary s;
  Lap lap;
  fem::SparseMatrix K = fem::AssembleStiffness(model);
  const fem::SparseMatrix M = fem::AssembleMass(model);
  s.assembly_seconds = lap();
  progress.Line("assembled K (" + std::to_string(K.nonZeros()) + " non-zeros) and M" + InSeconds(s.assembly_seconds) +
                "; solving for " + std::to_string(n_modes) + " modes");
  // With --influence, when the static cases use the modal supports (a supported body), one
  // factorisation of K serves the Lanczos iteration and the static cases.
  std::unique_ptr<fem::StaticSolver> static_solver;
  std::string support_text;
  std::vector<fem::Support> static_supports;
  if (!options.influence_path.empty()) {
    static_supports = fem::StaticCaseSupports(model, &support_text);
    if (!model.free_modes && SameSupports(static_supports, model.supports)) {
      static_solver = std::make_unique<fem::StaticSolver>(model, static_supports, std::move(K));
    }
  }
  const fem::SparseMatrix& stiffness = static_solver ? static_solver->stiffness() : K;
  const fem::ModalResult modes =
      fem::ComputeModes(model, map, stiffness, M, n_modes, static_solver ? &static_solver->factor() : nullptr);
  s.eigen_seconds = lap();

  ModesData d;
  d.body = model.name;
  d.model_hash = fem::ModelHash(model);
  d.mass_kind = model.mass_kind;
  d.layout = model.layout;
  d.node_ids = model.mesh.node_ids;
  d.node_xyz_m = model.mesh.node_xyz_m;
  d.node_mass_kg = fem::LumpedNodeMass(model);
  d.omega_rad_s = modes.omega_rad_s;
  const long n_mesh_dofs = static_cast<long>(model.n_nodes()) * model.dofs_per_node();
  d.shapes = modes.shapes.topRows(n_mesh_dofs);
  for (const auto& it : model.interfaces) {
    d.interfaces.ids.push_back(it.id);
    d.interfaces.names.push_back(it.name);
    d.interfaces.couplings.push_back(fem::CouplingName(it.coupling));
  }
  if (model.n_interfaces() > 0) {
    d.interfaces.xyz_m.resize(model.n_interfaces(), 3);
    for (int k = 0; k < model.n_interfaces(); ++k) d.interfaces.xyz_m.row(k) = model.interfaces[static_cast<size_t>(k)].xyz_m.transpose();
    d.interfaces.shapes = modes.shapes.bottomRows(6L * model.n_interfaces());
  }
  d.effective_mass = modes.effective_mass;
  if (model.solid()) {
    d.modal_node_stress = fem::NodalStress(fem::MeshTableOf(model), d.shapes,
                                           model.influence.calculix_extrapolation ? fem::Extrapolation::kCalculix
                                                                                  : fem::Extrapolation::kExact);
  }
  d.fingerprint = ModalFingerprint(d);
  d.stiffening = ComputeStiffening(model, d);
  s.stress_seconds = lap();
  s.n_dofs = model.n_dofs();
  s.n_free = map.n_free();
  s.n_modes = n_modes;
  s.omega_1_rad_s = modes.omega_rad_s[0];
  s.n_stiffening_cases = static_cast<int>(d.stiffening.cases.size());
  s.solver = modes.solver;
  s.factor_nonzeros = modes.factor_nonzeros;
  s.stiffness_nonzeros = static_cast<double>(stiffness.nonZeros());
  s.mass_kg = d.node_mass_kg.sum();
  s.peak_memory_MiB = PeakMemoryMiB();
  std::string freqs;
  for (int i = 0; i < n_modes; ++i) freqs += (i ? ", " : "") + Fmt(modes.omega_rad_s[i] / (2 * M_PI));
  progress.Line(std::to_string(n_modes) + " modes (" + modes.solver + ")" + InSeconds(s.eigen_seconds) + ", f [Hz] = " + freqs);
  if (modes.effective_mass.size() > 0 && !model.free_modes) {
    std::string eff;
    for (int dir = 0; dir < std::min<int>(3, static_cast<int>(modes.effective_mass.cols())); ++dir) {
      eff += (dir ? ", " : "") + Fmt(100 * modes.effective_mass.col(dir).sum() / s.mass_kg);
    }
    progress.Line("effective mass of the modes: " + eff + " % of the body's mass along x, y" +
                  (modes.effective_mass.cols() > 2 ? ", z" : ""));
  }
  s.seconds = Seconds(t0);
  const SummaryRecord record = s.Record();
  // With --influence both files or none, the modes file (-o) renamed last (file-formats.md §1.7).
  OutputTransaction outputs(options.output_path);
  WriteModesFile(options.output_path, d, {"flexstress-fea modes", options.Describe(), record});
  PrintSummary(progress, record);
  progress.Line("wrote " + options.output_path + " (fingerprint " + d.fingerprint + ")");
  if (!options.influence_path.empty()) {
    const Progress influence_progress(options.quiet, "flexstress-fea modes --influence");
    Lap influence_lap;
    const bool shared = static_solver != nullptr;
    if (!shared) static_solver = std::make_unique<fem::StaticSolver>(model, static_supports, std::move(K));
    const double solver_seconds = influence_lap();
    WriteInfluence(model, d, *static_solver, support_text + (shared ? " (factorised once for the modes and the cases)" : ""),
                   solver_seconds, influence_progress, options.influence_path, std::chrono::steady_clock::now(),
                   [&](const SummaryRecord& r) { return Provenance{"flexstress-fea modes --influence", options.Describe(), r}; });
  }
  outputs.Commit();
  return s;
}

void InfluenceOptions::Validate() const {
  if (model_path.empty()) throw InputError("--model: a body-model file is required");
  if (modes_path.empty()) throw InputError("--modes: a modes file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  RequireDistinctOutput(output_path, {model_path, modes_path});
  ParseOverrides(overrides);
}

std::string InfluenceOptions::Describe() const {
  return "model = " + model_path + "\n" + DescribeOverrides(overrides) + "modes = " + modes_path +
         "\noutput = " + output_path + "\n";
}

SummaryRecord InfluenceSummary::Record() const {
  return {{"case_set", case_set},
          {"n_cases", std::to_string(n_cases)},
          {"n_elements", std::to_string(n_elements)},
          {"n_stiffened_basis", std::to_string(n_stiffened_basis)},
          {"n_free_dofs", std::to_string(n_free_dofs)},
          {"peak_memory_MiB", Fmt(peak_memory_MiB)},
          {"solve_seconds", Fmt(solve_seconds)},
          {"stress_seconds", Fmt(stress_seconds)},
          {"seconds", Fmt(seconds)}};
}

namespace {

// The influence file of `model` on `modes`, with `solver` factorised on the static cases' supports
// (built in `solver_seconds`); `provenance_of` makes the file's provenance from its summary.
InfluenceSummary WriteInfluence(const fem::BodyModel& model, const ModesData& modes, const fem::StaticSolver& solver,
                                const std::string& support_text, double solver_seconds, const Progress& progress,
                                const std::string& output_path, std::chrono::steady_clock::time_point t0,
                                const std::function<Provenance(const SummaryRecord&)>& provenance_of) {
  const fem::InfluenceSpec& spec = model.influence;
  const std::vector<LoadCase> cases =
      BuildCaseSet(spec.case_set, modes.n_modes(), spec.gravity, spec.load_nodes, spec.moments, model.planar(),
                   ModesLeaveThePlane(model, modes));
  progress.Line("body '" + model.name + "': case set '" + CaseSetName(spec.case_set) + "', " +
                std::to_string(cases.size()) + " static cases (" + std::to_string(modes.n_modes()) + " modes, " +
                std::to_string(spec.load_nodes.size()) + " load nodes)");

  InfluenceSummary s;
  Lap lap;
  progress.Line("static support: " + support_text);
  const Eigen::MatrixXd F = CaseLoadVectors(model, modes.node_mass_kg, modes, cases);
  const Eigen::MatrixXd U = solver.Displacements(F);
  s.solve_seconds = solver_seconds + lap();
  s.n_free_dofs = solver.dof_map().n_free();
  progress.Line("solved " + std::to_string(cases.size()) + " cases with one factorisation (" +
                std::to_string(s.n_free_dofs) + " free dofs)" + InSeconds(s.solve_seconds));

  InfluenceData d;
  d.body = model.name;
  d.fingerprint = modes.fingerprint;
  d.model_hash = modes.model_hash;
  d.case_set = spec.case_set;
  d.supports_are_real = spec.case_set == CaseSet::kFixed;
  d.cases = cases;
  if (model.solid()) {
    SolidInfluence& so = d.solid;
    so.mesh = fem::MeshTableOf(model);
    const fem::Extrapolation kind = spec.calculix_extrapolation ? fem::Extrapolation::kCalculix : fem::Extrapolation::kExact;
    so.extrapolation = spec.calculix_extrapolation ? "calculix" : "exact";
    so.case_node_stress = fem::NodalStress(so.mesh, U, kind);
    so.modal_node_stress = fem::NodalStress(so.mesh, modes.shapes, kind);
    so.case_displacements = U;
    so.interface_ids = modes.interfaces.ids;
    s.stress_seconds = lap();
    progress.Line("nodal stresses of " + std::to_string(cases.size()) + " cases and " + std::to_string(modes.n_modes()) +
                  " modes at " + std::to_string(model.n_nodes()) + " nodes (" + so.extrapolation + " extrapolation)" +
                  InSeconds(s.stress_seconds));
  } else {
    d.elements.ids = model.mesh.ElementIds();
    const int n_el = model.mesh.n_elements();
    d.elements.section.resize(n_el, kNumSectionColumns);
    d.elements.length_m.resize(n_el);
    for (int e = 0; e < n_el; ++e) {
      for (int end = 0; end < 2; ++end) {
        d.elements.end_node_ids.push_back(model.mesh.node_ids[static_cast<size_t>(model.mesh.elements[static_cast<size_t>(e)].nodes[static_cast<size_t>(end)])]);
      }
      d.elements.length_m[e] = model.ElementLength(e);
      const fem::Section& sec = model.SectionOf(e);
      d.elements.section.row(e) << model.MaterialOf(e).E_Pa, sec.A_m2, sec.Iy_m4, sec.Iz_m4, sec.y_extreme_m, sec.z_extreme_m;
    }
    d.case_resultants = fem::EndResultants(model, U);
    d.modal_resultants = fem::EndResultants(model, modes.shapes);
  }
  d.omega_rad_s = modes.omega_rad_s;
  d.case_reactions = solver.Reactions(U, F);
  d.case_net_force = NetForce(model, F);
  if (!model.solid()) d.stiffened = BuildStiffenedRecovery(model, modes, cases, solver, F, U);
  d.mode_shapes = modes.shapes;
  d.layout = modes.layout;
  if (!d.stiffened.empty()) {
    progress.Line("stiffened recovery: " + std::to_string(d.stiffened.axial_cases.size()) + " cases carry axial force; Ritz basis of " +
                  std::to_string(d.stiffened.size()) + " vectors from " + std::to_string(d.stiffened.n_candidates) +
                  " candidates (cut at " + FormatNumber(d.stiffened.tolerance, "%.0e") + " of the largest singular value)");
  }

  s.stress_seconds += lap();
  s.n_cases = static_cast<int>(cases.size());
  s.n_elements = model.mesh.n_elements();
  s.case_set = CaseSetName(spec.case_set);
  s.n_stiffened_basis = d.stiffened.size();
  s.peak_memory_MiB = PeakMemoryMiB();
  s.seconds = Seconds(t0);
  const SummaryRecord record = s.Record();
  WriteInfluenceFile(output_path, d, provenance_of(record));
  PrintSummary(progress, record);
  progress.Line("wrote " + output_path);
  return s;
}


}  // namespace

InfluenceSummary RunInfluence(const InfluenceOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.Validate();
  RemoveStaleOutput(options.output_path);
  Progress progress(options.quiet, "flexstress-fea influence");
  const fem::BodyModel model = fem::LoadBodyModel(options.model_path, ParseOverrides(options.overrides));
  const ModesData modes = ReadModesFile(options.modes_path);
  if (modes.model_hash != fem::ModelHash(model)) {
    throw InputError(options.modes_path + ": was computed from a different body model than " + options.model_path +
                     " (model hash " + modes.model_hash + " vs " + fem::ModelHash(model) +
                     "): rerun 'flexstress-fea modes'");
  }
  Lap lap;
  std::string support_text;
  const fem::StaticSolver solver(model, fem::StaticCaseSupports(model, &support_text));
  const double solver_seconds = lap();
  return WriteInfluence(model, modes, solver, support_text, solver_seconds, progress, options.output_path, t0,
                        [&](const SummaryRecord& record) {
                          return Provenance{"flexstress-fea influence", options.Describe(), record};
                        });
}

void ModelOptions::Validate() const {
  if (model_path.empty()) throw InputError("--model: a body-model file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  RequireDistinctOutput(output_path, {model_path});
  ParseOverrides(overrides);
}

std::string ModelOptions::Describe() const {
  return "model = " + model_path + "\n" + DescribeOverrides(overrides) + "output = " + output_path + "\n";
}

void RunModel(const ModelOptions& options) {
  options.Validate();
  RemoveStaleOutput(options.output_path);
  Progress progress(options.quiet, "flexstress-fea model");
  TomlTable root = TomlTable::ParseFile(options.model_path, ParseOverrides(options.overrides));
  const TomlTable copy = root;
  const fem::BodyModel model = fem::ParseBodyModel(root);
  AtomicOutput out(options.output_path);
  {
    std::ofstream f(out.temp_path());
    f << "# Body model '" << model.name << "' written by flexstress-fea model from " << options.model_path << "\n";
    for (const auto& o : options.overrides) f << "# --set " << o << "\n";
    f << copy.Format();
    if (!f.good()) throw InputError(options.output_path + ": cannot write");
  }
  out.Commit();
  progress.Line("wrote " + options.output_path + " (body '" + model.name + "', " + std::to_string(model.mesh.n_elements()) +
                " elements, model hash " + fem::ModelHash(model) + ")");
}

}  // namespace flexstress::fea
