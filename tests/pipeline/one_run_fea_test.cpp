// `flexstress-fea modes --influence`: the modes and influence files of one run are those of the two
// separate commands (the shared factorisation changes nothing: identical to round-off, 1e-12 of
// the largest coefficient), for a sparse-mode beam (one factorisation shared) and a free solid
// (supports differ: two factorisations); and the influence path must differ from the others.
#include <gtest/gtest.h>

#include "common/h5_file.h"
#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::FileExists;
using testing::RunTool;
using testing::SourcePath;
using testing::TempDir;

void ExpectSameMatrix(const std::string& a, const std::string& b, const std::string& dataset) {
  const Eigen::MatrixXd A = H5Reader(a).Matrix(dataset), B = H5Reader(b).Matrix(dataset);
  ASSERT_EQ(A.rows(), B.rows()) << dataset;
  ASSERT_EQ(A.cols(), B.cols()) << dataset;
  EXPECT_LE((A - B).cwiseAbs().maxCoeff(), 1e-12 * A.cwiseAbs().maxCoeff()) << dataset;
}

void ExpectOneRunEqualsTwo(TempDir& dir, const std::string& model, const std::string& set, const std::string& dataset,
                           const std::string& support_fragment) {
  const auto one = RunTool("flexstress-fea", "modes --model " + model + set + " -o " + dir.path("m1.h5") + " --influence " +
                                                 dir.path("i1.h5"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find(support_fragment), std::string::npos) << one.output;
  ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + model + set + " -o " + dir.path("m2.h5")).exit_code, 0);
  ASSERT_EQ(RunTool("flexstress-fea", "influence -q --model " + model + set + " --modes " + dir.path("m2.h5") + " -o " +
                                          dir.path("i2.h5"))
                .exit_code,
            0);
  ExpectSameMatrix(dir.path("m1.h5"), dir.path("m2.h5"), "/omega_rad_s");
  ExpectSameMatrix(dir.path("i1.h5"), dir.path("i2.h5"), dataset);
  EXPECT_EQ(H5Reader(dir.path("i1.h5")).AttrString("/", "fingerprint"), H5Reader(dir.path("m1.h5")).AttrString("/", "fingerprint"));
}

TEST(OneRunFea, SupportedBeamSharesTheFactorisation) {
  TempDir dir;
  // 600 elements (1803 dofs): sparse modes, static cases on the modal supports.
  ExpectOneRunEqualsTwo(dir, SourcePath("pipelines/beam/beam.toml"),
                        " --set mesh.line.elements=600 --set supports.2.node=601 --set influence.load_nodes=[301]",
                        "/case_resultants", "factorised once for the modes and the cases");
}

TEST(OneRunFea, FreeSolidFactorisesTwice) {
  TempDir dir;
  // The tet10 block (1743 dofs: sparse modes), free-free; its static cases hold interface A.
  testing::WriteText(dir.path("block.toml"),
                     "[body]\nname = \"block\"\nkind = \"solid\"\n[material]\nE_Pa = 70e9\nnu = 0.3\nrho_kg_m3 = 2700\n"
                     "[mesh]\nfile = \"" + SourcePath("tests/data/solid/block_tet10.msh") + "\"\n"
                     "[[interfaces]]\nname = \"A\"\nid = 9001\nset = \"END_A\"\n"
                     "[modes]\ncount = 4\nfree = true\n"
                     "[influence]\ncase_set = \"general\"\nload_nodes = [9001]\nmoments = true\n");
  ExpectOneRunEqualsTwo(dir, dir.path("block.toml"), "", "/solid/case_node_stress", "interface 'A' (node 9001) clamped");
}

TEST(OneRunFea, InfluencePathMustDiffer) {
  TempDir dir;
  const auto r = RunTool("flexstress-fea", "modes -q --model " + SourcePath("pipelines/beam/beam.toml") + " -o " +
                                               dir.path("m.h5") + " --influence " + dir.path("m.h5"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--influence"), std::string::npos) << r.output;
  EXPECT_FALSE(FileExists(dir.path("m.h5")));
}

}  // namespace
}  // namespace flexstress
