// The user's strings (a model's name, notes) as text of each format lfrc writes: one function per
// format, so that no string of the user's ever becomes code, markup or an escape sequence there.
#pragma once
#include <string>

namespace lfrc::realize {

// A MATLAB/Octave character-array literal: 'it''s', with every control character as char(N)
// (['a' char(10) 'b']), since a newline inside '...' would end the string and the line.
std::string matlabString(const std::string& text);
// Text with its control characters written as \n, \t, \r or \xHH: for a MATLAB/Octave % comment
// (which then cannot end before the line does) and for the terminal (no escape sequences).
std::string printable(const std::string& text);
// Text for a Graphviz label: a backslash doubled (Graphviz reads \N, \G, \l ... as escapes) and
// control characters written as \\xHH (they are not allowed in the SVG's XML); Graphviz itself
// escapes < & " in the files it writes.
std::string graphvizLabel(const std::string& text);
// Text that cairo draws: control characters shown as \xHH and bytes that are not UTF-8 as '?'
// (cairo refuses to draw a string that is not UTF-8).
std::string drawableText(const std::string& text);

}  // namespace lfrc::realize
