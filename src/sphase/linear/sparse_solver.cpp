#include "sphase/linear/sparse_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <unsupported/Eigen/IterativeSolvers>

#ifdef SPHASE_HAVE_HYPRE
#include "sphase/linear/hypre_solver.hpp"
#endif

#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace sphase::linear {

namespace {

constexpr std::array<std::string_view, 5> kNames{"bicgstab_ilut", "bicgstab_jacobi", "gmres_ilut", "sparse_lu",
                                                 "bicgstab_boomeramg"};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using EigenMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

EigenMatrix to_eigen(const CsrMatrix& a) {
  const auto n = static_cast<Eigen::Index>(a.rows);
  Eigen::Map<const EigenMatrix> view(n, n, static_cast<Eigen::Index>(a.nonzeros()), a.row_start.data(), a.col.data(),
                                     a.value.data());
  return EigenMatrix(view);
}

// An Eigen Krylov solver whose preconditioner can outlive its matrix: Eigen builds it in
// compute(); set_matrix() swaps in the next matrix without rebuilding it.
template <class Base>
class ReusableKrylov : public Base {
 public:
  void set_matrix(const EigenMatrix& m) { this->grab(m); }
};

template <class KrylovSolver>
class EigenKrylov final : public SparseSolver {
 public:
  EigenKrylov(const Settings& s, std::string name) : settings_(s), name_(std::move(name)) {
    if constexpr (requires { solver_.preconditioner().setDroptol(0.0); }) {
      solver_.preconditioner().setDroptol(settings_.ilut_drop);
      solver_.preconditioner().setFillfactor(settings_.ilut_fill);
    }
    solver_.setTolerance(settings_.tolerance);
    solver_.setMaxIterations(settings_.max_iterations);
  }
  void invalidate() override { uses_ = -1; }
  Report solve(const CsrMatrix& a, std::span<const double> b, std::span<double> x) override {
    const auto n = static_cast<Eigen::Index>(a.rows);
    matrix_ = to_eigen(a);
    const Eigen::VectorXd guess = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    const bool reuse = uses_ >= 0 && uses_ < settings_.preconditioner_reuse && rows_ == a.rows;
    Report r = attempt(a, b, x, guess, !reuse);
    // BiCGSTAB's recurrence can stop on a residual estimate that has drifted from the true one
    // (a Poiseuille run stopped at 2e-7 against 1e-8): restart it from the current iterate.
    for (int k = 0; k < 3 && !r.converged && std::isfinite(r.residual) && r.iterations < settings_.max_iterations; ++k) {
      const Eigen::VectorXd from = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
      const Report again = attempt(a, b, x, from, false);
      r.iterations += again.iterations;
      r.solve_seconds += again.solve_seconds;
      r.residual = again.residual;
      r.converged = again.converged;
    }
    if (!r.converged && !r.rebuilt) {  // a stale preconditioner: rebuild it and try again
      const Report first = r;
      r = attempt(a, b, x, guess, true);
      r.iterations += first.iterations;
      r.solve_seconds += first.solve_seconds;
    }
    return r;
  }
  std::string name() const override { return name_; }

 private:
  Report attempt(const CsrMatrix& a, std::span<const double> b, std::span<double> x, const Eigen::VectorXd& guess,
                 bool rebuild) {
    Report r;
    const auto n = static_cast<Eigen::Index>(a.rows);
    auto t0 = Clock::now();
    bool ok = true;
    if (rebuild) {
      solver_.compute(matrix_);
      ok = solver_.info() == Eigen::Success;
      rows_ = a.rows;
      uses_ = 0;
      r.rebuilt = true;
    } else {
      solver_.set_matrix(matrix_);
    }
    ++uses_;
    r.setup_seconds = seconds_since(t0);
    t0 = Clock::now();
    Eigen::Map<const Eigen::VectorXd> bv(b.data(), n);
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    if (ok) {
      xv = solver_.solveWithGuess(bv, guess);
      r.iterations = static_cast<int>(solver_.iterations());
    } else {
      xv = guess;
    }
    r.solve_seconds = seconds_since(t0);
    r.residual = relative_residual(a, b, x);
    // The method's own test (its residual estimate, preconditioned for GMRES), checked against
    // the true residual within a factor 10.
    r.converged = ok && solver_.info() == Eigen::Success && std::isfinite(r.residual) && r.residual <= 10 * settings_.tolerance;
    return r;
  }

