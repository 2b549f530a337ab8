// Adjusted p-values for many tests at once (R's p.adjust).
#pragma once

#include <vector>

namespace benchlog::compare {

enum class correction {
   holm,   // Holm (1979) step-down: family-wise error rate, no assumptions
   bh,     // Benjamini & Hochberg (1995): false discovery rate
   none,
};

std::vector< double > adjust_p_values( const std::vector< double >& p, correction method );

}  // namespace benchlog::compare
