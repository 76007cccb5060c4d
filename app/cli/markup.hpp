// Text from a lesson file is data from anywhere (a colleague's, a student's): it reaches HTML and
// XML only through these. html_text escapes and keeps the text's line breaks; xml_text escapes for
// an XML element or attribute (Moodle's bank: the HTML of a question is itself XML-escaped text).
// Nothing here trusts its input: `<script>`, `]]>`, `&` and quotes all come out as characters.
#pragma once

#include <string>
#include <string_view>

namespace shadestep::cli {

// & < > " ' as entities: safe in HTML text and in a double- or single-quoted attribute.
std::string html_escape(std::string_view text);
// html_escape, then blank lines as paragraph breaks (</p><p>) and single newlines as <br/>;
// the caller opens and closes the first <p>.
std::string html_text(std::string_view text);
// For XML text and attributes: & < > " ' as entities, and characters XML 1.0 does not allow
// (control characters other than tab, newline, carriage return) dropped.
std::string xml_escape(std::string_view text);
// A file's bytes for Moodle's <file encoding="base64"> (RFC 4648, no line breaks).
std::string base64(std::string_view bytes);

}  // namespace shadestep::cli
