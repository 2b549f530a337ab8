// Descriptive statistics of the report, computed in C++ from the database values.
#pragma once

#include <cstddef>
#include <vector>

namespace benchlog::report::detail {

// Quantile p in [0, 1] of sorted values by linear interpolation between order
// statistics (Hyndman & Fan type 7: R's default, numpy's "linear", ggplot's box
// plots). NaN for an empty vector.
double quantile_sorted( const std::vector< double >& sorted, double p );

// Five-number summary and Tukey whiskers (the most extreme values within 1.5 IQR
// of the box) of the finite values.
struct box_summary {
   std::size_t n = 0;
   double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
   double whisker_low = 0, whisker_high = 0;
   double mean = 0;
};

// Sorts `values` (all finite) in place and summarises them.
box_summary summarise( std::vector< double >& values );

// Mean with a 95% confidence interval from Student's t distribution (n - 1
// degrees of freedom); half_width is NaN when n < 2.
struct mean_interval {
   std::size_t n = 0;
   double mean = 0;
   double half_width = 0;
};

// Running sums for mean_interval, so progress bins need no sample storage.
struct moments {
   std::size_t n = 0;
   double mean = 0;
   double m2 = 0;  // sum of squared deviations (Welford)

   void add( double x );
   [[nodiscard]] mean_interval interval() const;
};

mean_interval mean_with_interval( const std::vector< double >& values );

// Two-sided 97.5% quantile of Student's t distribution with `dof` degrees of freedom.
double t_quantile_975( std::size_t dof );

// Is the value usable in statistics? NaN, ±inf and the DBL_MAX stand-in that
// MoveIt and robowflex write for non-finite values are not.
bool is_usable( double value );

}  // namespace benchlog::report::detail
