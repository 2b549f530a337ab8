// Rank statistics of two samples x (baseline) and y (candidate): the Mann-Whitney
// U test, the Hodges-Lehmann shift with its interval, Cliff's delta.
#pragma once

#include <cstddef>
#include <vector>

#include "benchlog/compare/proportions.hpp"

namespace benchlog::compare {

enum class rank_method {
   automatic,    // exact when there are no ties and both samples have fewer than 50 values (R's rule)
   exact,        // the permutation distribution of U (no ties assumed)
   asymptotic,   // normal approximation with tie and continuity corrections
};

struct mann_whitney_result {
   double u = 0;       // U of y: #(y > x) + #(y = x) / 2 over all pairs
   double p = 1;       // two-sided
   bool exact = false;
   std::size_t n_x = 0;
   std::size_t n_y = 0;
};
// scipy.stats.mannwhitneyu(y, x, alternative="two-sided", method=...) gives the same U and p.
mann_whitney_result mann_whitney( const std::vector< double >& x, const std::vector< double >& y, rank_method method = rank_method::automatic );

// P(U <= u) under the null for samples of m and n values without ties.
double mann_whitney_cdf( std::size_t m, std::size_t n, double u );

// Hodges-Lehmann estimate of the shift y - x (the median of the m n differences
// y_j - x_i) and its confidence interval from their order statistics at the U
// critical value: exact (R's wilcox.test(y, x, conf.int = TRUE) for m, n < 50 without
// ties) or from the normal approximation (Lehmann 1975). O((m + n) log) memory and
// time: the differences are never stored.
struct shift_estimate {
   double estimate = 0;
   interval ci;
};
shift_estimate hodges_lehmann( std::vector< double > x, std::vector< double > y, double confidence = 0.95, rank_method method = rank_method::automatic );

// The null standard deviation of U for samples of m and n values whose pooled values,
// sorted, are `pooled_sorted` (the tie correction: sum of t^3 - t over tied groups).
double u_sigma_sorted( const std::vector< double >& pooled_sorted, std::size_t m, std::size_t n );

// Cliff's delta = P(y > x) - P(y < x) = 2 U / (m n) - 1.
double cliffs_delta( const mann_whitney_result& r );

// Romano et al. (2006): negligible below 0.147, small below 0.33, medium below 0.474.
const char* cliffs_delta_magnitude( double delta );

// The k-th smallest (1-based) of the differences y_j - x_i of two sorted samples.
double kth_difference( const std::vector< double >& x_sorted, const std::vector< double >& y_sorted, double k );

}  // namespace benchlog::compare
