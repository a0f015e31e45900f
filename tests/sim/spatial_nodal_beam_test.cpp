// Spatial nodal beams in motion (sim/dynamics/spatial_nodal_beam_body.h): a beam swinging in 3D
// on a ball joint conserves energy and the angular momentum about the gravity axis; the paper's
// four-bar with nodal links integrated in the spatial formulation equals the planar one.
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "common/stress_file.h"
#include "common/trajectory_file.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

TEST(SpatialNodalPendulum, EnergyAndAngularMomentumConservedUndamped) {
  TempDir dir;
  LinkSpec link = SoftLink(8);  // steel 1 m, 10 x 5 mm: Iz as given, Iy = Iz, J = Iy + Iz (general section)
  WriteText(dir.path("soft.toml"), LinkModelToml(link));
  WriteText(dir.path("p.toml"),
            "[scene]\nkind = \"multibody\"\ngravity_m_s2 = [0, -9.81, -2.0]\n[time]\nt_end_s = 0.12\n"
            "output_step_s = 0.002\nrtol = 1e-10\natol = 1e-13\n"
            "[[bodies]]\nname = \"link\"\ntype = \"nodal_beam\"\nmodel = \"soft.toml\"\n"
            "angular_velocity_rad_s = [0.5, 1.0, 2.0]\n"
            "[[joints]]\nname = \"pin\"\ntype = \"spherical\"\nbody1 = \"ground\"\nbody2 = \"link\"\nnode2 = 1\n");
  const sim::MultibodyResult r = SimulateSceneFile(dir.path("p.toml"));
  const Eigen::MatrixXd& e = r.trajectory.energy_J;
  const Eigen::VectorXd E = e.rowwise().sum();
  const double scale = e.col(0).cwiseAbs().maxCoeff() + e.col(1).cwiseAbs().maxCoeff();
  const double drift = (E.array() - E[0]).abs().maxCoeff() / scale;

  // Angular momentum about the pin along gravity: node masses rho A L / 2 per element end, node
  // rotary inertias rho L / 2 diag(Iy + Iz, Iy, Iz) per element end in the (body-aligned) node frame.
  const NodalBeamStates& nb = r.trajectory.Body("link", "p.toml").nodal;
  ASSERT_TRUE(nb.spatial);
  const int n = link.elements + 1;
  const double le = link.length_m / link.elements, rho = link.rho_kg_m3, I = link.Iz_m4;
  const Eigen::Vector3d axis = Eigen::Vector3d(0, -9.81, -2.0).normalized();
  double h0 = 0, h_drift = 0, h_scale = 0;
  for (long k = 0; k < nb.q.rows(); ++k) {
    double h = 0;
    for (int i = 0; i < n; ++i) {
      const double share = (i == 0 || i == n - 1) ? 0.5 : 1.0;
      const double m = share * rho * link.A_m2 * le;
      const Eigen::Vector3d J = share * rho * le * Eigen::Vector3d(2 * I, I, I);
      const Eigen::Vector3d x = nb.q.row(k).segment<3>(7 * i), v = nb.v.row(k).segment<3>(6 * i);
      const Eigen::Quaterniond p(nb.q(k, 7 * i + 3), nb.q(k, 7 * i + 4), nb.q(k, 7 * i + 5), nb.q(k, 7 * i + 6));
      const Eigen::Vector3d spin = p.toRotationMatrix() * J.cwiseProduct(Eigen::Vector3d(nb.v.row(k).segment<3>(6 * i + 3)));
      h += axis.dot(m * x.cross(v) + spin);
      h_scale = std::max(h_scale, m * x.norm() * v.norm() * n);
    }
    if (k == 0) h0 = h;
    h_drift = std::max(h_drift, std::abs(h - h0));
  }
  std::printf("spatial nodal pendulum: energy drift %.2e of the swing energy, peak strain energy %.2e of it, "
              "angular momentum about gravity drift %.2e of its scale\n",
              drift, e.col(2).maxCoeff() / scale, h_drift / h_scale);
  EXPECT_GT(e.col(2).maxCoeff() / scale, 1e-5);  // it really bends
  EXPECT_LT(drift, 1e-9);  // measured 5.6e-12; fails with the spins' node-frame mapping transposed
  EXPECT_LT(h_drift / h_scale, 1e-10);  // measured 3e-14; 5.6e-8 without the gyroscopic moments
  // It really moves out of the x-y plane: the tip leaves z = 0.
  EXPECT_GT(nb.q.col(7 * (n - 1) + 2).cwiseAbs().maxCoeff(), 0.05);
}

