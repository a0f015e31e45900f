// Bad input through the command-line tools: a clear message naming the file and what is wrong,
// exit code 1, and no output file left behind.
#include <gtest/gtest.h>

#include "common/h5_file.h"
#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::FileExists;
using testing::RunTool;
using testing::TempDir;
using testing::WriteText;

void ExpectFailure(const testing::CommandResult& r, const std::string& fragment, const std::string& output) {
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n" << r.output;
  EXPECT_FALSE(FileExists(output)) << output << " must not exist after a failed run";
  EXPECT_FALSE(FileExists(output + ".partial-")) << "no partial file";
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteText(dir.path("beam.toml"), testing::BeamModelToml(4, 3));
    ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + dir.path("beam.toml") + " -o " + dir.path("modes.h5")).exit_code, 0);
  }
  std::string Model(const std::string& from, const std::string& to) {
    std::string s = testing::BeamModelToml(4, 3);
    const auto k = s.find(from);
    EXPECT_NE(k, std::string::npos) << from;
    s.replace(k, from.size(), to);
    WriteText(dir.path("bad.toml"), s);
    return dir.path("bad.toml");
  }
  testing::CommandResult Modes(const std::string& model) {
    return RunTool("flexstress-fea", "modes -q --model " + model + " -o " + dir.path("out.h5"));
  }
  std::string ReadTextOf(const std::string& name) { return testing::ReadText(dir.path(name)); }
  // traj.h5: the ground-fixed beam of modes.h5 under a step load at node 3; the exit code of sim.
  int SimulateStepLoad() {
    WriteText(dir.path("scene.toml"),
              "[time]\nt_end_s = 0.01\noutput_step_s = 0.001\n[[bodies]]\nname = \"beam\"\n"
              "type = \"flexible\"\nground_fixed = true\nmodes_file = \"modes.h5\"\n[[loads]]\nname = \"P\"\nbody = \"beam\"\n"
              "node = 3\ndirection = [0, -1, 0]\nhistory = \"step\"\n");
    return RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("traj.h5")).exit_code;
  }
  TempDir dir;
};

TEST_F(BadInput, MissingFile) {
  ExpectFailure(Modes(dir.path("nope.toml")), dir.path("nope.toml") + ": file not found", dir.path("out.h5"));
}

TEST_F(BadInput, TomlSyntaxErrorCarriesLine) {
  const auto r = Modes(Model("E_Pa = 70.0e9", "E_Pa = = 70.0e9"));
  ExpectFailure(r, "TOML syntax error", dir.path("out.h5"));
  EXPECT_NE(r.output.find(" 6 | E_Pa = = 70.0e9"), std::string::npos) << r.output;
}

TEST_F(BadInput, UnknownKey) {
  ExpectFailure(Modes(Model("nu = 0.33", "nu = 0.33\nyoung = 1.0")), "bad.toml:8: unknown key 'material.young'",
                dir.path("out.h5"));
}

TEST_F(BadInput, NonPositiveModulus) {
  ExpectFailure(Modes(Model("E_Pa = 70.0e9", "E_Pa = -70.0e9")), "bad.toml:6: material.E_Pa: must be > 0, got -7e+10",
                dir.path("out.h5"));
  ExpectFailure(Modes(Model("E_Pa = 70.0e9", "E_Pa = 0.0")), "material.E_Pa: must be > 0, got 0", dir.path("out.h5"));
}

TEST_F(BadInput, ZeroLengthElement) {
  const std::string mesh = "line = { from_m = [0.0, 0.0, 0.0], to_m = [1.0, 0.0, 0.0], elements = 4 }";
  ExpectFailure(Modes(Model(mesh, "nodes = [[1, 0, 0, 0], [2, 0.5, 0, 0], [3, 0.5, 0, 0], [4, 0.75, 0, 0], [5, 1, 0, 0]]\n"
                                  "elements = [[1, 1, 2], [2, 2, 3], [3, 3, 4], [4, 4, 5]]")),
                "mesh: element 2 has zero length (nodes 2 and 3 coincide)", dir.path("out.h5"));
}

TEST_F(BadInput, UndefinedNode) {
  const std::string mesh = "line = { from_m = [0.0, 0.0, 0.0], to_m = [1.0, 0.0, 0.0], elements = 4 }";
  ExpectFailure(Modes(Model(mesh, "nodes = [[1, 0, 0, 0], [2, 0.25, 0, 0], [3, 0.5, 0, 0], [4, 0.75, 0, 0], [5, 1, 0, 0]]\n"
                                  "elements = [[1, 1, 2], [2, 2, 3], [3, 3, 4], [4, 4, 99]]")),
                "element 4 references node 99, which is not defined in mesh.nodes", dir.path("out.h5"));
}

