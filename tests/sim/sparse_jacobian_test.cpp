// The sparse linear algebra of scenes with nodal beams (issue 11, item 3): the Jacobian's pattern
// holds every nonzero entry and grows linearly with the elements, the mass product and the sparse
// acceleration solve equal their dense forms, and a run with KLU follows the dense LU's run.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sim/assembly/initial_assembly.h"
#include "sim/dynamics/multibody_system.h"
#include "sim/scene/scene_reader.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

// The paper's four-bar with nodal-beam coupler and follower of `elements` elements each.
std::string NodalFourBar(const TempDir& dir, int elements, bool consistent_mass, double cycles = 0.25) {
  LinkSpec link;
  link.elements = elements;
  link.name = "coupler";
  link.end_mass_1_kg = 0.045158;
  link.end_mass_2_kg = 0.037513;
  WriteText(dir.path("coupler.toml"), LinkModelToml(link));
  link.name = "follower";
  link.end_mass_1_kg = link.end_mass_2_kg = 0;
  WriteText(dir.path("follower.toml"), LinkModelToml(link));
  FourBarSpec spec;
  spec.cycles = cycles;
  spec.outputs_per_cycle = 360;
  spec.rtol = 1e-8;
  spec.atol = 1e-10;
  spec.damping_ratio = 0.03;
  spec.link_last_node = elements + 1;
  spec.coupler_nodal_model = dir.path("coupler.toml");
  spec.follower_nodal_model = dir.path("follower.toml");
  std::string scene = FourBarSceneToml(spec);
  if (consistent_mass) {
    for (size_t at = scene.find("type = \"nodal_beam\"\n"); at != std::string::npos;
         at = scene.find("type = \"nodal_beam\"\n", at + 1)) {
      scene.insert(at + 20, "mass = \"consistent\"\n");
    }
  }
  const std::string path = dir.path("scene_" + std::to_string(elements) + (consistent_mass ? "c" : "l") + ".toml");
  WriteText(path, scene);
  return path;
}

struct Assembled {
  sim::Scene scene;
  std::unique_ptr<sim::MultibodySystem> sys;
  Eigen::VectorXd y, yp;
};

std::unique_ptr<Assembled> Assemble(const std::string& path, const std::string& formulation = "") {
  auto a = std::make_unique<Assembled>();
  a->scene = sim::LoadScene(path, {}, formulation);
  sim::InitialState start =
      sim::AssembleInitialState(sim::MultibodySystem(a->scene.multibody, a->scene.formulation), 0.0);
  a->sys = std::make_unique<sim::MultibodySystem>(a->scene.multibody, a->scene.formulation, std::move(start.rows));
  a->sys->ConsistentState(0.0, start.q, start.v, a->y, a->yp);
  return a;
}

// Entries of the dense Jacobian at perturbed states that fall outside the pattern, and the
// largest count of nonzero entries seen.
void CheckPattern(const Assembled& a, const char* what, long* nonzeros, long* pattern) {
  const sim::MultibodySystem& sys = *a.sys;
  std::vector<long> starts, rows;
  sys.JacobianPattern(0.0, a.y, starts, rows);
  const int n = sys.n();
  ASSERT_EQ(starts.size(), static_cast<size_t>(n) + 1);
  Eigen::MatrixXi in = Eigen::MatrixXi::Zero(n, n);
  for (int c = 0; c < n; ++c) {
    for (long k = starts[static_cast<size_t>(c)]; k < starts[static_cast<size_t>(c) + 1]; ++k) {
      in(static_cast<int>(rows[static_cast<size_t>(k)]), c) = 1;
    }
  }
  *pattern = static_cast<long>(rows.size());
  *nonzeros = 0;
  std::srand(11);
  for (int trial = 0; trial < 4; ++trial) {
    // States the run does not visit (a 1e-3 relative kick of every coordinate, velocity and
    // multiplier) and times when the crank has turned: no entry may leave the pattern.
    Eigen::VectorXd y = a.y, yp = a.yp;
    if (trial > 0) {
      y += 1e-3 * Eigen::VectorXd::Random(n).cwiseProduct(y.cwiseAbs() + Eigen::VectorXd::Constant(n, 1e-2));
      yp += 1e-3 * Eigen::VectorXd::Random(n).cwiseProduct(yp.cwiseAbs() + Eigen::VectorXd::Constant(n, 1e-2));
    }
    Eigen::MatrixXd J(n, n);
    sys.Jacobian(0.01 * trial, 3.0e3, y, yp, J);
    long outside = 0, nz = 0;
    for (int c = 0; c < n; ++c) {
      for (int r = 0; r < n; ++r) {
        if (J(r, c) == 0) continue;
        ++nz;
        if (!in(r, c)) ++outside;
      }
    }
    *nonzeros = std::max(*nonzeros, nz);
    EXPECT_EQ(outside, 0) << what << ", trial " << trial;
  }
}

