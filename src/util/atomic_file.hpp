// Atomic, exclusive output (docs/io-rules.md): everything is written to a temporary beside the target, named
// "<target>.tmp.<host>.<pid>.<random>" and created with O_EXCL|O_NOFOLLOW (no one can plant a link there or
// predict the name), then renamed over the target only when complete; a target that exists and is not a
// regular file is refused. SIGINT/SIGTERM remove live temporaries; a later run for the same target removes
// the ones that earlier processes of this host left when killed outright.
#pragma once
#include <string>
#include <vector>

namespace granpack {

// What every command checks before any work: the target is not one of `inputs` (same file however spelt:
// hard links, symlinks, "./"), exists only as a regular file, and its folder exists and is writable.
// Throws UsageError with the reason.
void check_output_target(const std::string& path, const std::vector<std::string>& inputs = {});

class AtomicOutput {
 public:
  // CreateFile: the temporary is created (fd()); NameOnly: only its unpredictable name is chosen, for a
  // library that creates it itself exclusively (HDF5's H5F_ACC_EXCL).
  enum class Mode { CreateFile, NameOnly };
  explicit AtomicOutput(std::string path, Mode mode = Mode::CreateFile);
  ~AtomicOutput();  // removes the temporary file unless commit() succeeded
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& path() const { return path_; }
  int fd() const { return fd_; }
  void write(const std::string& bytes);  // CreateFile only; throws Error on a failed write
  void commit();  // close, rename temp -> path; throws Error on failure

 private:
  std::string path_, temp_;
  int fd_ = -1;
  int slot_ = -1;  // in the signal handler's table
  bool committed_ = false;
};

// Write a whole text file atomically; path "-" writes to stdout.
void write_text_atomic(const std::string& path, const std::string& contents);

// The temporary-name pieces, exposed for the tests: "<host>" with every byte outside [A-Za-z0-9-] as '_'.
std::string temp_host_tag();
// Removes "<path>.tmp.<host>.<pid>.*" regular files of this host whose process is gone; returns how many.
int remove_stale_temporaries(const std::string& path);

}  // namespace granpack