TEST_F(BadInput, WrongSchemaVersion) {
  {
    H5Writer w(dir.path("old.h5"));
    w.Attr("/", "schema", "flexstress.modes");
    w.AttrInt("/", "schema_version", 0);
    w.Close();
  }
  const auto r = RunTool("flexstress-fea", "influence -q --model " + dir.path("beam.toml") + " --modes " +
                                               dir.path("old.h5") + " -o " + dir.path("out.h5"));
  ExpectFailure(r, dir.path("old.h5") + ": /: schema_version is 0, this build reads versions 1 to 2", dir.path("out.h5"));
}

TEST_F(BadInput, FingerprintMismatch) {
  // Influence from a model with another E: its modes have another fingerprint.
  const std::string other = Model("E_Pa = 70.0e9", "E_Pa = 71.0e9");
  ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + other + " -o " + dir.path("modes2.h5")).exit_code, 0);
  ASSERT_EQ(RunTool("flexstress-fea", "influence -q --model " + other + " --modes " + dir.path("modes2.h5") + " -o " +
                                          dir.path("infl2.h5")).exit_code, 0);
  ASSERT_EQ(SimulateStepLoad(), 0);
  WriteText(dir.path("points.toml"), "[[points]]\nname = \"mid\"\nbody = \"beam\"\nelement = 2\nxi = 1.0\nfibre = \"top\"\n");
  const auto r = RunTool("flexstress-recover", "-q --trajectory " + dir.path("traj.h5") + " --influence " +
                                                   dir.path("infl2.h5") + " --points " + dir.path("points.toml") + " -o " +
                                                   dir.path("out.h5") + " --csv " + dir.path("out.csv"));
  ExpectFailure(r, "fingerprint mismatch for body 'beam'", dir.path("out.h5"));
  EXPECT_FALSE(FileExists(dir.path("out.csv")));
}

TEST_F(BadInput, SolidPointOnABeam) {
  // A point with a solid's keys (node, component) on a beam body: named as such, not as a missing element.
  ASSERT_EQ(RunTool("flexstress-fea", "influence -q --model " + dir.path("beam.toml") + " --modes " + dir.path("modes.h5") +
                                          " -o " + dir.path("infl.h5")).exit_code, 0);
  ASSERT_EQ(SimulateStepLoad(), 0);
  WriteText(dir.path("points.toml"), "[[points]]\nname = \"p\"\nbody = \"beam\"\nnode = 3\ncomponent = \"vonmises\"\n");
  const auto r = RunTool("flexstress-recover", "-q --trajectory " + dir.path("traj.h5") + " --influence " + dir.path("infl.h5") +
                                                   " --points " + dir.path("points.toml") + " -o " + dir.path("out.h5"));
  ExpectFailure(r, dir.path("points.toml") + ":1: point 'p': ", dir.path("out.h5"));
  EXPECT_NE(r.output.find("is a beam: a point on it is a fibre (element, xi, fibre)"), std::string::npos) << r.output;
}

TEST_F(BadInput, NanInLoadTable) {
  WriteText(dir.path("load.csv"), "t_s,value\n0,0\n0.005,nan\n0.01,1\n");
  WriteText(dir.path("scene.toml"),
            "[time]\nt_end_s = 0.01\noutput_step_s = 0.001\n[[bodies]]\nname = \"beam\"\n"
            "type = \"flexible\"\nground_fixed = true\nmodes_file = \"modes.h5\"\n[[loads]]\nname = \"P\"\nbody = \"beam\"\nnode = 3\ndirection = [0, -1, 0]\n"
            "history = \"table\"\ntable_file = \"load.csv\"\n");
  ExpectFailure(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("out.h5")),
                dir.path("load.csv") + ":3: column 'value': value nan is not finite (NaN or Inf)", dir.path("out.h5"));
}

TEST_F(BadInput, NodeNotInBody) {
  WriteText(dir.path("scene.toml"),
            "[time]\nt_end_s = 0.01\noutput_step_s = 0.001\n[[bodies]]\nname = \"beam\"\n"
            "type = \"flexible\"\nground_fixed = true\nmodes_file = \"modes.h5\"\n[[loads]]\nname = \"P\"\nbody = \"beam\"\nnode = 42\ndirection = [0, -1, 0]\n"
            "history = \"step\"\n");
  ExpectFailure(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("out.h5")),
                "scene.toml:12: loads[1].node: body 'beam' has no node 42", dir.path("out.h5"));
}

