// The complete recover (issue "complete recover"): chunked superposition equals one block, the
// hot-spot scan finds what a brute-force scan of every node or fibre finds, the field output
// holds the nodal criterion of MAM, coordinates on a node give the node, and the stress file's
// version-3 data survive a round trip.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/field_file.h"
#include "common/h5_file.h"
#include "common/influence_file.h"
#include "common/modes_file.h"
#include "common/progress.h"
#include "common/stress_file.h"
#include "fea/fea_run.h"
#include "recover/hot_spots.h"
#include "recover/point_weights.h"
#include "recover/solid_points.h"
#include "recover/stress_measures.h"
#include "recover/superposition.h"
#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::TempDir;

std::string BeamModel(const std::string& case_set) {
  const bool spatial = case_set == "general";
  return "[body]\nname = \"link\"\nkind = \"" + std::string(spatial ? "spatial_frame" : "planar_frame") +
         "\"\n[material]\nE_Pa = 71e9\nrho_kg_m3 = 2711\n"
         "[section]\nshape = \"rectangle\"\nb_m = 0.012\nh_m = 0.006\n"
         "[mesh]\nline = { from_m = [0,0,0], to_m = [0.28,0,0], elements = 8 }\n" +
         (spatial ? "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\", \"uz\", \"rx\"]\n[[supports]]\nnode = 9\ndofs = [\"uy\", \"uz\"]\n"
                  : "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\"]\n[[supports]]\nnode = 9\ndofs = [\"uy\"]\n") +
         "[modes]\ncount = 4\n[influence]\ncase_set = \"" + case_set + "\"\nload_nodes = [1, 9]\n";
}

std::string SolidModel() {
  return "[body]\nname = \"block\"\nkind = \"solid\"\n[material]\nE_Pa = 210e9\nnu = 0.3\nrho_kg_m3 = 7850\n"
         "[mesh]\nfile = \"" + testing::SourcePath("tests/data/solid/block_hex20.msh") + "\"\n"
         "[[interfaces]]\nname = \"A\"\nid = 900001\nset = \"END_A\"\n[[interfaces]]\nname = \"B\"\nid = 900002\nset = \"END_B\"\n"
         "[[supports]]\nnode = 900001\ndofs = [\"ux\", \"uy\", \"uz\", \"rx\", \"ry\"]\n"
         "[[supports]]\nnode = 900002\ndofs = [\"uy\", \"uz\", \"rx\", \"ry\"]\n[modes]\ncount = 6\n"
         "[influence]\ncase_set = \"general\"\nload_nodes = [900001, 900002]\n";
}

struct Fixture {
  InfluenceData inf;
  ModesData modes;
};

Fixture Build(const TempDir& dir, const std::string& toml) {
  testing::WriteText(dir.path("model.toml"), toml);
  fea::RunModes({dir.path("model.toml"), dir.path("modes.h5"), -1, true, {}});
  fea::RunInfluence({dir.path("model.toml"), dir.path("modes.h5"), dir.path("inf.h5"), true, {}});
  return {ReadInfluenceFile(dir.path("inf.h5")), ReadModesFile(dir.path("modes.h5"))};
}

// Every node of the solid as a point with `measure`.
std::vector<StressPoint> AllNodes(const InfluenceData& inf, StressMeasure measure) {
  std::vector<StressPoint> pts;
  for (auto id : inf.solid.mesh.node_ids) {
    StressPoint p;
    p.name = p.body = inf.body;
    p.kind = PointKind::kSolidNode;
    p.node_id = id;
    p.measure = measure;
    pts.push_back(p);
  }
  return pts;
}

