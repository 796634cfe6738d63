#include "reports/report_reproduction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/atomic_file.hpp"
#include "reports/gnuplot.hpp"
#include "support/csv.hpp"

namespace auvtune {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kIdx[5] = {"IAE", "ITAE", "ISE", "ITSE", "RMSE"};
const char* kCh[3] = {"x", "y", "psi"};
const char* kChPretty[3] = {"x", "y", "ψ"};

// ---------------------------------------------------------------------------------------
// Number formatting

std::string fmt(const char* f, double x) { return format_printf(f, x); }
// Table 4 style: 4 decimals, or 4 significant digits for large values.
std::string f4(double x) { return std::abs(x) >= 1000 ? fmt("%.4g", x) : fmt("%.4f", x); }

// How the run's FSMC forms its ṡ input, from the scenario's fuzzy block (run_store.cpp
// names the scheduler unless it is the plain difference).
std::string sdot_description(const json& fz) {
  if (!fz.contains("scheduler")) return "ṡ by a backward difference of s (`difference`)";
  const json& sch = fz["scheduler"];
  const std::string kind = sch["sdot"].get<std::string>();
  std::string out = kind == "lowpass"        ? "ṡ by a backward difference of s through a first-order low-pass, τ = " +
                                                  fmt("%g", 1000.0 * sch["sdot_tau_s"].get<double>()) + " ms (`lowpass`)"
                    : kind == "fixed_lambda" ? "ṡ by a backward difference of ė + λ̄e, λ̄ the middle λ peak (`fixed_lambda`)"
                                             : "ṡ by a backward difference of s (`difference`)";
  if (sch["lambda_rate_max"].get<double>() > 0 || sch["k_rate_max"].get<double>() > 0)
    out += ", gain rates limited to |dλ/dt| ≤ " + fmt("%g", sch["lambda_rate_max"].get<double>()) + ", |dk/dt| ≤ " +
           fmt("%g", sch["k_rate_max"].get<double>()) + " (0 = none)";
  return out;
}
std::string f3(double x) { return std::abs(x) >= 1000 ? fmt("%.4g", x) : fmt("%.3f", x); }
std::string pct_plain(double x) { return fmt("%.2f %%", x); }
std::string dev(double rel) {
  if (rel != rel) return "";
  const std::string s = fmt("%+.0f %%", 100.0 * rel);
  return (s == "-0 %" || s == "+0 %") ? "±0 %" : s;
}
std::string secs(double s) {
  if (s < 120) return fmt("%.1f s", s);
  return fmt("%.1f min", s / 60.0) + " (" + fmt("%.0f s", s) + ")";
}

// ---------------------------------------------------------------------------------------
// What the report reads

struct SetInfo {
  std::string id, label, column, source, controller;
};

// Everything the report reads, loaded once by load(): the figures and each section of the
// page take it by const reference (§3 alone also reads params/<set>.json).
struct Data {
  fs::path dir;
  json run;
  CsvTable sets, table4, improvements, h20, steps, integral, bounds, robust;
  std::map<std::string, json> tuning;  // by controller
  std::vector<SetInfo> set_list;

  const SetInfo& set(const std::string& id) const {
    for (const auto& s : set_list)
      if (s.id == id) return s;
    throw std::runtime_error("sets.csv: no set " + id);
  }
  double t4(const std::string& id, int index, int channel, const char* col = "ours") const {
    return table4.number(table4.find({{"set", id}, {"index", kIdx[index]}, {"channel", kCh[channel]}}), col);
  }
  double set_num(const std::string& id, const char* col) const { return sets.number(sets.find({{"set", id}}), col); }
  double h20v(const std::string& id, int index, int channel, const char* col) const {
    return h20.number(h20.find({{"set", id}, {"index", kIdx[index]}, {"channel", kCh[channel]}}), col);
  }
  double impr(const char* versus, int index, int channel, const char* col) const {
    return improvements.number(
        improvements.find({{"versus", versus}, {"index", kIdx[index]}, {"channel", kCh[channel]}}), col);
  }
  double paper_sum(const std::string& column) const {
    // Table 4's ITAE sum of a column, via any set of that column.
    for (const auto& s : set_list)
      if (s.column == column) return set_num(s.id, "paper_itae_sum");
    return std::nan("");
  }
};

Data load(const fs::path& dir) {
  Data d;
  d.dir = dir;
  d.run = json::parse(read_file(dir / "run.json"));
  d.sets = CsvTable::read(dir / "sets.csv");
  d.table4 = CsvTable::read(dir / "table4.csv");
  d.improvements = CsvTable::read(dir / "improvements.csv");
  d.h20 = CsvTable::read(dir / "horizon_20s.csv");
  d.steps = CsvTable::read(dir / "step_refinement.csv");
  d.integral = CsvTable::read(dir / "integral_surface.csv");
  d.bounds = CsvTable::read(dir / "bounds_check.csv");
  d.robust = CsvTable::read(dir / "robustness_summary.csv");
  for (const char* c : {"smc", "sta", "fsmc"})
    d.tuning[c] = json::parse(read_file(dir / "tuning" / (std::string(c) + "-pso") / "summary.json"));
  for (std::size_t r = 0; r < d.sets.size(); ++r)
    d.set_list.push_back({d.sets.cell(r, "set"), d.sets.cell(r, "label"), d.sets.cell(r, "column"),
                          d.sets.cell(r, "source"), d.sets.cell(r, "controller")});
  return d;
}

// The comparable set of the figures: Table 3 SMC and our three PSO tunings.
const std::vector<std::string> kMain = {"paper-smc", "smc-pso", "sta-pso", "fsmc-pso"};
const std::vector<std::string> kAll = {"paper-smc", "paper-smc-pso", "paper-sta-pso", "smc-pso", "sta-pso", "fsmc-pso"};

struct Style {
  const char* color;
  int dash;
};
Style style(const std::string& id) {
  if (id == "paper-smc") return {"#6f6f6f", 1};
  if (id == "smc-pso") return {"#1f77b4", 1};
  if (id == "sta-pso") return {"#2ca02c", 1};
  if (id == "fsmc-pso") return {"#d62728", 1};
  if (id == "paper-smc-pso") return {"#1f77b4", 2};
  if (id == "paper-sta-pso") return {"#2ca02c", 2};
  return {"#000000", 1};
}
std::string ls(const std::string& id, double lw = 1.5) {
  const Style s = style(id);
  return fmt("lw %.1f", lw) + " lc rgb '" + s.color + "' dt " + std::to_string(s.dash);
}
const char* kRef = "lw 1.5 lc rgb '#000000' dt 2";

// ---------------------------------------------------------------------------------------
// Figures (each from CSV files in DIR; scripts run inside DIR/figures)

std::string trace_file(const std::string& id, bool zoom = false) {
  return "'../traces/" + id + (zoom ? "_zoom" : "") + ".csv'";
}

// plot command drawing `expr` (a gnuplot `using` spec) for each set; titled if `titles`.
std::string curves(const std::vector<std::string>& ids, const Data& d, const std::string& expr, bool titles,
                   bool zoom = false, double lw = 1.5) {
  std::string s;
  for (const auto& id : ids) {
    s += (s.empty() ? "" : ", ") + trace_file(id, zoom) + " using " + expr + " with lines " + ls(id, lw) +
         (titles ? " title '" + d.set(id).label + "'" : " notitle");
  }
  return s;
}

struct Figure {
  std::string file, caption;
};

std::vector<Figure> render_figures(const Data& d, bool render) {
  std::vector<Figure> figs;
  const fs::path fdir = d.dir / "figures";
  const double T = d.run["scenario"]["horizon_s"].get<double>();
  const std::string head = "set termoption noenhanced\nset grid lc rgb '#dddddd'\n";
  auto add = [&](const std::string& name, const std::string& caption, const std::string& script, int w, int h) {
    if (render) render_png(fdir / (name + ".png"), head + script, w, h);
    figs.push_back({"figures/" + name + ".png", caption});
  };

  // Fig. 5: best cost per PSO iteration.
  add("fig05_pso_convergence",
      "Fig. 5 — best ITAE sum after each PSO iteration (iteration 1 = the initial swarm), our three tunings "
      "(data: fig05_pso_convergence.csv)",
      "set xlabel 'PSO iteration'\nset ylabel 'best O = ITAE_x + ITAE_y + ITAE_psi'\nset logscale y\n"
      "set key top right\nplot '../fig05_pso_convergence.csv' using 'iteration':'smc_pso' with lines " +
          ls("smc-pso", 2) + " title 'SMC-PSO', '' using 'iteration':'sta_pso' with lines " + ls("sta-pso", 2) +
          " title 'STA-PSO', '' using 'iteration':'fsmc_pso' with lines " + ls("fsmc-pso", 2) + " title 'FSMC-PSO'",
      900, 520);

  // Fig. 8: xy paths, with zooms on the transient, the valley and the crest.
  {
    auto xy = [&](const std::vector<std::string>& ids, bool titles) {
      return "'../traces/reference.csv' using 'x_ref_m':'y_ref_m' with lines " + std::string(kRef) +
             (titles ? " title 'reference'" : " notitle") + ", " + curves(ids, d, "'x_m':'y_m'", titles);
    };
    const double valley = 6 * M_PI, crest = 10 * M_PI;  // x at the y-extrema of y_d = 3 sin(x/4)
    auto script = [&](const std::vector<std::string>& ids, const std::string& title) {
      std::string s = "set multiplot title '" + title + "'\n";
      s += "set size 1,0.54\nset origin 0,0.42\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset key outside right\n";
      s += "plot " + xy(ids, true) + "\n";
      s += "set key off\nset size 0.333,0.42\n";
      s += "set origin 0,0\nset title 'transient (x < 6 m)'\nset xrange [0:6]\nplot " + xy(ids, false) + "\n";
      s += "set origin 0.333,0\nset title 'valley (x = 6 pi)'\n" + fmt("set xrange [%.3f:", valley - 0.35) +
           fmt("%.3f]\n", valley + 0.35) + "set yrange [-3.008:-2.99]\n" + "plot " +
           xy(ids, false) + "\n";
      s += "set origin 0.666,0\nset title 'crest (x = 10 pi)'\n" + fmt("set xrange [%.3f:", crest - 0.35) +
           fmt("%.3f]\n", crest + 0.35) + "set yrange [2.99:3.008]\n" + "plot " +
           xy(ids, false) + "\nunset multiplot";
      return s;
    };
    add("fig08_xy", "Fig. 8 — xy paths and the reference (dashed); SMC with the Table 3 gains, the PSO variants "
                    "tuned by this run (data: traces/*.csv)",
        script(kMain, "Fig. 8: xy paths (SMC Table 3, PSO variants ours)"), 1100, 800);
    add("fig08_xy_table3", "Fig. 8 with the paper's printed Table 3 parameters for SMC, SMC-PSO, STA-PSO, and our "
                           "FSMC-PSO",
        script({"paper-smc", "paper-smc-pso", "paper-sta-pso", "fsmc-pso"}, "Fig. 8: xy paths (Table 3 parameters)"),
        1100, 800);
  }

  // Fig. 9: FSMC gains over time.
  {
    std::string s = "set multiplot layout 2,1 title 'Fig. 9: FSMC-PSO (ours) scheduled gains'\nset key top right\n"
                    "set xlabel 't (s)'\n";
    const char* colors[3] = {"#1f77b4", "#2ca02c", "#d62728"};
    for (const char* g : {"lambda", "k"}) {
      s += std::string("set ylabel '") + g + "'\nplot ";
      for (int c = 0; c < 3; ++c)
        s += std::string(c ? ", " : "") + trace_file("fsmc-pso") + " using 't_s':'" + g + "_" + kCh[c] +
             "' with lines lw 1.5 lc rgb '" + colors[c] + "' title '" + g + "_" + kCh[c] + "'";
      s += "\n";
    }
    s += "unset multiplot";
    add("fig09_fsmc_gains", "Fig. 9 — λ(t) and k(t) chosen by the fuzzy scheduler of FSMC-PSO (ours), held per step "
                            "(data: traces/fsmc-pso.csv, every " + std::to_string(d.run["trace_every"].get<int>()) +
                            "th step)",
        s, 1000, 700);
  }

  // Figs. 10–12: pose, error, velocity (3 channels; error and velocity also zoomed on t ≥ T/2).
  {
    const char* pose_col[3] = {"x_m", "y_m", "psi_rad"};
    const char* ref_col[3] = {"x_ref_m", "y_ref_m", "psi_ref_rad"};
    const char* unit[3] = {"x (m)", "y (m)", "psi (rad)"};
    std::string s = "set multiplot layout 3,1 title 'Fig. 10: pose vs time'\nset xlabel 't (s)'\n";
    for (int c = 0; c < 3; ++c) {
      s += std::string("set ylabel '") + unit[c] + "'\n" + (c == 0 ? "set key top left\n" : "set key off\n");
      s += "plot '../traces/reference.csv' using 't_s':'" + std::string(ref_col[c]) + "' with lines " + kRef +
           (c == 0 ? " title 'reference'" : " notitle") + ", " +
           curves(kMain, d, "'t_s':'" + std::string(pose_col[c]) + "'", c == 0) + "\n";
    }
    s += "unset multiplot";
    add("fig10_pose", "Fig. 10 — x, y, ψ vs time with the reference (dashed)", s, 1000, 900);

    const std::string late = fmt("set xrange [%g:", T / 2) + fmt("%g]\n", T);
    const std::string early = fmt("set xrange [0:%g]\n", std::min(10.0, T));
    s = "set multiplot layout 3,2 title 'Fig. 11: tracking errors (left: transient; right: t >= T/2, autoscaled)'\n"
        "set xlabel 't (s)'\n";
    for (int c = 0; c < 3; ++c) {
      const std::string e = "'t_s':(column('" + std::string(pose_col[c]) + "')-column('" + ref_col[c] + "'))";
      s += std::string("set ylabel 'e_") + kCh[c] + "'\n" + early +
           (c == 0 ? "set key top right\n" : "set key off\n") + "plot " + curves(kMain, d, e, c == 0) + "\n";
      s += "set key off\n" + late + "plot " + curves(kMain, d, e, false, false, 1.0) + "\n";
    }
    s += "unset multiplot";
    add("fig11_error", "Fig. 11 — tracking errors e = ζ − ζ_d; left: the first " + fmt("%g", std::min(10.0, T)) +
                           " s, right: the second half of the run (autoscaled: the steady offsets are mm or less)",
        s, 1200, 900);

    const char* vel[3] = {"u_mps", "v_mps", "r_radps"};
    const char* vref[3] = {"u_ref_mps", "v_ref_mps", "r_ref_radps"};
    const char* vunit[3] = {"u (m/s)", "v (m/s)", "r (rad/s)"};
    s = "set multiplot layout 3,2 title 'Fig. 12: body velocities (dashed: J(psi_d)^T zeta_d_dot; left: transient, right: t >= T/2)'\n"
        "set xlabel 't (s)'\n";
    for (int c = 0; c < 3; ++c) {
      const std::string ref = "'../traces/reference.csv' using 't_s':'" + std::string(vref[c]) + "' with lines " + kRef;
      s += std::string("set ylabel '") + vunit[c] + "'\n" + early +
           (c == 0 ? "set key bottom right\n" : "set key off\n") + "plot " + ref + (c == 0 ? " title 'reference'" : " notitle") +
           ", " + curves(kMain, d, "'t_s':'" + std::string(vel[c]) + "'", c == 0) + "\n";
      s += "set key off\n" + late + "plot " + ref + " notitle, " +
           curves(kMain, d, "'t_s':'" + std::string(vel[c]) + "'", false, false, 1.0) + "\n";
    }
    s += "unset multiplot";
    add("fig12_velocity", "Fig. 12 — surge u, sway v, yaw rate r; dashed: the body-frame reference velocity "
                          "J(ψ_d)ᵀ ζ̇_d", s, 1200, 900);
  }

  // Fig. 13: control, one row per controller (the whole run sampled, and a full-rate zoom).
  {
    const char* tau[3] = {"tau_surge_N", "tau_sway_N", "tau_yaw_Nm"};
    const char* tunit[3] = {"tau_1 (N)", "tau_2 (N)", "tau_3 (N m)"};
    // The first instants (STA's and FSMC's peaks reach 1e5 N) would flatten the rest: outside
    // the zoom the y-range is fitted to t >= t_clip and the clipped peak is named in the title.
    const double t_clip = std::min(2.0, T / 4);
    auto grid = [&](bool zoom, const std::string& title) {
      std::string s = "set multiplot layout 4,3 title '" + title + "'\nset key off\n";
      for (const auto& id : kMain) {
        const CsvTable tr = zoom ? CsvTable() : CsvTable::read(d.dir / "traces" / (id + ".csv"));
        for (int c = 0; c < 3; ++c) {
          std::string extra, range = "set autoscale y\n";
          if (!zoom) {
            double lo = INFINITY, hi = -INFINITY, peak = 0;
            for (std::size_t r = 0; r < tr.size(); ++r) {
              const double v = tr.number(r, tau[c]);
              peak = std::max(peak, std::abs(v));
              if (tr.number(r, "t_s") >= t_clip) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
              }
            }
            const double pad = std::max(0.1 * (hi - lo), 1e-6 * std::max(std::abs(lo), std::abs(hi)) + 1.0);
            if (lo <= hi && peak > std::max(std::abs(lo), std::abs(hi)) + pad) {
              range = fmt("set yrange [%.6g:", lo - pad) + fmt("%.6g]\n", hi + pad);
              extra = " (peak " + fmt("%.2g", peak) + " clipped)";
            }
          }
          s += range + "set title '" + d.set(id).label + ": " + tunit[c] + extra + "'\n";
          s += "plot " + trace_file(id, zoom) + " using 't_s':'" + tau[c] + "' with lines " + ls(id, 1.0) + "\n";
        }
      }
      return s + "unset multiplot";
    };
    const int every = d.run["trace_every"].get<int>();
    add("fig13_control", "Fig. 13 — applied control τ(t_n), one row per controller, every " + std::to_string(every) +
                             "th step; y-axes fitted to t ≥ " + fmt("%g", t_clip) +
                             " s where the initial peak would flatten the rest. τ is recorded at the sample instants "
                             "t_n: in `continuous` mode the law is re-evaluated at every RK4 stage and the sign() "
                             "switching happens between stages, so a sampled τ looks smooth with an offset "
                             "(the switching gain), and the chattering index at t_n sees only part of it (the "
                             "per-stage index of §4 sees all of it)",
        grid(false, "Fig. 13: control signals tau(t_n)"), 1300, 1100);
    const auto& zw = d.run["zoom_window_s"];
    add("fig13_control_zoom",
        "Fig. 13 (zoom) — the same at every step over t ∈ [" + fmt("%g", zw[0].get<double>()) + ", " +
            fmt("%g", zw[1].get<double>()) + "] s (data: traces/*_zoom.csv)",
        grid(true, "Fig. 13 zoom: control at every step, t in [" + fmt("%g", zw[0].get<double>()) + ", " +
                       fmt("%g", zw[1].get<double>()) + "] s"),
        1300, 1100);
  }

