// Reliability (issue 17, item 1): inputs that crashed a tool or were taken silently, each refused
// through the command-line tool with a message naming the file, the key or item and the value,
// exit code 1, and no output or partial file left. The catalogue of refusals is
// docs/reliability.md; each row names the test that backs it.
#include <cstdio>
#include <filesystem>
#include <vector>

#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>  // Debian
#endif

#include <gtest/gtest.h>

#include "common/influence_file.h"
#include "common/modes_file.h"
#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::FileExists;
using testing::ReplaceFirst;
using testing::RunTool;
using testing::TempDir;
using testing::WriteText;

// A step load on node 3 of the ground-fixed beam of modes.h5 (testing::BeamModelToml(4, 3)).
const char* kStepScene =
    "[time]\nt_end_s = 0.01\noutput_step_s = 0.001\n[[bodies]]\nname = \"beam\"\ntype = \"flexible\"\n"
    "ground_fixed = true\nmodes_file = \"modes.h5\"\n[[loads]]\nname = \"P\"\nbody = \"beam\"\nnode = 3\n"
    "direction = [0, -1, 0]\nhistory = \"step\"\n";

class Reliability : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteText(dir.path("beam.toml"), testing::BeamModelToml(4, 3));
    ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + dir.path("beam.toml") + " -o " + dir.path("modes.h5")).exit_code, 0);
  }
  // Exit 1, `fragment` in the message, and neither `output` nor any partial file in the directory.
  void ExpectRefused(const testing::CommandResult& r, const std::string& fragment, const std::string& output = "") {
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n" << r.output;
    // The message as a user sees it, without the temporary directory (docs/reliability.md quotes it).
    std::string shown = r.output;
    for (auto k = shown.find(dir.dir() + "/"); k != std::string::npos; k = shown.find(dir.dir() + "/")) {
      shown.erase(k, dir.dir().size() + 1);
    }
    std::printf("refused: %s", shown.c_str());
    const std::string out = output.empty() ? dir.path("out.h5") : output;
    EXPECT_FALSE(FileExists(out)) << out << " must not exist after a failed run";
    for (const auto& entry : std::filesystem::directory_iterator(dir.dir())) {
      EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << "left behind: " << entry.path();
    }
  }
  // bad.toml: the beam model with `from` replaced by `to`.
  std::string Model(const std::string& from, const std::string& to, const std::string& extra = "") {
    WriteText(dir.path("bad.toml"), ReplaceFirst(testing::BeamModelToml(4, 3, extra), from, to));
    return dir.path("bad.toml");
  }
  testing::CommandResult Modes(const std::string& model, const std::string& more = "") {
    return RunTool("flexstress-fea", "modes -q --model " + model + " -o " + dir.path("out.h5") + more);
  }
  // scene.toml: the step-load scene with `from` replaced by `to`; the result of sim on it.
  testing::CommandResult Sim(const std::string& from, const std::string& to, const std::string& more = "") {
    WriteText(dir.path("scene.toml"), ReplaceFirst(kStepScene, from, to));
    return RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("out.h5") + more);
  }
  // infl.h5, traj.h5 and points.toml of the beam: a valid recover run, which the tests spoil.
  void PrepareRecover() {
    ASSERT_EQ(RunTool("flexstress-fea", "influence -q --model " + dir.path("beam.toml") + " --modes " + dir.path("modes.h5") +
                                            " -o " + dir.path("infl.h5")).exit_code, 0);
    WriteText(dir.path("scene.toml"), kStepScene);
    ASSERT_EQ(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("traj.h5")).exit_code, 0);
    WriteText(dir.path("points.toml"), "[[points]]\nname = \"mid\"\nbody = \"beam\"\nelement = 2\nxi = 1.0\nfibre = \"top\"\n");
    ASSERT_EQ(Recover(dir.path("infl.h5")).exit_code, 0);
    std::filesystem::remove(dir.path("out.h5"));
  }
  testing::CommandResult Recover(const std::string& influence) {
    return RunTool("flexstress-recover", "-q --trajectory " + dir.path("traj.h5") + " --influence " + influence +
                                             " --points " + dir.path("points.toml") + " -o " + dir.path("out.h5"));
  }
  // bad.h5: a copy of infl.h5 with entry (row, col) of one dataset rewritten, as a user's script
  // would (through the HDF5 C API: the library's writers cannot write what they would not make).
  std::string EditedInfluence(const std::string& dataset, long row, long col, double value) {
    std::filesystem::copy_file(dir.path("infl.h5"), dir.path("bad.h5"), std::filesystem::copy_options::overwrite_existing);
    RewriteEntry(dir.path("bad.h5"), dataset, row, col, value);
    return dir.path("bad.h5");
  }
  static void RewriteEntry(const std::string& path, const std::string& dataset, long row, long col, double value) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0) << path;
    const hid_t data = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
    ASSERT_GE(data, 0) << dataset;
    const hid_t space = H5Dget_space(data);
    hsize_t dims[2] = {1, 1};
    const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
    ASSERT_TRUE(rank == 1 || rank == 2) << dataset;
    const hsize_t cols = rank == 2 ? dims[1] : 1;
    std::vector<double> values(dims[0] * cols);
    ASSERT_GE(H5Dread(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    values.at(static_cast<size_t>(row) * cols + static_cast<size_t>(col)) = value;
    ASSERT_GE(H5Dwrite(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    H5Sclose(space);
    H5Dclose(data);
    ASSERT_GE(H5Fclose(file), 0);
  }
  TempDir dir;
};

// ---- fea: crashes -------------------------------------------------------------------------------

// One element with both nodes pinned in ux, uy (lumped mass: only the two rotations are free and
// they carry no mass), and a model with every dof supported: Eigen asserted on an empty matrix.
TEST_F(Reliability, ModesOfABodyWhoseFreeDofsCarryNoMass) {
  const std::string one = "[body]\nname = \"one\"\nkind = \"planar_frame\"\n[material]\nE_Pa = 70e9\nrho_kg_m3 = 2700\n"
                          "[section]\nshape = \"rectangle\"\nb_m = 0.02\nh_m = 0.01\n"
                          "[mesh]\nline = { from_m = [0.0, 0.0, 0.0], to_m = [1.0, 0.0, 0.0], elements = 1 }\n"
                          "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\"]\n[[supports]]\nnode = 2\ndofs = [\"ux\", \"uy\"]\n"
                          "[modes]\ncount = 1\n";
  WriteText(dir.path("one.toml"), one);
  ExpectRefused(Modes(dir.path("one.toml")),
                dir.path("one.toml") + ": body 'one': the free dofs carry no mass: none of its 2 free dofs has mass");
  ExpectRefused(Modes(dir.path("one.toml"), " --influence " + dir.path("infl_out.h5")), "the free dofs carry no mass");
  EXPECT_FALSE(FileExists(dir.path("infl_out.h5")));
  WriteText(dir.path("pinned.toml"), testing::ReplaceAll(one, "[\"ux\", \"uy\"]", "[\"ux\", \"uy\", \"rz\"]"));
  ExpectRefused(Modes(dir.path("pinned.toml")),
                dir.path("pinned.toml") + ": body 'one': no free dofs: the supports hold every dof of its 2 node(s)");
  ExpectRefused(Modes(dir.path("pinned.toml"), " --influence " + dir.path("infl_out.h5")), "no free dofs");
  EXPECT_FALSE(FileExists(dir.path("infl_out.h5")));
}

// rho = 1e-320 (a denormal) made the mass matrix underflow; now outside the accepted densities.
TEST_F(Reliability, DenormalDensity) {
  ExpectRefused(Modes(Model("rho_kg_m3 = 2700.0", "rho_kg_m3 = 1e-320")),
                "bad.toml:8: material.rho_kg_m3: 9.99989e-321 kg/m^3 is outside the accepted range [0.001, 1e+06] kg/m^3");
}

// ---- fea: silent acceptances ------------------------------------------------------------------

TEST_F(Reliability, MaterialConstantsOutsideTheirRange) {
  ExpectRefused(Modes(Model("E_Pa = 70.0e9", "E_Pa = 1e308")),
                "bad.toml:6: material.E_Pa: 1e+308 Pa is outside the accepted range [1000, 1e+18] Pa");
  ExpectRefused(Modes(Model("E_Pa = 70.0e9", "E_Pa = 1e-300")),
                "bad.toml:6: material.E_Pa: 1e-300 Pa is outside the accepted range [1000, 1e+18] Pa");
  ExpectRefused(Modes(Model("rho_kg_m3 = 2700.0", "rho_kg_m3 = 1e-30")),
                "bad.toml:8: material.rho_kg_m3: 1e-30 kg/m^3 is outside the accepted range [0.001, 1e+06] kg/m^3");
}

// Ids written as floats were truncated (2.5 -> 2); duplicate frame element ids were taken.
TEST_F(Reliability, FloatAndDuplicateIds) {
  const std::string line = "line = { from_m = [0.0, 0.0, 0.0], to_m = [1.0, 0.0, 0.0], elements = 4 }";
  const std::string nodes = "nodes = [[1, 0, 0, 0], [2, 0.25, 0, 0], [3, 0.5, 0, 0], [4, 0.75, 0, 0], [5, 1, 0, 0]]\n";
  ExpectRefused(Modes(Model(line, ReplaceFirst(nodes, "[2, 0.25", "[2.5, 0.25") +
                                      "elements = [[1, 1, 2], [2, 2, 3], [3, 3, 4], [4, 4, 5]]")),
                "bad.toml:14: mesh.nodes: node id 2.5 is not an integer");
  ExpectRefused(Modes(Model(line, nodes + "elements = [[1, 1, 2], [1.7, 2, 3], [3, 3, 4], [4, 4, 5]]")),
                "bad.toml:15: mesh.elements: element id 1.7 is not an integer");
  ExpectRefused(Modes(Model(line, nodes + "elements = [[1, 1, 2], [2, 2, 3.5], [3, 3, 4], [4, 4, 5]]")),
                "bad.toml:15: mesh.elements: element 2: node id 3.5 is not an integer");
  ExpectRefused(Modes(Model(line, nodes + "elements = [[1, 1, 2], [1, 2, 3], [3, 3, 4], [4, 4, 5]]")),
                "bad.toml:15: mesh.elements: element 1 defined twice");
  ExpectRefused(Modes(Model("node = 1\n", "node = 1.5\n")), "bad.toml:16: supports[1].node: expected an integer (got 1.5)");
  ExpectRefused(Modes(Model("load_nodes = [3]", "load_nodes = [2.5]")),
                "influence.load_nodes: expected an array of integers (got 2.5)");
}

// A spatial frame's y_hint: zero was taken as "default axes"; parallel to an element it was
// reported as a missing support.
TEST_F(Reliability, YHintZeroOrParallel) {
  const std::string spatial =
      "[body]\nname = \"s\"\nkind = \"spatial_frame\"\n[material]\nE_Pa = 70e9\nrho_kg_m3 = 2700\n"
      "[section]\nshape = \"rectangle\"\nb_m = 0.02\nh_m = 0.01\n"
      "[mesh]\nline = { from_m = [0.0, 0.0, 0.0], to_m = [1.0, 0.0, 0.0], elements = 4 }\ny_hint = [0, 1, 0]\n"
      "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\", \"uz\", \"rx\", \"ry\", \"rz\"]\n[modes]\ncount = 2\n";
  WriteText(dir.path("s.toml"), spatial);
  ASSERT_EQ(Modes(dir.path("s.toml")).exit_code, 0) << "the valid spatial frame runs";
  std::filesystem::remove(dir.path("out.h5"));
  WriteText(dir.path("s.toml"), ReplaceFirst(spatial, "y_hint = [0, 1, 0]", "y_hint = [0, 0, 0]"));
  ExpectRefused(Modes(dir.path("s.toml")),
                "s.toml:13: mesh.y_hint: is zero: it must be a vector in the local x-y plane (omit it for the default axes)");
  WriteText(dir.path("s.toml"), ReplaceFirst(spatial, "y_hint = [0, 1, 0]", "y_hint = [2, 0, 0]"));
  ExpectRefused(Modes(dir.path("s.toml")),
                "s.toml:13: mesh.y_hint: (2, 0, 0) is parallel to element 1 (nodes 1 and 2): it must point across the "
                "element");
}

// A 1e-9 m element in a 1 m beam and a 1e300 kg point mass were reported as missing supports.
TEST_F(Reliability, TinyElementAndHugePointMassAreNamed) {
  const std::string line = "line = { from_m = [0.0, 0.0, 0.0], to_m = [1.0, 0.0, 0.0], elements = 4 }";
  ExpectRefused(Modes(Model(line, "nodes = [[1, 0, 0, 0], [2, 0.5, 0, 0], [3, 0.500000001, 0, 0], [4, 1, 0, 0], [5, 1.5, 0, 0]]\n"
                                  "elements = [[1, 1, 2], [2, 2, 3], [3, 3, 4], [4, 4, 5]]")),
                "bad.toml:13: mesh: element 2 (nodes 2 and 3) is 1e-09 m long, 2e-09 times the longest element (0.5 m): "
                "below 0.0001 of it the stiffness cannot be factorised accurately");
  ExpectRefused(Modes(Model("[modes]", "[[point_masses]]\nnode = 3\nmass_kg = 1e300\n[modes]")),
                "bad.toml:23: point_masses[1].mass_kg: 1e+300 kg is more than 1e+06 times the mass of the body's elements "
                "(0.54 kg)");
}

// More than a quarter of the modes of a 30003-dof frame took the dense eigensolver: about 40 GB,
// a bare std::bad_alloc after minutes. Refused before any eigen work, with the count to ask for.
TEST_F(Reliability, DenseEigensolverBeyondItsSize) {
  WriteText(dir.path("big.toml"), ReplaceFirst(testing::BeamModelToml(10000, 3), "count = 3", "count = 8000"));
  ExpectRefused(Modes(dir.path("big.toml")),
                "big.toml: [modes] count = 8000 is more than a quarter of the 30000 free dofs' modes, which needs the "
                "dense eigensolver: about 40.2 GiB at this size (it is limited to 6000 free dofs); ask for at most 7500 modes");
}

// ---- sim ----------------------------------------------------------------------------------------

// t_end_s = 1e300 overflowed the double-to-long conversion of the output count (a segfault);
// 1e12 gave a bare std::bad_alloc.
TEST_F(Reliability, OutputCountBeyondTheLimit) {
  ExpectRefused(Sim("t_end_s = 0.01", "t_end_s = 1e300"),
                "scene.toml:2: time.t_end_s: t_end_s = 1e+300 s with output_step_s = 0.001 s gives 1e+303 output steps, "
                "more than the limit of 1e+07: shorten the run or coarsen the output step");
  ExpectRefused(Sim("t_end_s = 0.01", "t_end_s = 1e12"), "gives 1e+15 output steps, more than the limit of 1e+07");
  ExpectRefused(Sim("t_end_s = 0.01\noutput_step_s = 0.001", "t_end_cycles = 1e9\noutputs_per_cycle = 100"),
                "scene.toml:2: time.t_end_cycles: t_end_s = ");
}

TEST_F(Reliability, TolerancesOutsideTheirRange) {
  ExpectRefused(Sim("output_step_s = 0.001\n", "output_step_s = 0.001\nrtol = 1e-30\n"),
                "scene.toml:4: time.rtol: 1e-30 is outside the accepted range [1e-14, 0.01]");
  ExpectRefused(Sim("output_step_s = 0.001\n", "output_step_s = 0.001\natol = 1e300\n"),
                "scene.toml:4: time.atol: 1e+300 is outside the accepted range [1e-20, 0.01] (the absolute error of every "
                "coordinate and velocity: m, rad, modal coordinates in sqrt(kg) m, and their rates)");
  ExpectRefused(Sim("", "", " --rtol 1e-30"), "--rtol 1e-30 is outside the accepted range [1e-14, 0.01]");
  ExpectRefused(Sim("", "", " --atol 1e300"), "--atol 1e+300 is outside the accepted range [1e-20, 0.01]");
}

// Duplicate load names: reported at the scene line (they once failed in the HDF5 writer, against
// the temporary file).
TEST_F(Reliability, DuplicateLoadNameNamesTheSceneLine) {
  ExpectRefused(Sim("history = \"step\"\n", "history = \"step\"\n[[loads]]\nname = \"P\"\nbody = \"beam\"\nnode = 2\n"
                                            "direction = [0, -1, 0]\nhistory = \"step\"\n"),
                "scene.toml:16: loads[2].name: 'P' is already the name of a joint or load");
}

// A modes file brought by a user: frequencies and node masses are checked on read.
TEST_F(Reliability, ModesFileValuesCheckedOnRead) {
  ModesData d = ReadModesFile(dir.path("modes.h5"));
  d.omega_rad_s[1] = -d.omega_rad_s[1];
  WriteModesFile(dir.path("bad_modes.h5"), d, {"reliability_test", "", {}});
  ExpectRefused(Sim("modes_file = \"modes.h5\"", "modes_file = \"bad_modes.h5\""),
                dir.path("bad_modes.h5") + ": /omega_rad_s: mode 2: omega = -");
  d = ReadModesFile(dir.path("modes.h5"));
  d.node_mass_kg[2] = -1.0;
  WriteModesFile(dir.path("bad_modes.h5"), d, {"reliability_test", "", {}});
  ExpectRefused(Sim("modes_file = \"modes.h5\"", "modes_file = \"bad_modes.h5\""),
                dir.path("bad_modes.h5") + ": /node_mass_kg: node 3: mass -1 kg, must be >= 0");
}

// ---- recover: influence files checked on read ---------------------------------------------------

// The case table of an influence file (columns kind, mode, j, k, node_id, component): a rigid
// term index far out of range (j = 40000) crashed recover; every column is now checked on read.
TEST_F(Reliability, InfluenceCaseTableCheckedOnRead) {
  PrepareRecover();
  const InfluenceData d = ReadInfluenceFile(dir.path("infl.h5"));
  const long last = static_cast<long>(d.cases.size()) - 1;  // the beam's cases: 3 modes, then fx, fy at node 3
  ASSERT_EQ(d.cases[static_cast<size_t>(last)].kind, CaseKind::kNodalForce);
  auto rigid_j = [&](double j) {
    EditedInfluence("/cases", 0, 0, 0.0);  // kind: rigid
    RewriteEntry(dir.path("bad.h5"), "/cases", 0, 2, j);
    return dir.path("bad.h5");
  };
  ExpectRefused(Recover(rigid_j(40000)), dir.path("bad.h5") + ": /cases: row 0: rigid term 40000 is not one of 0..11");
  ExpectRefused(Recover(rigid_j(1e300)), dir.path("bad.h5") + ": /cases: row 0: j = 1e+300 is out of range");
  ExpectRefused(Recover(rigid_j(2.5)), "/cases: row 0: entries must be integers");
  ExpectRefused(Recover(EditedInfluence("/cases", 0, 0, 9)), "/cases: row 0: unknown case kind 9");
  ExpectRefused(Recover(EditedInfluence("/cases", 0, 1, 7)), "/cases: row 0: mode index 7 outside the 3 modes");
  const std::string row = "/cases: row " + std::to_string(last) + ": ";
  ExpectRefused(Recover(EditedInfluence("/cases", last, 5, 5)), row + "component 5 is not 0..2");
  ExpectRefused(Recover(EditedInfluence("/cases", last, 4, 99)),
                row + "case 'force node 99 fy' is at node 99, which the body does not have");
}

// Section properties and frequencies of an influence file: E = 0, A = 0, Iz < 0 and omega = 0
// are refused on read.
TEST_F(Reliability, InfluenceSectionCheckedOnRead) {
  PrepareRecover();
  for (const auto& [column, value] : {std::pair{kE, 0.0}, {kA, 0.0}, {kIz, -1e-9}}) {
    ExpectRefused(Recover(EditedInfluence("/section", 1, column, value)),
                  dir.path("bad.h5") + ": /section: row 1 (element 2): E, A, Iy and Iz must be > 0");
  }
  ExpectRefused(Recover(EditedInfluence("/omega_rad_s", 0, 0, 0.0)), "/omega_rad_s: mode 1: omega = 0 rad/s, must be > 0");
}

}  // namespace
}  // namespace flexstress
