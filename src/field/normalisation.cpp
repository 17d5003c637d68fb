#include "field/normalisation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <unsupported/Eigen/IterativeSolvers>

#include "field/algebraic_coarsening.hpp"
#include "field/conjugate_gradient.hpp"
#include "field/ldlt_pivots.hpp"
#include "field/multigrid_preconditioner.hpp"
#include "field/representation_vector.hpp"

namespace crossquad {

const char* normalisationName(Normalisation n) {
  switch (n) {
    case Normalisation::PaperLagrange: return "paper-lagrange";
    case Normalisation::PaperTangent: return "paper-tangent";
    case Normalisation::Newton: return "newton";
  }
  return "?";
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;

void checkFinite(const Eigen::MatrixXd& m, const char* what) {
  if (!m.allFinite()) throw std::runtime_error(std::string("cross field: NaN in ") + what);
}

/// M = T^T K_FF T, i.e. M_pq = K_pq (v_p . v_q), on the fixed pattern of K_FF, with
/// an optional diagonal added, and its solves: direct (one symbolic analysis, one LDLT
/// per solve; the pivots say whether M is positive definite) or, given a multigrid
/// preconditioner of K_FF, conjugate gradients (a direction of non-positive curvature
/// says it is not). Where the field is smooth v_p . v_q is close to 1 and M close to
/// K_FF, so K_FF's V-cycle preconditions M well.
class TangentSystem {
 public:
  enum class Outcome { Solved, NotPositiveDefinite };

  TangentSystem(const SpMat& Kff, const MultigridPreconditioner* multigrid, const NormalisationOptions& options)
      : multigrid_(multigrid), options_(options) {
    if (multigrid_) {
      K_ = Kff;
    } else {
      // Solved directly: the fill-reducing ordering once, and M kept in that order, so
      // that every factorisation reads M as it is (Eigen otherwise permutes its input
      // at every factorize: 2 ms of the paper case's 40 in WebAssembly).
      Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
      Eigen::AMDOrdering<int>()(Kff, inverse);
      const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order = inverse.inverse();
      K_ = Kff.selfadjointView<Eigen::Lower>().twistedBy(order);
      oldIndex_.resize(static_cast<std::size_t>(Kff.rows()));
      for (Eigen::Index i = 0; i < Kff.rows(); ++i)
        oldIndex_[static_cast<std::size_t>(order.indices()[i])] = static_cast<int>(i);
    }
    K_.makeCompressed();
    M_ = K_;
    diagonalPosition_.assign(static_cast<std::size_t>(M_.cols()), -1);
    for (int col = 0; col < M_.outerSize(); ++col)
      for (Eigen::Index k = M_.outerIndexPtr()[col]; k < M_.outerIndexPtr()[col + 1]; ++k)
        if (M_.innerIndexPtr()[k] == col) diagonalPosition_[col] = k;
    for (Eigen::Index p : diagonalPosition_)
      if (p < 0) throw std::runtime_error("cross field: a free vertex has no stiffness");
  }

  /// vf: f by 2, the free vectors.
  void setTangent(const Eigen::MatrixX2d& vf) {
    const Eigen::MatrixX2d& v = ordered(vf);
    const double* k = K_.valuePtr();
    double* m = M_.valuePtr();
    for (int col = 0; col < M_.outerSize(); ++col)
      for (Eigen::Index i = M_.outerIndexPtr()[col]; i < M_.outerIndexPtr()[col + 1]; ++i) {
        const int row = M_.innerIndexPtr()[i];
        m[i] = k[i] * (v(row, 0) * v(col, 0) + v(row, 1) * v(col, 1));
      }
  }
  void addDiagonal(const Eigen::VectorXd& d) {
    for (std::size_t p = 0; p < diagonalPosition_.size(); ++p)
      M_.valuePtr()[diagonalPosition_[p]] += d[oldIndex_.empty() ? static_cast<Eigen::Index>(p) : oldIndex_[p]];
  }

  /// x = M^-1 b when M is positive definite. Direct: NotPositiveDefinite when an LDLT
  /// pivot is not positive (relative to the largest; Sylvester: the pivots have the
  /// inertia of M) or the factorisation breaks down. Iterative: when CG meets a
  /// direction of non-positive curvature, or does not converge (an ill-conditioned
  /// shift; the caller shifts further).
  /// checkPivots false: M is known to be positive definite (the paper step's T^T K T),
  /// only a breakdown counts; with an iterative solve that does not converge (K's
  /// V-cycle can precondition T^T K T poorly where the field turns fast: measured on a
  /// million-triangle mesh), the step is then solved directly instead.
  Outcome solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, bool checkPivots = true) {
    if (multigrid_) {
      x = Eigen::VectorXd::Zero(b.size());
      const ConjugateGradientResult r =
          conjugateGradient([this](const Eigen::VectorXd& v) { return Eigen::VectorXd(M_ * v); },
                            [this](const Eigen::VectorXd& v) { return multigrid_->apply(v); }, b, x,
                            options_.iterativeTolerance, options_.iterativeMaxIterations);
      cgIterations += r.iterations;
      if (r.converged && !r.negativeCurvature) return Outcome::Solved;
      if (checkPivots) return Outcome::NotPositiveDefinite;
      ++directFallbacks;
    }
    return multigrid_ ? factorised(fallback_, b, x, checkPivots) : factorised(ordered_, b, x, checkPivots);
  }

  int directFallbacks = 0;  ///< iterative solves of a positive definite M that fell back to LDLT
  int cgIterations = 0;     ///< summed over the iterative solves

 private:
  /// Rows of a free-vertex array in M's order (the array itself when M is not reordered).
  const Eigen::MatrixX2d& ordered(const Eigen::MatrixX2d& a) {
    if (oldIndex_.empty()) return a;
    reordered_.resize(a.rows(), 2);
    for (std::size_t i = 0; i < oldIndex_.size(); ++i)
      reordered_.row(static_cast<Eigen::Index>(i)) = a.row(oldIndex_[i]);
    return reordered_;
  }

  template <class Solver>
  Outcome factorised(Solver& ldlt, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool checkPivots) {
    if (!analysed_) {  // once: the pattern of M never changes
      ldlt.analyzePattern(M_);
      analysed_ = true;
    }
    ldlt.factorize(M_);
    if (ldlt.info() != Eigen::Success) return Outcome::NotPositiveDefinite;
    if (checkPivots && !pivotsPositive(ldlt.vectorD())) return Outcome::NotPositiveDefinite;
    if (oldIndex_.empty()) {
      x = ldlt.solve(b);
      return Outcome::Solved;
    }
    Eigen::VectorXd bo(b.size());
    for (std::size_t i = 0; i < oldIndex_.size(); ++i) bo[static_cast<Eigen::Index>(i)] = b[oldIndex_[i]];
    const Eigen::VectorXd xo = ldlt.solve(bo);
    x.resize(b.size());
    for (std::size_t i = 0; i < oldIndex_.size(); ++i) x[oldIndex_[i]] = xo[static_cast<Eigen::Index>(i)];
    return Outcome::Solved;
  }

  SpMat K_;  ///< K_FF, in M's order
  SpMat M_;
  std::vector<Eigen::Index> diagonalPosition_;
  std::vector<int> oldIndex_;  ///< M's row i is free vertex oldIndex_[i]; empty: not reordered
  Eigen::MatrixX2d reordered_;
  const MultigridPreconditioner* multigrid_;
  const NormalisationOptions& options_;
  /// Direct solves, on M already in fill-reducing order (Upper: read without a copy).
  Eigen::SimplicialLDLT<SpMat, Eigen::Upper, Eigen::NaturalOrdering<int>> ordered_;
  /// The direct fallback of the iterative solves.
  Eigen::SimplicialLDLT<SpMat> fallback_;
  bool analysed_ = false;
};

/// Eq. 7: [A C; C^T 0] [w; lambda] = [b; 1] with A = diag(K_FF, K_FF) acting on
/// w = (x components, y components) and C the f columns (alpha_p e_p, beta_p e_{f+p}),
/// v_old(p) = (alpha_p, beta_p).
class SaddleSystem {
 public:
  SaddleSystem(const SpMat& A, const Eigen::MatrixX2d& b, const NormalisationOptions& options)
      : A_(A), b_(b), options_(options) {}

