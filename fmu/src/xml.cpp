// A small XML reader for modelDescription.xml: prolog, comments, processing instructions,
// elements with attributes, self-closing tags, text (ignored), CDATA (ignored), and the five
// predefined entities plus numeric character references. No DTDs or namespaces.
#include <cstdint>
#include <string>

#include "footfall/fmu/importer.hpp"

namespace footfall::fmu {

const std::string* XmlElement::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes) {
    if (k == key) return &v;
  }
  return nullptr;
}

const XmlElement* XmlElement::child(std::string_view child_name) const {
  for (const auto& c : children) {
    if (c.name == child_name) return &c;
  }
  return nullptr;
}

namespace {

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  XmlElement document() {
    skip_misc();
    if (!starts("<")) fail("expected the root element");
    XmlElement root = element();
    skip_misc();
    if (pos_ != t_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    int line = 1;
    for (std::size_t i = 0; i < pos_ && i < t_.size(); ++i) line += t_[i] == '\n' ? 1 : 0;
    throw FmuError("XML: " + what + " at line " + std::to_string(line));
  }
  bool starts(std::string_view s) const { return t_.substr(pos_, s.size()) == s; }
  void skip_ws() {
    while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\t' || t_[pos_] == '\n' ||
                                t_[pos_] == '\r'))
      ++pos_;
  }
  void skip_past(std::string_view end) {
    const auto p = t_.find(end, pos_);
    if (p == std::string_view::npos) fail("unterminated construct (missing '" + std::string(end) + "')");
    pos_ = p + end.size();
  }
  // Whitespace, comments, processing instructions, doctype.
  void skip_misc() {
    for (;;) {
      skip_ws();
      if (starts("<?")) skip_past("?>");
      else if (starts("<!--")) skip_past("-->");
      else if (starts("<!DOCTYPE")) skip_past(">");
      else if (pos_ == 0 && starts("\xEF\xBB\xBF")) pos_ += 3;
      else return;
    }
  }
  static bool name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == ':' || static_cast<unsigned char>(c) >= 0x80;
  }
  std::string name() {
    const std::size_t b = pos_;
    while (pos_ < t_.size() && name_char(t_[pos_])) ++pos_;
    if (b == pos_) fail("expected a name");
    return std::string(t_.substr(b, pos_ - b));
  }
  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  std::string decode(std::string_view raw) {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const auto semi = raw.find(';', i);
      if (semi == std::string_view::npos) fail("unterminated entity");
      const std::string_view ent = raw.substr(i + 1, semi - i - 1);
      if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "amp") out += '&';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else if (!ent.empty() && ent[0] == '#') {
        const bool hex = ent.size() > 1 && (ent[1] == 'x' || ent[1] == 'X');
        const std::string digits(ent.substr(hex ? 2 : 1));
        if (digits.empty()) fail("bad character reference");
        std::size_t used = 0;
        const unsigned long cp = std::stoul(digits, &used, hex ? 16 : 10);
        if (used != digits.size() || cp > 0x10FFFF) fail("bad character reference");
        append_utf8(out, static_cast<std::uint32_t>(cp));
      } else {
        fail("unknown entity '&" + std::string(ent) + ";'");
      }
      i = semi;
    }
    return out;
  }
  XmlElement element() {
    if (++depth_ > 64) fail("elements nested too deeply");
    ++pos_;  // '<'
    XmlElement e;
    e.name = name();
    for (;;) {
      skip_ws();
      if (pos_ >= t_.size()) fail("unterminated start tag <" + e.name + ">");
      if (starts("/>")) {
        pos_ += 2;
        --depth_;
        return e;
      }
      if (t_[pos_] == '>') {
        ++pos_;
        break;
      }
      std::string key = name();
      skip_ws();
      if (pos_ >= t_.size() || t_[pos_] != '=') fail("expected '=' after attribute " + key);
      ++pos_;
      skip_ws();
      if (pos_ >= t_.size() || (t_[pos_] != '"' && t_[pos_] != '\'')) fail("expected a quoted value");
      const char q = t_[pos_++];
      const auto end = t_.find(q, pos_);
      if (end == std::string_view::npos) fail("unterminated attribute value");
      std::string value = decode(t_.substr(pos_, end - pos_));
      pos_ = end + 1;
      if (e.attribute(key) != nullptr) fail("duplicate attribute " + key);
      e.attributes.emplace_back(std::move(key), std::move(value));
    }
    // Content.
    for (;;) {
      if (pos_ >= t_.size()) fail("missing </" + e.name + ">");
      if (starts("</")) {
        pos_ += 2;
        const std::string end_name = name();
        if (end_name != e.name) fail("</" + end_name + "> closes <" + e.name + ">");
        skip_ws();
        if (pos_ >= t_.size() || t_[pos_] != '>') fail("expected '>'");
        ++pos_;
        --depth_;
        return e;
      }
      if (starts("<!--")) skip_past("-->");
      else if (starts("<![CDATA[")) skip_past("]]>");
      else if (starts("<?")) skip_past("?>");
      else if (t_[pos_] == '<') e.children.push_back(element());
      else ++pos_;  // text
    }
  }

  std::string_view t_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

XmlElement parse_xml(std::string_view text) { return Parser(text).document(); }

}  // namespace footfall::fmu
