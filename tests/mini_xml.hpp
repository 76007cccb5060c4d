// A small strict XML 1.0 reader for the tests (the project has no XML library): well-formedness
// as the spec states it for what shadestep writes, and a tree to check a file's structure.
//   Result: the root element, or the first error with its byte offset.
// Checked: one root element; names; every start tag closed by its own end tag; attributes quoted
// and unique, with no '<' in a value; '&' only as &amp; &lt; &gt; &quot; &apos; &#N; &#xH;;
// no "]]>" in text; CDATA sections, comments (no "--" inside) and processing instructions;
// an XML declaration only at the very start; a DOCTYPE without an internal subset (the handouts'
// `<!DOCTYPE html>`), before the root. Not checked: UTF-8 validity, namespaces.
#pragma once

#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mini_xml {

struct Element {
    std::string name;
    std::vector<std::pair<std::string, std::string>> attributes;  // decoded values, in order
    std::vector<Element> children;
    std::string text;   // the element's own character data (entities and CDATA decoded), concatenated
    std::string inner;  // all character data inside it, its children's too, in document order (what a browser shows)

    const std::string* attribute(const std::string& n) const {
        for (const auto& [k, v] : attributes)
            if (k == n) return &v;
        return nullptr;
    }
    std::vector<const Element*> all(const std::string& n) const {
        std::vector<const Element*> out;
        for (const Element& c : children)
            if (c.name == n) out.push_back(&c);
        return out;
    }
    const Element* first(const std::string& n) const {
        for (const Element& c : children)
            if (c.name == n) return &c;
        return nullptr;
    }
    // Every element below (and including) this one, depth first.
    void each(const auto& f) const {
        f(*this);
        for (const Element& c : children) c.each(f);
    }
};

struct Parsed {
    std::optional<Element> root;
    std::string error;  // "" when root is set
};

class Reader {
public:
    explicit Reader(const std::string& s) : s_(s) {}

