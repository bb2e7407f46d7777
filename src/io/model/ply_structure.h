#pragma once
// Internal to io/model: what a PLY file's header must be before assimp reads
// it. assimp 5.2 spins forever on a header that never says end_header (a
// 38-byte file hangs it, deaf to signals).

#include <string>
#include <string_view>

namespace papilio::io::detail {

// InputError "<source>: ..." unless the file starts with a "ply" line, has an
// end_header line (as assimp reads lines: LF-terminated) within its first
// kMaxPlyHeaderBytes bytes, and its elements declare no more instances than
// bytes follow the header (assimp loops over, and allocates for, the count
// declared: a hang or an out-of-memory otherwise), it declares one vertex
// element and at most one face element (assimp writes a second into the
// first's buffer), and ASCII data has no CR,
// FF or NUL after its last LF (assimp's line reader runs past its buffer).
void check_ply_structure(std::string_view file_bytes, const std::string& source);

}  // namespace papilio::io::detail
