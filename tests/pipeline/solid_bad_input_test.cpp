// Bad solid meshes and body models through flexstress-fea: each refused with a message naming the
// file and the line or element, exit code 1, and no output file.
#include <gtest/gtest.h>

#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::FileExists;
using testing::ReplaceFirst;
using testing::RunTool;
using testing::TempDir;
using testing::WriteText;

// Two unit cubes of C3D8 elements along x, sharing the face x = 1.
const char* kDeck =
    "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n8, 0, 1, 1\n"
    "9, 2, 0, 0\n10, 2, 1, 0\n11, 2, 0, 1\n12, 2, 1, 1\n"
    "*ELEMENT, TYPE=C3D8, ELSET=SOLID\n1, 1, 2, 3, 4, 5, 6, 7, 8\n2, 2, 9, 10, 3, 6, 11, 12, 7\n"
    "*NSET, NSET=LEFT\n1, 4, 5, 8\n*NSET, NSET=RIGHT\n9, 10, 11, 12\n*NSET, NSET=PAIR\n1, 4\n";

const char* kModel =
    "[body]\nname = \"cubes\"\nkind = \"solid\"\n[material]\nE_Pa = 70e9\nnu = 0.3\nrho_kg_m3 = 2700\n"
    "[mesh]\nfile = \"mesh.inp\"\n"
    "[[interfaces]]\nname = \"A\"\nid = 1001\nset = \"LEFT\"\n"
    "[[supports]]\nnode = 1001\ndofs = [\"ux\", \"uy\", \"uz\", \"rx\", \"ry\", \"rz\"]\n[modes]\ncount = 3\n";

class SolidBadInput : public ::testing::Test {
 protected:
  // Runs flexstress-fea modes on the model and mesh texts; expects exit 1, the fragment in the
  // message, and no output.
  void ExpectRefused(const std::string& model, const std::string& deck, const std::string& fragment) {
    WriteText(dir.path("model.toml"), model);
    WriteText(dir.path("mesh.inp"), deck);
    const auto r = RunTool("flexstress-fea", "modes -q --model " + dir.path("model.toml") + " -o " + dir.path("out.h5"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n" << r.output;
    EXPECT_FALSE(FileExists(dir.path("out.h5")));
  }
  TempDir dir;
};

TEST_F(SolidBadInput, TheValidModelRuns) {
  WriteText(dir.path("model.toml"), kModel);
  WriteText(dir.path("mesh.inp"), kDeck);
  const auto r = RunTool("flexstress-fea", "modes -q --model " + dir.path("model.toml") + " -o " + dir.path("out.h5"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(SolidBadInput, UnsupportedElementType) {
  ExpectRefused(kModel, ReplaceFirst(kDeck, "TYPE=C3D8,", "TYPE=C3D15,"),
                dir.path("mesh.inp") + ":14: element type C3D15 is not supported");
}

TEST_F(SolidBadInput, DuplicateElementId) {
  ExpectRefused(kModel, ReplaceFirst(kDeck, "2, 2, 9, 10, 3, 6, 11, 12, 7", "1, 2, 9, 10, 3, 6, 11, 12, 7"),
                dir.path("mesh.inp") + ":16: element 1 is defined twice");
}

TEST_F(SolidBadInput, InvertedElement) {
  ExpectRefused(kModel, ReplaceFirst(kDeck, "2, 2, 9, 10, 3, 6, 11, 12, 7", "2, 6, 11, 12, 7, 2, 9, 10, 3"),
                dir.path("mesh.inp") + ":16: element 2 (hex8) is inverted or degenerate");
}

TEST_F(SolidBadInput, UnknownSet) {
  ExpectRefused(ReplaceFirst(kModel, "set = \"LEFT\"", "set = \"BORE\""), kDeck,
                "node set 'BORE' is not in the mesh " + dir.path("mesh.inp") + " (its sets: LEFT, PAIR, RIGHT, SOLID)");
}

TEST_F(SolidBadInput, DisconnectedMesh) {
  std::string deck = ReplaceFirst(kDeck, "12, 2, 1, 1\n", "12, 2, 1, 1\n20, 5, 0, 0\n21, 6, 0, 0\n22, 5, 1, 0\n23, 5, 0, 1\n");
  deck = ReplaceFirst(deck, "*NSET, NSET=LEFT", "*ELEMENT, TYPE=C3D4, ELSET=SOLID\n3, 20, 21, 22, 23\n*NSET, NSET=LEFT");
  ExpectRefused(kModel, deck, dir.path("mesh.inp") + ": the mesh is not connected: 2 separate parts");
}

TEST_F(SolidBadInput, InterfaceSetTooSmall) {
  ExpectRefused(ReplaceFirst(kModel, "set = \"LEFT\"", "set = \"PAIR\""), kDeck,
                "set 'PAIR' has 2 node(s); an interface needs at least 3");
}

TEST_F(SolidBadInput, MeshWithoutNodeSets) {
  std::string deck(kDeck);
  deck = ReplaceFirst(deck.substr(0, deck.find("*NSET")), ", ELSET=SOLID", "");
  ExpectRefused(kModel, deck, dir.path("mesh.inp") + ": the mesh has no node sets");
}

TEST_F(SolidBadInput, UnusedNode) {
  ExpectRefused(kModel, ReplaceFirst(kDeck, "12, 2, 1, 1\n", "12, 2, 1, 1\n99, 7, 7, 7\n"),
                dir.path("mesh.inp") + ": 1 node(s) belong to no element of the body (99)");
}

TEST_F(SolidBadInput, BodyWithoutMass) {
  ExpectRefused(ReplaceFirst(kModel, "rho_kg_m3 = 2700", "rho_kg_m3 = 0"), kDeck, dir.path("model.toml") + ":7:");
  ExpectRefused(ReplaceFirst(kModel, "rho_kg_m3 = 2700\n", ""), kDeck, "rho_kg_m3");
}

TEST_F(SolidBadInput, UndefinedNodeAndMissingFile) {
  ExpectRefused(kModel, ReplaceFirst(kDeck, "1, 1, 2, 3, 4, 5, 6, 7, 8", "1, 1, 2, 3, 4, 5, 6, 7, 88"),
                dir.path("mesh.inp") + ":15: element 1 references node 88, which is not defined");
  ExpectRefused(ReplaceFirst(kModel, "mesh.inp", "missing.msh"), kDeck, dir.path("missing.msh") + ": cannot open the mesh file");
}

}  // namespace
}  // namespace flexstress