// The paper's four-bar at 340 rpm with 8-element nodal coupler and follower, 2 % damping: the
// spatial formulation (a ball-free planar mechanism of revolutes about z, the links free to bend
// out of plane and twist) must give the planar formulation's motion and stresses.
TEST(SpatialNodalFourBar, EqualsThePlanarNodalFourBar) {
  TempDir dir;
  FourBarSpec spec;
  spec.cycles = 0.5;
  spec.outputs_per_cycle = 72;
  spec.rtol = 1e-9;
  spec.atol = 1e-11;
  spec.damping_ratio = 0.02;
  spec.link_last_node = 9;
  for (const char* name : {"coupler", "follower"}) {
    LinkSpec l;
    l.name = name;
    l.elements = 8;
    if (std::string(name) == "coupler") {
      l.end_mass_1_kg = 0.045158;
      l.end_mass_2_kg = 0.037513;
    }
    WriteText(dir.path(std::string(name) + ".toml"), LinkModelToml(l));
  }
  spec.coupler_nodal_model = dir.path("coupler.toml");
  spec.follower_nodal_model = dir.path("follower.toml");
  WriteText(dir.path("planar.toml"), FourBarSceneToml(spec));
  spec.formulation = "spatial";
  WriteText(dir.path("spatial.toml"), FourBarSceneToml(spec));
  WriteText(dir.path("points.toml"),
            "[[points]]\nname = \"c\"\nbody = \"coupler\"\nelement = 4\nxi = 1.0\nfibre = \"top\"\n"
            "[[points]]\nname = \"f\"\nbody = \"follower\"\nelement = 4\nxi = 1.0\nfibre = \"bottom\"\n");
  for (const char* f : {"planar", "spatial"}) {
    const std::string s(f);
    const CommandResult sim = RunTool("flexstress-sim", "-q --scene " + dir.path(s + ".toml") + " -o " + dir.path(s + "_t.h5"));
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    // The links' general sections give no Iy or J: the spatial run says what it assumed.
    EXPECT_EQ(sim.output.find("so the spatial beam assumes Iy = Iz") != std::string::npos, s == "spatial") << sim.output;
    const CommandResult rec = RunTool("flexstress-recover", "-q --trajectory " + dir.path(s + "_t.h5") + " --points " +
                                                                dir.path("points.toml") + " -o " + dir.path(s + "_s.h5"));
    ASSERT_EQ(rec.exit_code, 0) << rec.output;
  }
  const TrajectoryData tp = ReadTrajectoryFile(dir.path("planar_t.h5")), ts = ReadTrajectoryFile(dir.path("spatial_t.h5"));
  double pos = 0, off_plane = 0;
  for (const char* body : {"coupler", "follower"}) {
    const NodalBeamStates& p = tp.Body(body, "planar").nodal;
    const NodalBeamStates& s = ts.Body(body, "spatial").nodal;
    ASSERT_FALSE(p.spatial);
    ASSERT_TRUE(s.spatial);
    for (int i = 0; i < p.n_nodes(); ++i) {
      pos = std::max(pos, (p.q.middleCols<2>(3 * i) - s.q.middleCols<2>(7 * i)).cwiseAbs().maxCoeff());
      off_plane = std::max(off_plane, s.q.col(7 * i + 2).cwiseAbs().maxCoeff());
    }
  }
  const StressData sp = ReadStressFile(dir.path("planar_s.h5")), ss = ReadStressFile(dir.path("spatial_s.h5"));
  ASSERT_EQ(ss.methods[0], "nodal");
  double stress = 0;
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd a = sp.stress_Pa[0].col(k), b = ss.stress_Pa[0].col(k);
    stress = std::max(stress, (a - b).cwiseAbs().maxCoeff() / (a.maxCoeff() - a.minCoeff()));
  }
  std::printf("nodal four-bar, spatial vs planar formulation: node positions %.2e m, out of plane %.2e m, "
              "midspan stress %.2e of the range\n", pos, off_plane, stress);
  EXPECT_LT(pos, 1e-8);  // 1e-7 of the link length
  EXPECT_LT(off_plane, 1e-12);
  EXPECT_LT(stress, 1e-5);
}

}  // namespace
}  // namespace flexstress::testing
