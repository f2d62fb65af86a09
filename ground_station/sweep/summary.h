// Median and interquartile range over the repetitions of one grid point, with
// right-censored values (a trial that never reached 95 % coverage, a robot
// that never escaped) handled honestly: a censored trial is known only to
// exceed the trial's duration cap, so it is ranked above every observed value
// (as +infinity). The order statistics below the censored ones are exact (all
// trials share one cap: type I censoring), so the median and quartiles are
// exact when they fall among the observed values, and otherwise only a lower
// bound is known and reported as "> cap". Missing values (a rate with no
// collisions to divide by) are not censored: they are left out and counted.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace swarm::sweep {

// A quantile: a value, or censored (known only to be > the cap).
struct Quantile {
  bool censored = false;
  double value = 0.0;  // valid when !censored
};

struct Summary {
  size_t n = 0;         // trials, censored included, missing excluded
  size_t censored = 0;  // of n
  size_t missing = 0;   // values that do not exist (not in n)
  std::optional<Quantile> q1, median, q3;  // nullopt when n == 0
};

// `values`: one per trial; nullopt is censored when `censorable`, else missing.
// Quantiles by linear interpolation between order statistics (R type 7);
// censored when an order statistic used is censored.
Summary Summarize(const std::vector<std::optional<double>>& values, bool censorable);

// "512 [470, 580]" / "> 1800 [1200, > 1800]" / "-" with `digits` decimals;
// `cap_text` is what a censored value reads ("> 1800").
std::string FormatSummary(const Summary& s, int digits, const std::string& cap_text, double scale = 1.0);
std::string FormatQuantile(const std::optional<Quantile>& q, int digits, const std::string& cap_text, double scale = 1.0);

}  // namespace swarm::sweep