  /// Returns the f by 2 minimiser.
  Eigen::MatrixX2d solve(const Eigen::MatrixX2d& vf) {
    const SpMat& K = A_;
    const Eigen::Index f = K.rows();
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(2 * K.nonZeros() + 4 * f));
    for (int col = 0; col < K.outerSize(); ++col)
      for (SpMat::InnerIterator it(K, col); it; ++it) {
        t.emplace_back(it.row(), it.col(), it.value());
        t.emplace_back(f + it.row(), f + it.col(), it.value());
      }
    for (Eigen::Index p = 0; p < f; ++p) {
      t.emplace_back(p, 2 * f + p, vf(p, 0));
      t.emplace_back(2 * f + p, p, vf(p, 0));
      t.emplace_back(f + p, 2 * f + p, vf(p, 1));
      t.emplace_back(2 * f + p, f + p, vf(p, 1));
    }
    SpMat S(3 * f, 3 * f);
    S.setFromTriplets(t.begin(), t.end());
    S.makeCompressed();
    Eigen::VectorXd b(3 * f);
    b << b_.col(0), b_.col(1), Eigen::VectorXd::Ones(f);
    Eigen::VectorXd w;
    if (options_.saddleSolver == SaddleSolver::SparseLU) {
      if (!analysed_) {
        lu_.analyzePattern(S);
        analysed_ = true;
      }
      lu_.factorize(S);
      if (lu_.info() != Eigen::Success)
        throw std::runtime_error("cross field: the saddle-point system (eq. 7) is singular");
      w = lu_.solve(b);
    } else {
      Eigen::MINRES<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner> minres;
      minres.setTolerance(options_.minresTolerance);
      minres.setMaxIterations(static_cast<Eigen::Index>(20 * f + 100));
      minres.compute(S);
      Eigen::VectorXd guess = Eigen::VectorXd::Zero(3 * f);
      guess << vf.col(0), vf.col(1), Eigen::VectorXd::Zero(f);
      w = minres.solveWithGuess(b, guess);
    }
    Eigen::MatrixX2d out(f, 2);
    out.col(0) = w.segment(0, f);
    out.col(1) = w.segment(f, f);
    return out;
  }

