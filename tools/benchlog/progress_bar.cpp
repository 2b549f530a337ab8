#include "progress_bar.hpp"

#include <ostream>

#include "command.hpp"

namespace benchlog::cli {

progress_bar::progress_bar( std::ostream& stream, std::size_t total, std::string unit ) : m_stream( stream ), m_total( total ), m_unit( std::move( unit ) ), m_active( total > 1 && is_terminal( stream ) ) {}

progress_bar::~progress_bar()
{
   clear();
}

void progress_bar::advance( std::size_t done )
{
   if( !m_active ) {
      return;
   }
   const auto now = std::chrono::steady_clock::now();
   if( m_shown && done < m_total && now - m_last < std::chrono::milliseconds( 100 ) ) {
      return;
   }
   m_last = now;
   constexpr std::size_t width = 30;
   const std::size_t filled = m_total == 0 ? width : done * width / m_total;
   std::string bar( filled, '=' );
   if( filled < width ) {
      bar += '>';
      bar.append( width - filled - 1, ' ' );
   }
   m_stream << "\r[" << bar << "] " << done << '/' << m_total << ' ' << m_unit << std::flush;
   m_shown = true;
}

void progress_bar::clear()
{
   if( m_shown ) {
      m_stream << "\r\033[K" << std::flush;
      m_shown = false;
   }
}

}  // namespace benchlog::cli
