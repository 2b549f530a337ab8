// Success rates: Wilson's interval, Newcombe's interval of a difference, Fisher's exact test.
#pragma once

#include <cstdint>

namespace benchlog::compare {

struct interval {
   double low = 0;
   double high = 0;
};

// Wilson score interval of x successes out of n (Wilson 1927); [0, 1] when n = 0.
interval wilson_interval( std::uint64_t x, std::uint64_t n, double confidence = 0.95 );

// p2 - p1 with Newcombe's hybrid score interval (Newcombe 1998, method 10), built
// from the two Wilson intervals. Side 1 is the baseline, side 2 the candidate.
struct proportion_difference {
   double difference = 0;
   interval ci;
};
proportion_difference newcombe_difference( std::uint64_t x1, std::uint64_t n1, std::uint64_t x2, std::uint64_t n2, double confidence = 0.95 );

// Two-sided p-value of Fisher's exact test of the 2x2 table [[a, b], [c, d]]:
// the sum of the hypergeometric probabilities of every table with the same margins
// that is at most as likely as the observed one (with scipy's relative tolerance 1e-7).
double fisher_exact( std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d );

}  // namespace benchlog::compare
