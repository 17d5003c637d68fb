// The norm constraint (paper section 2.4): from the linear field, find the local
// minimum of J(u) = u^T K u under |u(p)| = 1 at every free vertex (Dirichlet values
// fixed) closest to it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "field/algebraic_coarsening.hpp"
#include "field/linear_field.hpp"
#include "field/multigrid_preconditioner.hpp"

namespace crossquad {

enum class Normalisation {
  /// The paper's iteration exactly: minimise J under the linearised constraint
  /// v_new(p) . v_old(p) = 1 (eq. 6) as the saddle-point system of eq. 7 (Lagrange
  /// multipliers), then normalise. Reference mode.
  PaperLagrange,
  /// The same step in tangent form: v_new(p) = v_old(p) + s_p perp(v_old(p)), one
  /// scalar per free vertex, from the SPD system T^T K T s = -T^T K v (T: the f
  /// columns perp(v_old(p))); equal to PaperLagrange to rounding, smaller and SPD.
  PaperTangent,
  /// Newton's method on the product of circles (the default): rotate each free
  /// vector by an angle d_p, with the reduced Hessian H = T^T K T - diag(lambda),
  /// lambda_p = v_p . (K v)_p, made positive definite by adding back part of
  /// diag(max(lambda, 0)) when its LDLT pivots say it is not, globalised by a bound on the largest rotation and an
  /// Armijo line
  /// search on J; the paper's step is the fallback. By default coarse to fine
  /// (NormalisationOptions::multilevel): first on a Galerkin hierarchy of the reduced
  /// system, then on the background mesh from the prolongated field.
  Newton,
};

/// How PaperLagrange solves its indefinite saddle-point system.
enum class SaddleSolver {
  SparseLU,  ///< direct (Eigen::SparseLU, COLAMD), pattern analysed once
  Minres,    ///< MINRES (Eigen unsupported), warm-started from the previous field
};

const char* normalisationName(Normalisation n);

/// What the per-iteration callback sees.
struct IterationInfo {
  int iteration = 0;     ///< 1-based
  double energy = 0;     ///< J after this iteration
  double maxChange = 0;  ///< max over vertices of |u_new(p) - u_old(p)|
  int linearSolves = 0;  ///< so far, the linear step included
  /// "paper", "newton" or "shifted-newton"; on a coarse level of the Newton
  /// hierarchy "coarse-paper", "coarse-newton" or "coarse-shifted-newton".
  const char* step = "";
  int level = 0;  ///< 0 the background mesh, l > 0 the l-th coarse level
};

struct NormalisationOptions {
  Normalisation method = Normalisation::Newton;
  /// Converged when the largest change of the field in one iteration is below this.
  double tolerance = 1e-6;
  int maxPaperIterations = 5000;  ///< bound for PaperLagrange / PaperTangent
  int maxNewtonIterations = 200;  ///< bound for Newton
  SaddleSolver saddleSolver = SaddleSolver::SparseLU;
  double minresTolerance = 1e-14;  ///< relative residual of MINRES
  /// Newton: the largest rotation of one representation vector in one step (radians;
  /// the cross turns a quarter of it). Keeps a step inside the region where the
  /// quadratic model of J means something.
  double maxStepAngle = 1.0;
  double armijo = 1e-4;  ///< sufficient decrease constant of the line search
  int maxBacktracks = 20;
  /// Newton: the first shift tried when H is not positive definite (fraction of
  /// diag(max(lambda, 0)) added back; doubled up to 1 per failed factorisation).
  double firstShift = 1.0 / 16;
  /// Newton: paper steps taken first. The linear field's zeros sit in a cluster
  /// that splits and annihilates in the first iterations; letting the paper's
  /// iteration do that picks the same branch (hence the same positions on a disk,
  /// whose continuous problem is rotation-invariant) as the reference mode.
  int newtonWarmupPaperSteps = 5;
  int maxShifts = 8;  ///< shift escalations before the paper step is used
  /// Newton, coarse to fine: solve first on a Galerkin hierarchy of the reduced
  /// system (maximal independent set coarsening, about 4 unknowns per coarse one),
  /// prolongate, and finish on the background mesh. The paper steps of
  /// newtonWarmupPaperSteps are then taken on the coarsest level. Without it the
  /// singularities move about one triangle per Newton step and the step count grows
  /// like 1 / h (measured: the disk at the default size, 4567 vertices, hits the bound
  /// of 200 iterations).
  bool multilevel = true;
  /// A level whose matrix has more non-zeros than this (the background mesh or a
  /// coarse level) is solved by conjugate gradients preconditioned by a multigrid
  /// V-cycle of its matrix (multigrid_preconditioner.hpp) instead of a sparse LDLT per
  /// step: the factorisation grows like n^1.4-1.8 on these meshes, the V-cycle like n
  /// (bench/native/field_bench.cpp). Below it LDLT is faster. Not for PaperLagrange.
  long iterativeAboveNonZeros = kIterativeAboveNonZeros;
  double iterativeTolerance = 1e-8;  ///< relative residual of those CG solves
  int iterativeMaxIterations = 500;  ///< per solve; past it the system counts as indefinite
  /// Stop coarsening at or below this many unknowns (no hierarchy below it).
  int coarsestUnknowns = 400;
  int maxLevels = 12;
  /// Damping of the Jacobi sweep smoothing the interpolation (0: plain interpolation).
  double prolongationSmoothing = 2.0 / 3;
  /// CoarseningOptions::dropCoupling of the hierarchy.
  double dropCoupling = 0.02;
  /// Newton, coarse to fine: nonlinear Gauss-Seidel sweeps (each vector turned to the
  /// minimiser of J with the others fixed) on the field prolongated to a coarse level,
  /// before that level's Newton steps (not on the background mesh: see
  /// normalisation.cpp). Cheap (O(non-zeros) per sweep) and J only decreases.
  int levelStartSweeps = 20;
  /// Coarse levels stop when the largest change is below this (the singularities are
  /// in place to well within a coarse triangle; the finest level does the rest).
  double coarseTolerance = 1e-2;
  /// Newton, coarse to fine: Newton steps are taken on the coarse levels of at most
  /// this many unknowns (and always on the coarsest, which carries the singularities
  /// from the linear field's cluster to their places); a larger coarse level gets
  /// largeCoarseLevelSteps, by default none: the field passes through it with the
  /// Gauss-Seidel sweeps alone and the background mesh finishes. A large coarse level's
  /// Galerkin operator is two to three times denser per row than the mesh's, so its
  /// steps cost nearly as much as the background mesh's, and they crept: on a
  /// 579,000-triangle disk the 79,111-unknown level took 73 steps, 41 s of 60, after
  /// which the background mesh still took 13. Measured (native; final energies within
  /// 0.6% of each other, other local minima with the same singularity counts; the
  /// background mesh took 7 to 17 steps in every case): disk and plate with a hole at
  /// 36,000 to 40,000 triangles 0.82 and 0.78 s -> 0.47 and 0.67 s, at 145,000 to
  /// 160,000 4.6 and 5.7 s -> 2.0 and 2.7 s, at 580,000 to 645,000 61 and 38 s -> 8.2
  /// and 7.3 s. Below 2,000 unknowns a step costs a few milliseconds and passing the
  /// level through led elsewhere (gear12 J 163.36 -> 163.86, the asymmetric quarter
  /// circles 38 -> 86 solves): every example but the aerofoil has all its coarse
  /// levels below it.
  int newtonCoarseUnknowns = 2000;
  int largeCoarseLevelSteps = 0;
  /// A free vector shorter than this after the linear solve is a zero of the field at
  /// a vertex: it is replaced by the normalised mean of its neighbours (or (1, 0)).
  double zeroNorm = 1e-12;
  /// Called after every iteration; returning false stops (cancelled = true).
  std::function<bool(const IterationInfo&)> onIteration;
};

struct NormalisationResult {
  Eigen::MatrixX2d field;      ///< n by 2, unit rows
  int iterations = 0;          ///< all levels
  int fineIterations = 0;      ///< on the background mesh
  int coarseIterations = 0;    ///< on the coarse levels (Newton, multilevel)
  int linearSolves = 0;        ///< factorisations + solves, this stage only, all levels
  int coarseLinearSolves = 0;  ///< of which on coarse levels (each cheaper)
  /// Unknowns per level, finest (the free vertices) first; one entry without hierarchy.
  std::vector<int> levelUnknowns;
  int newtonSteps = 0;   ///< Newton: unshifted Newton steps taken
  int shiftedSteps = 0;  ///< Newton: steps with a shifted Hessian
  int paperSteps = 0;    ///< paper steps (all of them for the paper modes)
  int zeroVectorsReplaced = 0;
  int cgIterations = 0;             ///< conjugate gradient iterations (levels solved iteratively)
  bool iterativeFineLevel = false;  ///< the background mesh level was solved by CG + multigrid
  int directFallbacks = 0;          ///< paper steps whose CG did not converge, solved by LDLT instead
  bool converged = false;
  bool cancelled = false;
  double finalMaxChange = 0;
  /// J after the first normalisation (index 0), then (multilevel Newton) J of the
  /// prolongated coarse solution, then J after every iteration on the background mesh.
  std::vector<double> energyHistory;
};

/// Runs the chosen method from `linear` (the field of linearField). Throws
/// std::runtime_error("cross field: ...") on a failed factorisation or NaN.
/// `hierarchy`: the levels below system.Kff built with coarseningOptions(options)
/// (computeCrossField shares them with the linear step); built here when null and
/// needsHierarchy.
NormalisationResult normaliseField(const Eigen::SparseMatrix<double>& K, const ReducedSystem& system,
                                   const Eigen::MatrixX2d& linear, const NormalisationOptions& options = {},
                                   const std::vector<CoarseLevel>* hierarchy = nullptr);

/// The coarsening options of the hierarchy the normalisation uses.
CoarseningOptions coarseningOptions(const NormalisationOptions& options);

/// Whether normaliseField uses a hierarchy below Kff.
bool needsHierarchy(const NormalisationOptions& options, const Eigen::SparseMatrix<double>& Kff);

/// One step of the paper's iteration from the field v (unit at free vertices),
/// before the final normalisation: the minimiser of J under v_new(p) . v(p) = 1, by
/// `form` (PaperLagrange or PaperTangent). n by 2. For tests comparing the forms.
Eigen::MatrixX2d paperStep(const Eigen::SparseMatrix<double>& K, const ReducedSystem& system, const Eigen::MatrixX2d& v,
                           Normalisation form, const NormalisationOptions& options = {});

}  // namespace crossquad
