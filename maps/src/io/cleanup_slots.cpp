#include "cleanup_slots.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <climits>
#include <cstring>

namespace bioloc::io::detail {
namespace {

// A signal handler may run between any two instructions of the main thread, so the slots
// are plain arrays published by an atomic state: a handler only reads a slot whose path
// has been written completely.
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  CleanupKind kind = CleanupKind::kFile;
  std::array<char, PATH_MAX> path{};
};

constexpr int kSlots = 64;
std::array<Slot, kSlots> slots;

// The staging directories hold only the files bioloc wrote into them (flat), so a pass of
// getdents64 and unlinkat empties one before rmdir. No allocation: this runs in a handler.
void removeFlatDirectory(const char* path) noexcept {
  const int dir = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    alignas(8) char buffer[4096];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, dir, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long offset = 0; offset < n;) {
        struct LinuxDirent64 {
          ino64_t d_ino;
          off64_t d_off;
          unsigned short d_reclen;
          unsigned char d_type;
          char d_name[1];
        };
        const auto* entry = reinterpret_cast<const LinuxDirent64*>(buffer + offset);
        const char* name = entry->d_name;
        const bool dot = name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
        if (!dot) ::unlinkat(dir, name, 0);
        offset += entry->d_reclen;
      }
    }
    ::close(dir);
  }
  ::rmdir(path);
}

}  // namespace

int registerCleanup(const std::filesystem::path& path, CleanupKind kind) {
  const std::string text = path.string();
  if (text.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    slots[i].kind = kind;
    std::memcpy(slots[i].path.data(), text.c_str(), text.size() + 1);
    slots[i].state.store(kReady);
    return i;
  }
  return -1;
}

void releaseCleanup(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  slots[slot].state.store(kFree);
}

void removeRegisteredPaths() noexcept {
  for (Slot& slot : slots) {
    if (slot.state.load() != kReady) continue;
    if (slot.kind == CleanupKind::kFile) {
      ::unlink(slot.path.data());
    } else {
      removeFlatDirectory(slot.path.data());
    }
  }
}

}  // namespace bioloc::io::detail