  // Fig. 14: robustness statistics and xy paths under noise.
  {
    const auto ids = kAll;
    auto stat = [&](const std::string& metric, const std::string& ylabel, bool logy, bool titles) {
      std::string s = "set ylabel '" + ylabel + "'\n" + (logy ? "set logscale y\n" : "unset logscale y\n");
      s += "plot ";
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const double off = (static_cast<double>(k) - 2.5) * 0.8;
        s += std::string(k ? ", " : "") + "'../robustness_summary.csv' using (column('level')+" + fmt("%.2f", off) +
             "):(strcol('set') eq '" + ids[k] + "' ? column('" + metric + "_mean') : NaN):'" + metric +
             "_stddev' with yerrorlines " + ls(ids[k], 1.5) + " pt 7 ps 0.6" +
             (titles ? " title '" + d.set(ids[k]).label + "'" : " notitle");
      }
      return s + "\n";
    };
    std::string s = "set multiplot layout 2,2 title 'Fig. 14: robustness, mean +- std over " +
                    std::to_string(d.run["robustness"]["seeds"].get<int>()) +
                    " noise seeds per level (E = d n(t), n ~ N(0,I) per step)'\n"
                    "set xlabel 'disturbance level d (N, N m)'\nset xtics (10,20,40,60,80,100)\nset xrange [4:106]\n"
                    "set key center right font ',9'\n";
    s += stat("itae_sum", "ITAE sum", true, true);
    s += "set key off\n" + stat("RMSE_x", "RMSE x (m)", true, false) + stat("RMSE_y", "RMSE y (m)", true, false) +
         stat("RMSE_psi", "RMSE psi (rad)", true, false) + "unset multiplot";
    add("fig14_robustness", "Fig. 14 (statistics) — ITAE sum and RMSE per channel vs noise level d1..d6, mean ± "
                            "standard deviation over the seeds (data: robustness_summary.csv, robustness_runs.csv); "
                            "solid: SMC Table 3 and our PSO tunings, dashed: the paper's Table 3 SMC-PSO / STA-PSO",
        s, 1200, 900);

    std::string p = "set multiplot layout 2,2 title 'Fig. 14: xy paths under noise levels d1..d6 (seed 1)'\n"
                    "set xlabel 'x (m)'\nset ylabel 'y (m)'\n";
    const char* shades[6] = {"#fdd49e", "#fdbb84", "#fc8d59", "#ef6548", "#d7301f", "#990000"};
    const auto levels = d.run["robustness"]["levels"];
    for (std::size_t k = 0; k < kMain.size(); ++k) {
      const std::string f = "'../robust_paths/" + kMain[k] + ".csv'";
      p += "set title '(" + std::string(1, static_cast<char>('a' + k)) + ") " + d.set(kMain[k]).label + "'\n";
      p += std::string(k == 0 ? "set key top right font ',8'\n" : "set key off\n") + "plot ";
      for (int l = 0; l < 6; ++l)
        p += f + " using 'x_d" + std::to_string(l + 1) + "':'y_d" + std::to_string(l + 1) +
             "' with lines lw 1.2 lc rgb '" + shades[l] + "'" +
             (k == 0 ? " title 'd" + std::to_string(l + 1) + " = " + fmt("%g", levels[l].get<double>()) + "'"
                     : " notitle") +
             ", ";
      p += f + " using 'x_ref_m':'y_ref_m' with lines " + kRef + (k == 0 ? " title 'reference'" : " notitle") + "\n";
    }
    p += "unset multiplot";
    // Path deviations are mm-sized and invisible in xy: the y error over time under each level.
    std::string e = "set multiplot layout 2,2 title 'Fig. 14: y error under noise levels d1..d6 (seed 1), t >= " +
                    fmt("%g", std::min(5.0, T / 4)) + " s'\nset xlabel 't (s)'\nset ylabel 'e_y (m)'\n" +
                    fmt("set xrange [%g:", std::min(5.0, T / 4)) + fmt("%g]\n", T);
    for (std::size_t k = 0; k < kMain.size(); ++k) {
      const std::string f = "'../robust_paths/" + kMain[k] + ".csv'";
      e += "set title '(" + std::string(1, static_cast<char>('a' + k)) + ") " + d.set(kMain[k]).label + "'\n";
      e += std::string(k == 0 ? "set key top right font ',8'\n" : "set key off\n") + "plot ";
      for (int l = 0; l < 6; ++l)
        e += std::string(l ? ", " : "") + f + " using 't_s':(column('y_d" + std::to_string(l + 1) +
             "')-column('y_ref_m')) with lines lw 1.2 lc rgb '" + shades[l] + "'" +
             (k == 0 ? " title 'd" + std::to_string(l + 1) + "'" : " notitle");
      e += "\n";
    }
    e += "unset multiplot";
    add("fig14_ey_noise", "Fig. 14 (errors) — y tracking error under d1..d6 (seed 1) after the transient, where the "
                          "noise acts; note the different y-scales per panel (data: robust_paths/*.csv, every 50 ms)",
        e, 1200, 900);
    add("fig14_xy_noise", "Fig. 14 (paths) — xy paths of the four controllers under d1..d6 (seed 1), reference dashed "
                          "(data: robust_paths/*.csv)",
        p, 1200, 900);
  }

  // Step refinement.
  {
    std::string s = "set xlabel 'step h (s)'\nset ylabel 'ITAE sum'\nset logscale xy\nset key outside right\n"
                    "set format x '%.0e'\nset xrange [7e-6:1.5e-3]\nplot ";
    for (std::size_t k = 0; k < kAll.size(); ++k)
      s += std::string(k ? ", " : "") + "'../step_refinement.csv' using 'step_s':(strcol('set') eq '" + kAll[k] +
           "' ? column('itae_sum') : NaN) with linespoints " + ls(kAll[k], 1.5) + " pt 7 title '" +
           d.set(kAll[k]).label + "'";
    add("step_refinement", "Step refinement — ITAE sum of each parameter set at h = 1e-3 … 1e-5 s (data: "
                           "step_refinement.csv)",
        s, 1000, 520);
  }
  return figs;
}
// ---------------------------------------------------------------------------------------
// The markdown report: build_markdown() writes the sections in page order, one function
// each, all reading the Data loaded once; the few findings that several sections cite are
// computed once, beforehand.

std::string md_figure(const Figure& f) { return "![" + f.caption + "](" + f.file + ")\n\n*" + f.caption + "*\n\n"; }

