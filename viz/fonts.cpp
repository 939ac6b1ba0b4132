#include "viz/fonts.h"

#include "analysis/study.h"
#include "engine/atomic_file.h"

#include <vtkTextProperty.h>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

namespace agewalk {

const std::string& script_font_file() {
  static const std::string path = [] {
    for (const char* p : {"/usr/share/fonts/truetype/wqy/wqy-zenhei.ttc",
                          "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"})
      if (std::FILE* f = std::fopen(p, "rb")) {
        std::fclose(f);
        return std::string(p);
      }
    return std::string();
  }();
  return path;
}

namespace {

// Code points of UTF-8 text (a malformed byte is skipped).
std::vector<char32_t> code_points(const std::string& text) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + static_cast<std::size_t>(n) > text.size()) {
      ++i;
      continue;
    }
    char32_t cp = n == 1 ? c : n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(n);
  }
  return out;
}

// Characters no font needs a glyph for: spaces, joiners, variation selectors, emoji skin-tone modifiers.
bool invisible(char32_t c) {
  return c <= 0x20 || c == 0x200D || c == 0x200C || (c >= 0xFE00 && c <= 0xFE0F) || (c >= 0x1F3FB && c <= 0x1F3FF);
}

std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(static_cast<unsigned char>(b[at])) << 24) | (std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 16) |
         (std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 8) | std::uint32_t(static_cast<unsigned char>(b[at + 3]));
}
std::uint16_t be16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>((static_cast<unsigned char>(b[at]) << 8) | static_cast<unsigned char>(b[at + 1]));
}

// VTK looks a glyph up in a face's first character map only (vtkFreeTypeTools asks FreeType's cache for
// map 0), which in most fonts covers the Basic Multilingual Plane alone: emoji, beyond it, came out blank.
// For a font whose full-Unicode map (platform 3, encoding 10) is not first, this writes a copy with that
// map's entry moved to the front (the entries of the `cmap` table only change places; the maps and every
// offset stay) into the user's cache folder, and returns its path; else, or when that fails, the font's own.
std::string with_full_unicode_map_first(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string font((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (font.size() < 12 || be32(font, 0) != 0x00010000u) return path;  // TrueType outlines, one font
  const std::size_t tables = be16(font, 4);
  std::size_t cmap = 0;
  for (std::size_t t = 0; t < tables && 12 + 16 * t + 16 <= font.size(); ++t)
    if (font.compare(12 + 16 * t, 4, "cmap") == 0) cmap = be32(font, 12 + 16 * t + 8);
  if (cmap == 0 || cmap + 4 > font.size()) return path;
  const std::size_t maps = be16(font, cmap + 2);
  if (cmap + 4 + 8 * maps > font.size()) return path;
  std::size_t full = maps;
  for (std::size_t m = 0; m < maps; ++m)
    if (be16(font, cmap + 4 + 8 * m) == 3 && be16(font, cmap + 4 + 8 * m + 2) == 10) full = m;
  if (full == 0 || full == maps) return path;
  std::string copy = font;
  const std::size_t records = cmap + 4;
  const std::string entry = font.substr(records + 8 * full, 8);
  copy.replace(records + 8, 8 * full, font, records, 8 * full);  // the entries before it move back one
  copy.replace(records, 8, entry);
  const char* cache = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  std::error_code ec;
  std::filesystem::path dir = cache && *cache ? std::filesystem::path(cache) : home && *home ? std::filesystem::path(home) / ".cache"
                                                                                            : std::filesystem::temp_directory_path(ec);
  dir /= "agewalk";
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path out = dir / (std::filesystem::path(path).stem().string() + "-full-unicode-map-first.ttf");
  // A copy already there is used when it holds exactly these bytes (a font updated since is copied again).
  if (std::filesystem::exists(out, ec) && std::filesystem::file_size(out, ec) == copy.size()) {
    std::ifstream cached(out, std::ios::binary);
    const std::string there((std::istreambuf_iterator<char>(cached)), std::istreambuf_iterator<char>());
    if (there == copy) return out.string();
  }
  try {
    write_file_atomic(out.string(), copy);
  } catch (const WriteError&) {
    return path;  // (its emoji then stay blank in VTK's text, as before)
  }
  return out.string();
}

// The installed candidate faces, loaded once.
struct Faces {
  FT_Library library = nullptr;
  std::vector<std::pair<std::string, FT_Face>> faces;
  std::mutex mutex;
  Faces() {
    if (FT_Init_FreeType(&library) != 0) return;
    for (const char* p : {"/usr/share/fonts/truetype/wqy/wqy-zenhei.ttc",
                          "/usr/share/fonts/truetype/ancient-scripts/Symbola_hint.ttf",
                          "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"}) {
      if (!std::filesystem::exists(p)) continue;
      const std::string file = with_full_unicode_map_first(p);
      FT_Face f = nullptr;
      if (FT_New_Face(library, file.c_str(), 0, &f) != 0) continue;
      // Coverage as VTK will see it: through the face's first character map (the one VTK reads).
      if (f->num_charmaps > 0) FT_Set_Charmap(f, f->charmaps[0]);
      faces.emplace_back(file, f);
    }
  }
  ~Faces() {
    for (auto& f : faces) FT_Done_Face(f.second);
    if (library) FT_Done_FreeType(library);
  }
  Faces(const Faces&) = delete;
  Faces& operator=(const Faces&) = delete;
};

Faces& faces() {
  static Faces f;
  return f;
}

const std::string kNone;

}  // namespace

const std::string& font_file_for(const std::string& text) {
  bool ascii = true;
  for (unsigned char c : text) ascii = ascii && c < 0x80;
  if (ascii) return kNone;
  const std::vector<char32_t> cps = code_points(text);
  Faces& f = faces();
  const std::lock_guard<std::mutex> lock(f.mutex);
  const std::string* best = &kNone;
  std::size_t best_missing = cps.size() + 1;
  for (auto& [path, face] : f.faces) {
    std::size_t missing = 0;
    for (char32_t c : cps)
      if (!invisible(c) && FT_Get_Char_Index(face, c) == 0) ++missing;
    if (missing < best_missing) best = &path, best_missing = missing;
  }
  return *best;
}

void use_font_for(vtkTextProperty* p, const std::string& text) {
  const std::string& file = font_file_for(text);
  if (file.empty()) {
    if (p->GetFontFamily() == VTK_FONT_FILE) p->SetFontFamily(VTK_ARIAL);
    return;
  }
  p->SetFontFamily(VTK_FONT_FILE);
  p->SetFontFile(file.c_str());
}

std::string all_labels(const StudyResult& study) {
  std::string out;
  for (const SubjectResult& s : study.subjects) out += s.subject.subject.label;
  return out;
}

}  // namespace agewalk