TEST(SparseJacobian, PatternHoldsEveryEntryAndGrowsLinearly) {
  TempDir dir;
  double per_unknown[2] = {0, 0};
  for (bool consistent : {false, true}) {
    for (int e : {4, 16}) {
      const auto a = Assemble(NodalFourBar(dir, e, consistent));
      long nz = 0, pat = 0;
      CheckPattern(*a, "nodal four-bar", &nz, &pat);
      std::printf("nodal four-bar, %2d elements, %s mass: %d unknowns, %ld nonzeros, pattern %ld\n", e,
                  consistent ? "consistent" : "lumped", a->sys->n(), nz, pat);
      // The pattern is tight: measured 26 % above the entries the Jacobian really has at 4
      // elements, 8.5 % at 16 (the constraint rows' share falls with the elements); the first
      // version, with whole constraint strips and whole columns, had 4.6 times as many at 32.
      EXPECT_LT(static_cast<double>(pat), (e == 4 ? 1.35 : 1.15) * static_cast<double>(nz));
      if (!consistent) per_unknown[e == 4 ? 0 : 1] = static_cast<double>(pat) / a->sys->n();
    }
  }
  // Linear growth: entries per unknown do not grow from 4 to 16 elements (O(n^2) would be x 4).
  EXPECT_LT(per_unknown[1], 1.1 * per_unknown[0]) << per_unknown[0] << " " << per_unknown[1];
  // Floating-frame bodies (modal links, rigid links in the spatial formulation) keep dense blocks:
  // the pattern holds for them too, so linear_solver = "sparse" is sound on any scene.
  LinkSpec coupler;
  coupler.name = "coupler";
  coupler.elements = 8;
  LinkSpec follower = coupler;
  follower.name = "follower";
  FourBarSpec spec;
  spec.flexible = true;
  spec.coupler_modes = MakeLinkModes(dir, coupler);
  spec.follower_modes = MakeLinkModes(dir, follower);
  spec.link_last_node = 9;
  WriteText(dir.path("modal.toml"), FourBarSceneToml(spec));
  long nz = 0, pat = 0;
  CheckPattern(*Assemble(dir.path("modal.toml")), "modal four-bar", &nz, &pat);
  FourBarSpec rigid;
  WriteText(dir.path("rigid.toml"), FourBarSceneToml(rigid));
  CheckPattern(*Assemble(dir.path("rigid.toml"), "spatial"), "rigid spatial four-bar", &nz, &pat);
  // Spatial nodal beams (7 q and 6 v per node): the pattern holds, stays within a small factor of
  // the real entries (node blocks list q and v indices together: measured 1.49 and 1.47 times)
  // and grows linearly (25.5 and 28.4 entries per unknown at 4 and 16 elements).
  double spatial_per_unknown[2] = {0, 0};
  for (int e : {4, 16}) {
    const auto a = Assemble(NodalFourBar(dir, e, false), "spatial");
    CheckPattern(*a, "spatial nodal four-bar", &nz, &pat);
    std::printf("spatial nodal four-bar, %2d elements: %d unknowns, %ld nonzeros, pattern %ld\n", e, a->sys->n(), nz, pat);
    EXPECT_LT(static_cast<double>(pat), 1.7 * static_cast<double>(nz));
    spatial_per_unknown[e == 4 ? 0 : 1] = static_cast<double>(pat) / a->sys->n();
  }
  EXPECT_LT(spatial_per_unknown[1], 1.2 * spatial_per_unknown[0]);
}

