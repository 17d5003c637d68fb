// The core pipeline in one place, stage by stage (DESIGN.md): mesh -> field ->
// singularities -> (layout -> quads). Each stage keeps its result so that a caller
// (the bindings, a test, the teaching views) can look at every step; a stage run
// before the one it needs is an error, never a silent default.
#pragma once

#include <memory>
#include <optional>

#include "field/cross_field.hpp"
#include "field/singularities.hpp"
#include "layout/block_layout.hpp"
#include "layout/build_block_layout.hpp"
#include "mesh/mesh_summary.hpp"
#include "mesh/triangle_mesh.hpp"
#include "quad/quad_mesh.hpp"
#include "symmetry/mirror_unfolding.hpp"
#include "symmetry/unfold_layout.hpp"

namespace crossquad {

class Pipeline {
 public:
  /// Builds and checks the background mesh (throws std::invalid_argument if bad).
  explicit Pipeline(const TriangleMeshInput& input);
  /// A mirror-symmetric input meshed on its fundamental domain (symmetry/): `input`
  /// is the triangulation of the half (quarter) with each axis a curve of its own;
  /// the field, singularities and layout are computed there and reflected, and
  /// mesh() and every result are the full domain's. No axes: the constructor above.
  Pipeline(const TriangleMeshInput& fundamental, const std::vector<MirrorAxis>& axes);

  const TriangleMesh& mesh() const { return mesh_; }
  /// The mesh the stages run on: the fundamental domain's, or mesh() without axes.
  const TriangleMesh& solveMesh() const { return fundamental_ ? *fundamental_ : mesh_; }
  const MirrorUnfolding& unfolding() const { return unfolding_; }
  /// With mirror axes: the full domain's mesh input, unfolded from the fundamental
  /// one (what the front end draws). Throws std::logic_error without axes (the mesh is
  /// then the caller's own input, not kept a second time).
  const TriangleMeshInput& unfoldedMeshInput() const;
  const MeshSummary& summary() const { return summary_; }

  /// Paper section 2: boundary conditions, linear step, normalisation.
  const CrossFieldResult& solveField(const CrossFieldOptions& options = {});
  /// Paper section 3.1 on the solved field.
  const SingularityResult& findSingularities(const SingularityOptions& options = {});

  /// Paper sections 3.2 and 3.3: separatrices, the planar graph, its blocks.
  const BlockLayout& buildLayout(const LayoutOptions& options = {});

  /// Paper section 4: interval assignment, transfinite interpolation, smoothing,
  /// quality. Refuses (std::runtime_error) a layout with unrepaired defects: a face
  /// left out of the blocks would leave a hole in the mesh.
  const QuadMesh& meshBlocks(const QuadMeshOptions& options);

  const CrossFieldResult& field() const;
  const SingularityResult& singularities() const;
  bool hasField() const { return field_.has_value(); }
  bool hasSingularities() const { return singularities_.has_value(); }
  const BlockLayout& layout() const;
  const BlockLayoutDetails& layoutDetails() const;
  const QuadMesh& quads() const;

 private:
  /// The quad stage on the fundamental layout, unfolded.
  QuadMesh meshFundamentalBlocks(const QuadMeshOptions& options) const;

  MirrorUnfolding unfolding_;
  std::optional<TriangleMeshInput> unfoldedInput_;
  std::optional<TriangleMesh> fundamental_;
  std::optional<CrossFieldResult> fundamentalField_;
  std::optional<SingularityResult> fundamentalSingularities_;
  std::optional<BlockLayout> fundamentalLayout_;
  std::vector<LayoutUnfoldStep> layoutSteps_;
  TriangleMesh mesh_;
  MeshSummary summary_;
  std::optional<CrossFieldResult> field_;
  std::optional<SingularityResult> singularities_;
  std::optional<BlockLayout> layout_;
  BlockLayoutDetails layoutDetails_;
  std::optional<QuadMesh> quads_;
};

}  // namespace crossquad