 private:
  const SpMat& A_;
  const Eigen::MatrixX2d& b_;
  const NormalisationOptions& options_;
  Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu_;
  bool analysed_ = false;
};

Eigen::MatrixX2d freeRows(const Eigen::MatrixX2d& u, const ReducedSystem& sys) {
  Eigen::MatrixX2d vf(static_cast<Eigen::Index>(sys.freeVertices.size()), 2);
  for (std::size_t p = 0; p < sys.freeVertices.size(); ++p)
    vf.row(static_cast<Eigen::Index>(p)) = u.row(sys.freeVertices[p]);
  return vf;
}

/// The problem on one level, in the free unknowns w (f by 2, unit rows):
/// J(w) = w^T A w - 2 b . w + const, which on the finest level (A = K_FF, b = -K_FD u_D)
/// is the Dirichlet energy u^T K u of the whole field up to a constant.
double levelEnergy(const SpMat& A, const Eigen::MatrixX2d& b, const Eigen::MatrixX2d& w) {
  const Eigen::MatrixX2d Aw = A * w;
  return (w.array() * Aw.array()).sum() - 2.0 * (b.array() * w.array()).sum();
}

/// Nonlinear Gauss-Seidel: each free vector in turn becomes the minimiser of J over
/// its own unit circle with the others fixed, w_p = -h_p / |h_p|, h_p = sum_{q != p}
/// A_pq w_q - b_p (J = w^T A w - 2 b . w). Every update lowers J. On a prolongated
/// field it removes the interpolation's small-scale error for O(nnz) per sweep.
void gaussSeidelSweeps(const SpMat& A, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& w, int sweeps) {
  for (int sweep = 0; sweep < sweeps; ++sweep)
    for (int p = 0; p < A.outerSize(); ++p) {
      Eigen::Vector2d h = -b.row(p).transpose();
      for (SpMat::InnerIterator it(A, p); it; ++it)
        if (it.row() != p) h += it.value() * w.row(it.row()).transpose();
      const double n = h.norm();
      if (n > 0) w.row(p) = -h.transpose() / n;
    }
}

