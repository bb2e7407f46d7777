#pragma once
// The scene-key reference, made from the key table (scene_keys.h) so the
// documentation cannot drift from what the parser takes: `papilio keys`
// prints it as text, `papilio keys --markdown` as docs/scene-keys.md.

#include <string>

namespace papilio::io {

// One line a key: its name, then what it accepts.
std::string scene_key_text();

// The same, as Markdown: a table a section, each with a line on what the
// section sets and where it is explained.
std::string scene_key_markdown();

}  // namespace papilio::io
