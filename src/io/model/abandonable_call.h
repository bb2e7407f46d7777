#pragma once
// Internal to io/model: work that cannot be interrupted (a third-party
// import) run where it can be abandoned, so a stop request still ends the
// command within a second (base/stop_request.h).

#include <functional>

namespace papilio::io::detail {

// Runs `work` on a worker thread (with a 64 MiB stack: third-party parsers
// recurse) while this thread polls stop_requested() every 50 ms. Returns when
// `work` returns and rethrows what it throws. On a stop request throws
// Interrupted at once and leaves the worker running, detached: `work` must
// own everything it touches (capture shared_ptrs, copy strings), and it is
// destroyed on the worker when it ends. Should the process exit while an
// abandoned worker still runs, it ends with 128 + the stop signal (130, 143)
// before static destructors run beneath the worker.
void run_abandonable(std::function<void()> work);

// Abandoned workers that have not ended yet (for tests).
int abandoned_workers_running();

}  // namespace papilio::io::detail