  Settings settings_;
  std::string name_;
  ReusableKrylov<KrylovSolver> solver_;
  EigenMatrix matrix_;
  std::size_t rows_ = 0;
  int uses_ = -1;  // solves with the current preconditioner (-1: none yet)
};

class EigenSparseLu final : public SparseSolver {
 public:
  Report solve(const CsrMatrix& a, std::span<const double> b, std::span<double> x) override {
    Report r;
    const auto n = static_cast<Eigen::Index>(a.rows);
    const Eigen::SparseMatrix<double, Eigen::ColMajor, int> m = to_eigen(a);
    auto t0 = Clock::now();
    Eigen::SparseLU<Eigen::SparseMatrix<double, Eigen::ColMajor, int>> lu;
    lu.compute(m);
    r.setup_seconds = seconds_since(t0);
    t0 = Clock::now();
    if (lu.info() == Eigen::Success) {
      Eigen::Map<const Eigen::VectorXd> bv(b.data(), n);
      Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
      xv = lu.solve(bv);
    }
    r.solve_seconds = seconds_since(t0);
    r.residual = lu.info() == Eigen::Success ? relative_residual(a, b, x) : std::nan("");
    r.converged = std::isfinite(r.residual) && r.residual <= 1e-6;
    return r;
  }
  std::string name() const override { return "sparse_lu"; }
};

}  // namespace

void CsrMatrix::multiply(std::span<const double> x, std::span<double> y) const {
  for (std::size_t i = 0; i < rows; ++i) {
    double s = 0;
    for (std::int32_t k = row_start[i]; k < row_start[i + 1]; ++k) s += value[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(col[static_cast<std::size_t>(k)])];
    y[i] = s;
  }
}

double relative_residual(const CsrMatrix& a, std::span<const double> b, std::span<const double> x) {
  double rr = 0, bb = 0;
  for (std::size_t i = 0; i < a.rows; ++i) {
    double s = 0;
    for (std::int32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k)
      s += a.value[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(a.col[static_cast<std::size_t>(k)])];
    rr += (b[i] - s) * (b[i] - s);
    bb += b[i] * b[i];
  }
  return bb > 0 ? std::sqrt(rr / bb) : std::sqrt(rr);
}

std::span<const std::string_view> method_names() { return kNames; }
std::string_view method_name(Method m) { return kNames[static_cast<std::size_t>(m)]; }
std::optional<Method> parse_method(std::string_view name) {
  for (std::size_t k = 0; k < kNames.size(); ++k)
    if (kNames[k] == name) return static_cast<Method>(k);
  return std::nullopt;
}

bool method_available(Method m) {
#ifdef SPHASE_HAVE_HYPRE
  (void)m;
  return true;
#else
  return m != Method::BicgstabBoomeramg;
#endif
}

Method default_method(int dim) {
  if (dim == 3) return Method::BicgstabJacobi;
  return method_available(Method::BicgstabBoomeramg) ? Method::BicgstabBoomeramg : Method::BicgstabIlut;
}

std::unique_ptr<SparseSolver> make_sparse_solver(const Settings& s) {
  using Ilut = Eigen::IncompleteLUT<double, int>;
  using Jacobi = Eigen::DiagonalPreconditioner<double>;
  switch (s.method) {
    case Method::BicgstabJacobi:
      return std::make_unique<EigenKrylov<Eigen::BiCGSTAB<EigenMatrix, Jacobi>>>(s, "bicgstab_jacobi");
    case Method::GmresIlut:
      return std::make_unique<EigenKrylov<Eigen::GMRES<EigenMatrix, Ilut>>>(s, "gmres_ilut");
    case Method::SparseLu:
      return std::make_unique<EigenSparseLu>();
    case Method::BicgstabBoomeramg:
#ifdef SPHASE_HAVE_HYPRE
      return make_hypre_bicgstab_boomeramg(s);
#else
      throw std::runtime_error("this build of sphase has no hypre: the bicgstab_boomeramg solver needs libhypre-dev (scripts/install-deps.sh) and a rebuild");
#endif
    case Method::BicgstabIlut: break;
  }
  return std::make_unique<EigenKrylov<Eigen::BiCGSTAB<EigenMatrix, Ilut>>>(s, "bicgstab_ilut");
}

}  // namespace sphase::linear
