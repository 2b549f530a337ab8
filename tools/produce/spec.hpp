// The `NAME[:KEY=VALUE,...][@LABEL]` syntax shared by --planner and --problem.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace benchlog::produce {

// A mistake on the command line: reported on stderr, exit code 2.
class usage_error : public std::runtime_error
{
public:
   using std::runtime_error::runtime_error;
};

struct setting {
   std::string key;
   std::string value;
};

struct spec {
   std::string name;                 // planner or problem name, e.g. "RRT"
   std::vector< setting > settings;  // in command-line order
   std::string label;                // the text after '@', empty if none
};

// Parses one spec. A value written "a|b|c" is a sweep: the result holds one spec per
// combination of the swept values (the first swept key varies slowest). Throws usage_error.
std::vector< spec > parse_spec( const std::string& text );

// "KEY=VALUE" pairs joined by ',': the part of a planner's name that tells instances apart.
std::string format_settings( const std::vector< setting >& settings );

}  // namespace benchlog::produce
