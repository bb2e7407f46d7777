#include "io/model/abandonable_call.h"

#include <pthread.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>

#include "base/environment_error.h"
#include "base/stop_request.h"

namespace papilio::io::detail {
namespace {

constexpr std::size_t kWorkerStackBytes = std::size_t{64} << 20;
constexpr auto kPollInterval = std::chrono::milliseconds(50);

std::atomic<int> g_abandoned_running{0};

// What the caller and the worker share; each holds it, the last one frees it.
struct Outcome {
  std::mutex mutex;
  std::condition_variable changed;
  bool done = false;
  bool abandoned = false;
  std::exception_ptr error;
};

struct Task {
  std::function<void()> work;
  std::shared_ptr<Outcome> outcome;
};

// At exit with a worker still inside the abandoned work, static objects
// (the work's library's among them) would be destroyed under it: end first,
// with the status the stop asked for.
extern "C" void end_before_static_destructors() {
  if (g_abandoned_running.load() == 0 || !stop_requested()) return;
  std::fflush(nullptr);
  std::_Exit(128 + stop_signal());
}

extern "C" void* run_task(void* argument) {
  std::unique_ptr<Task> task(static_cast<Task*>(argument));
  std::exception_ptr error;
  try {
    task->work();
  } catch (...) {
    error = std::current_exception();
  }
  task->work = nullptr;  // what the work owns goes here, on this thread, before anyone is told
  const std::lock_guard lock(task->outcome->mutex);
  task->outcome->done = true;
  task->outcome->error = error;
  if (task->outcome->abandoned) g_abandoned_running.fetch_sub(1);
  task->outcome->changed.notify_all();
  return nullptr;
}

void start_worker(std::unique_ptr<Task> task) {
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_attr_setdetachstate(&attributes, PTHREAD_CREATE_DETACHED);
  pthread_attr_setstacksize(&attributes, kWorkerStackBytes);
  pthread_t thread;
  const int error = pthread_create(&thread, &attributes, run_task, task.get());
  pthread_attr_destroy(&attributes);
  if (error != 0)
    throw EnvironmentError(std::string("cannot start a worker thread: ") + std::strerror(error));
  task.release();  // the worker owns it now
}

}  // namespace

void run_abandonable(std::function<void()> work) {
  throw_if_stop_requested();
  auto outcome = std::make_shared<Outcome>();
  start_worker(std::make_unique<Task>(Task{std::move(work), outcome}));
  std::unique_lock lock(outcome->mutex);
  while (!outcome->changed.wait_for(lock, kPollInterval, [&] { return outcome->done; })) {
    if (!stop_requested()) continue;
    outcome->abandoned = true;
    g_abandoned_running.fetch_add(1);
    static std::once_flag registered;
    std::call_once(registered, [] { std::atexit(end_before_static_destructors); });
    throw Interrupted();
  }
  if (outcome->error) std::rethrow_exception(outcome->error);
}

int abandoned_workers_running() { return g_abandoned_running.load(); }

}  // namespace papilio::io::detail
