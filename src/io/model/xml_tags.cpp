#include "io/model/xml_tags.h"

#include <charconv>

#include "base/stop_request.h"

namespace papilio::io::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

void append_utf8(std::string& out, std::uint32_t code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | code >> 6);
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | code >> 12);
    out += static_cast<char>(0x80 | (code >> 6 & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18 & 0x07));
    out += static_cast<char>(0x80 | (code >> 12 & 0x3F));
    out += static_cast<char>(0x80 | (code >> 6 & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// An attribute value as an XML parser hands it on: references decoded.
std::string decoded(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::size_t end = raw[i] == '&' ? raw.find(';', i) : std::string_view::npos;
    if (end == std::string_view::npos) {
      out += raw[i];
      continue;
    }
    const std::string_view entity = raw.substr(i + 1, end - i - 1);
    if (entity == "amp")
      out += '&';
    else if (entity == "lt")
      out += '<';
    else if (entity == "gt")
      out += '>';
    else if (entity == "quot")
      out += '"';
    else if (entity == "apos")
      out += '\'';
    else if (entity.size() > 1 && entity[0] == '#') {
      const bool hex = entity[1] == 'x' || entity[1] == 'X';
      const std::string_view digits = entity.substr(hex ? 2 : 1);
      std::uint32_t code = 0;
      const auto [last, error] =
          std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
      if (error != std::errc() || last != digits.data() + digits.size() || code > 0x10FFFF) {
        out += raw[i];
        continue;
      }
      append_utf8(out, code);
    } else {
      out += raw[i];
      continue;
    }
    i = end;
  }
  return out;
}

}  // namespace

std::string XmlTag::attribute(std::string_view attribute_name) const {
  std::size_t i = 0;
  while (i < attributes.size()) {
    while (i < attributes.size() && (is_space(attributes[i]) || attributes[i] == '/')) ++i;
    const std::size_t name_begin = i;
    while (i < attributes.size() && attributes[i] != '=' && !is_space(attributes[i])) ++i;
    const std::string_view name = attributes.substr(name_begin, i - name_begin);
    while (i < attributes.size() && is_space(attributes[i])) ++i;
    if (i >= attributes.size() || attributes[i] != '=') return {};  // not well-formed
    ++i;
    while (i < attributes.size() && is_space(attributes[i])) ++i;
    if (i >= attributes.size() || (attributes[i] != '"' && attributes[i] != '\'')) return {};
    const char quote = attributes[i++];
    const std::size_t end = attributes.find(quote, i);
    if (end == std::string_view::npos) return {};
    if (name == attribute_name) return decoded(attributes.substr(i, end - i));
    i = end + 1;
  }
  return {};
}

void scan_xml_tags(std::string_view xml, const std::function<void(const XmlTag&)>& on_start,
                   const std::function<void()>& on_end) {
  constexpr std::size_t kPollBytes = std::size_t{1} << 20;
  std::size_t next_poll = kPollBytes;
  std::size_t i = 0;
  // Skips to just past `terminator`; false when the document ends first.
  const auto skip_past = [&](std::string_view terminator) {
    const std::size_t end = xml.find(terminator, i);
    if (end == std::string_view::npos) return false;
    i = end + terminator.size();
    return true;
  };
  while ((i = xml.find('<', i)) != std::string_view::npos) {
    if (i >= next_poll) {
      throw_if_stop_requested();
      next_poll = i + kPollBytes;
    }
    const std::string_view rest = xml.substr(i);
    if (rest.starts_with("<!--")) {
      if (!skip_past("-->")) return;
    } else if (rest.starts_with("<![CDATA[")) {
      if (!skip_past("]]>")) return;
    } else if (rest.starts_with("<?")) {
      if (!skip_past("?>")) return;
    } else if (rest.starts_with("<!")) {  // a declaration: its internal subset may hold '>'
      std::size_t depth = 0;
      for (++i; i < xml.size() && (xml[i] != '>' || depth > 0); ++i) {
        if (xml[i] == '[') ++depth;
        if (xml[i] == ']' && depth > 0) --depth;
      }
      if (i++ >= xml.size()) return;
    } else if (rest.starts_with("</")) {
      if (!skip_past(">")) return;
      on_end();
    } else {
      // A start tag: its end is the first '>' outside a quoted attribute value.
      std::size_t end = i + 1;
      char quote = 0;
      for (; end < xml.size(); ++end) {
        const char c = xml[end];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (end >= xml.size()) return;
      std::size_t name_end = i + 1;
      while (name_end < end && !is_space(xml[name_end]) && xml[name_end] != '/') ++name_end;
      XmlTag tag;
      tag.name = xml.substr(i + 1, name_end - i - 1);
      tag.self_closing = xml[end - 1] == '/';
      tag.attributes = xml.substr(name_end, end - name_end - (tag.self_closing ? 1 : 0));
      on_start(tag);
      i = end + 1;
    }
  }
}

}  // namespace papilio::io::detail