    Parsed parse() {
        Parsed out;
        if (s_.compare(0, 5, "<?xml") == 0 && !pi()) return fail();
        misc(true);
        if (!error_.empty()) return fail();
        Element root;
        if (i_ >= s_.size() || s_[i_] != '<' || !element(root)) {
            if (error_.empty()) error_ = "no root element";
            return fail();
        }
        misc(false);
        if (!error_.empty()) return fail();
        if (i_ != s_.size()) {
            error_ = "content after the root element";
            return fail();
        }
        out.root = std::move(root);
        return out;
    }

private:
    Parsed fail() {
        Parsed p;
        p.error = error_ + " at byte " + std::to_string(i_);
        return p;
    }
    bool err(const std::string& what) {
        if (error_.empty()) error_ = what;
        return false;
    }
    bool starts(const char* t) const { return s_.compare(i_, std::char_traits<char>::length(t), t) == 0; }
    void spaces() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }
    static bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' || (c & 0x80); }
    static bool name_char(char c) { return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.'; }
    bool name(std::string& out) {
        if (i_ >= s_.size() || !name_start(s_[i_])) return err("expected a name");
        const std::size_t b = i_;
        while (i_ < s_.size() && name_char(s_[i_])) ++i_;
        out = s_.substr(b, i_ - b);
        return true;
    }
    // Comments, PIs, whitespace (and, before the root, one DOCTYPE) outside the root element.
    void misc(bool before_root) {
        bool doctype = false;
        for (;;) {
            spaces();
            if (starts("<!--")) {
                if (!comment()) return;
            } else if (starts("<?")) {
                if (!pi()) return;
            } else if (before_root && !doctype && starts("<!DOCTYPE")) {
                const std::size_t end = s_.find('>', i_);
                if (end == std::string::npos || s_.substr(i_, end - i_).find('[') != std::string::npos) {
                    err("a DOCTYPE with an internal subset or unclosed");
                    return;
                }
                i_ = end + 1;
                doctype = true;
            } else {
                return;
            }
        }
    }
    bool comment() {
        const std::size_t end = s_.find("-->", i_ + 4);
        if (end == std::string::npos) return err("an unclosed comment");
        if (s_.substr(i_ + 4, end - i_ - 4).find("--") != std::string::npos || s_[end - 1] == '-') return err("'--' inside a comment");
        i_ = end + 3;
        return true;
    }
    bool pi() {
        const std::size_t end = s_.find("?>", i_ + 2);
        if (end == std::string::npos) return err("an unclosed processing instruction");
        if (i_ != 0 && s_.compare(i_, 5, "<?xml") == 0 && (end - i_ == 5 || s_[i_ + 5] == ' ')) return err("an XML declaration not at the start");
        i_ = end + 2;
        return true;
    }
    bool entity(std::string& out) {
        const std::size_t end = s_.find(';', i_);
        if (end == std::string::npos || end - i_ > 12) return err("a bare '&'");
        const std::string e = s_.substr(i_ + 1, end - i_ - 1);
        if (e == "amp") out += '&';
        else if (e == "lt") out += '<';
        else if (e == "gt") out += '>';
        else if (e == "quot") out += '"';
        else if (e == "apos") out += '\'';
        else if (e.size() > 1 && e[0] == '#') {
            const bool hex = e[1] == 'x';
            const std::string digits = e.substr(hex ? 2 : 1);
            if (digits.empty()) return err("an empty character reference");
            std::uint32_t cp = 0;
            for (char c : digits) {
                if (!(hex ? std::isxdigit(static_cast<unsigned char>(c)) : std::isdigit(static_cast<unsigned char>(c))))
                    return err("a bad character reference &" + e + ";");
                cp = cp * (hex ? 16 : 10) + std::uint32_t(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (std::tolower(c) - 'a' + 10));
                if (cp > 0x10FFFF) return err("a character reference out of range");
            }
            if (cp < 0x20 && cp != 9 && cp != 10 && cp != 13) return err("a character reference to a control character");
            // UTF-8
            if (cp < 0x80) out += char(cp);
            else if (cp < 0x800) out += char(0xC0 | cp >> 6), out += char(0x80 | (cp & 63));
            else if (cp < 0x10000) out += char(0xE0 | cp >> 12), out += char(0x80 | (cp >> 6 & 63)), out += char(0x80 | (cp & 63));
            else out += char(0xF0 | cp >> 18), out += char(0x80 | (cp >> 12 & 63)), out += char(0x80 | (cp >> 6 & 63)), out += char(0x80 | (cp & 63));
        } else {
            return err("an unknown entity &" + e + ";");
        }
        i_ = end + 1;
        return true;
    }
    bool element(Element& el) {
        ++i_;  // '<'
        if (!name(el.name)) return false;
        // Attributes.
        for (;;) {
            const std::size_t before = i_;
            spaces();
            if (i_ >= s_.size()) return err("an unclosed start tag <" + el.name);
            if (starts("/>")) {
                i_ += 2;
                return true;
            }
            if (s_[i_] == '>') {
                ++i_;
                break;
            }
            if (i_ == before) return err("no space before an attribute of <" + el.name + ">");
            std::string key, value;
            if (!name(key)) return false;
            spaces();
            if (i_ >= s_.size() || s_[i_] != '=') return err("an attribute without '=' in <" + el.name + ">");
            ++i_;
            spaces();
            if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) return err("an unquoted attribute value in <" + el.name + ">");
            const char q = s_[i_++];
            while (i_ < s_.size() && s_[i_] != q) {
                if (s_[i_] == '<') return err("'<' in an attribute value of <" + el.name + ">");
                if (s_[i_] == '&') {
                    if (!entity(value)) return false;
                } else {
                    value += s_[i_++];
                }
            }
            if (i_ >= s_.size()) return err("an unclosed attribute value");
            ++i_;
            if (el.attribute(key)) return err("a duplicate attribute " + key + " in <" + el.name + ">");
            el.attributes.emplace_back(key, value);
        }
        // Content.
        for (;;) {
            if (i_ >= s_.size()) return err("<" + el.name + "> is not closed");
            if (starts("</")) {
                i_ += 2;
                std::string end;
                if (!name(end)) return false;
                spaces();
                if (end != el.name) return err("</" + end + "> closes <" + el.name + ">");
                if (i_ >= s_.size() || s_[i_] != '>') return err("an unclosed end tag");
                ++i_;
                return true;
            }
            if (starts("<!--")) {
                if (!comment()) return false;
            } else if (starts("<![CDATA[")) {
                const std::size_t end = s_.find("]]>", i_ + 9);
                if (end == std::string::npos) return err("an unclosed CDATA section");
                el.text += s_.substr(i_ + 9, end - i_ - 9);
                el.inner += s_.substr(i_ + 9, end - i_ - 9);
                i_ = end + 3;
            } else if (starts("<?")) {
                if (!pi()) return false;
            } else if (s_[i_] == '<') {
                Element child;
                if (!element(child)) return false;
                el.inner += child.inner;
                el.children.push_back(std::move(child));
            } else if (s_[i_] == '&') {
                std::string c;
                if (!entity(c)) return false;
                el.text += c;
                el.inner += c;
            } else {
                if (starts("]]>")) return err("']]>' in character data");
                el.text += s_[i_];
                el.inner += s_[i_++];
            }
        }
    }

    const std::string& s_;
    std::size_t i_ = 0;
    std::string error_;
};

inline Parsed parse(const std::string& text) { return Reader(text).parse(); }

// What a browser shows of an HTML fragment as text (tags dropped, entities decoded), or nullopt
// when the fragment is not well-formed XML.
inline std::optional<std::string> inner_text(const std::string& fragment) {
    const Parsed p = parse("<r>" + fragment + "</r>");
    if (!p.root) return std::nullopt;
    return p.root->inner;
}

}  // namespace mini_xml
