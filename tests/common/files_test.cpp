// File contract: round trips through HDF5 and CSV are exact, readers reject wrong schema
// versions and shapes naming file and dataset, and outputs appear only when complete.
#include <cstdio>
#include <functional>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/h5_file.h"
#include "common/load_case.h"
#include "common/modes_file.h"
#include "common/trajectory_csv.h"
#include "common/trajectory_file.h"
#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::TempDir;

TrajectoryData SampleTrajectory() {
  TrajectoryData t;
  t.motion = "planar";
  const long n = 5;
  t.time_s = Eigen::VectorXd::LinSpaced(n, 0.0, 0.4);
  BodyTrajectory b;
  b.name = "coupler";
  b.fingerprint = "0123456789abcdef";
  std::srand(7);
  for (Eigen::MatrixXd* m : {&b.rdd, &b.w, &b.wd, &b.g}) *m = Eigen::MatrixXd::Random(n, 3);
  for (Eigen::MatrixXd* m : {&b.a, &b.ad, &b.add}) *m = Eigen::MatrixXd::Random(n, 2) * 1e-3;
  b.damping_ratio = Eigen::VectorXd::Constant(2, 0.03);
  b.omega_rad_s = Eigen::Vector2d(123.456789, 987.654321);
  Attachment a;
  a.name = "pin_A";
  a.node_id = 1;
  a.force_N = Eigen::MatrixXd::Random(n, 3) * 100;
  a.moment_Nm = Eigen::MatrixXd::Zero(n, 3);
  b.attachments.push_back(a);
  t.bodies.push_back(b);
  return t;
}

// A spatial nodal beam of two elements: unit quaternions, element axes that are rotations.
TrajectoryData SpatialNodalTrajectory() {
  TrajectoryData t;
  t.motion = "spatial";
  const long n = 3;
  t.time_s = Eigen::VectorXd::LinSpaced(n, 0.0, 0.2);
  BodyTrajectory b;
  b.name = "beam";
  NodalBeamStates& nb = b.nodal;
  nb.spatial = true;
  nb.model_hash = "abc";
  nb.node_ids = {1, 2, 3};
  nb.q = Eigen::MatrixXd::Zero(n, 21);
  for (long k = 0; k < n; ++k) {
    for (int i = 0; i < 3; ++i) {
      nb.q(k, 7 * i) = 0.5 * i;
      const Eigen::Vector4d p = Eigen::Vector4d(1.0, 0.1 * k, -0.2 * i, 0.3).normalized();
      nb.q.row(k).segment<4>(7 * i + 3) = p.transpose();
    }
  }
  nb.v = Eigen::MatrixXd::Random(n, 18);
  nb.elements.ids = {10, 11};
  nb.elements.section = Eigen::MatrixXd::Constant(2, kNumSectionColumns, 1e-6);
  nb.elements.section.col(kE).setConstant(2e11);
  nb.elements.length_m = Eigen::Vector2d(0.5, 0.5);
  nb.element_node_a = {1, 2};
  nb.element_node_b = {2, 3};
  nb.element_axes = Eigen::MatrixXd::Zero(2, 18);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int e = 0; e < 2; ++e) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) nb.element_axes(e, 3 * r + c) = nb.element_axes(e, 9 + 3 * r + c) = R(r, c);
    }
  }
  nb.element_GJ_Nm2 = Eigen::Vector2d(300, 300);
  t.bodies.push_back(b);
  return t;
}

// The spatial layout of nodal beams round-trips exactly, and damaged rotations or stiffness are
// refused, naming the node or element (on write here; ReadTrajectoryFile validates the same way).
TEST(Files, SpatialNodalBeamRoundTripsAndDamageIsRefused) {
  TempDir dir;
  const TrajectoryData t = SpatialNodalTrajectory();
  WriteTrajectoryFile(dir.path("t.h5"), t, {"test", "", {}});
  const TrajectoryData read = ReadTrajectoryFile(dir.path("t.h5"));
  const NodalBeamStates& back = read.Body("beam", "t.h5").nodal;
  const NodalBeamStates& in = t.bodies[0].nodal;
  EXPECT_TRUE(back.spatial);
  EXPECT_EQ(back.q, in.q);
  EXPECT_EQ(back.v, in.v);
  EXPECT_EQ(back.element_axes, in.element_axes);
  EXPECT_EQ(back.element_GJ_Nm2, in.element_GJ_Nm2);
  struct Case {
    const char* what;
    std::function<void(NodalBeamStates&)> damage;
    const char* message;
  };
  const Case cases[] = {
      {"zero quaternion", [](NodalBeamStates& b) { b.q.block<1, 4>(1, 7 + 3).setZero(); },
       "the quaternion of node 2 at step 1 (t = 0.1 s) has length 0"},
      {"sheared axes", [](NodalBeamStates& b) { b.element_axes(1, 9 + 1) += 0.1; },
       "element_axes of element 11 (node b): not a rotation"},
      {"mirrored axes", [](NodalBeamStates& b) { b.element_axes.row(0).head<3>() *= -1; },
       "element_axes of element 10 (node a): not a rotation"},
      {"GJ = 0", [](NodalBeamStates& b) { b.element_GJ_Nm2[1] = 0; }, "element_GJ_Nm2 of element 11 must be > 0"},
      {"GJ missing", [](NodalBeamStates& b) { b.element_GJ_Nm2.resize(1); }, "element_GJ_Nm2 one value per element"},
  };
  for (const auto& c : cases) {
    TrajectoryData bad = t;
    c.damage(bad.bodies[0].nodal);
    const std::string message = testing::ErrorOf([&] { WriteTrajectoryFile(dir.path("bad.h5"), bad, {"test", "", {}}); });
    EXPECT_NE(message.find(c.message), std::string::npos) << c.what << ": " << message;
  }
  // ReadTrajectoryFile runs the same validation (a file written by another program).
}

