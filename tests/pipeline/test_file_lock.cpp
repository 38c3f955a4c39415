// Locks between processes (io/file_lock.hpp) and the stage cache built on them
// (run/stage_cache.hpp): exclusion, release on death, cancellation while waiting, and what a
// damaged or unwritable cache does.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "io/atomic_file.hpp"
#include "io/file_lock.hpp"
#include "run/stage_cache.hpp"
#include "scratch_dir.hpp"

namespace gp {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::scratch_dir("lock", name); }

// A child process that takes the lock, says so through a pipe, and holds it until killed.
pid_t hold_in_child(const fs::path& lock) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const io::FileLock held = io::FileLock::take(lock, nullptr);
    if (::write(fds[1], "x", 1) != 1) ::_exit(1);
    while (true) ::pause();
  }
  ::close(fds[1]);
  char c = 0;
  EXPECT_EQ(::read(fds[0], &c, 1), 1);
  ::close(fds[0]);
  return pid;
}

}  // namespace

TEST(FileLock, ExcludesASecondHolderAndIsRemovedOnRelease) {
  const fs::path dir = scratch("exclude");
  const fs::path path = dir / "entry.lock";
  {
    std::optional<io::FileLock> first = io::FileLock::try_take(path);
    ASSERT_TRUE(first);
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(io::FileLock::try_take(path));  // another open file, even in this process
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(io::FileLock::try_take(path));
  fs::remove_all(dir);
}

TEST(FileLock, AnotherProcessHoldsItUntilItDiesAndWaitingCanBeCancelled) {
  const fs::path dir = scratch("process");
  const fs::path path = dir / "entry.lock";
  const pid_t holder = hold_in_child(path);
  EXPECT_FALSE(io::FileLock::try_take(path));
  CancelFlag cancel{false};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel = true;
  });
  int waits = 0;
  EXPECT_THROW(io::FileLock::take(path, &cancel, [&] { ++waits; }), Cancelled);
  canceller.join();
  EXPECT_EQ(waits, 1);
  std::thread killer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(holder, SIGKILL);  // no chance to release: the kernel does
  });
  const auto t0 = std::chrono::steady_clock::now();
  const io::FileLock taken = io::FileLock::take(path, nullptr);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(150));
  killer.join();
  ::waitpid(holder, nullptr, 0);
  fs::remove_all(dir);
}

TEST(StageCache, ADamagedEntryIsReportedOnceAndNotUsed) {
  const fs::path dir = scratch("damaged");
  std::vector<std::string> warnings;
  StageCache cache(dir, [&](const std::string& w) { warnings.push_back(w); });
  io::write_file_atomically(dir / "entry.h5", "damaged");
  auto reader = [](const fs::path& p) { throw io::FileError(p.string() + ": not an HDF5 file"); };
  EXPECT_FALSE(cache.load(dir / "entry.h5", reader));
  EXPECT_FALSE(cache.load(dir / "entry.h5", reader));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find((dir / "entry.h5").string()), std::string::npos) << warnings[0];
  EXPECT_FALSE(cache.load(dir / "absent.h5", reader));  // absent: silently
  EXPECT_EQ(warnings.size(), 1u);
  bool read = false;
  EXPECT_TRUE(cache.load(dir / "entry.h5", [&](const fs::path&) { read = true; }));
  EXPECT_TRUE(read);
  fs::remove_all(dir);
}

TEST(StageCache, AFailedStoreStopsStoringAfterOneWarning) {
  const fs::path dir = scratch("store");
  std::vector<std::string> warnings;
  StageCache cache(dir, [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_TRUE(cache.writable());
  StageCache::Claim claim = cache.claim(dir / "entry.h5");
  EXPECT_TRUE(claim.lock);
  EXPECT_FALSE(cache.claim(dir / "entry.h5").lock);
  EXPECT_TRUE(cache.claim(dir / "entry.h5").busy);
  int writes = 0;
  for (int i = 0; i < 3; ++i)
    cache.store([&] {
      ++writes;
      throw io::WriteError((dir / "entry.h5").string() + ": cannot write: No space left on device");
    });
  EXPECT_EQ(writes, 1);
  EXPECT_FALSE(cache.writable());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("No space left on device"), std::string::npos) << warnings[0];
  EXPECT_FALSE(cache.claim(dir / "other.h5").lock);  // nothing is stored, nothing is locked
  EXPECT_FALSE(cache.claim(dir / "other.h5").busy);
  fs::remove_all(dir);
}

TEST(StageCache, AFolderThatCannotBeCreatedIsNotWritable) {
  const fs::path dir = scratch("nofolder");
  io::write_file_atomically(dir / "file", "x");
  std::vector<std::string> warnings;
  StageCache cache(dir / "file" / "cache", [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_FALSE(cache.writable());
  EXPECT_EQ(warnings.size(), 1u);
  fs::remove_all(dir);
}

}  // namespace gp
