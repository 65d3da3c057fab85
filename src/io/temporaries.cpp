#include "io/temporaries.h"

#include <unistd.h>

#include <atomic>
#include <climits>
#include <csignal>
#include <cstring>

namespace noisegen::io {
namespace {

// A handful of outputs per command; a fixed table needs no allocation in the
// handler.
constexpr int kSlots = 64;

struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being written, 2 holds a path
  char path[PATH_MAX + 1] = {};
};

Slot slots[kSlots];

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

void removeAll() {
  for (Slot& slot : slots) {
    if (slot.state.load(std::memory_order_acquire) == 2) ::unlink(slot.path);
  }
}

extern "C" void removeAndReraise(int signal) {
  removeAll();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

int registerTemporary(const char* path) {
  if (std::strlen(path) > PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (slots[i].state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
      std::strcpy(slots[i].path, path);
      slots[i].state.store(2, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

void releaseTemporary(int slot) {
  if (slot >= 0 && slot < kSlots) slots[slot].state.store(0, std::memory_order_release);
}

void removeTemporariesNow() { removeAll(); }

void removeTemporariesOnSignals() {
  for (int signal : kSignals) {
    struct sigaction action {};
    action.sa_handler = removeAndReraise;
    sigemptyset(&action.sa_mask);
    for (int other : kSignals) sigaddset(&action.sa_mask, other);
    ::sigaction(signal, &action, nullptr);
  }
}

}  // namespace noisegen::io
