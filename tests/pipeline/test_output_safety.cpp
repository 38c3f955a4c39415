// Output safety (pipeline/io): atomic checked writes, refused output paths, bounded reads, stale
// temporaries. Failures are real ones: a file size limit (RLIMIT_FSIZE, in a child process) for
// a write that fails part-way, real symlinks, FIFOs and devices.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/bounded_read.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_path.hpp"
#include "io/stale_temporaries.hpp"
#include "scratch_dir.hpp"

namespace gp {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::scratch_dir("safety", name); }

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

// Runs `body` in a child process whose files may not grow beyond `limit` bytes (writes past it
// fail with EFBIG; SIGXFSZ ignored), and returns the message of the WriteError it threw ("" if
// none, "crash" if it died).
std::string under_size_limit(rlim_t limit, const std::function<void()>& body) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return "no pipe";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipe_fds[0]);
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit r{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &r);
    std::string message;
    try {
      body();
    } catch (const io::WriteError& e) {
      message = e.what();
    } catch (const std::exception& e) {
      message = std::string("other exception: ") + e.what();
    }
    if (::write(pipe_fds[1], message.data(), message.size()) < 0) ::_exit(3);
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  std::string message;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0) message.append(buffer, static_cast<std::size_t>(n));
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? message : "crash";
}

}  // namespace

TEST(AtomicFile, ReplacesTheTargetAndLeavesNoTemporary) {
  const fs::path dir = scratch("replace");
  io::write_file_atomically(dir / "a.txt", "old");
  io::write_file_atomically(dir / "a.txt", "new contents");
  EXPECT_EQ(contents(dir / "a.txt"), "new contents");
  EXPECT_EQ(entries(dir), std::vector<fs::path>{"a.txt"});
  fs::remove_all(dir);
}

TEST(AtomicFile, TemporaryNamesAreUniquePerWriter) {
  const fs::path dir = scratch("names");
  io::AtomicFile a(dir / "x.h5"), b(dir / "x.h5");
  EXPECT_NE(a.temporary(), b.temporary());
  EXPECT_EQ(a.temporary().filename().string().rfind("x.h5.tmp." + std::to_string(::getpid()) + ".", 0), 0u);
  a.write("a");
  b.write("b");
  a.commit();
  b.commit();
  EXPECT_EQ(contents(dir / "x.h5"), "b");
  EXPECT_EQ(entries(dir), std::vector<fs::path>{"x.h5"});
  fs::remove_all(dir);
}

