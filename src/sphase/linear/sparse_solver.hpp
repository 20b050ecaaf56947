#pragma once
// Sparse linear systems A x = b of the projection schemes (engine/schemes/isph_projection.hpp),
// behind one interface so that a scheme does not know which library solves them and a
// distributed build can put a distributed solver behind it. A matrix arrives in compressed
// rows (full rows: both entries of every pair), the right-hand side and the initial guess as
// plain arrays; the report gives the iterations, the true relative residual ‖b − A x‖/‖b‖
// (computed here, the same way for every method) and the times.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sphase::linear {

/// A square sparse matrix in compressed rows: the entries of row i are
/// [row_start[i], row_start[i + 1]) of col and value, in ascending column order (the libraries'
/// matrix builders expect it; Eigen asserts it in a build with assertions).
struct CsrMatrix {
  std::size_t rows = 0;
  std::vector<std::int32_t> row_start;  // rows + 1 offsets
  std::vector<std::int32_t> col;
  std::vector<double> value;

  std::size_t nonzeros() const { return col.size(); }
  /// y = A x.
  void multiply(std::span<const double> x, std::span<double> y) const;
};

/// The methods on offer. Each is a Krylov method of a library with a preconditioner, or a
/// direct factorisation (for small systems and as a reference).
enum class Method {
  BicgstabIlut,    // Eigen BiCGSTAB, incomplete LU with threshold (Saad's ILUT)
  BicgstabJacobi,  // Eigen BiCGSTAB, diagonal (Jacobi) preconditioner
  GmresIlut,       // Eigen (unsupported module) restarted GMRES(30), ILUT
  SparseLu,        // Eigen SparseLU (direct; the tolerance is not used)
  BicgstabBoomeramg,  // hypre BiCGSTAB, one BoomerAMG (algebraic multigrid) V-cycle per iteration
};

/// The case-file names of the methods, in the order of Method.
std::span<const std::string_view> method_names();
std::string_view method_name(Method m);
std::optional<Method> parse_method(std::string_view name);
/// Whether this build has the library of a method (hypre is optional at build time).
bool method_available(Method m);
/// The default of a dimension, chosen by measurement (docs/performance.md): in 2-D BiCGSTAB with
/// BoomerAMG (4.4-7.3 times faster per solve than with ILUT from 31,732 to 121,012 unknowns; ILUT
/// when the build has no hypre), in 3-D BiCGSTAB with Jacobi (the rows hold ~250 entries, the
/// iterations stay few, and the multigrid set-up costs more than it saves).
Method default_method(int dim);

struct Settings {
  Method method = Method::BicgstabIlut;
  double tolerance = 1e-8;     // stop at ‖b − A x‖ ≤ tolerance ‖b‖ [-]
  int max_iterations = 1000;   // Krylov iterations at most
  double ilut_drop = 1e-3;     // ILUT: entries below drop × the row norm are dropped [-]
  int ilut_fill = 4;           // ILUT: fill factor (entries kept per row ≈ fill × the row's nonzeros / rows) [-]
  int preconditioner_reuse = 1;   // solves that may share one preconditioner (same size; 1: rebuilt every solve)
  double amg_strong_threshold = 0.25;  // BoomerAMG: strength of connection threshold [-]
};

struct Report {
  int iterations = 0;          // Krylov iterations (0 for a direct solve)
  double residual = 0;         // ‖b − A x‖ / ‖b‖ after the solve (0 when b = 0) [-]
  double setup_seconds = 0;    // preconditioner or factorisation (0 when an earlier one was reused)
  bool rebuilt = false;        // the preconditioner was built for this matrix
  double solve_seconds = 0;    // iterations or substitution
  bool converged = false;      // residual ≤ tolerance (direct: residual finite and ≤ 1e-6)
};

class SparseSolver {
 public:
  virtual ~SparseSolver() = default;
  /// Solves A x = b; x holds the initial guess on entry (used by the iterative methods).
  /// A preconditioner built for an earlier matrix of the same size may be used (at most
  /// preconditioner_reuse solves; rebuilt and the solve repeated if it does not converge).
  virtual Report solve(const CsrMatrix& a, std::span<const double> b, std::span<double> x) = 0;
  /// The unknowns were renumbered: the next solve builds its preconditioner afresh.
  virtual void invalidate() {}
  virtual std::string name() const = 0;
};

std::unique_ptr<SparseSolver> make_sparse_solver(const Settings& settings);

/// ‖b − A x‖ / ‖b‖ (‖b − A x‖ when b = 0).
double relative_residual(const CsrMatrix& a, std::span<const double> b, std::span<const double> x);

}  // namespace sphase::linear
