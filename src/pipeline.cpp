#include "pipeline.hpp"

#include "checks/quad_mesh_covers_domains.hpp"
#include "symmetry/unfold_layout.hpp"
#include "symmetry/unfold_quad_mesh.hpp"
#include "symmetry/unfold_results.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace crossquad {

namespace {
/// Remeshes with finer curved edges when the cover check finds area missing.
constexpr int kCurveRefineRounds = 2;
}  // namespace

Pipeline::Pipeline(const TriangleMeshInput& input) : mesh_(input), summary_(summarizeMesh(mesh_)) {}

Pipeline::Pipeline(const TriangleMeshInput& fundamental, const std::vector<MirrorAxis>& axes)
    : unfoldedInput_(axes.empty() ? std::nullopt : std::optional(unfoldMeshInput(fundamental, axes, unfolding_))),
      mesh_(unfoldedInput_ ? *unfoldedInput_ : fundamental),
      summary_(summarizeMesh(mesh_)) {
  if (!axes.empty()) fundamental_.emplace(fundamental);
}

const TriangleMeshInput& Pipeline::unfoldedMeshInput() const {
  if (!unfoldedInput_) throw std::logic_error("pipeline: no mirror axes, the mesh input was not unfolded");
  return *unfoldedInput_;
}

const CrossFieldResult& Pipeline::solveField(const CrossFieldOptions& options) {
  if (fundamental_) {
    fundamentalField_ = computeCrossField(*fundamental_, options);
    field_ = unfoldCrossFieldResult(*fundamentalField_, unfolding_);
  } else {
    field_ = computeCrossField(mesh_, options);
  }
  singularities_.reset();  // later stages belong to the previous field
  layout_.reset();
  quads_.reset();
  return *field_;
}

const SingularityResult& Pipeline::findSingularities(const SingularityOptions& options) {
  if (fundamental_) {
    field();
    fundamentalSingularities_ = computeSingularities(*fundamental_, fundamentalField_->field, options);
    singularities_ = unfoldSingularities(*fundamentalSingularities_,
                                         computeSingularities(mesh_, field().field, options), unfolding_);
  } else {
    singularities_ = computeSingularities(mesh_, field().field, options);
  }
  layout_.reset();
  quads_.reset();
  return *singularities_;
}

const BlockLayout& Pipeline::buildLayout(const LayoutOptions& options) {
  layoutDetails_ = {};
  quads_.reset();
  if (!fundamental_) {
    layout_ = buildBlockLayout(mesh_, field(), singularities(), options, &layoutDetails_);
    return *layout_;
  }
  singularities();
  fundamentalLayout_ =
      buildBlockLayout(*fundamental_, *fundamentalField_, *fundamentalSingularities_, options, &layoutDetails_);
  LayoutUnfoldOptions uo;
  uo.reach = options.tangentReach * layoutDetails_.h;
  layout_ = unfoldBlockLayout(*fundamentalLayout_, unfolding_, uo, &layoutSteps_);
  measureBlocks(*layout_, layoutDetails_);
  return *layout_;
}

