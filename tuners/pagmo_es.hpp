// pagmo's CMA-ES and xNES for tuners/pagmo_tuner.cpp: the two pagmo algorithms whose objects
// hold Eigen matrices, built, evolved and destroyed in tuners/pagmo_es.cpp only (see there
// why). Internal to the pagmo tuners; includes neither Eigen nor pagmo.
#pragma once

#include <string>

#include "tuners/pagmo_options.hpp"

namespace pagmo {
class population;
}

namespace auvtune::tuners::pagmo_es {

// Constructs the algorithm once: throws pagmo's std::invalid_argument for a value pagmo
// rejects.
void check_cmaes(const PagmoOptions::Cmaes& options);
void check_xnes(const PagmoOptions::Xnes& options);

// pagmo's get_name().
std::string cmaes_name();
std::string xnes_name();

// *pop = algorithm(generations, options..., memory = false, seed).evolve(*pop). Whatever the
// problem's fitness throws propagates (the algorithm object is destroyed on the way out).
void evolve_cmaes(const PagmoOptions::Cmaes& options, unsigned generations, unsigned seed,
                  pagmo::population* pop);
void evolve_xnes(const PagmoOptions::Xnes& options, unsigned generations, unsigned seed,
                 pagmo::population* pop);

}  // namespace auvtune::tuners::pagmo_es