// The markdown of figure NAME (figures/NAME.png), or nothing if it was not drawn.
std::string figure_md(const std::vector<Figure>& figs, const std::string& name) {
  for (const auto& f : figs)
    if (f.file == "figures/" + name + ".png") return md_figure(f);
  return std::string();
}

// "a; b; c", or "none" for an empty list.
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
  return s.empty() ? std::string("none") : s;
}

double horizon_s(const Data& d) { return d.run["scenario"]["horizon_s"].get<double>(); }
double step_s(const Data& d) { return d.run["scenario"]["step_s"].get<double>(); }

// Baselines of FSMC-PSO: SMC with the Table 3 gains and our PSO re-tunings; the paper's
// printed Table 3 parameters.
const std::vector<std::string> kFair = {"paper-smc", "smc-pso", "sta-pso"};
const std::vector<std::string> kPrinted = {"paper-smc", "paper-smc-pso", "paper-sta-pso"};

// ---- Findings computed from the tables (the sections quote them)

// The (index, channel) cells of Table 4 where FSMC-PSO is lower than every baseline; every
// other cell is listed in `losses` with the best baseline and both values.
struct CellWins {
  int wins = 0;
  std::vector<std::string> losses;
};

// Our FSMC-PSO against `baselines`, all simulated here.
CellWins fsmc_wins(const Data& d, const std::vector<std::string>& baselines) {
  CellWins w;
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) {
      const double f = d.t4("fsmc-pso", i, c);
      std::string best_id;
      double best = INFINITY;
      for (const auto& b : baselines)
        if (d.t4(b, i, c) < best) {
          best = d.t4(b, i, c);
          best_id = b;
        }
      if (f < best)
        ++w.wins;
      else
        w.losses.push_back(std::string(kIdx[i]) + " " + kChPretty[c] + " (" + d.set(best_id).label + " " +
                           f4(best) + " vs " + f4(f) + ")");
    }
  return w;
}

// The same within the paper's own Table 4: its FSMC-PSO against its SMC, SMC-PSO, STA-PSO.
CellWins fsmc_wins_in_paper_table4(const Data& d) {
  CellWins w;
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) {
      const double f = d.t4("fsmc-pso", i, c, "paper");
      double best = INFINITY;
      std::string best_col;
      for (const auto& b : kPrinted)
        if (d.t4(b, i, c, "paper") < best) {
          best = d.t4(b, i, c, "paper");
          best_col = d.set(b).column;
        }
      if (f < best)
        ++w.wins;
      else
        w.losses.push_back(std::string(kIdx[i]) + " " + kChPretty[c] + " (" + best_col + " " + f4(best) + " vs " +
                           f4(f) + ")");
    }
  return w;
}

// Printed improvement cells of the paper that do not follow from its own Table 4 by more
// than the rounding of both tables allows.
std::vector<std::string> improvement_slips(const Data& d) {
  std::vector<std::string> slips;
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c)
      for (const char* v : {"SMC", "SMC-PSO", "STA-PSO"}) {
        const double printed_v = d.impr(v, i, c, "paper_printed"), recomputed = d.impr(v, i, c, "paper_recomputed");
        // What rounding allows: Table 4 is printed to 4 decimals (±5e-5 on baseline b and FSMC f),
        // the improvements to 2 decimals (1 for STA-PSO).
        const double b = d.t4(std::string(v) == "SMC" ? "paper-smc" : (std::string(v) == "SMC-PSO" ? "paper-smc-pso" : "paper-sta-pso"), i, c, "paper");
        const double f = d.t4("fsmc-pso", i, c, "paper");
        const double tol = 100.0 * (5e-5 * f / (b * b) + 5e-5 / b) + (std::string(v) == "STA-PSO" ? 0.05 : 0.005) + 1e-9;
        if (std::abs(printed_v - recomputed) > tol)
          slips.push_back(std::string(kIdx[i]) + " " + kChPretty[c] + " vs " + v + ": printed " +
                          fmt("%.2f", printed_v) + ", from Table 4 " + fmt("%.3f", recomputed) + " ± " +
                          fmt("%.3f", tol));
      }
  return slips;
}

// Largest improvement of FSMC-PSO over `versus` on `index` (column `col` of
// improvements.csv) among the three channels; that channel in *channel.
double max_improvement(const Data& d, const char* versus, int index, const char* col, int* channel) {
  double m = -INFINITY;
  for (int c = 0; c < 3; ++c) {
    const double v = d.impr(versus, index, c, col);
    if (v > m) {
      m = v;
      *channel = c;
    }
  }
  return m;
}

// ---- Preamble

// The title, the warnings of a quick run or a changed horizon, and how the run was made:
// command, wall time, stages, PSO settings, scenario.
void write_run_overview(std::ostream& md, const Data& d) {
  const json& run = d.run;
  const bool quick = run["quick"].get<bool>();
  const double T = horizon_s(d);
  const double h = step_s(d);
  const int budget = run["budget"].get<int>();
  md << "# Reproduction: Hybrid Fuzzy-SMC Controller with PSO for an AUV (Silaa et al., Actuators 2026, 15(2), 90)\n\n";
  md << "Generated by `auvtune reproduce` from the CSV/JSON files in this directory "
        "(`auvtune reproduce --report-only --out DIR` rebuilds this page and the figures from them alone).\n\n";
  if (quick || budget < 5000) {
    md << "> **QUICK RUN — not the paper's budget.** Each PSO tuning here spent " << budget
       << " evaluations (" << run["pso"]["iterations_run"].get<int>()
       << " iterations of a 50-particle swarm) instead of the paper's 50 × 100 = 5000. The PSO run is an exact prefix "
          "of the full one (same seed), so its results are the full run's state after those iterations. "
          "Numbers below are not the reference reproduction.\n\n";
  }
  if (std::abs(T - 40.0) > 1e-9)
    md << "> **Horizon " << fmt("%g", T) << " s, not the paper's 40 s** (overridden for this run).\n\n";

  const double total = run.value("total_wall_time_s", run["compute_wall_time_s"].get<double>());
  md << "- Command: `" << run.value("command_line", std::string("auvtune reproduce")) << "`\n";
  md << "- **Wall time of the whole run: " << secs(total) << "** on this machine (" << run["machine"]["cpu"].get<std::string>()
     << ", " << run["machine"]["hardware_threads"].get<int>() << " hardware threads, " << run["threads"].get<int>()
     << " used); finished " << run["finished_utc"].get<std::string>() << ".";
  if (run.contains("load_average_start") && run["load_average_start"].is_number() &&
      run.contains("load_average_end") && run["load_average_end"].is_number()) {
    const double a = run["load_average_start"].get<double>(), b = run["load_average_end"].get<double>();
    const int hw = run["machine"]["hardware_threads"].get<int>();
    md << " 1-minute load average " << fmt("%.1f", a) << " at the start, " << fmt("%.1f", b) << " at the end";
    if (std::max(a, b) > hw) md << ": the machine was shared with other jobs, so these times are pessimistic";
    md << ".";
  }
  md << "\n";
  md << "- Stages: ";
  {
    bool first = true;
    for (const char* k : {"tuning_smc", "tuning_sta", "tuning_fsmc", "nominal", "horizon_20s", "step_refinement",
                          "robustness", "scheduler_study", "thrust_envelope", "report_and_plots"}) {
      if (!run["stages_s"].contains(k)) continue;
      md << (first ? "" : ", ") << k << " " << fmt("%.1f s", run["stages_s"][k].get<double>());
      first = false;
    }
    md << ".\n";
  }
  if (!run["reused_tunings"].empty()) {
    md << "- PSO runs reused from an earlier invocation with identical settings (resume): ";
    for (const auto& r : run["reused_tunings"]) md << r.get<std::string>() << " ";
    md << "— their own wall times: smc " << fmt("%.1f s", run["tuning_wall_time_s"]["smc"].get<double>()) << ", sta "
       << fmt("%.1f s", run["tuning_wall_time_s"]["sta"].get<double>()) << ", fsmc "
       << fmt("%.1f s", run["tuning_wall_time_s"]["fsmc"].get<double>()) << ".\n";
  }
  md << "- PSO (docs/tuners.md, as the paper): swarm 50, inertia 0.72, c1 = c2 = 1.5, velocity clamp ±0.2 (ub − lb), seed "
     << run["seed"].get<std::uint64_t>() << ", budget " << budget << " evaluations per controller, the paper's bounds.\n";
  md << "- Scenario: h = " << fmt("%g", h) << " s, T = " << fmt("%g", T) << " s, mode "
     << run["scenario"]["mode"].get<std::string>() << ", surface " << run["scenario"]["surface"].get<std::string>()
     << ", centroid " << run["scenario"]["fuzzy"]["centroid"].get<std::string>();
  if (!run["overrides"].empty()) {
    md << ", overrides:";
    for (const auto& o : run["overrides"]) md << " `" << o.get<std::string>() << "`";
  }
  md << ".\n\n";
}

// ---- 1. Verdict

// "FSMC-PSO achieves the lowest value of every index in every channel".
void write_lowest_index_claim(std::ostream& md, const Data& d, const CellWins& in_paper_table4) {
  const CellWins fair = fsmc_wins(d, kFair);
  const CellWins no_sta = fsmc_wins(d, {"paper-smc", "smc-pso"});
  const CellWins printed = fsmc_wins(d, kPrinted);
  md << "- **\"FSMC-PSO achieves the lowest value of every index in every channel\"** — against SMC (Table 3) and our "
        "re-tuned SMC-PSO and STA-PSO it is lowest in **"
     << fair.wins << " of 15** (index, channel) cells; losses: " << join(fair.losses) << ".\n";
  md << "  Against SMC (Table 3) and our SMC-PSO only (STA-PSO left out): " << no_sta.wins << " of 15; losses: "
     << join(no_sta.losses) << ".\n";
  md << "  Against the paper's printed Table 3 parameters (simulated here): " << printed.wins
     << " of 15; losses: " << join(printed.losses) << ".\n";
  md << "  In the paper's own Table 4 it is lowest in " << in_paper_table4.wins << " of 15; losses: "
     << join(in_paper_table4.losses)
     << " — so the claim does not even hold in the paper's own table (its improvement table prints −12.4 % for ITAE ψ "
        "vs STA-PSO).\n";
}

// "Up to 86.58 % reduction in ITAE" and "73.53 % reduction in ITSE" compared to classical SMC.
void write_reduction_claims(std::ostream& md, const Data& d) {
  int ch_smc = 0, ch_pso = 0, ch_pso_t3 = 0, ch_itse = 0;
  const double vs_smc = max_improvement(d, "SMC", 1, "ours_vs_ours", &ch_smc);
  const double vs_pso = max_improvement(d, "SMC-PSO", 1, "ours_vs_ours", &ch_pso);
  const double vs_pso_t3 = max_improvement(d, "SMC-PSO", 1, "ours_vs_table3", &ch_pso_t3);
  const double itse_smc = max_improvement(d, "SMC", 3, "ours_vs_ours", &ch_itse);
  md << "- **\"Up to 86.58 % reduction in ITAE compared to classical SMC\"** — here the largest ITAE reduction of "
        "FSMC-PSO (ours) vs SMC (Table 3) is "
     << pct_plain(vs_smc) << " (channel " << kChPretty[ch_smc] << "); vs our SMC-PSO " << pct_plain(vs_pso)
     << " (channel " << kChPretty[ch_pso] << "); vs the paper's SMC-PSO parameters " << pct_plain(vs_pso_t3)
     << " (channel " << kChPretty[ch_pso_t3] << "). The paper's 86.58 % is its x-channel figure vs SMC-PSO "
        "(see §8 item 5).\n";
  md << "- **\"73.53 % reduction in ITSE compared to classical SMC\"** — here the largest ITSE reduction vs SMC is "
     << pct_plain(itse_smc) << " (channel " << kChPretty[ch_itse] << ").\n";
}

