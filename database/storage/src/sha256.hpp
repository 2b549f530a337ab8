// SHA-256 (FIPS 180-4), incremental, with the x86 SHA extensions when the CPU has them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace benchlog::storage::detail {

class sha256 {
public:
   sha256() noexcept;
   void update( const void* data, std::size_t size ) noexcept;
   void update( std::string_view bytes ) noexcept { update( bytes.data(), bytes.size() ); }
   std::array< std::uint8_t, 32 > finish() noexcept;
   std::string finish_hex();

private:
   void blocks( const std::uint8_t* p, std::size_t count ) noexcept;

   std::array< std::uint32_t, 8 > m_state;
   std::array< std::uint8_t, 64 > m_buffer{};
   std::size_t m_buffered = 0;
   std::uint64_t m_length = 0;
};

}  // namespace benchlog::storage::detail
