#pragma once
// Internal: fills glad's GL function table from one context's GetProcAddress.
// glad's pointers are process-global, so the table follows whichever context
// was made current last; each backend calls this from make_current().

#include <string_view>

namespace papilio::render::detail {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

// Loads GL 3.3 core through `loader` unless `owner` is already the loaded one.
// Throws std::runtime_error (naming `backend`) if the entry points are missing.
void load_gl_functions(const void* owner, GlProcLoader loader, std::string_view backend);

// True when the table was last loaded for `owner`.
bool gl_functions_loaded_for(const void* owner);

// Forgets `owner` (called when a context is destroyed) so a later context at
// the same address reloads.
void forget_gl_functions(const void* owner);

}  // namespace papilio::render::detail
