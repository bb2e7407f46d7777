#pragma once
// Internal to io/model: the records of an FBX file, ASCII or binary, as
// assimp 5.2's tokenizers split them (FBXTokenizer.cpp, FBXBinaryTokenizer.cpp),
// for the structure check that must see them before assimp's recursive parser.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace papilio::io::detail {

// One of a record's first properties: a string (quotes removed) or an integer.
struct FbxValue {
  std::string_view text;
  std::optional<std::uint64_t> integer;
};

struct FbxRecord {
  std::size_t depth = 0;               // 0: a top-level record
  std::string_view name;               // "Model", "C", ...
  std::string_view parent;             // the enclosing record's name, "" at the top
  std::array<FbxValue, 3> properties;  // the first three, as far as the record has them
  std::size_t property_count = 0;      // of those three
};

// Calls on_record for each record in file order. InputError "<source>: ..."
// when records nest deeper than kMaxNestingDepth. Stops where assimp's
// tokenizer would fail (a truncated record, a bad offset): assimp refuses the
// file there. Iterative; polls the stop request.
void scan_fbx_records(std::string_view file_bytes, const std::string& source,
                      const std::function<void(const FbxRecord&)>& on_record);

}  // namespace papilio::io::detail
