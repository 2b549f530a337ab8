#include "cell_check.hpp"

namespace benchlog::detail {

cell_check check_cell( std::string_view t, value_kind kind, std::size_t enum_size ) noexcept
{
   if( t.empty() ) {
      return cell_check::ok;
   }
   switch( kind ) {
      case value_kind::boolean:
         if( t.size() == 1 && ( t[ 0 ] == '0' || t[ 0 ] == '1' ) ) {
            return cell_check::ok;
         }
         if( t == "true" || t == "false" ) {
            return cell_check::nonstandard;
         }
         // nan/inf in a BOOLEAN column: the reference stores NULL for the exact words.
         if( t == "nan" || t == "inf" ) {
            return cell_check::ok;
         }
         return cell_check::bad;
      case value_kind::integer:
         if( is_integer_text( t ) ) {
            return cell_check::ok;
         }
         if( t == "nan" || t == "inf" ) {
            return cell_check::ok;
         }
         return cell_check::bad;
      case value_kind::enum_index:
         if( all_digits( t ) ) {
            if( enum_size == 0 || t.size() > 9 ) {
               return t.size() > 9 ? cell_check::bad : cell_check::ok;
            }
            std::size_t v = 0;
            for( char c : t ) {
               v = v * 10 + std::size_t( c - '0' );
            }
            return v < enum_size ? cell_check::ok : cell_check::bad;
         }
         return cell_check::bad;
      case value_kind::real: {
         if( is_real_text( t ) && !( t[ 0 ] == 'n' || t[ 0 ] == 'i' || t[ 0 ] == '-' || t[ 0 ] == '+' || t[ 0 ] == 'N' || t[ 0 ] == 'I' ) ) {
            // A plain decimal; only DBL_MAX needs a second look.
            return t.compare( 0, 5, "1.797" ) == 0 && interpret( t, value_kind::real ).sentinel ? cell_check::sentinel : cell_check::ok;
         }
         const typed_value v = interpret( t, value_kind::real );
         if( v.t == typed_value::tag::invalid ) {
            return cell_check::bad;
         }
         if( v.comma_decimal ) {
            return cell_check::comma;
         }
         if( v.nonstandard ) {
            return cell_check::nonstandard;
         }
         if( v.sentinel ) {
            return cell_check::sentinel;
         }
         return cell_check::ok;
      }
      case value_kind::text:
      case value_kind::unknown:
         break;
   }
   return cell_check::ok;
}

}  // namespace benchlog::detail
