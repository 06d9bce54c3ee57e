// SPDX-License-Identifier: MIT
#include "output_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <spdlog/spdlog.h>

#include "bagnold/config/load.hpp"
#include "bagnold/io/checkpoint_file.hpp"

namespace bagnold::app {

namespace fs = std::filesystem;

namespace {

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

// "pid host" of a lock file, "" when unreadable or empty.
std::string holder_of(int fd) {
  char text[512] = {};
  const ssize_t got = ::pread(fd, text, sizeof text - 1, 0);
  if (got <= 0) return "";
  std::string s(text, static_cast<std::size_t>(got));
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Whether "pid host" names a live process of this host (a holder elsewhere cannot be checked).
bool holder_alive(const std::string& holder) {
  long pid = 0;
  char host[256] = {};
  if (std::sscanf(holder.c_str(), "%ld %255s", &pid, host) != 2 || pid <= 0) return false;
  if (host_name() != host) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::string describe_holder(const std::string& holder) {
  long pid = 0;
  char host[256] = {};
  if (std::sscanf(holder.c_str(), "%ld %255s", &pid, host) == 2) return "pid " + std::to_string(pid) + " on " + host;
  return "another process";
}

bool flock_unsupported(int error) { return error == ENOLCK || error == EOPNOTSUPP || error == ENOSYS || error == EINVAL; }

// The first part of `dir` that exists; everything below it is to be created.
fs::path existing_ancestor(const fs::path& dir) {
  fs::path p = fs::absolute(dir);
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec) && p != p.root_path()) p = p.parent_path();
  return p;
}

// Creates the missing folders of `dir` one by one (so that the claim knows which it made).
std::string make_folders(const fs::path& dir, std::vector<std::string>& created) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return dir.string() + " is a file, not a folder";
    return "";
  }
  const fs::path base = existing_ancestor(dir);
  if (!fs::is_directory(base, ec)) return "cannot create the folder " + dir.string() + ": " + base.string() + " is a file";
  std::vector<fs::path> missing;
  for (fs::path p = fs::absolute(dir); p != base && !p.empty(); p = p.parent_path()) missing.push_back(p);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST)
      return "cannot create the folder " + it->string() + " (" + std::strerror(errno) + ")";
    created.push_back(it->string());
  }
  return "";
}

// Takes DIR/.lock; returns the descriptor, or -1 with `problem` set.
int take_lock(const std::string& dir, std::string& problem) {
  const std::string path = dir + "/.lock";
  for (int attempt = 0; attempt < 5; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      problem = dir + ": cannot write in the output folder (" + std::strerror(errno) + ")";
      return -1;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = holder_of(fd);
      if (!flock_unsupported(error) || holder_alive(holder)) {
        ::close(fd);
        problem = dir + " is in use by another run (" + describe_holder(holder) + ", " + path +
                  "); wait for it to end, or choose another --out";
        return -1;
      }
    }
    // A run that ended between our open and our flock has unlinked the file we hold: try again
    // on the file that the path names now.
    struct stat held {}, named {};
    if (::fstat(fd, &held) != 0 || ::stat(path.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
        held.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string before = holder_of(fd);
    if (!before.empty()) spdlog::info("output: taking over the stale lock of {} ({})", describe_holder(before), path);
    const std::string me = std::to_string(::getpid()) + " " + host_name() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
      problem = dir + ": cannot write in the output folder (" + std::strerror(errno) + ")";
      ::unlink(path.c_str());
      ::close(fd);
      return -1;
    }
    return fd;
  }
  problem = dir + ": the lock " + path + " keeps changing hands; is another run starting there?";
  return -1;
}

// Why a new run may not go into `dir` ("" if it may).
std::string previous_run(const std::string& dir) {
  const std::string checkpoint = dir + "/checkpoint.h5";
  std::error_code ec;
  if (fs::exists(checkpoint, ec)) {
    try {
      const io::CheckpointData data = io::read_checkpoint_attributes(checkpoint);
      const auto finished = data.attributes.find("finished");
      if (finished == data.attributes.end() || finished->second != "1") {
        const auto progress = data.attributes.find("progress");
        const std::string at = progress == data.attributes.end() ? "" : " (" + progress->second + ")";
        return dir + " holds the checkpoint of an unfinished run" + at + ": continue it with --restart " +
               checkpoint + ", or start anew over it with --overwrite";
      }
    } catch (const io::BadCheckpoint& e) {
      return dir + " holds a checkpoint that cannot be read (" + e.what() +
             "): move it away, or start anew over it with --overwrite";
    }
    return dir + " holds the results of a finished run: choose another --out, or replace them with --overwrite";
  }
  if (fs::exists(dir + "/summary.json", ec))
    return dir + " holds the results of another run (summary.json): choose another --out, or replace them with --overwrite";
  return "";
}

}  // namespace

const std::vector<std::string>& run_files() {
  static const std::vector<std::string> files = {"checkpoint.h5", "summary.json", "profiles.h5", "snapshots.h5",
                                                 "snapshots.xmf"};
  return files;
}

OutputClaim::OutputClaim(const std::string& dir, const ClaimOptions& options, const parallel::Communicator& comm)
    : dir_(dir) {
  std::string problem;
  if (comm.rank() == 0) {
    problem = make_folders(dir, created_);
    if (problem.empty()) fd_ = take_lock(dir, problem);
    if (problem.empty() && !options.restart) {
      if (!options.overwrite) problem = previous_run(dir);
      else
        for (const std::string& name : run_files()) std::remove((dir + "/" + name).c_str());
    }
  }
  problem = comm.first_message(problem);
  if (!problem.empty()) {
    release();
    throw config::InputError(problem);
  }
}

OutputClaim::~OutputClaim() { release(); }

void OutputClaim::release() {
  if (fd_ >= 0) {
    ::unlink((dir_ + "/.lock").c_str());  // while still held: a run that opened it sees it go
    ::close(fd_);
    fd_ = -1;
  }
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) ::rmdir(it->c_str());  // fails unless empty
  created_.clear();
}

}  // namespace bagnold::app
