// pagmo::cmaes and pagmo::xnes, kept apart from the rest of the program.
//
// Why. Debian's libpagmo is compiled for the x86-64 baseline, where Eigen aligns its heap
// arrays to 16 bytes and takes them straight from malloc. auvtune is compiled for x86-64-v3
// (AVX2), where Eigen aligns to 32 bytes with its own aligned_malloc, which keeps the
// malloc'd pointer in front of the block and frees that. cmaes and xnes hold Eigen
// matrices: their constructors (and evolve) run inside libpagmo and allocate the baseline
// way, but their implicitly defined destructors run in whichever file destroys the object.
// Destroyed in an AVX2 file, the first free() of a baseline block reads a wrong pointer and
// crashes. So this file alone creates, evolves and destroys them, and it is compiled for the
// baseline (CMakeLists.txt sets -march=x86-64 on it; the static_assert below checks the
// alignment it gets). Every Eigen function compiled here would then exist in two versions
// under one name, this file's and the AVX2 files', and the linker would keep one of them for
// both; to make them distinct functions, the Eigen namespace is renamed here before pagmo
// includes Eigen. That changes no layout and no pagmo symbol (no pagmo function called from
// here has Eigen types in its signature).
//
// Nothing else in auvtune may include <pagmo/algorithms/cmaes.hpp> or xnes.hpp.
#define Eigen auvtune_pagmo_es_eigen

#include "tuners/pagmo_es.hpp"

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>

static_assert(EIGEN_DEFAULT_ALIGN_BYTES == 16 && EIGEN_MALLOC_ALREADY_ALIGNED,
              "tuners/pagmo_es.cpp must see Eigen as libpagmo does: 16-byte alignment from malloc");

namespace auvtune::tuners::pagmo_es {

namespace {

pagmo::cmaes make_cmaes(const PagmoOptions::Cmaes& o, unsigned generations, unsigned seed) {
  return pagmo::cmaes(generations, o.cc, o.cs, o.c1, o.cmu, o.sigma0, o.ftol, o.xtol, /*memory=*/false,
                      o.force_bounds, seed);
}

pagmo::xnes make_xnes(const PagmoOptions::Xnes& o, unsigned generations, unsigned seed) {
  return pagmo::xnes(generations, o.eta_mu, o.eta_sigma, o.eta_b, o.sigma0, o.ftol, o.xtol, /*memory=*/false,
                     o.force_bounds, seed);
}

}  // namespace

void check_cmaes(const PagmoOptions::Cmaes& options) { make_cmaes(options, 1u, 0u); }
void check_xnes(const PagmoOptions::Xnes& options) { make_xnes(options, 1u, 0u); }

std::string cmaes_name() { return make_cmaes({}, 1u, 0u).get_name(); }
std::string xnes_name() { return make_xnes({}, 1u, 0u).get_name(); }

void evolve_cmaes(const PagmoOptions::Cmaes& options, unsigned generations, unsigned seed,
                  pagmo::population* pop) {
  const pagmo::cmaes algorithm = make_cmaes(options, generations, seed);
  *pop = algorithm.evolve(*pop);
}

void evolve_xnes(const PagmoOptions::Xnes& options, unsigned generations, unsigned seed,
                 pagmo::population* pop) {
  const pagmo::xnes algorithm = make_xnes(options, generations, seed);
  *pop = algorithm.evolve(*pop);
}

}  // namespace auvtune::tuners::pagmo_es