// Chunks of 7 steps give the one-block result to round-off (1e-13 of the peak).
TEST(FullRecover, ChunkedEqualsOneBlock) {
  TempDir dir;
  const Fixture f = Build(dir, BeamModel("general"));
  const BodyTrajectory traj = testing::RandomTrajectory(f.modes, false, {0, 1, 2, 3}, {1, 9}, 53, 11);
  std::vector<StressPoint> pts(2);
  for (size_t k = 0; k < pts.size(); ++k) {
    pts[k].body = "link";
    pts[k].element_id = 3 + static_cast<int>(k);
    pts[k].xi = 0.4;
    pts[k].fibre = "top";
  }
  const Eigen::MatrixXd G = recover::PointWeights(f.inf.elements, pts, "points");
  const recover::PointInfluence p{G * f.inf.case_resultants, G * f.inf.modal_resultants};
  const recover::BodyStress whole = recover::Superpose(f.inf, traj, p, 53);
  const recover::BodyStress chunked = recover::Superpose(f.inf, traj, p, 7);
  const double peak = whole.mam_Pa.cwiseAbs().maxCoeff();
  ASSERT_GT(peak, 1e3);
  EXPECT_TRUE(testing::MatricesNear(chunked.mam_Pa, whole.mam_Pa, 1e-13, peak));
  EXPECT_TRUE(testing::MatricesNear(chunked.mdm_Pa, whole.mdm_Pa, 1e-13, peak));
  EXPECT_TRUE(testing::MatricesNear(chunked.static_Pa, whole.static_Pa, 1e-13, peak));
  EXPECT_TRUE(testing::MatricesNear(chunked.residual_per_step, whole.residual_per_step, 1e-13, 1.0));
  EXPECT_NEAR(chunked.equilibrium_residual, whole.residual_per_step.maxCoeff(), 1e-15);
}

// Frames: the top 3 nodes by peak |sxx| over the element ends meeting there and their extreme
// fibres equal a brute-force scan of every element end and fibre (1e-12 of the peak), and two
// elements meeting at a node give one hot spot, not two.
TEST(FullRecover, BeamHotSpotsAreTheLargestFibreStresses) {
  TempDir dir;
  const Fixture f = Build(dir, BeamModel("planar"));
  const BodyTrajectory traj = testing::RandomTrajectory(f.modes, true, {0, 1, 2, 3}, {1, 9}, 40, 5);
  Progress quiet(true, "test");
  const auto spots = recover::ScanBody(f.inf, traj, StressMeasure::kVonMises, 3, {}, {}, quiet);
  ASSERT_EQ(spots.size(), 3u);
  ASSERT_EQ(f.inf.elements.end_node_ids.size(), 2u * f.inf.n_elements());
  // Brute force: per node, the largest |sxx| over the ends meeting there, fibres and steps.
  std::map<std::int64_t, double> node_peak;
  for (int e = 0; e < f.inf.n_elements(); ++e) {
    for (int end = 0; end < 2; ++end) {
      std::vector<StressPoint> pts;
      for (const char* fibre : {"top", "bottom"}) {
        StressPoint p;
        p.body = "link";
        p.element_id = f.inf.elements.ids[static_cast<size_t>(e)];
        p.xi = end;
        p.fibre = fibre;
        pts.push_back(p);
      }
      const Eigen::MatrixXd G = recover::PointWeights(f.inf.elements, pts, "points");
      double& v = node_peak[f.inf.elements.end_node_ids[static_cast<size_t>(2 * e + end)]];
      v = std::max(v, recover::Superpose(f.inf, traj, G).mam_Pa.cwiseAbs().maxCoeff());
    }
  }
  EXPECT_EQ(node_peak.size(), 9u);
  std::vector<double> element_peak;
  for (const auto& [node, v] : node_peak) element_peak.push_back(v);
  std::vector<double> sorted = element_peak;
  std::sort(sorted.rbegin(), sorted.rend());
  for (size_t r = 0; r < 3; ++r) {
    EXPECT_NEAR(spots[r].peak_Pa, sorted[r], 1e-12 * sorted[0]) << "rank " << r + 1;
    // Its own history reaches the peak at the reported step.
    std::vector<StressPoint> one = {spots[r].point};
    const Eigen::MatrixXd G = recover::PointWeights(f.inf.elements, one, "points");
    EXPECT_NEAR(std::abs(recover::Superpose(f.inf, traj, G).mam_Pa(spots[r].step, 0)), spots[r].peak_Pa, 1e-12 * sorted[0]);
  }
}

