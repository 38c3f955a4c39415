#pragma once
// The printed size of a PLplot text string, for layouts that must know where text ends before
// it is drawn (legend boxes, colour-bar labels, margins). Measured with cairo on the font that
// PLplot's cairo devices use (fontconfig's "sans", DejaVu Sans on Debian), with PLplot's text
// escapes taken into account: "#u" and "#d" (super- and subscript, drawn smaller), "##" (a '#').
// The result may differ from what pango draws by kerning; callers keep a margin.
#include <string_view>

namespace gp::render {

// Advance width in millimetres of `text` at font size `points`. RenderError for an escape
// other than #u, #d, ##.
double text_width_mm(std::string_view text, double points);

// The height of a line of text at `points`: the font size itself, in millimetres.
inline double text_height_mm(double points) { return points * 25.4 / 72.0; }

}  // namespace gp::render
