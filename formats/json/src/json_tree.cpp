// A JSON document as a tree that keeps the text of its numbers (json_tree.hpp).
#include "json_tree.hpp"

#include <nlohmann/json.hpp>

#include "encode.hpp"

namespace benchlog::json::detail {

namespace {

constexpr std::size_t max_depth = 64;   // the schema nests 6 deep

class dom_builder : public nlohmann::json_sax< nlohmann::json > {
public:
   explicit dom_builder( node& root ) : m_root( root ) {}

   bool null() override { return value( node{} ); }
   bool boolean( bool v ) override
   {
      node n;
      n.k = node::kind::boolean;
      n.b = v;
      return value( std::move( n ) );
   }
   bool number_integer( number_integer_t v ) override { return number( std::to_string( v ) ); }
   bool number_unsigned( number_unsigned_t v ) override { return number( std::to_string( v ) ); }
   bool number_float( number_float_t /*v*/, const string_t& s ) override { return number( s ); }
   bool string( string_t& v ) override
   {
      node n;
      n.k = node::kind::string;
      n.text = std::move( v );
      restore_raw_bytes( n.text );
      return value( std::move( n ) );
   }
   bool binary( binary_t& /*v*/ ) override { return false; }
   bool start_object( std::size_t /*elements*/ ) override { return open( node::kind::object ); }
   bool key( string_t& k ) override
   {
      m_key = std::move( k );
      restore_raw_bytes( m_key );
      return true;
   }
   bool end_object() override { return close(); }
   bool start_array( std::size_t /*elements*/ ) override { return open( node::kind::array ); }
   bool end_array() override { return close(); }
   bool parse_error( std::size_t position, const std::string& /*last_token*/, const nlohmann::detail::exception& ex ) override
   {
      error_byte = position;
      error = ex.what();
      // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..." -> the part after ": "
      if( const auto at = error.find( ": " ); at != std::string::npos && error.compare( 0, 15, "[json.exception" ) == 0 ) {
         error = error.substr( at + 2 );
      }
      return false;
   }

   std::size_t error_byte = 0;
   std::string error;

private:
   bool number( std::string text )
   {
      node n;
      n.k = node::kind::number;
      n.text = std::move( text );
      return value( std::move( n ) );
   }

   node* place( node&& n )
   {
      if( m_stack.empty() ) {
         m_root = std::move( n );
         return &m_root;
      }
      node& parent = *m_stack.back();
      if( parent.k == node::kind::object ) {
         parent.members.emplace_back( std::move( m_key ), std::move( n ) );
         return &parent.members.back().second;
      }
      parent.items.push_back( std::move( n ) );
      return &parent.items.back();
   }

   bool value( node&& n )
   {
      place( std::move( n ) );
      return true;
   }

   bool open( node::kind k )
   {
      if( m_stack.size() >= max_depth ) {
         error = "the document nests deeper than " + std::to_string( max_depth ) + " levels";
         return false;
      }
      node n;
      n.k = k;
      m_stack.push_back( place( std::move( n ) ) );
      return true;
   }

   bool close()
   {
      m_stack.pop_back();
      return true;
   }

   node& m_root;
   std::vector< node* > m_stack;
   std::string m_key;
};

}  // namespace

bool parse_tree( std::string_view text, node& root, std::size_t& error_byte, std::string& error )
{
   dom_builder builder( root );
   const bool parsed = nlohmann::json::sax_parse( text.begin(), text.end(), &builder );
   error_byte = builder.error_byte;
   error = builder.error;
   return parsed;
}

}  // namespace benchlog::json::detail