// "FSMC-PSO reduces chattering compared to SMC and SMC-PSO", judged on the chattering over
// every evaluation of the law (I15), with the t_n figure (I10) beside it; then effort and
// the peak forces the lowest-O controllers need.
void write_chattering_claim(std::ostream& md, const Data& d) {
  auto ratio = [&](const char* col) { return d.set_num("fsmc-pso", col) / d.set_num("paper-smc", col); };
  auto four = [&](const char* col, const char* unit) {
    return "FSMC-PSO (ours) " + fmt("%.3g", d.set_num("fsmc-pso", col)) + unit + " vs SMC (Table 3) " +
           fmt("%.3g", d.set_num("paper-smc", col)) + unit + ", SMC-PSO (ours) " + fmt("%.3g", d.set_num("smc-pso", col)) +
           unit + ", STA-PSO (ours) " + fmt("%.3g", d.set_num("sta-pso", col)) + unit;
  };
  const bool holds = d.set_num("fsmc-pso", "chattering_stages_N") <
                     std::min(d.set_num("paper-smc", "chattering_stages_N"), d.set_num("smc-pso", "chattering_stages_N"));
  md << "- **\"FSMC-PSO reduces chattering compared to SMC and SMC-PSO\"** — chattering Σ_k ‖τ_k − τ_{k−1}‖₁ over "
        "every evaluation of the law (each RK4 stage, docs/indices.md (I15)): "
     << four("chattering_stages_N", " N") << "; " << (holds ? "the claim holds" : "the claim does not hold")
     << " on this index, FSMC-PSO / SMC = " << fmt("%.3g", ratio("chattering_stages_N")) << " and FSMC-PSO / SMC-PSO = "
     << fmt("%.3g", d.set_num("fsmc-pso", "chattering_stages_N") / d.set_num("smc-pso", "chattering_stages_N"))
     << " (a ratio near 1 is no clear reduction either way)"
     << ". Taken at the samples t_n only (I10) the same sums are " << four("chattering_samples_N", " N")
     << " (FSMC-PSO / SMC = " << fmt("%.3g", ratio("chattering_samples_N"))
     << (d.run["scenario"]["mode"].get<std::string>() == "sampled"
             ? "): in `sampled` mode, as here, τ is held over each step and the two sums are equal.\n"
             : "): in `continuous` mode SMC's sign() switches between the RK4 stages, where the samples do not look, so "
               "the t_n figure misses most of its switching while the FSMC's changes at t_n (its gains are updated there, once per step) are seen.\n");
  md << "- **Control effort** ∫‖τ‖² dt by the RK4 rule over the stage values (I14): "
     << four("control_effort_stages_N2s", " N² s") << "; by the trapezoid rule over the samples (I9): "
     << four("control_effort_samples_N2s", " N² s") << ".\n";
  // The lowest validated O among the comparable four, and FSMC-PSO.
  std::string best = kMain.front();
  for (const auto& id : kMain)
    if (d.set_num(id, "validated_mean") < d.set_num(best, "validated_mean")) best = id;
  auto peaks = [&](const std::string& id) {
    return d.set(id).label + " " + fmt("%.3g", d.set_num(id, "peak_tau_surge_N") / 1e3) + " kN surge, " +
           fmt("%.3g", d.set_num(id, "peak_tau_sway_N") / 1e3) + " kN sway, " +
           fmt("%.3g", d.set_num(id, "peak_tau_yaw_Nm") / 1e3) + " kN·m yaw";
  };
  const auto& tau_max = d.run["scenario"]["disturbance"]["tau_max"];
  const bool unlimited = tau_max[0].get<double>() == 0.0 && tau_max[1].get<double>() == 0.0 &&
                         tau_max[2].get<double>() == 0.0;
  md << "- **Thrust the results need** (peak |τ| over every evaluation of the law, §4): " << peaks(best);
  if (best != "fsmc-pso") md << "; " << peaks("fsmc-pso");
  md << "; " << peaks("paper-smc") << ". "
     << (unlimited ? "The scenario sets no thrust limit (`actuator.tau_max_* = 0`), so these rankings hold only for a "
                     "vehicle that can deliver those peaks; §10 repeats the comparison under a real thrust envelope."
                   : "The scenario limits the thrust (`actuator.tau_max_*`), so these peaks are within the limits.")
     << "\n";
}

// "FSMC-PSO has the best tracking under every noise level".
void write_noise_claim(std::ostream& md, const Data& d) {
  const json& run = d.run;
  const auto levels = run["robustness"]["levels"];
  int best_levels = 0;
  std::string detail;
  for (const auto& lv : levels) {
    const std::string level = num(lv.get<double>());
    std::string best_id;
    double best = INFINITY;
    for (const auto& id : kMain) {
      const double m = d.robust.number(d.robust.find({{"set", id}, {"level", level}}), "itae_sum_mean");
      if (m < best) {
        best = m;
        best_id = id;
      }
    }
    if (best_id == "fsmc-pso") ++best_levels;
    detail += (detail.empty() ? "" : ", ") + std::string("d=") + level + ": " + d.set(best_id).label;
  }
  md << "- **\"FSMC-PSO has the best tracking under every noise level\"** — lowest mean ITAE sum among the four "
        "comparable controllers at "
     << best_levels << " of " << levels.size() << " levels (" << detail << "); see §7.\n\n";
}

void write_verdict(std::ostream& md, const Data& d, const CellWins& in_paper_table4) {
  const double T = horizon_s(d);
  md << "## 1. Verdict: do the paper's claims hold here?\n\n";
  md << "What follows tests this implementation, with the choices stated in §2 and in docs/paper_discrepancies.md "
        "where the paper is silent or inconsistent (model signs, sliding surface, fuzzy ranges and universes, "
        "controller timing, disturbance shape). It is not a test of the authors' own FSMC code, which is not "
        "published; a different reading of any of those choices may move the numbers.\n\n";
  md << "ITAE sums O = ITAE_x + ITAE_y + ITAE_ψ (the PSO objective) over " << fmt("%g", T)
     << " s; validated = mean ± std of O under 12 tiny initial-state perturbations plus the nominal run "
        "(docs/indices.md):\n\n";
  md << "| parameter set | O (ours) | validated O | paper Table 4 O |\n|---|---:|---:|---:|\n";
  for (const auto& id : kAll)
    md << "| " << d.set(id).label << " | " << f4(d.set_num(id, "itae_sum")) << " | "
       << f4(d.set_num(id, "validated_mean")) << " ± " << f4(d.set_num(id, "validated_stddev")) << " | "
       << f4(d.set_num(id, "paper_itae_sum")) << " |\n";
  md << "\n";

  // Ranking of the comparable four by validated O.
  std::vector<std::string> rank = {"paper-smc", "smc-pso", "sta-pso", "fsmc-pso"};
  std::sort(rank.begin(), rank.end(),
            [&](const auto& a, const auto& b) { return d.set_num(a, "validated_mean") < d.set_num(b, "validated_mean"); });
  md << "- **Ranking by validated O** (SMC Table 3 and our three PSO tunings): ";
  for (std::size_t k = 0; k < rank.size(); ++k)
    md << (k ? " < " : "") << d.set(rank[k]).label << " " << f4(d.set_num(rank[k], "validated_mean"));
  md << ".";
  {
    const double fm = d.set_num("fsmc-pso", "validated_mean"), fs = d.set_num("fsmc-pso", "validated_stddev");
    std::vector<std::string> beats, ties, loses;
    for (const auto& id : {"paper-smc", "smc-pso", "sta-pso", "paper-smc-pso", "paper-sta-pso"}) {
      const double om = d.set_num(id, "validated_mean"), os = d.set_num(id, "validated_stddev");
      const double diff = om - fm;
      if (std::abs(diff) <= fs + os)
        ties.push_back(d.set(id).label);
      else
        (diff > 0 ? beats : loses).push_back(d.set(id).label);
    }
    md << " FSMC-PSO (ours) is better, by more than the summed validation spreads, than: " << join(beats)
       << "; within the spread of (no win either way): " << join(ties) << "; worse than: " << join(loses) << ".\n";
  }
  write_lowest_index_claim(md, d, in_paper_table4);
  write_reduction_claims(md, d);
  write_chattering_claim(md, d);
  write_noise_claim(md, d);
}

// ---- 2. Scenario choices

void write_scenario_choices(std::ostream& md, const Data& d) {
  const json& run = d.run;
  const double T = horizon_s(d);
  const double h = step_s(d);
  md << "## 2. Scenario choices (defaults that differ from, or are missing in, the printed paper)\n\n";
  md << "| choice | here | why |\n|---|---|---|\n";
  md << "| model signs | M ν̇ = −C(ν)ν − D(ν)ν + τ + E, X_u = −70 … (Fossen) | the print drops every minus sign "
        "(Table 2 shows magnitudes); only these signs make the vehicle passive |\n";
  md << "| sliding surface | s = ė + Λe (`surface = " << run["scenario"]["surface"].get<std::string>()
     << "`) | the printed s = ė + Λ∫e gives ë + Λe = 0, an undamped oscillator that never converges (§8 item 6) |\n";
  md << "| controller in RK4 | `mode = " << run["scenario"]["mode"].get<std::string>()
     << "`: the law is evaluated at every RK4 stage | a continuous-time controller inside Simulink's ode4; the paper "
        "does not say; `sampled` (τ held per step) is the alternative |\n";
  md << "| α ζ̇ term, input matrix | f = J̇ν + J M⁻¹(−Cν − Dν), β = J M⁻¹, β⁻¹ = M Jᵀ | the printed α is not "
        "dimensionally consistent; the paper prints β = M⁻¹J, but differentiating ζ̇ = Jν gives J M⁻¹ (the two differ "
        "since m_u ≠ m_v); with the printed order in the controller the Table 3 STA-PSO set scores an ITAE sum of "
        "0.332 instead of 0.384 (docs/paper_discrepancies.md (D2)) |\n";
  md << "| sign(0) | 0 | unspecified in the paper |\n";
  md << "| fuzzy centroid | exact centroid of the piecewise-linear aggregate (`centroid = "
     << run["scenario"]["fuzzy"]["centroid"].get<std::string>()
     << "`) | MATLAB samples 101 points; the sampled mode is kept as a reference |\n";
  {
    const auto& fz = run["scenario"]["fuzzy"];
    md << "| fuzzy inputs | a = min(\\|s\\|/S, 1), b = min(\\|ṡ\\|/Ṡ, 1), S = [" << fz["s_range"][0].get<double>() << ", "
       << fz["s_range"][1].get<double>() << ", " << fz["s_range"][2].get<double>() << "], Ṡ = ["
       << fz["sdot_range"][0].get<double>() << ", " << fz["sdot_range"][1].get<double>() << ", "
       << fz["sdot_range"][2].get<double>()
       << "]; " << sdot_description(fz)
       << "; gains updated once per step and held | the paper's text names the tracking "
          "error and its rate as the inputs, its rule table and membership figure use s and ṡ (we follow the table); "
          "it gives neither the normalisation ranges, nor how ṡ is obtained, nor the update rate; a plain backward "
          "difference (`--set fuzzy.sdot=difference`) makes the gains cycle from step to step (section 9) |\n";
    md << "| fuzzy output universes | λ ∈ [" << fz["lambda_universe"][0].get<double>() << ", "
       << fz["lambda_universe"][1].get<double>() << "], k ∈ [" << fz["k_universe"][0].get<double>() << ", "
       << fz["k_universe"][1].get<double>()
       << "], peaks sorted, Low = tri(lo, c_L, c_M) … | not printed; they are also FSMC-PSO's PSO bounds; because "
          "the three peaks of each output are sorted before use, a parameter's name (`k_x_H`, …) need not be the "
          "peak it ends up as (§3 lists the mapping) |\n";
  }
  md << "| super-twisting law | w = −f + ζ̈_d − Λė − K₁\\|s\\|^½ sign(s) + z, ż = −K₂ sign(s) | the paper prints no STA "
        "equations |\n";
  md << "| indices | trapezoid over the " << (static_cast<long>(T / h + 0.5) + 1) << " samples t_n = n h, n = 0…N, T = "
     << fmt("%g", T) << " s; RMSE over the same samples | as the paper states (40 s); its Table 4 looks computed over "
                        "20 s (§8 item 1) |\n";
  {
    const auto& dist = run["scenario"]["disturbance"];
    const bool shared = dist.contains("shared") && dist["shared"].get<bool>();
    md << "| disturbance | E = d · n(t), "
       << (shared ? "one standard normal per step applied to all three channels (`disturbance.shared = true`)"
                  : "n ~ N(0, I₃) independent per channel (`disturbance.shared = false`)")
       << ", drawn per step and held, seeds 1…" << run["robustness"]["seeds"].get<int>()
       << " | the paper's code draws one scalar, d · randn(1,1), per step (`disturbance.shared = true` is that "
          "reading); it names only d4 = 60; d1…d6 = 10, 20, 40, 60, 80, 100 are our choice (docs/model.md) |\n";
  }
  md << "| SMC-PSO / STA-PSO bounds | as printed (paper/bounds.csv) | the paper's own results lie outside them (§8 "
        "item 3) |\n\n";
}

// ---- 3. Parameter sets (each read from params/<set>.json)

