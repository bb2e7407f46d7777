#include "io/model/ply_structure.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "base/input_error.h"
#include "io/file/file_names.h"
#include "io/model/model_limits.h"

namespace papilio::io::detail {
namespace {

// A header line as assimp 5.2 reads one: up to '\n', its content ending at the
// first CR, FF or NUL (the rest of the line is skipped, end_header included).
std::string_view content(std::string_view line) {
  return line.substr(0, line.find_first_of(std::string_view("\r\f\0", 3)));
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) out.push_back(line.substr(begin, i - begin));
  }
  return out;
}

// assimp's strtoul10: leading digits, wrapping at 2^32 as its unsigned int does.
std::uint32_t strtoul10(std::string_view word) {
  std::uint32_t value = 0;
  for (const char c : word) {
    if (c < '0' || c > '9') break;
    value = value * 10 + static_cast<std::uint32_t>(c - '0');
  }
  return value;
}

}  // namespace

void check_ply_structure(std::string_view file_bytes, const std::string& source) {
  const std::string_view header = file_bytes.substr(0, kMaxPlyHeaderBytes);
  if (lowercase_ascii(std::string(header.substr(0, 3))) != "ply")
    throw InputError(source + " is not a PLY: a PLY file starts with the line \"ply\"");
  // assimp takes an element's count from the word after an element name it
  // knows, else from the name itself: both are counted.
  std::uint64_t instances = 0;
  bool ascii = false;
  int vertex_elements = 0, face_elements = 0;
  for (std::size_t begin = 0; begin < header.size();) {
    std::size_t end = header.find('\n', begin);
    if (end == std::string_view::npos) {
      if (header.size() < file_bytes.size()) break;  // a line cut off by the limit does not count
      end = header.size();
    }
    const std::vector<std::string_view> line = words(content(header.substr(begin, end - begin)));
    begin = end + 1;
    if (line.size() == 1 && line[0] == "end_header") {
      // Every instance takes a byte at least: a line of ASCII, a value of binary.
      const std::uint64_t data_bytes = file_bytes.size() - std::min(begin, file_bytes.size());
      if (instances > data_bytes)
        throw InputError(source + ": its PLY header declares " + std::to_string(instances) +
                         " element instances but " + std::to_string(data_bytes) +
                         " bytes follow it; each instance takes at least one byte");
      // assimp skips from a CR, FF or NUL to the next LF without looking for the buffer's end.
      const std::string_view tail = file_bytes.substr(file_bytes.rfind('\n') + 1);
      if (ascii && tail.find_first_of(std::string_view("\r\f\0", 3)) != std::string_view::npos)
        throw InputError(source + ": its ASCII PLY data has a CR, FF or NUL after its last line " +
                         "feed; ASCII PLY lines end with LF");
      return;
    }
    if (line.size() >= 2 && line[0] == "format") ascii = line[1] == "ascii";
    if (!line.empty() && line[0] == "element") {
      for (std::size_t w = 1; w < line.size() && w <= 2; ++w) instances += strtoul10(line[w]);
      // assimp sizes the mesh by the first vertex (face) element and writes every one's
      // instances into it: a second overflows the buffer (assimp issue 5738).
      if (line.size() >= 2) {
        vertex_elements += line[1] == "vertex";
        face_elements += line[1] == "face" || line[1] == "tristrips";
      }
      if (vertex_elements > 1 || face_elements > 1)
        throw InputError(source + ": its PLY header declares a second " +
                         std::string(vertex_elements > 1 ? "vertex" : "face") +
                         " element; a PLY has one vertex element and at most one face element");
    }
  }
  throw InputError(source + ": its PLY header has no end_header line within the first " +
                   std::to_string(kMaxPlyHeaderBytes) +
                   " bytes; a PLY header ends with a line \"end_header\" (LF line ends)");
}

}  // namespace papilio::io::detail