// A case label is also made for files being refused: out-of-range indices are named, not read past
// the name tables (issue 17: a case table with j = 40000).
TEST(Files, CaseLabelsOfOutOfRangeIndicesNameThem) {
  LoadCase c;
  c.kind = CaseKind::kRigid;
  c.j = 5;
  EXPECT_EQ(c.Label(), "rigid wd_z");
  c.j = 40000;
  EXPECT_NE(c.Label().find("j = 40000"), std::string::npos) << c.Label();
  EXPECT_NE(c.Label().find("out of range"), std::string::npos);
  LoadCase f;
  f.kind = CaseKind::kNodalForce;
  f.node_id = 3;
  f.component = 7;
  EXPECT_NE(f.Label().find("component = 7 (out of range)"), std::string::npos) << f.Label();
}

TEST(Files, TrajectoryHdf5AndCsvRoundTripsAreExact) {
  TempDir dir;
  const TrajectoryData t = SampleTrajectory();
  WriteTrajectoryFile(dir.path("t.h5"), t, {"test", "", {}});
  WriteTrajectoryCsv(dir.path("t.csv"), t, "coupler");
  for (const TrajectoryData& back : {ReadTrajectoryFile(dir.path("t.h5")), ReadTrajectoryCsv(dir.path("t.csv"))}) {
    ASSERT_EQ(back.bodies.size(), 1u);
    const auto& b = back.bodies[0];
    const auto& ref = t.bodies[0];
    // %.17g in the CSV is a lossless double round trip, so both compare exactly.
    EXPECT_TRUE(testing::MatricesNear(b.rdd, ref.rdd, 0.0));
    EXPECT_TRUE(testing::MatricesNear(b.add, ref.add, 0.0));
    EXPECT_TRUE(testing::MatricesNear(b.attachments[0].force_N, ref.attachments[0].force_N, 0.0));
    EXPECT_EQ(b.fingerprint, ref.fingerprint);
    EXPECT_EQ(b.attachments[0].node_id, 1);
    EXPECT_TRUE(testing::MatricesNear(b.omega_rad_s, ref.omega_rad_s, 0.0));
  }
}

// The body-frame velocity rd is optional: stored and read back exactly when present, empty when
// a file (written before it was stored, or by another program) has none.
TEST(Files, TrajectoryVelocityIsOptional) {
  TempDir dir;
  TrajectoryData t = SampleTrajectory();
  WriteTrajectoryFile(dir.path("old.h5"), t, {"test", "", {}});
  EXPECT_EQ(ReadTrajectoryFile(dir.path("old.h5")).bodies[0].rd.size(), 0);
  t.bodies[0].rd = Eigen::MatrixXd::Random(t.time_s.size(), 3);
  WriteTrajectoryFile(dir.path("new.h5"), t, {"test", "", {}});
  EXPECT_TRUE(testing::MatricesNear(ReadTrajectoryFile(dir.path("new.h5")).bodies[0].rd, t.bodies[0].rd, 0.0));
  t.bodies[0].rd = Eigen::MatrixXd::Zero(2, 3);
  try {
    WriteTrajectoryFile(dir.path("bad.h5"), t, {"test", "", {}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path("bad.h5") + ": body 'coupler' rd: expected shape (5 x 3), got (2 x 3)");
  }
}

TEST(Files, WrongSchemaVersionIsRejectedNamingFile) {
  TempDir dir;
  {
    H5Writer w(dir.path("m.h5"));
    w.Attr("/", "schema", kModesSchema);
    w.AttrInt("/", "schema_version", 99);
    w.Close();
  }
  try {
    ReadModesFile(dir.path("m.h5"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path("m.h5") + ": /: schema_version is 99, this build reads versions 1 to 2");
  }
}

TEST(Files, ShapeMismatchNamesDataset) {
  TempDir dir;
  TrajectoryData t = SampleTrajectory();
  WriteTrajectoryFile(dir.path("t.h5"), t, {"test", "", {}});
  H5Reader r(dir.path("t.h5"));
  try {
    r.Matrix("/bodies/coupler/rdd", 5, 4);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path("t.h5") + ": /bodies/coupler/rdd: expected shape (5 x 4), got (5 x 3)");
  }
}

TEST(Files, CsvNanIsRejectedWithLineAndColumn) {
  TempDir dir;
  testing::WriteText(dir.path("t.csv"), std::string("# ") + kTrajectoryCsvMagic + ": 1\n# body: b\n# fingerprint: x\n"
                                        "t_s,rdd_x\n0,1\n1,nan\n");
  try {
    ReadTrajectoryCsv(dir.path("t.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path("t.csv") + ":6: column 'rdd_x': value nan is not finite (NaN or Inf)");
  }
}

TEST(Files, AtomicOutputAppearsOnlyOnCommit) {
  TempDir dir;
  const std::string final_path = dir.path("out.h5");
  testing::WriteText(final_path, "stale result");
  {
    AtomicOutput out(final_path);
    EXPECT_FALSE(testing::FileExists(final_path)) << "a stale result must not survive a rerun";
    testing::WriteText(out.temp_path(), "partial");
    // No Commit: a failed run.
  }
  EXPECT_FALSE(testing::FileExists(final_path));
  {
    AtomicOutput out(final_path);
    testing::WriteText(out.temp_path(), "done");
    out.Commit();
  }
  EXPECT_EQ(testing::ReadText(final_path), "done");
}

}  // namespace
}  // namespace flexstress
