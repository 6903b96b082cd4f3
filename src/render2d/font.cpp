#include "font.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_SFNT_NAMES_H
#include FT_TRUETYPE_IDS_H

#include <filesystem>
#include <memory>

namespace apfield {
namespace detail {
namespace {

struct LoadedFont {
  cairo_font_face_t* face = nullptr;
  FontInfo info;
  std::string error;
};

std::string sfnt_name(FT_Face face, FT_UShort name_id) {
  const FT_UInt count = FT_Get_Sfnt_Name_Count(face);
  for (FT_UInt i = 0; i < count; ++i) {
    FT_SfntName name;
    if (FT_Get_Sfnt_Name(face, i, &name) != 0 || name.name_id != name_id) continue;
    if (name.platform_id == TT_PLATFORM_MACINTOSH) {
      return {reinterpret_cast<const char*>(name.string), name.string_len};
    }
  }
  return {};
}

LoadedFont load() {
  LoadedFont font;
  font.info.file = APFIELD_FONT_FILE;
  if (!std::filesystem::exists(font.info.file)) {
    font.error = "the figure font " + font.info.file +
                 " is missing (Debian: apt-get install fonts-dejavu-core)";
    return font;
  }
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  if (FT_Init_FreeType(&library) != 0 ||
      FT_New_Face(library, font.info.file.c_str(), 0, &face) != 0) {
    font.error = "FreeType cannot load the figure font " + font.info.file;
    return font;
  }
  font.info.family = face->family_name != nullptr ? face->family_name : "";
  font.info.version = sfnt_name(face, TT_NAME_ID_VERSION_STRING);
  font.face = cairo_ft_font_face_create_for_ft_face(face, 0);
  if (cairo_font_face_status(font.face) != CAIRO_STATUS_SUCCESS) {
    font.error = "Cairo cannot use the figure font " + font.info.file;
    font.face = nullptr;
  }
  return font;
}

const LoadedFont& loaded_font() {
  static const LoadedFont font = load();
  return font;
}

}  // namespace

Result<cairo_font_face_t*, Error> figure_font_face() {
  const LoadedFont& font = loaded_font();
  if (font.face == nullptr) return Error{ErrorKind::runtime_failure, font.error};
  return font.face;
}

void use_figure_font(cairo_t* cr, cairo_font_face_t* face, double size) {
  cairo_set_font_face(cr, face);
  cairo_set_font_size(cr, size);
  std::unique_ptr<cairo_font_options_t, decltype(&cairo_font_options_destroy)> options(
      cairo_font_options_create(), cairo_font_options_destroy);
  cairo_font_options_set_hint_metrics(options.get(), CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_antialias(options.get(), CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options.get());
}

MeasureText text_measurer(cairo_font_face_t* face) {
  // A private context per measurer: layout may run on several threads at once.
  std::shared_ptr<cairo_surface_t> surface(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1),
                                           cairo_surface_destroy);
  std::shared_ptr<cairo_t> cr(cairo_create(surface.get()), cairo_destroy);
  return [surface, cr, face](const std::string& text, double size) {
    use_figure_font(cr.get(), face, size);
    cairo_text_extents_t extents;
    cairo_text_extents(cr.get(), text.c_str(), &extents);
    cairo_font_extents_t font;
    cairo_font_extents(cr.get(), &font);
    return TextSize{extents.x_advance, font.ascent, font.descent};
  };
}

}  // namespace detail

Result<FontInfo, Error> figure_font() {
  const detail::LoadedFont& font = detail::loaded_font();
  if (font.face == nullptr) return Error{ErrorKind::runtime_failure, font.error};
  return font.info;
}

}  // namespace apfield
