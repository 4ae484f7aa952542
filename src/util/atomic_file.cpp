#include "util/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "util/error.hpp"

namespace granpack {
namespace {

// The temporaries alive now, for the signal handler: fixed storage, so the handler touches no allocator.
constexpr int kSlots = 16;
constexpr std::size_t kSlotBytes = 4096;
char g_slot_path[kSlots][kSlotBytes];
std::atomic<bool> g_slot_used[kSlots];
std::mutex g_slot_mutex;

void remove_live_temporaries_and_die(int sig) {
  for (int k = 0; k < kSlots; ++k)
    if (g_slot_used[k].load()) ::unlink(g_slot_path[k]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// Where the signal would end the process (default action), remove the temporaries first; an ignored signal
// (nohup) or a handler someone else installed is left alone. Checked at every new temporary.
void install_handlers() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
    struct sigaction sa {};
    sa.sa_handler = remove_live_temporaries_and_die;
    sigemptyset(&sa.sa_mask);
    sigaction(sig, &sa, nullptr);
  }
}

int register_temporary(const std::string& path) {
  install_handlers();
  if (path.size() >= kSlotBytes) throw UsageError("output path too long: '" + path.substr(0, 200) + "...'");
  std::lock_guard<std::mutex> lock(g_slot_mutex);
  for (int k = 0; k < kSlots; ++k)
    if (!g_slot_used[k].load()) {
      std::memcpy(g_slot_path[k], path.c_str(), path.size() + 1);
      g_slot_used[k].store(true);
      return k;
    }
  throw Error("too many outputs open at once (at most " + std::to_string(kSlots) + ")");
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(g_slot_mutex);
  g_slot_used[slot].store(false);
}

bool is_registered(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_slot_mutex);
  for (int k = 0; k < kSlots; ++k)
    if (g_slot_used[k].load() && path == g_slot_path[k]) return true;
  return false;
}

std::string random_hex() {
  unsigned char bytes[8];
  if (getrandom(bytes, sizeof bytes, 0) != ssize_t(sizeof bytes)) throw Error(std::string("getrandom: ") + std::strerror(errno));
  char out[17];
  for (int k = 0; k < 8; ++k) std::snprintf(out + 2 * k, 3, "%02x", bytes[k]);
  return out;
}

std::string folder_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

const char* kind_of(mode_t m) {
  if (S_ISLNK(m)) return "a symbolic link";
  if (S_ISDIR(m)) return "a folder";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m) || S_ISBLK(m)) return "a device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

// The target may be absent or a regular file; anything else is refused (rename would replace it).
void check_not_special(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      throw UsageError("refusing to write '" + path + "': it exists and is " + kind_of(st.st_mode) +
                       " (only a regular file is replaced)");
  } else if (errno != ENOENT && errno != ENOTDIR) {
    throw UsageError("cannot write '" + path + "': " + std::strerror(errno));
  }
}

}  // namespace

std::string temp_host_tag() {
  char host[256] = "";
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown");
  std::string tag;
  for (const char* c = host; *c && tag.size() < 64; ++c)
    tag += (std::isalnum(static_cast<unsigned char>(*c)) || *c == '-') ? *c : '_';
  return tag.empty() ? "unknown" : tag;
}

void check_output_target(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) throw UsageError("empty output path");
  if (path == "-") throw UsageError("--out -: stdout takes only text (export); give a file name");
  check_not_special(path);
  struct stat out {};
  if (::stat(path.c_str(), &out) == 0)
    for (const auto& in : inputs) {
      struct stat st {};
      if (::stat(in.c_str(), &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino)
        throw UsageError("refusing to write '" + path + "': it is the input '" + in + "'");
    }
  const std::string folder = folder_of(path);
  struct stat d {};
  if (::stat(folder.c_str(), &d) != 0)
    throw UsageError("cannot write '" + path + "': folder '" + folder + "' " +
                     (errno == ENOENT ? std::string("does not exist") : std::strerror(errno)));
  if (!S_ISDIR(d.st_mode)) throw UsageError("cannot write '" + path + "': '" + folder + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw UsageError("cannot write '" + path + "': folder '" + folder + "' is not writable (" +
                     std::strerror(errno) + ")");
}

int remove_stale_temporaries(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string folder = folder_of(path);
  const std::string prefix = fs::path(path).filename().string() + ".tmp." + temp_host_tag() + ".";
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return 0;
  int removed = 0;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const auto dot = rest.find('.');
    if (dot == 0 || dot == std::string::npos || dot + 1 == rest.size()) continue;
    if (rest.find_first_not_of("0123456789") != dot || dot > 9) continue;
    const pid_t pid = pid_t(std::stol(rest.substr(0, dot)));
    // Spelt as AtomicOutput spells its temporaries (the target's path + suffix).
    const std::string parent = fs::path(path).parent_path().string();
    const std::string full = parent.empty() ? name : parent + "/" + name;
    // Ours only if that process is gone; our own pid's leftovers are stale unless we hold them now.
    const bool gone = pid == ::getpid() ? !is_registered(full) : (::kill(pid, 0) != 0 && errno == ESRCH);
    struct stat st {};
    if (gone && ::lstat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::unlink(full.c_str()) == 0) ++removed;
  }
  ::closedir(dir);
  return removed;
}

AtomicOutput::AtomicOutput(std::string path, Mode mode) : path_(std::move(path)) {
  if (path_.empty()) throw UsageError("empty output path");
  check_not_special(path_);
  remove_stale_temporaries(path_);
  const std::string stem = path_ + ".tmp." + temp_host_tag() + "." + std::to_string(::getpid()) + ".";
  for (int attempt = 0; attempt < 8; ++attempt) {
    temp_ = stem + random_hex();
    slot_ = register_temporary(temp_);
    if (mode == Mode::NameOnly) return;
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    const int err = errno;
    unregister_temporary(slot_);
    slot_ = -1;
    if (err != EEXIST)
      throw Error("cannot write '" + path_ + "': cannot create its temporary beside it: " + std::strerror(err));
  }
  temp_.clear();
  throw Error("cannot write '" + path_ + "': no unused temporary name");
}

AtomicOutput::~AtomicOutput() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
  unregister_temporary(slot_);
}

void AtomicOutput::write(const std::string& bytes) {
  if (fd_ < 0) throw Error("cannot write '" + path_ + "': no open temporary");
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error("cannot write '" + path_ + "': " + std::strerror(errno));
    p += n;
    left -= std::size_t(n);
  }
}

void AtomicOutput::commit() {
  if (fd_ >= 0) {
    const int status = ::close(fd_);
    fd_ = -1;
    if (status != 0) throw Error("cannot write '" + path_ + "': " + std::strerror(errno));
  }
  check_not_special(path_);  // again: it may have appeared while we computed
  if (std::rename(temp_.c_str(), path_.c_str()) != 0)
    throw Error("cannot write '" + path_ + "': " + std::strerror(errno));
  committed_ = true;
  unregister_temporary(slot_);
  slot_ = -1;
}

void write_text_atomic(const std::string& path, const std::string& contents) {
  if (path == "-") {
    if (std::fwrite(contents.data(), 1, contents.size(), stdout) != contents.size() || std::fflush(stdout) != 0)
      throw Error("cannot write to stdout");
    return;
  }
  AtomicOutput out(path);
  out.write(contents);
  out.commit();
}

}  // namespace granpack
