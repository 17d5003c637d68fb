// The local background edge length near a point: the mean length of the edges at
// the nearest mesh vertex. The scale of the layout's tolerances where the mesh is
// graded (the aerofoil's is graded 100:1, so one global h cannot serve as the scale
// of every tolerance).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mesh/triangle_mesh.hpp"

namespace crossquad {

class LocalSizeField {
 public:
  /// Keeps a reference to `mesh`, which must outlive the field.
  explicit LocalSizeField(const TriangleMesh& mesh);
  /// The mean edge length at the vertex nearest p (1 for a mesh without edges).
  double operator()(const Eigen::Vector2d& p) const;

 private:
  std::size_t index(const Eigen::Vector2d& p) const;
  const TriangleMesh& mesh_;
  std::vector<double> size_;
  Eigen::Vector2d lo_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> grid_;  ///< a uniform grid of the vertices, cell_ wide
};

}  // namespace crossquad