const QuadMesh& Pipeline::meshBlocks(const QuadMeshOptions& options) {
  const BlockLayout& l = layout();
  std::ostringstream refused;
  int unrepaired = 0;
  for (const LayoutDefect& d : l.defects) {
    if (d.repaired) continue;
    if (unrepaired++ < 5)
      refused << (unrepaired > 1 ? "; " : "") << d.what << " near (" << d.where.x() << ", " << d.where.y() << ")";
  }
  if (unrepaired > 0 && summary_.narrowPassageEdges > 0)
    refused << "; the background triangulation does not resolve " << summary_.narrowPassageEdges
            << " narrow passage edge(s) (narrowest " << summary_.narrowestPassage << " near ("
            << summary_.narrowestPassageAt.x() << ", " << summary_.narrowestPassageAt.y()
            << ")): a background size below " << summary_.narrowestPassage / 2 << " resolves them";
  if (unrepaired > 0 && summary_.narrowestGap > 0 && summary_.narrowestGap < summary_.meanEdgeLength)
    refused << "; the domain has a gap of " << summary_.narrowestGap << " near (" << summary_.narrowestGapAt.x() << ", "
            << summary_.narrowestGapAt.y() << "), narrower than the mean background edge " << summary_.meanEdgeLength
            << ": the lines inside it merge; a background size of at most about " << 1.5 * summary_.narrowestGap
            << " resolves it";
  if (unrepaired > 0)
    throw std::runtime_error("quad mesh: the block layout has " + std::to_string(unrepaired) +
                             " unrepaired defect(s), meshing it would leave holes: " + refused.str());
  QuadMeshOptions withField = options;
  if (!options.sizeFieldCurves.empty()) {
    // The size field's curves as the background triangulation has them.
    withField.sizeField.segments.clear();
    for (int e = 0; e < mesh_.edgeCount(); ++e) {
      const int c = mesh_.edgeCurve(e);
      if (c >= 0 &&
          std::find(options.sizeFieldCurves.begin(), options.sizeFieldCurves.end(), c) != options.sizeFieldCurves.end())
        withField.sizeField.segments.push_back({mesh_.points()[mesh_.edge(e)[0]], mesh_.points()[mesh_.edge(e)[1]]});
    }
  }
  QuadMesh mesh = fundamental_ ? meshFundamentalBlocks(withField) : crossquad::meshBlocks(l, withField);
  QuadCoverOptions cover;
  cover.size = options.size;
  cover.curveSegments = options.curveSegments;
  std::vector<std::string> problems = checkQuadMeshCoversDomains(mesh_, mesh, cover);
  // A mesh that misses area along curves (balancing coarsened a curved edge: the small
  // inner domains of multi-domain inputs, icons) is meshed again with twice the
  // segments on the curve edges whose chords leave their curve, twice at most.
  for (int round = 0; !problems.empty() && !fundamental_ && round < kCurveRefineRounds; ++round) {
    QuadMeshOptions refined = withField;
    refined.minimumSegments = curvedEdgesToRefine(l, mesh, options.curveSegments);
    if (refined.minimumSegments.empty()) break;
    QuadMesh again = crossquad::meshBlocks(l, refined);
    std::vector<std::string> againProblems = checkQuadMeshCoversDomains(mesh_, again, cover);
    again.warnings.insert(
        again.warnings.begin(),
        "quad mesh: the mesh missed area along curves (" + problems.front() +
            "); meshed again with twice the segments on the curve edges whose chords leave their curve");
    mesh = std::move(again);
    problems = std::move(againProblems);
  }
  if (!problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
    throw std::runtime_error("quad mesh: the mesh does not cover the domains exactly: " + all);
  }
  quads_ = std::move(mesh);
  return *quads_;
}

QuadMesh Pipeline::meshFundamentalBlocks(const QuadMeshOptions& options) const {
  // The fundamental layout's axis sides are boundary edges of the axis curves, which
  // the caller's curves do not include: their points go onto the axis line here, the
  // others to the caller.
  QuadMeshOptions o = options;
  if (options.snapToCurves) {
    const SnapToCurves& outer = options.snapToCurves;
    const MirrorUnfolding& u = unfolding_;
    o.snapToCurves = [&outer, &u](const std::vector<int>& curveOfPoint, std::vector<Eigen::Vector2d>& points) {
      std::vector<int> index, curves;
      std::vector<Eigen::Vector2d> subset;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const int c = curveOfPoint[i];
        const MirrorAxis* axis = nullptr;
        for (const MirrorStep& s : u.steps)
          if (s.axis.curve == c) axis = &s.axis;
        if (axis) {
          points[i] = axis->project(points[i]);
          continue;
        }
        index.push_back(static_cast<int>(i));
        curves.push_back(c);
        subset.push_back(points[i]);
      }
      if (subset.empty()) return;
      outer(curves, subset);
      if (subset.size() != index.size())
        throw std::runtime_error("quad mesh: snapToCurves changed the number of points");
      for (std::size_t k = 0; k < index.size(); ++k) points[index[k]] = subset[k];
    };
  }
  return unfoldQuadMesh(crossquad::meshBlocks(*fundamentalLayout_, o), layoutSteps_, unfolding_);
}

const QuadMesh& Pipeline::quads() const {
  if (!quads_) throw std::logic_error("pipeline: the blocks have not been meshed (call meshBlocks first)");
  return *quads_;
}

const BlockLayout& Pipeline::layout() const {
  if (!layout_) throw std::logic_error("pipeline: the block layout has not been built (call buildLayout first)");
  return *layout_;
}

const BlockLayoutDetails& Pipeline::layoutDetails() const {
  layout();
  return layoutDetails_;
}

const CrossFieldResult& Pipeline::field() const {
  if (!field_) throw std::logic_error("pipeline: the field has not been solved yet (call solveField first)");
  return *field_;
}

const SingularityResult& Pipeline::singularities() const {
  if (!singularities_)
    throw std::logic_error("pipeline: singularities have not been computed (call findSingularities first)");
  return *singularities_;
}

}  // namespace crossquad
