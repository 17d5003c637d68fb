#include "field/normalisation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <unsupported/Eigen/IterativeSolvers>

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
/// an optional diagonal added; one symbolic analysis, one numeric factorisation per
/// call of factorize().
class TangentSystem {
 public:
  explicit TangentSystem(const SpMat& Kff) : Kff_(Kff), M_(Kff) {
    M_.makeCompressed();
    diagonalPosition_.assign(static_cast<std::size_t>(M_.cols()), -1);
    for (int col = 0; col < M_.outerSize(); ++col)
      for (Eigen::Index k = M_.outerIndexPtr()[col]; k < M_.outerIndexPtr()[col + 1]; ++k)
        if (M_.innerIndexPtr()[k] == col) diagonalPosition_[col] = k;
    for (Eigen::Index p : diagonalPosition_)
      if (p < 0) throw std::runtime_error("cross field: a free vertex has no stiffness");
    ldlt_.analyzePattern(M_);
  }

  /// vf: f by 2, the free vectors.
  void setTangent(const Eigen::MatrixX2d& vf) {
    const double* k = Kff_.valuePtr();
    double* m = M_.valuePtr();
    for (int col = 0; col < M_.outerSize(); ++col)
      for (Eigen::Index i = M_.outerIndexPtr()[col]; i < M_.outerIndexPtr()[col + 1]; ++i) {
        const int row = M_.innerIndexPtr()[i];
        m[i] = k[i] * (vf(row, 0) * vf(col, 0) + vf(row, 1) * vf(col, 1));
      }
  }
  void addDiagonal(const Eigen::VectorXd& d) {
    for (std::size_t p = 0; p < diagonalPosition_.size(); ++p)
      M_.valuePtr()[diagonalPosition_[p]] += d[static_cast<Eigen::Index>(p)];
  }
  /// False when the factorisation broke down (zero pivot).
  bool factorize() {
    ldlt_.factorize(M_);
    return ldlt_.info() == Eigen::Success;
  }
  /// All LDLT pivots positive (relative to the largest): the matrix is positive
  /// definite. (Sylvester: the pivots of a symmetric LDLT have the inertia of M.)
  bool positiveDefinite() const {
    const Eigen::VectorXd& D = ldlt_.vectorD();
    return D.size() == 0 || D.minCoeff() > 1e-12 * D.cwiseAbs().maxCoeff();
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return ldlt_.solve(b); }

 private:
  const SpMat& Kff_;
  SpMat M_;
  std::vector<Eigen::Index> diagonalPosition_;
  Eigen::SimplicialLDLT<SpMat> ldlt_;
};

/// Eq. 7: [A C; C^T 0] [w; lambda] = [b; 1] with A = diag(K_FF, K_FF) acting on
/// w = (x components, y components) and C the f columns (alpha_p e_p, beta_p e_{f+p}),
/// v_old(p) = (alpha_p, beta_p).
class SaddleSystem {
 public:
  SaddleSystem(const ReducedSystem& sys, const NormalisationOptions& options)
      : sys_(sys), options_(options) {}

