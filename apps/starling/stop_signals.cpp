#include "stop_signals.hpp"

#include <signal.h>

namespace starling::cli {

std::atomic<int> stop_signal{0};

namespace {

extern "C" void request_stop(int signal) {
    stop_signal.store(signal);
}

}  // namespace

void catch_stop_signals() {
    static_assert(std::atomic<int>::is_always_lock_free);
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

}  // namespace starling::cli