void write_parameter_sets(std::ostream& md, const Data& d) {
  md << "## 3. Parameter sets\n\n";
  md << "Each set is saved as `params/<set>.json` (loadable by `auvtune simulate --controller C --params FILE`); our "
        "PSO runs are in `tuning/<controller>-pso/` (summary.json with the best θ, validated cost and per-iteration "
        "best; trace.csv with every evaluation).\n\n";
  md << "A fuzzy output's three peaks (parameters named `…_L`, `…_M`, `…_H`) are clamped to the output universe "
        "and sorted before use (docs/model.md), so the entry named `_H` is not necessarily the High peak. For such "
        "triples the table gives the entries as stored, then the peaks the scheduler uses: `k_x (L, M, H) a, b, c → "
        "c_L, c_M, c_H`.\n\n";
  md << "| set | source | θ |\n|---|---|---|\n";
  const auto& fuzzy = d.run["scenario"]["fuzzy"];
  for (const auto& id : kAll) {
    const json p = json::parse(read_file(d.dir / "params" / (id + ".json")));
    std::string theta;
    const std::size_t n = p["params"].size();
    auto name = [&](std::size_t i) { return p["parameter_names"][i].get<std::string>(); };
    auto ends = [](const std::string& x, const char* suffix) {
      return x.size() > 2 && x.compare(x.size() - 2, 2, suffix) == 0;
    };
    for (std::size_t i = 0; i < n; ++i) {
      const std::string nm = name(i);
      const std::string stem = nm.size() > 2 ? nm.substr(0, nm.size() - 2) : nm;
      if (i + 2 < n && ends(nm, "_L") && name(i + 1) == stem + "_M" && name(i + 2) == stem + "_H") {
        const json& universe = fuzzy[stem.rfind("lambda", 0) == 0 ? "lambda_universe" : "k_universe"];
        const double lo = universe[0].get<double>(), hi = universe[1].get<double>();
        std::array<double, 3> v, used;
        for (int q = 0; q < 3; ++q) {
          v[q] = p["params"][i + q].get<double>();
          used[q] = std::min(std::max(v[q], lo), hi);
        }
        std::sort(used.begin(), used.end());
        theta += (i ? ", " : "") + stem + " (L, M, H) " + fmt("%.4g", v[0]) + ", " + fmt("%.4g", v[1]) + ", " +
                 fmt("%.4g", v[2]) + " → " + fmt("%.4g", used[0]) + ", " + fmt("%.4g", used[1]) + ", " +
                 fmt("%.4g", used[2]);
        i += 2;
        continue;
      }
      theta += (i ? ", " : "") + nm + " " + fmt("%.4g", p["params"][i].get<double>());
    }
    md << "| " << d.set(id).label << " (`params/" << id << ".json`) | " << p["source"].get<std::string>() << " | "
       << theta << " |\n";
  }
  md << "\n";
}

// ---- 4. Table 4 rebuilt

void write_table4(std::ostream& md, const Data& d) {
  const double T = horizon_s(d);
  md << "## 4. Table 4 rebuilt (nominal scenario, T = " << fmt("%g", T) << " s)\n\n";
  md << "Each cell: our value, then (in brackets) its deviation from the paper's printed value of that column. "
        "\"T3\" = the paper's printed Table 3 parameters simulated here; \"ours\" = our PSO tuning. "
        "Data: `table4.csv` (every value in round-trip precision, with the paper's value and relative deviation).\n\n";
  md << "| index | ch | SMC paper | SMC T3 | SMC-PSO paper | SMC-PSO T3 | SMC-PSO ours | STA-PSO paper | STA-PSO T3 | "
        "STA-PSO ours | FSMC-PSO paper | FSMC-PSO ours |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto cell = [&](const std::string& id, int i, int c) {
    return f4(d.t4(id, i, c)) + " (" + dev(d.t4(id, i, c, "rel_dev")) + ")";
  };
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) {
      md << "| " << kIdx[i] << " | " << kChPretty[c] << " | " << f4(d.t4("paper-smc", i, c, "paper")) << " | "
         << cell("paper-smc", i, c) << " | " << f4(d.t4("paper-smc-pso", i, c, "paper")) << " | "
         << cell("paper-smc-pso", i, c) << " | " << cell("smc-pso", i, c) << " | "
         << f4(d.t4("paper-sta-pso", i, c, "paper")) << " | " << cell("paper-sta-pso", i, c) << " | "
         << cell("sta-pso", i, c) << " | " << f4(d.t4("fsmc-pso", i, c, "paper")) << " | " << cell("fsmc-pso", i, c)
         << " |\n";
    }
  md << "| ITAE sum | | " << f4(d.set_num("paper-smc", "paper_itae_sum")) << " | " << f4(d.set_num("paper-smc", "itae_sum"))
     << " | " << f4(d.set_num("paper-smc-pso", "paper_itae_sum")) << " | " << f4(d.set_num("paper-smc-pso", "itae_sum"))
     << " | " << f4(d.set_num("smc-pso", "itae_sum")) << " | " << f4(d.set_num("paper-sta-pso", "paper_itae_sum"))
     << " | " << f4(d.set_num("paper-sta-pso", "itae_sum")) << " | " << f4(d.set_num("sta-pso", "itae_sum")) << " | "
     << f4(d.set_num("fsmc-pso", "paper_itae_sum")) << " | " << f4(d.set_num("fsmc-pso", "itae_sum")) << " |\n\n";
  md << "Control indices (beyond the paper; docs/indices.md, section 4). \"stages\": over every point where the law is "
        "evaluated, i.e. the four RK4 stages of every step in `continuous` mode (effort by the RK4 rule (I14), "
        "chattering over consecutive evaluations (I15)); \"t_n\": at the samples only (effort by the trapezoid rule "
        "(I9), chattering (I10)). In `sampled` mode the two chattering columns are equal. "
        "Data: `sets.csv`.\n\n"
        "| set | effort, stages (N² s) | chattering, stages (N) | effort, t_n (N² s) | chattering, t_n (N) |\n"
        "|---|---:|---:|---:|---:|\n";
  for (const auto& id : kAll)
    md << "| " << d.set(id).label << " | " << fmt("%.4g", d.set_num(id, "control_effort_stages_N2s")) << " | "
       << fmt("%.4g", d.set_num(id, "chattering_stages_N")) << " | "
       << fmt("%.4g", d.set_num(id, "control_effort_samples_N2s")) << " | "
       << fmt("%.4g", d.set_num(id, "chattering_samples_N")) << " |\n";
  md << "\nPeak applied force max_k |τ_k,i| over every evaluation of the law (I16), the thrust each set needs "
        "(the scenario sets no limit unless `actuator.tau_max_*` > 0):\n\n"
        "| set | surge (N) | sway (N) | yaw (N·m) |\n|---|---:|---:|---:|\n";
  for (const auto& id : kAll)
    md << "| " << d.set(id).label << " | " << fmt("%.4g", d.set_num(id, "peak_tau_surge_N")) << " | "
       << fmt("%.4g", d.set_num(id, "peak_tau_sway_N")) << " | " << fmt("%.4g", d.set_num(id, "peak_tau_yaw_Nm"))
       << " |\n";
  md << "\n";
}

// ---- 5. Improvements

void write_improvements(std::ostream& md, const Data& d, const std::vector<std::string>& slips) {
  md << "## 5. Improvement of FSMC-PSO (Table 4, lower half), 100 · (baseline − FSMC) / baseline\n\n";
  md << "\"printed\" = the paper's table; \"recomp.\" = recomputed from the paper's Table 4 (flags printing slips); "
        "\"ours/T3\" = our FSMC-PSO vs the baseline with the paper's Table 3 parameters; \"ours/ours\" = vs our PSO "
        "re-tuning (for SMC both are the hand-tuned Table 3 gains). Data: `improvements.csv`.\n\n";
  md << "| index | ch | vs SMC printed | recomp. | ours | vs SMC-PSO printed | recomp. | ours/T3 | ours/ours | vs STA-PSO "
        "printed | recomp. | ours/T3 | ours/ours |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) {
      md << "| " << kIdx[i] << " | " << kChPretty[c];
      for (const char* v : {"SMC", "SMC-PSO", "STA-PSO"}) {
        md << " | " << fmt("%.2f", d.impr(v, i, c, "paper_printed")) << " | "
           << fmt("%.2f", d.impr(v, i, c, "paper_recomputed")) << " | "
           << fmt("%.1f", d.impr(v, i, c, "ours_vs_table3"));
        if (std::string(v) != "SMC") md << " | " << fmt("%.1f", d.impr(v, i, c, "ours_vs_ours"));
      }
      md << " |\n";
    }
  md << "\nPrinted improvements that differ from the paper's own Table 4 by more than the rounding of both "
        "tables allows (Table 4 to 4 decimals, the improvements to 2, or 1 for STA-PSO; the ± is that allowance): "
     << join(slips) << ". These are slips of a few hundredths of a point, harmless to the argument.\n\n";
}

// ---- 6. PSO runs

void write_pso_runs(std::ostream& md, const Data& d, const std::vector<Figure>& figs) {
  md << "## 6. PSO runs: found cost vs validated cost (Fig. 5)\n\n";
  md << "The objective is rugged (docs/indices.md): a found optimum can be a lucky point of the chattering band. "
        "\"found\" = best evaluated O; \"re-simulated\" = O of `simulate --params params/<set>.json` (must be equal); "
        "validated = 13 re-evaluations with x(0), y(0), ψ(0) shifted by ±1e-9 and ±1e-6.\n\n";
  md << "| run | evaluations | termination | wall time | initial-swarm best | found O | re-simulated O | validated mean ± "
        "std [min, max] |\n|---|---:|---|---:|---:|---:|---:|---|\n";
  for (const char* c : {"smc", "sta", "fsmc"}) {
    const json& t = d.tuning.at(c);
    const std::string id = std::string(c) + "-pso";
    md << "| " << d.set(id).label << " | " << t["evaluations_used"].get<int>() << " | "
       << t["termination_reason"].get<std::string>() << " | " << fmt("%.1f s", t["wall_time_s"].get<double>()) << " | "
       << f4(t["initial_cost"].get<double>()) << " | " << f4(t["best_cost"].get<double>()) << " | "
       << f4(d.set_num(id, "itae_sum")) << " | " << f4(d.set_num(id, "validated_mean")) << " ± "
       << f4(d.set_num(id, "validated_stddev")) << " [" << f4(d.set_num(id, "validated_min")) << ", "
       << f4(d.set_num(id, "validated_max")) << "] |\n";
  }
  md << "\nThe paper's Fig. 5 (described in its text): FSMC-PSO from ≈51 to ≈36, STA-PSO from ≈15 to below 2, SMC-PSO "
        "from ≈13 to ≈3.5.\n\n";
  md << figure_md(figs, "fig05_pso_convergence");
}

// ---- 7. Time responses and robustness

// The robustness statistics over the noise levels, and the Fig. 14 panels.
void write_robustness(std::ostream& md, const Data& d, const std::vector<Figure>& figs) {
  const json& run = d.run;
  md << "### Robustness (Fig. 14)\n\n";
  md << "Each controller × d1…d6 × " << run["robustness"]["seeds"].get<int>()
     << " seeds. Mean ± standard deviation of the ITAE sum (data: `robustness_summary.csv`, every run in "
        "`robustness_runs.csv`):\n\n";
  md << "| set | nominal (d = 0) |";
  for (const auto& lv : run["robustness"]["levels"]) md << " d = " << fmt("%g", lv.get<double>()) << " |";
  md << "\n|---|---:|";
  for (std::size_t k = 0; k < run["robustness"]["levels"].size(); ++k) md << "---:|";
  md << "\n";
  for (const auto& id : kAll) {
    md << "| " << d.set(id).label << " | " << f3(d.set_num(id, "itae_sum")) << " |";
    for (const auto& lv : run["robustness"]["levels"]) {
      const std::size_t r = d.robust.find({{"set", id}, {"level", num(lv.get<double>())}});
      md << " " << f3(d.robust.number(r, "itae_sum_mean")) << " ± " << f3(d.robust.number(r, "itae_sum_stddev"));
      if (d.robust.number(r, "nonfinite") > 0) md << " (" << d.robust.cell(r, "nonfinite") << " diverged)";
      md << " |";
    }
    md << "\n";
  }
  md << "\nThe noise is small against the switching gains (β⁻¹K is of order 10⁴ N): RMSE, dominated by the initial "
        "transient, hardly moves, and for the switching controllers the ITAE sum can even fall as d grows (compare "
        "the nominal column) — the noise breaks up the deterministic chattering limit cycle whose offset dominates "
        "the nominal ITAE (§8 item 7).\n";
  md << "\nRMSE y (m), mean ± std:\n\n| set |";
  for (const auto& lv : run["robustness"]["levels"]) md << " d = " << fmt("%g", lv.get<double>()) << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < run["robustness"]["levels"].size(); ++k) md << "---:|";
  md << "\n";
  for (const auto& id : kAll) {
    md << "| " << d.set(id).label << " |";
    for (const auto& lv : run["robustness"]["levels"]) {
      const std::size_t r = d.robust.find({{"set", id}, {"level", num(lv.get<double>())}});
      md << " " << fmt("%.4f", d.robust.number(r, "RMSE_y_mean")) << " ± "
         << fmt("%.4f", d.robust.number(r, "RMSE_y_stddev")) << " |";
    }
    md << "\n";
  }
  md << "\n" << figure_md(figs, "fig14_robustness") << figure_md(figs, "fig14_xy_noise")
     << figure_md(figs, "fig14_ey_noise");
}