// Scenes of the folded fixed_body kind and its time keys get a message naming the new keys.
TEST_F(BadInput, OldSceneKindAndTimeKeysNameTheNewOnes) {
  const std::string body = "[[bodies]]\nname = \"beam\"\ntype = \"flexible\"\nground_fixed = true\nmodes_file = \"modes.h5\"\n";
  WriteText(dir.path("scene.toml"), "[scene]\nkind = \"fixed_body\"\n[time]\nt_end_s = 0.01\noutput_step_s = 0.001\n" + body);
  ExpectFailure(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("out.h5")),
                "scene.toml:2: scene.kind: the fixed_body kind was folded into the one scene kind: remove the key and give "
                "each body type = \"flexible\" and ground_fixed = true",
                dir.path("out.h5"));
  WriteText(dir.path("scene.toml"), "[time]\nt_end_periods = 2\noutputs_per_period = 50\n" + body);
  ExpectFailure(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("out.h5")),
                "scene.toml:2: time.t_end_periods: was renamed t_end_cycles", dir.path("out.h5"));
  WriteText(dir.path("scene.toml"), "[time]\nt_end_s = 0.01\noutput_step_s = 0.001\n" + body + "angle_deg = 30\n");
  ExpectFailure(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("out.h5")),
                "bodies[1].angle_deg: a ground-fixed body's frame is the inertial frame", dir.path("out.h5"));
  WriteText(dir.path("scene.toml"), "[time]\nt_end_s = 0.01\noutput_step_s = 0.001\n" + body);
  ExpectFailure(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " --rtol 0 -o " + dir.path("out.h5")),
                "--rtol must be finite and > 0, got 0", dir.path("out.h5"));
  ExpectFailure(RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " --set time.rtl=1e-6 -o " + dir.path("out.h5")),
                "scene.toml (--set time.rtl=1e-6): unknown key 'time.rtl'", dir.path("out.h5"));
}

// A trajectory of an older schema is refused with what to do; recover refuses to mix nodal-beam
// and modal points in one stress file and methods that do not fit the body.
TEST_F(BadInput, OldTrajectoryAndMismatchedMethods) {
  {
    H5Writer w(dir.path("old.h5"));
    w.Attr("/", "schema", "flexstress.trajectory");
    w.AttrInt("/", "schema_version", 1);
    w.Close();
  }
  WriteText(dir.path("points.toml"), "[[points]]\nname = \"mid\"\nbody = \"beam\"\nelement = 2\nxi = 1.0\nfibre = \"top\"\n");
  ExpectFailure(RunTool("flexstress-recover", "-q --trajectory " + dir.path("old.h5") + " --points " + dir.path("points.toml") +
                                                  " -o " + dir.path("out.h5")),
                "schema_version is 1, this build reads version 2 (written by an older flexstress: rerun the stage that made it",
                dir.path("out.h5"));
  // A ground-fixed beam and a nodal beam of the same model in one scene.
  WriteText(dir.path("scene.toml"),
            "[time]\nt_end_s = 0.002\noutput_step_s = 0.001\n[[bodies]]\nname = \"beam\"\ntype = \"flexible\"\n"
            "ground_fixed = true\nmodes_file = \"modes.h5\"\n[[bodies]]\nname = \"rod\"\ntype = \"nodal_beam\"\n"
            "model = \"beam.toml\"\n[[joints]]\nname = \"pin\"\ntype = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"rod\"\nnode2 = 1\n");
  const auto sim = RunTool("flexstress-sim", "-q --scene " + dir.path("scene.toml") + " -o " + dir.path("traj.h5"));
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  ASSERT_EQ(RunTool("flexstress-fea", "influence -q --model " + dir.path("beam.toml") + " --modes " + dir.path("modes.h5") +
                                          " -o " + dir.path("infl.h5")).exit_code, 0);
  WriteText(dir.path("both.toml"), ReadTextOf("points.toml") + "[[points]]\nname = \"r\"\nbody = \"rod\"\nelement = 2\nfibre = \"top\"\n");
  const std::string run = "-q --trajectory " + dir.path("traj.h5") + " --influence " + dir.path("infl.h5") + " -o " + dir.path("out.h5");
  ExpectFailure(RunTool("flexstress-recover", run + " --points " + dir.path("both.toml")),
                "points on the nodal beam 'rod' and on the modal body 'beam' need two runs of flexstress-recover", dir.path("out.h5"));
  ExpectFailure(RunTool("flexstress-recover", run + " --points " + dir.path("points.toml") + " --methods nodal"),
                "--methods nodal: the points are on the modal or rigid body 'beam', whose methods are mam and mdm", dir.path("out.h5"));
  ExpectFailure(RunTool("flexstress-recover", run + " --points " + dir.path("points.toml") + " --set points.mid.body=rod --methods mam"),
                "--methods mam: the points are on the nodal beam 'rod', whose method is nodal", dir.path("out.h5"));
}

TEST_F(BadInput, HelpAndVersion) {
  for (const char* tool : {"flexstress-fea", "flexstress-sim", "flexstress-recover"}) {
    const auto v = RunTool(tool, "--version");
    EXPECT_EQ(v.exit_code, 0) << tool;
    EXPECT_NE(v.output.find(std::string(tool) + " " + FLEXSTRESS_VERSION), std::string::npos) << v.output;
    EXPECT_EQ(RunTool(tool, "--help").exit_code, 0) << tool;
    EXPECT_EQ(RunTool(tool, "--no-such-option").exit_code, 1) << tool;
  }
}

}  // namespace
}  // namespace flexstress
