// The normal and chi-square distributions that the tests of benchlog compare need.
#pragma once

namespace benchlog::compare {

// P(Z <= z) and P(Z > z) for a standard normal Z (from std::erfc: full precision in the tails).
double normal_cdf( double z );
double normal_sf( double z );

// The z with P(Z <= z) = p, p in (0, 1) (Acklam's rational approximation refined by
// one Halley step: about 1e-15 relative error).
double normal_quantile( double p );

// Two-sided critical value z(1 - alpha / 2): 1.959964 for alpha = 0.05.
double two_sided_z( double alpha );

// P(X > x) for X chi-square with one degree of freedom.
double chi_square_1_sf( double x );

}  // namespace benchlog::compare