void write_time_responses(std::ostream& md, const Data& d, const std::vector<Figure>& figs) {
  const json& run = d.run;
  md << "## 7. Time responses and robustness (Figs. 8–14)\n\n";
  md << "Figures 8–13 show SMC with the Table 3 gains and our three PSO tunings (the comparable set); a second Fig. 8 "
        "uses the paper's printed Table 3 parameters. All traces are in `traces/` (every "
     << run["trace_every"].get<int>() << "th step, and `*_zoom.csv` at every step over a short window).\n\n";
  for (const char* f : {"fig08_xy", "fig08_xy_table3", "fig09_fsmc_gains", "fig10_pose", "fig11_error",
                        "fig12_velocity", "fig13_control", "fig13_control_zoom"})
    md << figure_md(figs, f);
  write_robustness(md, d, figs);
}

// ---- 8. The paper's inconsistencies, one function per item

// Item 1: Table 4 looks computed over 20 s, not the stated 40 s.
void write_horizon_item(std::ostream& md, const Data& d) {
  const double T = horizon_s(d);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& id : kPrinted)
    for (int c = 0; c < 3; ++c) {
      const double r = d.t4(id, 2, c, "paper") / std::pow(d.t4(id, 4, c, "paper"), 2);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  for (int c = 0; c < 3; ++c) {
    const double r = d.t4("fsmc-pso", 2, c, "paper") / std::pow(d.t4("fsmc-pso", 4, c, "paper"), 2);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  double olo = INFINITY, ohi = -INFINITY, tlo = INFINITY, thi = -INFINITY;
  for (const auto& id : kAll)
    for (int c = 0; c < 3; ++c) {
      const double r = d.t4(id, 2, c) / std::pow(d.t4(id, 4, c), 2);
      olo = std::min(olo, r);
      ohi = std::max(ohi, r);
      const double r20 = d.h20v(id, 2, c, "ours_20s") / std::pow(d.h20v(id, 4, c, "ours_20s"), 2);
      tlo = std::min(tlo, r20);
      thi = std::max(thi, r20);
    }
  md << "1. **Table 4 looks computed over 20 s, not the stated 40 s.** ISE / RMSE² equals the averaging time. In the "
        "paper's Table 4 it lies in ["
     << fmt("%.2f", lo) << ", " << fmt("%.2f", hi) << "] s over the 12 (controller, channel) pairs; in ours it is ["
     << fmt("%.2f", olo) << ", " << fmt("%.2f", ohi) << "] s over " << fmt("%g", T) << " s and [" << fmt("%.2f", tlo)
     << ", " << fmt("%.2f", thi) << "] s when we stop at 20 s. Our indices at 20 s beside the paper's "
                                    "(data: `horizon_20s.csv`):\n\n";
  md << "   | set | ITAE sum (" << fmt("%g", T) << " s) | ITAE sum (20 s) | paper | mean abs. deviation of the 15 cells, "
     << fmt("%g", T) << " s | same, 20 s |\n   |---|---:|---:|---:|---:|---:|\n";
  for (const auto& id : kAll) {
    double s_full = 0, s20 = 0, dev_full = 0, dev20 = 0;
    for (int c = 0; c < 3; ++c) {
      s_full += d.h20v(id, 1, c, "ours_full_horizon");
      s20 += d.h20v(id, 1, c, "ours_20s");
    }
    for (int i = 0; i < 5; ++i)
      for (int c = 0; c < 3; ++c) {
        dev_full += std::abs(d.h20v(id, i, c, "rel_dev_full_horizon")) / 15.0;
        dev20 += std::abs(d.h20v(id, i, c, "rel_dev_20s")) / 15.0;
      }
    md << "   | " << d.set(id).label << " | " << f4(s_full) << " | " << f4(s20) << " | "
       << f4(d.set_num(id, "paper_itae_sum")) << " | " << fmt("%.0f %%", 100 * dev_full) << " | "
       << fmt("%.0f %%", 100 * dev20) << " |\n";
  }
  md << "\n   Per cell at 20 s (ours / paper) for the y channel, where most of the error is:\n\n   | set |";
  for (int i = 0; i < 5; ++i) md << " " << kIdx[i] << " y |";
  md << "\n   |---|---:|---:|---:|---:|---:|\n";
  for (const auto& id : kAll) {
    md << "   | " << d.set(id).label << " |";
    for (int i = 0; i < 5; ++i)
      md << " " << f4(d.h20v(id, i, 1, "ours_20s")) << " / " << f4(d.h20v(id, i, 1, "paper")) << " |";
    md << "\n";
  }
  md << "\n";
}

// Item 2: Fig. 5's final costs do not equal Table 4's ITAE sums.
void write_fig5_cost_item(std::ostream& md, const Data& d) {
  const auto& f5 = d.tuning;
  md << "2. **Fig. 5's final costs do not equal Table 4's ITAE sums.** Paper: Fig. 5 ends near 36 (FSMC-PSO), 3.5 "
        "(SMC-PSO) and below 2 (STA-PSO), Table 4 sums are "
     << f4(d.paper_sum("FSMC-PSO")) << ", " << f4(d.paper_sum("SMC-PSO")) << ", " << f4(d.paper_sum("STA-PSO"))
     << ". Ours, by construction the same number: FSMC-PSO final PSO cost " << f4(f5.at("fsmc")["best_cost"].get<double>())
     << " = re-simulated sum " << f4(d.set_num("fsmc-pso", "itae_sum")) << "; SMC-PSO "
     << f4(f5.at("smc")["best_cost"].get<double>()) << " = " << f4(d.set_num("smc-pso", "itae_sum")) << "; STA-PSO "
     << f4(f5.at("sta")["best_cost"].get<double>()) << " = " << f4(d.set_num("sta-pso", "itae_sum"))
     << ". The paper's Table 3 parameters give here: SMC-PSO " << f4(d.set_num("paper-smc-pso", "itae_sum"))
     << ", STA-PSO " << f4(d.set_num("paper-sta-pso", "itae_sum")) << " (and "
     << f4(d.h20v("paper-smc-pso", 1, 0, "ours_20s") + d.h20v("paper-smc-pso", 1, 1, "ours_20s") +
           d.h20v("paper-smc-pso", 1, 2, "ours_20s"))
     << ", "
     << f4(d.h20v("paper-sta-pso", 1, 0, "ours_20s") + d.h20v("paper-sta-pso", 1, 1, "ours_20s") +
           d.h20v("paper-sta-pso", 1, 2, "ours_20s"))
     << " over 20 s) — neither matches both the figure and the table.\n\n";
}

// Item 3: Table 3's PSO results lie outside the printed PSO bounds.
void write_bounds_item(std::ostream& md, const Data& d) {
  std::vector<std::string> out_rows;
  for (std::size_t r = 0; r < d.bounds.size(); ++r)
    if (d.bounds.cell(r, "outside") == "1")
      out_rows.push_back(d.bounds.cell(r, "set") + " " + d.bounds.cell(r, "parameter") + " = " +
                         fmt("%.4f", d.bounds.number(r, "value")) + " (bounds [" +
                         fmt("%g", d.bounds.number(r, "lower")) + ", " + fmt("%g", d.bounds.number(r, "upper")) + "])");
  md << "3. **Table 3's PSO results lie outside the printed PSO bounds.** Outside here: " << join(out_rows)
     << ". Our PSO runs respect the bounds (every coordinate is clamped). Effect of the violation, ITAE sum with "
        "the printed values vs the same values clamped into the bounds: SMC-PSO "
     << f4(d.set_num("paper-smc-pso", "itae_sum")) << " vs " << f4(d.set_num("paper-smc-pso", "itae_sum_clamped_to_bounds"))
     << ", STA-PSO " << f4(d.set_num("paper-sta-pso", "itae_sum")) << " vs "
     << f4(d.set_num("paper-sta-pso", "itae_sum_clamped_to_bounds")) << ".\n\n";
}

// Item 4: Table 4's SMC-PSO is worse than hand-tuned SMC.
void write_smc_pso_item(std::ostream& md, const Data& d) {
  bool smc_inside = true;
  for (std::size_t r = 0; r < d.bounds.size(); ++r)
    if (d.bounds.cell(r, "set") == "paper-smc" && d.bounds.cell(r, "outside") == "1") smc_inside = false;
  md << "4. **Table 4's SMC-PSO is worse than hand-tuned SMC although PSO minimised exactly that sum.** Paper: "
     << f4(d.paper_sum("SMC-PSO")) << " vs " << f4(d.paper_sum("SMC")) << ". The hand-tuned gains lie "
     << (smc_inside ? "inside" : "OUTSIDE") << " the SMC-PSO bounds, so a working PSO can always match them. Ours: "
        "the paper's SMC-PSO parameters give "
     << f4(d.set_num("paper-smc-pso", "itae_sum")) << " vs SMC (Table 3) " << f4(d.set_num("paper-smc", "itae_sum"))
     << "; our PSO re-tuning gives " << f4(d.set_num("smc-pso", "itae_sum")) << " (validated "
     << f4(d.set_num("smc-pso", "validated_mean")) << " ± " << f4(d.set_num("smc-pso", "validated_stddev"))
     << "), " << (d.set_num("smc-pso", "itae_sum") < d.set_num("paper-smc", "itae_sum") ? "better" : "NOT better")
     << " than the hand-tuned SMC.\n\n";
}

// Item 5: the "86.58 % ITAE reduction" is the x-channel figure vs SMC-PSO.
void write_improvement_figure_item(std::ostream& md, const Data& d) {
  md << "5. **\"86.58 % ITAE reduction compared to classical SMC\" is the x-channel figure vs SMC-PSO.** Recomputed "
        "from the paper's Table 4: ITAE x vs SMC-PSO "
     << pct_plain(d.impr("SMC-PSO", 1, 0, "paper_recomputed")) << ", vs SMC " << pct_plain(d.impr("SMC", 1, 0, "paper_recomputed"))
     << " (x), " << pct_plain(d.impr("SMC", 1, 1, "paper_recomputed")) << " (y), "
     << pct_plain(d.impr("SMC", 1, 2, "paper_recomputed")) << " (ψ). Ours (FSMC-PSO ours): vs SMC "
     << pct_plain(d.impr("SMC", 1, 0, "ours_vs_ours")) << " / " << pct_plain(d.impr("SMC", 1, 1, "ours_vs_ours"))
     << " / " << pct_plain(d.impr("SMC", 1, 2, "ours_vs_ours")) << " (x / y / ψ); vs our SMC-PSO "
     << pct_plain(d.impr("SMC-PSO", 1, 0, "ours_vs_ours")) << " / " << pct_plain(d.impr("SMC-PSO", 1, 1, "ours_vs_ours"))
     << " / " << pct_plain(d.impr("SMC-PSO", 1, 2, "ours_vs_ours")) << "; vs the paper's SMC-PSO parameters "
     << pct_plain(d.impr("SMC-PSO", 1, 0, "ours_vs_table3")) << " / "
     << pct_plain(d.impr("SMC-PSO", 1, 1, "ours_vs_table3")) << " / "
     << pct_plain(d.impr("SMC-PSO", 1, 2, "ours_vs_table3")) << ". (The \"73.53 % ITSE\" figure is ITSE ψ vs SMC: "
     << pct_plain(d.impr("SMC", 3, 2, "paper_recomputed")) << " recomputed.)\n\n";
}

// Item 6: the printed integral sliding surface cannot converge.
void write_integral_surface_item(std::ostream& md, const Data& d) {
  const std::size_t pi = d.integral.find({{"surface", "proportional"}}), ii = d.integral.find({{"surface", "integral"}});
  md << "6. **The printed integral sliding surface cannot converge.** SMC with the Table 3 gains, s = ė + Λ∫e "
        "(`surface = integral`) vs s = ė + Λe: ITAE sum "
     << f4(d.integral.number(ii, "itae_sum")) << " vs " << f4(d.integral.number(pi, "itae_sum")) << "; RMSE y "
     << f4(d.integral.number(ii, "RMSE_y")) << " m vs " << f4(d.integral.number(pi, "RMSE_y")) << " m; mean |e_y| over "
                                                                                                "the last quarter of the run "
     << f4(d.integral.number(ii, "mean_abs_error_y_last_quarter_m")) << " m vs "
     << f4(d.integral.number(pi, "mean_abs_error_y_last_quarter_m")) << " m; |e_y(T)| "
     << f4(d.integral.number(ii, "final_abs_error_y_m")) << " m vs " << f4(d.integral.number(pi, "final_abs_error_y_m"))
     << " m (data: `integral_surface.csv`, trace `traces/paper-smc_integral_surface.csv`). The paper's Table 4 "
        "SMC row (RMSE y "
     << f4(d.t4("paper-smc", 4, 1, "paper")) << " m) is close to the proportional surface, not the printed one.\n\n";
}

// Item 7: at h = 1 ms much of the ITAE is the discretisation chattering band.
void write_step_refinement_item(std::ostream& md, const Data& d, const std::vector<Figure>& figs) {
  const double h = step_s(d);
  md << "7. **Observed property: at h = 1 ms much of the ITAE is the discretisation chattering band.** ITAE sum "
        "vs step (data: `step_refinement.csv`):\n\n   | set |";
  std::vector<std::string> hs;
  for (std::size_t r = 0; r < d.steps.size(); ++r)
    if (d.steps.cell(r, "set") == "paper-smc") hs.push_back(d.steps.cell(r, "step_s"));
  for (const auto& hv : hs) md << " h = " << fmt("%g", std::stod(hv)) << " s |";
  md << "\n   |---|";
  for (std::size_t k = 0; k < hs.size(); ++k) md << "---:|";
  md << "\n";
  for (const auto& id : kAll) {
    md << "   | " << d.set(id).label << " |";
    for (const auto& hv : hs) {
      const std::size_t r = d.steps.find({{"set", id}, {"step_s", hv}});
      md << " " << f4(d.steps.number(r, "itae_sum")) << " |";
    }
    md << "\n";
  }
  md << "\n   SMC (Table 3), per channel at each step: ";
  for (const auto& hv : hs) {
    const std::size_t r = d.steps.find({{"set", "paper-smc"}, {"step_s", hv}});
    md << "h = " << fmt("%g", std::stod(hv)) << ": ITAE x/y/ψ " << f4(d.steps.number(r, "ITAE_x")) << " / "
       << f4(d.steps.number(r, "ITAE_y")) << " / " << f4(d.steps.number(r, "ITAE_psi")) << " (" << d.steps.cell(r, "steps")
       << " steps, " << fmt("%.2f s", d.steps.number(r, "wall_time_s")) << "); ";
  }
  md << "the PSO tunings were made at h = " << fmt("%g", h) << " s, so part of what they optimise is this band.";
  // Which sets get worse when the step is halved: tuned into the band of this step.
  if (hs.size() >= 2) {
    std::vector<std::string> worse;
    for (const auto& id : kAll) {
      const double o1 = d.steps.number(d.steps.find({{"set", id}, {"step_s", hs[0]}}), "itae_sum");
      const double o2 = d.steps.number(d.steps.find({{"set", id}, {"step_s", hs[1]}}), "itae_sum");
      if (o2 > o1) worse.push_back(d.set(id).label + " " + f4(o1) + " → " + f4(o2));
    }
    md << " Sets whose O gets worse when h is halved from " << fmt("%g", std::stod(hs[0])) << " to "
       << fmt("%g", std::stod(hs[1])) << " s (so their optimum lives in the " << fmt("%g", std::stod(hs[0]))
       << " s discretisation band, not in the continuous-time loop): " << join(worse) << ".";
  }
  md << "\n\n" << figure_md(figs, "step_refinement");
}

// Item 8: the paper's own Table 4 contradicts its "lowest on every index" claim.
void write_own_table_item(std::ostream& md, const CellWins& in_paper_table4, const std::vector<std::string>& slips) {
  md << "8. **Also found here: the paper's own Table 4 contradicts its \"lowest on every index\" claim** — FSMC-PSO is "
        "not lowest in: "
     << join(in_paper_table4.losses) << ". Printed improvement cells that do not follow from its Table 4: "
     << join(slips) << ".\n\n";
}

void write_inconsistencies(std::ostream& md, const Data& d, const std::vector<Figure>& figs,
                           const CellWins& in_paper_table4, const std::vector<std::string>& slips) {
  md << "## 8. The paper's inconsistencies (docs/paper_discrepancies.md), with our numbers\n\n";
  write_horizon_item(md, d);
  write_fig5_cost_item(md, d);
  write_bounds_item(md, d);
  write_smc_pso_item(md, d);
  write_improvement_figure_item(md, d);
  write_integral_surface_item(md, d);
  write_step_refinement_item(md, d, figs);
  write_own_table_item(md, in_paper_table4, slips);
}

// ---- 9. FSMC scheduler variants (beyond the paper)

// The scheduler study (experiments/reproduce_run.cpp: scheduler_study.csv,
// traces/scheduler_*.csv, run.json "scheduler_study"); absent in runs made before it.
bool has_scheduler_study(const fs::path& dir) {
  return fs::exists(dir / "scheduler_study.csv") && fs::exists(dir / "run.json");
}

std::vector<Figure> render_scheduler_figures(const fs::path& dir, const json& run, bool render) {
  std::vector<Figure> figs;
  if (!has_scheduler_study(dir) || !run.contains("scheduler_study")) return figs;
  const json& variants = run["scheduler_study"]["variants"];
  const char* colors[5] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  const std::string head = "set termoption noenhanced\nset grid lc rgb '#dddddd'\nset xlabel 't (s)'\n";
  auto panel = [&](const std::string& column, const std::string& suffix, bool titles) {
    std::string s = "plot ";
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const std::string id = variants[i]["id"].get<std::string>();
      s += std::string(i ? ", " : "") + "'../traces/scheduler_" + id + suffix + ".csv' using 't_s':'" + column +
           "' with lines lw 1.2 lc rgb '" + colors[i % 5] + "'" + (titles ? " title '" + id + "'" : " notitle");
    }
    return s + "\n";
  };
  auto add = [&](const std::string& name, const std::string& caption, const std::string& script) {
    if (render) render_png(dir / "figures" / (name + ".png"), head + script, 1100, 900);
    figs.push_back({"figures/" + name + ".png", caption});
  };
  const double T = run["scenario"]["horizon_s"].get<double>();
  const double z0 = std::min(0.69, 0.5 * std::min(T, 2.0)), z1 = std::min(z0 + 0.04, std::min(T, 2.0));
  std::string zoom = "set multiplot layout 3,1 title 'FSMC-PSO parameters under each scheduler, " + fmt("%.3f", z0) +
                     fmt("-%.3f s'\n", z1) + fmt("set xrange [%g:", z0) + fmt("%g]\nset key outside right\n", z1);
  zoom += "set ylabel 'lambda_y'\n" + panel("lambda_y", "_fsmc-pso", true);
  zoom += "set ylabel 'k_y'\n" + panel("k_y", "_fsmc-pso", true);
  zoom += "set ylabel 's_y'\n" + panel("s_y", "_fsmc-pso", true) + "unset multiplot";
  add("scheduler_gains_zoom",
      "λ_y, k_y and s_y at every step with the FSMC-PSO parameters under each scheduler variant "
      "(data: traces/scheduler_*_fsmc-pso.csv)",
      zoom);
  std::string whole = "set multiplot layout 2,1 title 'each scheduler with its own re-tuned parameters, first 2 s'\n"
                      "set key outside right\n";
  whole += "set ylabel 'lambda_y'\n" + panel("lambda_y", "", true);
  whole += "set ylabel 'k_y'\n" + panel("k_y", "", true) + "unset multiplot";
  add("scheduler_gains", "λ_y and k_y at every step over the first 2 s, each scheduler variant with its own PSO "
                         "re-tuned parameters (data: traces/scheduler_*.csv)",
      whole);
  return figs;
}

