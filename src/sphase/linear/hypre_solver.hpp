#pragma once
// The hypre solver behind linear::SparseSolver: hypre's BiCGSTAB preconditioned by one V-cycle
// of its algebraic multigrid BoomerAMG (Henson & Yang 2002, Appl. Numer. Math. 41:155), on one
// process (MPI_COMM_SELF). hypre is built on MPI: the first solver made initialises MPI (as a
// singleton when the program was not started by mpirun) and finalises it at exit.
// Present only when the build found hypre (SPHASE_HAVE_HYPRE).
#include <memory>

#include "sphase/linear/sparse_solver.hpp"

namespace sphase::linear {

std::unique_ptr<SparseSolver> make_hypre_bicgstab_boomeramg(const Settings& settings);

}  // namespace sphase::linear
