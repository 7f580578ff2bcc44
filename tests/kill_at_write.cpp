// A preloaded library that kills its process (SIGKILL) at the N-th pwrite,
// before that write happens: KILL_AT_WRITE=N. With KILL_AT_WRITE_COUNT=FILE
// it writes the number of pwrites made into FILE at exit. HDF5 writes
// through pwrite, so every moment between two of its writes can be tried.
#include <dlfcn.h>
#include <sys/types.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>

namespace {

std::atomic<long> writes{0};

long target() {
  static const long n = [] {
    const char* s = std::getenv("KILL_AT_WRITE");
    return s ? std::atol(s) : 0L;
  }();
  return n;
}

using PwriteFn = ssize_t (*)(int, const void*, size_t, off_t);

ssize_t counted(const char* symbol, int fd, const void* buffer, size_t bytes, off_t offset) {
  static const auto real = reinterpret_cast<PwriteFn>(dlsym(RTLD_NEXT, symbol));
  if (++writes == target()) kill(getpid(), SIGKILL);
  return real(fd, buffer, bytes, offset);
}

struct CountAtExit {
  ~CountAtExit() {
    if (const char* path = std::getenv("KILL_AT_WRITE_COUNT"))
      if (FILE* f = std::fopen(path, "w")) {
        std::fprintf(f, "%ld\n", writes.load());
        std::fclose(f);
      }
  }
} count_at_exit;

}  // namespace

extern "C" ssize_t pwrite(int fd, const void* buffer, size_t bytes, off_t offset) {
  return counted("pwrite", fd, buffer, bytes, offset);
}
extern "C" ssize_t pwrite64(int fd, const void* buffer, size_t bytes, off_t offset) {
  return counted("pwrite64", fd, buffer, bytes, offset);
}
