// SVG to PDF and PNG: librsvg draws the same SVG the page shows onto a cairo
// surface (PDF: vector, with the fonts embedded as subsets by cairo).
#include <cairo-pdf.h>
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <mutex>
#include <stdexcept>

#include "views.hpp"

namespace benchlog::serve::detail {

namespace {

// Fontconfig and pango's caches are shared; one conversion at a time.
std::mutex& render_mutex()
{
   static std::mutex m;
   return m;
}

cairo_status_t append( void* closure, const unsigned char* data, unsigned int length )
{
   static_cast< std::string* >( closure )->append( reinterpret_cast< const char* >( data ), length );
   return CAIRO_STATUS_SUCCESS;
}

void draw( cairo_surface_t* surface, const std::string& svg, double width, double height )
{
   GError* error = nullptr;
   RsvgHandle* handle = rsvg_handle_new_from_data( reinterpret_cast< const guint8* >( svg.data() ), svg.size(), &error );
   if( handle == nullptr ) {
      const std::string message = error != nullptr ? error->message : "unknown error";
      g_clear_error( &error );
      throw std::runtime_error( "cannot read the SVG: " + message );
   }
   cairo_t* cr = cairo_create( surface );
   const RsvgRectangle viewport{ 0, 0, width, height };
   const gboolean ok = rsvg_handle_render_document( handle, cr, &viewport, &error );
   cairo_destroy( cr );
   g_object_unref( handle );
   if( !ok ) {
      const std::string message = error != nullptr ? error->message : "unknown error";
      g_clear_error( &error );
      throw std::runtime_error( "cannot draw the SVG: " + message );
   }
}

}  // namespace

std::string svg_to_pdf( const std::string& svg, double width_pt, double height_pt )
{
   std::lock_guard< std::mutex > lock( render_mutex() );
   std::string out;
   cairo_surface_t* surface = cairo_pdf_surface_create_for_stream( &append, &out, width_pt, height_pt );
   cairo_pdf_surface_set_metadata( surface, CAIRO_PDF_METADATA_CREATOR, "benchlog serve" );
   try {
      draw( surface, svg, width_pt, height_pt );
   }
   catch( ... ) {
      cairo_surface_destroy( surface );
      throw;
   }
   cairo_surface_finish( surface );
   const auto status = cairo_surface_status( surface );
   cairo_surface_destroy( surface );
   if( status != CAIRO_STATUS_SUCCESS ) {
      throw std::runtime_error( std::string( "cannot write the PDF: " ) + cairo_status_to_string( status ) );
   }
   return out;
}

std::string svg_to_png( const std::string& svg, double width_px, double height_px )
{
   std::lock_guard< std::mutex > lock( render_mutex() );
   const int w = static_cast< int >( width_px + 0.5 ), h = static_cast< int >( height_px + 0.5 );
   cairo_surface_t* surface = cairo_image_surface_create( CAIRO_FORMAT_ARGB32, w, h );
   cairo_t* cr = cairo_create( surface );
   cairo_set_source_rgb( cr, 1, 1, 1 );
   cairo_paint( cr );
   cairo_destroy( cr );
   std::string out;
   try {
      draw( surface, svg, w, h );
   }
   catch( ... ) {
      cairo_surface_destroy( surface );
      throw;
   }
   const auto status = cairo_surface_write_to_png_stream( surface, &append, &out );
   cairo_surface_destroy( surface );
   if( status != CAIRO_STATUS_SUCCESS ) {
      throw std::runtime_error( std::string( "cannot write the PNG: " ) + cairo_status_to_string( status ) );
   }
   return out;
}

}  // namespace benchlog::serve::detail
