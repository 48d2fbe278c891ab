#include "bioloc/io/signal_cleanup.hpp"

#include <csignal>

#include "cleanup_slots.hpp"

namespace bioloc::io {
namespace {

extern "C" void removeTempsAndReraise(int signal_number) {
  detail::removeRegisteredPaths();
  // Back to the default action, so the process ends the way the signal says (status
  // 128 + N in a shell), as if bioloc had not caught it.
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void installSignalCleanup() {
  struct sigaction action {};
  action.sa_handler = removeTempsAndReraise;
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, s);
  action.sa_flags = SA_RESETHAND;
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
}

}  // namespace bioloc::io