TEST(AtomicFile, AnExceptionWhileWritingRemovesTheTemporaryAndKeepsTheOldFile) {
  const fs::path dir = scratch("unwind");
  io::write_file_atomically(dir / "a.txt", "old");
  try {
    io::AtomicFile f(dir / "a.txt");
    f.write("half");
    throw std::runtime_error("the writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(contents(dir / "a.txt"), "old");
  EXPECT_EQ(entries(dir), std::vector<fs::path>{"a.txt"});
  fs::remove_all(dir);
}

// Writes `name` in a fresh folder with `write`, then again under a file size limit of `limit`
// bytes: the second must fail naming the file and the reason, and leave the first as it was.
void expect_failed_write_keeps_the_old_file(const std::string& name, rlim_t limit,
                                            const std::function<void(const fs::path&)>& write) {
  const fs::path dir = scratch(name);
  write(dir / name);
  const std::string old = contents(dir / name);
  const std::string message = under_size_limit(limit, [&] { write(dir / name); });
  EXPECT_NE(message.find((dir / name).string() + ": cannot write: File too large"), std::string::npos) << message;
  EXPECT_EQ(contents(dir / name), old);
  EXPECT_EQ(entries(dir), std::vector<fs::path>{name});
  fs::remove_all(dir);
}

TEST(AtomicFile, AWriteThatFailsPartWayKeepsTheOldFileAndNamesTheReason) {
  int round = 0;
  expect_failed_write_keeps_the_old_file("a.txt", 1024, [&](const fs::path& p) {
    io::write_file_atomically(p, std::string(round++ == 0 ? 800 : 5000, 'x'));
  });
}

TEST(AtomicFile, AnHdf5FileThatCannotBeWrittenIsACleanErrorNotACrash) {
  const std::vector<double> data(4000, 1.5);
  expect_failed_write_keeps_the_old_file("a.h5", 4096, [&](const fs::path& p) {
    io::write_atomically(p, [&](H5::H5File& f) {
      H5::Group g = f.createGroup("/g");
      io::write_matrix(g, "x", data, 1000, 4);
    });
  });
}

TEST(Hdf5Image, TheSuperblockChecksumIsTheOneHdf5ItselfWrites) {
  // A file HDF5 writes to disk (sec2 driver) in the 1.8 format carries the superblock checksum
  // HDF5 computes; restore_superblock_checksum must reproduce it from the other 44 bytes.
  const fs::path dir = scratch("superblock");
  {
    H5::FileAccPropList access;
    access.setLibverBounds(H5F_LIBVER_V18, H5F_LIBVER_V18);
    H5::H5File file((dir / "disk.h5").string(), H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
    file.createGroup("/g");
  }
  const std::string written = contents(dir / "disk.h5");
  std::string image = written;
  io::restore_superblock_checksum(image);
  EXPECT_EQ(image, written);
  for (int i = 44; i < 48; ++i) image[i] = 0;
  io::restore_superblock_checksum(image);
  EXPECT_EQ(image, written);
  // And an in-memory file comes out readable.
  io::write_atomically(dir / "memory.h5", [](H5::H5File& f) { f.createGroup("/g"); });
  EXPECT_NO_THROW(io::open_for_reading(dir / "memory.h5"));
  fs::remove_all(dir);
}

TEST(OutputPath, RefusesAnOutputThatIsAnInputUnderAnyName) {
  const fs::path dir = scratch("input");
  io::write_file_atomically(dir / "in.h5", "input");
  fs::create_directories(dir / "sub");
  fs::create_symlink(dir / "in.h5", dir / "link.h5");
  fs::create_hard_link(dir / "in.h5", dir / "hard.h5");
  for (const fs::path& out : {dir / "in.h5", dir / "sub" / ".." / "in.h5", dir / "link.h5", dir / "hard.h5"})
    EXPECT_THROW(io::check_output_path(out, {dir / "in.h5"}), io::OutputPathError) << out;
  EXPECT_NO_THROW(io::check_output_path(dir / "out.h5", {dir / "in.h5"}));
  EXPECT_NO_THROW(io::check_output_path(dir / "in.h5", {dir / "other.h5"}));
  fs::remove_all(dir);
}

TEST(OutputPath, NeverReplacesWhatIsNotARegularFile) {
  const fs::path dir = scratch("kinds");
  io::write_file_atomically(dir / "target.txt", "precious");
  fs::create_symlink(dir / "target.txt", dir / "link");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_directories(dir / "dir");
  for (const char* name : {"link", "fifo", "dir"}) {
    EXPECT_THROW(io::check_output_path(dir / name, {}), io::OutputPathError) << name;
    EXPECT_THROW(io::write_file_atomically(dir / name, "x"), io::OutputPathError) << name;
  }
  EXPECT_THROW(io::write_file_atomically("/dev/null", "x"), io::OutputPathError);
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
  EXPECT_EQ(contents(dir / "target.txt"), "precious");
  fs::remove_all(dir);
}

TEST(BoundedRead, ReadsASmallRegularFileOnly) {
  const fs::path dir = scratch("bounded");
  io::write_file_atomically(dir / "w.toml", "name = \"w\"\n");
  EXPECT_EQ(io::read_bounded_file(dir / "w.toml", 100), "name = \"w\"\n");
  EXPECT_THROW(io::read_bounded_file(dir / "w.toml", 5), io::FileError);
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_THROW(io::read_bounded_file(dir / "fifo", 100), io::FileError);  // no writer: would block
  EXPECT_THROW(io::read_bounded_file("/dev/zero", 100), io::FileError);
  EXPECT_THROW(io::read_bounded_file(dir, 100), io::FileError);
  EXPECT_THROW(io::read_bounded_file(dir / "missing", 100), io::FileError);
  try {
    io::read_bounded_file(dir / "w.toml", 5);
  } catch (const io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 5 bytes"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(StaleTemporaries, RemovesThoseOfEndedProcessesOnly) {
  const fs::path dir = scratch("stale");
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string d = std::to_string(dead), live = std::to_string(::getpid());
  const std::vector<std::string> stale = {"a.h5.tmp." + d, "b.h5.tmp." + d + ".3", "c.png.tmp", "d.png.plplot.tmp"};
  const std::vector<std::string> kept = {"e.h5.tmp." + live + ".0", "notes.tmp", "f.h5.tmp.x", "g.h5", "h.tmp.1.2.3"};
  for (const auto& n : stale) io::write_file_atomically(dir / n, "x");
  for (const auto& n : kept) io::write_file_atomically(dir / n, "x");
  EXPECT_EQ(io::remove_stale_temporaries(dir, false), 2u);  // the pid-less ones need unnamed_too
  EXPECT_TRUE(fs::exists(dir / "c.png.tmp"));
  EXPECT_EQ(io::remove_stale_temporaries(dir, true), 2u);
  for (const auto& n : stale) EXPECT_FALSE(fs::exists(dir / n)) << n;
  for (const auto& n : kept) EXPECT_TRUE(fs::exists(dir / n)) << n;
  EXPECT_EQ(io::remove_stale_temporaries(dir / "missing", true), 0u);
  fs::remove_all(dir);
}

}  // namespace gp
