#include "pipeline.hpp"

#include <stdexcept>

namespace crossquad {

Pipeline::Pipeline(const TriangleMeshInput& input) : mesh_(input), summary_(summarizeMesh(mesh_)) {}

const CrossFieldResult& Pipeline::solveField(const CrossFieldOptions& options) {
  field_ = computeCrossField(mesh_, options);
  singularities_.reset();  // later stages belong to the previous field
  layout_.reset();
  return *field_;
}

const SingularityResult& Pipeline::findSingularities(const SingularityOptions& options) {
  singularities_ = computeSingularities(mesh_, field().field, options);
  layout_.reset();
  return *singularities_;
}

const BlockLayout& Pipeline::buildLayout(const LayoutOptions& options) {
  layoutDetails_ = {};
  layout_ = buildBlockLayout(mesh_, field(), singularities(), options, &layoutDetails_);
  return *layout_;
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
  if (!singularities_) throw std::logic_error("pipeline: singularities have not been computed (call findSingularities first)");
  return *singularities_;
}

}  // namespace crossquad
