// A one-line progress bar on a terminal ("[=====>    ] 123/684 logs"), redrawn
// at most every 100 ms and cleared before other output and at the end. On
// anything but a terminal it prints nothing.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace benchlog::cli {

class progress_bar {
public:
   // Active when `stream` is a terminal and there is more than one item.
   progress_bar( std::ostream& stream, std::size_t total, std::string unit );
   ~progress_bar();
   progress_bar( const progress_bar& ) = delete;
   progress_bar& operator=( const progress_bar& ) = delete;

   void advance( std::size_t done );   // `done` of total are finished
   void clear();                       // before writing something else to the stream

private:
   std::ostream& m_stream;
   std::size_t m_total;
   std::string m_unit;
   bool m_active;
   bool m_shown = false;
   std::chrono::steady_clock::time_point m_last{};
};

}  // namespace benchlog::cli
