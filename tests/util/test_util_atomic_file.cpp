// util/atomic_file: temporaries are exclusive and unpredictable, a planted link is never followed, a target
// that is not a regular file is refused, SIGTERM leaves no temporary, stale ones of dead processes are removed.
#include <catch2/catch.hpp>
#include <dirent.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

using namespace granpack;

namespace {

// A fresh folder for one test case (left for inspection; the next run replaces it).
std::string fresh_dir(const std::string& name) {
  const std::string d = "test_util_atomic_" + name;
  REQUIRE(std::system(("rm -rf " + d + " && mkdir " + d).c_str()) == 0);
  return d;
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  DIR* d = opendir(dir.c_str());
  while (const dirent* e = readdir(d))
    if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") out.push_back(e->d_name);
  closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace

TEST_CASE("test_util_atomic_file temporaries are unpredictable and keep the .tmp. prefix", "[util]") {
  const std::string d = fresh_dir("names");
  AtomicOutput a(d + "/out.txt"), b(d + "/out.txt");
  const std::string prefix = d + "/out.txt.tmp." + temp_host_tag() + "." + std::to_string(getpid()) + ".";
  CHECK(a.temp_path().compare(0, prefix.size(), prefix) == 0);
  CHECK(a.temp_path().size() == prefix.size() + 16);  // 64 random bits
  CHECK(a.temp_path() != b.temp_path());                // two outputs of one process never share a name
  CHECK(listing(d).size() == 2);
}

TEST_CASE("test_util_atomic_file a planted link at the target is refused and its file untouched", "[util]") {
  const std::string d = fresh_dir("link");
  { std::ofstream(d + "/victim") << "precious\n"; }
  REQUIRE(symlink("victim", (d + "/out.txt").c_str()) == 0);
  CHECK_THROWS_AS(write_text_atomic(d + "/out.txt", "overwritten\n"), UsageError);
  CHECK(slurp(d + "/victim") == "precious\n");
  CHECK(listing(d) == std::vector<std::string>{"out.txt", "victim"});
  REQUIRE(mkfifo((d + "/fifo").c_str(), 0600) == 0);
  CHECK_THROWS_AS(check_output_target(d + "/fifo"), UsageError);
  CHECK_THROWS_AS(check_output_target(d + "/missing/out.txt"), UsageError);
  CHECK_THROWS_AS(check_output_target("-"), UsageError);
}

TEST_CASE("test_util_atomic_file an output equal to an input is refused however spelt", "[util]") {
  const std::string d = fresh_dir("same");
  { std::ofstream(d + "/in.txt") << "input\n"; }
  REQUIRE(link((d + "/in.txt").c_str(), (d + "/hard.txt").c_str()) == 0);
  CHECK_THROWS_AS(check_output_target(d + "/in.txt", {d + "/in.txt"}), UsageError);
  CHECK_THROWS_AS(check_output_target(d + "/./in.txt", {d + "/in.txt"}), UsageError);
  CHECK_THROWS_AS(check_output_target(d + "/hard.txt", {d + "/in.txt"}), UsageError);
  CHECK_NOTHROW(check_output_target(d + "/other.txt", {d + "/in.txt"}));
  write_text_atomic(d + "/in2.txt", "new\n");  // a regular file is replaced, atomically
  write_text_atomic(d + "/in2.txt", "newer\n");
  CHECK(slurp(d + "/in2.txt") == "newer\n");
  CHECK(listing(d) == std::vector<std::string>{"hard.txt", "in.txt", "in2.txt"});
}

TEST_CASE("test_util_atomic_file SIGTERM during the write removes the temporary", "[util]") {
  const std::string d = fresh_dir("signal");
  int ready[2];
  REQUIRE(pipe(ready) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    signal(SIGTERM, SIG_DFL);  // as in granpack (Catch has its own handler)
    AtomicOutput out(d + "/out.txt");
    out.write("half");
    if (write(ready[1], "x", 1) != 1) _exit(3);
    pause();
    _exit(4);  // not reached: SIGTERM's default action ends the process
  }
  char c;
  REQUIRE(read(ready[0], &c, 1) == 1);
  CHECK(listing(d).size() == 1);  // the temporary exists while the child writes
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);  // the signal still ends the process as it would have
  CHECK(listing(d).empty());
  close(ready[0]);
  close(ready[1]);
}

TEST_CASE("test_util_atomic_file after SIGKILL the next run removes the dead process's temporary only", "[util]") {
  const std::string d = fresh_dir("stale");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    AtomicOutput out(d + "/out.txt");
    out.write("half");
    raise(SIGKILL);
  }
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(listing(d).size() == 1);  // SIGKILL cannot be caught: the litter is there
  // Another host's temporary, and one of a process that is alive (ours, held open), must stay.
  const std::string foreign = "out.txt.tmp.otherhost.1.0123456789abcdef";
  { std::ofstream(d + "/" + foreign) << "not ours\n"; }
  CHECK(remove_stale_temporaries(d + "/out.txt") == 1);
  AtomicOutput live(d + "/out.txt");
  CHECK(remove_stale_temporaries(d + "/out.txt") == 0);
  const auto left = listing(d);
  CHECK(left.size() == 2);
  CHECK(std::count(left.begin(), left.end(), foreign) == 1);
  CHECK(std::count(left.begin(), left.end(), live.temp_path().substr(d.size() + 1)) == 1);
}
