#pragma once
// Stopping on Ctrl-C or SIGTERM. The CLI's signal handler records the signal;
// long loops (the physics, baking, encoding, writing) poll stop_requested()
// often enough to end any command within a second, and throw Interrupted,
// so every temporary file and staging folder is removed by its owner on the
// way out. Lock-free atomics: safe to set from a signal handler.

#include <atomic>
#include <exception>

namespace papilio {

class Interrupted : public std::exception {
 public:
  const char* what() const noexcept override { return "interrupted"; }
};

namespace detail {
inline std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);
}  // namespace detail

// From a signal handler (or a test): ask every loop to stop.
inline void request_stop(int signal_number) noexcept { detail::g_stop_signal.store(signal_number); }

// The signal that asked to stop, 0 when none has.
inline int stop_signal() noexcept { return detail::g_stop_signal.load(std::memory_order_relaxed); }
inline bool stop_requested() noexcept { return stop_signal() != 0; }

inline void throw_if_stop_requested() {
  if (stop_requested()) throw Interrupted();
}

}  // namespace papilio
