// Time to solve is right-censored: an unsolved run was stopped at the time limit.
// Kaplan-Meier estimate, its median with the Brookmeyer-Crowley interval, and the
// log-rank test, as R's survival package computes them (survfit, survdiff).
#pragma once

#include <cstddef>
#include <vector>

namespace benchlog::compare {

// One observation: a time, and whether the event (a solution) happened then
// (false: censored, the run was stopped at that time without solving).
struct observation {
   double time = 0;
   bool event = false;
};

// The Kaplan-Meier curve at each distinct observed time (events and censorings),
// with survfit's defaults: std_err is the Greenwood standard error of log S (the
// cumulative hazard), the band is conf.type = "log": S exp(-+ z se), the upper
// end capped at 1, both NaN where S = 0.
struct km_curve {
   std::vector< double > time;
   std::vector< double > at_risk;
   std::vector< double > events;
   std::vector< double > survival;
   std::vector< double > std_err;
   std::vector< double > lower;
   std::vector< double > upper;
   std::size_t n = 0;
};
km_curve kaplan_meier( std::vector< observation > sample, double confidence = 0.95 );

// The median (first time with S <= 0.5, the middle of a flat stretch at exactly 0.5,
// as R's quantile.survfit) and its confidence interval from the band (Brookmeyer &
// Crowley 1982). NaN = not reached (fewer than half of the runs solved, or the
// band never falls to 0.5).
struct median_estimate {
   double median = 0;
   double low = 0;
   double high = 0;
};
median_estimate km_median( const km_curve& curve );

// Restricted mean: the area under S(t) from 0 to `limit`.
double restricted_mean( const km_curve& curve, double limit );

// Log-rank (Mantel-Haenszel) test of two samples, survdiff(rho = 0): chi-square with
// one degree of freedom. observed/expected are the events of sample 2 (candidate).
struct logrank_result {
   double chi_square = 0;
   double p = 1;
   double observed = 0;   // events in sample 2
   double expected = 0;   // expected under equal hazards
   double variance = 0;
   double total_events = 0;
   // (O - E) / sqrt(V): negative = sample 2 solves later than expected (slower).
   [[nodiscard]] double z() const;
};
logrank_result logrank( const std::vector< observation >& sample1, const std::vector< observation >& sample2 );

}  // namespace benchlog::compare