// The constraint rows alone (what generalised-alpha evaluates at the step's end) are the
// residual's last rows, at the start and at kicked states, planar and spatial.
TEST(SparseJacobian, ConstraintRowsAloneAreTheResidualsLastRows) {
  TempDir dir;
  for (const char* formulation : {"", "spatial"}) {
    const auto a = Assemble(NodalFourBar(dir, 4, false), formulation);
    const sim::MultibodySystem& sys = *a->sys;
    const int n = sys.n(), nc = 2 * sys.n_active_rows();
    ASSERT_GT(nc, 0);
    std::srand(5);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd y = a->y, yp = a->yp;
      if (trial > 0) y += 1e-3 * Eigen::VectorXd::Random(n).cwiseProduct(y.cwiseAbs() + Eigen::VectorXd::Constant(n, 1e-2));
      Eigen::VectorXd r(n), rc(nc);
      sys.Residual(0.01 * trial, y, yp, r);
      sys.ConstraintResidual(0.01 * trial, y, rc);
      EXPECT_LE((rc - r.tail(nc)).cwiseAbs().maxCoeff(), 1e-15 * std::max(1.0, r.tail(nc).cwiseAbs().maxCoeff()))
          << formulation << " trial " << trial;
      if (trial > 0) {
        EXPECT_GT(rc.cwiseAbs().maxCoeff(), 1e-6) << "a kicked state violates the constraints";
      }
    }
  }
}

TEST(SparseJacobian, MassProductAndSparseSolveEqualTheDenseForms) {
  TempDir dir;
  for (bool consistent : {false, true}) {
    const auto a = Assemble(NodalFourBar(dir, 8, consistent));
    sim::MultibodySystem& sys = *a->sys;
    const std::vector<sim::BodyState> s = sys.States(a->y);
    for (size_t b = 0; b < sys.bodies().size(); ++b) {
      const sim::Body& body = *sys.bodies()[b];
      const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(body.nv(), -1.0, 2.0).array().sin();
      const Eigen::VectorXd dense = body.MassMatrix(s[b]) * v;
      EXPECT_LT((body.MassTimes(s[b], v) - dense).norm(), 1e-14 * dense.norm()) << body.name();
    }
    ASSERT_TRUE(sys.sparse());  // a nodal beam: the sparse LU by default
    const sim::Dynamics sparse = sys.Solve(0.003, a->y);
    sys.set_sparse(false);
    const sim::Dynamics dense = sys.Solve(0.003, a->y);
    const double dv = (sparse.v_dot - dense.v_dot).norm() / dense.v_dot.norm();
    const double dl = (sparse.lambda - dense.lambda).norm() / dense.lambda.norm();
    std::printf("%s mass: sparse vs full-pivoting LU, accelerations %.1e, multipliers %.1e\n",
                consistent ? "consistent" : "lumped", dv, dl);
    EXPECT_LT(dv, 1e-10);
    EXPECT_LT(dl, 1e-10);
  }
}