void write_scheduler_study(std::ostream& md, const fs::path& dir, const json& run, const std::vector<Figure>& figs) {
  md << "## 9. FSMC scheduler variants (beyond the paper)\n\n";
  if (!has_scheduler_study(dir) || !run.contains("scheduler_study")) {
    md << "Not part of this run (made before the scheduler study existed).\n\n";
    return;
  }
  const CsvTable t = CsvTable::read(dir / "scheduler_study.csv");
  const json& study = run["scheduler_study"];
  md << "The FSMC builds s with the λ in force and schedules λ from s and from ṡ, a backward difference of s; a "
        "change of λ therefore enters ṡ as Δλ·e/h, which can drive a period-2 cycle of the gains "
        "(docs/model.md, \"Scheduler variants\"). Each variant below was re-tuned by the same PSO as FSMC-PSO "
        "(same settings, budget, seed); `lowpass` (τ = 50 ms), the default, is the scheduler of every other "
        "section of this report, and its rows are the FSMC-PSO set of Table 4. "
        "Statistics over the first " << fmt("%g", study["early_s"].get<double>())
     << " s at every step: sign changes of s_y per second, mean and largest |Δλ_y| per step, the fraction of "
        "consecutive λ_y moves that reverse direction, and the share of the chattering index at the samples t_n "
        "that falls in those first seconds; the chattering over every evaluation of the law (I15) is beside it.\n\n";
  for (const json& v : study["variants"])
    md << "- `" << v["id"].get<std::string>() << "`: " << v["description"].get<std::string>() << " (`--set "
       << [&] {
            std::string s;
            for (const json& a : v["overrides"]) s += (s.empty() ? "" : " --set ") + a.get<std::string>();
            return s;
          }()
       << "`; tuning in `" << v["tuning_dir"].get<std::string>() << "`)\n";
  md << "\n| scheduler | θ | ITAE sum | chattering, stages (N) | chattering, t_n (N) | t_n share in first 2 s | "
        "s_y flips/s (first 2 s) | mean abs Δλ_y | max abs Δλ_y | λ_y reversals | max abs Δk_y |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.size(); ++r)
    md << "| " << t.cell(r, "variant") << " | " << (t.cell(r, "theta") == "retuned" ? "re-tuned" : "FSMC-PSO")
       << " | " << f4(t.number(r, "itae_sum")) << " | " << fmt("%.4g", t.number(r, "chattering_stages_N")) << " | "
       << fmt("%.4g", t.number(r, "chattering_samples_N")) << " | "
       << fmt("%.1f %%", 100.0 * t.number(r, "chattering_first_2s_fraction")) << " | "
       << fmt("%.0f", t.number(r, "s_flips_per_s_first_2s_y")) << " | "
       << fmt("%.3g", t.number(r, "dlambda_mean_first_2s_y")) << " | "
       << fmt("%.3g", t.number(r, "dlambda_max_first_2s_y")) << " | "
       << fmt("%.0f %%", 100.0 * t.number(r, "dlambda_alternation_first_2s_y")) << " | "
       << fmt("%.3g", t.number(r, "dk_max_first_2s_y")) << " |\n";
  md << "\nThe \"FSMC-PSO\" rows roll out the Table 4 set (tuned with the default `lowpass`) under each variant; "
        "the re-tuned rows are each variant's own PSO run. `difference`, the paper's reading and auvtune's earlier "
        "default, is the one whose λ_y jumps and reverses from step to step; docs/model.md says why "
        "`lowpass` was chosen as the default. All channels and columns: `scheduler_study.csv`.\n\n";
  for (const char* f : {"scheduler_gains_zoom", "scheduler_gains"}) md << figure_md(figs, f);
}

// ---- 10. Under a thrust envelope (beyond the paper)

// The thrust-envelope study (experiments/reproduce_run.cpp: thrust_envelope.csv, run.json
// "thrust_envelope"); absent in runs made before it.
bool has_thrust_study(const fs::path& dir, const json& run) {
  return fs::exists(dir / "thrust_envelope.csv") && run.contains("thrust_envelope");
}

std::vector<Figure> render_thrust_figures(const fs::path& dir, const json& run, bool render) {
  std::vector<Figure> figs;
  if (!has_thrust_study(dir, run)) return figs;
  const std::string script =
      "set termoption noenhanced\nset grid ytics lc rgb '#dddddd'\nset key autotitle columnhead\n"
      "set key top left\nset style fill solid 0.85 border rgb '#444444'\nset boxwidth 0.38\nset logscale y\n"
      "set ylabel 'ITAE sum'\nset xtics rotate by -25 font ',9'\nset offsets 0.5, 0.5, 0, 0\n"
      "set title 'ITAE sum of each controller without and with the thrust envelope'\n"
      "plot '../thrust_envelope.csv' using ($0-0.2):(column('itae_sum_unlimited')):xtic(1) with boxes "
      "lc rgb '#9ecae1' title 'unlimited thrust (paper scenario)', "
      "'' using ($0+0.2):(column('itae_sum')) with boxes lc rgb '#d62728' title 'under the thrust envelope'";
  const fs::path png = dir / "figures" / "thrust_envelope.png";
  if (render) render_png(png, script, 1000, 560);
  figs.push_back({"figures/thrust_envelope.png",
                  "ITAE sum of the committed sets and of the re-tuned ones, with unlimited thrust and under the "
                  "thrust envelope (log scale; data: thrust_envelope.csv)"});
  return figs;
}

