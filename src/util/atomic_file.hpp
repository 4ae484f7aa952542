// Atomic output: everything is written to "<path>.tmp.<pid>" beside the target and renamed over it only when
// complete, so a crash, a kill or an error never leaves a half-written file under the real name.
#pragma once
#include <string>

namespace granpack {

class AtomicOutput {
 public:
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();  // removes the temporary file unless commit() succeeded
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& path() const { return path_; }
  void commit();  // rename temp -> path; throws Error on failure

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

// Write a whole text file atomically.
void write_text_atomic(const std::string& path, const std::string& contents);

}  // namespace granpack