TEST(SparseJacobian, KluRunFollowsTheDenseRun) {
  TempDir dir;
  const std::string path = NodalFourBar(dir, 8, false);
  WriteText(dir.path("dense.toml"), ReplaceFirst(ReadText(path), "[time]\n", "[time]\nlinear_solver = \"dense\"\n"));
  const sim::MultibodyResult sparse = SimulateSceneFile(path);
  const sim::MultibodyResult dense = SimulateSceneFile(dir.path("dense.toml"));
  for (const char* b : {"coupler", "follower"}) {
    const Eigen::MatrixXd& qs = sparse.trajectory.Body(b, "sparse").nodal.q;
    const Eigen::MatrixXd& qd = dense.trajectory.Body(b, "dense").nodal.q;
    ASSERT_EQ(qs.rows(), qd.rows());
    // Node positions (x, y of every node) relative to the link length; the two runs take
    // different steps, so they differ by the integration error at rtol 1e-8.
    double worst = 0;
    for (long c = 0; c < qs.cols(); ++c) {
      if (c % 3 != 2) worst = std::max(worst, (qs.col(c) - qd.col(c)).cwiseAbs().maxCoeff() / 0.2794);
    }
    const Eigen::MatrixXd& fs = sparse.trajectory.Body(b, "sparse").attachments[1].force_N;
    const Eigen::MatrixXd& fd = dense.trajectory.Body(b, "dense").attachments[1].force_N;
    const double force = (fs - fd).cwiseAbs().maxCoeff() / (fd.maxCoeff() - fd.minCoeff());
    std::printf("%s: KLU vs dense LU, node positions %.1e of the length, pin C force %.1e of its range (%ld vs %ld steps)\n",
                b, worst, force, sparse.stats.steps, dense.stats.steps);
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(force, 1e-4);
  }
}

// The pipeline's nodal four-bar (Makefile.pipeline, FOURBAR_NODAL_ELEMENTS = 16) over 1.2 crank
// cycles: the steps of the equilibrated KLU stay with those of the dense LU. SUNDIALS' own KLU
// (row scaling, refactorisation on the first pivots), the control, falls into an order-1 trap at
// t = 0.18 s in this run.
TEST(SparseJacobian, EquilibratedKluTakesTheDenseLuSteps) {
  TempDir dir;
  for (const char* link : {"coupler", "follower"}) {
    const std::string set = std::string("--set mesh.line.elements=16 --set supports.2.node=17 --set 'influence.load_nodes=[1, 17]'") +
                            (std::string(link) == "coupler" ? " --set point_masses.2.node=17" : "");
    const CommandResult m = RunTool("flexstress-fea", "model -q --model " + SourcePath("pipelines/fourbar/" + std::string(link) + ".toml") +
                                                          " " + set + " -o " + dir.path(std::string(link) + ".toml"));
    ASSERT_EQ(m.exit_code, 0) << m.output;
  }
  const std::string scene = "--scene " + SourcePath("pipelines/fourbar/scene.toml") +
                            " --set bodies.coupler.type=nodal_beam --set bodies.coupler.model=" + dir.path("coupler.toml") +
                            " --set bodies.follower.type=nodal_beam --set bodies.follower.model=" + dir.path("follower.toml") +
                            " --set joints.C.node1=17 --set joints.C.node2=17 --set time.t_end_cycles=1.2 -o " + dir.path("t.h5");
  auto steps = [&](const std::string& extra) {
    const CommandResult r = RunTool("flexstress-sim", scene + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const size_t at = r.output.find(" steps, ");
    const size_t from = r.output.rfind(": ", at);
    return at == std::string::npos ? -1L : std::stol(r.output.substr(from + 2, at - from - 2));
  };
  // The control without the automatic order control, whose trap handling (a smaller step growth)
  // also gets SUNDIALS' KLU out: 4 889 steps with it.
  const long klu = steps(""), dense = steps("--set time.linear_solver=dense"),
             control = steps("--set time.equilibrate=false --set time.automatic_order=false");
  std::printf("nodal four-bar, 16 elements, 1.2 cycles: equilibrated KLU %ld steps, equilibrated dense LU %ld, "
              "SUNDIALS' KLU %ld\n", klu, dense, control);
  EXPECT_LT(static_cast<double>(klu), 1.3 * static_cast<double>(dense));  // measured 4 513 against 4 111
  EXPECT_GT(static_cast<double>(control), 2.0 * static_cast<double>(dense));  // measured 14 221: the failure this guards
}

}  // namespace
}  // namespace flexstress::testing
