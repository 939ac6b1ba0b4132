// Text in any script the installed fonts have. VTK's built-in fonts cover Latin only, so a label with other
// characters (a subject called 张伟, Ελένη, Ольга or "Oma 👵") would lose them; such text is drawn with the
// system font that has the most of its characters: WenQuanYi Zen Hei (Debian's fonts-wqy-zenhei: Latin,
// digits, Greek, Cyrillic and CJK in one face, so mixed labels and the numbers beside them keep every glyph),
// Symbola (fonts-symbola: Latin, Greek, Cyrillic, symbols and emoji, drawn in outline as text is), or DejaVu
// Sans. Latin-only text keeps VTK's own font. One face draws a whole text (VTK has no per-glyph fallback): a
// label with both CJK and emoji keeps the kind it has more of.
#pragma once

#include <string>

class vtkTextProperty;

namespace agewalk {

struct StudyResult;

// The font file used for CJK text, or "" when none is installed.
const std::string& script_font_file();
// The installed font file with the most of text's characters, or "" for ASCII text (or when no font is
// installed).
const std::string& font_file_for(const std::string& text);
// Sets p's font for `text`: VTK's own for ASCII, the script font otherwise (when there is one).
void use_font_for(vtkTextProperty* p, const std::string& text);
// Every subject's label of a study, for a property that draws them all (a legend, an axis of names).
std::string all_labels(const StudyResult& study);

}  // namespace agewalk
