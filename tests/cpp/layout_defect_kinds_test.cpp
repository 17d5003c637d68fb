// Layout defects carry a kind (LayoutDefectKind): every kind has a name of its own
// for the bindings and the report, and on real meshes every defect's kind is the one
// its message describes, so that grouping by kind is grouping by what happened.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/mesh_input_file.hpp"
#include "layout/block_layout.hpp"
#include "pipeline.hpp"

namespace crossquad {
namespace {

constexpr int kKinds = static_cast<int>(LayoutDefectKind::ShortSide) + 1;

/// A phrase every message of the kind contains.
const std::map<LayoutDefectKind, std::string>& kindPhrases() {
  static const std::map<LayoutDefectKind, std::string> phrases = {
      {LayoutDefectKind::SeparatrixStart, ": traced with the exits found"},
      {LayoutDefectKind::TwinSeparatrix, "is the twin of an earlier one"},
      {LayoutDefectKind::LimitCycleCut, "(a limit cycle): cut where it first crosses a line"},
      {LayoutDefectKind::DegenerateSeparatrix, "is degenerate"},
      {LayoutDefectKind::StoppedSeparatrix, "stopped by the"},
      {LayoutDefectKind::LineIntoSharpTip, "which takes one quad: dropped"},
      {LayoutDefectKind::DanglingEnd, "dangling end of separatrix"},
      {LayoutDefectKind::Sliver, "sliver face at"},
      {LayoutDefectKind::Crossing, "crossing(s) of two edges with no node there"},
      {LayoutDefectKind::RepairLine, ": added a field line from"},
      {LayoutDefectKind::Lens, "(a lens between two lines)"},
      {LayoutDefectKind::SingularityWithoutLines, "has no separatrix left"},
      {LayoutDefectKind::NotSimplyConnected, "is not simply connected (no separatrix reaches this curve), refused"},
      {LayoutDefectKind::MixedDomains, "spans several domains"},
      {LayoutDefectKind::CutOpenFace, "meshed cut open along that line"},
      {LayoutDefectKind::WeakCorners, "taken as"},
      {LayoutDefectKind::CornersTakenBack, "taken back as kinks of a side"},
      {LayoutDefectKind::TooFewCorners, "corner(s) (width"},
      {LayoutDefectKind::ShortSide, "(sliver)"},
  };
  return phrases;
}

TEST(LayoutDefectKinds, EveryKindHasADistinctName) {
  std::set<std::string> names;
  for (int k = 0; k < kKinds; ++k) {
    const std::string name = layoutDefectKindName(static_cast<LayoutDefectKind>(k));
    EXPECT_NE(name, "unknown") << k;
    EXPECT_FALSE(name.empty()) << k;
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz-"), std::string::npos) << name;
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  EXPECT_EQ(kindPhrases().size(), static_cast<std::size_t>(kKinds));
}

// Meshes of tests/data with kinds of defect each is known to have (slivers of nearly
// coincident lines, gear12's limit cycles, a step of a curve taken back, a repair line
// from a reflex corner and a lens, the aerofoil's crossings and its weak corner).
TEST(LayoutDefectKinds, KindsMatchMessagesOnRealMeshes) {
  const std::map<std::string, std::vector<LayoutDefectKind>> expected = {
      {"symmetric_holes", {LayoutDefectKind::Sliver, LayoutDefectKind::WeakCorners}},
      // gear12's lines round the rim end on themselves after a full turn (TraceEnd::
      // SelfReturn) before any length bound, so no limit-cycle cut is left there.
      {"gear12", {LayoutDefectKind::Sliver}},
      {"short_edges-s1-i7", {LayoutDefectKind::WeakCorners, LayoutDefectKind::Sliver}},
      {"arcs_splines-s1-i12", {LayoutDefectKind::RepairLine, LayoutDefectKind::Lens}},
      // The aerofoil's lines pass the trailing edges a hair outside (crossings made
      // nodes, the pieces outside removed); its far field has a corner at a step.
      {"aerofoil_3element",
       {LayoutDefectKind::DanglingEnd, LayoutDefectKind::Crossing, LayoutDefectKind::Lens,
        LayoutDefectKind::WeakCorners}},
  };
  for (const auto& [name, kinds] : expected) {
    Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/" + name + ".cqmesh"));
    p.solveField();
    p.findSingularities();
    const BlockLayout& l = p.buildLayout();
    std::set<LayoutDefectKind> found;
    for (const LayoutDefect& d : l.defects) {
      const std::string& phrase = kindPhrases().at(d.kind);
      EXPECT_NE(d.what.find(phrase), std::string::npos)
          << name << ": a " << layoutDefectKindName(d.kind) << " defect says " << d.what;
      found.insert(d.kind);
    }
    for (LayoutDefectKind kind : kinds)
      EXPECT_TRUE(found.count(kind)) << name << ": no " << layoutDefectKindName(kind) << " defect";
  }
}

}  // namespace
}  // namespace crossquad
