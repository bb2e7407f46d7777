#include "io/model/fbx_records.h"

#include <vector>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/model/model_limits.h"

namespace papilio::io::detail {
namespace {

constexpr std::size_t kPollRecords = 1 << 16;

[[noreturn]] void throw_too_deep(const std::string& source) {
  throw InputError(source + ": FBX records nested more than " + std::to_string(kMaxNestingDepth) +
                   " levels deep; at most " + std::to_string(kMaxNestingDepth));
}

std::uint64_t little_endian(std::string_view bytes, std::size_t at, std::size_t size) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < size; ++i)
    value |= std::uint64_t(std::uint8_t(bytes[at + i])) << (8 * i);
  return value;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

// Leading decimal digits, as assimp's strtoul10_64 reads an ASCII id.
std::optional<std::uint64_t> ascii_integer(std::string_view text) {
  if (text.empty() || text[0] < '0' || text[0] > '9') return std::nullopt;
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') break;
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (value > (~std::uint64_t{0} - digit) / 10) return std::nullopt;  // assimp refuses overflow
    value = value * 10 + digit;
  }
  return value;
}

// ---- ASCII: ';' comments to the end of the line, "quoted" data, Key:, { }.

class AsciiRecords {
 public:
  AsciiRecords(const std::string& source, const std::function<void(const FbxRecord&)>& on_record)
      : source_(source), on_record_(on_record) {}

  void scan(std::string_view text) {
    text = text.substr(0, text.find('\0'));  // assimp reads the text up to a NUL
    bool comment = false;
    std::size_t quote_begin = 0;
    bool in_quotes = false;
    std::size_t token_begin = std::string_view::npos;
    const auto flush = [&](std::size_t end) {
      if (token_begin != std::string_view::npos) data(text.substr(token_begin, end - token_begin));
      token_begin = std::string_view::npos;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if (c == '\n' || c == '\r' || c == '\f') comment = false;
      if (comment) continue;
      if (in_quotes) {
        if (c == '"') {
          in_quotes = false;
          data(text.substr(quote_begin, i + 1 - quote_begin));
        }
        continue;
      }
      switch (c) {
        case '"':
          if (token_begin != std::string_view::npos) return;  // assimp: unexpected double-quote
          quote_begin = i;
          in_quotes = true;
          continue;
        case ';':
          flush(i);
          comment = true;
          continue;
        case '{':
          flush(i);
          open();
          continue;
        case '}':
          flush(i);
          if (!close()) return;
          continue;
        case ',':
          flush(i);
          continue;
        case ':':
          if (token_begin == std::string_view::npos) return;  // assimp: unexpected colon
          key(text.substr(token_begin, i - token_begin));
          token_begin = std::string_view::npos;
          continue;
        default:
          break;
      }
      if (is_blank(c)) {
        flush(i);  // assimp 5.2 takes "Key :" for data, then fails on the colon
      } else if (token_begin == std::string_view::npos) {
        token_begin = i;
      }
    }
    flush(text.size());
    finish();
  }

 private:
  void key(std::string_view name) {
    finish();
    pending_ = FbxRecord{};
    pending_->name = name;
    pending_->depth = open_.size();
    pending_->parent = open_.empty() ? std::string_view() : open_.back();
  }
  void data(std::string_view token) {
    if (!pending_ || pending_->property_count >= pending_->properties.size()) return;
    FbxValue& value = pending_->properties[pending_->property_count++];
    const bool quoted = token.size() >= 2 && token.front() == '"' && token.back() == '"';
    value.text = quoted ? token.substr(1, token.size() - 2) : token;
    if (!quoted) value.integer = ascii_integer(token);
  }
  void open() {
    const std::string_view name = pending_ ? pending_->name : std::string_view();
    finish();
    if (open_.size() >= kMaxNestingDepth) throw_too_deep(source_);
    open_.push_back(name);
  }
  bool close() {
    finish();
    if (open_.empty()) return false;  // assimp: unexpected closing bracket
    open_.pop_back();
    return true;
  }
  void finish() {
    if (!pending_) return;
    if (++records_ % kPollRecords == 0) throw_if_stop_requested();
    on_record_(*pending_);
    pending_.reset();
  }

  const std::string& source_;
  const std::function<void(const FbxRecord&)>& on_record_;
  std::vector<std::string_view> open_;  // the names of the open scopes
  std::optional<FbxRecord> pending_;    // the record whose properties are being read
  std::size_t records_ = 0;
};

// ---- Binary: records of end offset, property count and length, name,
// properties, then nested records closed by a NUL record (FBXBinaryTokenizer).