struct ThrustRow {
  std::string id, label, theta;
  double itae[3], sum, unlimited, peak[3], limit[3], chat_stages, chat_samples;
  bool nonfinite;
};

std::vector<ThrustRow> thrust_rows(const CsvTable& t) {
  std::vector<ThrustRow> rows;
  const char* peaks[3] = {"peak_tau_surge_N", "peak_tau_sway_N", "peak_tau_yaw_Nm"};
  const char* limits[3] = {"tau_max_surge_N", "tau_max_sway_N", "tau_max_yaw_Nm"};
  for (std::size_t r = 0; r < t.size(); ++r) {
    ThrustRow row;
    row.id = t.cell(r, "row");
    row.label = t.cell(r, "label");
    row.theta = t.cell(r, "theta");
    for (int c = 0; c < 3; ++c) {
      row.itae[c] = t.number(r, std::string("ITAE_") + kCh[c]);
      row.peak[c] = t.number(r, peaks[c]);
      row.limit[c] = t.number(r, limits[c]);
    }
    row.sum = t.number(r, "itae_sum");
    row.unlimited = t.number(r, "itae_sum_unlimited");
    row.chat_stages = t.number(r, "chattering_stages_N");
    row.chat_samples = t.number(r, "chattering_samples_N");
    row.nonfinite = t.cell(r, "nonfinite") == "1";
    rows.push_back(row);
  }
  return rows;
}

// A finite ITAE sum, or +inf for a rollout that blew up (it ranks last).
double ranked_sum(const ThrustRow& r) { return r.nonfinite || !std::isfinite(r.sum) ? INFINITY : r.sum; }

// "A (x) < B (y) < …" for the given rows, by their ITAE sum under the envelope.
std::string ordering(std::vector<const ThrustRow*> rows, bool unlimited = false) {
  auto v = [&](const ThrustRow* r) { return unlimited ? r->unlimited : ranked_sum(*r); };
  std::stable_sort(rows.begin(), rows.end(), [&](const ThrustRow* a, const ThrustRow* b) { return v(a) < v(b); });
  std::string s;
  for (const ThrustRow* r : rows)
    s += (s.empty() ? "" : " < ") + r->label + " (" + (std::isfinite(v(r)) ? f4(v(r)) : "not finite") + ")";
  return s;
}

// The verdict on one group (the FSMC row against its three baselines): which baselines the
// FSMC beats in the ITAE sum and in how many channels.
struct GroupVerdict {
  bool fsmc_lowest = true;
  std::vector<std::string> beaten, not_beaten;
  std::string channels;
  std::string margin;  // the ITAE sum gap to the best baseline, in words
};
GroupVerdict group_verdict(const ThrustRow& fsmc, const std::vector<const ThrustRow*>& baselines) {
  GroupVerdict g;
  for (const ThrustRow* b : baselines) {
    const bool wins = ranked_sum(fsmc) < ranked_sum(*b);
    (wins ? g.beaten : g.not_beaten).push_back(b->label);
    if (!wins) g.fsmc_lowest = false;
    int ch = 0;
    for (int c = 0; c < 3; ++c) ch += fsmc.itae[c] < b->itae[c];
    g.channels += (g.channels.empty() ? "" : ", ") + std::to_string(ch) + "/3 vs " + b->label;
  }
  const ThrustRow* best = nullptr;
  for (const ThrustRow* b : baselines)
    if (!best || ranked_sum(*b) < ranked_sum(*best)) best = b;
  if (best && std::isfinite(ranked_sum(*best)) && std::isfinite(ranked_sum(fsmc))) {
    const double pct = 100.0 * (ranked_sum(fsmc) - ranked_sum(*best)) / ranked_sum(*best);
    g.margin = pct < 0 ? fmt("%.2f %% below", -pct) + " the best baseline, " + best->label
                       : fmt("%.2f %% above", pct) + " the best baseline, " + best->label;
  }
  return g;
}

void write_thrust_study(std::ostream& md, const fs::path& dir, const json& run, const std::vector<Figure>& figs) {
  md << "## 10. Under a thrust envelope (beyond the paper)\n\n";
  if (!has_thrust_study(dir, run)) {
    md << "Not part of this run (made before the thrust-envelope study existed).\n\n";
    return;
  }
  const json& info = run["thrust_envelope"];
  const std::vector<ThrustRow> rows = thrust_rows(CsvTable::read(dir / "thrust_envelope.csv"));
  auto find = [&](const std::string& id) -> const ThrustRow& {
    for (const ThrustRow& r : rows)
      if (r.id == id) return r;
    throw std::runtime_error("thrust_envelope.csv: no row " + id);
  };
  std::string sets;
  for (const json& a : info["overrides"]) sets += (sets.empty() ? "" : " --set ") + a.get<std::string>();
  const json& lim = info["tau_max"];
  md << "The paper's results assume unlimited thrust (§4 gives the peaks they need). Here the scenario of every "
        "other section is kept, and the only change is the thrust envelope of the `realistic` suite "
        "(docs/problems.md): |τ| ≤ "
     << fmt("%g", lim[0].get<double>()) << " N surge, " << fmt("%g", lim[1].get<double>()) << " N sway, "
     << fmt("%g", lim[2].get<double>())
     << " N·m yaw, applied by saturation (`--set " << sets
     << "`); horizon, step, reference, initial state, model and the absence of noise are those of the paper "
        "scenario. Two questions: how do the committed parameter sets (Table 3 SMC and our three PSO tunings, as in "
        "§4) fare when the thrust they command is clipped, and which controller wins when each family is re-tuned "
        "under the envelope by the same PSO (settings, budget and seed of §6, in `tuning/<family>-pso-thrust/`)? "
        "Peaks are max |τ| over every evaluation of the law (I16); chattering as in §4.\n\n";

  // The checks and the verdict, from the numbers.
  double worst_ratio = 0;
  std::string worst;
  for (const ThrustRow& r : rows)
    for (int c = 0; c < 3; ++c)
      if (r.limit[c] > 0 && r.peak[c] / r.limit[c] > worst_ratio) {
        worst_ratio = r.peak[c] / r.limit[c];
        worst = r.label + ", " + kChPretty[c];
      }
  const bool within = worst_ratio <= 1.0 + 1e-12;
  const ThrustRow& fc = find("fsmc-pso");
  const std::vector<const ThrustRow*> committed_base = {&find("paper-smc"), &find("smc-pso"), &find("sta-pso")};
  const ThrustRow& fr = find("fsmc-pso-thrust");
  const std::vector<const ThrustRow*> retuned_base = {&find("paper-smc"), &find("smc-pso-thrust"),
                                                      &find("sta-pso-thrust")};
  const GroupVerdict gc = group_verdict(fc, committed_base);
  const GroupVerdict gr = group_verdict(fr, retuned_base);
  std::vector<const ThrustRow*> committed = committed_base, retuned = retuned_base;
  committed.push_back(&fc);
  retuned.push_back(&fr);
  std::string worst_loss;
  double worst_factor = 0;
  for (const ThrustRow* r : committed)
    if (r->unlimited > 0 && ranked_sum(*r) / r->unlimited > worst_factor) {
      worst_factor = ranked_sum(*r) / r->unlimited;
      worst_loss = r->label;
    }

  md << "**Verdict.** Without the envelope the committed sets rank " << ordering(committed, true)
     << ". Under the envelope, unchanged, they rank " << ordering(committed) << ": FSMC-PSO "
     << (gc.fsmc_lowest ? "has the lowest ITAE sum"
                        : "does not have the lowest ITAE sum (it loses to " + join(gc.not_beaten) + ";")
     << (gc.fsmc_lowest ? " (" : " ") << gc.margin << "; lower ITAE per channel: " << gc.channels << "); the envelope costs most to " << worst_loss << " (ITAE sum ×"
     << fmt("%.3g", worst_factor) << "). Re-tuned under the envelope, the ranking is " << ordering(retuned)
     << ": FSMC "
     << (gr.fsmc_lowest ? "has the lowest ITAE sum"
                        : "does not have the lowest ITAE sum (it loses to " + join(gr.not_beaten) + ";")
     << (gr.fsmc_lowest ? " (" : " ") << gr.margin << "; lower ITAE per channel: " << gr.channels << "). "
     << (gc.fsmc_lowest && gr.fsmc_lowest
             ? "The paper's ordering, FSMC-PSO first, holds under a real thrust envelope in both readings."
             : gr.fsmc_lowest ? "The paper's ordering, FSMC-PSO first, holds under the envelope only when every "
                                "family is re-tuned for it."
             : gc.fsmc_lowest ? "The paper's ordering, FSMC-PSO first, holds under the envelope with the committed "
                                "gains, but not once every family is re-tuned for the envelope."
                              : "The paper's ordering, FSMC-PSO first, does not hold under a real thrust envelope.")
     << " Every peak is " << (within ? "within" : "OUTSIDE")
     << " the envelope (largest peak / limit: " << fmt("%.4f", worst_ratio) << ", " << worst << ").\n\n";

  md << "| controller | θ | ITAE x | ITAE y | ITAE ψ | ITAE sum | rank | ITAE sum, unlimited | peak surge (N) | "
        "peak sway (N) | peak yaw (N·m) | chattering, stages (N) | chattering, t_n (N) |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ThrustRow& r : rows) {
    int rank = 1;
    for (const ThrustRow& o : rows) rank += ranked_sum(o) < ranked_sum(r);
    md << "| " << r.label << " | " << (r.theta == "retuned" ? "re-tuned" : "committed") << " | " << f4(r.itae[0])
       << " | " << f4(r.itae[1]) << " | " << f4(r.itae[2]) << " | "
       << (r.nonfinite ? std::string("not finite") : f4(r.sum)) << " | " << rank << " | " << f4(r.unlimited) << " | "
       << fmt("%.4g", r.peak[0]) << " | " << fmt("%.4g", r.peak[1]) << " | " << fmt("%.4g", r.peak[2]) << " | "
       << fmt("%.4g", r.chat_stages) << " | " << fmt("%.4g", r.chat_samples) << " |\n";
  }
  md << "\nThe rank is over all seven rows. Re-simulate a row with `auvtune simulate --controller <family> --params "
        "<params file or tuning/<dir>/summary.json> --set "
     << sets << "`. All columns: `thrust_envelope.csv`.\n\n";
  md << figure_md(figs, "thrust_envelope");
}

// ---- 11. Files

void write_files(std::ostream& md) {
  md << "## 11. Files\n\n";
  md << "- `run.json` — settings, scenario, stage times, machine\n";
  md << "- `params/*.json` — every parameter set (simulate --params)\n";
  md << "- `tuning/{smc,sta,fsmc}-pso/summary.json`, `trace.csv` — the PSO runs (with `-<variant>`: the scheduler study; with `-thrust`: under the thrust envelope) (`--resume` reuses a run whose "
        "summary.json has the same run key; `--force` replaces them)\n";
  md << "- `table4.csv`, `sets.csv`, `improvements.csv`, `horizon_20s.csv`, `step_refinement.csv`, "
        "`integral_surface.csv`, `bounds_check.csv`, `robustness_runs.csv`, `robustness_summary.csv`, "
        "`fig05_pso_convergence.csv`, `scheduler_study.csv`, `thrust_envelope.csv`\n";
  md << "- `traces/*.csv`, `robust_paths/*.csv` — the data of the figures; `figures/*.png` with their gnuplot "
        "scripts `figures/*.gp`\n";
}

void build_markdown(const Data& d, const std::vector<Figure>& figs) {
  const CellWins in_paper_table4 = fsmc_wins_in_paper_table4(d);
  const std::vector<std::string> slips = improvement_slips(d);
  std::ostringstream md;
  write_run_overview(md, d);
  write_verdict(md, d, in_paper_table4);
  write_scenario_choices(md, d);
  write_parameter_sets(md, d);
  write_table4(md, d);
  write_improvements(md, d, slips);
  write_pso_runs(md, d, figs);
  write_time_responses(md, d, figs);
  write_inconsistencies(md, d, figs, in_paper_table4, slips);
  write_scheduler_study(md, d.dir, d.run, figs);
  write_thrust_study(md, d.dir, d.run, figs);
  write_files(md);
  write_file_atomically(d.dir / "reproduction.md", md.str());
}

}  // namespace

void build_reproduction_report(const fs::path& dir, bool render_plots) {
  const Data d = load(dir);
  std::vector<Figure> figs = render_figures(d, render_plots);
  for (Figure& f : render_scheduler_figures(dir, d.run, render_plots)) figs.push_back(std::move(f));
  for (Figure& f : render_thrust_figures(dir, d.run, render_plots)) figs.push_back(std::move(f));
  build_markdown(d, figs);
}

}  // namespace auvtune
