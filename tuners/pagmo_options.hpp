// The settings of the pagmo tuners (tuners/pagmo_tuner.hpp), in a header of their own that
// includes neither Eigen nor pagmo (tuners/pagmo_es.cpp includes it; see there why).
#pragma once

#include <string>

namespace auvtune::tuners {

// pagmo's constructor arguments, pagmo's defaults. -1 means "pagmo chooses from the
// problem" where pagmo documents it so (CMA-ES cc, cs, c1, cmu; xNES eta_*, sigma0).
struct PagmoOptions {
  std::string algorithm = "cmaes";  // one of pagmo_algorithms()
  int population = 0;               // 0: from the dimension and the budget (pagmo_tuner.hpp)
  int generations = 0;              // 0: as many as the budget allows

  struct Cmaes {  // also ipop_cmaes (population = the first run's λ)
    double cc = -1, cs = -1, c1 = -1, cmu = -1;
    double sigma0 = 0.5;  // initial step, times the box width
    double ftol = 1e-6, xtol = 1e-6;
    bool force_bounds = false;  // clamp samples into the box before evaluating them
  } cmaes;
  struct Xnes {
    double eta_mu = -1, eta_sigma = -1, eta_b = -1;
    double sigma0 = -1;  // -1: 0.5 (times the box width)
    double ftol = 1e-6, xtol = 1e-6;
    bool force_bounds = false;
  } xnes;
  struct De {
    double F = 0.8, CR = 0.9;
    int variant = 2;  // 1..10, 2 = rand/1/exp
    double ftol = 1e-6, xtol = 1e-6;
  } de;
  struct Sade {
    int variant = 2;        // 1..18
    int variant_adptv = 1;  // 1 = jDE, 2 = iDE
    double ftol = 1e-6, xtol = 1e-6;
  } sade;
  struct De1220 {
    std::string allowed_variants = "2,3,7,10,13,14,15,16";  // comma-separated, each 1..18
    int variant_adptv = 1;
    double ftol = 1e-6, xtol = 1e-6;
  } de1220;
  struct PsoGen {
    double omega = 0.7298, eta1 = 2.05, eta2 = 2.05, max_vel = 0.5;
    int variant = 5;       // 1..6, 5 = constriction (Clerc)
    int neighb_type = 2;   // 1 gbest, 2 lbest, 3 von Neumann, 4 adaptive random
    int neighb_param = 4;  // lbest: neighbours; adaptive random: informants
  } pso_gen;
  struct Sga {
    double cr = 0.9, eta_c = 1.0, m = 0.02, param_m = 1.0;
    int param_s = 2;
    std::string crossover = "exponential";  // exponential, binomial, single, sbx
    std::string mutation = "polynomial";    // gaussian, polynomial, uniform
    std::string selection = "tournament";   // tournament, truncated
  } sga;
  struct BeeColony {
    int limit = 20;  // trials before a food source is abandoned
  } bee_colony;
  struct SimulatedAnnealing {
    double Ts = 10.0, Tf = 0.1;
    int n_T_adj = 10, n_range_adj = 1;
    int bin_size = 0;  // 0: sized to the budget (pagmo's default is 20)
    double start_range = 1.0;
  } simulated_annealing;
  struct CompassSearch {
    double start_range = 0.1, stop_range = 0.01, reduction_coeff = 0.5;
  } compass_search;
  struct Ihs {
    double phmcr = 0.85, ppar_min = 0.35, ppar_max = 0.99, bw_min = 1e-5, bw_max = 1.0;
  } ihs;

  // Checks the algorithm name, population/generations/bin_size >= 0, and every value the
  // chosen algorithm's pagmo constructor would reject (with pagmo's reason).
  bool IsValid(std::string* why) const;
};

}  // namespace auvtune::tuners