  /// Returns the f by 2 minimiser.
  Eigen::MatrixX2d solve(const Eigen::MatrixX2d& vf) {
    const SpMat& K = sys_.Kff;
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
    b << sys_.rhs.col(0), sys_.rhs.col(1), Eigen::VectorXd::Ones(f);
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
  const ReducedSystem& sys_;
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

/// r_p = perp(v_p) . (K v)_p (half the derivative of J along the rotation of v_p) and
/// lambda_p = v_p . (K v)_p, for the free vertices.
void gradientAndMultiplier(const SpMat& K, const ReducedSystem& sys, const Eigen::MatrixX2d& u,
                           Eigen::VectorXd& r, Eigen::VectorXd& lambda) {
  const Eigen::MatrixX2d Ku = K * u;
  const Eigen::Index f = static_cast<Eigen::Index>(sys.freeVertices.size());
  r.resize(f);
  lambda.resize(f);
  for (Eigen::Index p = 0; p < f; ++p) {
    const int v = sys.freeVertices[static_cast<std::size_t>(p)];
    const Eigen::Vector2d a = u.row(v).transpose(), g = Ku.row(v).transpose();
    r[p] = perp(a).dot(g);
    lambda[p] = a.dot(g);
  }
}

/// The paper's step in tangent form, unnormalised: v + s perp(v).
Eigen::MatrixX2d tangentStep(TangentSystem& ts, const ReducedSystem& sys,
                             const Eigen::MatrixX2d& u, const Eigen::VectorXd& r) {
  const Eigen::MatrixX2d vf = freeRows(u, sys);
  ts.setTangent(vf);
  if (!ts.factorize()) throw std::runtime_error("cross field: T^T K T could not be factorised");
  const Eigen::VectorXd s = ts.solve(-r);
  checkFinite(s, "the paper step");
  Eigen::MatrixX2d out = u;
  for (std::size_t p = 0; p < sys.freeVertices.size(); ++p) {
    const Eigen::Index i = static_cast<Eigen::Index>(p);
    const Eigen::Vector2d a = vf.row(i).transpose();
    out.row(sys.freeVertices[p]) = (a + s[i] * perp(a)).transpose();
  }
  return out;
}

void normaliseFree(Eigen::MatrixX2d& u, const ReducedSystem& sys) {
  for (int v : sys.freeVertices) u.row(v).normalize();
}

double maxFreeChange(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b,
                     const ReducedSystem& sys) {
  double m = 0;
  for (int v : sys.freeVertices) m = std::max(m, (a.row(v) - b.row(v)).norm());
  return m;
}

/// u with every free vector v_p rotated by t * delta_p.
Eigen::MatrixX2d rotated(const Eigen::MatrixX2d& u, const ReducedSystem& sys,
                         const Eigen::VectorXd& delta, double t) {
  Eigen::MatrixX2d out = u;
  for (std::size_t p = 0; p < sys.freeVertices.size(); ++p) {
    const int v = sys.freeVertices[p];
    const double a = t * delta[static_cast<Eigen::Index>(p)];
    const Eigen::Vector2d x = u.row(v).transpose();
    out.row(v) = (std::cos(a) * x + std::sin(a) * perp(x)).normalized().transpose();
  }
  return out;
}

}  // namespace

Eigen::MatrixX2d paperStep(const SpMat& K, const ReducedSystem& sys, const Eigen::MatrixX2d& v,
                           Normalisation form, const NormalisationOptions& options) {
  if (form == Normalisation::PaperLagrange) {
    SaddleSystem saddle(sys, options);
    const Eigen::MatrixX2d wf = saddle.solve(freeRows(v, sys));
    Eigen::MatrixX2d out = v;
    for (std::size_t p = 0; p < sys.freeVertices.size(); ++p)
      out.row(sys.freeVertices[p]) = wf.row(static_cast<Eigen::Index>(p));
    return out;
  }
  TangentSystem ts(sys.Kff);
  Eigen::VectorXd r, lambda;
  gradientAndMultiplier(K, sys, v, r, lambda);
  return tangentStep(ts, sys, v, r);
}

NormalisationResult normaliseField(const SpMat& K, const ReducedSystem& sys,
                                   const Eigen::MatrixX2d& linear,
                                   const NormalisationOptions& options) {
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
  normaliseFree(u, sys);
  checkFinite(u, "the normalised linear field");
  double J = dirichletEnergy(K, u);
  res.energyHistory.push_back(J);

  const bool newton = options.method == Normalisation::Newton;
  const int maxIterations = newton ? options.maxNewtonIterations : options.maxPaperIterations;
  if (sys.freeVertices.empty()) {
    res.field = u;
    res.converged = true;
    return res;
  }

  TangentSystem ts(sys.Kff);
  SaddleSystem saddle(sys, options);
  double nextShift = 0;  // Newton: the shift to try first (0 = plain Newton)
  Eigen::VectorXd r, lambda;

  for (int it = 1; it <= maxIterations; ++it) {
    gradientAndMultiplier(K, sys, u, r, lambda);
    Eigen::MatrixX2d next;
    const char* kind = "paper";
    bool stepFound = false;

    if (newton && it > options.newtonWarmupPaperSteps) {
      // Try H + mu I, mu from nextShift upwards, until the LDLT pivots say positive
      // definite; then bound the largest rotation and backtrack on J (Armijo).
      // The shift H + mu diag(max(lambda, 0)), mu in [0, 1], puts back only the
      // curvature the constraint removes where it makes H indefinite: lambda_p is the
      // energy density at p, large only in the cores of singularities, so the far
      // field (which carries the slow motion of the singularities) keeps its exact
      // Newton step; mu = 1 leaves T^T K T + diag(min(lambda, 0)), positive definite.
      double mu = nextShift;
      const Eigen::MatrixX2d vf = freeRows(u, sys);
      const Eigen::VectorXd lambdaPlus = lambda.cwiseMax(0.0);
      for (int attempt = 0; attempt <= options.maxShifts && !stepFound; ++attempt) {
        ts.setTangent(vf);
        ts.addDiagonal(-lambda + mu * lambdaPlus);
        ++res.linearSolves;
        if (!ts.factorize() || !ts.positiveDefinite()) {
          if (mu >= 1) break;
          mu = mu == 0 ? options.firstShift : std::min(1.0, 2 * mu);
          continue;
        }
        Eigen::VectorXd delta = ts.solve(-r);
        checkFinite(delta, "the Newton step");
        const double largest = delta.cwiseAbs().maxCoeff();
        if (largest > options.maxStepAngle) delta *= options.maxStepAngle / largest;
        const double slope = 2.0 * r.dot(delta);  // dJ/dt at t = 0
        if (!(slope < 0)) break;                  // no descent: take the paper step
        double t = 1;
        for (int b = 0; b <= options.maxBacktracks; ++b, t *= 0.5) {
          Eigen::MatrixX2d trial = rotated(u, sys, delta, t);
          const double Jt = dirichletEnergy(K, trial);
          if (Jt <= J + options.armijo * t * slope) {
            next = std::move(trial);
            stepFound = true;
            break;
          }
        }
        if (!stepFound) break;
        if (mu == 0) {
          kind = "newton";
          ++res.newtonSteps;
        } else {
          kind = "shifted-newton";
          ++res.shiftedSteps;
        }
        // A full step says the model is good: relax the shift; a shortened one keeps it.
        nextShift = t == 1 ? (mu < options.firstShift ? 0 : mu / 2) : mu;
      }
      if (!stepFound) nextShift = options.firstShift;
    }

    if (!stepFound) {
      // The paper's step (eq. 6-7), then normalisation.
      if (options.method == Normalisation::PaperLagrange) {
        const Eigen::MatrixX2d wf = saddle.solve(freeRows(u, sys));
        next = u;
        for (std::size_t p = 0; p < sys.freeVertices.size(); ++p)
          next.row(sys.freeVertices[p]) = wf.row(static_cast<Eigen::Index>(p));
      } else {
        next = tangentStep(ts, sys, u, r);
      }
      ++res.linearSolves;
      ++res.paperSteps;
      normaliseFree(next, sys);
      kind = "paper";
    }
    checkFinite(next, "the normalised field");

    const double change = maxFreeChange(next, u, sys);
    u = std::move(next);
    J = dirichletEnergy(K, u);
    res.energyHistory.push_back(J);
    res.iterations = it;
    res.finalMaxChange = change;

    if (options.onIteration) {
      IterationInfo info;
      info.iteration = it;
      info.energy = J;
      info.maxChange = change;
      info.linearSolves = res.linearSolves;
      info.step = kind;
      if (!options.onIteration(info)) {
        res.cancelled = true;
        break;
      }
    }
    if (change < options.tolerance) {
      res.converged = true;
      break;
    }
  }
  res.field = std::move(u);
  return res;
}

}  // namespace crossquad
