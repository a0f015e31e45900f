// File contract: round trips through HDF5 and CSV are exact, readers reject wrong schema
// versions and shapes naming file and dataset, and outputs appear only when complete.
#include <cstdio>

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
