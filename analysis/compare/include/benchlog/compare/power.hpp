// How large a change the data could show: power, the minimum detectable change and
// the runs needed, by plug-in noncentrality. The observed runs (both sides pooled)
// stand for the population; the expected z of a test between that sample and a
// changed copy of it, scaled to the sample sizes, is the test's noncentrality
// delta, and the power of a two-sided test at level alpha is
// Phi(|delta| - z) + Phi(-|delta| - z), z = z(1 - alpha / 2).
#pragma once

#include <cstddef>
#include <vector>

namespace benchlog::compare {

// A run for time to solve: its time (the limit when unsolved), solved or not, and
// its time limit (a slower copy is censored there).
struct timed_run {
   double time = 0;
   bool solved = false;
   double limit = 0;
};

double power_from_noncentrality( double delta, double alpha );

// Noncentrality of the log-rank test for times multiplied by `factor` (> 1 slower),
// with n1 and n2 runs a side.
double logrank_noncentrality( const std::vector< timed_run >& reference, double factor, std::size_t n1, std::size_t n2 );

// Noncentrality of the Mann-Whitney test for values shifted by `shift`.
double rank_noncentrality( const std::vector< double >& reference, double shift, std::size_t n1, std::size_t n2 );

// Noncentrality of the comparison of two success rates p1 -> p2 (normal approximation).
double proportion_noncentrality( double p1, double p2, std::size_t n1, std::size_t n2 );

// The smallest slowdown factor (> 1) the log-rank test detects with `power`; +inf if
// none up to 100 times.
double minimum_detectable_factor( const std::vector< timed_run >& reference, std::size_t n1, std::size_t n2, double alpha, double power );
// The smallest shift relative to |scale| (the baseline median) the rank test detects.
double minimum_detectable_shift( const std::vector< double >& reference, double scale, std::size_t n1, std::size_t n2, double alpha, double power );
// The smallest drop of the success rate p (in points, as a fraction) Fisher's test detects; +inf if none.
double minimum_detectable_drop( double p, std::size_t n1, std::size_t n2, double alpha, double power );

// Runs a side for the given power: time slower by `factor`, values shifted by
// `relative` x |scale|, a success rate from p to p (1 - relative).
std::size_t runs_needed_time( const std::vector< timed_run >& reference, double factor, double alpha, double power );
std::size_t runs_needed_shift( const std::vector< double >& reference, double scale, double relative, double alpha, double power );
std::size_t runs_needed_rate( double p, double relative, double alpha, double power );

}  // namespace benchlog::compare
