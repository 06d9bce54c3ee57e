// SPDX-License-Identifier: MIT
#include "stop_request.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <signal.h>

namespace bagnold::app {

namespace {
volatile std::sig_atomic_t g_signal = 0;
constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGUSR1};

void set_action(int signal, void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(signal, &action, nullptr);
}

extern "C" void on_signal(int signal) {
  if (signal == SIGINT && g_signal == SIGINT) {  // the second Ctrl-C
    set_action(SIGINT, SIG_DFL);
    std::raise(SIGINT);
    return;
  }
  g_signal = signal;
}
}  // namespace

void install_stop_signals() {
  for (const int signal : kStopSignals) set_action(signal, on_signal);
}

int stop_signal() { return g_signal; }

std::string signal_name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGUSR1: return "SIGUSR1";
    default: return "signal " + std::to_string(signal);
  }
}

double parse_wall_limit(const std::string& text) {
  int h = 0, m = 0, s = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d:%d:%d%c", &h, &m, &s, &tail) != 3 || h < 0 || m < 0 || m > 59 || s < 0 ||
      s > 59)
    return -1.0;
  return 3600.0 * h + 60.0 * m + s;
}

StopRequest::StopRequest(const std::string& wall_limit) : start_(std::chrono::steady_clock::now()) {
  if (!wall_limit.empty()) limit_s_ = parse_wall_limit(wall_limit);
}

std::string StopRequest::poll(const std::function<bool(bool)>& any) const {
  const int signal = g_signal;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Keep back 5 % of the limit (at most a minute) for the checkpoint and the exit.
  const bool out_of_time = limit_s_ > 0 && elapsed > limit_s_ - std::min(60.0, 0.05 * limit_s_);
  if (!any(signal != 0 || out_of_time)) return "";
  if (signal != 0) return signal_name(signal);
  return out_of_time ? "run.wall_limit" : "a stop request on another rank";
}

}  // namespace bagnold::app