/// r_p = perp(w_p) . g_p (half the derivative of J along the rotation of w_p) and
/// lambda_p = w_p . g_p, g = A w - b (half the gradient of J).
void gradientAndMultiplier(const SpMat& A, const Eigen::MatrixX2d& b, const Eigen::MatrixX2d& w, Eigen::VectorXd& r,
                           Eigen::VectorXd& lambda) {
  const Eigen::MatrixX2d g = A * w - b;
  const Eigen::Index f = w.rows();
  r.resize(f);
  lambda.resize(f);
  for (Eigen::Index p = 0; p < f; ++p) {
    const Eigen::Vector2d a = w.row(p).transpose(), gp = g.row(p).transpose();
    r[p] = perp(a).dot(gp);
    lambda[p] = a.dot(gp);
  }
}

/// The paper's step in tangent form, unnormalised: w + s perp(w).
Eigen::MatrixX2d tangentStep(TangentSystem& ts, const Eigen::MatrixX2d& w, const Eigen::VectorXd& r) {
  ts.setTangent(w);
  Eigen::VectorXd s;
  if (ts.solve(-r, s, false) != TangentSystem::Outcome::Solved)
    throw std::runtime_error("cross field: T^T K T could not be solved (factorisation or CG failed)");
  checkFinite(s, "the paper step");
  Eigen::MatrixX2d out = w;
  for (Eigen::Index i = 0; i < w.rows(); ++i) {
    const Eigen::Vector2d a = w.row(i).transpose();
    out.row(i) = (a + s[i] * perp(a)).transpose();
  }
  return out;
}

void normaliseRows(Eigen::MatrixX2d& w) {
  for (Eigen::Index i = 0; i < w.rows(); ++i) w.row(i).normalize();
}

double maxRowChange(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b) {
  return a.rows() == 0 ? 0.0 : (a - b).rowwise().norm().maxCoeff();
}

/// w with every vector w_p rotated by t * delta_p.
Eigen::MatrixX2d rotated(const Eigen::MatrixX2d& w, const Eigen::VectorXd& delta, double t) {
  Eigen::MatrixX2d out(w.rows(), 2);
  for (Eigen::Index p = 0; p < w.rows(); ++p) {
    const double a = t * delta[p];
    const Eigen::Vector2d x = w.row(p).transpose();
    out.row(p) = (std::cos(a) * x + std::sin(a) * perp(x)).normalized().transpose();
  }
  return out;
}

struct LevelStats {
  int iterations = 0, linearSolves = 0, newtonSteps = 0, shiftedSteps = 0, paperSteps = 0, cgIterations = 0,
      directFallbacks = 0;
  bool converged = false, cancelled = false;
  double finalMaxChange = 0;
  /// In: the shift the level's first Newton step tries first. Out: the shift its
  /// first successful Newton step took (unchanged when there was none).
  double firstShift = 0;
};

