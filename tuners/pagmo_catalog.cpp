// The pagmo tuners' names and descriptions (tuners/pagmo_tuner.hpp): plain data, in the
// library itself, so that listing the tuners does not load the pagmo plugin
// (tuners/pagmo_plugin.hpp). The plugin's entries carry the same info (a test checks).
#include "tuners/pagmo_tuner.hpp"

namespace auvtune::tuners {

const std::vector<PagmoAlgorithmInfo>& pagmo_algorithms() {
  static const std::vector<PagmoAlgorithmInfo> table = {
      {"cmaes",
       "CMA-ES (Hansen): covariance matrix adaptation evolution strategy (--opt population: lambda, default "
       "4+3ln(n); sigma0 0.5 of the box width; cc, cs, c1, cmu -1 = auto; ftol 1e-6, xtol 1e-6; force_bounds "
       "false; generations)",
       true, false, false, false},
      {"xnes",
       "xNES (Glasmachers et al.): exponential natural evolution strategy (--opt population: default 4+3ln(n); "
       "eta_mu, eta_sigma, eta_b, sigma0 -1 = auto (1, 0.6(3+ln n)/(n sqrt n), same, 0.5); ftol 1e-6, xtol 1e-6; "
       "force_bounds false; generations)",
       true, false, false, false},
      {"de",
       "differential evolution (Storn-Price) (--opt population: default 5n; F 0.8, CR 0.9, variant 2 = "
       "rand/1/exp (1..10); ftol 1e-6, xtol 1e-6; generations)",
       true, false, false, false},
      {"sade",
       "self-adaptive DE, jDE/iDE (--opt population: default 5n; variant 2 (1..18), variant_adptv 1 = jDE (2 = "
       "iDE); ftol 1e-6, xtol 1e-6; generations)",
       true, false, false, false},
      {"de1220",
       "self-adaptive DE choosing its mutation variant too (--opt population: default 5n; allowed_variants "
       "2,3,7,10,13,14,15,16; variant_adptv 1; ftol 1e-6, xtol 1e-6; generations)",
       true, false, false, false},
      {"pso_gen",
       "generational particle swarm, swarm evaluated as one parallel batch (--opt population: default 50; omega "
       "0.7298, eta1 2.05, eta2 2.05, max_vel 0.5, variant 5 = constriction (1..6), neighb_type 2 = lbest (1..4), "
       "neighb_param 4; generations)",
       true, false, false, true},
      {"sga",
       "simple genetic algorithm (--opt population: default 50; cr 0.9, eta_c 1, m 0.02, param_m 1, param_s 2, "
       "crossover exponential (binomial, single, sbx), mutation polynomial (gaussian, uniform), selection "
       "tournament (truncated); generations)",
       true, false, false, false},
      {"bee_colony",
       "artificial bee colony (Karaboga), 2 evaluations per food source and generation (--opt population: "
       "default 25; limit 20; generations)",
       true, false, false, false},
      {"gwo",
       "grey wolf optimizer (Mirjalili), coefficient a from 2 to 0 over the generations (--opt population: "
       "default 30; generations)",
       true, false, false, false},
      {"sea",
       "simple (N+1) evolutionary algorithm, one offspring per generation (--opt population: default 10; "
       "generations)",
       true, false, false, false},
      {"simulated_annealing",
       "simulated annealing (Corana et al.), from x0 (default a uniform random point); schedules reheated until "
       "the budget is spent (--opt Ts 10, Tf 0.1, n_T_adj 10, n_range_adj 1, bin_size 0 = one schedule sized to "
       "the budget (pagmo's default 20), start_range 1)",
       true, true, false, false},
      {"compass_search",
       "compass search (Kolda-Lewis-Torczon): deterministic local, from x0 (default the box centre) (--opt "
       "start_range 0.1, stop_range 0.01, reduction_coeff 0.5; max_fevals = the budget)",
       false, true, true, false},
      {"ihs",
       "improved harmony search (Mahdavi et al.), one evaluation per generation (--opt population: harmony "
       "memory, default 10; phmcr 0.85, ppar_min 0.35, ppar_max 0.99, bw_min 1e-5, bw_max 1; generations)",
       true, false, false, false},
      {"ipop_cmaes",
       "IPOP-CMA-ES (Auger-Hansen): pagmo's CMA-ES restarted on a fresh uniform population of twice the size "
       "whenever its ftol/xtol test stops it, until the budget is spent (--opt population: first lambda, default "
       "4+3ln(n); the cmaes keys; generations: per CMA-ES run)",
       true, false, false, false},
  };
  return table;
}

}  // namespace auvtune::tuners
