#pragma once
// Resolves the run-time choices (dimension, kernel) once into a compiled instantiation:
// calls f.template operator()<D, Kernel>().
#include "sphase/core/simulation_config.hpp"
#include "sphase/kernels/kernels.hpp"

namespace sphase {

template <class F>
decltype(auto) dispatch(const SimulationConfig& cfg, F&& f) {
  auto by_kernel = [&]<int D>() -> decltype(auto) {
    switch (cfg.kernel) {
      case KernelKind::WendlandC4: return f.template operator()<D, WendlandC4<D>>();
      case KernelKind::CubicSpline: return f.template operator()<D, CubicSpline<D>>();
      case KernelKind::WendlandC2: break;
    }
    return f.template operator()<D, WendlandC2<D>>();
  };
  if (cfg.dim == 3) return by_kernel.template operator()<3>();
  return by_kernel.template operator()<2>();
}

}  // namespace sphase