/// The normalisation iteration on one level from w (unit rows), to `tolerance` or
/// `maxIterations`. energyOffset turns the level energy into J for the history and
/// the callback (finest level); history may be null (coarse levels).
void runLevel(const SpMat& A, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& w, const NormalisationOptions& options,
              Normalisation method, int warmupPaperSteps, double tolerance, int maxIterations, int level,
              double energyOffset, int& iterationCounter, int& solveCounter, LevelStats& st,
              std::vector<double>* history, const MultigridPreconditioner* multigrid) {
  const bool newton = method == Normalisation::Newton;
  TangentSystem ts(A, multigrid, options);
  struct CountCg {  // the CG iterations of this level, however it returns
    LevelStats& st;
    const TangentSystem& ts;
    ~CountCg() {
      st.cgIterations = ts.cgIterations;
      st.directFallbacks = ts.directFallbacks;
    }
  } countCg{st, ts};
  SaddleSystem saddle(A, b, options);
  // Newton: the shift to try first (0 = plain Newton). A level started from a
  // prolongated field is indefinite where the singular cores are not yet in place, and
  // each failed attempt is a whole factorisation: a level starts at the shift the
  // previous (coarser) level's start needed (measured on the quarter-circle rectangle:
  // 3 failed factorisations at every level start, 0.25 worked on all three levels).
  double nextShift = st.firstShift;
  bool firstNewtonStep = true;
  Eigen::VectorXd r, lambda;
  double J = levelEnergy(A, b, w);

  for (int it = 1; it <= maxIterations; ++it) {
    gradientAndMultiplier(A, b, w, r, lambda);
    Eigen::MatrixX2d next;
    const char* kind = level == 0 ? "paper" : "coarse-paper";
    bool stepFound = false;

    if (newton && it > warmupPaperSteps) {
      // Try H + mu diag(max(lambda, 0)), mu from nextShift upwards, until the LDLT
      // pivots say positive definite; then bound the largest rotation and backtrack on
      // J (Armijo). The shift puts back only the curvature the constraint removes
      // where it makes H indefinite: lambda_p is the energy density at p, large only in
      // the cores of singularities, so the far field (which carries the slow motion of
      // the singularities) keeps its exact Newton step; mu = 1 leaves
      // T^T A T + diag(min(lambda, 0)), positive definite.
      double mu = nextShift;
      double stationaryChange = -1;  // >= 0: the size of a Newton step that could not be taken
      const Eigen::VectorXd lambdaPlus = lambda.cwiseMax(0.0);
      for (int attempt = 0; attempt <= options.maxShifts && !stepFound; ++attempt) {
        ts.setTangent(w);
        ts.addDiagonal(-lambda + mu * lambdaPlus);
        ++st.linearSolves;
        ++solveCounter;
        Eigen::VectorXd delta;
        if (ts.solve(-r, delta) != TangentSystem::Outcome::Solved) {
          if (mu >= 1) break;
          mu = mu == 0 ? options.firstShift : std::min(1.0, 2 * mu);
          continue;
        }
        checkFinite(delta, "the Newton step");
        const double largest = delta.cwiseAbs().maxCoeff();
        if (largest > options.maxStepAngle) delta *= options.maxStepAngle / largest;
        const double slope = 2.0 * r.dot(delta);  // dJ/dt at t = 0
        // A step that cannot be taken (no descent, or no decrease of J in the line
        // search) and is below the tolerance anyway: at a minimum reached to rounding the
        // gradient and J's changes are noise, and the field is converged as it stands
        // (the paper step would cost a solve to move it by about 1e-13: measured at the
        // last iteration of the aerofoil at 203,000 triangles, where the WebAssembly
        // build's rounding met this and the native one did not). Otherwise the paper
        // step is taken. The fine tolerance on every level: on a coarse one a step of
        // 1e-3 that finds no decrease is not rounding.
        const double stepChange = 2 * std::sin(0.5 * std::min(largest, options.maxStepAngle));
        if (!(slope < 0)) {
          stationaryChange = stepChange;
          break;
        }
        double t = 1;
        for (int k = 0; k <= options.maxBacktracks; ++k, t *= 0.5) {
          Eigen::MatrixX2d trial = rotated(w, delta, t);
          const double Jt = levelEnergy(A, b, trial);
          if (Jt <= J + options.armijo * t * slope) {
            next = std::move(trial);
            stepFound = true;
            break;
          }
        }
        if (!stepFound) {
          stationaryChange = stepChange;
          break;
        }
        if (firstNewtonStep) {
          st.firstShift = mu;
          firstNewtonStep = false;
        }
        if (mu == 0) {
          kind = level == 0 ? "newton" : "coarse-newton";
          ++st.newtonSteps;
        } else {
          kind = level == 0 ? "shifted-newton" : "coarse-shifted-newton";
          ++st.shiftedSteps;
        }
        // A full step says the model is good: relax the shift; a shortened one keeps it.
        nextShift = t == 1 ? (mu < options.firstShift ? 0 : mu / 2) : mu;
      }
      if (!stepFound && stationaryChange >= 0 && stationaryChange < options.tolerance) {
        st.converged = true;
        st.finalMaxChange = stationaryChange;
        return;
      }
      if (!stepFound) nextShift = options.firstShift;
    }

    if (!stepFound) {
      // The paper's step (eq. 6-7), then normalisation.
      next = method == Normalisation::PaperLagrange ? saddle.solve(w) : tangentStep(ts, w, r);
      ++st.linearSolves;
      ++solveCounter;
      ++st.paperSteps;
      normaliseRows(next);
    }
    checkFinite(next, "the normalised field");

    const double change = maxRowChange(next, w);
    w = std::move(next);
    J = levelEnergy(A, b, w);
    if (history) history->push_back(J + energyOffset);
    st.iterations = it;
    st.finalMaxChange = change;
    ++iterationCounter;

    if (options.onIteration) {
      IterationInfo info;
      info.iteration = iterationCounter;
      info.energy = J + energyOffset;
      info.maxChange = change;
      info.linearSolves = solveCounter;
      info.step = kind;
      info.level = level;
      if (!options.onIteration(info)) {
        st.cancelled = true;
        return;
      }
    }
    if (change < tolerance) {
      st.converged = true;
      return;
    }
  }
}

}  // namespace