// Solids: the first hot spot is the node with the largest von Mises peak of all, every hot spot
// is a local maximum of the peak field, and the field frames are the nodal von Mises of MAM at
// their steps (single precision: 1e-6 of the peak).
TEST(FullRecover, SolidHotSpotsAndFieldFramesMatchABruteForceScan) {
  TempDir dir;
  const Fixture f = Build(dir, SolidModel());
  const BodyTrajectory traj = testing::RandomTrajectory(f.modes, false, {0, 1, 2, 3, 4, 5}, {900001, 900002}, 25, 3);
  const std::vector<StressPoint> nodes = AllNodes(f.inf, StressMeasure::kVonMises);
  const Eigen::MatrixXd vm = recover::MeasureHistories(
      recover::Superpose(f.inf, traj, recover::SolidPointInfluence(f.inf, nodes, "points")).mam_Pa, nodes);
  const Eigen::VectorXd node_peak = vm.colwise().maxCoeff().transpose();
  const double peak = node_peak.maxCoeff();
  ASSERT_GT(peak, 1e3);

  const std::vector<long> frames = {0, 7, 24};
  Eigen::VectorXd times(3);
  for (int k = 0; k < 3; ++k) times[k] = traj.rdd.rows() > 0 ? static_cast<double>(frames[static_cast<size_t>(k)]) : 0.0;
  {
    FieldFileWriter field(dir.path("field.xdmf"), times, "vonmises");
    field.AddBody("block", f.inf.solid.mesh);
    int next = 0;
    Progress quiet(true, "test");
    const auto spots = recover::ScanBody(f.inf, traj, StressMeasure::kVonMises, 4, frames,
                                         [&](long, const Eigen::VectorXd& v) { field.WriteFrame("block", next++, v); }, quiet);
    field.Commit();
    // The brute-force top 4 local maxima of the peak field (nodes sharing an element are neighbours).
    const SolidMeshTable& mesh = f.inf.solid.mesh;
    std::vector<std::set<int>> neighbours(nodes.size());
    for (int e = 0; e < mesh.n_elements(); ++e) {
      for (int a : mesh.NodesOf(e)) {
        for (int b : mesh.NodesOf(e)) {
          if (a != b) neighbours[static_cast<size_t>(a)].insert(b);
        }
      }
    }
    std::vector<std::pair<double, int>> maxima;
    for (int a = 0; a < static_cast<int>(nodes.size()); ++a) {
      bool local = true;
      for (int b : neighbours[static_cast<size_t>(a)]) local = local && (node_peak[a] > node_peak[b] || (node_peak[a] == node_peak[b] && a < b));
      if (local) maxima.emplace_back(node_peak[a], a);
    }
    std::sort(maxima.rbegin(), maxima.rend());
    ASSERT_GE(maxima.size(), 2u);
    ASSERT_EQ(spots.size(), std::min<size_t>(4, maxima.size()));
    EXPECT_NEAR(spots[0].peak_Pa, peak, 1e-10 * peak);
    for (size_t r = 0; r < spots.size(); ++r) {
      EXPECT_EQ(spots[r].point.node_id, mesh.node_ids[static_cast<size_t>(maxima[r].second)]) << "hot spot " << r + 1;
      EXPECT_NEAR(spots[r].peak_Pa, maxima[r].first, 1e-10 * peak) << "hot spot " << r + 1;
    }
  }
  const H5Reader r(dir.path("field.h5"));
  const Eigen::MatrixXd stored = r.Matrix("/block/vonmises_Pa", 3, static_cast<long>(nodes.size()));
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(testing::MatricesNear(stored.row(k), vm.row(frames[static_cast<size_t>(k)]), 1e-6, peak)) << "frame " << k;
  }
  EXPECT_EQ(r.Ints("/block/topology").size(), f.inf.solid.mesh.connectivity.size() + f.inf.solid.mesh.element_ids.size());
}

// max_principal hot spots are the largest signed values (tension), not the largest magnitudes.
TEST(FullRecover, MaxPrincipalHotSpotsRankTension) {
  TempDir dir;
  const Fixture f = Build(dir, SolidModel());
  const BodyTrajectory traj = testing::RandomTrajectory(f.modes, false, {0, 1, 2, 3, 4, 5}, {900001, 900002}, 25, 3);
  const std::vector<StressPoint> nodes = AllNodes(f.inf, StressMeasure::kMaxPrincipal);
  const Eigen::MatrixXd s1 = recover::MeasureHistories(
      recover::Superpose(f.inf, traj, recover::SolidPointInfluence(f.inf, nodes, "points")).mam_Pa, nodes);
  Progress quiet(true, "test");
  const auto spots = recover::ScanBody(f.inf, traj, StressMeasure::kMaxPrincipal, 1, {}, {}, quiet, 7);
  ASSERT_EQ(spots.size(), 1u);
  EXPECT_NEAR(spots[0].peak_Pa, s1.maxCoeff(), 1e-10 * s1.cwiseAbs().maxCoeff());
  EXPECT_GT(spots[0].peak_Pa, 0.0);
}

