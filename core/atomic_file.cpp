#include "core/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace porter {

namespace fs = std::filesystem;

namespace {

// Unique within the machine: the process id tells processes apart, the counter the files of one process (two
// threads may write the same target).
std::string temporaryName(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

std::string reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw Error("no output file given");
  const fs::path target(path_);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(path_, "", "cannot write: the folder " + folder.string() + " does not exist");
  if (fs::is_directory(target, ec)) throw Error(path_, "", "cannot write: a folder of that name is in the way");
  tmp_ = temporaryName(path_);
  errno = 0;
  out_ = std::make_unique<std::ofstream>(tmp_, std::ios::binary | std::ios::trunc);
  if (!*out_) {
    const std::string why = reason();
    out_.reset();
    fs::remove(tmp_, ec);
    throw Error(path_, "", "cannot write a temporary file in " + folder.string() + why);
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.reset();
  std::error_code ec;
  fs::remove(tmp_, ec);  // nothing to report from a destructor: the target is untouched either way
}

std::ostream& AtomicFile::stream() { return *out_; }

void AtomicFile::commit() {
  if (committed_) throw Error(path_, "", "written twice");
  errno = 0;
  out_->flush();
  out_->close();
  const bool ok = !out_->fail();
  const std::string why = reason();
  out_.reset();
  std::error_code ec;
  if (!ok) {
    fs::remove(tmp_, ec);
    throw Error(path_, "", "writing the file failed" + why);
  }
  fs::rename(tmp_, path_, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp_, ignored);
    throw Error(path_, "", "cannot move the written file into place: " + ec.message());
  }
  committed_ = true;
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile f(path);
  f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.commit();
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  AtomicFile f(path);
  write(f.stream());
  f.commit();
}

}  // namespace porter
