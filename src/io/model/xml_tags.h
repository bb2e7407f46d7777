#pragma once
// Internal to io/model: the start and end tags of an XML document, in order,
// for the structure checks that must see a document before assimp's reader
// does. Comments, CDATA, processing instructions and declarations are
// skipped; nothing is validated. Iterative, and it never builds a tree.

#include <functional>
#include <string>
#include <string_view>

namespace papilio::io::detail {

struct XmlTag {
  std::string_view name;        // as written, prefix included ("node", "x:node")
  std::string_view attributes;  // the text between the name and '>' or "/>"
  bool self_closing = false;    // <name ... />: no end tag follows

  // The attribute's value with XML's character references decoded (&amp;,
  // &#65;, &#x41;), "" when the tag has no such attribute.
  std::string attribute(std::string_view attribute_name) const;
};

// Calls on_start for each start or empty-element tag and on_end for each end
// tag. Stops at the first construct that does not end (an unclosed comment or
// tag): an XML parser refuses the document there. Polls the stop request.
void scan_xml_tags(std::string_view xml, const std::function<void(const XmlTag&)>& on_start,
                   const std::function<void()>& on_end);

}  // namespace papilio::io::detail