// A point at a node's coordinates gives the node's stress influence exactly.
TEST(FullRecover, CoordinatesOfANodeEqualTheNode) {
  TempDir dir;
  const Fixture f = Build(dir, SolidModel());
  std::vector<StressPoint> pts(2);
  pts[0].kind = PointKind::kSolidNode;
  pts[0].node_id = f.inf.solid.mesh.node_ids[17];
  pts[1].kind = PointKind::kSolidCoordinates;
  pts[1].at_m = f.inf.solid.mesh.node_xyz_m.row(17).transpose();
  const recover::PointInfluence p = recover::SolidPointInfluence(f.inf, pts, "points");
  EXPECT_EQ(p.cases.middleRows(6, 6), p.cases.topRows(6));
  EXPECT_EQ(p.modes.middleRows(6, 6), p.modes.topRows(6));
}

// A point outside the mesh is refused with the points file, line and coordinates.
TEST(FullRecover, PointOutsideTheMeshIsRefused) {
  TempDir dir;
  const Fixture f = Build(dir, SolidModel());
  std::vector<StressPoint> pts(1);
  pts[0].name = "far";
  pts[0].body = "block";
  pts[0].kind = PointKind::kSolidCoordinates;
  pts[0].at_m = Eigen::Vector3d(10, 0, 0);
  pts[0].line = 7;
  try {
    recover::SolidPointInfluence(f.inf, pts, "points.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("points.toml:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lies in no element"), std::string::npos) << e.what();
  }
}

TEST(FullRecover, StressFileVersion3RoundTrip) {
  TempDir dir;
  StressData d;
  d.time_s = Eigen::VectorXd::LinSpaced(4, 0, 0.3);
  d.points = {"a", "b"};
  d.point_bodies = {"x", "x"};
  d.point_quantities = {"sxx", "vonmises"};
  d.point_locations = {"element 1", "node 3"};
  d.methods = {"mam", "mdm"};
  d.stress_Pa = {Eigen::MatrixXd::Random(4, 2), Eigen::MatrixXd::Random(4, 2)};
  d.residual_bodies = {"x"};
  d.residual = Eigen::MatrixXd::Random(4, 1);
  d.mam_mdm_max_Pa = Eigen::VectorXd::Random(2);
  d.mam_mdm_time_s = Eigen::VectorXd::Random(2);
  d.mam_range_Pa = Eigen::VectorXd::Random(2);
  d.hotspots.criterion = "vonmises";
  d.hotspots.method = "mam";
  d.hotspots.point = {1};
  d.hotspots.peak_Pa = Eigen::VectorXd::Constant(1, 5e6);
  d.hotspots.time_s = Eigen::VectorXd::Constant(1, 0.2);
  StressData::Fatigue fat;
  fat.method = "mam";
  fat.spec = "s";
  fat.damage = fat.max_range_Pa = fat.equivalent_range_Pa = fat.cycles = Eigen::VectorXd::Random(2);
  d.fatigue = {fat};
  WriteStressFile(dir.path("s.h5"), d, {"test", "", {}});
  const StressData e = ReadStressFile(dir.path("s.h5"));
  EXPECT_EQ(e.point_locations, d.point_locations);
  EXPECT_EQ(e.residual, d.residual);
  EXPECT_EQ(e.mam_mdm_max_Pa, d.mam_mdm_max_Pa);
  EXPECT_EQ(e.hotspots.point, d.hotspots.point);
  EXPECT_EQ(e.hotspots.peak_Pa, d.hotspots.peak_Pa);
  ASSERT_EQ(e.fatigue.size(), 1u);
  EXPECT_EQ(e.fatigue[0].damage, fat.damage);
  EXPECT_EQ(e.fatigue[0].method, "mam");
  EXPECT_EQ(e.fatigue[0].spec, "s");
  EXPECT_EQ(e.fatigue[0].cycles, fat.cycles);
  EXPECT_EQ(e.mam_mdm_time_s, d.mam_mdm_time_s);
  EXPECT_EQ(e.mam_range_Pa, d.mam_range_Pa);
  EXPECT_EQ(e.hotspots.time_s, d.hotspots.time_s);
  EXPECT_EQ(e.hotspots.criterion, "vonmises");
  EXPECT_EQ(e.hotspots.method, "mam");
}

}  // namespace
}  // namespace flexstress
