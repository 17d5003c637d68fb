// The directionality field of paper section 2, from the background triangulation to
// the converged unit representation field: boundary conditions -> linear step (2.3)
// -> normalisation (2.4).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "field/boundary_conditions.hpp"
#include "field/linear_field.hpp"
#include "field/normalisation.hpp"
#include "mesh/triangle_mesh.hpp"

namespace crossquad {

struct CrossFieldOptions {
  BoundaryConditionOptions boundary;
  LinearFieldOptions linear;
  NormalisationOptions normalisation;  ///< method (default Newton), tolerance, bounds, callback
};

struct CrossFieldResult {
  Eigen::MatrixX2d field;        ///< n by 2: unit representation vectors (cos 4t, sin 4t)
  Eigen::MatrixX2d linearField;  ///< n by 2: the solution of the linear step, |u| <= 1
  double energyLinear = 0;       ///< J of the linear field
  double energyFinal = 0;        ///< J of the returned field
  int iterations = 0;            ///< normalisation iterations
  int linearSolves = 0;          ///< the linear step (1) plus every normalisation solve
  bool converged = false;        ///< max change fell below the tolerance
  bool cancelled = false;        ///< the callback returned false
  double finalMaxChange = 0;
  double maxNormDeviation = 0;  ///< max over vertices of | |u| - 1 |
  std::string solver;           ///< e.g. "newton+SimplicialLDLT"
  int newtonSteps = 0, shiftedSteps = 0, paperSteps = 0;
  int fineIterations = 0, coarseIterations = 0;  ///< iterations = their sum
  int coarseLinearSolves = 0;                    ///< part of linearSolves, on coarse levels
  int cgIterations = 0;            ///< conjugate gradient iterations, linear step and normalisation (large meshes)
  int directFallbacks = 0;         ///< paper steps whose CG did not converge, solved by LDLT instead
  std::vector<int> levelUnknowns;  ///< Newton hierarchy, finest first
  int dirichletVertices = 0;
  std::vector<int> freeCorners;       ///< constrained vertices left free (no direction)
  std::vector<double> energyHistory;  ///< J after the first normalisation, then per iteration
  double secondsLinear = 0, secondsNormalisation = 0;
};

/// Throws std::invalid_argument for a domain without any Dirichlet vertex and
/// std::runtime_error("cross field: ...") for a failed solve or NaN.
CrossFieldResult computeCrossField(const TriangleMesh& mesh, const CrossFieldOptions& options = {});

}  // namespace crossquad