class BinaryRecords {
 public:
  BinaryRecords(std::string_view bytes, const std::string& source,
                const std::function<void(const FbxRecord&)>& on_record)
      : bytes_(bytes), source_(source), on_record_(on_record) {}

  void scan() {
    constexpr std::size_t kHeaderBytes = 27;  // magic (18), 5 bytes, version (4)
    if (bytes_.size() < kHeaderBytes) return;
    const std::uint64_t version = little_endian(bytes_, 23, 4);
    word_ = version >= 7500 ? 8 : 4;
    const std::size_t sentinel = 3 * word_ + 1;
    std::size_t cursor = kHeaderBytes;
    struct Open {
      std::uint64_t end_offset, children_end;
      std::string_view name;
    };
    std::vector<Open> open;
    for (std::size_t records = 1;; ++records) {
      if (records % kPollRecords == 0) throw_if_stop_requested();
      const std::uint64_t bound = open.empty() ? bytes_.size() : open.back().children_end;
      if (cursor >= bound) {
        if (open.empty()) return;
        cursor = open.back().end_offset;  // past the NUL record (assimp checks it)
        open.pop_back();
        continue;
      }
      if (cursor + word_ > bound) return;
      const std::uint64_t end_offset = little_endian(bytes_, cursor, word_);
      cursor += word_;
      if (end_offset == 0) {  // the footer at the top; a stray NUL word inside
        if (open.empty()) return;
        continue;
      }
      if (end_offset > bound || end_offset < cursor || cursor + 2 * word_ + 1 > bound) return;
      cursor += word_;  // the property count: the properties are read up to their length
      const std::uint64_t property_bytes = little_endian(bytes_, cursor, word_);
      cursor += word_;
      const std::size_t name_bytes = static_cast<std::uint8_t>(bytes_[cursor++]);
      if (cursor + name_bytes > bound) return;
      FbxRecord record;
      record.depth = open.size();
      record.name = bytes_.substr(cursor, name_bytes);
      record.parent = open.empty() ? std::string_view() : open.back().name;
      cursor += name_bytes;
      if (property_bytes > bound - cursor) return;
      read_properties(bytes_.substr(cursor, property_bytes), record);
      cursor += property_bytes;
      on_record_(record);
      if (cursor < end_offset) {
        if (end_offset - cursor < sentinel) return;
        if (open.size() >= kMaxNestingDepth) throw_too_deep(source_);
        open.push_back({end_offset, end_offset - sentinel, record.name});
      } else if (cursor != end_offset) {
        return;  // assimp: scope length not reached
      }
    }
  }

 private:
  // The first properties: strings ('S', 'R') and longs ('L', how ids are
  // written); the scan stops at anything it cannot step over.
  static void read_properties(std::string_view p, FbxRecord& record) {
    std::size_t at = 0;
    const auto fixed = [](char type) -> std::size_t {
      switch (type) {
        case 'C':
          return 1;
        case 'Y':
          return 2;
        case 'I':
        case 'F':
          return 4;
        case 'L':
        case 'D':
          return 8;
        default:
          return 0;
      }
    };
    while (record.property_count < record.properties.size() && at < p.size()) {
      const char type = p[at++];
      FbxValue& value = record.properties[record.property_count];
      if (const std::size_t size = fixed(type); size > 0) {
        if (size > p.size() - at) return;
        value.text = p.substr(at, size);
        if (type == 'L') value.integer = little_endian(p, at, 8);
        at += size;
      } else if (type == 'S' || type == 'R') {
        if (4 > p.size() - at) return;
        const std::uint64_t length = little_endian(p, at, 4);
        at += 4;
        if (length > p.size() - at) return;
        value.text = p.substr(at, length);
        at += length;
      } else if (type == 'f' || type == 'd' || type == 'l' || type == 'i' || type == 'b') {
        if (12 > p.size() - at) return;
        const std::uint64_t stored = little_endian(p, at + 8, 4);
        at += 12;
        if (stored > p.size() - at) return;
        at += stored;
      } else {
        return;
      }
      ++record.property_count;
    }
  }

  std::string_view bytes_;
  const std::string& source_;
  const std::function<void(const FbxRecord&)>& on_record_;
  std::size_t word_ = 4;
};

}  // namespace

void scan_fbx_records(std::string_view file_bytes, const std::string& source,
                      const std::function<void(const FbxRecord&)>& on_record) {
  // assimp's test for the binary flavour: these 18 bytes, else ASCII.
  if (file_bytes.starts_with("Kaydara FBX Binary"))
    BinaryRecords(file_bytes, source, on_record).scan();
  else
    AsciiRecords(source, on_record).scan(file_bytes);
}

}  // namespace papilio::io::detail