Eigen::MatrixX2d paperStep(const SpMat& K, const ReducedSystem& sys, const Eigen::MatrixX2d& v, Normalisation form,
                           const NormalisationOptions& options) {
  (void)K;
  const Eigen::MatrixX2d vf = freeRows(v, sys);
  Eigen::MatrixX2d wf;
  if (form == Normalisation::PaperLagrange) {
    SaddleSystem saddle(sys.Kff, sys.rhs, options);
    wf = saddle.solve(vf);
  } else {
    TangentSystem ts(sys.Kff, nullptr, options);
    Eigen::VectorXd r, lambda;
    gradientAndMultiplier(sys.Kff, sys.rhs, vf, r, lambda);
    wf = tangentStep(ts, vf, r);
  }
  Eigen::MatrixX2d out = v;
  for (std::size_t p = 0; p < sys.freeVertices.size(); ++p)
    out.row(sys.freeVertices[p]) = wf.row(static_cast<Eigen::Index>(p));
  return out;
}

CoarseningOptions coarseningOptions(const NormalisationOptions& options) {
  CoarseningOptions co;
  co.coarsestUnknowns = options.coarsestUnknowns;
  co.maxLevels = options.maxLevels;
  co.prolongationSmoothing = options.prolongationSmoothing;
  co.dropCoupling = options.dropCoupling;
  return co;
}

bool needsHierarchy(const NormalisationOptions& options, const SpMat& Kff) {
  if (Kff.rows() <= options.coarsestUnknowns) return false;
  const bool multilevel = options.method == Normalisation::Newton && options.multilevel;
  const bool iterative =
      options.method != Normalisation::PaperLagrange && Kff.nonZeros() > options.iterativeAboveNonZeros;
  return multilevel || iterative;
}

