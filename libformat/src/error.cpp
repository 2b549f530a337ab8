#include "benchlog/error.hpp"

namespace benchlog {

error::error( kind k, const std::string& message ) : std::runtime_error( message ), m_kind( k ) {}

// Out of line: one home for the type's vtable and type information, so that a
// catch in another shared object (the Python module) matches it.
error::~error() = default;

}  // namespace benchlog
