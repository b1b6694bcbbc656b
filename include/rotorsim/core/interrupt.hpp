// A process-wide request to stop at the end of the current step (ARCHITECTURE.md layer 0). The CLI's SIGINT
// and SIGTERM handlers set it (a lock-free atomic store is async-signal-safe); RotorMarch reads it after
// every step, so a transient, periodic or trim march ends there and the results so far are written and
// marked `interrupted`. Signals are process-wide, hence one flag per process, not per analysis.
#pragma once
#include <atomic>

namespace rotorsim {

namespace interrupt_detail {
inline std::atomic<int> signal_number{0};
static_assert(std::atomic<int>::is_always_lock_free, "the interrupt flag must be set from a signal handler");
}  // namespace interrupt_detail

/// Ask every running march to stop after its current step; `signal` is the cause (e.g. SIGINT), > 0.
inline void requestInterrupt(int signal) { interrupt_detail::signal_number.store(signal); }
/// The signal of a pending request, or 0.
inline int interruptSignal() { return interrupt_detail::signal_number.load(std::memory_order_relaxed); }
inline bool interruptRequested() { return interruptSignal() != 0; }
/// Forget a request (before a new analysis in the same process, e.g. in tests).
inline void clearInterrupt() { interrupt_detail::signal_number.store(0); }

}  // namespace rotorsim