NormalisationResult normaliseField(const SpMat& K, const ReducedSystem& sys, const Eigen::MatrixX2d& linear,
                                   const NormalisationOptions& options, const std::vector<CoarseLevel>* hierarchy) {
  NormalisationResult res;
  Eigen::MatrixX2d u = linear;

  // The first normalisation. A zero of the linear field exactly at a vertex has no
  // direction: take its neighbours' (K's pattern is the vertex adjacency).
  for (int v : sys.freeVertices) {
    if (u.row(v).norm() >= options.zeroNorm) continue;
    Eigen::RowVector2d mean = Eigen::RowVector2d::Zero();
    for (SpMat::InnerIterator it(K, v); it; ++it)
      if (it.row() != v) mean += linear.row(it.row());
    u.row(v) = mean.norm() >= options.zeroNorm ? mean.normalized() : Eigen::RowVector2d(1, 0);
    ++res.zeroVectorsReplaced;
  }
  for (int v : sys.freeVertices) u.row(v).normalize();
  checkFinite(u, "the normalised linear field");
  const double J0 = dirichletEnergy(K, u);
  res.energyHistory.push_back(J0);
  res.levelUnknowns.push_back(static_cast<int>(sys.freeVertices.size()));

  if (sys.freeVertices.empty()) {
    res.field = u;
    res.converged = true;
    return res;
  }

  const SpMat& A = sys.Kff;
  const Eigen::MatrixX2d& b = sys.rhs;
  Eigen::MatrixX2d w = freeRows(u, sys);
  const double offset = J0 - levelEnergy(A, b, w);
  const bool newton = options.method == Normalisation::Newton;
  int iterationCounter = 0, solveCounter = 0;
  int fineWarmup = newton ? options.newtonWarmupPaperSteps : 0;

  // Newton, coarse to fine: the singularities of the linear field sit in a cluster and
  // must travel across the domain (on a disk from the centre to 0.8 R). Each Newton
  // step moves them by about one triangle (the quadratic model of a singular core
  // holds over about one triangle), so on the finest level alone the number of steps
  // grows like 1 / h. On the coarsest level of a Galerkin hierarchy they travel the
  // same distance in few coarse triangles; each finer level starts from the
  // interpolated coarse field, with its singularities within about a coarse triangle
  // of their place, and needs a few steps.
  // The levels below the background mesh: for the coarse-to-fine Newton and for the
  // multigrid preconditioners of the levels solved iteratively (more than
  // iterativeAboveNonZeros non-zeros).
  std::vector<CoarseLevel> ownLevels;
  if (!hierarchy && needsHierarchy(options, A)) ownLevels = coarseHierarchy(A, coarseningOptions(options));
  const std::vector<CoarseLevel>& levels = hierarchy ? *hierarchy : ownLevels;
  // multigrid(l): the V-cycle of level l (0 = the background mesh), or null for a
  // direct solve there.
  std::vector<std::unique_ptr<MultigridPreconditioner>> multigrids(levels.size() + 1);
  const bool iterativeMethod = options.method != Normalisation::PaperLagrange;
  auto multigrid = [&](std::size_t l) -> const MultigridPreconditioner* {
    const SpMat& M = l == 0 ? A : levels[l - 1].A;
    if (!iterativeMethod || l >= levels.size() || M.nonZeros() <= options.iterativeAboveNonZeros) return nullptr;
    if (!multigrids[l]) multigrids[l] = std::make_unique<MultigridPreconditioner>(M, levels, l);
    return multigrids[l].get();
  };

  double levelShift = 0;  // carried from one level's start to the next (LevelStats::firstShift)
  if (newton && options.multilevel && static_cast<int>(w.rows()) > options.coarsestUnknowns) {
    // b_l = P_l^T b_{l-1}: the Galerkin right-hand sides.
    std::vector<Eigen::MatrixX2d> levelB;
    for (const CoarseLevel& lvl : levels) {
      Eigen::MatrixX2d coarseB = lvl.P.transpose() * (levelB.empty() ? b : levelB.back());
      levelB.push_back(std::move(coarseB));
      res.levelUnknowns.push_back(static_cast<int>(lvl.A.rows()));
    }
    if (!levels.empty()) {
      // Injection of the normalised linear field down to the coarsest level (a C point
      // is a fine unknown, P is the identity on it).
      std::vector<Eigen::MatrixX2d> start{w};
      for (const CoarseLevel& lvl : levels) {
        const Eigen::MatrixX2d& fine = start.back();
        Eigen::MatrixX2d c(static_cast<Eigen::Index>(lvl.coarse.size()), 2);
        for (std::size_t k = 0; k < lvl.coarse.size(); ++k)
          c.row(static_cast<Eigen::Index>(k)) = fine.row(lvl.coarse[k]);
        start.push_back(std::move(c));
      }
      Eigen::MatrixX2d wc = start.back();
      for (int l = static_cast<int>(levels.size()); l >= 1; --l) {
        const CoarseLevel& lvl = levels[static_cast<std::size_t>(l - 1)];
        // NormalisationOptions::newtonCoarseUnknowns: Newton on the small levels and the
        // coarsest, the larger ones passed through with the sweeps below.
        const bool coarsest = l == static_cast<int>(levels.size());
        const bool large = lvl.A.rows() > options.newtonCoarseUnknowns;
        const int steps = large && !coarsest ? options.largeCoarseLevelSteps : options.maxNewtonIterations;
        LevelStats st;
        st.firstShift = levelShift;
        if (steps > 0)
          runLevel(lvl.A, levelB[static_cast<std::size_t>(l - 1)], wc, options, Normalisation::Newton,
                   coarsest ? options.newtonWarmupPaperSteps : 0, options.coarseTolerance, steps, l, 0.0,
                   iterationCounter, solveCounter, st, nullptr, multigrid(static_cast<std::size_t>(l)));
        res.cgIterations += st.cgIterations;
        res.directFallbacks += st.directFallbacks;
        levelShift = st.firstShift;
        res.coarseIterations += st.iterations;
        res.coarseLinearSolves += st.linearSolves;
        res.paperSteps += st.paperSteps;
        res.newtonSteps += st.newtonSteps;
        res.shiftedSteps += st.shiftedSteps;
        if (st.cancelled) {
          res.cancelled = true;
          break;
        }
        // Prolongation, then normalisation; a vector the interpolation cancels (a
        // singular core) keeps its injected start.
        Eigen::MatrixX2d up = lvl.P * wc;
        const Eigen::MatrixX2d& fallback = start[static_cast<std::size_t>(l - 1)];
        for (Eigen::Index i = 0; i < up.rows(); ++i) {
          const double nrm = up.row(i).norm();
          if (nrm > 1e-9)
            up.row(i) /= nrm;
          else
            up.row(i) = fallback.row(i);
        }
        wc = std::move(up);
        // The interpolation leaves an error at the scale of the finer level's
        // triangles, which the Newton steps there would remove one bounded step at a
        // time. Not before the background mesh's own steps: there it led Newton to
        // other, higher minima (gear12 J 163.36 -> 163.66, its worst quad 0.79 -> 0.68;
        // symmetric_holes 390.40 -> 392.55), while between coarse levels it kept the
        // energies within 0.3% and saved solves (paper case 36 -> 31, aerofoil 86 -> 63).
        if (options.levelStartSweeps > 0 && l >= 2)
          gaussSeidelSweeps(levels[static_cast<std::size_t>(l - 2)].A, levelB[static_cast<std::size_t>(l - 2)], wc,
                            options.levelStartSweeps);
      }
      // Keep the coarse start only if it is better than the normalised linear field
      // (it always was where measured): J then never increases after J0.
      if (!res.cancelled && levelEnergy(A, b, wc) < levelEnergy(A, b, w)) {
        w = std::move(wc);
        fineWarmup = 0;
        res.energyHistory.push_back(levelEnergy(A, b, w) + offset);
      }
    }
  }

  if (!res.cancelled) {
    LevelStats st;
    st.firstShift = levelShift;
    const int maxIterations = newton ? options.maxNewtonIterations : options.maxPaperIterations;
    runLevel(A, b, w, options, options.method, fineWarmup, options.tolerance, maxIterations, 0, offset,
             iterationCounter, solveCounter, st, &res.energyHistory, multigrid(0));
    res.cgIterations += st.cgIterations;
    res.directFallbacks += st.directFallbacks;
    res.iterativeFineLevel = multigrid(0) != nullptr;
    res.fineIterations = st.iterations;
    res.paperSteps += st.paperSteps;
    res.newtonSteps += st.newtonSteps;
    res.shiftedSteps += st.shiftedSteps;
    res.converged = st.converged;
    res.cancelled = st.cancelled;
    res.finalMaxChange = st.finalMaxChange;
  }
  res.iterations = iterationCounter;
  res.linearSolves = solveCounter;
  for (std::size_t p = 0; p < sys.freeVertices.size(); ++p)
    u.row(sys.freeVertices[p]) = w.row(static_cast<Eigen::Index>(p));
  res.field = std::move(u);
  return res;
}

}  // namespace crossquad
