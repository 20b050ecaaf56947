#include "sphase/linear/hypre_solver.hpp"

// The MPI C interface only (Open MPI's and MPICH's C++ bindings would need their own library).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphase::linear {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// MPI and hypre are started once per process, by the first solver, and stopped at exit unless
// the program had started MPI itself.
void start_hypre() {
  static std::once_flag once;
  std::call_once(once, [] {
    int started = 0;
    MPI_Initialized(&started);
    if (!started) {
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("the hypre pressure solver could not start MPI");
      std::atexit([] {
        HYPRE_Finalize();
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (!finalized) MPI_Finalize();
      });
    }
    HYPRE_Init();
  });
}

void check(HYPRE_Int code, const char* what) {
  if (code != 0 && !HYPRE_CheckError(code, HYPRE_ERROR_CONV)) {
    char text[256] = {};
    HYPRE_DescribeError(code, text);
    HYPRE_ClearAllErrors();
    throw std::runtime_error(std::string("hypre: ") + what + ": " + text);
  }
  if (code != 0) HYPRE_ClearAllErrors();  // a solve that stopped unconverged: reported by the residual
}

// An IJ vector of n entries holding v.
class Vector {
 public:
  explicit Vector(HYPRE_Int n) : n_(n) {
    check(HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &ij_), "vector");
    check(HYPRE_IJVectorSetObjectType(ij_, HYPRE_PARCSR), "vector type");
    check(HYPRE_IJVectorInitialize(ij_), "vector initialise");
  }
  ~Vector() { HYPRE_IJVectorDestroy(ij_); }
  Vector(const Vector&) = delete;
  Vector& operator=(const Vector&) = delete;
  void set(std::span<const double> v, const std::vector<HYPRE_BigInt>& index) {
    check(HYPRE_IJVectorSetValues(ij_, n_, index.data(), v.data()), "vector values");
    check(HYPRE_IJVectorAssemble(ij_), "vector assemble");
    check(HYPRE_IJVectorGetObject(ij_, reinterpret_cast<void**>(&par_)), "vector object");
  }
  void get(std::span<double> v, const std::vector<HYPRE_BigInt>& index) const {
    check(HYPRE_IJVectorGetValues(ij_, n_, index.data(), v.data()), "vector read");
  }
  HYPRE_ParVector par() const { return par_; }

 private:
  HYPRE_Int n_;
  HYPRE_IJVector ij_{};
  HYPRE_ParVector par_{};
};

// An IJ matrix copied from compressed rows.
class Matrix {
 public:
  explicit Matrix(const CsrMatrix& a) {
    const auto n = static_cast<HYPRE_Int>(a.rows);
    check(HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &ij_), "matrix");
    check(HYPRE_IJMatrixSetObjectType(ij_, HYPRE_PARCSR), "matrix type");
    std::vector<HYPRE_Int> counts(a.rows), zeros(a.rows, 0);
    for (std::size_t i = 0; i < a.rows; ++i) counts[i] = a.row_start[i + 1] - a.row_start[i];
    check(HYPRE_IJMatrixSetDiagOffdSizes(ij_, counts.data(), zeros.data()), "matrix sizes");
    check(HYPRE_IJMatrixInitialize(ij_), "matrix initialise");
    std::vector<HYPRE_BigInt> rows(a.rows);
    std::iota(rows.begin(), rows.end(), HYPRE_BigInt{0});
    const std::vector<HYPRE_BigInt> cols(a.col.begin(), a.col.end());
    check(HYPRE_IJMatrixSetValues(ij_, n, counts.data(), rows.data(), cols.data(), a.value.data()), "matrix values");
    check(HYPRE_IJMatrixAssemble(ij_), "matrix assemble");
    check(HYPRE_IJMatrixGetObject(ij_, reinterpret_cast<void**>(&par_)), "matrix object");
  }
  ~Matrix() { HYPRE_IJMatrixDestroy(ij_); }
  Matrix(const Matrix&) = delete;
  Matrix& operator=(const Matrix&) = delete;
  HYPRE_ParCSRMatrix par() const { return par_; }

 private:
  HYPRE_IJMatrix ij_{};
  HYPRE_ParCSRMatrix par_{};
};

class HypreBicgstabBoomerAmg final : public SparseSolver {
 public:
  explicit HypreBicgstabBoomerAmg(const Settings& s) : settings_(s) { start_hypre(); }
  ~HypreBicgstabBoomerAmg() override { release(); }

  void invalidate() override { uses_ = -1; }
  std::string name() const override { return "bicgstab_boomeramg"; }

  Report solve(const CsrMatrix& a, std::span<const double> b, std::span<double> x) override {
    const std::vector<double> guess(x.begin(), x.end());
    const bool reuse = uses_ >= 0 && uses_ < settings_.preconditioner_reuse && rows_ == a.rows;
    Report r = attempt(a, b, x, !reuse);
    if (!r.converged && !r.rebuilt) {  // a stale preconditioner: rebuild it and try again
      const Report first = r;
      std::copy(guess.begin(), guess.end(), x.begin());
      r = attempt(a, b, x, true);
      r.iterations += first.iterations;
      r.solve_seconds += first.solve_seconds;
    }
    return r;
  }

