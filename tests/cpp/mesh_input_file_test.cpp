// The text mesh file round-trips exactly and names what is wrong in a bad file.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "io/mesh_input_file.hpp"

namespace crossquad {
namespace {

TEST(MeshInputFile, RoundTripsExactly) {
  TriangleMeshInput in;
  in.positions = {0, 0, 1, 0, 0.1 + 0.2, 1.0 / 3.0};
  in.triangles = {0, 1, 2};
  in.triangleDomain = {0};
  in.constrainedEdges = {0, 1, 1, 2, 2, 0};
  in.constrainedEdgeCurve = {0, 1, 2};
  in.tangentVertex = {0, 0};
  in.tangentCurve = {0, 2};
  in.tangentDirection = {1, 0, 0.6, 0.8};
  in.cornerVertices = {0};
  in.domainCount = 1;
  in.curveCount = 3;
  std::stringstream s;
  writeMeshInput(s, in);
  const TriangleMeshInput back = readMeshInput(s);
  EXPECT_EQ(back.positions, in.positions);  // bit-exact doubles
  EXPECT_EQ(back.triangles, in.triangles);
  EXPECT_EQ(back.constrainedEdgeCurve, in.constrainedEdgeCurve);
  EXPECT_EQ(back.tangentDirection, in.tangentDirection);
  EXPECT_EQ(back.cornerVertices, in.cornerVertices);
  EXPECT_EQ(back.curveCount, 3);
  EXPECT_NO_THROW({ TriangleMesh mesh(back); });
}

TEST(MeshInputFile, NamesTheBadSection) {
  std::stringstream s("crossquad-mesh 1\n1 1\npositions 4 0 0 1\n");
  try {
    readMeshInput(s);
    FAIL() << "a truncated file must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("positions"), std::string::npos) << e.what();
  }
  std::stringstream wrong("not-a-mesh 1\n");
  EXPECT_THROW(readMeshInput(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace crossquad
