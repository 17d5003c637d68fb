#include "pipeline.hpp"

#include <stdexcept>

namespace crossquad {

Pipeline::Pipeline(const TriangleMeshInput& input) : mesh_(input), summary_(summarizeMesh(mesh_)) {}

const CrossFieldResult& Pipeline::solveField(const CrossFieldOptions& options) {
  field_ = computeCrossField(mesh_, options);
  singularities_.reset();  // later stages belong to the previous field
  return *field_;
}

const SingularityResult& Pipeline::findSingularities(const SingularityOptions& options) {
  singularities_ = computeSingularities(mesh_, field().field, options);
  return *singularities_;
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