 private:
  Report attempt(const CsrMatrix& a, std::span<const double> b, std::span<double> x, bool rebuild) {
    Report r;
    auto t0 = Clock::now();
    const auto n = static_cast<HYPRE_Int>(a.rows);
    if (index_.size() != a.rows) {
      index_.resize(a.rows);
      std::iota(index_.begin(), index_.end(), HYPRE_BigInt{0});
    }
    auto matrix = std::make_unique<Matrix>(a);
    Vector bv(n), xv(n);
    bv.set(b, index_);
    xv.set(x, index_);
    if (rebuild) {
      release();
      // One V-cycle per Krylov iteration: HMIS coarsening and extended+i interpolation with at
      // most 4 entries per row (the settings hypre recommends for 3-D problems with wide
      // stencils), hybrid symmetric Gauss-Seidel smoothing; a zero tolerance so that exactly one
      // cycle is taken.
      check(HYPRE_BoomerAMGCreate(&amg_), "BoomerAMG");
      HYPRE_BoomerAMGSetCoarsenType(amg_, 10);
      HYPRE_BoomerAMGSetInterpType(amg_, 6);
      HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);
      HYPRE_BoomerAMGSetStrongThreshold(amg_, settings_.amg_strong_threshold);
      HYPRE_BoomerAMGSetRelaxType(amg_, 6);
      HYPRE_BoomerAMGSetNumSweeps(amg_, 1);
      HYPRE_BoomerAMGSetTol(amg_, 0.0);
      HYPRE_BoomerAMGSetMaxIter(amg_, 1);
      HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
      check(HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_SELF, &krylov_), "BiCGSTAB");
      HYPRE_ParCSRBiCGSTABSetTol(krylov_, settings_.tolerance);
      HYPRE_ParCSRBiCGSTABSetPrecond(krylov_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg_);
      check(HYPRE_ParCSRBiCGSTABSetup(krylov_, matrix->par(), bv.par(), xv.par()), "BoomerAMG set-up");
      rows_ = a.rows;
      uses_ = 0;
      r.rebuilt = true;
    }
    ++uses_;
    r.setup_seconds = seconds_since(t0);
    t0 = Clock::now();
    // The hierarchy keeps pointers into the matrix it was built for: that one stays alive while
    // the hierarchy is used; the current matrix is the one the Krylov method multiplies with
    // (and BoomerAMG smooths with on the finest level).
    // In rounds of at most kRound iterations, each restarted from the last iterate and ended by
    // the true residual: near the round-off floor BiCGSTAB's recurrence residual drifts from the
    // true one, and hypre's own test then ran a density-correction solve to 1,000 iterations
    // whose true residual had been below the tolerance long before (measured: Rayleigh-Taylor
    // 120x240, gauge projection with the density correction, from step 155 on).
    constexpr int kRound = 40;
    int iterations = 0;
    for (;;) {
      const int round = std::min(kRound, settings_.max_iterations - iterations);
      HYPRE_ParCSRBiCGSTABSetMaxIter(krylov_, round);
      check(HYPRE_ParCSRBiCGSTABSolve(krylov_, matrix->par(), bv.par(), xv.par()), "BiCGSTAB solve");
      HYPRE_Int done = 0;
      HYPRE_ParCSRBiCGSTABGetNumIterations(krylov_, &done);
      iterations += std::max<int>(1, static_cast<int>(done));
      xv.get(x, index_);
      r.residual = relative_residual(a, b, x);
      if (!std::isfinite(r.residual) || r.residual <= settings_.tolerance || iterations >= settings_.max_iterations) break;
    }
    r.iterations = iterations;
    r.solve_seconds = seconds_since(t0);
    if (rebuild) setup_matrix_ = std::move(matrix);
    r.converged = std::isfinite(r.residual) && r.residual <= 10 * settings_.tolerance;
    return r;
  }

  void release() {
    if (krylov_) HYPRE_ParCSRBiCGSTABDestroy(krylov_);
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    krylov_ = nullptr;
    amg_ = nullptr;
    setup_matrix_.reset();
  }

  Settings settings_;
  HYPRE_Solver amg_ = nullptr;
  HYPRE_Solver krylov_ = nullptr;
  std::unique_ptr<Matrix> setup_matrix_;
  std::vector<HYPRE_BigInt> index_;
  std::size_t rows_ = 0;
  int uses_ = -1;
};

}  // namespace

std::unique_ptr<SparseSolver> make_hypre_bicgstab_boomeramg(const Settings& settings) {
  return std::make_unique<HypreBicgstabBoomerAmg>(settings);
}

}  // namespace sphase::linear
